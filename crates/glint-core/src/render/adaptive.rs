//! Adaptive anti-aliasing in the manner of POV-Ray 3.7's sampling method 1 (`+A0.3 +R3`):
//! every pixel is first sampled by two *probes*, the first and the last sample of its
//! `n x n` stratified grid (opposite corner strata, each jittered in its stratum); a pixel
//! whose probes differ from each other, or whose probes' mean differs from a neighbour's, by
//! more than a threshold gets its whole grid, and its colour is the grid's mean: the
//! stratified `n x n` image's pixel bit for bit. Every other pixel is the mean of its probes.
//!
//! POV-Ray traces one ray a pixel, compares it with the pixels to the left and above and
//! supersamples both of a pair that differs. One sample a pixel misses detail smaller than a
//! pixel: a checkerboard shrinking towards the horizon sampled once a pixel aliases into
//! bands of equal colour that no comparison between pixels sees. Two probes inside each
//! pixel see it, and all eight neighbours are asked. On whitted.toml at threshold 0.1
//! (480x270, against 10x10 samples): one centre sample and four neighbours gave 36.68 dB, one
//! jittered probe and eight neighbours 39.16 dB, two probes and eight neighbours 39.48 dB at
//! 4.5 camera rays a pixel, against 39.59 dB for the full 3x3 grid's 9.
//!
//! The probes are pure functions of their pixel: a tile traces those of its pixels and of
//! the ring of pixels around it ([`ProbeGrid`]), so the decision is the same in every tile,
//! for any thread count, tile size or resume (DESIGN.md principle 9); a lone pixel (explained,
//! or rendered in layers) traces its neighbours' probes itself and decides alike.
//!
//! The difference of two colours is POV-Ray's: `|r1 - r2| + |g1 - g2| + |b1 - b2|`, on
//! channels clamped to `[0, 1]` and raised to `1 / 2.5` (its default `Antialias_Gamma`, which
//! affects only this comparison): POV-Ray 3.7 documentation, "Anti-Aliasing Options". A
//! threshold of 0 supersamples every pixel whose probes differ at all.

use super::combine_means;
use crate::film::Tile;
use crate::math::Color;

/// The threshold `--adaptive` takes without a value: on whitted.toml within 0.1 dB of the
/// full grid's PSNR (the module's notes), where POV-Ray's default `Antialias_Threshold`, 0.3,
/// loses about 0.7 dB.
pub const DEFAULT_ADAPTIVE_THRESHOLD: f32 = 0.1;

/// POV-Ray's default `Antialias_Gamma`: the comparison's channels are raised to its inverse.
const COMPARISON_GAMMA: f32 = 2.5;

/// How a pixel's samples are chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum PixelSampling {
    /// Every pixel gets its `n x n` stratified grid.
    #[default]
    Stratified,
    /// Two probe samples; the `n x n` grid where they, or their mean and a neighbour's,
    /// differ by more than `threshold` (see the module's notes).
    Adaptive { threshold: f32 },
    /// The grid's strata in a stratified order until the standard error of the pixel's
    /// mean, in displayed values, is at most `target` (`noise_target.rs`).
    NoiseTarget { target: f32 },
}

/// A pixel's two probe samples: its grid's first and last.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probes {
    pub first: Color,
    pub last: Color,
}

impl Probes {
    /// The pixel's colour where it is not supersampled.
    #[inline]
    pub fn mean(&self) -> Color {
        combine_means(self.first, 1, self.last, 1)
    }
}

/// A colour as the comparison reads it.
#[inline]
fn compared(color: Color) -> [f32; 3] {
    color.to_array().map(|channel| {
        let channel = if channel.is_nan() { 0.0 } else { channel.clamp(0.0, 1.0) };
        channel.powf(1.0 / COMPARISON_GAMMA)
    })
}

/// Whether two colours differ by more than `threshold`.
#[inline]
pub fn probes_differ(a: Color, b: Color, threshold: f32) -> bool {
    let (a, b) = (compared(a), compared(b));
    let difference: f32 = a.iter().zip(&b).map(|(a, b)| (a - b).abs()).sum();
    difference > threshold
}

/// The pixels whose probes decide whether `(x, y)` is supersampled: itself first, then its
/// eight neighbours inside the `width x height` image, row by row.
pub fn decision_pixels(x: u32, y: u32, width: u32, height: u32) -> impl Iterator<Item = (u32, u32)> {
    let columns = [x.checked_sub(1), Some(x), (x + 1 < width).then_some(x + 1)];
    let rows = [y.checked_sub(1), Some(y), (y + 1 < height).then_some(y + 1)];
    let neighbours = rows
        .into_iter()
        .flatten()
        .flat_map(move |ny| columns.into_iter().flatten().map(move |nx| (nx, ny)))
        .filter(move |&pixel| pixel != (x, y));
    std::iter::once((x, y)).chain(neighbours)
}

