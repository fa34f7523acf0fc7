//! The top-level list. `- define:` items are collected first and resolved (defines.rs);
//! then each `- add:` item becomes the camera, a light, or objects, in file order. Groups
//! pass their transform, and their material and `shadow` where a child gives none, down to
//! their children.

use super::defines::Defines;
use super::material::{self, MaterialKeys};
use super::shape::{self, ShapeKind};
use super::{BookScene, camera, light, transform};
use crate::decode::Fields;
use crate::decode::values::{boolean, choice, string};
use crate::description::{LightDescription, NamedMaterial, ObjectDescription, ObjectMaterial};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Entry, Node, Value};
use crate::source::SourceFile;
use crate::suggest;
use glint_core::math::Transform;
use std::collections::HashMap;

/// What `add` may name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Camera,
    Light,
    Group,
    Shape(ShapeKind),
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Camera => "camera",
            Kind::Light => "light",
            Kind::Group => "group",
            Kind::Shape(shape) => shape.name(),
        }
    }

    /// The keys of this kind besides `add`.
    fn keys(self) -> Vec<&'static str> {
        match self {
            Kind::Camera => camera::KEYS.to_vec(),
            Kind::Light => light::KEYS.to_vec(),
            Kind::Group => [OBJECT_KEYS.as_slice(), &["children"]].concat(),
            Kind::Shape(shape) => [OBJECT_KEYS.as_slice(), shape.keys()].concat(),
        }
    }
}

/// The keys every shape and group takes.
const OBJECT_KEYS: [&str; 3] = ["material", "transform", "shadow"];

fn kinds() -> Vec<(&'static str, Kind)> {
    let mut kinds = vec![("camera", Kind::Camera), ("light", Kind::Light), ("group", Kind::Group)];
    kinds.extend(ShapeKind::ALL.iter().map(|shape| (shape.name(), Kind::Shape(*shape))));
    kinds
}

/// What a group gives its children.
#[derive(Clone, Copy)]
struct Inherited {
    /// Inside a group: only shapes and groups may be there.
    nested: bool,
    world_from_group: Transform,
    /// Index into the scene's materials, when the group (or one above it) names one.
    material: Option<usize>,
    casts_shadow: Option<bool>,
}

const TOP_LEVEL: Inherited =
    Inherited { nested: false, world_from_group: Transform::IDENTITY, material: None, casts_shadow: None };

struct Decoder<'doc> {
    source: &'doc SourceFile,
    defines: Defines<'doc>,
    scene: BookScene,
    /// The scene's material of each material define in use, by the define's index.
    define_materials: HashMap<usize, usize>,
    default_material: Option<usize>,
    /// Where the camera item is, once one was read.
    camera_at: Option<Span>,
}

/// Decodes the top-level list. Every error is recorded; what could be decoded is returned.
pub fn decode(root: &Node, source: &SourceFile, diagnostics: &mut Diagnostics) -> BookScene {
    let items = match &root.value {
        Value::Array(items) => items.as_slice(),
        Value::Null => {
            diagnostics
                .error(root.span.clone(), "the file is empty")
                .set_help("a Ray Tracer Challenge scene is a list of `- add: ...` and `- define: ...` items");
            return BookScene::in_directory(&source.directory);
        }
        other => {
            diagnostics
                .error(
                    root.span.clone(),
                    format!("a Ray Tracer Challenge scene is a list of items, not {}", other.kind()),
                )
                .set_help("start each item with `- add:` or `- define:`");
            return BookScene::in_directory(&source.directory);
        }
    };
    let mut decoder = Decoder {
        source,
        defines: Defines::new(source),
        scene: BookScene::in_directory(&source.directory),
        define_materials: HashMap::new(),
        default_material: None,
        camera_at: None,
    };
    for item in items {
        if entry(item, "define").is_some() {
            decoder.define(item, diagnostics);
        }
    }
    decoder.defines.resolve_all(diagnostics);
    for item in items {
        decoder.top_level(item, diagnostics);
    }
    if decoder.camera_at.is_none() {
        diagnostics
            .error_without_span("the scene has no camera")
            .set_help("add `- add: camera` with `width`, `height`, `field-of-view`, `from`, `to` and `up`");
    }
    decoder.scene
}

/// The entry `key` of a mapping.
fn entry<'doc>(node: &'doc Node, key: &str) -> Option<&'doc Entry> {
    match &node.value {
        Value::Table(entries) => entries.iter().find(|entry| entry.key == key),
        _ => None,
    }
}

impl<'doc> Decoder<'doc> {
    fn line(&self, offset: usize) -> usize {
        self.source.line_column(offset).line
    }

    /// An item's name in messages and explanations: its kind and the line of its `add`.
    fn name(&self, add: &Entry, kind: Kind) -> String {
        format!("{} (line {})", kind.name(), self.line(add.key_span.start))
    }

