//! Rendering a film: tiles on all cores, samples per pixel, statistics.
//!
//! Output is a pure function of (scene, settings): every pixel is computed on its own from
//! its coordinates, so thread count and tile order never change a bit (DESIGN.md
//! principle 9).

mod adaptive;
mod layers;
mod memory;
mod motion_sample;
mod noise_target;
mod part;
mod pool;
mod sample_tree;
mod sampler;
mod stats;

pub use adaptive::{DEFAULT_ADAPTIVE_THRESHOLD, PixelSampling, ProbeGrid, Probes, probes_differ};
pub use layers::{LayeredOutput, layer_pixel, render_layers};
pub use memory::image_bytes;
pub use noise_target::{CHECK_EVERY, MAX_NOISE_TARGET, MIN_SAMPLES, PixelNoise, StratumOrder};
pub use part::{PartError, RenderPart, render_part};
pub use pool::RenderPool;
pub use sample_tree::{SamplePlan, combine_means, sample_halves};
pub use sampler::{pixel_position, sample_offset, shutter_fraction};
pub use stats::RenderStats;

use crate::camera::FilmRays;
use crate::film::{Film, Tile, TileBands, tiles};
use crate::integrator::{
    CountTraversal, MAX_DEPTH_LIMIT, MediaStack, NoRecorder, RayCounters, RayState, SamplePurpose, SampleStream,
    Sampler, TraceRecorder, Tracer, TracerOptions,
};
use crate::math::Color;
use crate::math::motion::Shutter;
use crate::scene::Scene;
use adaptive::is_supersampled;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The largest width or height glint renders.
pub const MAX_IMAGE_SIDE: u32 = 16_384;
/// The most samples per axis of a pixel (so at most 64 x 64 per pixel).
pub const MAX_SAMPLES_PER_AXIS: u32 = 64;

/// How to render.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    pub width: u32,
    pub height: u32,
    /// `n` for `n x n` stratified samples per pixel (in adaptive sampling, of the pixels it
    /// supersamples).
    pub samples_per_axis: u32,
    /// Every pixel's grid, or two probe samples and the grid only where they or their
    /// neighbours' differ.
    pub sampling: PixelSampling,
    /// Where the distributed dimensions' numbers (lens, time, wavelength, area lights, glossy
    /// lobes) come from across a pixel's samples; one sample a pixel draws the independent
    /// numbers whatever this says.
    pub sampler: Sampler,
    pub tracer: TracerOptions,
    /// Tile edge in pixels.
    pub tile_size: u32,
    /// Worker threads; `None` uses the rayon pool the render is called on: rayon's global pool
    /// (one thread per core), or a [`RenderPool`] that runs it.
    pub threads: Option<usize>,
    /// Count BVH nodes and items per kind of ray into the statistics (costs a few percent).
    pub count_traversal: bool,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            width: 800,
            height: 600,
            samples_per_axis: 1,
            sampling: PixelSampling::Stratified,
            sampler: Sampler::default(),
            tracer: TracerOptions::default(),
            tile_size: 16,
            threads: None,
            count_traversal: false,
        }
    }
}

/// Settings that cannot be rendered.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RenderError {
    #[error("the image size {width}x{height} has no pixels")]
    EmptyImage { width: u32, height: u32 },
    #[error("the image size {width}x{height} exceeds the limit of {MAX_IMAGE_SIDE} pixels per side")]
    ImageTooLarge { width: u32, height: u32 },
    #[error("{0} samples per axis exceeds the limit of {MAX_SAMPLES_PER_AXIS}")]
    TooManySamples(u32),
    #[error("samples per axis must be at least 1")]
    NoSamples,
    #[error("max depth {0} exceeds the limit of {MAX_DEPTH_LIMIT}")]
    DepthTooLarge(u32),
    #[error("the minimum ray weight must be a number from 0 to 1, not {0}")]
    MinWeight(f32),
    #[error("the adaptive sampling threshold must be a number from 0 to 3, not {0}")]
    AdaptiveThreshold(f32),
    #[error("the noise target must be a number above 0 and at most {MAX_NOISE_TARGET}, not {0}")]
    NoiseTarget(f32),
    #[error("cannot start {threads} render threads: {reason}")]
    ThreadPool { threads: usize, reason: String },
}

