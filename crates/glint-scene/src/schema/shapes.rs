//! The keys of each shape, decoded into a core shape and the transform that places it
//! before the object's own `transform` steps.

use crate::decode::Fields;
use crate::decode::values::{Bound, boolean, direction, number_in, vec2, vec3};
use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use glint_core::geometry::{AxisBox, Capsule, Cone, Cylinder, Disk, Plane, Quad, Shape, Sphere, Torus, Triangle};
use glint_core::math::{Transform, Vec3A};

/// Every analytic shape glint reads (meshes, CSG and groups are decoded in object.rs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShapeKind {
    Sphere,
    Plane,
    Box,
    Triangle,
    Cylinder,
    Cone,
    Disk,
    Quad,
    Capsule,
    Torus,
}

impl ShapeKind {
    pub const ALL: [ShapeKind; 10] = [
        ShapeKind::Sphere,
        ShapeKind::Plane,
        ShapeKind::Box,
        ShapeKind::Triangle,
        ShapeKind::Cylinder,
        ShapeKind::Cone,
        ShapeKind::Disk,
        ShapeKind::Quad,
        ShapeKind::Capsule,
        ShapeKind::Torus,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Plane => "plane",
            ShapeKind::Box => "box",
            ShapeKind::Triangle => "triangle",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::Cone => "cone",
            ShapeKind::Disk => "disk",
            ShapeKind::Quad => "quad",
            ShapeKind::Capsule => "capsule",
            ShapeKind::Torus => "torus",
        }
    }

    /// The shape's own keys.
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            ShapeKind::Sphere => &["center", "radius"],
            ShapeKind::Plane => &["point", "normal"],
            ShapeKind::Box => &["min", "max"],
            ShapeKind::Triangle => &["vertices", "normals", "uvs"],
            ShapeKind::Cylinder => &["start", "end", "radius", "open"],
            ShapeKind::Cone => &["start", "start_radius", "end", "end_radius", "open"],
            ShapeKind::Disk => &["center", "normal", "radius", "inner_radius"],
            ShapeKind::Quad => &["corner", "edge_u", "edge_v"],
            ShapeKind::Capsule => &["start", "end", "radius"],
            ShapeKind::Torus => &["center", "axis", "major_radius", "minor_radius"],
        }
    }
}

fn positive(fields: &mut Fields, key: &'static str, default: f32, diagnostics: &mut Diagnostics) -> Option<f32> {
    fields.optional(key).map_or(Some(default), |n| number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics))
}

fn point(fields: &mut Fields, key: &'static str, default: Vec3A, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    fields.optional(key).map_or(Some(default), |n| vec3(n, diagnostics))
}

fn unit(fields: &mut Fields, key: &'static str, default: Vec3A, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    fields.optional(key).map_or(Some(default), |n| direction(n, diagnostics))
}

