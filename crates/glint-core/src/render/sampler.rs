//! Where in a pixel each sample goes: an n x n grid of strata with one jittered sample in
//! each, the jitter a pure function of (pixel, sample, dimension) so that neither thread
//! count nor tile order can change it (DESIGN.md principle 9).

/// The position of sample `index` of `per_axis * per_axis` within pixel `(x, y)`, as an
/// offset in `[0, 1)^2` from the pixel's corner. One sample per pixel is the pixel centre.
#[inline]
pub fn sample_offset(x: u32, y: u32, index: u32, per_axis: u32) -> (f32, f32) {
    if per_axis <= 1 {
        return (0.5, 0.5);
    }
    let column = index % per_axis;
    let row = index / per_axis;
    let jitter_x = unit_float(hash(x, y, index, 0));
    let jitter_y = unit_float(hash(x, y, index, 1));
    let scale = 1.0 / per_axis as f32;
    ((column as f32 + jitter_x) * scale, (row as f32 + jitter_y) * scale)
}

/// A well-mixed 64-bit hash of a sample's coordinates (the SplitMix64 finaliser, Steele,
/// Lea and Flood 2014).
#[inline]
fn hash(x: u32, y: u32, index: u32, dimension: u32) -> u64 {
    let mut z = (u64::from(x) << 40) ^ (u64::from(y) << 16) ^ (u64::from(index) << 4) ^ u64::from(dimension);
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The top 24 bits as a float in `[0, 1)`: every value is exact.
#[inline]
fn unit_float(bits: u64) -> f32 {
    (bits >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
}

#[cfg(test)]
mod tests {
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
}
