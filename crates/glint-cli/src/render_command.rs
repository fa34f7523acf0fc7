use crate::cli::{RenderArgs, StatsFormat};
use crate::progress::TileProgress;
use crate::{Failure, builtin, stats_report};
use glint_core::film::tiles;
use glint_core::render::render;
use glint_io::{ImageFormat, write_image};
use glint_scene::{LoadError, LoadedScene, SceneFormat, SourceFile, load_file, load_str};
use std::path::{Path, PathBuf};

pub fn run(args: &RenderArgs) -> Result<(), Failure> {
    let (loaded, default_output) = match &args.scene {
        Some(path) => (load_file(path), default_output_for(path)),
        None => {
            (load_str(SourceFile::new(builtin::NAME, builtin::TEXT), SceneFormat::Toml), PathBuf::from(builtin::OUTPUT))
        }
    };
    let loaded = loaded.map_err(load_failure)?;
    let output = args.output.clone().unwrap_or(default_output);
    if ImageFormat::from_path(&output).is_none() {
        return Err(Failure::Input(format!(
            "glint: error: cannot tell the image format of `{}`: use a .png, .exr or .ppm name",
            output.display()
        )));
    }
    render_and_write(&loaded, args, &output)
}

fn render_and_write(loaded: &LoadedScene, args: &RenderArgs, output: &Path) -> Result<(), Failure> {
    let mut settings = loaded.built.settings.clone();
    if let Some(width) = args.width {
        settings.width = width;
    }
    if let Some(height) = args.height {
        settings.height = height;
    }
    if let Some(samples) = args.samples {
        settings.samples_per_axis = samples;
    }
    if let Some(depth) = args.max_depth {
        settings.tracer.max_depth = depth;
    }
    if let Some(weight) = args.min_weight {
        settings.tracer.min_weight = weight;
    }
    if let Some(threads) = args.threads {
        if threads == 0 {
            return Err(Failure::Input("glint: error: --threads must be at least 1".to_string()));
        }
        settings.threads = Some(threads);
    }
    settings.validate().map_err(|error| Failure::Input(format!("glint: error: {error}")))?;

    let progress = TileProgress::new(tiles(settings.width, settings.height, settings.tile_size).len(), args.quiet);
    let rendered =
        render(&loaded.built.scene, &settings, &progress).map_err(|error| Failure::Runtime(error.to_string()))?;
    progress.finish();
    write_image(output, &rendered.film).map_err(|error| Failure::Runtime(error.to_string()))?;

    let stats = &rendered.stats;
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
        Some(StatsFormat::Table) => print!("{}", stats_report::table(stats, loaded.format)),
        Some(StatsFormat::Json) => println!("{}", stats_report::json(stats, loaded.format)),
        None => {}
    }
    Ok(())
}

/// `scenes/diamond.toml` renders to `diamond.png` in the current directory.
fn default_output_for(scene: &Path) -> PathBuf {
    let stem = scene.file_stem().map_or_else(|| "glint".into(), |stem| stem.to_os_string());
    let mut name = stem;
    name.push(".png");
    PathBuf::from(name)
}

fn load_failure(error: LoadError) -> Failure {
    match error {
        LoadError::Invalid(report) => Failure::Input(report.to_string()),
        other => Failure::Input(format!("glint: error: {other}")),
    }
}
