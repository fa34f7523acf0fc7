//! A render's settings: the scene's own, with the keyword arguments of `Scene.render` on top,
//! as `glint render`'s options go on top of them (glint-cli's scene_input.rs).

use crate::errors::value_error;
use glint_core::render::RenderSettings;
use pyo3::PyResult;

/// What a call may override; `None` keeps the scene's.
#[derive(Clone, Copy, Debug, Default)]
pub struct Overrides {
    pub width: Option<u32>,
    pub height: Option<u32>,
    /// Per axis, as the scene's `samples` and `glint render -s`.
    pub samples: Option<u32>,
    pub max_depth: Option<u32>,
    pub min_weight: Option<f32>,
    pub threads: Option<usize>,
}

/// The scene's settings with `overrides` on top, validated.
pub fn settings(scene: &RenderSettings, overrides: &Overrides) -> PyResult<RenderSettings> {
    let mut settings = scene.clone();
    if let Some(width) = overrides.width {
        settings.width = width;
    }
    if let Some(height) = overrides.height {
        settings.height = height;
    }
    if let Some(samples) = overrides.samples {
        settings.samples_per_axis = samples;
    }
    if let Some(depth) = overrides.max_depth {
        settings.tracer.max_depth = depth;
    }
    if let Some(weight) = overrides.min_weight {
        settings.tracer.min_weight = weight;
    }
    if let Some(threads) = overrides.threads {
        if threads == 0 {
            return Err(value_error("threads must be at least 1"));
        }
        settings.threads = Some(threads);
    }
    settings.validate().map_err(value_error)?;
    Ok(settings)
}
