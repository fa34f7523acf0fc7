//! `glint explain` and `glint render --layers` as a user runs them: the explained colour is
//! the rendered pixel, the tree names what the pixel saw, and the layers add up to beauty.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn glint(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(directory).output().unwrap()
}

fn whitted() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/whitted.toml").to_string_lossy().into_owned()
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The small whitted image every test here explains: pixel (12, 18) looks into the glass ball.
const SMALL: [&str; 4] = ["--width", "40", "--height", "30"];

fn explain(directory: &Path, pixel: &str, more: &[&str]) -> Output {
    let scene = whitted();
    let mut arguments = vec!["explain", scene.as_str(), "--pixel", pixel];
    arguments.extend(SMALL);
    arguments.extend(more);
    glint(directory, &arguments)
}

/// Every channel of an EXR file by name.
fn exr_channels(path: &Path) -> (usize, std::collections::BTreeMap<String, Vec<f32>>) {
    let image = exr::prelude::read_all_flat_layers_from_file(path).unwrap();
    let layer = &image.layer_data[0];
    let width = layer.size.width();
    let channels = layer
        .channel_data
        .list
        .iter()
        .map(|channel| {
            let samples = channel.sample_data.values_as_f32().collect();
            (channel.name.to_string(), samples)
        })
        .collect();
    (width, channels)
}

#[test]
fn the_text_tree_names_the_glass_its_refractions_and_the_seeds_bound() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "12,18", &[]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    for expected in [
        "pixel (12, 18) of 40x30, sample 0 of 9, max depth 8",
        "camera depth 0 weight 1.000: hits \"glass ball\" (glass) at distance 5.857",
        "refraction 1.00 -> 1.51",
        // The ready glass weighs R by its exact Fresnel reflectance F and T by 1 - F.
        "│   Fresnel F 0.042",
        "├─ R depth 1 weight 0.042: hits \"floor\"",
        "T depth 1 weight 0.958: hits \"glass ball\" (glass) from inside",
        "no local colour (seed: none inside a transparent object)",
        "refraction 1.51 -> 1.00",
        // The feeler from the floor under the ball keeps 1 - F at each of its two crossings.
        "attenuated to 91.8%",
        "hits nothing, background (0.220 0.420 0.820)",
        "tree: 8 rays (camera 1, R 3, T 4), 6 hits, 6 shadow feelers, deepest level 4",
        "the seed's bound is n + 2 = 4 per hit with n = 2 lights",
    ] {
        assert!(text.contains(expected), "missing `{expected}` in:\n{text}");
    }
}

#[test]
fn the_explained_colour_is_the_rendered_pixel_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let scene = whitted();
    let mut render = vec!["render", scene.as_str(), "--quiet", "-o", "small.exr"];
    render.extend(SMALL);
    let output = glint(dir.path(), &render);
    assert!(output.status.success(), "{}", stderr(&output));
    let (width, channels) = exr_channels(&dir.path().join("small.exr"));
    // Through the glass, on the checkerboard, on the mirror ball, and the sky.
    for (x, y) in [(12, 18), (20, 28), (28, 14), (20, 0)] {
        let output = explain(dir.path(), &format!("{x},{y}"), &["--format", "json"]);
        assert!(output.status.success(), "{}", stderr(&output));
        let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
        assert_eq!(json["schema"], "glint-explain");
        assert_eq!(json["version"], glint_report::explain::SCHEMA_VERSION);
        let explained: Vec<f32> =
            json["pixel"]["color"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap() as f32).collect();
        let index = y * width + x;
        let rendered: Vec<f32> = ["R", "G", "B"].iter().map(|channel| channels[*channel][index]).collect();
        assert_eq!(
            explained.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            rendered.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "pixel ({x}, {y}): explained {explained:?}, rendered {rendered:?}"
        );
    }
}

