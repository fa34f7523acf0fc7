//! From a decoded file to a [`Scene`]: names resolved, the camera checked, everything frozen.

pub mod animation;
pub mod geometry;
mod materials;

use crate::diagnostic::Diagnostics;
use crate::schema::{MaterialRef, SceneDto};
use geometry::GeometryBuilder;
use glint_core::camera::Camera;
use glint_core::render::RenderSettings;
use glint_core::scene::{Scene, SceneBuilder};
use materials::Materials;
use std::path::Path;

/// A scene and the render settings its file asks for.
#[derive(Clone, Debug)]
pub struct BuiltScene {
    pub scene: Scene,
    pub settings: RenderSettings,
    /// What loading found that is worth telling (mesh sizes, dropped triangles).
    pub notes: Vec<String>,
}

/// Builds the scene, or `None` if anything was wrong (the reasons are in `diagnostics`).
/// Mesh files are found relative to `directory` and read by `read`.
pub fn build(
    dto: &SceneDto,
    directory: &Path,
    read: &crate::ReadFile,
    diagnostics: &mut Diagnostics,
) -> Option<BuiltScene> {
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
    let mut geometry = GeometryBuilder::new(directory, read, &dto.objects);
    for object in &dto.objects {
        let material = match &object.material {
            MaterialRef::Default => Some(None),
            MaterialRef::Named { name, span } => materials.id_of(name, span, &mut builder, diagnostics).map(Some),
            MaterialRef::Inline(dto) => {
                let name = format!("{} (inline)", object.name);
                materials.inline(dto, diagnostics).map(|material| Some(builder.add_named_material(name, material)))
            }
        };
        let Some((description, placement)) = &object.geometry else { continue };
        let Some(built) = geometry.build(description, *placement, diagnostics) else { continue };
        let Some(material) = material else { continue };
        // An object's own material wins; without one, a mesh file's materials, else the default.
        let slots = match material {
            Some(id) => vec![id],
            None if !built.file_materials.is_empty() => built
                .file_materials
                .into_iter()
                .map(|(name, material)| builder.add_named_material(name, material))
                .collect(),
            None => vec![materials.default_id(&mut builder)],
        };
        let added = builder.add_object_with_slots(
            object.name.clone(),
            built.shape,
            built.world_from_object,
            &slots,
            object.casts_shadow,
        );
        if let Err(error) = added {
            diagnostics.error_without_span(error.to_string());
        }
    }
    for light in &dto.lights {
        builder.add_light(light.clone());
    }
    if !diagnostics.is_empty() || camera.is_none() {
        return None;
    }
    Some(BuiltScene { scene: builder.build(), settings: dto.render.settings.clone(), notes: geometry.notes })
}
