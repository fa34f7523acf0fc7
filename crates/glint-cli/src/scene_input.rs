//! Loading the scene a command names (or the built-in one) and applying the image options,
//! shared by `render` and `explain` so a pixel means the same in both.

use crate::Failure;
use crate::builtin;
use crate::cli::ImageArgs;
use glint_core::render::{PixelSampling, RenderSettings};
use glint_scene::{LoadError, LoadOptions, LoadedScene, SceneFormat, SourceFile, load_file, load_file_with, load_str};
use std::path::Path;

/// The scene at `path`, or the built-in scene without one.
pub fn load(path: Option<&Path>) -> Result<LoadedScene, Failure> {
    let loaded = match path {
        Some(path) => load_file(path),
        None => load_str(SourceFile::new(builtin::NAME, builtin::TEXT), SceneFormat::Toml),
    };
    loaded.map_err(load_failure)
}

/// Frame `frame` of the animated scene at `path`.
pub fn load_frame(path: &Path, frame: u32) -> Result<LoadedScene, Failure> {
    load_file_with(path, &LoadOptions { frame, ..LoadOptions::default() }).map_err(load_failure)
}

/// The scene's own settings with the command line's image options on top, validated.
pub fn settings(loaded: &LoadedScene, image: &ImageArgs) -> Result<RenderSettings, Failure> {
    let mut settings = loaded.built.settings.clone();
    if let Some(width) = image.width {
        settings.width = width;
    }
    if let Some(height) = image.height {
        settings.height = height;
    }
    if let Some(samples) = image.samples {
        settings.samples_per_axis = samples;
    }
    if let Some(threshold) = image.adaptive {
        settings.sampling = PixelSampling::Adaptive { threshold };
    }
    if let Some(target) = image.noise_target {
        settings.sampling = PixelSampling::NoiseTarget { target };
    }
    if let Some(sampler) = image.sampler {
        settings.sampler = sampler.sampler();
    }
    if let Some(depth) = image.max_depth {
        settings.tracer.max_depth = depth;
    }
    if let Some(weight) = image.min_weight {
        settings.tracer.min_weight = weight;
    }
    settings.validate().map_err(|error| Failure::Input(format!("glint: error: {error}")))?;
    Ok(settings)
}

fn load_failure(error: LoadError) -> Failure {
    match error {
        LoadError::Invalid(report) => Failure::Input(report.to_string()),
        other => Failure::Input(format!("glint: error: {other}")),
    }
}