impl RenderSettings {
    pub fn validate(&self) -> Result<(), RenderError> {
        let (width, height) = (self.width, self.height);
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyImage { width, height });
        }
        if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
            return Err(RenderError::ImageTooLarge { width, height });
        }
        if self.samples_per_axis == 0 {
            return Err(RenderError::NoSamples);
        }
        if self.samples_per_axis > MAX_SAMPLES_PER_AXIS {
            return Err(RenderError::TooManySamples(self.samples_per_axis));
        }
        if self.tracer.max_depth > MAX_DEPTH_LIMIT {
            return Err(RenderError::DepthTooLarge(self.tracer.max_depth));
        }
        if !(0.0..=1.0).contains(&self.tracer.min_weight) {
            return Err(RenderError::MinWeight(self.tracer.min_weight));
        }
        // Three channels each differ by at most 1.
        if let PixelSampling::Adaptive { threshold } = self.sampling
            && !(0.0..=3.0).contains(&threshold)
        {
            return Err(RenderError::AdaptiveThreshold(threshold));
        }
        if let PixelSampling::NoiseTarget { target } = self.sampling
            && !(target > 0.0 && target <= MAX_NOISE_TARGET)
        {
            return Err(RenderError::NoiseTarget(target));
        }
        Ok(())
    }
}

/// Hooks for whoever waits on a render: progress, and a way to stop early.
pub trait RenderObserver: Sync {
    /// Called after each tile, from the worker that finished it.
    fn tile_finished(&self, _finished: usize, _total: usize) {}
    /// Polled before each tile starts; once true, remaining tiles are skipped.
    fn should_stop(&self) -> bool {
        false
    }
    /// Called with each finished tile's pixels (row by row within the tile), before
    /// [`Self::tile_finished`], by [`render`] and [`render_tiles`]: a checkpoint keeps them.
    fn tile_rendered(&self, _index: usize, _tile: &Tile, _pixels: &[Color]) {}
}

/// What became of one tile of a render.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TileOutcome {
    /// Its pixels are in the film.
    Rendered,
    /// The caller asked to skip it (it already has the pixels, from a checkpoint); black.
    Skipped,
    /// The observer stopped the render before it started; black.
    Stopped,
}

/// An observer that watches nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct Unobserved;

impl RenderObserver for Unobserved {}

/// A finished (or stopped) render.
#[derive(Clone, Debug)]
pub struct RenderOutput {
    pub film: Film,
    pub stats: RenderStats,
    /// Whether the observer stopped it before every tile was done (those tiles are black).
    pub stopped: bool,
    /// Each tile's outcome, in the order of [`tiles`].
    pub tile_outcomes: Vec<TileOutcome>,
}

/// Everything a pixel's samples need, prepared once per render.
#[derive(Clone, Debug)]
pub struct PixelRenderer<'scene> {
    tracer: Tracer<'scene>,
    rays: FilmRays,
    camera_media: MediaStack,
    samples_per_axis: u32,
    sampling: PixelSampling,
    /// The settings' sampler, or the independent one for one sample a pixel.
    sampler: Sampler,
    width: u32,
    height: u32,
    /// The halving tree of all of a pixel's samples.
    pixel_plan: SamplePlan,
    /// The order of the grid's strata for a noise target (of a 1 x 1 grid otherwise).
    stratum_order: StratumOrder,
    /// The shutter of a scene with motion blur: each sample then draws its time.
    shutter: Option<Shutter>,
}

impl<'scene> PixelRenderer<'scene> {
    pub fn new(scene: &'scene Scene, settings: &RenderSettings) -> Self {
        let tracer = Tracer::new(scene, settings.tracer).with_wavelength_jitter(settings.samples_per_axis > 1);
        Self {
            tracer,
            rays: scene.camera().film_rays(settings.width, settings.height),
            camera_media: tracer.camera_media(),
            samples_per_axis: settings.samples_per_axis,
            sampling: settings.sampling,
            // One sample a pixel has no set of samples to spread: it draws the numbers it
            // always has, bit for bit (integrator/stream.rs, "Samplers").
            sampler: if settings.samples_per_axis > 1 { settings.sampler } else { Sampler::Independent },
            width: settings.width,
            height: settings.height,
            pixel_plan: SamplePlan::new(settings.samples_per_axis * settings.samples_per_axis),
            stratum_order: StratumOrder::new(match settings.sampling {
                PixelSampling::NoiseTarget { .. } => settings.samples_per_axis,
                PixelSampling::Stratified | PixelSampling::Adaptive { .. } => 1,
            }),
            shutter: scene.shutter(),
        }
    }

