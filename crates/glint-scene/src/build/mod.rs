//! The one builder: a [`SceneDescription`], from whichever reader, into a [`Scene`] with its
//! meshes loaded and its materials registered, everything frozen.

pub mod geometry;

use crate::assets::DigestingReader;
use crate::description::{ObjectMaterial, SceneDescription};
use crate::diagnostic::Diagnostics;
use crate::source::Place;
use geometry::GeometryBuilder;
use glint_core::camera::Camera;
use glint_core::material::Material;
use glint_core::math::{Transform, Vec3A};
use glint_core::render::RenderSettings;
use glint_core::scene::{MaterialId, Scene, SceneBuilder};
use glint_core::texture::Texture;

/// A scene and the render settings its file asks for.
#[derive(Clone, Debug)]
pub struct BuiltScene {
    pub scene: Scene,
    pub settings: RenderSettings,
    /// What loading found that is worth telling (mesh sizes, dropped triangles).
    pub notes: Vec<String>,
    /// Where each object of `scene` was written, by its index (its `ObjectId`).
    pub object_places: Vec<Option<Place>>,
}

/// Builds the scene, or `None` if anything was wrong, here or before (the reasons are in
/// `diagnostics`). Files are read by `reader`.
pub fn build(
    description: SceneDescription,
    reader: &DigestingReader,
    diagnostics: &mut Diagnostics,
) -> Option<BuiltScene> {
    // Without a camera, go on with a stand-in to find the remaining errors.
    let stand_in = Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 45.0).ok();
    let mut builder = SceneBuilder::new(description.camera.or(stand_in)?);
    builder.environment(description.environment);
    let mut geometry = GeometryBuilder::new(&description.assets, reader, &description.objects);
    // Each listed material is registered when an object first uses it, so the scene's
    // materials are in the order the objects use them.
    let mut registered: Vec<Option<MaterialId>> = vec![None; description.materials.len()];
    let mut default_id = None;
    let mut object_places = Vec::with_capacity(description.objects.len());
    for object in &description.objects {
        let Some(built) = geometry.build(&object.geometry, object.world_from_object, diagnostics) else { continue };
        let slots =
            match object.material {
                ObjectMaterial::Listed(index) => {
                    let listed = &description.materials[index];
                    let moved = object.pattern_world_from_object.and_then(|pattern_space| {
                        in_pattern_space(&listed.material, &built.world_from_object, &pattern_space)
                    });
                    match moved {
                        // The shape's own space differs from the one its patterns are in: the
                        // material gets a frame of its own.
                        Some(moved) => vec![builder.add_named_material(listed.name.clone(), moved)],
                        None => vec![*registered[index].get_or_insert_with(|| {
                            builder.add_named_material(listed.name.clone(), listed.material.clone())
                        })],
                    }
                }
                // An object's own material wins; without one, a mesh file's materials, else the default.
                ObjectMaterial::FromGeometryOrDefault if !built.file_materials.is_empty() => built
                    .file_materials
                    .into_iter()
                    .map(|(name, material)| builder.add_named_material(name, material))
                    .collect(),
                ObjectMaterial::FromGeometryOrDefault => {
                    let default = &description.default_material;
                    vec![*default_id.get_or_insert_with(|| {
                        builder.add_named_material(default.name.clone(), default.material.clone())
                    })]
                }
            };
        let added = builder.add_object_with_slots(
            object.name.clone(),
            built.shape,
            built.world_from_object,
            &slots,
            object.casts_shadow,
        );
        match added {
            Ok(id) => {
                if let Some(motion) = &object.motion {
                    builder.object_motion(id, motion.clone());
                }
                object_places.push(object.place.clone());
            }
            Err(error) => {
                diagnostics.error_without_span(error.to_string());
            }
        }
    }
    for light in &description.lights {
        builder.add_light(light.light.clone());
    }
    if let Some(shutter) = description.shutter {
        builder.shutter(shutter);
    }
    if let Some(camera) = &description.camera_motion {
        builder.camera_motion(camera.clone());
    }
    if !diagnostics.is_empty() || description.camera.is_none() {
        return None;
    }
    let mut notes = geometry.notes;
    notes.extend(description.notes);
    Some(BuiltScene { scene: builder.build(), settings: description.settings, notes, object_places })
}

