//! Sampling a pixel until its noise is below a target: the variance-based mode for
//! distributed effects (area lights, glossy rays, a lens), where adaptive anti-aliasing's
//! probes cannot tell a settled pixel from a noisy one. POV-Ray's focal blur stops a pixel
//! the same way (its `confidence` and `variance`, `TraceRayWithFocalBlur` in POV-Ray 3.7's
//! tracepixel.cpp), Blender Cycles' adaptive sampling by its "noise threshold".
//!
//! A pixel takes its `n x n` grid's strata in [`StratumOrder`], a fixed order whose every
//! prefix of `4^k` samples holds one sample in each cell of a `2^k x 2^k` grid of the pixel,
//! so a pixel that stops early is still stratified. After at least [`MIN_SAMPLES`], and
//! every [`CHECK_EVERY`] samples from then, it stops when the standard error of its mean
//! is at most the target in every channel, the samples measured as the PNG shows them
//! (clamped to `[0, 1]` and sRGB-encoded): a pixel at the target has noise of about
//! `20 log10(1 / target)` dB PSNR, 40 dB at 0.01. The standard error is the samples'
//! variance (with Bessel's correction) over their count, its square root. A pixel's colour is the
//! mean of the samples it took.
//!
//! Everything a pixel's decision reads is its own samples, each a pure function of the pixel
//! and its index (the stream's), so the image is the same for any thread count, tile size
//! or resume (DESIGN.md principle 9). The sample a pixel takes `k`-th is its grid's sample
//! `StratumOrder::stratum(k)`, stream and all, so a pixel that takes its whole grid has the
//! grid's samples, summed in another order. (Giving it stream index `k` instead, so that
//! Sobol's lens points run as a prefix, cost 1.4 dB at the whole grid on depth-of-field.toml,
//! 128x72 at 8 x 8: 38.87 against 40.22 dB.)
//!
//! What it cannot see: a bright detail that few of a pixel's samples meet (an out-of-focus
//! highlight) can be missed by all of its first 16, and the pixel stops without it. On
//! depth-of-field.toml (128x72, at most 8 x 8, Sobol) the target 0.01 gave 38.97 dB against a
//! 16 x 16 reference at 37.5 camera rays a pixel, where the whole 6 x 6 grid (36) gives
//! 37.40 dB, 7 x 7 (49) 38.78 dB and 8 x 8 40.34 dB; on bench/quality/focal-blur.toml (320x180,
//! at most 12 x 12) 0.02 gave 42.95 dB at 42.9, against 42.41 dB for 6 x 6 and 45.27 dB for
//! 8 x 8.

use super::PixelRenderer;
use crate::integrator::{RayCounters, TraceRecorder};
use crate::math::Color;
use crate::math::srgb::srgb_from_linear;

/// The fewest samples a pixel takes before its noise is first measured (fewer where its grid
/// has fewer). A variance from fewer is too often far too small by chance: under a third of
/// the true one 6.1 % of the time from 8 samples, 0.79 % from 16 (for normal samples, the
/// chi-square law with 7 and 15 degrees of freedom). On bench/quality/focal-blur.toml
/// (320x180, at most 8 x 8, target 0.01, independent lens points) a first measurement at 8
/// gave 37.8 dB at 23.9 camera rays a pixel, at 16 40.4 dB at 30.7, against 41.2 dB for all 64.
pub const MIN_SAMPLES: u32 = 16;

/// Samples taken between two measurements of a pixel's noise.
pub const CHECK_EVERY: u32 = 4;

/// The largest noise target: half the range of a channel.
pub const MAX_NOISE_TARGET: f32 = 0.5;

/// The order in which a pixel's `n x n` strata are sampled (each stratum `row * n + column`).
///
/// Take the smallest power of two `p >= n` and count in base 4: digit `j` of the position
/// `k` (the lowest first) picks the quarter, at level `j` of the `p x p` grid's quadtree,
/// that bit `j` from the top of the column and the row come from. The first 4 positions are
/// then the four quarters of the pixel, the first 16 the cells of its 4 x 4 grid, and so on
/// (a base-4 radical inverse, van der Corput's construction in two dimensions). Cells
/// outside the `n x n` grid are skipped, so for `n` not a power of two the prefixes are
/// close to, not exactly, stratified.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StratumOrder {
    strata: Vec<u32>,
}

