//! `[[light]]` of `type = "rect"`, `"disk"` or `"sphere"`: lights sampled over an area, with
//! the keys they share (`samples`, `jitter`, `adaptive`).

use crate::decode::Fields;
use crate::decode::values::{Bound, boolean, direction, integer_in, number_in, vec3};
use crate::diagnostic::Diagnostics;
use crate::document::Value;
use glint_core::light::{AreaSampling, DiskLight, Falloff, Light, MAX_AREA_SAMPLES_PER_AXIS, RectLight, SphereLight};
use glint_core::math::Color;

/// The area lights' shapes.
#[derive(Clone, Copy)]
pub enum AreaShape {
    Rect,
    Disk,
    Sphere,
}

/// The deepest `adaptive` level: POV-Ray's `adaptive 6` already asks for a grid of 65 x 65.
const MAX_ADAPTIVE_LEVEL: i64 = 6;

/// What every light has, read before its kind's own keys.
pub struct Emission {
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
}

/// Keys of the other kinds of light, known so that they are not reported as unknown here.
const POINT_AND_SPOT_KEYS: [&str; 4] = ["direction", "look_at", "inner_angle", "outer_angle"];

pub fn decode(
    shape: AreaShape,
    fields: &mut Fields,
    emission: Emission,
    diagnostics: &mut Diagnostics,
) -> Option<Light> {
    let position = fields.required("position", diagnostics).and_then(|n| vec3(n, diagnostics));
    let sampling = decode_sampling(fields, diagnostics);
    let Emission { color, intensity, falloff, ambient } = emission;
    match shape {
        AreaShape::Rect => {
            fields.ignore(&POINT_AND_SPOT_KEYS);
            fields.ignore(&["radius", "normal"]);
            let u = fields.required("u", diagnostics).and_then(|n| vec3(n, diagnostics));
            let v_node = fields.required("v", diagnostics);
            let v = v_node.and_then(|n| vec3(n, diagnostics));
            let (u, v) = (u?, v?);
            if u.cross(v).length_squared() == 0.0 {
                let span = v_node.map_or(fields.anchor(), |n| n.span.clone());
                diagnostics
                    .error(span, "the rect light's edges `u` and `v` are parallel (or one is zero)")
                    .set_help("`u` and `v` are the rectangle's two edge vectors, e.g. u = [2, 0, 0], v = [0, 0, 2]");
                return None;
            }
            Some(Light::Rect(RectLight {
                position: position?,
                u,
                v,
                color,
                intensity,
                falloff,
                ambient,
                sampling: sampling?,
            }))
        }
        AreaShape::Disk => {
            fields.ignore(&["direction", "inner_angle", "outer_angle", "u", "v"]);
            let radius = decode_radius(fields, diagnostics);
            let normal = decode_facing(fields, position, diagnostics);
            Some(Light::Disk(DiskLight {
                position: position?,
                normal: normal?,
                radius: radius?,
                color,
                intensity,
                falloff,
                ambient,
                sampling: sampling?,
            }))
        }
        AreaShape::Sphere => {
            fields.ignore(&POINT_AND_SPOT_KEYS);
            fields.ignore(&["normal", "u", "v"]);
            let radius = decode_radius(fields, diagnostics);
            Some(Light::Sphere(SphereLight {
                position: position?,
                radius: radius?,
                color,
                intensity,
                falloff,
                ambient,
                sampling: sampling?,
            }))
        }
    }
}

fn decode_radius(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<f32> {
    fields.required("radius", diagnostics).and_then(|n| number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics))
}

/// A disk's unit normal: `normal` as given, or towards the point `look_at` it faces.
fn decode_facing(
    fields: &mut Fields,
    position: Option<glint_core::math::Vec3A>,
    diagnostics: &mut Diagnostics,
) -> Option<glint_core::math::Vec3A> {
    match (fields.optional("normal"), fields.optional("look_at")) {
        (Some(normal), None) => direction(normal, diagnostics),
        (None, Some(target)) => {
            let target = vec3(target, diagnostics)?;
            let normal = (target - position?).try_normalize();
            if normal.is_none() {
                diagnostics.error(fields.anchor(), "the disk light looks at its own position");
            }
            normal
        }
        (Some(_), Some(target)) => {
            diagnostics.error(target.span.clone(), "a disk light has either `normal` or `look_at`, not both");
            None
        }
        (None, None) => {
            diagnostics.error(fields.anchor(), format!("{} is missing `normal` (or `look_at`)", fields.context()));
            None
        }
    }
}

/// `samples` (N for N x N strata, default 4), `jitter` (default true) and `adaptive` (a level,
/// or `true` for POV-Ray's usual `adaptive 1`).
fn decode_sampling(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<AreaSampling> {
    let samples = fields.optional("samples").map_or(Some(4), |n| {
        integer_in(n, 1, i64::from(MAX_AREA_SAMPLES_PER_AXIS), diagnostics).map(|value| value as u32)
    });
    let jitter = fields.optional("jitter").map_or(Some(true), |n| boolean(n, diagnostics));
    let adaptive = match fields.optional("adaptive") {
        None => Some(None),
        Some(node) => match node.value {
            Value::Bool(true) => Some(Some(1)),
            Value::Bool(false) => Some(None),
            _ => integer_in(node, 0, MAX_ADAPTIVE_LEVEL, diagnostics).map(|level| Some(level as u32)),
        },
    };
    Some(AreaSampling { samples_per_axis: samples?, jitter: jitter?, adaptive: adaptive? })
}
