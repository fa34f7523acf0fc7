//! The command line: `glint [render|explain|check|presets|diff|bench] ...`.

use clap::{Args, Parser, Subcommand, ValueEnum};
use glint_core::integrator::Sampler;
use glint_report::explain::View;
use std::path::PathBuf;

/// glint: a recursive (Whitted-style) ray tracer.
///
/// With no command, renders the built-in scene (a mirror ball and a glass ball over a
/// checkerboard) to glint.png.
#[derive(Debug, Parser)]
#[command(name = "glint", version, about, long_about, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene to PNG, OpenEXR or PPM.
    Render(RenderArgs),
    /// Show the ray tree of one pixel: every ray, hit, shadow feeler and what each added.
    Explain(ExplainArgs),
    /// Validate scene files without rendering; report every error.
    Check(CheckArgs),
    /// List the ready materials and the named refractive indices.
    Presets,
    /// Compare two PNG images: PSNR, largest difference, share of pixels that differ.
    Diff(DiffArgs),
    /// Measure hierarchy build and ray traversal on a mesh (default: the Stanford dragon).
    Bench(BenchArgs),
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Mesh to measure (.ply or .obj) [default: bench/.cache/models/dragon.ply, fetched by
    /// bench/fetch-models.sh]
    #[arg(long, value_name = "FILE")]
    pub mesh: Option<PathBuf>,
    /// Incoherent rays: random origins inside the mesh's bounds, random directions.
    #[arg(long, default_value_t = 1_000_000)]
    pub rays: usize,
    /// Primary rays: one per pixel of a WIDTH x HEIGHT view framing the mesh.
    #[arg(long, default_value_t = 1920)]
    pub width: u32,
    #[arg(long, default_value_t = 1080)]
    pub height: u32,
    /// Runs of each measurement; the best is reported.
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    /// Also write the rays to this directory, for bench/embree/ to trace the same ones.
    #[arg(long, value_name = "DIR")]
    pub export_rays: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct DiffArgs {
    pub first: PathBuf,
    pub second: PathBuf,
    /// Count pixels with a channel differing by more than this many 8-bit codes.
    #[arg(long, default_value_t = 2)]
    pub threshold: u8,
    /// Exit with status 1 when the PSNR is below this many dB.
    #[arg(long, value_name = "DB")]
    pub min_psnr: Option<f64>,
}

/// The options that decide what a pixel is: shared by `render` and `explain`, so a pixel
/// means the same in both.
#[derive(Debug, Args, Default, Clone)]
pub struct ImageArgs {
    /// Image width in pixels (overrides the scene's `[render]` width).
    #[arg(short = 'W', long, value_name = "PIXELS")]
    pub width: Option<u32>,

    /// Image height in pixels.
    #[arg(short = 'H', long, value_name = "PIXELS")]
    pub height: Option<u32>,

    /// Samples per pixel along each axis: 3 means 3x3 stratified samples.
    #[arg(short, long, value_name = "N")]
    pub samples: Option<u32>,

    /// Adaptive anti-aliasing, as POV-Ray's `+A0.3 +R3`: two probe samples a pixel, and the
    /// --samples grid only where they, or they and a neighbour's, differ by more than
    /// THRESHOLD (the sum of the channels' differences after gamma 2.5; 0 to 3) [default: 0.1].
    #[arg(long, value_name = "THRESHOLD", num_args = 0..=1, require_equals = true, default_missing_value = "0.1")]
    pub adaptive: Option<f32>,

    /// Sample each pixel until the standard error of its mean is at most TARGET in every
    /// channel (displayed values, 0 to 1: 0.01 is about 40 dB PSNR), checked every 4
    /// samples from 16, up to the --samples grid: for soft shadows, glossy rays and focal
    /// blur, where a settled pixel then costs a few samples.
    #[arg(long, value_name = "TARGET", conflicts_with = "adaptive")]
    pub noise_target: Option<f32>,

    /// Where the lens, shutter time and wavelength numbers come from across a
    /// pixel's samples (overrides the scene's `[render]` sampler) [default: the scene's,
    /// else sobol].
    #[arg(long, value_enum, value_name = "SAMPLER")]
    pub sampler: Option<SamplerArg>,

    /// Deepest recursion level (reflected and refracted bounces).
    #[arg(short = 'd', long, value_name = "N")]
    pub max_depth: Option<u32>,

    /// Skip reflected and refracted rays whose weight falls below this (0 traces every
    /// branch to the depth limit) [default: the scene's, else 0.001].
    #[arg(long, value_name = "WEIGHT")]
    pub min_weight: Option<f32>,
}

#[derive(Debug, Args, Default)]
pub struct RenderArgs {
    /// Scene file (.toml or .json); without one, the built-in scene.
    pub scene: Option<PathBuf>,

    /// Output image; the format follows the extension (.png, .exr, .ppm).
    /// [default: the scene's name with .png, in the current directory; glint.png for the
    /// built-in scene]
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    #[command(flatten)]
    pub image: ImageArgs,

    /// Worker threads [default: one per core].
    #[arg(short, long, value_name = "N")]
    pub threads: Option<usize>,

    /// Print nothing but errors (no progress bar, no summary).
    #[arg(short, long)]
    pub quiet: bool,

    /// Print render statistics to standard output: rays by kind and depth, tree sizes,
    /// shadow feelers, BVH work per ray, the n + 2 cost.
    #[arg(long, value_name = "FORMAT", num_args = 0..=1, require_equals = true, default_missing_value = "table")]
    pub stats: Option<StatsFormat>,

    /// Also write the layers: emissive+ambient, diffuse, specular, reflected, refracted and
    /// background (they sum to the image), depth, normal, albedo, object id, tree depth and
    /// rays per pixel. `exr` writes one multi-layer OpenEXR beside the image (NAME.layers.exr),
    /// `png` one PNG per layer (NAME.LAYER.png).
    #[arg(long, value_name = "FORMAT", num_args = 0..=1, require_equals = true, default_missing_value = "exr")]
    pub layers: Option<LayersFormat>,

    /// Save the finished tiles to FILE (exact float pixels and what identifies the render)
    /// every --checkpoint-every seconds and on SIGINT or SIGTERM, each time replacing the
    /// file whole. `--resume FILE` finishes the render later. The file is removed once the
    /// image is written.
    #[arg(long, value_name = "FILE")]
    pub checkpoint: Option<PathBuf>,

    /// Seconds between checkpoint saves.
    #[arg(long, value_name = "SECONDS", default_value_t = 30.0)]
    pub checkpoint_every: f64,

    /// Render frames FIRST-LAST (or one frame, N) of an animated scene (`[animation]`), one
    /// after another; each is written as it finishes, to -o with its number for the #s
    /// (`-o out/frame-####.png`; default SCENE-####.png). A frame already on disk is skipped,
    /// so running the command again finishes an interrupted animation.
    #[arg(long, value_name = "FIRST-LAST", value_parser = parse_frames)]
    pub frames: Option<(u32, u32)>,

    /// Render on the Dask cluster whose scheduler is at ADDRESS (tcp://host:8786), or on a
    /// LocalCluster of this machine (`local`, or `local:N` for N workers), with Python's
    /// glint module: runs `python3 -m glint.dask` (or $GLINT_PYTHON). Tiles of a still, or
    /// the --frames of an animation, are the tasks (docs/distributed.md).
    #[arg(long, value_name = "ADDRESS")]
    pub dask: Option<String>,

    /// Finish the render saved in the checkpoint FILE: render only its missing tiles, giving
    /// the same image bit for bit as an uninterrupted render. Refused if the scene file or a
    /// setting that changes pixels differs. Saving goes on into FILE unless --checkpoint
    /// names another.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
}

/// `--sampler`: glint-core's samplers (integrator/stream.rs, "Samplers").
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SamplerArg {
    /// Owen-scrambled Sobol points across each pixel's samples.
    Sobol,
    /// Each number an independent hash of its key.
    Independent,
}

impl SamplerArg {
    pub fn sampler(self) -> Sampler {
        match self {
            SamplerArg::Sobol => Sampler::Sobol,
            SamplerArg::Independent => Sampler::Independent,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LayersFormat {
    Exr,
    Png,
}

#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// Scene file (.toml or .json); without one, the built-in scene.
    pub scene: Option<PathBuf>,

    /// The pixel to explain, as X,Y from the top-left corner (0,0).
    #[arg(short, long, value_name = "X,Y", value_parser = parse_pixel)]
    pub pixel: (u32, u32),

    /// Which of the pixel's samples to show, counting from 0.
    #[arg(long, value_name = "K", default_value_t = 0)]
    pub sample: u32,

    #[command(flatten)]
    pub image: ImageArgs,

    /// Output format.
    #[arg(short, long, value_enum, default_value_t = ExplainFormat::Text)]
    pub format: ExplainFormat,

    /// For --format svg: the plane the scene is drawn on.
    #[arg(long, value_enum, default_value_t = ExplainView::Top)]
    pub view: ExplainView,

    /// List each shadow sample of an area light (its point on the light and what its feeler
    /// found) and each glossy ray with its subtree, instead of one summary a group: a line in
    /// the text, a `sample_list` in the JSON, every L edge in the DOT and the SVG.
    #[arg(long)]
    pub all_samples: bool,

    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExplainFormat {
    /// An indented tree, one paragraph per ray.
    Text,
    /// Every number of the tree (schema: docs/explain-schema.md).
    Json,
    /// Graphviz: `dot -Tpng` draws the tree as in the seed's figure.
    Dot,
    /// The rays drawn into a view of the scene (see --view).
    Svg,
}

/// `--view`: the names of glint-report's SVG views, with their help.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExplainView {
    /// From above: x to the right, z up the page (away from a camera that looks along +z).
    Top,
    /// From the side: z to the right, y up.
    Side,
    /// From the front, as a camera looking along +z sees it: x to the right, y up.
    Front,
}

impl From<ExplainView> for View {
    fn from(view: ExplainView) -> Self {
        match view {
            ExplainView::Top => View::Top,
            ExplainView::Side => View::Side,
            ExplainView::Front => View::Front,
        }
    }
}

/// `1-240` as (1, 240), `7` as (7, 7).
fn parse_frames(text: &str) -> Result<(u32, u32), String> {
    let number = |part: &str| {
        part.trim()
            .parse::<u32>()
            .ok()
            .filter(|frame| *frame >= 1)
            .ok_or_else(|| format!("`{}` is not a frame number (a whole number from 1)", part.trim()))
    };
    let (first, last) = match text.split_once('-') {
        Some((first, last)) => (number(first)?, number(last)?),
        None => (number(text)?, number(text)?),
    };
    if first > last {
        return Err(format!("the first frame comes before the last: {last}-{first}, not {text}"));
    }
    Ok((first, last))
}

/// `12,34` as (12, 34).
fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    let (x, y) = text.split_once(',').ok_or_else(|| format!("expected X,Y (like 400,300), not `{text}`"))?;
    let number = |part: &str| {
        part.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{}` is not a pixel coordinate (a whole number from 0)", part.trim()))
    };
    Ok((number(x)?, number(y)?))
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Scene files to validate.
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StatsFormat {
    Table,
    Json,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_view_has_its_library_name_on_the_command_line() {
        let names: Vec<&str> = ExplainView::value_variants()
            .iter()
            .map(|view| {
                let name = view.to_possible_value().map(|value| value.get_name().to_string());
                assert_eq!(name.as_deref(), Some(View::from(*view).name()));
                View::from(*view).name()
            })
            .collect();
        assert_eq!(names, View::ALL.map(View::name));
    }
}
