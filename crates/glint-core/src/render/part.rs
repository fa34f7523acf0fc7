//! Rendering part of an image: a rectangle of its pixels, a run of each pixel's samples, or
//! both. A part's pixels are computed by the same [`PixelRenderer`] as a whole render, so
//! parts rendered apart (on other machines) assemble to the whole image bit for bit: the
//! rectangles by placing them, the runs of samples by [`super::combine_means`] over the
//! halving tree of [`super::sample_halves`].

use super::PixelSampling;
use super::{
    PixelRenderer, RenderError, RenderObserver, RenderOutput, RenderSettings, RenderStats, SamplePlan, no_preparation,
    trace_tiles,
};
use crate::film::{Film, Tile, tiles};
use crate::integrator::{CountTraversal, NoRecorder};
use crate::math::Color;
use std::sync::{Mutex, PoisonError};
use std::time::Instant;

/// Which pixels, and which of each pixel's samples, a part renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderPart {
    /// The pixels `x0..x1` by `y0..y1` of the whole image.
    pub region: Tile,
    /// The first of each pixel's samples to trace, counting from 0.
    pub first_sample: u32,
    /// How many samples from `first_sample`; each pixel is their mean.
    pub sample_count: u32,
}

impl RenderPart {
    /// All of the image: what [`super::render`] renders.
    pub fn whole(settings: &RenderSettings) -> Self {
        Self {
            region: Tile { x0: 0, y0: 0, x1: settings.width, y1: settings.height },
            first_sample: 0,
            sample_count: settings.samples_per_axis * settings.samples_per_axis,
        }
    }

    fn check(&self, settings: &RenderSettings) -> Result<(), PartError> {
        let Tile { x0, y0, x1, y1 } = self.region;
        let (width, height) = (settings.width, settings.height);
        if x0 >= x1 || y0 >= y1 || x1 > width || y1 > height {
            return Err(PartError::Region { x0, y0, x1, y1, width, height });
        }
        let samples = settings.samples_per_axis * settings.samples_per_axis;
        let (first, count) = (self.first_sample, self.sample_count);
        if count == 0 || first.checked_add(count).is_none_or(|end| end > samples) {
            return Err(PartError::Samples { first, count, samples });
        }
        // An adaptive pixel's samples are decided by its neighbours: it is one unit of work.
        if matches!(settings.sampling, PixelSampling::Adaptive { .. }) && (first, count) != (0, samples) {
            return Err(PartError::AdaptiveSamples { first, count, samples });
        }
        // A noise target decides how many of its samples a pixel takes: one unit of work too.
        if matches!(settings.sampling, PixelSampling::NoiseTarget { .. }) && (first, count) != (0, samples) {
            return Err(PartError::NoiseTargetSamples { first, count, samples });
        }
        Ok(())
    }
}

/// Why a part cannot be rendered.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PartError {
    #[error(transparent)]
    Settings(#[from] RenderError),
    #[error(
        "the region ({x0}, {y0}) to ({x1}, {y1}) is not a rectangle of pixels inside the {width}x{height} image (x0 < x1 <= {width}, y0 < y1 <= {height})"
    )]
    Region { x0: u32, y0: u32, x1: u32, y1: u32, width: u32, height: u32 },
    #[error("{}", samples_message(*first, *count, *samples))]
    Samples { first: u32, count: u32, samples: u32 },
    #[error(
        "adaptive sampling renders all of a pixel's samples at once (0 to {}), not samples {first} to {}",
        samples - 1,
        u64::from(*first) + u64::from(*count) - 1
    )]
    AdaptiveSamples { first: u32, count: u32, samples: u32 },
    #[error(
        "a noise target renders all of a pixel's samples at once (0 to {}), not samples {first} to {}",
        samples - 1,
        u64::from(*first) + u64::from(*count) - 1
    )]
    NoiseTargetSamples { first: u32, count: u32, samples: u32 },
}

fn samples_message(first: u32, count: u32, samples: u32) -> String {
    if count == 0 {
        return "a run of samples needs at least one sample".to_string();
    }
    format!(
        "samples {first} to {} are not among the pixel's {samples} samples (0 to {})",
        u64::from(first) + u64::from(count) - 1,
        samples.saturating_sub(1)
    )
}

