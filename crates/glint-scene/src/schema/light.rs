//! `[[light]]`: point, directional and spot lights, and the area lights of `area_light.rs`.

use super::area_light::{self, AreaShape, Emission};
use crate::decode::Fields;
use crate::decode::values::{Bound, choice, color, direction, number_in, vec3};
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use glint_core::light::{DirectionalLight, Falloff, Light, PointLight, SpotLight};
use glint_core::math::Color;

#[derive(Clone, Copy)]
enum Kind {
    Point,
    Directional,
    Spot,
    Area(AreaShape),
}

const KINDS: [(&str, Kind); 6] = [
    ("point", Kind::Point),
    ("directional", Kind::Directional),
    ("spot", Kind::Spot),
    ("rect", Kind::Area(AreaShape::Rect)),
    ("disk", Kind::Area(AreaShape::Disk)),
    ("sphere", Kind::Area(AreaShape::Sphere)),
];

/// The keys only area lights have: ignored by the others, which report none of them.
const AREA_KEYS: [&str; 7] = ["u", "v", "radius", "normal", "samples", "jitter", "adaptive"];
const FALLOFFS: [(&str, Falloff); 2] = [("none", Falloff::None), ("inverse_square", Falloff::InverseSquare)];

pub fn decode(node: &Node, index: usize, diagnostics: &mut Diagnostics) -> Option<Light> {
    let mut fields = Fields::of(node, format!("light {}", index + 1), diagnostics)?;
    let kind = match fields.optional("type") {
        Some(n) => choice(n, &KINDS, diagnostics)?,
        None => Kind::Point,
    };
    let light_color = fields.optional("color").map_or(Some(Color::WHITE), |n| color(n, diagnostics));
    let intensity = fields
        .optional("intensity")
        .map_or(Some(1.0), |n| number_in(n, Bound::Inclusive(0.0), Bound::None, diagnostics));
    let ambient = fields.optional("ambient").map_or(Some(Color::BLACK), |n| color(n, diagnostics));
    let light = match kind {
        Kind::Point => {
            fields.ignore(&["direction", "look_at", "inner_angle", "outer_angle"]);
            fields.ignore(&AREA_KEYS);
            let position = fields.required("position", diagnostics).and_then(|n| vec3(n, diagnostics));
            let falloff = decode_falloff(&mut fields, diagnostics);
            Light::Point(PointLight {
                position: position?,
                color: light_color?,
                intensity: intensity?,
                falloff: falloff?,
                ambient: ambient?,
            })
        }
        Kind::Directional => {
            fields.ignore(&["position", "look_at", "inner_angle", "outer_angle", "falloff"]);
            fields.ignore(&AREA_KEYS);
            let direction = fields.required("direction", diagnostics).and_then(|n| direction(n, diagnostics));
            Light::Directional(DirectionalLight {
                direction: direction?,
                color: light_color?,
                intensity: intensity?,
                ambient: ambient?,
            })
        }
        Kind::Spot => {
            fields.ignore(&AREA_KEYS);
            decode_spot(&mut fields, diagnostics, light_color?, intensity?, ambient?)?
        }
        Kind::Area(shape) => {
            let falloff = decode_falloff(&mut fields, diagnostics);
            let emission =
                Emission { color: light_color?, intensity: intensity?, falloff: falloff?, ambient: ambient? };
            area_light::decode(shape, &mut fields, emission, diagnostics)?
        }
    };
    fields.finish(diagnostics);
    Some(light)
}

fn decode_falloff(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<Falloff> {
    fields.optional("falloff").map_or(Some(Falloff::None), |n| choice(n, &FALLOFFS, diagnostics))
}

fn decode_spot(
    fields: &mut Fields,
    diagnostics: &mut Diagnostics,
    color: Color,
    intensity: f32,
    ambient: Color,
) -> Option<Light> {
    let position = fields.required("position", diagnostics).and_then(|n| vec3(n, diagnostics));
    let look_at = fields.optional("look_at");
    let given_direction = fields.optional("direction");
    let axis = match (look_at, given_direction, position) {
        (Some(target), None, Some(position)) => {
            let target = vec3(target, diagnostics)?;
            let axis = (target - position).try_normalize();
            if axis.is_none() {
                diagnostics.error(fields.anchor(), "the spot light looks at its own position");
            }
            axis
        }
        (None, Some(given), _) => direction(given, diagnostics),
        (Some(_), Some(given), _) => {
            diagnostics.error(given.span.clone(), "a spot light has either `look_at` or `direction`, not both");
            None
        }
        (None, None, _) => {
            diagnostics.error(fields.anchor(), format!("{} is missing `look_at` (or `direction`)", fields.context()));
            None
        }
        (Some(_), None, None) => None,
    };
    let angle = |fields: &mut Fields, key, default: f32, diagnostics: &mut Diagnostics| {
        fields
            .optional(key)
            .map_or(Some(default), |n| number_in(n, Bound::Exclusive(0.0), Bound::Inclusive(90.0), diagnostics))
    };
    let inner = angle(fields, "inner_angle", 20.0, diagnostics);
    let outer_node = fields.optional("outer_angle");
    let outer =
        outer_node.map_or(Some(30.0), |n| number_in(n, Bound::Exclusive(0.0), Bound::Inclusive(90.0), diagnostics));
    let falloff = decode_falloff(fields, diagnostics);
    let (inner, outer) = (inner?, outer?);
    if inner > outer {
        let span = outer_node.map_or(fields.anchor(), |n| n.span.clone());
        diagnostics
            .error(span, format!("the outer angle ({outer}) is smaller than the inner angle ({inner})"))
            .set_help("the light fades from the inner cone out to the outer cone, so outer_angle >= inner_angle");
        return None;
    }
    Some(Light::Spot(SpotLight {
        position: position?,
        direction: axis?,
        cos_inner: inner.to_radians().cos(),
        cos_outer: outer.to_radians().cos(),
        color,
        intensity,
        falloff: falloff?,
        ambient,
    }))
}
