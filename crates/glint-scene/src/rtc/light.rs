//! `- add: light`: the book's point light, at a position with an intensity (chapter 6),
//! constant with distance and with no ambient of its own.

use crate::decode::Fields;
use crate::decode::values::{color, vec3};
use crate::diagnostic::Diagnostics;
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::math::Color;

pub const KEYS: [&str; 2] = ["at", "intensity"];

pub fn decode(fields: &mut Fields, diagnostics: &mut Diagnostics) -> Option<Light> {
    let at = fields.required("at", diagnostics).and_then(|n| vec3(n, diagnostics));
    let intensity = fields.required("intensity", diagnostics).and_then(|n| color(n, diagnostics));
    Some(Light::Point(PointLight {
        position: at?,
        color: intensity?,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }))
}
