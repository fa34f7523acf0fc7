//! `glint explain` on the optics of issue 30, with values worked by hand: the Fresnel
//! reflectance F of a glass slab face-on and of a gold ball at an angle, the absorption over
//! the path inside a tinted block, and the wavelengths a dispersive prism splits white into.
//! Each scene is one object in front of a 3 x 3 camera whose centre pixel's one sample looks
//! straight along +z.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::material::Metal;
use glint_core::math::fresnel::conductor_reflectance_rgb;
use glint_core::math::{Color, Vec3A};
use serde_json::Value;
use std::process::Command;

/// Everything but the object: the camera at `camera` looking at `look_at`, one light, and a
/// white background so that every ray that leaves returns white.
fn scene(camera: &str, look_at: &str, object: &str) -> String {
    format!(
        r#"
[render]
width = 3
height = 3
samples = 1
max_depth = 4
background = [1, 1, 1]

[camera]
position = {camera}
look_at = {look_at}
fov = 20

[[light]]
type = "point"
position = [0, 10, -10]

{object}
"#
    )
}

/// A material that only refracts, with `more` keys.
fn clear(more: &str) -> String {
    format!("{{ color = [1, 1, 1], diffuse = 0, specular = 0, transparency = 1, ior = 1.5, {more} }}")
}

/// `glint explain` of the centre pixel, in `format`.
fn explain(toml: &str, format: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, toml).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["explain", &path.to_string_lossy(), "--pixel", "1,1", "--format", format])
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap()
}

fn explain_json(toml: &str) -> Value {
    let json: Value = serde_json::from_str(&explain(toml, "json")).unwrap();
    // Version 3 (issue 31's groups) reads the optics fields as version 2 did.
    assert_eq!(json["version"], 3);
    json
}

fn numbers(value: &Value) -> Vec<f64> {
    value.as_array().unwrap_or_else(|| panic!("an array, not {value}")).iter().map(|v| v.as_f64().unwrap()).collect()
}

fn vector(value: &Value) -> Vec3A {
    let [x, y, z] = numbers(value)[..] else { panic!("a vector, not {value}") };
    Vec3A::new(x as f32, y as f32, z as f32)
}

/// Every node of the tree, depth first.
fn nodes(tree: &Value) -> Vec<&Value> {
    let mut found = Vec::new();
    let mut pending = vec![tree];
    while let Some(node) = pending.pop() {
        found.push(node);
        pending.extend(node["children"].as_array().unwrap().iter().rev());
    }
    found
}