/// The shape and the transform that places it before the object's `transform`.
pub fn decode(kind: ShapeKind, fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<(Shape, Transform)> {
    let here = Transform::IDENTITY;
    match kind {
        ShapeKind::Sphere => {
            let center = point(fields, "center", Vec3A::ZERO, diagnostics);
            let radius = positive(fields, "radius", 1.0, diagnostics);
            Some((Shape::Sphere(Sphere::new(center?, radius?)), here))
        }
        ShapeKind::Plane => {
            let at = point(fields, "point", Vec3A::ZERO, diagnostics);
            let normal = unit(fields, "normal", Vec3A::Y, diagnostics);
            Some((Shape::Plane(Plane), y_to(normal?, at?)))
        }
        ShapeKind::Box => decode_box(fields, diagnostics),
        ShapeKind::Triangle => decode_triangle(fields, diagnostics).map(|t| (Shape::Triangle(t), here)),
        ShapeKind::Cylinder => {
            let (start, end) = (
                segment_end(fields, "start", Vec3A::ZERO, diagnostics),
                segment_end(fields, "end", Vec3A::Y, diagnostics),
            );
            let radius = positive(fields, "radius", 1.0, diagnostics);
            let open = fields.optional("open").map_or(Some(false), |n| boolean(n, diagnostics));
            let (placement, height) = along(start?, end?, fields, diagnostics)?;
            Some((Shape::Cylinder(Cylinder { radius: radius?, bottom: 0.0, top: height, capped: !open? }), placement))
        }
        ShapeKind::Cone => {
            let (start, end) = (
                segment_end(fields, "start", Vec3A::ZERO, diagnostics),
                segment_end(fields, "end", Vec3A::Y, diagnostics),
            );
            let non_negative = |fields: &mut Fields, key, default, diagnostics: &mut Diagnostics| {
                fields
                    .optional(key)
                    .map_or(Some(default), |n| number_in(n, Bound::Inclusive(0.0), Bound::None, diagnostics))
            };
            let start_radius = non_negative(fields, "start_radius", 1.0, diagnostics);
            let end_radius = non_negative(fields, "end_radius", 0.0, diagnostics);
            let open = fields.optional("open").map_or(Some(false), |n| boolean(n, diagnostics));
            let (placement, height) = along(start?, end?, fields, diagnostics)?;
            let (bottom_radius, top_radius) = (start_radius?, end_radius?);
            if bottom_radius == 0.0 && top_radius == 0.0 {
                diagnostics.error(fields.anchor(), "a cone needs a radius greater than 0 at one end at least");
                return None;
            }
            Some((Shape::Cone(Cone { bottom_radius, top_radius, height, capped: !open? }), placement))
        }
        ShapeKind::Disk => {
            let center = point(fields, "center", Vec3A::ZERO, diagnostics);
            let normal = unit(fields, "normal", Vec3A::Y, diagnostics);
            let radius = positive(fields, "radius", 1.0, diagnostics);
            let inner_node = fields.optional("inner_radius");
            let inner = inner_node.map_or(Some(0.0), |n| number_in(n, Bound::Inclusive(0.0), Bound::None, diagnostics));
            let (radius, inner_radius) = (radius?, inner?);
            if inner_radius >= radius {
                let span = inner_node.map_or(fields.anchor(), |n| n.span.clone());
                diagnostics.error(span, "a disk's inner radius must be smaller than its radius");
                return None;
            }
            Some((Shape::Disk(Disk { radius, inner_radius }), y_to(normal?, center?)))
        }
        ShapeKind::Quad => {
            let corner = point(fields, "corner", Vec3A::ZERO, diagnostics);
            let edge_u = point(fields, "edge_u", Vec3A::X, diagnostics);
            let edge_v = point(fields, "edge_v", Vec3A::Y, diagnostics);
            let quad = Quad { corner: corner?, edge_u: edge_u?, edge_v: edge_v? };
            if quad.edge_u.cross(quad.edge_v).length_squared() <= f32::MIN_POSITIVE {
                diagnostics.error(fields.anchor(), "a quad's edges must not be parallel (it would have no area)");
                return None;
            }
            Some((Shape::Quad(quad), here))
        }
        ShapeKind::Capsule => {
            let (start, end) = (
                segment_end(fields, "start", Vec3A::ZERO, diagnostics),
                segment_end(fields, "end", Vec3A::Y, diagnostics),
            );
            let radius = positive(fields, "radius", 0.5, diagnostics);
            let (start, end) = (start?, end?);
            // A capsule may be a ball (start at its end): then any axis will do.
            let axis = end - start;
            let placement =
                if axis.length_squared() > 0.0 { y_to(axis.normalize(), start) } else { Transform::translation(start) };
            Some((Shape::Capsule(Capsule { radius: radius?, length: axis.length() }), placement))
        }
        ShapeKind::Torus => {
            let center = point(fields, "center", Vec3A::ZERO, diagnostics);
            let axis = unit(fields, "axis", Vec3A::Y, diagnostics);
            let major = positive(fields, "major_radius", 1.0, diagnostics);
            let minor_node = fields.optional("minor_radius");
            let minor =
                minor_node.map_or(Some(0.25), |n| number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics));
            let (major_radius, minor_radius) = (major?, minor?);
            if minor_radius >= major_radius {
                let span = minor_node.map_or(fields.anchor(), |n| n.span.clone());
                diagnostics
                    .error(span, "a torus's minor radius must be smaller than its major radius")
                    .set_help("with a larger tube the torus would have no hole and intersect itself");
                return None;
            }
            Some((Shape::Torus(Torus { major_radius, minor_radius }), y_to(axis?, center?)))
        }
    }
}

fn segment_end(fields: &mut Fields, key: &'static str, default: Vec3A, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    point(fields, key, default, diagnostics)
}

/// The placement of a shape built along object-space y from `start` to `end`, and its length.
fn along(start: Vec3A, end: Vec3A, fields: &Fields, diagnostics: &mut Diagnostics) -> Option<(Transform, f32)> {
    let axis = end - start;
    let length = axis.length();
    if length <= 0.0 || length.is_nan() {
        diagnostics.error(fields.anchor(), format!("{} has its `start` and `end` in the same place", fields.context()));
        return None;
    }
    Some((y_to(axis / length, start), length))
}

/// Turns object space so +y points along `direction` (unit), then moves it to `origin`.
pub fn y_to(direction: Vec3A, origin: Vec3A) -> Transform {
    let cosine = direction.dot(Vec3A::Y);
    let rotation = if cosine > 1.0 - 1e-7 {
        Transform::IDENTITY
    } else if cosine < -1.0 + 1e-7 {
        Transform::rotation_x(std::f32::consts::PI)
    } else {
        Transform::rotation_axis(Vec3A::Y.cross(direction), cosine.clamp(-1.0, 1.0).acos())
    };
    rotation.then(&Transform::translation(origin))
}

fn decode_box(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<(Shape, Transform)> {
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
