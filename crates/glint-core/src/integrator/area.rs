//! An area light sampled adaptively, in the manner of POV-Ray's `area_light ... adaptive`
//! (POV-Ray 3.6 documentation, section 2.4.7.5): feelers go to the four corner strata of the
//! light's N x N grid first; where their transmittances agree the strata between take the
//! corners' bilinear blend and no feeler of their own, and where they disagree the grid is cut
//! into four and each quarter tested the same way, down to single strata. The first `level`
//! cuts are always made (POV-Ray's `adaptive 0` casts at least 4 feelers, `adaptive 1` at
//! least 9, `adaptive 2` at least 25). Every stratum is still shaded towards its own sampled
//! point, as the light's full grid would be, so only the shadow is interpolated. The order of
//! the tests is fixed and every number comes from the stream, so the result is as
//! deterministic as the full grid's.

use super::Tracer;
use super::counters::RayCounters;
use super::local::{SampleShare, ShadingPoint, Shadow, SurfaceTerms, area_sample, count_outcome};
use super::media::MediaStack;
use super::recorder::TraceRecorder;
use super::stream::SampleStream;
use crate::light::{AreaSampling, Light, LightSample};
use crate::math::Color;

/// Corners whose transmittances differ by no more than this in every channel agree: POV-Ray's
/// threshold for its corner test, a tenth of the light.
pub const ADAPTIVE_AGREEMENT: f32 = 0.1;

/// What is known of one stratum's shadow.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Stratum {
    Unknown,
    /// A feeler was cast: what got through.
    Cast(Color),
    /// Blended from agreeing corners.
    Interpolated(Color),
}

impl Stratum {
    #[cfg(test)]
    fn through(self) -> Option<Color> {
        match self {
            Stratum::Unknown => None,
            Stratum::Cast(through) | Stratum::Interpolated(through) => Some(through),
        }
    }
}

/// The light's grid of strata as the refinement fills it in.
struct Grid {
    side: u32,
    strata: Vec<Stratum>,
}

impl Grid {
    /// Stratum `(column, row)`'s transmittance, casting its feeler with `cast` if none was.
    fn cast(&mut self, column: u32, row: u32, cast: &mut impl FnMut(u32) -> Color) -> Color {
        let feeler = row * self.side + column;
        match self.strata[feeler as usize] {
            Stratum::Cast(through) => through,
            _ => {
                let through = cast(feeler);
                self.strata[feeler as usize] = Stratum::Cast(through);
                through
            }
        }
    }

    /// Tests the region of strata `columns x rows` (inclusive) by its corners, and fills it in
    /// or cuts it into quarters.
    fn refine(
        &mut self,
        columns: (u32, u32),
        rows: (u32, u32),
        depth: u32,
        level: u32,
        cast: &mut impl FnMut(u32) -> Color,
    ) {
        let ((x0, x1), (y0, y1)) = (columns, rows);
        let corners =
            [self.cast(x0, y0, cast), self.cast(x1, y0, cast), self.cast(x0, y1, cast), self.cast(x1, y1, cast)];
        if x1 - x0 <= 1 && y1 - y0 <= 1 {
            return; // every stratum of the region is a corner
        }
        if depth >= level && agree(&corners) {
            self.interpolate(columns, rows, &corners);
            return;
        }
        for rows in halves(rows) {
            for columns in halves(columns) {
                self.refine(columns, rows, depth + 1, level, cast);
            }
        }
    }

