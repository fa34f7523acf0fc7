//! `glint explain` on an area light (examples/soft-shadows.toml): the explained colour is the
//! rendered pixel bit for bit, and the text groups a hit's shadow samples of each area light
//! into one line whose counts add up to the light's strata.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::{explained_rgb_bits, exr_rgb_bits, glint};
use std::path::{Path, PathBuf};
use std::process::Output;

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
    let rendered = exr_rgb_bits(&dir.path().join("small.exr"));
    // The floor in the clay ball's penumbra, the clay ball, the glass ball and open floor.
    for (x, y) in [(22, 26), (24, 18), (43, 20), (50, 34)] {
        let output = explain(dir.path(), &format!("{x},{y}"), &["--format", "json"]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        assert_eq!(explained_rgb_bits(&output), rendered(x, y), "pixel ({x}, {y})");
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

/// Every node of a JSON tree, depth first.
fn nodes(tree: &serde_json::Value) -> Vec<&serde_json::Value> {
    let mut found = Vec::new();
    let mut pending = vec![tree];
    while let Some(node) = pending.pop() {
        found.push(node);
        pending.extend(node["children"].as_array().unwrap());
    }
    found
}

fn color(value: &serde_json::Value) -> [f64; 3] {
    let channels: Vec<f64> = value.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    [channels[0], channels[1], channels[2]]
}

fn add(sum: &mut [f64; 3], value: &serde_json::Value) {
    for (sum, value) in sum.iter_mut().zip(color(value)) {
        *sum += value;
    }
}

fn assert_near(got: [f64; 3], expected: [f64; 3], what: &str) {
    for (got, expected) in got.into_iter().zip(expected) {
        assert!((got - expected).abs() < 1e-5, "{what}: {got} against {expected}");
    }
}

#[test]
fn json_groups_an_area_lights_samples_and_all_samples_lists_them_adding_up_to_the_group() {
    // Pixel (27, 30): the floor in the clay ball's penumbra (docs/ray-tree.md: 10 of the rect
    // light's 25 strata seen; the adaptive sphere light's 25 all seen, 16 of them blended).
    let dir = tempfile::tempdir().unwrap();
    let grouped = explain(dir.path(), "27,30", &["--format", "json"]);
    let listed = explain(dir.path(), "27,30", &["--format", "json", "--all-samples"]);
    for output in [&grouped, &listed] {
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    }
    let grouped: serde_json::Value = serde_json::from_slice(&grouped.stdout).unwrap();
    let listed: serde_json::Value = serde_json::from_slice(&listed.stdout).unwrap();
    assert_eq!(grouped["version"], 3);
    // The flag changes what is shown, not what was traced.
    assert_eq!(grouped["pixel"], listed["pixel"]);
    let hit = &listed["tree"]["hit"];
    let lights = hit["lights"].as_array().unwrap();
    assert_eq!(lights.len(), 2, "one group a light");
    let expected = [(0, 10, 0, 15, 0), (1, 25, 0, 0, 16)];
    for (group, (light, visible, attenuated, blocked, blended)) in lights.iter().zip(expected) {
        assert_eq!(group["light"], light);
        assert_eq!(group["samples"], 25);
        let counts = ["visible", "attenuated", "blocked", "blended"].map(|key| group[key].as_u64().unwrap());
        assert_eq!(counts, [visible, attenuated, blocked, blended], "light {light}");
        assert_eq!(group["not_sent"], 0);
        assert!((group["mean"].as_f64().unwrap() - visible as f64 / 25.0).abs() < 1e-6, "{group}");
        // The grouped document has the same group, without its list.
        let same = &grouped["tree"]["hit"]["lights"][light];
        assert!(same.get("sample_list").is_none(), "{same}");
        for key in ["visible", "blocked", "total", "diffuse"] {
            assert_eq!(same[key], group[key], "{key}");
        }
        let samples = group["sample_list"].as_array().unwrap();
        assert_eq!(samples.len(), 25);
        let (mut terms, mut outcomes) = ([0.0; 3], std::collections::BTreeMap::new());
        for (index, sample) in samples.iter().enumerate() {
            assert_eq!(sample["sample"], index);
            assert_eq!(sample["point"].as_array().map(Vec::len), Some(3), "{sample}");
            *outcomes.entry(sample["feeler"].as_str().unwrap().to_string()).or_insert(0) += 1;
            for key in ["ambient", "diffuse", "specular"] {
                add(&mut terms, &sample[key]);
            }
        }
        assert_near(terms, color(&group["total"]), "the listed samples' terms against the group's total");
        assert_eq!(outcomes.get("free").copied().unwrap_or(0), visible);
        assert_eq!(outcomes.get("blocked").copied().unwrap_or(0), blocked);
        let rect_points = samples.iter().filter(|s| s["point"][1].as_f64() == Some(5.0)).count();
        assert_eq!(rect_points, if light == 0 { 25 } else { 0 }, "the rect light lies at height 5");
    }
    // The groups' totals and the local terms are the hit's contribution, and the nodes' sum
    // is the sample.
    let mut local = color(&hit["local"]["emissive_and_ambient"]);
    for group in lights {
        add(&mut local, &group["total"]);
    }
    assert_near(local, color(&listed["tree"]["contribution"]), "the camera ray's hit");
    let mut total = [0.0; 3];
    for node in nodes(&listed["tree"]) {
        add(&mut total, &node["contribution"]);
    }
    assert_near(total, color(&listed["sample"]["color"]), "the nodes' contributions");
}

#[test]
fn all_samples_prints_each_sample_under_its_summary_and_their_outcomes_are_the_counts() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "27,30", &["--all-samples"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    let lines: Vec<&str> = text.lines().collect();
    let summary = lines.iter().position(|line| line.contains("L light 0 (rect light")).unwrap();
    assert!(lines[summary].contains(": 25 samples, 10 visible, 0 attenuated, 15 blocked, mean 0.40"), "{text}");
    let samples = &lines[summary + 1..summary + 26];
    for (index, line) in samples.iter().enumerate() {
        assert!(line.trim_start().starts_with(&format!("sample {index} at (")), "{line}");
        assert!(line.contains(" 5.000 "), "the rect light's points are at height 5: {line}");
    }
    assert_eq!(samples.iter().filter(|line| line.contains(": visible; ambient")).count(), 10, "{text}");
    assert_eq!(samples.iter().filter(|line| line.ends_with(": blocked (in shadow)")).count(), 15, "{text}");
    // The sphere light's 16 blended samples say so.
    assert_eq!(text.matches("(blended from agreeing corners, no feeler)").count(), 16, "{text}");
}

#[test]
fn stats_count_area_light_feelers_and_bound_a_hit_by_feelers() {
    // Both lights are area lights of 5 x 5: every feeler goes to one, and a hit may send
    // 25 + 25 feelers and an R and a T ray: 52.
    let dir = tempfile::tempdir().unwrap();
    let scene = soft_shadows();
    let arguments = ["render", scene.as_str(), "--width", "48", "--height", "30", "-s", "1", "--quiet", "-o", "s.png"];
    let output = glint(dir.path(), &[&arguments[..], &["--stats=json"]].concat());
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let stats: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let rays = &stats["rays"];
    assert!(rays["shadow"].as_u64().unwrap() > 0);
    assert_eq!(rays["area_shadow"], rays["shadow"]);
    let bound = &stats["spawned_per_hit"];
    assert_eq!([&bound["lights"], &bound["feelers"], &bound["secondary"], &bound["bound"]], [2, 50, 2, 52]);
    assert!(bound["measured"].as_f64().unwrap() <= 52.0);
    let output = glint(dir.path(), &[&arguments[..], &["--stats"]].concat());
    let table = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(table.contains("(the bound 50 + 2 = 52 (50 feelers to 2 lights, 2 R and T rays"), "{table}");
    let line =
        table.lines().find(|line| line.starts_with("area-light feelers (in L)")).unwrap_or_else(|| panic!("{table}"));
    assert!(line.ends_with("(100.0% of L)"), "{line}");
}

#[test]
fn dot_and_svg_draw_an_area_light_as_one_counted_edge_or_with_all_samples_an_edge_a_sample() {
    // Pixel (27, 30): 10 of the rect light's 25 strata seen, 15 blocked; the sphere light's
    // 25 all seen, 9 of them by a feeler of their own (the other 16 blended).
    let dir = tempfile::tempdir().unwrap();
    let text = |more: &[&str]| {
        let output = explain(dir.path(), "27,30", more);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        String::from_utf8_lossy(&output.stdout).into_owned()
    };
    let dot = text(&["--format", "dot"]);
    assert!(
        dot.contains(r#"label="light 0\n25 samples: 10 visible / 0 attenuated / 15 blocked\nmean 0.40"]"#),
        "{dot}"
    );
    assert!(dot.contains(r#"label="light 1\n25 samples: 25 visible / 0 attenuated / 0 blocked\nmean 1.00"]"#), "{dot}");
    assert_eq!(dot.matches("[label=\"L x25\"").count(), 2, "{dot}");
    let every = text(&["--format", "dot", "--all-samples"]);
    assert_eq!(every.matches("_light0_sample").count(), 2 * 25, "a node and an edge a sample: {every}");
    assert_eq!(every.matches("[label=\"L\" style=dotted").count(), 15, "{every}");

    let svg = text(&["--format", "svg", "--view", "side"]);
    assert!(svg.contains("25 samples: 10 visible / 0 attenuated / 15 blocked"), "{svg}");
    let dashes = |svg: &str, pattern: &str| svg.matches(&format!(r#"stroke-dasharray="{pattern}""#)).count();
    let every = text(&["--format", "svg", "--view", "side", "--all-samples"]);
    assert!(!every.contains("25 samples:"), "{every}");
    // Each blocked sample's edge is drawn (the legend has one of each style too).
    assert_eq!(dashes(&every, "2 4"), 15 + 1, "{every}");
    assert_eq!(dashes(&svg, "2 4"), 1, "one legend entry, no blocked group: {svg}");
}
