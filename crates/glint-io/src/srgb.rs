//! The sRGB transfer function (IEC 61966-2-1:1999), exactly, not a 2.2 power law.

/// Encodes a linear value to sRGB, both in `[0, 1]`.
#[inline]
pub fn srgb_from_linear(linear: f32) -> f32 {
    if linear <= 0.003_130_8 { 12.92 * linear } else { 1.055 * linear.powf(1.0 / 2.4) - 0.055 }
}

/// Decodes an sRGB value to linear, both in `[0, 1]`.
#[inline]
pub fn linear_from_srgb(encoded: f32) -> f32 {
    if encoded <= 0.040_45 { encoded / 12.92 } else { ((encoded + 0.055) / 1.055).powf(2.4) }
}

/// A linear value as an 8-bit sRGB code: clamped to `[0, 1]`, encoded, rounded half up.
/// The same rounding as POV-Ray's PNG output, so the two can be compared code for code.
#[inline]
pub fn srgb8_from_linear(linear: f32) -> u8 {
    let clamped = if linear.is_nan() { 0.0 } else { linear.clamp(0.0, 1.0) };
    (srgb_from_linear(clamped) * 255.0 + 0.5).floor() as u8
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn known_codes() {
        assert_eq!(srgb8_from_linear(0.0), 0);
        assert_eq!(srgb8_from_linear(1.0), 255);
        assert_eq!(srgb8_from_linear(2.5), 255);
        assert_eq!(srgb8_from_linear(-1.0), 0);
        assert_eq!(srgb8_from_linear(f32::NAN), 0);
        // Linear 0.5 is sRGB 0.735357, code 187.5 -> 188; a 2.2 gamma would give 186.
        assert_eq!(srgb8_from_linear(0.5), 188);
        // Code 128 decodes to linear 0.215861; just below it rounds to 127.
        assert_eq!(srgb8_from_linear(0.215_861), 128);
        assert_eq!(srgb8_from_linear(0.214_041), 127);
        // The linear segment: 0.002 * 12.92 * 255 = 6.59 -> 7.
        assert_eq!(srgb8_from_linear(0.002), 7);
    }

    #[test]
    fn decoding_inverts_encoding() {
        for step in 0..=100 {
            let linear = step as f32 / 100.0;
            assert_relative_eq!(linear_from_srgb(srgb_from_linear(linear)), linear, epsilon = 1e-6);
        }
    }
}
