//! `[[object]]`: a shape, where it is, and what it is made of; meshes from files; CSG of
//! closed shapes; and groups of objects moved together.

use super::shapes::{self, ShapeKind};
use super::{material, transform};
use crate::assets::Assets;
use crate::decode::Fields;
use crate::decode::values::{boolean, choice, string};
use crate::description::{Geometry, MeshNormals};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use crate::source::Place;
use glint_core::geometry::CsgOperation;
use glint_core::math::Transform;
use glint_core::math::motion::ObjectMotion;
use std::sync::LazyLock;

/// Which material an object names.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialRef {
    /// None given: the default material (or a mesh file's own materials).
    Default,
    /// `material = "name"`: one of `[materials]`, or a ready material.
    Named { name: String, span: Span },
    /// `material = { ... }`: a material of its own.
    Inline(Box<material::MaterialDto>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ObjectDto {
    pub name: String,
    /// The geometry and its placement in the world; `None` when it had errors, in which
    /// case the material is still checked.
    pub geometry: Option<(Geometry, Transform)>,
    pub material: MaterialRef,
    pub casts_shadow: bool,
    /// How it moves while the shutter is open (from `[animation]`), where it does.
    pub motion: Option<ObjectMotion>,
    /// Its table in the file.
    pub place: Place,
}

/// What `type` may name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Shape(ShapeKind),
    Mesh,
    Csg,
    Group,
}

fn kinds() -> Vec<(&'static str, Kind)> {
    let mut kinds: Vec<(&'static str, Kind)> =
        ShapeKind::ALL.iter().map(|kind| (kind.name(), Kind::Shape(*kind))).collect();
    kinds.extend([("mesh", Kind::Mesh), ("csg", Kind::Csg), ("group", Kind::Group)]);
    kinds
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Shape(shape) => shape.name(),
            Kind::Mesh => "mesh",
            Kind::Csg => "csg",
            Kind::Group => "group",
        }
    }

    fn keys(self) -> &'static [&'static str] {
        match self {
            Kind::Shape(shape) => shape.keys(),
            Kind::Mesh => &["file", "smooth"],
            Kind::Csg => &["operation", "objects"],
            Kind::Group => &["objects"],
        }
    }
}

/// Every kind's own keys, sorted: one kind's key on another gets "does not apply", not
/// "unknown". Made once, not for each object: in a scene of many objects, making and sorting
/// it again for each was a large part of the loading (docs/performance.md).
static ALL_KIND_KEYS: LazyLock<Vec<&'static str>> = LazyLock::new(all_kind_keys);

fn all_kind_keys() -> Vec<&'static str> {
    let mut keys: Vec<&'static str> = kinds().iter().flat_map(|(_, kind)| kind.keys().iter().copied()).collect();
    keys.sort_unstable();
    keys.dedup();
    keys
}

const OPERATIONS: [(&str, CsgOperation); 3] = [
    ("union", CsgOperation::Union),
    ("intersection", CsgOperation::Intersection),
    ("difference", CsgOperation::Difference),
];

/// Decodes one `[[object]]` table; a group adds each of its members.
pub fn decode(
    node: &Node,
    index: usize,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
    objects: &mut Vec<ObjectDto>,
) {
    decode_object(node, format!("object {}", index + 1), None, assets, diagnostics, objects);
}

/// What a group passes to its members: its placement, its material (for members without
/// one of their own), its name.
struct Inherited<'a> {
    world_from_group: Transform,
    material: &'a MaterialRef,
    name: &'a str,
}

fn decode_object(
    node: &Node,
    context: String,
    group: Option<&Inherited>,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
    objects: &mut Vec<ObjectDto>,
) {
    let Some(mut fields) = Fields::of(node, context.clone(), diagnostics) else { return };
    let kind = fields.required("type", diagnostics).and_then(|n| choice(n, &kinds(), diagnostics));
    let name = fields.optional("name").and_then(|n| string(n, diagnostics)).map(str::to_string);
    let casts_shadow = fields.optional("shadow").map_or(Some(true), |n| boolean(n, diagnostics));
    let material = match fields.optional("material") {
        None => Some(group.map_or(MaterialRef::Default, |group| group.material.clone())),
        Some(n) => decode_material_ref(n, &context, diagnostics),
    };
    let user = fields.optional("transform").map_or(Some(Transform::IDENTITY), |n| transform::decode(n, diagnostics));
    let kind_name = kind.map_or("object", Kind::name);
    let name = name.unwrap_or_else(|| format!("{kind_name} {}", context.rsplit(' ').next().unwrap_or("")));
    let name = match group {
        Some(group) => format!("{}/{name}", group.name),
        None => name,
    };
    let world_from_group = group.map_or(Transform::IDENTITY, |group| group.world_from_group);

    if kind == Some(Kind::Group) {
        fields.ignore(&ALL_KIND_KEYS.iter().copied().filter(|key| *key != "objects").collect::<Vec<_>>());
        let members = fields.required("objects", diagnostics);
        report_foreign_keys(&mut fields, Kind::Group, node, diagnostics);
        fields.finish(diagnostics);
        let (Some(members), Some(user), Some(material)) = (members, user, material) else { return };
        let inherited = Inherited { world_from_group: user.then(&world_from_group), material: &material, name: &name };
        for (position, member) in list(members, "a group's `objects`", diagnostics).iter().enumerate() {
            decode_object(
                member,
                format!("{context}, member {}", position + 1),
                Some(&inherited),
                assets,
                diagnostics,
                objects,
            );
        }
        return;
    }

    let geometry = kind.and_then(|kind| decode_geometry(kind, &mut fields, &context, node, assets, diagnostics));
    fields.finish(diagnostics);
    let (Some(material), Some(casts_shadow)) = (material, casts_shadow) else { return };
    let geometry = geometry
        .zip(user)
        .map(|((geometry, placement), user)| (geometry, placement.then(&user).then(&world_from_group)));
    let place = diagnostics.place(node.span.clone());
    objects.push(ObjectDto { name, geometry, material, casts_shadow, motion: None, place });
}

