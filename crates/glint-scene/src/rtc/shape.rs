//! The book's shapes, each in its own object space (chapters 5, 9, 12, 13, 15): the unit
//! sphere, the plane `y = 0`, the cube from -1 to 1, the unit cylinder and the double cone
//! around y, and OBJ files. A shape becomes one glint object or, for a cone through its
//! apex, two.

use crate::assets::Assets;
use crate::decode::Fields;
use crate::decode::values::{boolean, string};
use crate::description::{Geometry, MeshNormals};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use glint_core::geometry::{AxisBox, Cone, Cylinder, Plane, Shape, Sphere};
use glint_core::math::{Transform, Vec3A};

/// The shapes `add` may name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShapeKind {
    Sphere,
    Plane,
    Cube,
    Cylinder,
    Cone,
    Obj,
}

impl ShapeKind {
    pub const ALL: [ShapeKind; 6] =
        [ShapeKind::Sphere, ShapeKind::Plane, ShapeKind::Cube, ShapeKind::Cylinder, ShapeKind::Cone, ShapeKind::Obj];

    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Plane => "plane",
            ShapeKind::Cube => "cube",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::Cone => "cone",
            ShapeKind::Obj => "obj",
        }
    }

    /// The keys of this shape besides those of every object.
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            ShapeKind::Sphere | ShapeKind::Plane | ShapeKind::Cube => &[],
            ShapeKind::Cylinder | ShapeKind::Cone => &["min", "max", "closed"],
            ShapeKind::Obj => &["file"],
        }
    }
}

/// One glint object of a shape: its geometry, a name suffix when a shape has two, and where
/// it sits in the book's object space.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    pub suffix: Option<&'static str>,
    pub geometry: Geometry,
    pub object_from_part: Transform,
}

impl Part {
    fn whole(shape: Shape) -> Part {
        Part { suffix: None, geometry: Geometry::Shape(shape), object_from_part: Transform::IDENTITY }
    }
}

/// The parts of a shape item; `anchor` is where the item is reported (its `add`). An OBJ
/// file is named in `assets`.
pub fn decode(
    kind: ShapeKind,
    fields: &mut Fields,
    anchor: &Span,
    assets: &mut Assets,
    diagnostics: &mut Diagnostics,
) -> Option<Vec<Part>> {
    match kind {
        ShapeKind::Sphere => Some(vec![Part::whole(Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)))]),
        ShapeKind::Plane => Some(vec![Part::whole(Shape::Plane(Plane))]),
        ShapeKind::Cube => Some(vec![Part::whole(Shape::Box(AxisBox::new(-Vec3A::ONE, Vec3A::ONE)))]),
        ShapeKind::Cylinder => {
            let (min, max, closed) = extent(fields, diagnostics)?;
            // The book's cylinder is open and infinite both ways unless bounded (chapter 13).
            let (bottom, top) =
                (min.map_or(f32::NEG_INFINITY, |(value, _)| value), max.map_or(f32::INFINITY, |(v, _)| v));
            Some(vec![Part::whole(Shape::Cylinder(Cylinder { radius: 1.0, bottom, top, capped: closed }))])
        }
        ShapeKind::Cone => {
            let (min, max, closed) = extent(fields, diagnostics)?;
            cone(min, max, closed, anchor, diagnostics)
        }
        ShapeKind::Obj => {
            let file = fields.required("file", diagnostics)?;
            let path = string(file, diagnostics)?;
            let place = diagnostics.place(file.span.clone());
            let asset = assets.file(path, Some(place.clone()));
            let geometry = Geometry::Mesh { asset, normals: MeshNormals::FromFile, place };
            Some(vec![Part { suffix: None, geometry, object_from_part: Transform::IDENTITY }])
        }
    }
}

/// `min`, `max` (each with its place) and `closed`, with `min` below `max`.
type Extent = (Option<(f32, Span)>, Option<(f32, Span)>, bool);

fn extent(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<Extent> {
    let min = fields.optional("min").map(|n| (end(n, diagnostics), n.span.clone()));
    let max = fields.optional("max").map(|n| (end(n, diagnostics), n.span.clone()));
    let closed = fields.optional("closed").map_or(Some(false), |n| boolean(n, diagnostics));
    let min = match min {
        Some((value, span)) => Some((value?, span)),
        None => None,
    };
    let max = match max {
        Some((value, span)) => Some((value?, span)),
        None => None,
    };
    if let (Some((low, _)), Some((high, span))) = (&min, &max)
        && low >= high
    {
        diagnostics
            .error(span.clone(), format!("`max` ({high}) must be greater than `min` ({low})"))
            .set_label("not above `min`");
        return None;
    }
    Some((min, max, closed?))
}

/// A `min` or `max`: a number, `.inf` and `-.inf` included.
fn end(node: &Node, diagnostics: &mut Diagnostics) -> Option<f32> {
    let value = match node.value {
        Value::Integer(integer) => integer as f64,
        Value::Float(float) => float,
        _ => {
            diagnostics
                .error(node.span.clone(), format!("expected a number, found {}", node.value.kind()))
                .set_label("expected a number, or .inf or -.inf");
            return None;
        }
    };
    if value.is_nan() || (value.is_finite() && value.abs() > f64::from(f32::MAX)) {
        diagnostics.error(node.span.clone(), "number out of range").set_label("not a number a scene can use");
        return None;
    }
    Some(value as f32)
}

/// The book's double cone `x^2 + z^2 = y^2` between `min` and `max` (chapter 13) as glint
/// cones, which run from radius `bottom_radius` at `y = 0` to `top_radius` at `y = height`:
/// a segment `[y0, y1]` on one side of the apex has radii `|y0|` and `|y1|` and is shifted
/// by `y0`; one through the apex is two, meeting there.
fn cone(
    min: Option<(f32, Span)>,
    max: Option<(f32, Span)>,
    closed: bool,
    anchor: &Span,
    diagnostics: &mut Diagnostics,
) -> Option<Vec<Part>> {
    const MESSAGE: &str = "glint draws finite cones: give min and max";
    const HELP: &str = "the book's cone is infinite both ways unless `min` and `max` bound it";
    let mut missing = Vec::new();
    let mut ok = true;
    for (end, key) in [(&min, "min"), (&max, "max")] {
        match end {
            Some((value, _)) if value.is_finite() => {}
            Some((_, span)) => {
                diagnostics.error(span.clone(), MESSAGE).set_label(format!("`{key}` is infinite")).set_help(HELP);
                ok = false;
            }
            None => missing.push(format!("`{key}`")),
        }
    }
    if !missing.is_empty() {
        diagnostics.error(anchor.clone(), MESSAGE).set_label(format!("no {}", missing.join(" or "))).set_help(HELP);
        return None;
    }
    let (Some((low, _)), Some((high, _)), true) = (min, max, ok) else { return None };
    let segment = |suffix, y0: f32, y1: f32| Part {
        suffix,
        geometry: Geometry::Shape(Shape::Cone(Cone {
            bottom_radius: y0.abs(),
            top_radius: y1.abs(),
            height: y1 - y0,
            capped: closed,
        })),
        object_from_part: Transform::translation(Vec3A::new(0.0, y0, 0.0)),
    };
    if low < 0.0 && high > 0.0 {
        Some(vec![segment(Some("lower"), low, 0.0), segment(Some("upper"), 0.0, high)])
    } else {
        Some(vec![segment(None, low, high)])
    }
}