/// A quarter for each base-4 digit, as (column bit, row bit): diagonal first, so that two
/// samples already lie in different columns and rows.
const QUARTERS: [(u32, u32); 4] = [(0, 0), (1, 1), (1, 0), (0, 1)];

impl StratumOrder {
    /// The order of an `per_axis x per_axis` grid.
    pub fn new(per_axis: u32) -> Self {
        let per_axis = per_axis.max(1);
        let levels = per_axis.next_power_of_two().trailing_zeros();
        let cells = 1u64 << (2 * levels);
        let mut strata = Vec::with_capacity((per_axis * per_axis) as usize);
        for position in 0..cells {
            let (mut column, mut row) = (0u32, 0u32);
            for level in 0..levels {
                let (column_bit, row_bit) = QUARTERS[((position >> (2 * level)) & 3) as usize];
                column |= column_bit << (levels - 1 - level);
                row |= row_bit << (levels - 1 - level);
            }
            if column < per_axis && row < per_axis {
                strata.push(row * per_axis + column);
            }
        }
        Self { strata }
    }

    /// How many strata there are: the grid's samples.
    pub fn len(&self) -> u32 {
        self.strata.len() as u32
    }

    /// Whether the order is empty (never: a grid has at least one stratum).
    pub fn is_empty(&self) -> bool {
        self.strata.is_empty()
    }

    /// The stratum sample `position` of the order takes.
    #[inline]
    pub fn stratum(&self, position: u32) -> u32 {
        self.strata[position as usize]
    }
}

/// A pixel's running sums: its colour's (linear, for the mean) and its displayed values'
/// and their squares' (for the noise).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PixelNoise {
    count: u32,
    sum: [f64; 3],
    displayed_sum: [f64; 3],
    displayed_squares: [f64; 3],
}

impl PixelNoise {
    /// Adds a sample.
    #[inline]
    pub fn add(&mut self, color: Color) {
        self.count += 1;
        for (channel, value) in color.to_array().into_iter().enumerate() {
            self.sum[channel] += f64::from(value);
            let displayed = f64::from(srgb_from_linear(if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) }));
            self.displayed_sum[channel] += displayed;
            self.displayed_squares[channel] += displayed * displayed;
        }
    }

    /// Samples added.
    pub fn count(&self) -> u32 {
        self.count
    }

    /// The mean of the samples (black for none).
    pub fn mean(&self) -> Color {
        let count = f64::from(self.count.max(1));
        let [r, g, b] = self.sum.map(|sum| (sum / count) as f32);
        Color::new(r, g, b)
    }

    /// The largest standard error of the mean over the three channels, in displayed values
    /// (infinite below two samples).
    pub fn standard_error(&self) -> f64 {
        if self.count < 2 {
            return f64::INFINITY;
        }
        let count = f64::from(self.count);
        (0..3)
            .map(|channel| {
                let mean = self.displayed_sum[channel] / count;
                let variance = ((self.displayed_squares[channel] - count * mean * mean) / (count - 1.0)).max(0.0);
                (variance / count).sqrt()
            })
            .fold(0.0, f64::max)
    }

    /// Whether a pixel that has these samples of `total` stops: at least [`MIN_SAMPLES`]
    /// (or all), at a measurement, and its standard error at most `target`.
    #[inline]
    pub fn settled(&self, total: u32, target: f32) -> bool {
        let taken = self.count;
        taken >= total
            || (taken >= MIN_SAMPLES
                && (taken - MIN_SAMPLES).is_multiple_of(CHECK_EVERY)
                && self.standard_error() <= f64::from(target))
    }
}