    fn define(&mut self, item: &'doc Node, diagnostics: &mut Diagnostics) {
        let name = entry(item, "define").and_then(|entry| match &entry.value.value {
            Value::String(name) => Some((name.clone(), entry.value.span.clone())),
            _ => None,
        });
        let context = name.as_ref().map_or_else(|| "a define".to_string(), |(name, _)| format!("define `{name}`"));
        let Some(mut fields) = Fields::of(item, context, diagnostics) else { return };
        if let Some(node) = fields.optional("define") {
            let _ = string(node, diagnostics);
        }
        if let Some(add) = entry(item, "add") {
            diagnostics
                .error(add.key_span.clone(), "an item either adds or defines, not both")
                .set_help("split it into a `- define:` item and an `- add:` item");
            fields.ignore(&["add"]);
        }
        let extend = fields
            .optional("extend")
            .and_then(|node| string(node, diagnostics).map(|name| (name.to_string(), node.span.clone())));
        let value = fields.required("value", diagnostics);
        fields.finish(diagnostics);
        if let Some((name, span)) = name {
            self.defines.add(&name, span, extend, value, diagnostics);
        }
    }

    fn top_level(&mut self, item: &'doc Node, diagnostics: &mut Diagnostics) {
        if entry(item, "define").is_some() {
            return;
        }
        let mut objects = Vec::new();
        self.add(item, &TOP_LEVEL, &mut objects, diagnostics);
        self.scene.objects.extend(objects);
    }

    /// An `- add:` item; its objects go to `objects`.
    fn add(
        &mut self,
        item: &'doc Node,
        inherited: &Inherited,
        objects: &mut Vec<ObjectDescription>,
        diagnostics: &mut Diagnostics,
    ) {
        let Some(add) = entry(item, "add") else {
            self.not_an_item(item, diagnostics);
            return;
        };
        let Some(kind) = choice(&add.value, &kinds(), diagnostics) else { return };
        let Some(mut fields) = Fields::of(item, self.name(add, kind), diagnostics) else { return };
        fields.ignore(&["add"]);
        let anchor = add.value.span.clone();
        match kind {
            Kind::Camera | Kind::Light if inherited.nested => {
                diagnostics
                    .error(anchor, format!("a group's children are shapes and groups, not a {}", kind.name()))
                    .set_help(format!("move the {} to the top level of the file", kind.name()));
                return;
            }
            Kind::Camera => {
                if let Some(first) = &self.camera_at {
                    let first_line = self.line(first.start);
                    diagnostics
                        .error(anchor.clone(), "the scene has a second camera")
                        .set_label(format!("the first is on line {first_line}"))
                        .set_help("keep one camera");
                } else {
                    self.camera_at = Some(anchor.clone());
                    self.scene.camera = camera::decode(&mut fields, &anchor, diagnostics);
                }
            }
            Kind::Light => {
                let place = Some(diagnostics.place(anchor.clone()));
                let light = light::decode(&mut fields, diagnostics);
                self.scene.lights.extend(light.map(|light| LightDescription { light, place }));
            }
            Kind::Group | Kind::Shape(_) => self.object(item, kind, &mut fields, inherited, objects, diagnostics),
        }
        foreign_keys(&mut fields, item, kind, diagnostics);
        fields.finish(diagnostics);
    }

    /// A shape or a group, with what it shares with its children.
    fn object(
        &mut self,
        item: &'doc Node,
        kind: Kind,
        fields: &mut Fields<'doc>,
        inherited: &Inherited,
        objects: &mut Vec<ObjectDescription>,
        diagnostics: &mut Diagnostics,
    ) {
        let name = entry(item, "add").map_or_else(|| kind.name().to_string(), |add| self.name(add, kind));
        let material = match fields.optional("material") {
            None => Some(inherited.material),
            Some(node) => self.material(item, node, &name, diagnostics).map(Some),
        };
        let casts_shadow = match fields.optional("shadow") {
            None => Some(inherited.casts_shadow),
            Some(node) => boolean(node, diagnostics).map(Some),
        };
        let own = fields
            .optional("transform")
            .map_or(Some(Transform::IDENTITY), |node| transform::decode(node, &mut self.defines, diagnostics));
        // The book's `world_to_object` undoes the group's transform after the child's own
        // (chapter 14, "Finding the Normal on a Child Object").
        let world_from_object = own.map(|own| own.then(&inherited.world_from_group));
        match kind {
            Kind::Group => {
                let children = fields.required("children", diagnostics);
                let (Some(material), Some(casts_shadow), Some(world_from_group)) =
                    (material, casts_shadow, world_from_object)
                else {
                    return;
                };
                let passed = Inherited { nested: true, world_from_group, material, casts_shadow };
                let Some(children) = children else { return };
                let Value::Array(children) = &children.value else {
                    diagnostics
                        .error(
                            children.span.clone(),
                            format!("`children` is a list of items, not {}", children.value.kind()),
                        )
                        .set_help("write each child as `- add: sphere` under `children:`");
                    return;
                };
                for child in children {
                    if let Some(define) = entry(child, "define") {
                        diagnostics
                            .error(define.key_span.clone(), "defines belong at the top level of the file")
                            .set_help("move the `- define:` item out of the group, above it");
                        continue;
                    }
                    self.add(child, &passed, objects, diagnostics);
                }
            }
            Kind::Shape(shape) => {
                let anchor = entry(item, "add").map_or(item.span.clone(), |add| add.value.span.clone());
                let parts = shape::decode(shape, fields, &anchor, &mut self.scene.assets, diagnostics);
                let (Some(parts), Some(material), Some(casts_shadow), Some(world_from_object)) =
                    (parts, material, casts_shadow, world_from_object)
                else {
                    return;
                };
                let material = material.unwrap_or_else(|| self.default_material());
                let place = Some(diagnostics.place(anchor));
                for part in parts {
                    objects.push(ObjectDescription {
                        name: part.suffix.map_or_else(|| name.to_string(), |suffix| format!("{name} ({suffix})")),
                        geometry: part.geometry,
                        // Where glint's shape goes in the world (a cone segment's shift along y included).
                        world_from_object: part.object_from_part.then(&world_from_object),
                        material: ObjectMaterial::Listed(material),
                        // The book evaluates patterns in its object space.
                        pattern_world_from_object: Some(world_from_object),
                        casts_shadow: casts_shadow.unwrap_or(true),
                        motion: None,
                        place: place.clone(),
                    });
                }
            }
            Kind::Camera | Kind::Light => {}
        }
    }

