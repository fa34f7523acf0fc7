//! The Ray Tracer Challenge's YAML scenes (Jamis Buck, 2019, the scene description of its
//! bonus chapters): a list of `- add: ...` items (a camera, lights, shapes, groups, OBJ files)
//! and `- define: NAME` items (materials and transform lists that later items name).
//!
//! The list is decoded, every mistake recorded with its place (items.rs, with one file per
//! kind of item), into the scene description that glint's own format lowers into too; the
//! one builder makes the scene, shaded by the book's rules (`ShadingModel::RayTracerChallenge`,
//! a value of the description's settings). What glint reads, and where it differs
//! from the book, is in `docs/scene-format.md` and `docs/rtc-compat.md`.

mod camera;
mod defines;
mod items;
mod light;
mod material;
mod shape;
mod transform;

use crate::assets::Assets;
use crate::description::{LightDescription, NamedMaterial, ObjectDescription, SceneDescription};
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use crate::source::SourceFile;
use glint_core::camera::Camera;
use glint_core::integrator::ShadingModel;
use glint_core::material::Material;
use glint_core::math::Color;
use glint_core::render::RenderSettings;
use glint_core::scene::Environment;
use std::path::Path;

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

/// A decoded file, before meshes are loaded.
#[derive(Debug)]
struct BookScene {
    camera: Option<BookCamera>,
    lights: Vec<LightDescription>,
    objects: Vec<ObjectDescription>,
    /// Each material with the name explanations show for it.
    materials: Vec<NamedMaterial>,
    /// The OBJ files the objects name.
    assets: Assets,
}

impl BookScene {
    /// Nothing yet; OBJ files are found from `directory`.
    fn in_directory(directory: &Path) -> Self {
        Self {
            camera: None,
            lights: Vec::new(),
            objects: Vec::new(),
            materials: Vec::new(),
            assets: Assets::in_directory(directory),
        }
    }
}

/// Reads a scene of the book's format (parsed into `root`) into the scene description,
/// shaded by the book's rules. Every error is recorded.
pub fn read(root: &Node, source: &SourceFile, diagnostics: &mut Diagnostics) -> SceneDescription {
    let book = items::decode(root, source, diagnostics);
    let settings = book.camera.as_ref().map_or_else(|| settings(0, 0), |camera| settings(camera.width, camera.height));
    SceneDescription {
        camera: book.camera.map(|camera| camera.camera),
        environment: Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 },
        settings,
        materials: book.materials,
        // Every object of the book's format names its material or gets the book's default
        // (items.rs), so this one is never used.
        default_material: NamedMaterial::new("default", Material::default(), None),
        lights: book.lights,
        objects: book.objects,
        assets: book.assets,
        frames: None,
        shutter: None,
        camera_motion: None,
        notes: vec![SHADING_NOTE.to_string()],
    }
}

/// The book's render: one ray through each pixel's centre, five bounces, no weight cutoff.
fn settings(width: u32, height: u32) -> RenderSettings {
    let mut settings = RenderSettings { width, height, samples_per_axis: 1, ..RenderSettings::default() };
    settings.tracer.model = ShadingModel::RayTracerChallenge;
    settings.tracer.max_depth = BOOK_MAX_DEPTH;
    settings.tracer.min_weight = 0.0;
    settings
}