#[test]
fn json_nodes_carry_geometry_and_their_contributions_sum_to_the_sample() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "12,18", &["--format", "json", "--sample", "4"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(json["sample"]["index"], 4);
    let tree = &json["tree"];
    let mut total = [0.0_f64; 3];
    let mut pending = vec![tree];
    let mut nodes = 0;
    while let Some(node) = pending.pop() {
        nodes += 1;
        for key in ["origin", "direction", "weight", "color", "contribution"] {
            assert_eq!(node[key].as_array().map(Vec::len), Some(3), "{key} in {node}");
        }
        if node["end"] == "hit" {
            for key in ["point", "normal"] {
                assert_eq!(node["hit"][key].as_array().map(Vec::len), Some(3), "{key} in {node}");
            }
        }
        for (sum, value) in total.iter_mut().zip(node["contribution"].as_array().unwrap()) {
            *sum += value.as_f64().unwrap();
        }
        pending.extend(node["children"].as_array().unwrap());
    }
    assert!(nodes >= 3, "a ray into glass spawns R and T");
    let color = tree["color"].as_array().unwrap();
    for (sum, value) in total.iter().zip(color) {
        assert!((sum - value.as_f64().unwrap()).abs() < 1e-5, "contributions {total:?} against the sample {color:?}");
    }
}

#[test]
fn dot_has_one_edge_per_ray_and_feeler_labelled_as_in_the_seed() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "12,18", &["--format", "dot"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let dot = stdout(&output);
    assert!(dot.starts_with("digraph ray_tree {") && dot.trim_end().ends_with('}'), "{dot}");
    // The tree of the text test: camera 1, R 3, T 4, and 6 shadow feelers.
    assert_eq!(dot.matches("[label=\"camera\"]").count(), 1, "{dot}");
    assert_eq!(dot.matches("[label=\"R\"]").count(), 3, "{dot}");
    assert_eq!(dot.matches("[label=\"T\"]").count(), 4, "{dot}");
    assert_eq!(dot.matches("[label=\"L\"").count(), 6, "{dot}");
    assert_eq!(dot.matches("label=\"background").count(), 2, "{dot}");
}

#[test]
fn svg_goes_to_a_file_with_dash_o() {
    let dir = tempfile::tempdir().unwrap();
    let output = explain(dir.path(), "12,18", &["--format", "svg", "--view", "side", "-o", "tree.svg"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).is_empty());
    let svg = std::fs::read_to_string(dir.path().join("tree.svg")).unwrap();
    assert!(svg.starts_with("<svg ") && svg.contains("side view") && svg.contains("glass ball"), "{svg}");
}

