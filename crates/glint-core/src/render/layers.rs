//! Rendering with layers: the beauty image by the same [`PixelRenderer::pixel_recorded`] as
//! a plain render, and a recorder that splits each sample's colour at the camera ray's hit.

use super::{
    PixelRenderer, RenderError, RenderObserver, RenderSettings, RenderStats, TileOutcome, no_preparation, trace_tiles,
};
use crate::film::{LayerPixel, LayeredFilm, Tile, TileBands};
use crate::integrator::{HitRecord, LightContribution, RayCounters, RayKind, TraceRecorder};
use crate::math::{Color, Ray, Vec3A};
use crate::scene::{ObjectId, Scene};
use std::time::Instant;

/// A finished (or stopped) layered render.
#[derive(Clone, Debug)]
pub struct LayeredOutput {
    pub layers: LayeredFilm,
    pub stats: RenderStats,
    pub stopped: bool,
    /// Each tile's outcome, in the order of [`crate::film::tiles`].
    pub tile_outcomes: Vec<TileOutcome>,
}

/// Renders `scene` with every layer.
pub fn render_layers(
    scene: &Scene,
    settings: &RenderSettings,
    observer: &dyn RenderObserver,
) -> Result<LayeredOutput, RenderError> {
    settings.validate()?;
    super::on_threads(settings.threads, || layers_in_current_pool(scene, settings, observer))
}

fn layers_in_current_pool(scene: &Scene, settings: &RenderSettings, observer: &dyn RenderObserver) -> LayeredOutput {
    let start = Instant::now();
    let renderer = PixelRenderer::new(scene, settings);
    let mut layers = LayeredFilm::new(settings.width, settings.height);
    let bands = TileBands::new(layers.pixels_mut(), settings.width, settings.tile_size);
    let traced = trace_tiles(
        settings,
        observer,
        &|_| false,
        |_, tile: &Tile, pixels: &[LayerPixel]| bands.place(tile, pixels),
        no_preparation,
        |_, x, y, counters| layer_pixel(&renderer, x, y, counters),
    );
    drop(bands);
    let stats = traced.stats(settings, start.elapsed());
    LayeredOutput { layers, stats, stopped: traced.stopped, tile_outcomes: traced.outcomes }
}

/// Every layer of pixel `(x, y)`.
pub fn layer_pixel(renderer: &PixelRenderer, x: u32, y: u32, counters: &mut RayCounters) -> LayerPixel {
    let rays_before = counters.total();
    let mut recorder = LayerRecorder::default();
    let beauty = renderer.pixel_recorded(x, y, counters, &mut recorder);
    let samples = recorder.samples.max(1) as f32;
    let sums = &recorder.sums;
    LayerPixel {
        beauty,
        emissive_and_ambient: sums.emissive_and_ambient / samples,
        diffuse: sums.diffuse / samples,
        specular: sums.specular / samples,
        reflected: sums.reflected / samples,
        refracted: sums.refracted / samples,
        background: sums.background / samples,
        depth: recorder.first_depth.unwrap_or(f32::INFINITY),
        normal: if recorder.hits > 0 { recorder.normal_sum / recorder.hits as f32 } else { Vec3A::ZERO },
        albedo: recorder.albedo_sum / samples,
        object: recorder.first_object.flatten(),
        tree_depth: recorder.deepest,
        rays: counters.total() - rays_before,
    }
}

/// The additive parts of one sample, or of the sum of several.
#[derive(Clone, Copy, Debug, Default)]
struct Parts {
    emissive_and_ambient: Color,
    diffuse: Color,
    specular: Color,
    reflected: Color,
    refracted: Color,
    background: Color,
}

impl Parts {
    /// Every part scaled by `kept`: what a camera ray in an absorbing medium brings back.
    fn scaled(&self, kept: Color) -> Parts {
        Parts {
            emissive_and_ambient: self.emissive_and_ambient * kept,
            diffuse: self.diffuse * kept,
            specular: self.specular * kept,
            reflected: self.reflected * kept,
            refracted: self.refracted * kept,
            background: self.background * kept,
        }
    }

    fn add(&mut self, other: &Parts) {
        self.emissive_and_ambient += other.emissive_and_ambient;
        self.diffuse += other.diffuse;
        self.specular += other.specular;
        self.reflected += other.reflected;
        self.refracted += other.refracted;
        self.background += other.background;
    }
}

/// Splits the samples of one pixel into layers. Only the camera ray's own events and its
/// children's returned colours matter; deeper events are skipped.
#[derive(Debug, Default)]
struct LayerRecorder {
    /// Depth of the ray being traced, plus one (zero between samples).
    open: u32,
    /// The current sample's parts.
    current: Parts,
    /// What the medium the camera ray travels in kept of its light (white in a clear one).
    kept: Option<Color>,
    /// The kind and coefficient of the camera ray's child being traced.
    child: Option<(RayKind, Color)>,
    sums: Parts,
    /// The samples recorded: the pixel's grid, or in adaptive sampling perhaps its centre.
    samples: u32,
    deepest: u32,
    hits: u32,
    normal_sum: Vec3A,
    albedo_sum: Color,
    /// The first sample's depth and object, once it has been seen.
    first_depth: Option<f32>,
    first_object: Option<Option<ObjectId>>,
}

impl TraceRecorder for LayerRecorder {
    fn ray(&mut self, kind: RayKind, depth: u32, _ray: &Ray, coefficient: Color) {
        self.open += 1;
        self.deepest = self.deepest.max(depth);
        if depth == 0 {
            self.current = Parts::default();
            self.kept = None;
            self.samples += 1;
        } else if depth == 1 {
            self.child = Some((kind, coefficient));
        }
    }

    fn missed(&mut self, background: Color) {
        if self.open == 1 {
            self.current.background = background;
            self.first_object.get_or_insert(None);
            self.first_depth.get_or_insert(f32::INFINITY);
        }
    }

    fn hit(&mut self, hit: &HitRecord) {
        if self.open == 1 {
            self.hits += 1;
            self.normal_sum += hit.normal;
            self.first_object.get_or_insert(Some(hit.object));
            self.first_depth.get_or_insert(hit.surface.t);
        }
    }

    fn local(&mut self, _shaded: bool, surface_color: Color, emissive_and_ambient: Color) {
        if self.open == 1 {
            self.albedo_sum += surface_color;
            self.current.emissive_and_ambient += emissive_and_ambient;
        }
    }

    fn light(&mut self, light: &LightContribution) {
        if self.open == 1 {
            self.current.emissive_and_ambient += light.ambient;
            self.current.diffuse += light.diffuse;
            self.current.specular += light.specular;
        }
    }

    fn absorbed(&mut self, _length: f32, kept: Color) {
        if self.open == 1 {
            self.kept = Some(kept);
        }
    }

    fn done(&mut self, color: Color) {
        self.open = self.open.saturating_sub(1);
        match self.open {
            // The camera ray is done: its sample counts unless the render replaces it by black.
            0 if color.is_finite() => match self.kept {
                Some(kept) => self.sums.add(&self.current.scaled(kept)),
                None => self.sums.add(&self.current),
            },
            1 => match self.child.take() {
                Some((RayKind::Reflected, coefficient)) => self.current.reflected += coefficient * color,
                Some((RayKind::Refracted, coefficient)) => self.current.refracted += coefficient * color,
                Some((RayKind::Camera, _)) | None => {}
            },
            _ => {}
        }
    }
}