impl PixelRenderer<'_> {
    /// A pixel sampled until its noise is at most `target` (`noise_target.rs`): the mean of
    /// the samples it took. Out of line, as [`Self::lone_adaptive_pixel`] is.
    #[inline(never)]
    pub(super) fn noise_target_pixel<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        target: f32,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let order = &self.stratum_order;
        let total = order.len();
        let tree_rays_before = counters.tree_rays();
        let mut noise = PixelNoise::default();
        for position in 0..total {
            // The grid's own sample of that stratum (noise_target.rs says why).
            noise.add(self.sample_recorded(x, y, order.stratum(position), counters, recorder));
            if noise.settled(total, target) {
                break;
            }
        }
        if noise.count() < total {
            counters.settled_pixels += 1;
        }
        let tree_rays = counters.tree_rays() - tree_rays_before;
        counters.most_tree_rays_per_pixel = counters.most_tree_rays_per_pixel.max(tree_rays);
        counters.pixels += 1;
        noise.mean()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_stratum_once_and_each_power_of_four_prefix_stratified() {
        for per_axis in 1..=9 {
            let order = StratumOrder::new(per_axis);
            let all: HashSet<u32> = (0..order.len()).map(|k| order.stratum(k)).collect();
            assert_eq!(order.len(), per_axis * per_axis);
            assert_eq!(all.len() as u32, per_axis * per_axis);
        }
        // 8 x 8: the first 4 in the four quarters, the first 16 in the sixteen 2 x 2 blocks.
        let order = StratumOrder::new(8);
        for (prefix, block) in [(4u32, 4u32), (16, 2), (64, 1)] {
            let blocks: HashSet<(u32, u32)> =
                (0..prefix).map(|k| (order.stratum(k) % 8 / block, order.stratum(k) / 8 / block)).collect();
            assert_eq!(blocks.len() as u32, prefix, "prefix {prefix}");
        }
        // The first two in different columns and rows.
        assert_eq!([order.stratum(0), order.stratum(1)], [0, 4 * 8 + 4]);
    }

    #[test]
    fn the_standard_error_is_the_closed_form_in_displayed_values() {
        let mut noise = PixelNoise::default();
        // Displayed values 0 and 1 alternately (linear 0 and 1): mean 1/2, sample variance
        // n / (4 (n - 1)), standard error sqrt(1 / (4 (n - 1))).
        for k in 0..16 {
            noise.add(Color::gray(if k % 2 == 0 { 0.0 } else { 1.0 }));
        }
        assert!((noise.standard_error() - (1.0 / 60.0f64).sqrt()).abs() < 1e-6);
        assert_eq!(noise.mean(), Color::gray(0.5));
        // Values above 1 display as 1: no noise.
        let mut bright = PixelNoise::default();
        bright.add(Color::gray(3.0));
        bright.add(Color::gray(1.0));
        assert_eq!(bright.standard_error(), 0.0);
        assert_eq!(bright.mean(), Color::gray(2.0));
        // Linear 0.5 displays as 0.7354: against 0 the error is half of that.
        let mut half = PixelNoise::default();
        half.add(Color::gray(0.5));
        half.add(Color::BLACK);
        assert!((half.standard_error() - f64::from(srgb_from_linear(0.5)) / 2.0).abs() < 1e-6);
    }

    #[test]
    fn a_pixel_stops_at_measurements_only_and_never_before_the_minimum() {
        let mut noise = PixelNoise::default();
        let settled: Vec<u32> = (1..=28)
            .filter(|_| {
                noise.add(Color::gray(0.25));
                noise.settled(64, 0.001)
            })
            .collect();
        assert_eq!(settled, (MIN_SAMPLES..=28).step_by(CHECK_EVERY as usize).collect::<Vec<_>>());
        assert_eq!(settled[0], 16);
        // A grid smaller than the minimum stops when it is done.
        let mut small = PixelNoise::default();
        let settled: Vec<u32> = (1..=4)
            .filter(|k| {
                small.add(Color::gray(if k % 2 == 0 { 0.0 } else { 1.0 }));
                small.settled(4, 0.001)
            })
            .collect();
        assert_eq!(settled, [4]);
    }
}
