use crate::cli::{LayersFormat, RenderArgs, StatsFormat};
use crate::progress::TileProgress;
use crate::{Failure, builtin, scene_input, stats_report};
use glint_core::film::tiles;
use glint_core::render::{RenderSettings, RenderStats, render, render_layers};
use glint_io::layers_file::{write_layer_pngs, write_layers_exr};
use glint_io::{DisplayEncoding, ImageFormat, write_image_as};
use glint_scene::{LoadedScene, SceneFormat};
use std::path::{Path, PathBuf};

pub fn run(args: &RenderArgs) -> Result<(), Failure> {
    let loaded = scene_input::load(args.scene.as_deref())?;
    let default_output = args.scene.as_deref().map_or_else(|| PathBuf::from(builtin::OUTPUT), default_output_for);
    let output = args.output.clone().unwrap_or(default_output);
    if ImageFormat::from_path(&output).is_none() {
        return Err(Failure::Input(format!(
            "glint: error: cannot tell the image format of `{}`: use a .png, .exr or .ppm name",
            output.display()
        )));
    }
    let mut settings = scene_input::settings(&loaded, &args.image)?;
    if let Some(threads) = args.threads {
        if threads == 0 {
            return Err(Failure::Input("glint: error: --threads must be at least 1".to_string()));
        }
        settings.threads = Some(threads);
    }
    settings.count_traversal = args.stats.is_some();
    let stats = match args.layers {
        None => render_image(&loaded, &settings, args.quiet, &output)?,
        Some(format) => render_with_layers(&loaded, &settings, args.quiet, &output, format)?,
    };
    if !args.quiet {
        eprintln!(
            "glint: wrote {} ({}x{}, {} samples per pixel, {:.2} s, {:.1} Mrays/s)",
            output.display(),
            stats.width,
            stats.height,
            stats.samples_per_pixel,
            stats.elapsed.as_secs_f64(),
            stats.mrays_per_second(),
        );
    }
    match args.stats {
        Some(StatsFormat::Table) => {
            print!("{}", stats_report::table(&stats, loaded.format, loaded.built.scene.lights().len()))
        }
        Some(StatsFormat::Json) => {
            println!("{}", stats_report::json(&stats, loaded.format, loaded.built.scene.lights().len()))
        }
        None => {}
    }
    Ok(())
}

fn render_image(
    loaded: &LoadedScene,
    settings: &RenderSettings,
    quiet: bool,
    output: &Path,
) -> Result<RenderStats, Failure> {
    let progress = TileProgress::new(tiles(settings.width, settings.height, settings.tile_size).len(), quiet);
    let rendered =
        render(&loaded.built.scene, settings, &progress).map_err(|error| Failure::Runtime(error.to_string()))?;
    progress.finish();
    write_image_as(output, &rendered.film, display_encoding(loaded.format))
        .map_err(|error| Failure::Runtime(error.to_string()))?;
    Ok(rendered.stats)
}

/// Renders the layers, writes the image from their beauty (the same pixels a plain render
/// makes), then the layers beside it.
fn render_with_layers(
    loaded: &LoadedScene,
    settings: &RenderSettings,
    quiet: bool,
    output: &Path,
    format: LayersFormat,
) -> Result<RenderStats, Failure> {
    let progress = TileProgress::new(tiles(settings.width, settings.height, settings.tile_size).len(), quiet);
    let rendered =
        render_layers(&loaded.built.scene, settings, &progress).map_err(|error| Failure::Runtime(error.to_string()))?;
    progress.finish();
    let layers = &rendered.layers;
    write_image_as(output, &layers.film_of(|pixel| pixel.beauty), display_encoding(loaded.format))
        .map_err(|error| Failure::Runtime(error.to_string()))?;
    let written = match format {
        LayersFormat::Exr => {
            let path = output.with_extension("layers.exr");
            write_layers_exr(&path, layers).map(|()| vec![path])
        }
        LayersFormat::Png => write_layer_pngs(output, layers),
    }
    .map_err(|error| Failure::Runtime(error.to_string()))?;
    if !quiet {
        for path in written {
            eprintln!("glint: wrote {}", path.display());
        }
    }
    Ok(rendered.stats)
}

/// The Ray Tracer Challenge's scenes are written as the book writes its canvas (8-bit codes
/// without gamma, ASCII PPM), so a student's own tracer and glint give the same files.
fn display_encoding(format: SceneFormat) -> DisplayEncoding {
    match format {
        SceneFormat::RtcYaml => DisplayEncoding::RayTracerChallenge,
        SceneFormat::Toml | SceneFormat::Json => DisplayEncoding::Srgb,
    }
}

/// `scenes/diamond.toml` renders to `diamond.png` in the current directory.
fn default_output_for(scene: &Path) -> PathBuf {
    let stem = scene.file_stem().map_or_else(|| "glint".into(), |stem| stem.to_os_string());
    let mut name = stem;
    name.push(".png");
    PathBuf::from(name)
}
