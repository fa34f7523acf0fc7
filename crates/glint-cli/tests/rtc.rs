//! The Ray Tracer Challenge's YAML scenes through the `glint` command: detected, rendered by
//! the book's rules, written as the book's PPM, and explained with the book's numbers.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn glint(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(directory).output().unwrap()
}

fn example(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rtc").join(name).to_string_lossy().into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The book's value of pixel (5, 5) of the default world's 11 x 11 render (chapter 7).
const BOOK_PIXEL: [f64; 3] = [0.38066, 0.47583, 0.2855];

#[test]
fn the_default_world_s_pixel_is_the_book_s_value() {
    let dir = tempfile::tempdir().unwrap();
    let output = glint(dir.path(), &["explain", &example("default-world.yml"), "--pixel", "5,5", "--format", "json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let color: Vec<f64> = json["pixel"]["color"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    for (got, book) in color.iter().zip(BOOK_PIXEL) {
        assert!((got - book).abs() <= 1e-4, "explained {color:?}, the book says {BOOK_PIXEL:?}");
    }
}

#[test]
fn a_book_scene_writes_the_book_s_ascii_ppm_and_says_its_format() {
    let dir = tempfile::tempdir().unwrap();
    let output = glint(dir.path(), &["render", &example("default-world.yml"), "--quiet", "--stats", "-o", "world.ppm"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let stats = String::from_utf8_lossy(&output.stdout);
    assert!(stats.contains("scene format          Ray Tracer Challenge YAML"), "{stats}");
    let ppm = std::fs::read_to_string(dir.path().join("world.ppm")).unwrap();
    assert!(ppm.starts_with("P3\n11 11\n255\n"), "{ppm}");
    assert!(ppm.lines().all(|line| line.len() <= 70) && ppm.ends_with('\n'));
    // Pixel (5, 5): the 61st triple of the codes, the book's rounding of 255 times the colour.
    let codes: Vec<u8> = ppm.split_whitespace().skip(4).map(|code| code.parse().unwrap()).collect();
    assert_eq!(codes.len(), 11 * 11 * 3);
    let at = (5 * 11 + 5) * 3;
    let book = BOOK_PIXEL.map(|value| (value * 255.0).round() as u8);
    assert_eq!(&codes[at..at + 3], &book, "the book's codes without gamma");
}

#[test]
fn the_example_scene_renders() {
    let dir = tempfile::tempdir().unwrap();
    let arguments = ["render", &example("glass-and-mirrors.yml"), "--quiet", "-W", "64", "-H", "40", "-o", "small.png"];
    let output = glint(dir.path(), &arguments);
    assert!(output.status.success(), "{}", stderr(&output));
    let image = glint_io::read_png(&dir.path().join("small.png")).unwrap();
    assert_eq!((image.width, image.height), (64, 40));
    assert!(image.pixels.iter().any(|pixel| pixel != &[0, 0, 0]), "something is lit");
}

#[test]
fn a_mistake_in_a_book_file_is_reported_with_its_place() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("broken.yml");
    std::fs::write(&scene, "- add: camera\n  width: 10\n  height: 10\n  field-of-view: 1\n  from: [0, 0, -5]\n  to: [0, 0, 0]\n  up: [0, 1, 0]\n- add: sphere\n  materail: {}\n").unwrap();
    let output = glint(dir.path(), &["render", "broken.yml", "-o", "never.png"]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    let message = stderr(&output);
    assert!(message.contains("broken.yml:9:3"), "{message}");
    assert!(message.contains("material"), "did you mean: {message}");
    assert!(!dir.path().join("never.png").exists());
}