    /// The colour of pixel `(x, y)`: the mean of its samples. The one function both a
    /// render and anything explaining a pixel call.
    pub fn pixel(&self, x: u32, y: u32, counters: &mut RayCounters) -> Color {
        self.pixel_recorded(x, y, counters, &mut NoRecorder)
    }

    /// [`Self::pixel`], reporting the ray tree of every sample its colour is the mean of to
    /// `recorder`, in sample order. In adaptive sampling the probes that decide it are traced
    /// unreported (see [`Self::pixel_in_grid`] for a tile's pixels, which share them).
    pub fn pixel_recorded<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        match self.sampling {
            PixelSampling::Stratified => self.pixel_samples_recorded(x, y, 0, &self.pixel_plan, counters, recorder),
            PixelSampling::Adaptive { threshold } => self.lone_adaptive_pixel(x, y, threshold, counters, recorder),
            PixelSampling::NoiseTarget { target } => self.noise_target_pixel(x, y, target, counters, recorder),
        }
    }

    /// An adaptive pixel on its own, its neighbours' probes traced to decide it. Kept out of
    /// line: inlined into every caller of [`Self::pixel_recorded`] it cost stratified renders
    /// 3 % of their instructions (whitted, callgrind).
    #[inline(never)]
    fn lone_adaptive_pixel<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        threshold: f32,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let mut decision_counters = RayCounters::default();
        let supersampled = is_supersampled(x, y, self.width, self.height, threshold, |cx, cy| {
            self.probes(cx, cy, &mut decision_counters, &mut NoRecorder)
        });
        counters.merge(&decision_counters);
        self.adaptive_pixel(x, y, supersampled, counters, recorder)
    }

    /// Pixel `(x, y)` of a tile in adaptive sampling, decided by the probes of `grid` (the
    /// tile's and its ring's): the same colour as [`Self::pixel_recorded`]'s.
    pub fn pixel_in_grid<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        grid: &ProbeGrid,
        threshold: f32,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let supersampled = is_supersampled(x, y, self.width, self.height, threshold, |cx, cy| grid.at(cx, cy));
        if supersampled && !R::RECORDS {
            // The grid's mean, its first and last samples taken from the probes: the same
            // values, so the same bits.
            counters.supersampled_pixels += 1;
            let probes = grid.at(x, y);
            let last = self.pixel_plan.count() - 1;
            let tree_rays_before = counters.tree_rays();
            let mean = self.pixel_plan.mean(|index| match index {
                0 => probes.first,
                index if index == last => probes.last,
                index => self.sample_recorded(x, y, index, counters, recorder),
            });
            counters.most_tree_rays_per_pixel =
                counters.most_tree_rays_per_pixel.max(counters.tree_rays() - tree_rays_before);
            counters.pixels += 1;
            return mean;
        }
        if supersampled {
            return self.adaptive_pixel(x, y, true, counters, recorder);
        }
        // The probes are the pixel: traced once more only where a recorder listens.
        if R::RECORDS {
            return self.adaptive_pixel(x, y, false, counters, recorder);
        }
        counters.pixels += 1;
        grid.at(x, y).mean()
    }

    /// An adaptive pixel once decided: the mean of its grid, or of its two probes.
    fn adaptive_pixel<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        supersampled: bool,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        if supersampled {
            counters.supersampled_pixels += 1;
            return self.pixel_samples_recorded(x, y, 0, &self.pixel_plan, counters, recorder);
        }
        counters.pixels += 1;
        self.probes(x, y, counters, recorder).mean()
    }

    /// The two probes of pixel `(x, y)` in adaptive sampling: its grid's first and last
    /// samples, in opposite corner strata (one sample, twice, for a grid of one).
    pub fn probes<R: TraceRecorder>(&self, x: u32, y: u32, counters: &mut RayCounters, recorder: &mut R) -> Probes {
        let last = self.samples_per_axis * self.samples_per_axis - 1;
        let first = self.sample_recorded(x, y, 0, counters, recorder);
        if last == 0 {
            return Probes { first, last: first };
        }
        Probes { first, last: self.sample_recorded(x, y, last, counters, recorder) }
    }

    /// The probes of `tile` and its ring, for [`Self::pixel_in_grid`].
    pub fn probe_grid(&self, tile: &Tile, counters: &mut RayCounters) -> ProbeGrid {
        ProbeGrid::trace(tile, self.width, self.height, |x, y| self.probes(x, y, counters, &mut NoRecorder))
    }

    /// The mean of samples `first..first + plan.count()` of pixel `(x, y)`, counted as one
    /// pixel: [`Self::pixel_recorded`] is this over all of its samples. Where the run is a
    /// node of the halving tree ([`sample_halves`]) it is the very value the whole pixel's
    /// mean is made from, so runs rendered apart combine to the pixel bit for bit.
    pub fn pixel_samples_recorded<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        first: u32,
        plan: &SamplePlan,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let tree_rays_before = counters.tree_rays();
        let mean = plan.mean(|index| self.sample_recorded(x, y, first + index, counters, recorder));
        let tree_rays = counters.tree_rays() - tree_rays_before;
        counters.most_tree_rays_per_pixel = counters.most_tree_rays_per_pixel.max(tree_rays);
        counters.pixels += 1;
        mean
    }

    pub fn samples_per_pixel(&self) -> u32 {
        self.samples_per_axis * self.samples_per_axis
    }

    /// One sample of pixel `(x, y)`.
    pub fn sample(&self, x: u32, y: u32, index: u32, counters: &mut RayCounters) -> Color {
        self.sample_recorded(x, y, index, counters, &mut NoRecorder)
    }

    /// [`Self::sample`], reporting its ray tree to `recorder`. A sample whose colour is not
    /// finite counts as black; the recorder has seen the colour the tree returned.
    pub fn sample_recorded<R: TraceRecorder>(
        &self,
        x: u32,
        y: u32,
        index: u32,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        // Every number the sample draws comes from its stream, keyed by the pixel and the
        // sample alone (principle 9): here its place in the pixel (and, for a camera with a
        // lens or a shutter, its point on the lens and its time), below at each hit.
        let stream = SampleStream::new(x, y, index).with_sampler(self.sampler);
        let (dx, dy) = pixel_position(&stream, index, self.samples_per_axis);
        let (film_x, film_y) = (x as f32 + dx, y as f32 + dy);
        if let Some(shutter) = self.shutter {
            return self.sample_in_motion(x, y, index, (film_x, film_y), &stream, shutter, counters, recorder);
        }
        // A pinhole draws no lens numbers and computes its ray as it always has; a thin
        // lens takes its point from the sample's own Lens dimensions.
        let ray = if self.rays.has_lens() {
            self.rays.lens_ray(film_x, film_y, stream.get_2d(SamplePurpose::Lens))
        } else {
            self.rays.ray(film_x, film_y)
        };
        counters.camera += 1;
        let color = self.tracer.trace(&ray, &RayState::camera(self.camera_media, stream), counters, recorder);
        if color.is_finite() {
            color
        } else {
            counters.non_finite_samples += 1;
            Color::BLACK
        }
    }
}

