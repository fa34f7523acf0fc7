//! The command line: `glint [render|check|presets] ...`.

use clap::{Args, Parser, Subcommand, ValueEnum};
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

#[derive(Debug, Args, Default)]
pub struct RenderArgs {
    /// Scene file (.toml or .json); without one, the built-in scene.
    pub scene: Option<PathBuf>,

    /// Output image; the format follows the extension (.png, .exr, .ppm).
    /// [default: the scene's name with .png, in the current directory; glint.png for the
    /// built-in scene]
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,

    /// Image width in pixels (overrides the scene's [render] width).
    #[arg(short = 'W', long, value_name = "PIXELS")]
    pub width: Option<u32>,

    /// Image height in pixels.
    #[arg(short = 'H', long, value_name = "PIXELS")]
    pub height: Option<u32>,

    /// Samples per pixel along each axis: 3 means 3x3 stratified samples.
    #[arg(short, long, value_name = "N")]
    pub samples: Option<u32>,

    /// Deepest recursion level (reflected and refracted bounces).
    #[arg(short = 'd', long, value_name = "N")]
    pub max_depth: Option<u32>,

    /// Skip reflected and refracted rays whose weight falls below this (0 traces every
    /// branch to the depth limit) [default: the scene's, else 0.001].
    #[arg(long, value_name = "WEIGHT")]
    pub min_weight: Option<f32>,

    /// Worker threads [default: one per core].
    #[arg(short, long, value_name = "N")]
    pub threads: Option<usize>,

    /// Print nothing but errors (no progress bar, no summary).
    #[arg(short, long)]
    pub quiet: bool,

    /// Print render statistics to standard output: rays by kind and depth, time, speed.
    #[arg(long, value_name = "FORMAT", num_args = 0..=1, require_equals = true, default_missing_value = "table")]
    pub stats: Option<StatsFormat>,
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