    /// The region's strata with no feeler of their own take the bilinear blend of `corners`
    /// (in the order `(x0, y0), (x1, y0), (x0, y1), (x1, y1)`).
    fn interpolate(&mut self, (x0, x1): (u32, u32), (y0, y1): (u32, u32), corners: &[Color; 4]) {
        let fraction =
            |at: u32, from: u32, to: u32| if to > from { (at - from) as f32 / (to - from) as f32 } else { 0.0 };
        for row in y0..=y1 {
            let ty = fraction(row, y0, y1);
            for column in x0..=x1 {
                let index = (row * self.side + column) as usize;
                if self.strata[index] == Stratum::Unknown {
                    let tx = fraction(column, x0, x1);
                    // `a + (b - a) t`, which is `a` exactly where the corners are equal.
                    let low = corners[0] + (corners[1] - corners[0]) * tx;
                    let high = corners[2] + (corners[3] - corners[2]) * tx;
                    self.strata[index] = Stratum::Interpolated(low + (high - low) * ty);
                }
            }
        }
    }
}

/// The inclusive range `from..=to` cut at its middle into two that share it, or itself when
/// it is no wider than two strata.
fn halves((from, to): (u32, u32)) -> arrayvec::ArrayVec<(u32, u32), 2> {
    let mut halves = arrayvec::ArrayVec::new();
    if to - from > 1 {
        let middle = from + (to - from) / 2;
        halves.push((from, middle));
        halves.push((middle, to));
    } else {
        halves.push((from, to));
    }
    halves
}

/// Whether the corners' transmittances are within [`ADAPTIVE_AGREEMENT`] of each other.
fn agree(corners: &[Color; 4]) -> bool {
    let channels = corners.map(Color::to_array);
    (0..3).all(|channel| {
        let values = channels.map(|rgb| rgb[channel]);
        let low = values.iter().copied().fold(f32::INFINITY, f32::min);
        let high = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        high - low <= ADAPTIVE_AGREEMENT
    })
}

