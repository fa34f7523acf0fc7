//! The scene schema: what each section of a scene file may hold, decoded from the document
//! tree into values the builder can use. Every section's keys, types, defaults and ranges are
//! here and in `docs/scene-format.md`; the two must agree.

mod animation;
mod area_light;
mod camera;
mod frame;
mod gloss;
mod light;
mod lower;
mod material;
mod materials;
mod object;
mod optics;
mod render;
mod shapes;
mod shutter;
mod texture;
mod transform;

pub use animation::{AnimationDto, CameraKey, MotionKey, ObjectTrack};
pub use camera::{CameraDto, camera_of};
pub use material::{MaterialBase, MaterialDto};
pub use object::{MaterialRef, ObjectDto};
pub use render::RenderDto;

use crate::assets::Assets;
use crate::decode::Fields;
use crate::description::{LightDescription, SceneDescription};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use std::path::Path;

/// Reads frame `frame` of a glint scene (TOML or JSON, parsed into `root`) into the scene
/// description. Every error is recorded; with errors, the file as written is lowered so
/// the builder finds the rest of them.
pub fn read(root: &Node, directory: &Path, frame: u32, diagnostics: &mut Diagnostics) -> SceneDescription {
    let mut dto = decode_scene(root, directory, diagnostics);
    frame::check(&dto, diagnostics);
    let frames = dto.animation.as_ref().map(|animation| animation.frames);
    // The frame is made from keyframes known to be good.
    let motion = if diagnostics.is_empty() { frame::apply(&mut dto, frame, diagnostics) } else { Default::default() };
    let mut description = lower::lower(dto, diagnostics);
    description.frames = frames;
    description.shutter = motion.shutter;
    description.camera_motion = motion.camera;
    description
}

/// A `[materials.NAME]` section.
#[derive(Clone, Debug)]
pub struct MaterialDefinition {
    pub name: String,
    pub name_span: Span,
    pub material: MaterialDto,
}

/// A whole scene file, decoded but not yet built.
#[derive(Clone, Debug)]
pub struct SceneDto {
    pub render: RenderDto,
    pub camera: Option<CameraDto>,
    pub materials: Vec<MaterialDefinition>,
    pub lights: Vec<LightDescription>,
    pub objects: Vec<ObjectDto>,
    /// The mesh files the objects name.
    pub assets: Assets,
    /// `[animation]`, if the scene has one.
    pub animation: Option<AnimationDto>,
}

/// Decodes the top level. Every error is recorded; what could be decoded is returned.
/// Mesh names are found from `directory`.
pub fn decode_scene(root: &Node, directory: &Path, diagnostics: &mut Diagnostics) -> SceneDto {
    let mut scene = SceneDto {
        assets: Assets::in_directory(directory),
        render: RenderDto::default(),
        camera: None,
        materials: Vec::new(),
        lights: Vec::new(),
        objects: Vec::new(),
        animation: None,
    };
    let Some(mut fields) = Fields::of(root, "the scene", diagnostics) else { return scene };
    if let Some(node) = fields.optional("render") {
        scene.render = render::decode(node, diagnostics);
    }
    match fields.optional("camera") {
        Some(node) => scene.camera = camera::decode(node, diagnostics),
        None => {
            diagnostics
                .error_without_span("the scene has no camera")
                .set_help("add a [camera] section with `position` and `look_at`");
        }
    }
    if let Some(node) = fields.optional("materials") {
        scene.materials = decode_materials(node, diagnostics);
    }
    if let Some(node) = fields.optional("light") {
        for (index, item) in each_table(node, "light", diagnostics).into_iter().enumerate() {
            let light = light::decode(item, index, diagnostics);
            let place = Some(diagnostics.place(item.span.clone()));
            scene.lights.extend(light.map(|light| LightDescription { light, place }));
        }
    }
    if let Some(node) = fields.optional("object") {
        for (index, item) in each_table(node, "object", diagnostics).into_iter().enumerate() {
            object::decode(item, index, &mut scene.assets, diagnostics, &mut scene.objects);
        }
    }
    if let Some(node) = fields.optional("animation") {
        scene.animation = animation::decode(node, diagnostics);
    }
    fields.finish(diagnostics);
    scene
}

fn decode_materials(node: &Node, diagnostics: &mut Diagnostics) -> Vec<MaterialDefinition> {
    let Value::Table(entries) = &node.value else {
        diagnostics.error(
            node.span.clone(),
            format!("`materials` must be a table of named materials, not {}", node.value.kind()),
        );
        return Vec::new();
    };
    let mut definitions: Vec<MaterialDefinition> = Vec::new();
    for entry in entries {
        if definitions.iter().any(|existing| existing.name == entry.key) {
            diagnostics.error(entry.key_span.clone(), format!("material `{}` is defined twice", entry.key));
            continue;
        }
        let context = format!("[materials.{}]", entry.key);
        if let Some(material) = material::decode(&entry.value, &context, diagnostics) {
            definitions.push(MaterialDefinition {
                name: entry.key.clone(),
                name_span: entry.key_span.clone(),
                material,
            });
        }
    }
    definitions
}

/// The tables of an array of tables (`[[object]]`); a single table counts as one.
fn each_table<'doc>(node: &'doc Node, key: &str, diagnostics: &mut Diagnostics) -> Vec<&'doc Node> {
    match &node.value {
        Value::Array(items) => items.iter().collect(),
        Value::Table(_) => vec![node],
        other => {
            diagnostics
                .error(node.span.clone(), format!("`{key}` must be a list of tables, not {}", other.kind()))
                .set_help(format!("write each one under its own [[{key}]] header"));
            Vec::new()
        }
    }
}
