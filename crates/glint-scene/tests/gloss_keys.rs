//! Issue 31's glossy keys as a scene file writes them, read into the core's material:
//! `roughness` sets both sides, a side's own key wins over it, `glossy_samples` defaults to 16,
//! and JSON reads them as TOML does.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::material::{DEFAULT_GLOSSY_SAMPLES, Material};
use glint_scene::{SceneFormat, SourceFile, load_str};

/// The material of the one sphere of a scene whose `[materials.m]` is `keys`.
fn material(keys: &str) -> Material {
    let text = format!(
        "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n\n[materials.m]\n{keys}\n\n[[object]]\ntype = \"sphere\"\nmaterial = \"m\"\n"
    );
    let loaded = load_str(SourceFile::new("gloss.toml", &text), SceneFormat::Toml).unwrap();
    loaded.built.scene.material_of(glint_core::scene::ObjectId(0)).clone()
}

fn gloss(material: &Material) -> (f32, f32, u32) {
    (material.reflect_roughness, material.transmit_roughness, material.glossy_samples)
}

#[test]
fn roughness_sets_both_sides_and_a_sides_own_key_wins() {
    assert_eq!(gloss(&material("reflective = 0.5")), (0.0, 0.0, DEFAULT_GLOSSY_SAMPLES));
    assert_eq!(DEFAULT_GLOSSY_SAMPLES, 16);
    assert_eq!(gloss(&material("roughness = 0.3")), (0.3, 0.3, 16));
    assert_eq!(gloss(&material("roughness = 0.3\ntransmit_roughness = 0.1")), (0.3, 0.1, 16));
    assert_eq!(gloss(&material("reflect_roughness = 0.25\nglossy_samples = 9")), (0.25, 0.0, 9));
    assert_eq!(gloss(&material("preset = \"glass\"\ntransmit_roughness = 1")), (0.0, 1.0, 16));
}

#[test]
fn a_material_extending_a_rough_one_keeps_its_roughness() {
    let text = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n\n[materials.base]\nroughness = 0.2\nglossy_samples = 4\n\n[materials.m]\nextends = \"base\"\ntransmit_roughness = 0.5\n\n[[object]]\ntype = \"sphere\"\nmaterial = \"m\"\n";
    let loaded = load_str(SourceFile::new("extends.toml", text), SceneFormat::Toml).unwrap();
    let material = loaded.built.scene.material_of(glint_core::scene::ObjectId(0));
    assert_eq!(gloss(material), (0.2, 0.5, 4));
}

#[test]
fn json_reads_the_keys_as_toml_does() {
    let text = r#"{ "camera": { "position": [0, 1, -5], "look_at": [0, 1, 0] },
      "materials": { "m": { "reflective": 1, "reflect_roughness": 0.4, "glossy_samples": 25 } },
      "object": [ { "type": "sphere", "material": "m" } ] }"#;
    let loaded = load_str(SourceFile::new("gloss.json", text), SceneFormat::Json).unwrap();
    let material = loaded.built.scene.material_of(glint_core::scene::ObjectId(0));
    assert_eq!(gloss(material), (0.4, 0.0, 25));
}
