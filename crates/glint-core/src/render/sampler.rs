//! Where in a pixel each sample goes: an n x n grid of strata with one jittered sample in
//! each, the jitter a pure function of (pixel, sample, dimension) so that neither thread
//! count nor tile order can change it (DESIGN.md principle 9). The jitter is the sample
//! stream's ([`SampleStream`]), the numbers it has drawn since glint's first stratified
//! samples, bit for bit.

use crate::integrator::{SamplePurpose, SampleStream};

/// The position of sample `index` of `per_axis * per_axis` within pixel `(x, y)`, as an
/// offset in `[0, 1)^2` from the pixel's corner. One sample per pixel is the pixel centre.
#[inline]
pub fn sample_offset(x: u32, y: u32, index: u32, per_axis: u32) -> (f32, f32) {
    pixel_position(&SampleStream::new(x, y, index), index, per_axis)
}

/// [`sample_offset`] for the sample whose stream is `stream` (sample `index`): the jitter is
/// its [`SamplePurpose::PixelPosition`] numbers, drawn only when there is more than one
/// stratum.
#[inline]
pub fn pixel_position(stream: &SampleStream, index: u32, per_axis: u32) -> (f32, f32) {
    if per_axis <= 1 {
        return (0.5, 0.5);
    }
    let column = index % per_axis;
    let row = index / per_axis;
    let [jitter_x, jitter_y] = stream.get_2d(SamplePurpose::PixelPosition);
    let scale = 1.0 / per_axis as f32;
    ((column as f32 + jitter_x) * scale, (row as f32 + jitter_y) * scale)
}

/// Where in the shutter interval sample `index` of a pixel's `count` is taken, as a fraction
/// in `[0, 1)`: the pixel's samples are stratified over the interval, one in each of `count`
/// equal strata, jittered by the sample's own [`SamplePurpose::Time`] number. Which stratum a
/// sample takes is a permutation of the indices fixed per pixel (seeded by the low bits of
/// its first sample's time word, which the jitter, its top 24 bits, does not use), so a
/// sample's time is not tied to its place in the pixel's grid: the streak of a moving edge
/// is not sheared along the strata's rows (Kensler, "Correlated Multi-Jittered Sampling",
/// Pixar technical memo 13-01, 2013: a hashed permutation, cycle-walked to the count).
#[inline]
pub fn shutter_fraction(x: u32, y: u32, index: u32, count: u32, stream: &SampleStream) -> f32 {
    let jitter = stream.get_1d(SamplePurpose::Time);
    if count <= 1 {
        return jitter;
    }
    let seed = SampleStream::new(x, y, 0).bits(SamplePurpose::Time, 0) as u32;
    // The sum rounds up to the next stratum's start for a jitter within an ulp of 1.
    ((permuted(index, count, seed) as f32 + jitter) / count as f32).min(1.0 - f32::EPSILON / 2.0)
}

/// `index` in `[0, count)` sent to its place in a permutation of `[0, count)` that `seed`
/// picks: a bijection of the words below the next power of two (xor, odd multiplication,
/// xor-shift and addition each are one), applied again while the result is `count` or more,
/// which is a bijection of `[0, count)` (cycle walking, Black and Rogaway 2002).
fn permuted(index: u32, count: u32, seed: u32) -> u32 {
    let mask = count.next_power_of_two() - 1;
    let shift = (mask.count_ones() / 2).max(1);
    let mut value = index;
    loop {
        value ^= seed & mask;
        value = value.wrapping_mul(0x9E37_79B1 | 1) & mask;
        value ^= value >> shift;
        value = value.wrapping_add(seed >> 16) & mask;
        value = value.wrapping_mul(0x85EB_CA77 | 1) & mask;
        value ^= value >> shift;
        if value < count {
            return value;
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn each_sample_takes_its_own_stratum_of_the_shutter() {
        for count in [1, 2, 3, 9, 16, 49] {
            for (x, y) in [(0, 0), (5, 9), (1023, 7)] {
                let mut strata: Vec<u32> = (0..count)
                    .map(|index| {
                        let fraction = shutter_fraction(x, y, index, count, &SampleStream::new(x, y, index));
                        assert!((0.0..1.0).contains(&fraction));
                        (fraction * count as f32) as u32
                    })
                    .collect();
                strata.sort_unstable();
                assert_eq!(strata, (0..count).collect::<Vec<_>>(), "count {count}, pixel ({x}, {y})");
            }
        }
    }

    use super::*;

    #[test]
    fn each_sample_stays_in_its_stratum() {
        for index in 0..9 {
            let (u, v) = sample_offset(3, 7, index, 3);
            let (column, row) = (index % 3, index / 3);
            assert!(u >= column as f32 / 3.0 && u < (column + 1) as f32 / 3.0);
            assert!(v >= row as f32 / 3.0 && v < (row + 1) as f32 / 3.0);
        }
    }

    #[test]
    fn jitter_differs_between_pixels_and_repeats_for_the_same_pixel() {
        assert_eq!(sample_offset(1, 2, 0, 4), sample_offset(1, 2, 0, 4));
        assert_ne!(sample_offset(1, 2, 0, 4), sample_offset(2, 1, 0, 4));
        assert_eq!(sample_offset(5, 5, 0, 1), (0.5, 0.5));
    }

    #[test]
    fn the_jitter_is_the_hash_of_before_bit_for_bit() {
        // The SplitMix64 finaliser of `x << 40 ^ y << 16 ^ index << 4 ^ dimension`, top 24
        // bits, as glint drew it before the sample stream: sample 2 of pixel (3, 7), 2 x 2.
        let (u, v) = sample_offset(3, 7, 2, 2);
        assert_eq!(u, (0.0 + 8_543_886.0 / 16_777_216.0) * 0.5);
        assert_eq!(v, (1.0 + 6_814_259.0 / 16_777_216.0) * 0.5);
    }
}
