//! From a decoded file to a [`Scene`]: names resolved, the camera checked, everything frozen.

mod materials;

use crate::diagnostic::Diagnostics;
use crate::schema::{MaterialRef, SceneDto};
use glint_core::camera::Camera;
use glint_core::render::RenderSettings;
use glint_core::scene::{Scene, SceneBuilder};
use materials::Materials;

/// A scene and the render settings its file asks for.
#[derive(Clone, Debug)]
pub struct BuiltScene {
    pub scene: Scene,
    pub settings: RenderSettings,
}

/// Builds the scene, or `None` if anything was wrong (the reasons are in `diagnostics`).
pub fn build(dto: &SceneDto, diagnostics: &mut Diagnostics) -> Option<BuiltScene> {
    let camera = dto.camera.as_ref().and_then(|camera| {
        Camera::look_at(camera.position, camera.look_at, camera.up, camera.fov)
            .map_err(|error| {
                diagnostics.error(camera.anchor.clone(), format!("invalid camera: {error}"));
            })
            .ok()
    });
    // Go on without a camera to find the remaining errors; a stand-in keeps the builder going.
    let stand_in =
        Camera::look_at(glint_core::math::Vec3A::ZERO, glint_core::math::Vec3A::Z, glint_core::math::Vec3A::Y, 45.0);
    let mut builder = SceneBuilder::new(camera.or(stand_in.ok())?);
    builder.environment(dto.render.environment);

    let mut materials = Materials::new(&dto.materials);
    materials.resolve_all(diagnostics);
    for object in &dto.objects {
        let material = match &object.material {
            MaterialRef::Default => Some(materials.default_id(&mut builder)),
            MaterialRef::Named { name, span } => materials.id_of(name, span, &mut builder, diagnostics),
            MaterialRef::Inline(dto) => {
                materials.inline(dto, diagnostics).map(|material| builder.add_material(material))
            }
        };
        let (Some(material), Some((shape, world_from_object))) = (material, &object.geometry) else { continue };
        if let Err(error) =
            builder.add_object(object.name.clone(), shape.clone(), *world_from_object, material, object.casts_shadow)
        {
            diagnostics.error_without_span(error.to_string());
        }
    }
    for light in &dto.lights {
        builder.add_light(light.clone());
    }
    if !diagnostics.is_empty() || camera.is_none() {
        return None;
    }
    Some(BuiltScene { scene: builder.build(), settings: dto.render.settings.clone() })
}
