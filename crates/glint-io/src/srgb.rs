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

/// [`srgb8_from_linear`] for whole images: the same codes, found by comparing against the 255
/// linear values where the code steps up instead of evaluating `powf` for every channel
/// (a binary search of 8 comparisons instead of a power).
///
/// The thresholds are found by bisection over the bit patterns of the non-negative floats,
/// whose order is their numeric order, so threshold `k` is exactly the smallest float whose
/// code exceeds `k` as long as [`srgb8_from_linear`] never decreases (tested around every
/// threshold; the ignored test `every_float_in_the_unit_interval` checks all 1,065,353,217 floats
/// in [0, 1], and passed on glibc 2.36's `powf`).
#[derive(Clone, Debug)]
pub struct Srgb8Encoder {
    /// `thresholds[k]`: the smallest linear value with a code above `k`.
    thresholds: [f32; 255],
}

impl Default for Srgb8Encoder {
    fn default() -> Self {
        Self::new()
    }
}

impl Srgb8Encoder {
    pub fn new() -> Self {
        let mut thresholds = [0.0; 255];
        for (code, threshold) in thresholds.iter_mut().enumerate() {
            // Invariant: the code at `low` is at most `code`, the code at `high` above it.
            let (mut low, mut high) = (0u32, 1.0f32.to_bits());
            while high - low > 1 {
                let middle = low + (high - low) / 2;
                if usize::from(srgb8_from_linear(f32::from_bits(middle))) > code {
                    high = middle;
                } else {
                    low = middle;
                }
            }
            *threshold = f32::from_bits(high);
        }
        Self { thresholds }
    }

    /// The code of `linear`: how many thresholds it reaches. NaN compares below every
    /// threshold and gets 0, as in [`srgb8_from_linear`].
    #[inline]
    pub fn encode(&self, linear: f32) -> u8 {
        self.thresholds.partition_point(|&threshold| threshold <= linear) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_table_gives_the_codes_of_the_formula() {
        let encoder = Srgb8Encoder::new();
        let mut checked = 0;
        // Around every threshold, where a wrong table would first show, and on a grid.
        for &threshold in &encoder.thresholds {
            let bits = threshold.to_bits();
            for offset in 0..=64u32 {
                for value in [f32::from_bits(bits + offset), f32::from_bits(bits.saturating_sub(offset))] {
                    assert_eq!(encoder.encode(value), srgb8_from_linear(value), "{value:e}");
                    checked += 1;
                }
            }
        }
        for step in 0..=200_000 {
            let value = step as f32 / 100_000.0 - 0.5;
            assert_eq!(encoder.encode(value), srgb8_from_linear(value), "{value:e}");
        }
        for value in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, f32::MIN_POSITIVE, 1.0, 1.0e30] {
            assert_eq!(encoder.encode(value), srgb8_from_linear(value), "{value:e}");
        }
        assert_eq!(checked, 255 * 65 * 2);
        assert_eq!(encoder.encode(0.5), 188);
    }

    /// The one-off check over every float in [0, 1] (16 s in release):
    /// `cargo test --release -p glint-io srgb::tests::every_float -- --ignored`.
    #[test]
    #[ignore = "16 s in release; run by hand after changing the encoding"]
    fn every_float_in_the_unit_interval() {
        let encoder = Srgb8Encoder::new();
        for bits in 0..=1.0f32.to_bits() {
            let value = f32::from_bits(bits);
            assert_eq!(encoder.encode(value), srgb8_from_linear(value), "{value:e}");
        }
    }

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