/// Renders `scene` with `settings`, reporting to `observer`.
pub fn render(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
) -> Result<RenderOutput, RenderError> {
    render_tiles(scene, settings, observer, &|_| false)
}

/// [`render`], leaving out the tiles (indices into [`tiles`]) for which `skip` is true: they
/// stay black and count as [`TileOutcome::Skipped`]. Every other tile gets the same bits as in
/// a full render, since a pixel depends only on its coordinates (principle 9), so a resumed
/// render matches an uninterrupted one. The statistics cover the rendered tiles only.
pub fn render_tiles(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
    skip: &(dyn Fn(usize) -> bool + Sync),
) -> Result<RenderOutput, RenderError> {
    settings.validate()?;
    on_threads(settings.threads, || render_in_current_pool(scene, settings, observer, skip))
}

/// Runs `work` on a rayon pool of `threads` worker threads, or on rayon's global pool (one
/// per core) for `None`: how a render keeps to `--threads`, and how the work after it (such
/// as encoding the image) can keep to the same number. Called from a pool of `threads`
/// threads, it runs `work` there: a caller that renders and then writes the image on one
/// pool starts its threads once (the threads of a pool started for the writing alone are
/// sometimes late to join it, docs/performance.md).
pub fn on_threads<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> Result<T, RenderError> {
    match threads {
        None => Ok(work()),
        Some(threads) if rayon::current_thread_index().is_some() && rayon::current_num_threads() == threads => {
            Ok(work())
        }
        Some(threads) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .map_err(|error| RenderError::ThreadPool { threads, reason: error.to_string() })?;
            Ok(pool.install(work))
        }
    }
}

