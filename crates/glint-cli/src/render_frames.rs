//! `glint render scene.toml --frames 1-240 -o out/frame-####.png`: the frames of an animated
//! scene, one after another, each written (atomically) as soon as it is done. A frame whose
//! file exists is skipped, so the same command run again finishes an animation that was
//! stopped, and an interrupted frame is never written, so it is never taken for done.

use crate::cli::RenderArgs;
use crate::image_assembly::ImageAssembly;
use crate::progress::TileProgress;
use crate::render_watch::RenderWatch;
use crate::startup::Startup;
use crate::stop_signals::StopRequest;
use crate::{Failure, memory_check, scene_input};
use glint_core::film::tiles;
use glint_core::render::on_threads;
use glint_io::ImageFormat;
use glint_scene::LoadedScene;
use std::path::{Path, PathBuf};

pub fn run(args: &RenderArgs, startup: &Startup) -> Result<(), Failure> {
    let stop = StopRequest::install()
        .map_err(|error| Failure::Runtime(format!("cannot install the SIGINT and SIGTERM handlers: {error}")))?;
    let Some(scene) = args.scene.as_deref() else {
        return Err(input("--frames renders an animated scene file; the built-in scene is a still"));
    };
    if args.checkpoint.is_some() || args.resume.is_some() || args.layers.is_some() {
        return Err(input(
            "--frames cannot be used with --checkpoint, --resume or --layers: each frame is written when it is done, and a rerun skips the frames on disk",
        ));
    }
    let Some((first, last)) = args.frames else { return Ok(()) };
    let loaded = scene_input::load_frame(scene, 1)?;
    let Some(frames) = loaded.frames else {
        return Err(input(format!(
            "`{}` has no [animation]; --frames renders the frames of an animated scene (docs/scene-format.md, Animation)",
            scene.display()
        )));
    };
    if last > frames {
        return Err(input(format!("--frames {first}-{last}: the scene has frames 1 to {frames}")));
    }
    let (pattern, format) = output_pattern(scene, args.output.as_deref())?;
    if args.threads == Some(0) {
        return Err(input("--threads must be at least 1"));
    }
    // Every frame is rendered and written on one pool of `--threads` threads (`on_threads`).
    let frames = Frames { args, scene, pattern: &pattern, format, startup, stop: &stop, first, last };
    let skipped = on_threads(args.threads, || frames.render_each(loaded))
        .map_err(|error| Failure::Runtime(error.to_string()))??;
    if !args.quiet && skipped > 0 {
        eprintln!("glint: {skipped} frames were on disk already and were skipped");
    }
    Ok(())
}

/// What every frame of a `--frames` render shares.
struct Frames<'a> {
    args: &'a RenderArgs,
    scene: &'a Path,
    pattern: &'a str,
    /// The format the pattern's extension names.
    format: ImageFormat,
    startup: &'a Startup,
    stop: &'a StopRequest,
    first: u32,
    last: u32,
}

impl Frames<'_> {
    /// Renders and writes the frames not on disk yet (`frame_one`, already loaded, is frame
    /// 1); how many were on disk and skipped.
    fn render_each(&self, frame_one: LoadedScene) -> Result<usize, Failure> {
        let Self { args, scene, pattern, format, startup, stop, first, last } = *self;
        let mut frame_one = Some(frame_one);
        let mut written = 0;
        let mut skipped = 0;
        for frame in first..=last {
            let path = frame_path(pattern, frame);
            if path.exists() {
                skipped += 1;
                continue;
            }
            let loaded = match frame_one.take().filter(|_| frame == 1) {
                Some(loaded) => loaded,
                None => scene_input::load_frame(scene, frame)?,
            };
            let mut settings = scene_input::settings(&loaded, &args.image)?;
            settings.threads = args.threads;
            let encoding = loaded.format.display_encoding();
            memory_check::check(&settings, memory_check::Keeping::Images, ImageAssembly::kind_for(format, encoding))?;
            let progress =
                TileProgress::new(tiles(settings.width, settings.height, settings.tile_size).len(), args.quiet);
            let watch = RenderWatch { progress: &progress, stop, checkpoint: None, startup };
            let mut image = ImageAssembly::for_output(format, encoding, settings.width, settings.height);
            let rendered = image
                .render(&loaded.built.scene, &settings, &watch, &|_| false)
                .map_err(|error| Failure::Runtime(error.to_string()))?;
            progress.finish();
            if rendered.stopped
                && let Some(signal) = stop.received()
            {
                return Err(Failure::Interrupted {
                    message: format!(
                        "glint: {}: stopped in frame {frame}, which was not written; {written} frames written. Run the same command again to render the rest: frames on disk are skipped",
                        signal.name()
                    ),
                    status: signal.exit_status(),
                });
            }
            image.write(&path, loaded.format, &settings)?;
            written += 1;
            if !args.quiet {
                eprintln!(
                    "glint: wrote {} (frame {frame} of {first}-{last}, {:.2} s)",
                    path.display(),
                    rendered.stats.elapsed.as_secs_f64()
                );
            }
        }
        Ok(skipped)
    }
}

fn input(message: impl std::fmt::Display) -> Failure {
    Failure::Input(format!("glint: error: {message}"))
}

/// The output name with `#`s for the frame number: -o's, or `SCENE-####.png`, and the image
/// format it names; checked for its #s, its format and its folder before any frame is rendered.
fn output_pattern(scene: &Path, output: Option<&Path>) -> Result<(String, ImageFormat), Failure> {
    let pattern = match output {
        Some(output) => output.display().to_string(),
        None => {
            let stem = scene.file_stem().map_or_else(|| "frame".into(), |stem| stem.to_string_lossy().into_owned());
            format!("{stem}-####.png")
        }
    };
    if !pattern.contains('#') {
        return Err(input(format!(
            "with --frames, -o names every frame: put #### where the frame number goes (`{pattern}` has none), like -o out/frame-####.png"
        )));
    }
    let example = frame_path(&pattern, 1);
    let Some(format) = ImageFormat::from_path(&example) else {
        return Err(input(format!("cannot tell the image format of `{pattern}`: use a .png, .exr or .ppm name")));
    };
    if let Some(folder) = example.parent().filter(|folder| !folder.as_os_str().is_empty())
        && !folder.is_dir()
    {
        return Err(input(format!("cannot write `{pattern}`: the folder `{}` does not exist", folder.display())));
    }
    Ok((pattern, format))
}

/// `out/frame-####.png` for frame 7: `out/frame-0007.png`; the first run of #s is the
/// number, zero-padded to their count.
pub fn frame_path(pattern: &str, frame: u32) -> PathBuf {
    let Some(start) = pattern.find('#') else { return PathBuf::from(pattern) };
    let digits = pattern[start..].chars().take_while(|c| *c == '#').count();
    let end = start + digits;
    PathBuf::from(format!("{}{frame:0digits$}{}", &pattern[..start], &pattern[end..]))
}

#[cfg(test)]
mod tests {
    use super::frame_path;
    use std::path::PathBuf;

    #[test]
    fn the_hashes_become_the_zero_padded_frame_number() {
        assert_eq!(frame_path("out/frame-####.png", 7), PathBuf::from("out/frame-0007.png"));
        assert_eq!(frame_path("f#.exr", 12), PathBuf::from("f12.exr"));
        assert_eq!(frame_path("a-##-b-##.png", 3), PathBuf::from("a-03-b-##.png"));
    }
}
