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

    #[test]
    fn the_jitter_is_the_hash_of_before_bit_for_bit() {
        // The SplitMix64 finaliser of `x << 40 ^ y << 16 ^ index << 4 ^ dimension`, top 24
        // bits, as glint drew it before the sample stream: sample 2 of pixel (3, 7), 2 x 2.
        let (u, v) = sample_offset(3, 7, 2, 2);
        assert_eq!(u, (0.0 + 8_543_886.0 / 16_777_216.0) * 0.5);
        assert_eq!(v, (1.0 + 6_814_259.0 / 16_777_216.0) * 0.5);
    }
}
