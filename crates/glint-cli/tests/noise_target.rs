//! `--noise-target` on the command line (examples/depth-of-field.toml): `--stats` reports the
//! camera rays a pixel and the pixels that stopped early, the explained colour of a pixel is
//! the rendered one bit for bit, and the flag is refused beside `--adaptive`.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::{explained_rgb_bits, exr_rgb_bits, glint};
use std::path::PathBuf;

fn depth_of_field() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/depth-of-field.toml").to_string_lossy().into_owned()
}

const SMALL: [&str; 8] = ["--width", "64", "--height", "36", "--samples", "6", "--noise-target", "0.01"];

#[test]
fn stats_report_the_camera_rays_a_pixel_took_and_the_pixels_that_stopped_early() {
    let dir = tempfile::tempdir().unwrap();
    let scene = depth_of_field();
    let mut arguments = vec!["render", scene.as_str(), "-q", "--stats=json", "-o", "small.png"];
    arguments.extend(SMALL);
    let output = glint(dir.path(), &arguments);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let stats: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let target = &stats["adaptive"];
    assert_eq!(target["noise_target"].as_f64().unwrap() as f32, 0.01);
    let per_pixel = target["camera_rays_per_pixel"].as_f64().unwrap();
    // At least the 16 samples before the first measurement, at most the 6 x 6 grid, and
    // the camera rays counted are that many a pixel.
    assert!((16.0..36.0).contains(&per_pixel), "{per_pixel}");
    assert!((stats["rays"]["camera"].as_f64().unwrap() - per_pixel * 64.0 * 36.0).abs() < 1e-6);
    let settled = target["settled_pixels"].as_u64().unwrap();
    assert!(settled > 0 && settled < 64 * 36, "{settled}");
    // The text form says it in a line.
    let mut arguments = vec!["render", scene.as_str(), "-q", "--stats", "-o", "small.png"];
    arguments.extend(SMALL);
    let output = glint(dir.path(), &arguments);
    let text = String::from_utf8_lossy(&output.stdout).into_owned() + &String::from_utf8_lossy(&output.stderr);
    assert!(text.contains("noise target                0.01: "), "{text}");
}

#[test]
fn the_explained_colour_of_a_pixel_is_the_rendered_one_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let scene = depth_of_field();
    let mut render = vec!["render", scene.as_str(), "--quiet", "-o", "small.exr"];
    render.extend(SMALL);
    let output = glint(dir.path(), &render);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let rendered = exr_rgb_bits(&dir.path().join("small.exr"));
    // The sky, a blurred ball before the plane of focus, the ball in it, the floor behind.
    for (x, y) in [(2, 2), (10, 24), (32, 20), (50, 30)] {
        let pixel = format!("{x},{y}");
        let mut arguments = vec!["explain", scene.as_str(), "--pixel", pixel.as_str(), "--format", "json"];
        arguments.extend(SMALL);
        let output = glint(dir.path(), &arguments);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        assert_eq!(explained_rgb_bits(&output), rendered(x, y), "({x}, {y})");
    }
}

#[test]
fn a_noise_target_beside_adaptive_sampling_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scene = depth_of_field();
    let output =
        glint(dir.path(), &["render", scene.as_str(), "--adaptive=0.1", "--noise-target", "0.01", "-o", "x.png"]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("--noise-target") && message.contains("--adaptive"), "{message}");
    assert!(!dir.path().join("x.png").exists());
    let output = glint(dir.path(), &["render", scene.as_str(), "--noise-target", "0.7", "-o", "x.png"]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("noise target must be a number above 0 and at most 0.5"), "{message}");
    assert!(!dir.path().join("x.png").exists());
}
