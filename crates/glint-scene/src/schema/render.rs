use crate::decode::Fields;
use crate::decode::values::{Bound, boolean, choice, color, integer_in, ior, number_in};
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use glint_core::integrator::{MAX_DEPTH_LIMIT, Sampler, TirMode};
use glint_core::math::Color;
use glint_core::render::{MAX_IMAGE_SIDE, MAX_NOISE_TARGET, MAX_SAMPLES_PER_AXIS, PixelSampling, RenderSettings};
use glint_core::scene::Environment;

/// `[render]`: image size, sampling, recursion and the environment.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderDto {
    pub settings: RenderSettings,
    pub environment: Environment,
}

impl Default for RenderDto {
    fn default() -> Self {
        Self {
            settings: RenderSettings::default(),
            environment: Environment { background: Color::BLACK, ambient: Color::WHITE, outside_ior: 1.0 },
        }
    }
}

pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> RenderDto {
    let mut render = RenderDto::default();
    let Some(mut fields) = Fields::of(node, "[render]", diagnostics) else { return render };
    let settings = &mut render.settings;
    let side = i64::from(MAX_IMAGE_SIDE);
    if let Some(value) = fields.optional("width").and_then(|n| integer_in(n, 1, side, diagnostics)) {
        settings.width = value as u32;
    }
    if let Some(value) = fields.optional("height").and_then(|n| integer_in(n, 1, side, diagnostics)) {
        settings.height = value as u32;
    }
    let samples =
        fields.optional("samples").and_then(|n| integer_in(n, 1, i64::from(MAX_SAMPLES_PER_AXIS), diagnostics));
    if let Some(value) = samples {
        settings.samples_per_axis = value as u32;
    }
    // POV-Ray's `+A0.3`: adaptive sampling with that threshold, `samples` its grid.
    let adaptive = fields
        .optional("adaptive")
        .and_then(|n| number_in(n, Bound::Inclusive(0.0), Bound::Inclusive(3.0), diagnostics));
    if let Some(threshold) = adaptive {
        settings.sampling = PixelSampling::Adaptive { threshold };
    }
    // Sampling until the pixel's noise is below a target (render/noise_target.rs).
    let noise_key = fields.optional("noise_target");
    if let Some(node) = noise_key {
        if adaptive.is_some() {
            diagnostics
                .error(node.span.clone(), "`noise_target` and `adaptive` are two ways to choose a pixel's samples")
                .set_label("give one of them");
        } else if let Some(target) =
            number_in(node, Bound::Exclusive(0.0), Bound::Inclusive(f64::from(MAX_NOISE_TARGET)), diagnostics)
        {
            settings.sampling = PixelSampling::NoiseTarget { target };
        }
    }
    // Where the lens, shutter time and wavelength numbers come from across a
    // pixel's samples (glint-core's integrator/stream.rs, "Samplers").
    let samplers = [("sobol", Sampler::Sobol), ("independent", Sampler::Independent)];
    if let Some(value) = fields.optional("sampler").and_then(|n| choice(n, &samplers, diagnostics)) {
        settings.sampler = value;
    }
    let depth = fields.optional("max_depth").and_then(|n| integer_in(n, 0, i64::from(MAX_DEPTH_LIMIT), diagnostics));
    if let Some(value) = depth {
        settings.tracer.max_depth = value as u32;
    }
    let tir_modes = [("reflect", TirMode::Reflect), ("drop", TirMode::Drop)];
    if let Some(value) = fields.optional("tir").and_then(|n| choice(n, &tir_modes, diagnostics)) {
        settings.tracer.tir = value;
    }
    if let Some(value) = fields.optional("shade_inside").and_then(|n| boolean(n, diagnostics)) {
        settings.tracer.shade_inside = value;
    }
    let weight = fields
        .optional("min_weight")
        .and_then(|n| number_in(n, Bound::Inclusive(0.0), Bound::Inclusive(1.0), diagnostics));
    if let Some(value) = weight {
        settings.tracer.min_weight = value;
    }
    let environment = &mut render.environment;
    if let Some(value) = fields.optional("background").and_then(|n| color(n, diagnostics)) {
        environment.background = value;
    }
    if let Some(value) = fields.optional("ambient").and_then(|n| color(n, diagnostics)) {
        environment.ambient = value;
    }
    if let Some(value) = fields.optional("outside_ior").and_then(|n| ior(n, diagnostics)) {
        environment.outside_ior = value;
    }
    fields.finish(diagnostics);
    render
}
