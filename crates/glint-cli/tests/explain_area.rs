//! `glint explain` on an area light (examples/soft-shadows.toml): the explained colour is the
//! rendered pixel bit for bit, and the text groups a hit's shadow samples of each area light
//! into one line whose counts add up to the light's strata.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn glint(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(directory).output().unwrap()
}

fn soft_shadows() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/soft-shadows.toml").to_string_lossy().into_owned()
}

const SMALL: [&str; 4] = ["--width", "64", "--height", "40"];

fn explain(directory: &Path, pixel: &str, more: &[&str]) -> Output {
    let scene = soft_shadows();
    let mut arguments = vec!["explain", scene.as_str(), "--pixel", pixel];
    arguments.extend(SMALL);
    arguments.extend(more);
    glint(directory, &arguments)
}

#[test]
fn the_explained_colour_of_a_soft_shadow_is_the_rendered_pixel_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let scene = soft_shadows();
    let mut render = vec!["render", scene.as_str(), "--quiet", "-o", "small.exr"];
    render.extend(SMALL);
    let output = glint(dir.path(), &render);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let image = exr::prelude::read_all_flat_layers_from_file(dir.path().join("small.exr")).unwrap();
    let layer = &image.layer_data[0];
    let width = layer.size.width();
    let channel = |name: &str| -> Vec<f32> {
        let found = layer.channel_data.list.iter().find(|c| c.name.to_string() == name).unwrap();
        found.sample_data.values_as_f32().collect()
    };
    let (red, green, blue) = (channel("R"), channel("G"), channel("B"));
    // The floor in the clay ball's penumbra, the clay ball, the glass ball and open floor.
    for (x, y) in [(22, 26), (24, 18), (43, 20), (50, 34)] {
        let output = explain(dir.path(), &format!("{x},{y}"), &["--format", "json"]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        let explained: Vec<u32> =
            json["pixel"]["color"].as_array().unwrap().iter().map(|v| (v.as_f64().unwrap() as f32).to_bits()).collect();
        let index = y * width + x;
        let rendered = vec![red[index].to_bits(), green[index].to_bits(), blue[index].to_bits()];
        assert_eq!(explained, rendered, "pixel ({x}, {y})");
    }
}

#[test]
fn the_text_groups_an_area_lights_samples_into_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "50,34", &[]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    let prefix = "L light 0 (rect light at (-2.5 5 3)): 25 samples, ";
    let line = text.lines().find(|line| line.contains(prefix)).unwrap_or_else(|| panic!("no `{prefix}` in:\n{text}"));
    // "<v> visible, <a> attenuated, <b> blocked[, <n> not sent (facing away)], mean <m>".
    let counts: Vec<u32> = line
        .split(prefix)
        .nth(1)
        .unwrap()
        .split(", ")
        .filter_map(|part| part.split(' ').next().and_then(|number| number.parse().ok()))
        .collect();
    assert_eq!(counts.iter().sum::<u32>(), 25, "{line}");
    assert!(line.contains(", mean "), "{line}");
    // One line a light: the rect light's 25 samples are not listed one by one.
    assert_eq!(text.matches("L light 0 ").count(), text.matches(prefix).count(), "{text}");
}