/// Renders `part` of the image `settings` describe. The film is the region's size; the
/// statistics count the part's pixels and samples. The observer is polled and told of each
/// tile of the whole image's grid that the region touches; it is not handed their pixels.
pub fn render_part(
    scene: &crate::scene::Scene,
    settings: &RenderSettings,
    part: &RenderPart,
    observer: &dyn RenderObserver,
) -> Result<RenderOutput, PartError> {
    settings.validate()?;
    part.check(settings)?;
    Ok(super::on_threads(settings.threads, || part_in_current_pool(scene, settings, part, observer))?)
}

fn part_in_current_pool(
    scene: &crate::scene::Scene,
    settings: &RenderSettings,
    part: &RenderPart,
    observer: &dyn RenderObserver,
) -> RenderOutput {
    let start = Instant::now();
    let renderer = PixelRenderer::new(scene, settings);
    let region = part.region;
    let grid = tiles(settings.width, settings.height, settings.tile_size);
    let outside = |index: usize| grid.get(index).is_none_or(|tile| overlap(tile, &region).is_none());
    let inside = |x: u32, y: u32| x >= region.x0 && x < region.x1 && y >= region.y0 && y < region.y1;
    let (first, count) = (part.first_sample, part.sample_count);
    let plan = SamplePlan::new(count);
    let mut film = Film::new(region.width(), region.height());
    let region_pixels = Mutex::new(&mut film);
    // The part's tiles each copy what they share with the region under one lock for the
    // region's film: a tile's copy is a small fraction of the time its pixels take to render.
    let rendered = |_: usize, tile: &Tile, pixels: &[Color]| {
        let Some(shared) = overlap(tile, &region) else { return };
        let mut film = region_pixels.lock().unwrap_or_else(PoisonError::into_inner);
        for y in shared.y0..shared.y1 {
            for x in shared.x0..shared.x1 {
                let index = (y - tile.y0) as usize * tile.width() as usize + (x - tile.x0) as usize;
                film.set_pixel(x - region.x0, y - region.y0, pixels[index]);
            }
        }
    };
    let adaptive_threshold = match settings.sampling {
        PixelSampling::Adaptive { threshold } => Some(threshold),
        PixelSampling::Stratified | PixelSampling::NoiseTarget { .. } => None,
    };
    // A noise target's pixel is the whole pixel (validate refuses runs of its samples).
    let noise_target = matches!(settings.sampling, PixelSampling::NoiseTarget { .. });
    let traced = if let Some(threshold) = adaptive_threshold {
        // The region's pixels of each tile, decided by the probes of those pixels and their
        // ring, as in a whole render.
        trace_tiles(
            settings,
            observer,
            &outside,
            rendered,
            |tile, counters| overlap(tile, &region).map(|shared| renderer.probe_grid(&shared, counters)),
            |grid, x, y, counters| match grid {
                Some(grid) if inside(x, y) => renderer.pixel_in_grid(x, y, grid, threshold, counters, &mut NoRecorder),
                _ => Color::BLACK,
            },
        )
    } else if noise_target {
        trace_tiles(settings, observer, &outside, rendered, no_preparation, |_, x, y, counters| {
            if inside(x, y) { renderer.pixel(x, y, counters) } else { Color::BLACK }
        })
    } else if settings.count_traversal {
        trace_tiles(settings, observer, &outside, rendered, no_preparation, |_, x, y, counters| {
            if inside(x, y) {
                renderer.pixel_samples_recorded(x, y, first, &plan, counters, &mut CountTraversal)
            } else {
                Color::BLACK
            }
        })
    } else {
        trace_tiles(settings, observer, &outside, rendered, no_preparation, |_, x, y, counters| {
            if inside(x, y) {
                renderer.pixel_samples_recorded(x, y, first, &plan, counters, &mut NoRecorder)
            } else {
                Color::BLACK
            }
        })
    };
    let stats = RenderStats {
        rays: traced.rays,
        width: region.width(),
        height: region.height(),
        samples_per_pixel: count,
        sampling: settings.sampling,
        threads: rayon::current_num_threads(),
        tiles: traced.outcomes.iter().filter(|outcome| **outcome != super::TileOutcome::Skipped).count(),
        elapsed: start.elapsed(),
    };
    RenderOutput { film, stats, stopped: traced.stopped, tile_outcomes: traced.outcomes }
}

/// The pixels two rectangles share, if any.
fn overlap(a: &Tile, b: &Tile) -> Option<Tile> {
    let shared = Tile { x0: a.x0.max(b.x0), y0: a.y0.max(b.y0), x1: a.x1.min(b.x1), y1: a.y1.min(b.y1) };
    (shared.x0 < shared.x1 && shared.y0 < shared.y1).then_some(shared)
}