fn render_in_current_pool(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
    skip: &(dyn Fn(usize) -> bool + Sync),
) -> RenderOutput {
    let mut film = Film::new(settings.width, settings.height);
    let bands = TileBands::new(film.pixels_mut(), settings.width, settings.tile_size);
    let placed = render_placed_in_current_pool(scene, settings, observer, skip, &|tile, pixels| {
        bands.place(tile, pixels);
    });
    drop(bands);
    RenderOutput { film, stats: placed.stats, stopped: placed.stopped, tile_outcomes: placed.tile_outcomes }
}

/// A render whose tiles went to the caller's `place` rather than into a film.
#[derive(Clone, Debug)]
pub struct PlacedRender {
    pub stats: RenderStats,
    /// Whether the observer stopped it before every tile was done.
    pub stopped: bool,
    /// Each tile's outcome, in the order of [`tiles`].
    pub tile_outcomes: Vec<TileOutcome>,
}

/// [`render_tiles`] without a film: each finished tile's pixels go to the observer, then to
/// `place`, on the thread that rendered them, and nowhere else. A caller that needs only
/// 8-bit codes keeps those (3 bytes a pixel) and never writes the 16 bytes a pixel of a
/// linear film, which at 1920x1080 is 33 MB of memory first touched page by page (whitted
/// 1920x1080, 2 threads: docs/performance.md). The pixels are the same as in a film.
pub fn render_tiles_placed(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
    skip: &(dyn Fn(usize) -> bool + Sync),
    place: &(dyn Fn(&Tile, &[Color]) + Sync),
) -> Result<PlacedRender, RenderError> {
    settings.validate()?;
    on_threads(settings.threads, || render_placed_in_current_pool(scene, settings, observer, skip, place))
}

fn render_placed_in_current_pool(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
    skip: &(dyn Fn(usize) -> bool + Sync),
    place: &(dyn Fn(&Tile, &[Color]) + Sync),
) -> PlacedRender {
    let start = Instant::now();
    let renderer = PixelRenderer::new(scene, settings);
    let rendered = |index: usize, tile: &Tile, pixels: &[Color]| {
        observer.tile_rendered(index, tile, pixels);
        place(tile, pixels);
    };
    let traced = match (settings.sampling, settings.count_traversal) {
        (PixelSampling::Stratified | PixelSampling::NoiseTarget { .. }, true) => {
            trace_tiles(settings, observer, skip, rendered, no_preparation, |_, x, y, counters| {
                renderer.pixel_recorded(x, y, counters, &mut CountTraversal)
            })
        }
        (PixelSampling::Stratified | PixelSampling::NoiseTarget { .. }, false) => {
            trace_tiles(settings, observer, skip, rendered, no_preparation, |_, x, y, counters| {
                renderer.pixel(x, y, counters)
            })
        }
        (PixelSampling::Adaptive { threshold }, true) => trace_tiles(
            settings,
            observer,
            skip,
            rendered,
            |tile, counters| renderer.probe_grid(tile, counters),
            |grid, x, y, counters| renderer.pixel_in_grid(x, y, grid, threshold, counters, &mut CountTraversal),
        ),
        (PixelSampling::Adaptive { threshold }, false) => trace_tiles(
            settings,
            observer,
            skip,
            rendered,
            |tile, counters| renderer.probe_grid(tile, counters),
            |grid, x, y, counters| renderer.pixel_in_grid(x, y, grid, threshold, counters, &mut NoRecorder),
        ),
    };
    let stats = traced.stats(settings, start.elapsed());
    PlacedRender { stats, stopped: traced.stopped, tile_outcomes: traced.outcomes }
}

