//! `[[object]]`: a shape, where it is, and what it is made of.

use super::{material, transform};
use crate::decode::Fields;
use crate::decode::values::{Bound, boolean, choice, direction, number_in, string, vec2, vec3};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use glint_core::geometry::{AxisBox, Plane, Shape, Sphere, Triangle};
use glint_core::math::{Transform, Vec3A};

/// Which material an object names.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialRef {
    /// None given: the default material.
    Default,
    /// `material = "name"`: one of `[materials]`, or a ready material.
    Named { name: String, span: Span },
    /// `material = { ... }`: a material of its own.
    Inline(Box<material::MaterialDto>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ObjectDto {
    pub name: String,
    /// The shape and its placement in the world (its own placement, such as a plane's
    /// normal and point, then the `transform` steps); `None` when they had errors, in which
    /// case the material is still checked.
    pub geometry: Option<(Shape, Transform)>,
    pub material: MaterialRef,
    pub casts_shadow: bool,
}

#[derive(Clone, Copy)]
enum Kind {
    Sphere,
    Plane,
    Box,
    Triangle,
}

const KINDS: [(&str, Kind); 4] =
    [("sphere", Kind::Sphere), ("plane", Kind::Plane), ("box", Kind::Box), ("triangle", Kind::Triangle)];

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Sphere => "sphere",
            Kind::Plane => "plane",
            Kind::Box => "box",
            Kind::Triangle => "triangle",
        }
    }

    /// The shape's own keys.
    fn keys(self) -> &'static [&'static str] {
        match self {
            Kind::Sphere => &["center", "radius"],
            Kind::Plane => &["point", "normal"],
            Kind::Box => &["min", "max"],
            Kind::Triangle => &["vertices", "normals", "uvs"],
        }
    }
}

/// Keys of each shape, so that one shape's keys are not reported as unknown on another
/// with a misleading suggestion; they get "does not apply" instead.
const SHAPE_KEYS: [&str; 9] = ["center", "radius", "point", "normal", "min", "max", "vertices", "normals", "uvs"];

pub fn decode(node: &Node, index: usize, diagnostics: &mut Diagnostics) -> Option<ObjectDto> {
    let mut fields = Fields::of(node, format!("object {}", index + 1), diagnostics)?;
    let kind = fields.required("type", diagnostics).and_then(|n| choice(n, &KINDS, diagnostics));
    let name = fields.optional("name").and_then(|n| string(n, diagnostics)).map(str::to_string);
    let casts_shadow = fields.optional("shadow").map_or(Some(true), |n| boolean(n, diagnostics));
    let material = match fields.optional("material") {
        None => Some(MaterialRef::Default),
        Some(n) => match &n.value {
            Value::String(name) => Some(MaterialRef::Named { name: name.clone(), span: n.span.clone() }),
            Value::Table(_) => {
                let context = format!("the material of object {}", index + 1);
                material::decode(n, &context, diagnostics).map(|dto| MaterialRef::Inline(Box::new(dto)))
            }
            other => {
                diagnostics.error(n.span.clone(), format!("expected a material name or table, found {}", other.kind()));
                None
            }
        },
    };
    let user_transform =
        fields.optional("transform").map_or(Some(Transform::IDENTITY), |n| transform::decode(n, diagnostics));

    let geometry = match kind {
        Some(kind) => {
            let shape = decode_shape(kind, &mut fields, diagnostics);
            report_foreign_keys(&mut fields, kind, node, diagnostics);
            shape.zip(user_transform).map(|((shape, placement), user)| (shape, placement.then(&user)))
        }
        None => {
            fields.ignore(&SHAPE_KEYS);
            None
        }
    };
    fields.finish(diagnostics);
    let kind_name = kind.map_or("object", Kind::name);
    Some(ObjectDto {
        name: name.unwrap_or_else(|| format!("{kind_name} {}", index + 1)),
        geometry,
        material: material?,
        casts_shadow: casts_shadow?,
    })
}

