//! A decoded glint scene lowered into the scene description: the camera made, each
//! object's material resolved by name (or made inline), every item with its place.

use super::camera::camera_of;
use super::materials::Materials;
use super::{MaterialRef, SceneDto};
use crate::description::{NamedMaterial, ObjectDescription, ObjectMaterial, SceneDescription};
use crate::diagnostic::Diagnostics;
use glint_core::material::Material;

/// `dto` as the scene description; every error is recorded.
pub fn lower(dto: SceneDto, diagnostics: &mut Diagnostics) -> SceneDescription {
    let camera = dto.camera.as_ref().and_then(|camera| {
        camera_of(camera)
            .map_err(|(span, message)| {
                diagnostics.error(span, message);
            })
            .ok()
    });
    let mut materials = Materials::new(&dto.materials);
    materials.resolve_all(diagnostics);
    let mut listed = Vec::new();
    let mut objects = Vec::with_capacity(dto.objects.len());
    for object in dto.objects {
        let material = match &object.material {
            MaterialRef::Default => Some(ObjectMaterial::FromGeometryOrDefault),
            MaterialRef::Named { name, span } => {
                materials.index_of(name, span, &mut listed, diagnostics).map(ObjectMaterial::Listed)
            }
            MaterialRef::Inline(material) => materials.inline(material, diagnostics).map(|material| {
                listed.push(NamedMaterial::new(format!("{} (inline)", object.name), material, None));
                ObjectMaterial::Listed(listed.len() - 1)
            }),
        };
        let Some((geometry, world_from_object)) = object.geometry else { continue };
        // An object whose material is in error still has its geometry built, so that a mesh
        // file's errors are reported too; with an error nothing is rendered.
        objects.push(ObjectDescription {
            name: object.name,
            geometry,
            world_from_object,
            material: material.unwrap_or(ObjectMaterial::FromGeometryOrDefault),
            pattern_world_from_object: None,
            casts_shadow: object.casts_shadow,
            motion: object.motion,
            place: Some(object.place),
        });
    }
    SceneDescription {
        camera,
        environment: dto.render.environment,
        settings: dto.render.settings,
        materials: listed,
        default_material: NamedMaterial::new("default", Material::default(), None),
        lights: dto.lights,
        objects,
        assets: dto.assets,
        frames: None,
        shutter: None,
        camera_motion: None,
        notes: Vec::new(),
    }
}
