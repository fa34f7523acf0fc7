use crate::checkpoint::Checkpoint;
use crate::checkpoint_writer::CheckpointWriter;
use crate::cli::{LayersFormat, RenderArgs, StatsFormat};
use crate::image_assembly::ImageAssembly;
use crate::memory_check::Keeping;
use crate::progress::TileProgress;
use crate::render_identity::RenderIdentity;
use crate::render_watch::{RenderWatch, Watchers};
use crate::startup::Startup;
use crate::stop_signals::{StopRequest, StopSignal};
use crate::{Failure, builtin, dask_command, memory_check, render_frames, resume, scene_input};
use glint_core::film::{Film, tiles};
use glint_core::render::{RenderSettings, RenderStats, TileOutcome, on_threads, render_layers};
use glint_io::layers_file::{write_layer_pngs, write_layers_exr};
use glint_io::{ImageFormat, WriteError, write_image_releasing};
use glint_report::stats as stats_report;
use glint_scene::{LoadedScene, SceneFormat};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// How a render ended: the statistics of the tiles it rendered, and the stop signal that
/// cut it short.
struct Ended {
    stats: RenderStats,
    /// Tiles in the image, tiles finished (rendered now or taken from a checkpoint), and tiles
    /// taken from a checkpoint.
    tiles: usize,
    finished: usize,
    resumed: usize,
    stopped_by: Option<StopSignal>,
    checkpoint: Option<PathBuf>,
}