/// Whether pixel `(x, y)` is supersampled, given every pixel's probes as `probes` returns
/// them.
pub fn is_supersampled(
    x: u32,
    y: u32,
    width: u32,
    height: u32,
    threshold: f32,
    mut probes: impl FnMut(u32, u32) -> Probes,
) -> bool {
    let own = probes(x, y);
    if probes_differ(own.first, own.last, threshold) {
        return true;
    }
    let mean = own.mean();
    decision_pixels(x, y, width, height).skip(1).any(|(nx, ny)| probes_differ(mean, probes(nx, ny).mean(), threshold))
}

/// The probes of a tile's pixels and of the ring of pixels around it (those inside the
/// image).
#[derive(Clone, Debug)]
pub struct ProbeGrid {
    /// The ring's corner: the tile's, one pixel up and left where the image goes on.
    x0: u32,
    y0: u32,
    width: u32,
    probes: Vec<Probes>,
}

impl ProbeGrid {
    /// Traces the probes of `tile` and its ring in the `width x height` image with `probe`,
    /// row by row.
    pub fn trace(tile: &Tile, width: u32, height: u32, mut probe: impl FnMut(u32, u32) -> Probes) -> Self {
        let x0 = tile.x0.saturating_sub(1);
        let y0 = tile.y0.saturating_sub(1);
        let x1 = (tile.x1 + 1).min(width);
        let y1 = (tile.y1 + 1).min(height);
        let mut probes = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
        for y in y0..y1 {
            for x in x0..x1 {
                probes.push(probe(x, y));
            }
        }
        Self { x0, y0, width: x1 - x0, probes }
    }

    /// The probes of `(x, y)`, which must lie in the tile or its ring.
    #[inline]
    pub fn at(&self, x: u32, y: u32) -> Probes {
        self.probes[((y - self.y0) * self.width + (x - self.x0)) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(color: Color) -> Probes {
        Probes { first: color, last: color }
    }

    #[test]
    fn the_difference_is_the_sum_of_the_channels_after_the_comparison_gamma() {
        // 0.5^(1/2.5) = 0.757858; against black that is 0.758 a channel.
        assert!(probes_differ(Color::new(0.5, 0.0, 0.0), Color::BLACK, 0.75));
        assert!(!probes_differ(Color::new(0.5, 0.0, 0.0), Color::BLACK, 0.76));
        assert!(probes_differ(Color::gray(0.5), Color::BLACK, 2.27));
        assert!(!probes_differ(Color::gray(0.5), Color::BLACK, 2.28));
        // Channels over 1 compare as 1, NaN as 0.
        assert!(!probes_differ(Color::gray(7.0), Color::WHITE, 0.0));
        assert!(!probes_differ(Color::new(f32::NAN, 0.0, 0.0), Color::BLACK, 0.0));
        assert!(!probes_differ(Color::gray(0.3), Color::gray(0.3), 0.0));
    }

    #[test]
    fn corners_and_edges_have_fewer_neighbours() {
        assert_eq!(decision_pixels(0, 0, 4, 3).collect::<Vec<_>>(), [(0, 0), (1, 0), (0, 1), (1, 1)]);
        assert_eq!(decision_pixels(3, 2, 4, 3).collect::<Vec<_>>(), [(3, 2), (2, 1), (3, 1), (2, 2)]);
        assert_eq!(decision_pixels(1, 1, 4, 3).count(), 9);
        assert_eq!(decision_pixels(0, 0, 1, 1).count(), 1);
    }

    #[test]
    fn a_step_marks_the_pixels_on_both_sides_of_it() {
        // A vertical edge between columns 2 and 3 of a 6 x 2 image.
        let probes = |x: u32, _y: u32| uniform(if x < 3 { Color::BLACK } else { Color::WHITE });
        let marked: Vec<u32> = (0..6).filter(|&x| is_supersampled(x, 1, 6, 2, 0.3, probes)).collect();
        assert_eq!(marked, [2, 3]);
    }

    #[test]
    fn probes_that_differ_mark_their_pixel_alone() {
        // Pixel 2 of a uniform row holds detail its probes disagree on, whose mean is the row's.
        let probes = |x: u32, _y: u32| {
            if x == 2 { Probes { first: Color::gray(0.2), last: Color::gray(0.6) } } else { uniform(Color::gray(0.4)) }
        };
        let marked: Vec<u32> = (0..6).filter(|&x| is_supersampled(x, 0, 6, 1, 0.3, probes)).collect();
        assert_eq!(marked, [2]);
        assert_eq!(probes(2, 0).mean(), Color::gray(0.4));
    }

    #[test]
    fn a_grid_holds_its_tile_and_ring_clipped_to_the_image() {
        let tile = Tile { x0: 0, y0: 2, x1: 3, y1: 4 };
        let grid = ProbeGrid::trace(&tile, 5, 4, |x, y| uniform(Color::new(x as f32, y as f32, 0.0)));
        // Columns 0..4 (no ring to the left of x = 0), rows 1..4 (none below the image).
        assert_eq!(grid.probes.len(), 4 * 3);
        assert_eq!(grid.at(3, 1).first, Color::new(3.0, 1.0, 0.0));
        assert_eq!(grid.at(0, 3).last, Color::new(0.0, 3.0, 0.0));
    }
}
