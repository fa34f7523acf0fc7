//! Every example rendered small, compared with the image committed in `tests/golden/` by
//! PSNR, so an unintended change to any part of the renderer shows up as a failing example.
//!
//! After an intended change, re-bless (and look at the new images before committing):
//! `GLINT_BLESS=1 cargo test -p glint-scene --test golden`

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use glint_core::render::{RenderSettings, Unobserved, render};
use glint_io::metrics::compare;
use glint_io::{Rgb8Image, read_png, write_image};
use glint_scene::load_file;
use std::path::{Path, PathBuf};

/// Golden width in pixels; heights keep each example's aspect.
const WIDTH: u32 = 96;
/// The smallest PSNR that passes. The same binary reproduces its images bit for bit; this
/// margin absorbs only the last-bit differences between machines' `powf` and `sqrt`.
const MIN_PSNR_DB: f64 = 40.0;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn render_small(scene_path: &Path) -> glint_core::film::Film {
    let loaded = load_file(scene_path).unwrap();
    let settings = &loaded.built.settings;
    let small =
        RenderSettings { width: WIDTH, height: (settings.height * WIDTH / settings.width).max(1), ..settings.clone() };
    render(&loaded.built.scene, &small, &Unobserved).unwrap().film
}

#[test]
fn every_example_matches_its_golden_image() {
    let bless = std::env::var_os("GLINT_BLESS").is_some();
    let golden_directory = root().join("tests/golden");
    let mut failures = Vec::new();
    let mut compared = 0;
    let examples = root().join("../../examples");
    // glint's own scenes, and The Ray Tracer Challenge's (goldens named `rtc-NAME`).
    let mut scenes: Vec<(String, PathBuf)> = Vec::new();
    for (directory, extension, prefix) in [(examples.clone(), "toml", ""), (examples.join("rtc"), "yml", "rtc-")] {
        for entry in std::fs::read_dir(directory).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().and_then(|e| e.to_str()) == Some(extension) && common::renderable(&path) {
                scenes.push((format!("{prefix}{}", path.file_stem().unwrap().to_string_lossy()), path));
            }
        }
    }
    for (name, path) in scenes {
        let film = render_small(&path);
        let golden_path = golden_directory.join(format!("{name}.png"));
        if bless {
            std::fs::create_dir_all(&golden_directory).unwrap();
            write_image(&golden_path, &film).unwrap();
            continue;
        }
        let golden = read_png(&golden_path)
            .unwrap_or_else(|error| panic!("{error}: bless the goldens with GLINT_BLESS=1 (see this file's header)"));
        let difference = compare(&Rgb8Image::from_film(&film), &golden, 2).expect("same size");
        compared += 1;
        if difference.psnr < MIN_PSNR_DB {
            failures.push(format!(
                "{name}: PSNR {:.1} dB, max difference {}/255",
                difference.psnr, difference.max_difference
            ));
        }
    }
    assert!(bless || compared >= 8, "only {compared} goldens compared");
    assert!(failures.is_empty(), "examples differ from their goldens:\n{}", failures.join("\n"));
}