#[test]
fn a_pixel_or_sample_that_does_not_exist_is_an_error_that_says_so() {
    let dir = tempfile::tempdir().unwrap();
    for (pixel, more, message) in [
        ("40,0", &[][..], "outside"),
        ("12,18", &["--sample", "9"][..], "the pixel has 9 samples (0 to 8)"),
        ("12;18", &[][..], "X,Y"),
        ("-1,3", &[][..], "X,Y"),
    ] {
        let output = explain(dir.path(), pixel, more);
        assert_eq!(output.status.code(), Some(2), "{pixel} {more:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(message), "{pixel} {more:?}: {}", stderr(&output));
        assert!(stdout(&output).is_empty());
    }
    let output = explain(dir.path(), "99,99", &["-o", "never.txt"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(!dir.path().join("never.txt").exists());
}

#[test]
fn render_layers_writes_a_multi_layer_exr_whose_parts_sum_to_beauty() {
    let dir = tempfile::tempdir().unwrap();
    let scene = whitted();
    let mut render = vec!["render", scene.as_str(), "--quiet", "--layers", "-o", "w.png"];
    render.extend(SMALL);
    let output = glint(dir.path(), &render);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(dir.path().join("w.png").exists());
    let (width, channels) = exr_channels(&dir.path().join("w.layers.exr"));
    assert_eq!(width, 40);
    for name in ["normal.X", "depth.Z", "object_id.id", "tree_depth.Y", "rays.Y", "albedo.R"] {
        assert_eq!(channels[name].len(), 40 * 30, "{name}");
    }
    let parts = ["emissive_ambient", "diffuse", "specular", "reflected", "refracted", "background"];
    for (index, channel) in ["R", "G", "B"].iter().enumerate() {
        let beauty = &channels[*channel];
        for pixel in 0..beauty.len() {
            let sum: f32 = parts.iter().map(|part| channels[&format!("{part}.{channel}")][pixel]).sum();
            let tolerance = 1e-5 * beauty[pixel].abs().max(1.0);
            assert!(
                (sum - beauty[pixel]).abs() <= tolerance,
                "channel {index} pixel {pixel}: parts {sum} beauty {}",
                beauty[pixel]
            );
        }
    }
    // Pixel (12, 18) looks into the glass ball, object 2, and its tree reaches depth 4 or more.
    let at = 18 * 40 + 12;
    assert_eq!(channels["object_id.id"][at], 2.0);
    assert!(channels["tree_depth.Y"][at] >= 4.0);
    assert!(channels["refracted.G"][at] > 0.3, "the glass shows the sky through it");
}

#[test]
fn render_layers_png_writes_one_image_per_layer() {
    let dir = tempfile::tempdir().unwrap();
    let scene = whitted();
    let mut render = vec!["render", scene.as_str(), "--quiet", "--layers=png", "-o", "w.png"];
    render.extend(SMALL);
    let output = glint(dir.path(), &render);
    assert!(output.status.success(), "{}", stderr(&output));
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let layers = [
        "albedo",
        "background",
        "beauty",
        "depth",
        "diffuse",
        "emissive_ambient",
        "normal",
        "object_id",
        "rays",
        "reflected",
        "refracted",
        "specular",
        "tree_depth",
    ];
    let mut expected: Vec<String> = layers.iter().map(|layer| format!("w.{layer}.png")).collect();
    expected.push("w.png".to_string());
    expected.sort();
    assert_eq!(names, expected);
    let beauty = glint_io::read_png(&dir.path().join("w.beauty.png")).unwrap();
    let image = glint_io::read_png(&dir.path().join("w.png")).unwrap();
    assert_eq!(beauty, image, "the beauty layer is the image");
    let rays = glint_io::read_png(&dir.path().join("w.rays.png")).unwrap();
    assert!(rays.height > 30, "the heat map has a legend bar under the image");
}

/// The fenced block that follows the first line of `markdown` containing `marker` and opening
/// with ```text, with trailing spaces trimmed.
fn text_block_after(markdown: &str, marker: &str) -> Vec<String> {
    let start = markdown.find(marker).unwrap_or_else(|| panic!("`{marker}` is in the page"));
    let rest = &markdown[start..];
    let open = rest.find("```text\n").unwrap() + "```text\n".len();
    let close = rest[open..].find("```").unwrap();
    rest[open..open + close].lines().map(|line| line.trim_end().to_string()).collect()
}

#[test]
fn docs_ray_tree_shows_what_the_commands_print() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let page = std::fs::read_to_string(root.join("docs/ray-tree.md")).unwrap();
    let dir = tempfile::tempdir().unwrap();

    let shown = text_block_after(&page, "glint explain examples/whitted.toml --pixel 250,370\n");
    let output = glint(&root, &["explain", "examples/whitted.toml", "--pixel", "250,370"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let printed: Vec<String> = stdout(&output).lines().map(|line| line.trim_end().to_string()).collect();
    assert_eq!(shown, printed, "docs/ray-tree.md's text tree is what `glint explain` prints now");

    let shown = text_block_after(&page, "glint render examples/whitted.toml --stats\n");
    let output = glint(
        &root,
        &["render", "examples/whitted.toml", "--stats", "--quiet", "-o", &dir.path().join("w.png").to_string_lossy()],
    );
    assert!(output.status.success(), "{}", stderr(&output));
    let printed: Vec<String> = stdout(&output).lines().map(|line| line.trim_end().to_string()).collect();
    for line in shown {
        assert!(
            printed.contains(&line),
            "docs/ray-tree.md shows `{line}`, which --stats no longer prints:\n{}",
            printed.join("\n")
        );
    }
}

#[test]
fn a_rough_balls_glossy_rays_are_grouped_with_their_mean() {
    // examples/glossy.toml at 64x32: pixel (50, 14) is on the roughest chrome ball (roughness
    // 0.4), whose 16 glossy rays at a camera ray's hit all go up to the sky: the mean of what
    // they return is the background, (0.550 0.680 0.860). Chrome's reflective (0.60 0.62
    // 0.66) over 16 is each one's weight (0.0413 its largest channel), so together they add
    // the reflective times the background: (0.330 0.422 0.568).
    // Without --all-samples the group is that one line; with it, the 16 rays follow it.
    let dir = tempfile::tempdir().unwrap();
    let scene = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/glossy.toml");
    let scene = scene.to_string_lossy().into_owned();
    // The independent sampler's numbers: Sobol's send one of the 16 to the ball beside.
    let arguments =
        ["explain", scene.as_str(), "--pixel", "50,14", "--width", "64", "--height", "32", "--sampler", "independent"];
    let output = glint(dir.path(), &arguments);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let group = text.lines().find(|line| line.contains("glossy R rays")).unwrap_or_else(|| panic!("{text}"));
    let counts = "16 glossy R rays (roughness 0.4), weight 0.0413 each: 0 hit, 16 missed";
    assert!(group.contains(counts), "{group}");
    assert!(group.contains("; mean returned (0.550 0.680 0.860)"), "{group}");
    assert!(group.ends_with("; their subtrees add (0.330 0.422 0.568) (--all-samples lists them)"), "{group}");
    assert_eq!(text.lines().filter(|line| line.contains("─ R depth 1")).count(), 0, "{text}");

    let mut all = arguments.to_vec();
    all.push("--all-samples");
    let output = glint(dir.path(), &all);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let group = text.lines().find(|line| line.contains("glossy R rays")).unwrap_or_else(|| panic!("{text}"));
    assert!(group.contains(counts) && group.ends_with("mean returned (0.550 0.680 0.860)"), "{group}");
    let children: Vec<&str> =
        text.lines().filter(|line| line.contains("─ R depth 1 weight 0.041, direction (")).collect();
    assert_eq!(children.len(), 16, "{text}");
    assert!(children.iter().all(|line| line.ends_with("hits nothing, background (0.550 0.680 0.860)")), "{text}");
}

#[test]
fn stats_count_glossy_rays_and_bound_a_hit_by_them() {
    // examples/glossy.toml: two point lights (two feelers a hit), and the rough glass's 16
    // glossy R and 16 glossy T rays are the most a hit may spawn: the bound is 2 + 32 = 34.
    let dir = tempfile::tempdir().unwrap();
    let scene = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/glossy.toml");
    let scene = scene.to_string_lossy().into_owned();
    let image = dir.path().join("g.png").to_string_lossy().into_owned();
    let arguments = ["render", scene.as_str(), "-W", "48", "-H", "24", "-s", "1", "--quiet", "-o", &image];
    let output = glint(dir.path(), &[&arguments[..], &["--stats=json"]].concat());
    assert!(output.status.success(), "{}", stderr(&output));
    let stats: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let bound = &stats["spawned_per_hit"];
    assert_eq!((bound["lights"].as_u64(), bound["feelers"].as_u64()), (Some(2), Some(2)));
    assert_eq!((bound["secondary"].as_u64(), bound["bound"].as_u64()), (Some(32), Some(34)));
    let rays = &stats["rays"];
    let glossy = rays["glossy"].as_u64().unwrap();
    assert!(glossy > 0 && glossy <= rays["reflected"].as_u64().unwrap() + rays["refracted"].as_u64().unwrap());
    assert_eq!(rays["area_shadow"], 0);
    let output = glint(dir.path(), &[&arguments[..], &["--stats"]].concat());
    let table = stdout(&output);
    assert!(table.contains("(the bound 2 + 32 = 34 (2 feelers to 2 lights, 32 R and T rays"), "{table}");
    assert!(!table.contains("area-light feelers"), "{table}");
}

#[test]
fn a_sample_of_a_blurred_scene_shows_its_time_and_stats_count_its_rays() {
    // examples/motion-blur.toml: the shutter is open over [0, 1]; each sample's camera ray
    // says when in it the sample was taken (sample 0 of 25 here), and `--stats` still runs.
    let dir = tempfile::tempdir().unwrap();
    let scene = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/motion-blur.toml");
    let scene = scene.to_string_lossy().into_owned();
    let arguments = ["explain", scene.as_str(), "--pixel", "30,20", "--width", "64", "--height", "36"];
    let output = glint(dir.path(), &arguments);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let camera = text.lines().find(|line| line.starts_with("camera depth 0")).unwrap_or_else(|| panic!("{text}"));
    let time: f32 = camera.split("time ").nth(1).and_then(|rest| rest.split(' ').next()).unwrap().parse().unwrap();
    assert!((0.0..1.0).contains(&time), "{camera}");
    let png = dir.path().join("blur.png");
    let png = png.to_string_lossy().into_owned();
    let rendered = glint(
        dir.path(),
        &["render", scene.as_str(), "-W", "32", "-H", "18", "-s", "2", "--stats", "-o", png.as_str()],
    );
    assert!(rendered.status.success(), "{}", stderr(&rendered));
}
