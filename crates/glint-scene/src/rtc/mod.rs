//! The Ray Tracer Challenge's YAML scenes (Jamis Buck, 2019, the scene description of its
//! bonus chapters): a list of `- add: ...` items (a camera, lights, shapes, groups, OBJ files)
//! and `- define: NAME` items (materials and transform lists that later items name).
//!
//! The list is decoded into glint's types, every mistake recorded with its place (items.rs,
//! with one file per kind of item), and then built into a [`Scene`] that is shaded by the
//! book's rules (`ShadingModel::RayTracerChallenge`). What glint reads, and where it differs
//! from the book, is in `docs/scene-format.md` and `docs/rtc-compat.md`.

mod camera;
mod defines;
mod items;
mod light;
mod material;
mod shape;
mod transform;

use crate::build::BuiltScene;
use crate::build::geometry::GeometryBuilder;
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use crate::schema::GeometryDto;
use crate::source::SourceFile;
use glint_core::camera::{Camera, FieldOfView};
use glint_core::integrator::ShadingModel;
use glint_core::light::Light;
use glint_core::material::Material;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::RenderSettings;
use glint_core::scene::{Environment, MaterialId, SceneBuilder};
use glint_core::texture::Texture;
use std::collections::HashMap;

/// The book's recursion limit: `color_at(world, ray, remaining = 5)` (chapter 11,
/// "Reflection").
const BOOK_MAX_DEPTH: u32 = 5;

/// What `glint check` tells about every scene of the book's format.
const SHADING_NOTE: &str =
    "shaded by The Ray Tracer Challenge's rules, as the book gives them (see docs/rtc-compat.md)";

/// The camera item: the camera and the image size it asks for.
#[derive(Clone, Debug)]
struct BookCamera {
    camera: Camera,
    width: u32,
    height: u32,
}

/// One object to add to the scene.
#[derive(Clone, Debug)]
struct BookObject {
    name: String,
    geometry: GeometryDto,
    /// Where glint's shape goes in the world (a cone segment's shift along y included).
    placement: Transform,
    /// The book's object space, in which its patterns are evaluated.
    book_world_from_object: Transform,
    /// Index into [`BookScene::materials`].
    material: usize,
    casts_shadow: bool,
}

/// A decoded file, before meshes are loaded.
#[derive(Debug, Default)]
struct BookScene {
    camera: Option<BookCamera>,
    lights: Vec<Light>,
    objects: Vec<BookObject>,
    /// Each material with the name explanations show for it.
    materials: Vec<(String, Material)>,
}

/// Decodes and builds a scene of the book's format, or `None` if anything was wrong (the
/// reasons are in `diagnostics`). OBJ files are found relative to the file's directory.
pub fn load(
    root: &Node,
    source: &SourceFile,
    read: &crate::ReadFile,
    diagnostics: &mut Diagnostics,
) -> Option<BuiltScene> {
    let scene = items::decode(root, source, diagnostics);
    build(scene, source, read, diagnostics)
}

fn build(
    book: BookScene,
    source: &SourceFile,
    read: &crate::ReadFile,
    diagnostics: &mut Diagnostics,
) -> Option<BuiltScene> {
    // Without a camera, go on with a stand-in to find the remaining errors.
    let camera = match &book.camera {
        Some(camera) => camera.camera,
        None => Camera::looking(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, FieldOfView::LongerSideRadians(1.0)).ok()?,
    };
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let mut geometry = GeometryBuilder::for_geometry(&source.directory, read, book.objects.iter().map(|o| &o.geometry));
    let mut ids: HashMap<usize, MaterialId> = HashMap::new();
    for object in &book.objects {
        let Some(built) = geometry.build(&object.geometry, object.placement, diagnostics) else { continue };
        let (name, material) = &book.materials[object.material];
        let id = match in_book_object_space(material, &built.world_from_object, &object.book_world_from_object) {
            // The shape's own space differs from the book's (a cone segment, a mesh moved
            // into the world): the pattern gets a frame of its own.
            Some(moved) => builder.add_named_material(name.clone(), moved),
            None => *ids
                .entry(object.material)
                .or_insert_with(|| builder.add_named_material(name.clone(), material.clone())),
        };
        let added =
            builder.add_object(object.name.clone(), built.shape, built.world_from_object, id, object.casts_shadow);
        if let Err(error) = added {
            diagnostics.error_without_span(error.to_string());
        }
    }
    for light in &book.lights {
        builder.add_light(light.clone());
    }
    let camera = book.camera?;
    if !diagnostics.is_empty() {
        return None;
    }
    let mut notes = geometry.notes;
    notes.push(SHADING_NOTE.to_string());
    Some(BuiltScene { scene: builder.build(), settings: settings(&camera), notes })
}

/// The book's render: one ray through each pixel's centre, five bounces, no weight cutoff.
fn settings(camera: &BookCamera) -> RenderSettings {
    let mut settings =
        RenderSettings { width: camera.width, height: camera.height, samples_per_axis: 1, ..RenderSettings::default() };
    settings.tracer.model = ShadingModel::RayTracerChallenge;
    settings.tracer.max_depth = BOOK_MAX_DEPTH;
    settings.tracer.min_weight = 0.0;
    settings
}

/// `material` with its pattern evaluated in the book's object space, where glint's shape
/// space is another; `None` when nothing needs to change. The book looks a pattern up at
/// `inverse(pattern transform) * inverse(object transform) * world point` (chapter 10,
/// "Transforming Patterns"), glint at `pattern_from_object * inverse(world_from_object) *
/// world point`.
fn in_book_object_space(
    material: &Material,
    world_from_shape: &Transform,
    book_world_from_object: &Transform,
) -> Option<Material> {
    if world_from_shape.matrix() == book_world_from_object.matrix() {
        return None;
    }
    let book_from_shape = world_from_shape.then(&book_world_from_object.inverse());
    let mut moved = material.clone();
    let frame = match &mut moved.color {
        Texture::Solid(_) => return None,
        Texture::Checker(pattern) => &mut pattern.frame,
        Texture::Stripes(pattern) => &mut pattern.frame,
        Texture::Gradient(pattern) => &mut pattern.frame,
        Texture::Rings(pattern) => &mut pattern.frame,
    };
    frame.pattern_from_object = book_from_shape.then(&frame.pattern_from_object);
    Some(moved)
}
