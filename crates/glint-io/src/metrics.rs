//! How different two images are.

use crate::Rgb8Image;

/// Differences between two images of the same size, on 8-bit codes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Difference {
    /// Mean squared error per channel, in codes squared.
    pub mse: f64,
    /// Peak signal-to-noise ratio in dB, `10 log10(255^2 / mse)`; infinite for equal images.
    pub psnr: f64,
    /// The largest difference of any channel, in codes.
    pub max_difference: u8,
    /// Share of pixels with some channel differing by more than `threshold` codes.
    pub share_over_threshold: f64,
}

/// Compares two images, or `None` if their sizes differ.
pub fn compare(a: &Rgb8Image, b: &Rgb8Image, threshold: u8) -> Option<Difference> {
    if a.width != b.width || a.height != b.height || a.pixels.is_empty() {
        return None;
    }
    let mut squared_sum = 0.0f64;
    let mut max_difference = 0u8;
    let mut over = 0usize;
    for (pa, pb) in a.pixels.iter().zip(&b.pixels) {
        let mut pixel_max = 0u8;
        for channel in 0..3 {
            let difference = pa[channel].abs_diff(pb[channel]);
            squared_sum += f64::from(difference) * f64::from(difference);
            pixel_max = pixel_max.max(difference);
        }
        max_difference = max_difference.max(pixel_max);
        if pixel_max > threshold {
            over += 1;
        }
    }
    let mse = squared_sum / (a.pixels.len() * 3) as f64;
    let psnr = if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() };
    Some(Difference { mse, psnr, max_difference, share_over_threshold: over as f64 / a.pixels.len() as f64 })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(pixels: Vec<[u8; 3]>) -> Rgb8Image {
        Rgb8Image { width: pixels.len() as u32, height: 1, pixels }
    }

    #[test]
    fn one_code_off_everywhere_is_48_db() {
        let a = image(vec![[10, 10, 10]; 4]);
        let b = image(vec![[11, 11, 11]; 4]);
        let difference = compare(&a, &b, 0).unwrap();
        assert_eq!(difference.mse, 1.0);
        // 10 log10(65025) = 48.1308
        assert!((difference.psnr - 48.1308).abs() < 1e-4);
        assert_eq!(difference.share_over_threshold, 1.0);
        assert_eq!(compare(&a, &a, 0).unwrap().psnr, f64::INFINITY);
    }

    #[test]
    fn sizes_must_match() {
        assert!(compare(&image(vec![[0; 3]; 2]), &image(vec![[0; 3]; 3]), 0).is_none());
    }
}
