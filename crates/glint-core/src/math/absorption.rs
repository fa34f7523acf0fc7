//! Absorption (temporary; replaced by the full module).
use crate::math::Color;

pub fn beer_lambert(color: Color, distance: f32, length: f32) -> Color {
    if length <= 0.0 {
        return Color::WHITE;
    }
    let c = color.to_array();
    let f = |v: f32| {
        if v >= 1.0 {
            1.0
        } else if v <= 0.0 {
            0.0
        } else {
            v.powf(length / distance)
        }
    };
    Color::new(f(c[0]), f(c[1]), f(c[2]))
}

/// POV-Ray 3.7's interior fade over a length `length`, per channel (POV-Ray 3.7.0.10,
/// source/backend/render/trace.cpp 998-1017): `C + (1 - C) / (1 + (length / D)^P)` with `C`
/// the fade colour, `D` the fade distance and `P` the fade power, and for `P >= 1000` the
/// exponential `exp(-(1 - C) length / D)`.
pub fn povray_fade(color: Color, distance: f32, power: f32, length: f32) -> Color {
    let fade = |channel: f32| {
        if power >= 1000.0 {
            (-(1.0 - channel) * length / distance).exp()
        } else {
            channel + (1.0 - channel) / (1.0 + (length / distance).powf(power))
        }
    };
    let [red, green, blue] = color.to_array();
    Color::new(fade(red), fade(green), fade(blue))
}