/// The shape and the transform that places it before the user's `transform`.
fn decode_shape(kind: Kind, fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<(Shape, Transform)> {
    match kind {
        Kind::Sphere => {
            let center = fields.optional("center").map_or(Some(Vec3A::ZERO), |n| vec3(n, diagnostics));
            let radius = fields
                .optional("radius")
                .map_or(Some(1.0), |n| number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics));
            Some((Shape::Sphere(Sphere::new(center?, radius?)), Transform::IDENTITY))
        }
        Kind::Plane => {
            let point = fields.optional("point").map_or(Some(Vec3A::ZERO), |n| vec3(n, diagnostics));
            let normal = fields.optional("normal").map_or(Some(Vec3A::Y), |n| direction(n, diagnostics));
            Some((Shape::Plane(Plane), plane_placement(normal?, point?)))
        }
        Kind::Box => {
            let min_node = fields.optional("min");
            let min = min_node.map_or(Some(Vec3A::splat(-1.0)), |n| vec3(n, diagnostics));
            let max_node = fields.optional("max");
            let max = max_node.map_or(Some(Vec3A::splat(1.0)), |n| vec3(n, diagnostics));
            let (min, max) = (min?, max?);
            if !max.cmpgt(min).all() {
                let span = max_node.or(min_node).map_or(fields.anchor(), |n| n.span.clone());
                diagnostics.error(span, "a box needs `max` greater than `min` on every axis").set_label(format!(
                    "min = {:?}, max = {:?}",
                    min.to_array(),
                    max.to_array()
                ));
                return None;
            }
            Some((Shape::Box(AxisBox::new(min, max)), Transform::IDENTITY))
        }
        Kind::Triangle => {
            decode_triangle(fields, diagnostics).map(|triangle| (Shape::Triangle(triangle), Transform::IDENTITY))
        }
    }
}

fn decode_triangle(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<Triangle> {
    let vertices_node = fields.required("vertices", diagnostics);
    let vertices = vertices_node.and_then(|n| three(n, "vertices", diagnostics, vec3));
    let normals = match fields.optional("normals") {
        None => Some(None),
        Some(n) => three(n, "normals", diagnostics, direction).map(Some),
    };
    let uvs = match fields.optional("uvs") {
        None => Some(None),
        Some(n) => three(n, "uvs", diagnostics, vec2).map(Some),
    };
    let triangle = Triangle { vertices: vertices?, normals: normals?, uvs: uvs? };
    if triangle.doubled_area() <= f32::MIN_POSITIVE {
        if let Some(node) = vertices_node {
            diagnostics.error(node.span.clone(), "the triangle has no area").set_label("its vertices are on one line");
        }
        return None;
    }
    Some(triangle)
}

/// Exactly three items read by `read`.
fn three<T: Copy + Default>(
    node: &Node,
    what: &str,
    diagnostics: &mut Diagnostics,
    read: fn(&Node, &mut Diagnostics) -> Option<T>,
) -> Option<[T; 3]> {
    match &node.value {
        Value::Array(items) if items.len() == 3 => {
            let read_items: Vec<Option<T>> = items.iter().map(|item| read(item, diagnostics)).collect();
            let mut result = [T::default(); 3];
            for (slot, item) in result.iter_mut().zip(read_items) {
                *slot = item?;
            }
            Some(result)
        }
        _ => {
            diagnostics.error(node.span.clone(), format!("a triangle has exactly three {what}"));
            None
        }
    }
}

/// Turns the object-space plane `y = 0` so its normal is `normal`, then moves it to `point`.
fn plane_placement(normal: Vec3A, point: Vec3A) -> Transform {
    let rotation = if normal.dot(Vec3A::Y) > 1.0 - 1e-7 {
        Transform::IDENTITY
    } else if normal.dot(Vec3A::Y) < -1.0 + 1e-7 {
        Transform::rotation_x(std::f32::consts::PI)
    } else {
        let axis = Vec3A::Y.cross(normal);
        Transform::rotation_axis(axis, normal.dot(Vec3A::Y).clamp(-1.0, 1.0).acos())
    };
    rotation.then(&Transform::translation(point))
}

/// Keys that belong to other shapes: "`radius` does not apply to a plane".
fn report_foreign_keys(fields: &mut Fields, kind: Kind, node: &Node, diagnostics: &mut Diagnostics) {
    let Value::Table(entries) = &node.value else { return };
    let (own, kind_name) = (kind.keys(), kind.name());
    for entry in entries {
        if SHAPE_KEYS.contains(&entry.key.as_str()) && !own.contains(&entry.key.as_str()) {
            diagnostics
                .error(entry.key_span.clone(), format!("`{}` does not apply to a {kind_name}", entry.key))
                .set_help(format!("a {kind_name} takes {}", crate::suggest::quoted_list(own)));
        }
    }
    fields.ignore(&SHAPE_KEYS);
}