impl Tracer<'_> {
    /// Area light `index`'s share at a hit: the mean of its `N^2` strata's samples, each a
    /// feeler of its own, or with `adaptive` set, its shadow refined from the corners. Each
    /// stratum is recorded as a sample of the light either way: an interpolated one with the
    /// outcome of its blended transmittance, though no feeler was cast for it (the counters
    /// count only the feelers cast, and the strata blended in
    /// [`RayCounters::shadow_interpolated`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub(super) fn area_light<R: TraceRecorder>(
        &self,
        index: usize,
        light: &Light,
        sampling: &AreaSampling,
        at: &ShadingPoint,
        surface: &SurfaceTerms,
        media: &MediaStack,
        stream: &SampleStream,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        // The feelers this light's strata cast, counted apart from the delta lights'.
        let shadow_before = counters.shadow;
        let color = self.area_light_strata(index, light, sampling, at, surface, media, stream, counters, recorder);
        counters.area_shadow += counters.shadow - shadow_before;
        color
    }

    /// [`Tracer::area_light`]'s strata, with or without adaptive refinement.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn area_light_strata<R: TraceRecorder>(
        &self,
        index: usize,
        light: &Light,
        sampling: &AreaSampling,
        at: &ShadingPoint,
        surface: &SurfaceTerms,
        media: &MediaStack,
        stream: &SampleStream,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let feelers = sampling.feelers();
        let share = 1.0 / feelers as f32;
        // The feeler's share of the estimate: the light's ambient averaged over the feelers,
        // its radiance divided by the density as well.
        let light_ambient = light.ambient() * surface.material.ambient * surface.surface_color * share;
        let sample_of = |feeler: u32| light.sample_incident(at.point, area_sample(sampling, index, feeler, stream));
        let mut color = Color::BLACK;
        let Some(level) = sampling.adaptive else {
            for feeler in 0..feelers {
                let Some(sample) = sample_of(feeler) else { continue };
                let radiance = sample.radiance * (share / sample.pdf);
                let share = SampleShare { light: index, sample: feeler, samples: feelers };
                color += self.light_sample(
                    &share,
                    &sample,
                    radiance,
                    light_ambient,
                    Shadow::Feel,
                    at,
                    surface,
                    media,
                    counters,
                    recorder,
                );
            }
            return color;
        };
        let samples: Vec<Option<LightSample>> = (0..feelers).map(sample_of).collect();
        let side = sampling.samples_per_axis;
        let mut grid = Grid { side, strata: vec![Stratum::Unknown; feelers as usize] };
        // A light that can add nothing anywhere (behind the surface, with no ambient) needs no
        // feeler at all, as the full grid's strata would each save theirs.
        let lights_surface =
            |sample: &LightSample| at.shading_normal.dot(sample.to_light) > 0.0 && !sample.radiance.is_black();
        if !light_ambient.is_black() || samples.iter().flatten().any(lights_surface) {
            let mut cast = |feeler: u32| match &samples[feeler as usize] {
                Some(sample) => {
                    let through = self.shadow_feeler::<R>(index, at, sample.target, media, counters);
                    count_outcome(through, counters);
                    through
                }
                None => Color::WHITE,
            };
            grid.refine((0, side - 1), (0, side - 1), 0, level, &mut cast);
        }
        for (feeler, sample) in (0..feelers).zip(samples.iter()) {
            let Some(sample) = sample else { continue };
            let radiance = sample.radiance * (share / sample.pdf);
            let shadow = match grid.strata[feeler as usize] {
                Stratum::Cast(through) => Shadow::Cast(through),
                Stratum::Interpolated(through) => {
                    if lights_surface(sample) || !light_ambient.is_black() {
                        counters.shadow_interpolated += 1;
                    }
                    Shadow::Blended(through)
                }
                // Not refined: the light adds nothing here, and `light_sample` sends nothing.
                Stratum::Unknown => Shadow::Cast(Color::BLACK),
            };
            let share = SampleShare { light: index, sample: feeler, samples: feelers };
            color += self.light_sample(
                &share,
                sample,
                radiance,
                light_ambient,
                shadow,
                at,
                surface,
                media,
                counters,
                recorder,
            );
        }
        color
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grid whose feelers see a fixed pattern, and which counts them.
    fn refined(side: u32, level: u32, pattern: impl Fn(u32, u32) -> Color) -> (Grid, u32) {
        let mut grid = Grid { side, strata: vec![Stratum::Unknown; (side * side) as usize] };
        let mut casts = 0;
        let mut cast = |feeler: u32| {
            casts += 1;
            pattern(feeler % side, feeler / side)
        };
        grid.refine((0, side - 1), (0, side - 1), 0, level, &mut cast);
        (grid, casts)
    }

    #[test]
    fn a_light_wholly_in_view_costs_povrays_minimum_of_feelers() {
        // POV-Ray: adaptive 0 casts 4, adaptive 1 casts 9, adaptive 2 casts 25.
        for (level, expected) in [(0, 4), (1, 9), (2, 25)] {
            let (grid, casts) = refined(17, level, |_, _| Color::WHITE);
            assert_eq!(casts, expected, "level {level}");
            assert!(grid.strata.iter().all(|stratum| stratum.through() == Some(Color::WHITE)));
        }
    }

    #[test]
    fn an_edge_across_the_grid_is_cast_where_it_runs_and_blended_elsewhere() {
        // Columns 0 to 4 of 16 blocked: the cut refines down to the edge between 4 and 5.
        let edge = |column: u32, _row: u32| if column <= 4 { Color::BLACK } else { Color::WHITE };
        let (grid, casts) = refined(16, 0, edge);
        assert!(casts < 16 * 16 / 2, "{casts}");
        for row in 0..16 {
            for column in 0..16 {
                let through = grid.strata[(row * 16 + column) as usize].through().unwrap();
                assert_eq!(through, edge(column, row), "({column}, {row})");
            }
        }
    }

    #[test]
    fn agreeing_means_within_a_tenth() {
        let grey = Color::gray;
        assert!(agree(&[grey(1.0), grey(0.95), grey(0.92), grey(1.0)]));
        assert!(!agree(&[grey(1.0), grey(1.0), grey(0.85), grey(1.0)]));
    }
}