fn decode_material_ref(node: &Node, context: &str, diagnostics: &mut Diagnostics) -> Option<MaterialRef> {
    match &node.value {
        Value::String(name) => Some(MaterialRef::Named { name: name.clone(), span: node.span.clone() }),
        Value::Table(_) => material::decode(node, &format!("the material of {context}"), diagnostics)
            .map(|dto| MaterialRef::Inline(Box::new(dto))),
        other => {
            diagnostics.error(node.span.clone(), format!("expected a material name or table, found {}", other.kind()));
            None
        }
    }
}

/// A shape, mesh or CSG (not a group), with the transform placing it before `transform`.
fn decode_geometry(
    kind: Kind,
    fields: &mut Fields,
    context: &str,
    node: &Node,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
) -> Option<(Geometry, Transform)> {
    let geometry = match kind {
        Kind::Shape(shape) => {
            shapes::decode(shape, fields, diagnostics).map(|(shape, at)| (Geometry::Shape(shape), at))
        }
        Kind::Mesh => {
            let file = fields.required("file", diagnostics);
            let smooth = fields.optional("smooth").map_or(Some(true), |n| boolean(n, diagnostics));
            let path = file.and_then(|n| string(n, diagnostics).map(|path| (path.to_string(), n.span.clone())));
            path.zip(smooth).map(|((file, span), smooth)| {
                let normals = if smooth { MeshNormals::Smooth } else { MeshNormals::Flat };
                let place = diagnostics.place(span);
                let asset = assets.file(&file, Some(place.clone()));
                (Geometry::Mesh { asset, normals, place }, Transform::IDENTITY)
            })
        }
        Kind::Csg => decode_csg(fields, context, assets, diagnostics).map(|csg| (csg, Transform::IDENTITY)),
        Kind::Group => None,
    };
    report_foreign_keys(fields, kind, node, diagnostics);
    geometry
}

fn decode_csg(
    fields: &mut Fields,
    context: &str,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
) -> Option<Geometry> {
    let operation = fields.required("operation", diagnostics).and_then(|n| choice(n, &OPERATIONS, diagnostics));
    let parts_node = fields.required("objects", diagnostics)?;
    let members = list(parts_node, "a CSG's `objects`", diagnostics);
    if members.len() < 2 {
        diagnostics.error(
            parts_node.span.clone(),
            format!("a CSG combines at least two objects, this one has {}", members.len()),
        );
        return None;
    }
    let mut parts = Vec::new();
    let mut all_ok = true;
    for (position, member) in members.iter().enumerate() {
        match decode_part(member, format!("part {} of {context}", position + 1), assets, diagnostics) {
            Some(part) => parts.push(part),
            None => all_ok = false,
        }
    }
    (all_ok).then_some(Geometry::Csg { operation: operation?, parts, place: diagnostics.place(fields.anchor()) })
}

/// A CSG part: a shape, mesh or CSG with its `transform`; it takes the CSG's material.
fn decode_part(
    node: &Node,
    context: String,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
) -> Option<(Geometry, Transform)> {
    let mut fields = Fields::of(node, context.clone(), diagnostics)?;
    let kind = fields.required("type", diagnostics).and_then(|n| choice(n, &kinds(), diagnostics));
    for key in ["material", "shadow", "name"] {
        if let Some(value) = fields.optional(key) {
            diagnostics
                .error(value.span.clone(), format!("a CSG part has no `{key}` of its own"))
                .set_help("the CSG is one object: give it the `material`, `shadow` and `name`");
        }
    }
    let user = fields.optional("transform").map_or(Some(Transform::IDENTITY), |n| transform::decode(n, diagnostics));
    let geometry = match kind {
        Some(Kind::Group) => {
            diagnostics.error(node.span.clone(), "a CSG part cannot be a group").set_help("use a union instead");
            None
        }
        Some(kind) => decode_geometry(kind, &mut fields, &context, node, assets, diagnostics),
        None => None,
    };
    fields.finish(diagnostics);
    geometry.zip(user).map(|((geometry, placement), user)| (geometry, placement.then(&user)))
}

/// The tables of an array.
fn list<'doc>(node: &'doc Node, what: &str, diagnostics: &mut Diagnostics) -> Vec<&'doc Node> {
    match &node.value {
        Value::Array(items) => items.iter().collect(),
        other => {
            diagnostics.error(node.span.clone(), format!("{what} must be an array of tables, not {}", other.kind()));
            Vec::new()
        }
    }
}

/// Keys that belong to other kinds: "`radius` does not apply to a plane".
fn report_foreign_keys(fields: &mut Fields, kind: Kind, node: &Node, diagnostics: &mut Diagnostics) {
    let Value::Table(entries) = &node.value else { return };
    let all = ALL_KIND_KEYS.as_slice();
    let (own, kind_name) = (kind.keys(), kind.name());
    for entry in entries {
        // The kind's own few keys first: most keys are among them.
        if !own.contains(&entry.key.as_str()) && all.contains(&entry.key.as_str()) {
            diagnostics
                .error(entry.key_span.clone(), format!("`{}` does not apply to a {kind_name}", entry.key))
                .set_help(format!("a {kind_name} takes {}", crate::suggest::quoted_list(own)));
        }
    }
    fields.ignore(all);
}