    /// `material:` as a mapping of its own or the name of a define: its index in the scene's
    /// materials.
    fn material(
        &mut self,
        item: &Node,
        node: &'doc Node,
        object: &str,
        diagnostics: &mut Diagnostics,
    ) -> Option<usize> {
        match &node.value {
            Value::String(name) => {
                let (index, keys) = self.defines.material(name, &node.span, diagnostics)?;
                let name = self.defines.name(index).to_string();
                let place = Some(diagnostics.place(self.defines.name_span(index)));
                let materials = &mut self.scene.materials;
                Some(*self.define_materials.entry(index).or_insert_with(|| {
                    materials.push(NamedMaterial::new(name, keys.material(), place));
                    materials.len() - 1
                }))
            }
            Value::Table(_) => {
                let context = format!("the material of {object}");
                let keys = material::decode_keys(node, &context, &mut self.defines, diagnostics)?;
                let line = self.line(entry(item, "material").map_or(node.span.start, |entry| entry.key_span.start));
                let place = Some(diagnostics.place(node.span.clone()));
                self.scene.materials.push(NamedMaterial::new(
                    format!("material (line {line})"),
                    keys.material(),
                    place,
                ));
                Some(self.scene.materials.len() - 1)
            }
            other => {
                diagnostics
                    .error(node.span.clone(), format!("expected a material, found {}", other.kind()))
                    .set_label("expected a mapping of material keys, or the name of a material define");
                None
            }
        }
    }

    /// The book's default material, for objects that name none.
    fn default_material(&mut self) -> usize {
        let materials = &mut self.scene.materials;
        *self.default_material.get_or_insert_with(|| {
            materials.push(NamedMaterial::new("default", MaterialKeys::default().material(), None));
            materials.len() - 1
        })
    }

    /// An item with neither `add` nor `define`.
    fn not_an_item(&self, item: &Node, diagnostics: &mut Diagnostics) {
        const HELP: &str = "each item starts with `- add:` (camera, light, a shape, group, obj) or `- define:`";
        match &item.value {
            Value::Table(entries) => {
                let (span, help) = match entries.first() {
                    Some(first) => (first.key_span.clone(), suggest::closest(&first.key, ["add", "define"])),
                    None => (item.span.clone(), None),
                };
                let error = diagnostics.error(span, "this item neither adds nor defines anything");
                match help {
                    Some(best) => error.set_help(format!("did you mean `{best}`?")),
                    None => error.set_help(HELP),
                };
            }
            other => {
                diagnostics
                    .error(item.span.clone(), format!("expected an item, found {}", other.kind()))
                    .set_help(HELP);
            }
        }
    }
}

/// Keys that belong to other kinds of item: "`min` does not apply to a sphere".
fn foreign_keys(fields: &mut Fields, item: &Node, kind: Kind, diagnostics: &mut Diagnostics) {
    let Value::Table(entries) = &item.value else { return };
    let own = kind.keys();
    let mut all: Vec<&'static str> = kinds().iter().flat_map(|(_, other)| other.keys()).collect();
    all.sort_unstable();
    all.dedup();
    let mut foreign = Vec::new();
    for entry in entries {
        if let Some(key) = all.iter().find(|key| **key == entry.key && !own.contains(key)) {
            diagnostics
                .error(entry.key_span.clone(), format!("`{key}` does not apply to a {}", kind.name()))
                .set_help(format!("a {} takes {}", kind.name(), suggest::quoted_list(&own)));
            foreign.push(*key);
        }
    }
    fields.ignore(&foreign);
}
