//! The sRGB transfer function (IEC 61966-2-1:1999), exactly, not a 2.2 power law.

use glint_core::math::Color;

mod thresholds;

/// The transfer function itself lives in glint-core, which measures noise in it.
pub use glint_core::math::srgb::{linear_from_srgb, srgb_from_linear};

/// A linear value as an 8-bit sRGB code: clamped to `[0, 1]`, encoded, rounded half up.
/// The same rounding as POV-Ray's PNG output, so the two can be compared code for code.
#[inline]
pub fn srgb8_from_linear(linear: f32) -> u8 {
    let clamped = if linear.is_nan() { 0.0 } else { linear.clamp(0.0, 1.0) };
    (srgb_from_linear(clamped) * 255.0 + 0.5).floor() as u8
}

/// [`srgb8_from_linear`] for whole images: the same codes, found by comparing against the 255
/// linear values where the code steps up instead of evaluating `powf` for every channel.
///
/// The thresholds are constants (`srgb/thresholds.rs`), found once by
/// bisection over the bit patterns of the non-negative floats, whose order is their numeric
/// order, so threshold `k` is exactly the smallest float whose code exceeds `k` as long as
/// [`srgb8_from_linear`] never decreases (tested around every threshold; the ignored test
/// `every_float_in_the_unit_interval` checks all 1,065,353,217 floats in [0, 1], and passed on
/// glibc 2.36's `powf`). Being constants, they cost a render nothing to set up (the search
/// ran before every image's first tile: docs/performance.md) and give the same codes on every
/// platform, whatever its `powf` rounds to.
///
/// A value's code is then read from a table indexed by the top 16 bits of its float (its
/// exponent and 7 bits of mantissa), which holds the code at the start of that range of
/// floats, and one comparison with the next threshold: each range holds at most one threshold
/// (the test `no_bucket_holds_two_thresholds` checks every range), since the ranges narrow
/// towards 0 as the steps between codes do. That is a load and a compare a channel instead of
/// a binary search (docs/performance.md). The table is made by the compiler (`bucket_codes`,
/// a `const fn`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Srgb8Encoder;

/// Floats sharing their top `32 - BUCKET_SHIFT` bits share a table entry.
const BUCKET_SHIFT: u32 = 16;

/// Table entries for the floats in `[0, 1]`: 16,257.
const BUCKETS: usize = (1.0f32.to_bits() >> BUCKET_SHIFT) as usize + 1;

/// `BUCKET_CODES[bits >> 16]`: the code of the smallest float with those top bits, for every
/// float in `[0, 1]`.
static BUCKET_CODES: [u8; BUCKETS] = bucket_codes();

/// `NEXT_THRESHOLD[k]`: the smallest linear value with a code above `k` (infinity for 255).
static NEXT_THRESHOLD: [f32; 256] = next_thresholds();

/// How many thresholds each bucket's first float reaches, by one sweep of the buckets and the
/// thresholds together (both ascend). Threshold bits compare as the floats do: all are positive.
const fn bucket_codes() -> [u8; BUCKETS] {
    let mut codes = [0u8; BUCKETS];
    let mut code = 0;
    let mut bucket = 0;
    while bucket < BUCKETS {
        let first = (bucket as u32) << BUCKET_SHIFT;
        while code < thresholds::NEXT_THRESHOLD_BITS.len() && thresholds::NEXT_THRESHOLD_BITS[code] <= first {
            code += 1;
        }
        codes[bucket] = code as u8;
        bucket += 1;
    }
    codes
}

const fn next_thresholds() -> [f32; 256] {
    let mut next = [f32::INFINITY; 256];
    let mut code = 0;
    while code < thresholds::NEXT_THRESHOLD_BITS.len() {
        next[code] = f32::from_bits(thresholds::NEXT_THRESHOLD_BITS[code]);
        code += 1;
    }
    next
}

impl Srgb8Encoder {
    pub const fn new() -> Self {
        Self
    }

    /// The code of `linear`: how many thresholds it reaches. NaN and everything below the
    /// first threshold get 0, everything from 1 up 255, as in [`srgb8_from_linear`].
    #[inline]
    pub fn encode(&self, linear: f32) -> u8 {
        // `max` returns the other argument for NaN (`clamp` would keep the NaN); the sign
        // bit is dropped for -0.
        #[allow(clippy::manual_clamp)]
        let clamped = linear.max(0.0).min(1.0);
        let bits = clamped.to_bits() & 0x7FFF_FFFF;
        let code = BUCKET_CODES.get((bits >> BUCKET_SHIFT) as usize).copied().unwrap_or(255);
        code + u8::from(NEXT_THRESHOLD[usize::from(code)] <= clamped)
    }

    /// The codes of a linear colour's three channels.
    #[inline]
    pub fn encode_color(&self, color: Color) -> [u8; 3] {
        color.to_array().map(|value| self.encode(value))
    }

    /// The code by binary search of the thresholds, which [`Srgb8Encoder::encode`] must equal.
    #[cfg(test)]
    fn encode_by_search(&self, linear: f32) -> u8 {
        NEXT_THRESHOLD.partition_point(|&threshold| threshold <= linear) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Exact against [`srgb8_from_linear`], so against the `powf` the thresholds were found
    /// with (glibc's); elsewhere a value at a threshold may round the other way.
    #[test]
    #[cfg_attr(not(target_env = "gnu"), ignore = "the thresholds are those of glibc's powf")]
    fn the_table_gives_the_codes_of_the_formula() {
        let encoder = Srgb8Encoder::new();
        let mut checked = 0;
        // Around every threshold, where a wrong table would first show, and on a grid.
        for &threshold in &NEXT_THRESHOLD[..255] {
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

    /// The constants are what a bisection over the floats' bit patterns finds with glibc's
    /// `powf`: the smallest float whose code exceeds each code. Another platform's `powf` may
    /// round a value at a threshold the other way; glint's codes stay these.
    #[test]
    #[cfg_attr(not(target_env = "gnu"), ignore = "the thresholds are those of glibc's powf")]
    fn the_thresholds_are_those_of_the_formula() {
        for (code, &bits) in thresholds::NEXT_THRESHOLD_BITS.iter().enumerate() {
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
            assert_eq!(
                bits,
                high,
                "code {code}: {:e} against the search's {:e}",
                f32::from_bits(bits),
                f32::from_bits(high)
            );
        }
        assert!(thresholds::NEXT_THRESHOLD_BITS.windows(2).all(|pair| pair[0] < pair[1]));
    }

    #[test]
    fn no_bucket_holds_two_thresholds() {
        let encoder = Srgb8Encoder::new();
        let buckets = BUCKET_CODES.len() as u32;
        assert_eq!(buckets, 16_257);
        for bucket in 0..buckets {
            let first = f32::from_bits(bucket << BUCKET_SHIFT);
            let last = f32::from_bits(((bucket + 1) << BUCKET_SHIFT) - 1).min(1.0);
            let (low, high) = (encoder.encode_by_search(first), encoder.encode_by_search(last));
            assert!(high - low <= 1, "bucket {bucket}: codes {low} to {high}");
            assert_eq!(encoder.encode(first), low, "{first:e}");
            assert_eq!(encoder.encode(last), high, "{last:e}");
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