/// A tile preparation for [`trace_tiles`] where pixels share nothing.
#[inline(always)]
pub(crate) fn no_preparation(_: &Tile, _: &mut RayCounters) {}

/// What became of a render's tiles, and the summed counters.
pub(crate) struct TracedTiles {
    pub tiles: Vec<Tile>,
    pub outcomes: Vec<TileOutcome>,
    pub rays: RayCounters,
    pub stopped: bool,
}

impl TracedTiles {
    pub fn stats(&self, settings: &RenderSettings, elapsed: Duration) -> RenderStats {
        RenderStats {
            rays: self.rays.clone(),
            width: settings.width,
            height: settings.height,
            samples_per_pixel: settings.samples_per_axis * settings.samples_per_axis,
            sampling: settings.sampling,
            threads: rayon::current_num_threads(),
            tiles: self.tiles.len(),
            elapsed,
        }
    }
}

/// Runs `shade` on every pixel of every tile `skip` leaves, after `prepare` on the tile (what
/// the tile's pixels share: adaptive sampling's probes), on every thread of the current
/// rayon pool, handing each finished tile's pixels to `rendered` on the thread that made them
/// (which copies them into place: no tile's pixels outlive it).
///
/// The threads take the tiles in order from one counter, so the image fills from the top
/// down, and no thread idles while a tile is left (a thread that meets a run of costly tiles,
/// glass-stack's tumbler, holds up no other). Each thread sums its own tiles' counters; they
/// are integers (counts and maxima), so the total is the same in any order, and as
/// reproducible as the pixels. No tile's counters are kept until the render ends, to be
/// written and read back (docs/performance.md).
pub(crate) fn trace_tiles<P, T, G, F, R>(
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
    skip: &(dyn Fn(usize) -> bool + Sync),
    rendered: R,
    prepare: G,
    shade: F,
) -> TracedTiles
where
    G: Fn(&Tile, &mut RayCounters) -> T + Sync,
    F: Fn(&T, u32, u32, &mut RayCounters) -> P + Sync,
    R: Fn(usize, &Tile, &[P]) + Sync,
{
    let tiles = tiles(settings.width, settings.height, settings.tile_size);
    let finished = AtomicUsize::new(0);
    let next = AtomicUsize::new(0);
    let by_thread: Vec<(RayCounters, Vec<(usize, TileOutcome)>)> = rayon::broadcast(|_| {
        let mut rays = RayCounters::default();
        let mut outcomes = Vec::new();
        loop {
            let index = next.fetch_add(1, Ordering::Relaxed);
            let Some(tile) = tiles.get(index) else {
                return (rays, outcomes);
            };
            let outcome = if skip(index) {
                TileOutcome::Skipped
            } else if observer.should_stop() {
                TileOutcome::Stopped
            } else {
                let prepared = prepare(tile, &mut rays);
                let mut pixels = Vec::with_capacity(tile.pixel_count());
                for y in tile.y0..tile.y1 {
                    for x in tile.x0..tile.x1 {
                        pixels.push(shade(&prepared, x, y, &mut rays));
                    }
                }
                rendered(index, tile, &pixels);
                let done = finished.fetch_add(1, Ordering::Relaxed) + 1;
                observer.tile_finished(done, tiles.len());
                TileOutcome::Rendered
            };
            outcomes.push((index, outcome));
        }
    });
    let mut rays = RayCounters::default();
    let mut outcomes = vec![TileOutcome::Skipped; tiles.len()];
    for (thread_rays, thread_outcomes) in by_thread {
        rays.merge(&thread_rays);
        for (index, outcome) in thread_outcomes {
            outcomes[index] = outcome;
        }
    }
    let stopped = outcomes.contains(&TileOutcome::Stopped);
    TracedTiles { tiles, outcomes, rays, stopped }
}
