//! What a homogeneous absorbing medium lets through along a path: the Beer-Lambert law in
//! the form glTF's `KHR_materials_volume` states it.

use crate::math::Color;

/// The fraction of light per channel left after `length` through a medium that leaves
/// `color` after `distance` (the extension's `attenuationColor` at `attenuationDistance`).
///
/// Beer-Lambert gives `T(length) = exp(-sigma length)`; choosing `sigma` so that
/// `T(distance) = color` gives `T(length) = color^(length / distance)` per channel
/// (KHR_materials_volume, "Properties", the attenuation coefficient
/// `sigma = -ln(attenuationColor) / attenuationDistance`).
///
/// Defined everywhere, never NaN: no length (zero, negative or NaN) and an infinite
/// distance (the extension's default) let everything through; a channel of exactly 1 stays 1
/// for any length, infinite included; a channel of 0 gives 0 for any positive length; an
/// infinite length leaves 0 of any channel below 1. A distance of zero, below zero or NaN
/// absorbs as if infinitely short. Channels are read clamped to `[0, 1]` (a medium does not
/// add light) with NaN read as 0.
pub fn beer_lambert(color: Color, distance: f32, length: f32) -> Color {
    if length.is_nan() || length <= 0.0 || distance == f32::INFINITY {
        return Color::WHITE;
    }
    let exponent = if distance > 0.0 { length / distance } else { f32::INFINITY };
    Color::from_array(color.to_array().map(|channel| {
        let channel = if channel.is_nan() { 0.0 } else { channel.clamp(0.0, 1.0) };
        // `powf` is 1 for a base of 1 and 0 for a base in [0, 1) with an infinite exponent
        // (IEEE 754-2008, section 9.2.1, pow), so those cases need no branch. The exponent
        // here is positive and never NaN.
        channel.powf(exponent)
    }))
}

/// POV-Ray 3.7's interior fade over a length `length`, per channel (POV-Ray 3.7.0.10,
/// source/backend/render/trace.cpp 998-1017): `C + (1 - C) / (1 + (length / D)^P)` with `C`
/// the fade colour, `D` the fade distance and `P` the fade power, and for `P >= 1000` the
/// exponential `exp(-(1 - C) length / D)`.
pub fn povray_fade(color: Color, distance: f32, power: f32, length: f32) -> Color {
    let [red, green, blue] = color.to_array();
    if power >= 1000.0 {
        let fade = |channel: f32| (-(1.0 - channel) * length / distance).exp();
        return Color::new(fade(red), fade(green), fade(blue));
    }
    // The power of the length is the same for every channel: one `powf`, not three.
    let denominator = 1.0 + (length / distance).powf(power);
    let fade = |channel: f32| channel + (1.0 - channel) / denominator;
    Color::new(fade(red), fade(green), fade(blue))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn half_per_unit_through_two_units_is_a_quarter() {
        let through = beer_lambert(Color::gray(0.5), 1.0, 2.0);
        assert_eq!(through, Color::gray(0.25));
    }

    #[test]
    fn hand_values() {
        // 0.8 per 2 units through 1 unit: sqrt(0.8).
        let through = beer_lambert(Color::new(0.8, 0.64, 1.0), 2.0, 1.0);
        assert!((through.red() - 0.8f32.sqrt()).abs() < 1e-7);
        assert!((through.green() - 0.8).abs() < 1e-6);
        assert_eq!(through.blue(), 1.0);
    }

    #[test]
    fn edge_cases() {
        let color = Color::new(0.0, 0.5, 1.0);
        assert_eq!(beer_lambert(color, 1.0, 0.0), Color::WHITE);
        assert_eq!(beer_lambert(color, 0.0, 0.0), Color::WHITE);
        assert_eq!(beer_lambert(color, f32::INFINITY, 5.0), Color::WHITE);
        assert_eq!(beer_lambert(color, f32::INFINITY, f32::INFINITY), Color::WHITE);
        assert_eq!(beer_lambert(color, 1.0, f32::INFINITY), Color::new(0.0, 0.0, 1.0));
        assert_eq!(beer_lambert(color, 1.0, 1e-6).red(), 0.0);
        assert_eq!(beer_lambert(color, 0.0, 1.0), Color::new(0.0, 0.0, 1.0));
        assert_eq!(beer_lambert(color, 1.0, 1e30).blue(), 1.0);
        assert_eq!(beer_lambert(color, 1.0, f32::NAN), Color::WHITE);
        assert_eq!(beer_lambert(Color::gray(f32::NAN), 1.0, 1.0), Color::BLACK);
    }

    fn any_length() -> impl Strategy<Value = f32> {
        prop_oneof![
            0.0f32..1e3,
            Just(0.0),
            Just(f32::INFINITY),
            Just(f32::NEG_INFINITY),
            Just(f32::NAN),
            proptest::num::f32::ANY,
        ]
    }

    fn any_channel() -> impl Strategy<Value = f32> {
        prop_oneof![0.0f32..=1.0, Just(0.0), Just(1.0), proptest::num::f32::ANY]
    }

    proptest! {
        #[test]
        fn never_nan_and_never_above_one(
            red in any_channel(),
            green in any_channel(),
            blue in any_channel(),
            distance in any_length(),
            length in any_length(),
        ) {
            let through = beer_lambert(Color::new(red, green, blue), distance, length);
            for channel in through.to_array() {
                prop_assert!((0.0..=1.0).contains(&channel), "{:?}", through);
            }
        }

        #[test]
        fn lengths_compose(
            channel in 0.01f32..=1.0,
            distance in 0.1f32..10.0,
            first in 0.0f32..5.0,
            second in 0.0f32..5.0,
        ) {
            let color = Color::gray(channel);
            let apart = beer_lambert(color, distance, first) * beer_lambert(color, distance, second);
            let together = beer_lambert(color, distance, first + second);
            prop_assert!((apart.red() - together.red()).abs() < 1e-6, "{:?} vs {:?}", apart, together);
        }

        #[test]
        fn a_channel_of_one_stays_one(distance in any_length(), length in any_length()) {
            prop_assert_eq!(beer_lambert(Color::WHITE, distance, length), Color::WHITE);
        }
    }

    #[test]
    fn povray_fade_halves_at_its_distance_and_is_exponential_from_power_1000() {
        // C + (1 - C) / (1 + 1^P) = 0.5 for black at the fade distance, whatever the power.
        let half = povray_fade(Color::BLACK, 2.0, 2.0, 2.0);
        assert_eq!(half, Color::gray(0.5));
        // A fade colour is what is left at infinity.
        let far = povray_fade(Color::new(0.2, 0.5, 1.0), 1.0, 2.0, f32::INFINITY);
        assert_eq!(far, Color::new(0.2, 0.5, 1.0));
        // exp(-(1 - 0.5) * 3 / 1.5) = exp(-1).
        let exponential = povray_fade(Color::gray(0.5), 1.5, 1000.0, 3.0);
        assert!((exponential.red() - (-1.0f32).exp()).abs() < 1e-6);
    }
}