/// `material` with its pattern evaluated in the space `pattern_world_from_object` places,
/// where the shape's own space (`world_from_shape`) is another; `None` when nothing needs to
/// change. The Ray Tracer Challenge looks a pattern up at `inverse(pattern transform) *
/// inverse(object transform) * world point` (chapter 10, "Transforming Patterns"), glint at
/// `pattern_from_object * inverse(world_from_object) * world point`.
fn in_pattern_space(
    material: &Material,
    world_from_shape: &Transform,
    pattern_world_from_object: &Transform,
) -> Option<Material> {
    if world_from_shape.matrix() == pattern_world_from_object.matrix() {
        return None;
    }
    let pattern_object_from_shape = world_from_shape.then(&pattern_world_from_object.inverse());
    let mut moved = material.clone();
    let frame = match &mut moved.color {
        Texture::Solid(_) => return None,
        Texture::Checker(pattern) => &mut pattern.frame,
        Texture::Stripes(pattern) => &mut pattern.frame,
        Texture::Gradient(pattern) => &mut pattern.frame,
        Texture::Rings(pattern) => &mut pattern.frame,
    };
    frame.pattern_from_object = pattern_object_from_shape.then(&frame.pattern_from_object);
    Some(moved)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)] // Tests may fail loudly.

    use super::*;
    use crate::assets::{Assets, InputDigest};
    use crate::description::{Geometry, MeshNormals, NamedMaterial, ObjectDescription};
    use crate::source::{FileId, Place};
    use glint_core::geometry::{Shape, Sphere};
    use glint_core::scene::Environment;
    use std::sync::Arc;

    fn place(start: usize) -> Place {
        Place { file: FileId::MAIN, span: start..start + 1 }
    }

    /// A description no reader wrote: a sphere, and a mesh whose bytes the caller holds.
    fn description(mesh: &str) -> SceneDescription {
        let mut assets = Assets::in_directory("nowhere");
        let asset = assets.bytes("held.obj", Arc::from(mesh.as_bytes()), Some(place(7)));
        let object = |name: &str, geometry: Geometry, at: usize| ObjectDescription {
            name: name.to_string(),
            geometry,
            world_from_object: Transform::IDENTITY,
            material: ObjectMaterial::FromGeometryOrDefault,
            pattern_world_from_object: None,
            casts_shadow: true,
            motion: None,
            place: Some(place(at)),
        };
        SceneDescription {
            camera: Camera::look_at(Vec3A::new(0.0, 0.0, -5.0), Vec3A::ZERO, Vec3A::Y, 45.0).ok(),
            environment: Environment::default(),
            settings: RenderSettings::default(),
            materials: Vec::new(),
            default_material: NamedMaterial::new("default", Material::default(), None),
            lights: Vec::new(),
            objects: vec![
                object("ball", Geometry::Shape(Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0))), 3),
                object("held", Geometry::Mesh { asset, normals: MeshNormals::Flat, place: place(7) }, 5),
            ],
            assets,
            frames: None,
            shutter: None,
            camera_motion: None,
            notes: Vec::new(),
        }
    }

    #[test]
    fn a_mesh_from_held_bytes_is_built_without_reading_and_is_digested() {
        let mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        let read = |path: &std::path::Path| -> std::io::Result<Vec<u8>> { panic!("read {}", path.display()) };
        let reader = DigestingReader::new(&read);
        let mut diagnostics = Diagnostics::default();
        let built = build(description(mesh), &reader, &mut diagnostics).expect("builds");
        assert!(diagnostics.is_empty());
        assert_eq!(built.scene.objects().len(), 2);
        assert_eq!(built.object_places, vec![Some(place(3)), Some(place(5))]);
        assert_eq!(reader.into_digests(), vec![InputDigest::of("held.obj", mesh.as_bytes())]);
    }
}