fn slab() -> String {
    let material = clear(r#"fresnel = "exact""#);
    scene(
        "[0, 0, -5]",
        "[0, 0, 0]",
        &format!(
            "[[object]]\nname = \"slab\"\ntype = \"box\"\nmin = [-1, -1, 0]\nmax = [1, 1, 0.5]\nmaterial = {material}"
        ),
    )
}

#[test]
fn a_glass_slab_seen_face_on_reflects_the_normal_incidence_fresnel_value() {
    let json = explain_json(&slab());
    let tree = &json["tree"];
    // Hecht, Optics, 4.6.2: at normal incidence R = ((n1 - n2) / (n1 + n2))^2 = 0.04.
    let expected = ((1.5_f64 - 1.0) / (1.5 + 1.0)).powi(2);
    for channel in numbers(&tree["hit"]["fresnel"]) {
        assert!((channel - expected).abs() < 1e-6, "F {channel}, expected {expected}");
    }
    // The weights were made with it: F for R, 1 - F for T.
    let children = tree["children"].as_array().unwrap();
    let weight = |kind: &str| {
        let child = children.iter().find(|child| child["kind"] == kind).unwrap();
        numbers(&child["weight"])[0]
    };
    assert!((weight("reflected") - expected).abs() < 1e-6);
    assert!((weight("refracted") - (1.0 - expected)).abs() < 1e-6);
    // Leaving the slab face-on meets the same F from inside.
    let inside = children.iter().find(|child| child["kind"] == "refracted").unwrap();
    assert!((numbers(&inside["hit"]["fresnel"])[0] - expected).abs() < 1e-6);

    let text = explain(&slab(), "text");
    assert!(text.contains("│   refraction 1.00 -> 1.50\n│   Fresnel F 0.040\n"), "{text}");
    let dot = explain(&slab(), "dot");
    assert!(dot.contains(r"refraction 1.00 -> 1.50\nFresnel F 0.040"), "{dot}");
    let svg = explain(&slab(), "svg");
    assert!(svg.contains("\u{3bc} 1.00\u{2192}1.50, F 0.040<"), "{svg}");
}

fn block() -> String {
    let material = clear("attenuation_color = [0.5, 0.5, 0.5], attenuation_distance = 1");
    scene(
        "[0, 0, -5]",
        "[0, 0, 0]",
        &format!(
            "[[object]]\nname = \"block\"\ntype = \"box\"\nmin = [-1, -1, 0]\nmax = [1, 1, 2]\nmaterial = {material}"
        ),
    )
}

#[test]
fn the_ray_inside_an_absorbing_block_keeps_the_beer_lambert_share_of_its_path() {
    let json = explain_json(&block());
    let tree = &json["tree"];
    assert!(tree.get("absorption").is_none(), "the camera ray travels in air: {tree}");
    let inside = &tree["children"][0];
    assert_eq!(inside["kind"], "refracted");
    assert_eq!(inside["hit"]["inside"], true);
    // glTF KHR_materials_volume: kept = attenuation_color ^ (length / attenuation_distance),
    // 0.5 ^ (2 / 1) over the block's thickness of 2.
    let absorption = &inside["absorption"];
    assert!((absorption["length"].as_f64().unwrap() - 2.0).abs() < 1e-4, "{absorption}");
    for channel in numbers(&absorption["kept"]) {
        assert!((channel - 0.25).abs() < 1e-5, "{absorption}");
    }
    // The weight includes it: the seed's transparency of 1 times 0.25.
    for channel in numbers(&inside["weight"]) {
        assert!((channel - 0.25).abs() < 1e-5, "{inside}");
    }
    let leaving = &inside["children"][0];
    assert!(leaving.get("absorption").is_none(), "the ray that leaves travels in air: {leaving}");

    let text = explain(&block(), "text");
    assert!(text.contains("│   absorbed over 2.000: keeps (0.250 0.250 0.250)\n"), "{text}");
    let dot = explain(&block(), "dot");
    assert!(dot.contains(r"weight 0.250\nabsorbed over 2.000: keeps (0.250 0.250 0.250)\n"), "{dot}");
    let svg = explain(&block(), "svg");
    assert!(svg.contains(">T1, keeps 0.250<"), "{svg}");
}

fn prism() -> String {
    let material = clear("dispersion = 0.5, dispersion_samples = 4");
    // An equilateral prism standing on its end: its faces' normals 120 degrees apart in the
    // x-z plane, the one facing the camera tilted 30 degrees from it.
    let object = format!(
        r#"[[object]]
name = "prism"
type = "csg"
operation = "intersection"
material = {material}
objects = [
  {{ type = "box", min = [-2, -1, -2], max = [2, 1, 2] }},
  {{ type = "plane", point = [0.25, 0, -0.433], normal = [0.5, 0, -0.866] }},
  {{ type = "plane", point = [0.25, 0, 0.433], normal = [0.5, 0, 0.866] }},
  {{ type = "plane", point = [-0.5, 0, 0], normal = [-1, 0, 0] }},
]"#
    );
    scene("[0, 0, -5]", "[0, 0, 0]", &object)
}

#[test]
fn a_dispersive_prism_splits_the_camera_ray_into_one_ray_a_band() {
    let json = explain_json(&prism());
    let tree = &json["tree"];
    assert!(tree.get("wavelength").is_none(), "the camera ray carries white light");
    let refracted: Vec<&Value> =
        tree["children"].as_array().unwrap().iter().filter(|child| child["kind"] == "refracted").collect();
    assert_eq!(refracted.len(), 4, "dispersion_samples = 4: {tree}");
    let wavelengths: Vec<f64> = refracted.iter().map(|child| child["wavelength"].as_f64().unwrap()).collect();
    for pair in wavelengths.windows(2) {
        assert!(pair[0] < pair[1], "distinct, from blue to red: {wavelengths:?}");
    }
    for wavelength in &wavelengths {
        assert!((400.0..700.0).contains(wavelength), "inside the bands' 400 to 700 nm: {wavelengths:?}");
    }
    // A ray split off stays at its wavelength, down to the sky.
    for (child, wavelength) in refracted.iter().zip(&wavelengths) {
        for node in nodes(child) {
            assert_eq!(node["wavelength"].as_f64(), Some(*wavelength), "{node}");
        }
    }

    let text = explain(&prism(), "text");
    let line = format!(", wavelength {:.1} nm: hits \"prism\" (prism (inline)) from inside", wavelengths[0]);
    assert!(text.contains(&line), "`{line}` in:\n{text}");
    assert_eq!(text.matches(" nm: hits").count(), 8, "four bands, each in and out: {text}");
    let dot = explain(&prism(), "dot");
    assert_eq!(dot.matches(r"\nwavelength ").count(), 8, "{dot}");
    let svg = explain(&prism(), "svg");
    for wavelength in &wavelengths {
        assert!(svg.contains(&format!(">T1, {wavelength:.1} nm<")), "the band at {wavelength} nm in:\n{svg}");
    }
}

fn gold_ball() -> String {
    // The centre ray passes 0.85 from the ball's centre: it meets the gold at about 58 degrees.
    scene(
        "[0, 0, -5]",
        "[0.7, 0.5, 0]",
        "[[object]]\nname = \"gold ball\"\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\nmaterial = { metal = \"gold\" }",
    )
}

#[test]
fn a_gold_ball_s_fresnel_is_the_conductor_reflectance_at_the_hit_s_angle() {
    let json = explain_json(&gold_ball());
    let tree = &json["tree"];
    let hit = &tree["hit"];
    let cos_incident = -vector(&tree["direction"]).dot(vector(&hit["normal"]));
    assert!(cos_incident > 0.4 && cos_incident < 0.6, "an oblique hit: cos {cos_incident}");
    let (n, k) = Metal::Gold.complex_ior();
    let expected = conductor_reflectance_rgb(cos_incident, n, k, 1.0);
    let explained = numbers(&hit["fresnel"]);
    for (channel, expected) in explained.iter().zip(expected.to_array()) {
        assert!((channel - f64::from(expected)).abs() < 1e-5, "F {explained:?}, expected {expected:?}");
    }
    assert!(explained[0] > explained[1] && explained[1] > explained[2], "gold reflects red most: {explained:?}");
    // The mirror ray's weight is F (times the default reflective of 1 a metal gets).
    let reflected = &tree["children"][0];
    assert_eq!(reflected["kind"], "reflected");
    for (weight, channel) in numbers(&reflected["weight"]).iter().zip(&explained) {
        assert!((weight - channel).abs() < 1e-6);
    }

    let text = explain(&gold_ball(), "text");
    let [red, green, blue] = Color::new(explained[0] as f32, explained[1] as f32, explained[2] as f32).to_array();
    let line = format!("Fresnel F ({red:.3} {green:.3} {blue:.3})");
    assert!(text.contains(&line), "`{line}` in:\n{text}");
    assert!(explain(&gold_ball(), "dot").contains(&line));
}