pub fn run(args: &RenderArgs, startup: &Startup) -> Result<(), Failure> {
    if let Some(address) = &args.dask {
        return dask_command::run(args, address);
    }
    if args.frames.is_some() {
        return render_frames::run(args, startup);
    }
    // First, so a signal during loading already stops gracefully rather than killing.
    let stop = StopRequest::install()
        .map_err(|error| Failure::Runtime(format!("cannot install the SIGINT and SIGTERM handlers: {error}")))?;
    let loaded = scene_input::load(args.scene.as_deref())?;
    startup.scene_loaded();
    let default_output = args.scene.as_deref().map_or_else(|| PathBuf::from(builtin::OUTPUT), default_output_for);
    let output = args.output.clone().unwrap_or(default_output);
    let Some(format) = ImageFormat::from_path(&output) else {
        return Err(Failure::Input(format!(
            "glint: error: cannot tell the image format of `{}`: use a .png, .exr or .ppm name",
            output.display()
        )));
    };
    // Before the render, not after it: a long render must not end in "no such folder".
    if let Some(folder) = output.parent().filter(|folder| !folder.as_os_str().is_empty())
        && !folder.is_dir()
    {
        return Err(Failure::Input(format!(
            "glint: error: cannot write `{}`: the folder `{}` does not exist",
            output.display(),
            folder.display()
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
    let keeping = if args.layers.is_some() {
        Keeping::Layers
    } else if args.resume.is_some() {
        Keeping::Resume
    } else if args.checkpoint.is_some() {
        Keeping::Checkpoint
    } else {
        Keeping::Images
    };
    memory_check::check(&settings, keeping, ImageAssembly::kind_for(format, loaded.format.display_encoding()))?;
    let watchers = Watchers { stop: &stop, startup };
    if args.layers.is_some() && (args.checkpoint.is_some() || args.resume.is_some()) {
        return Err(Failure::Input(
            "glint: error: --checkpoint and --resume save the image's tiles only; they cannot be used with --layers"
                .to_string(),
        ));
    }
    // The render and the writing on one pool of `--threads` threads (`on_threads`).
    let ended = on_threads(settings.threads, || match args.layers {
        None => render_image(&loaded, &settings, args, &output, format, watchers),
        Some(layers) => render_with_layers(&loaded, &settings, args.quiet, &output, format, layers, watchers),
    })
    .map_err(|error| Failure::Runtime(error.to_string()))??;
    if let Some(signal) = ended.stopped_by {
        return Err(Failure::Interrupted {
            message: stopped_message(&ended, signal, &output, format, args),
            status: signal.exit_status(),
        });
    }
    let stats = &ended.stats;
    let bound = glint_report::spawn_bound::SpawnBound::of(&loaded.built.scene);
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
        if ended.resumed > 0 {
            eprintln!(
                "glint: resumed: {} of {} tiles came from the checkpoint; the time and ray statistics cover the other {}",
                ended.resumed,
                ended.tiles,
                ended.tiles - ended.resumed
            );
        }
    }
    match args.stats {
        Some(StatsFormat::Table) => print!("{}", stats_report::table(stats, loaded.format, &bound, &startup.times())),
        Some(StatsFormat::Json) => println!("{}", stats_report::json(stats, loaded.format, &bound, &startup.times())),
        None => {}
    }
    Ok(())
}

/// `glint: SIGINT: ... partial image ...`, with how to resume when there is a checkpoint.
fn stopped_message(ended: &Ended, signal: StopSignal, output: &Path, format: ImageFormat, args: &RenderArgs) -> String {
    let unfinished = ended.tiles - ended.finished;
    let marked = match format {
        ImageFormat::Exr => "left black",
        ImageFormat::Png | ImageFormat::Ppm => "hatched in dark grey",
    };
    let mut message = format!(
        "glint: {}: stopped; wrote a partial image {}: {} of {} tiles finished, the other {unfinished} {marked}",
        signal.name(),
        output.display(),
        ended.finished,
        ended.tiles,
    );
    if let Some(checkpoint) = &ended.checkpoint {
        let scene = args.scene.as_ref().map_or_else(String::new, |scene| format!(" {}", scene.display()));
        message.push_str(&format!(
            "\nglint: the finished tiles are saved in {0}; finish with `glint render{scene} --resume {0}` and the same options",
            checkpoint.display()
        ));
    }
    message
}

fn render_image(
    loaded: &LoadedScene,
    settings: &RenderSettings,
    args: &RenderArgs,
    output: &Path,
    format: ImageFormat,
    watchers: Watchers,
) -> Result<Ended, Failure> {
    let all_tiles = tiles(settings.width, settings.height, settings.tile_size);
    let checkpoint_path = args.checkpoint.clone().or_else(|| args.resume.clone());
    let mut resumed = None;
    let mut writer = None;
    if let Some(path) = &checkpoint_path {
        let every = checkpoint_interval(args.checkpoint_every)?;
        let identity = RenderIdentity::new(&loaded.inputs, settings);
        let start = match &args.resume {
            Some(resume_path) => resume::load(resume_path, &identity, &all_tiles)?,
            None => Checkpoint { identity, tiles: vec![None; all_tiles.len()] },
        };
        resumed = args.resume.is_some().then(|| start.clone());
        writer = Some(CheckpointWriter::new(path, every, start));
    }
    let have: Vec<bool> = match &resumed {
        Some(checkpoint) => checkpoint.tiles.iter().map(Option::is_some).collect(),
        None => vec![false; all_tiles.len()],
    };
    let resumed_count = resumed.as_ref().map_or(0, Checkpoint::finished_tiles);
    let progress = TileProgress::new(all_tiles.len() - resumed_count, args.quiet);
    let Watchers { stop, startup } = watchers;
    let watch = RenderWatch { progress: &progress, stop, checkpoint: writer.as_ref(), startup };
    let mut image =
        ImageAssembly::for_output(format, loaded.format.display_encoding(), settings.width, settings.height);
    let rendered = image
        .render(&loaded.built.scene, settings, &watch, &|index| have.get(index).copied().unwrap_or(false))
        .map_err(|error| Failure::Runtime(error.to_string()))?;
    progress.finish();
    if let Some(checkpoint) = &resumed {
        for (tile, pixels) in all_tiles.iter().zip(&checkpoint.tiles) {
            if let Some(pixels) = pixels {
                image.write_tile(tile, pixels);
            }
        }
    }
    let stopped_by = if rendered.stopped { stop.received() } else { None };
    if stopped_by.is_some()
        && let Some(writer) = &writer
    {
        // The checkpoint first: it is what lets the work go on. A failure has been reported.
        let _ = writer.save();
    }
    let finished = finished_tiles(&rendered.tile_outcomes);
    if stopped_by.is_some() {
        image.mark_unfinished(format, &all_tiles, &finished);
    }
    image.write(output, loaded.format, settings)?;
    if stopped_by.is_none()
        && let Some(writer) = &writer
    {
        // The image holds every tile now; the checkpoint has done its job.
        match std::fs::remove_file(writer.path()) {
            Err(error) if error.kind() != std::io::ErrorKind::NotFound => eprintln!(
                "glint: warning: cannot remove the finished render's checkpoint `{}`: {error}",
                writer.path().display()
            ),
            _ => {}
        }
    }
    Ok(Ended {
        stats: rendered.stats,
        tiles: all_tiles.len(),
        finished: finished.iter().filter(|finished| **finished).count(),
        resumed: resumed_count,
        stopped_by,
        checkpoint: stopped_by.and(checkpoint_path),
    })
}

/// Renders the layers, writes the image from their beauty (the same pixels a plain render
/// makes), then the layers beside it.
fn render_with_layers(
    loaded: &LoadedScene,
    settings: &RenderSettings,
    quiet: bool,
    output: &Path,
    format: ImageFormat,
    layers_format: LayersFormat,
    watchers: Watchers,
) -> Result<Ended, Failure> {
    let all_tiles = tiles(settings.width, settings.height, settings.tile_size);
    let progress = TileProgress::new(all_tiles.len(), quiet);
    let Watchers { stop, startup } = watchers;
    let watch = RenderWatch { progress: &progress, stop, checkpoint: None, startup };
    let rendered =
        render_layers(&loaded.built.scene, settings, &watch).map_err(|error| Failure::Runtime(error.to_string()))?;
    progress.finish();
    let stopped_by = if rendered.stopped { stop.received() } else { None };
    let finished = finished_tiles(&rendered.tile_outcomes);
    let layers = &rendered.layers;
    let mut beauty = ImageAssembly::Film(layers.film_of(|pixel| pixel.beauty));
    if stopped_by.is_some() {
        beauty.mark_unfinished(format, &all_tiles, &finished);
    }
    beauty.write(output, loaded.format, settings)?;
    let written = match layers_format {
        LayersFormat::Exr => {
            let path = output.with_extension("layers.exr");
            write_layers_exr(&path, layers).map(|()| vec![path])
        }
        LayersFormat::Png => write_layer_pngs(output, layers),
    }
    .map_err(write_failure)?;
    if !quiet {
        for path in written {
            eprintln!("glint: wrote {}", path.display());
        }
    }
    Ok(Ended {
        stats: rendered.stats,
        tiles: all_tiles.len(),
        finished: finished.iter().filter(|finished| **finished).count(),
        resumed: 0,
        stopped_by,
        checkpoint: None,
    })
}

/// Which tiles have their pixels: rendered now, or taken from a checkpoint.
fn finished_tiles(outcomes: &[TileOutcome]) -> Vec<bool> {
    outcomes.iter().map(|outcome| *outcome != TileOutcome::Stopped).collect()
}

fn checkpoint_interval(seconds: f64) -> Result<Duration, Failure> {
    Duration::try_from_secs_f64(seconds).ok().filter(|every| !every.is_zero()).ok_or_else(|| {
        Failure::Input(format!("glint: error: --checkpoint-every must be a positive number of seconds, not {seconds}"))
    })
}

/// Writes the image on as many threads as the render had (`--threads`): converting the film
/// to 8-bit codes is most of the time an image takes to write. The film is given back while
/// the file is written (`write_image_releasing`).
pub fn write_on_render_threads(
    output: &Path,
    film: Film,
    format: SceneFormat,
    settings: &RenderSettings,
) -> Result<(), Failure> {
    on_threads(settings.threads, || write_image_releasing(output, film, format.display_encoding()))
        .map_err(|error| Failure::Runtime(error.to_string()))?
        .map_err(write_failure)?;
    Ok(())
}

/// A write error, saying what a full disk or a file-size limit (EFBIG, ENOSPC) means here:
/// the image is written to a temporary file and renamed, so the name holds no torn file.
pub fn write_failure(error: WriteError) -> Failure {
    let full = match &error {
        WriteError::Io { source, .. } => {
            matches!(source.kind(), std::io::ErrorKind::StorageFull | std::io::ErrorKind::FileTooLarge)
        }
        WriteError::UnknownFormat { .. } | WriteError::Encode { .. } => false,
    };
    if full {
        Failure::Runtime(format!(
            "{error}\nglint: the disk is full or a file-size limit was reached; nothing was written under that name"
        ))
    } else {
        Failure::Runtime(error.to_string())
    }
}

/// `scenes/diamond.toml` renders to `diamond.png` in the current directory.
fn default_output_for(scene: &Path) -> PathBuf {
    let stem = scene.file_stem().map_or_else(|| "glint".into(), |stem| stem.to_os_string());
    let mut name = stem;
    name.push(".png");
    PathBuf::from(name)
}
