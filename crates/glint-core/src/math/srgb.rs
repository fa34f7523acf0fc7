//! The sRGB transfer function (IEC 61966-2-1:1999), exactly, not a 2.2 power law: what the
//! PNG writer encodes with (glint-io re-exports it) and what the noise target of
//! [`crate::render::PixelSampling::NoiseTarget`] measures in.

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
