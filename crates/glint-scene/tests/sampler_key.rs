//! `[render] sampler` (issue 31 item 6) in TOML and JSON: each value gives its sampler, and
//! a scene that names none gets the default. Bad values are diagnostics.rs's snapshots.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::integrator::Sampler;
use glint_scene::{SceneFormat, SourceFile, load_str};

const CAMERA: &str = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n";

fn toml_sampler(render: &str) -> Sampler {
    let text = format!("[render]\nsamples = 2\n{render}\n{CAMERA}");
    load_str(SourceFile::new("sampler.toml", &text), SceneFormat::Toml).unwrap().built.settings.sampler
}

#[test]
fn each_value_names_its_sampler_in_toml_and_json() {
    assert_eq!(toml_sampler("sampler = \"sobol\""), Sampler::Sobol);
    assert_eq!(toml_sampler("sampler = \"independent\""), Sampler::Independent);
    assert_eq!(toml_sampler(""), Sampler::default());
    let json = "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0] },\n  \"render\": { \"sampler\": \"independent\" }\n}\n";
    let loaded = load_str(SourceFile::new("sampler.json", json), SceneFormat::Json).unwrap();
    assert_eq!(loaded.built.settings.sampler, Sampler::Independent);
}
