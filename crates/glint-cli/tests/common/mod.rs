//! What the CLI tests share: running the binary, and reading a render's and an explained
//! pixel's colours as bits, to compare them exactly.

#![allow(dead_code, clippy::unwrap_used)] // Each test binary uses some of these.

use std::path::Path;
use std::process::{Command, Output};

/// `glint ARGUMENTS...` run in `directory`.
pub fn glint(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(directory).output().unwrap()
}

/// An EXR render's pixels as the bits of their R, G and B: a closure from `(x, y)`.
pub fn exr_rgb_bits(path: &Path) -> impl Fn(usize, usize) -> [u32; 3] + use<> {
    let image = exr::prelude::read_all_flat_layers_from_file(path).unwrap();
    let layer = &image.layer_data[0];
    let width = layer.size.width();
    let channel = |name: &str| -> Vec<f32> {
        let found = layer.channel_data.list.iter().find(|c| c.name.to_string() == name).unwrap();
        found.sample_data.values_as_f32().collect()
    };
    let (red, green, blue) = (channel("R"), channel("G"), channel("B"));
    move |x, y| {
        let index = y * width + x;
        [red[index].to_bits(), green[index].to_bits(), blue[index].to_bits()]
    }
}

/// The colour `glint explain --format json` printed for its pixel, as the bits of its f32s.
pub fn explained_rgb_bits(output: &Output) -> [u32; 3] {
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let color: Vec<u32> =
        json["pixel"]["color"].as_array().unwrap().iter().map(|v| (v.as_f64().unwrap() as f32).to_bits()).collect();
    [color[0], color[1], color[2]]
}
