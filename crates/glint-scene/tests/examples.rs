//! Every example scene loads and renders, and renders the same on any number of threads.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use glint_core::render::{RenderSettings, Unobserved, render};
use glint_scene::{LoadedScene, load_file};
use std::path::{Path, PathBuf};

fn examples() -> Vec<PathBuf> {
    let directory = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&directory)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| matches!(path.extension().and_then(|e| e.to_str()), Some("toml" | "json")))
        .collect();
    paths.sort();
    paths
}

fn load(path: &Path) -> LoadedScene {
    match load_file(path) {
        Ok(loaded) => loaded,
        Err(error) => panic!("{}: {error}", path.display()),
    }
}

/// The scene's settings with its width brought down to `width`, keeping the aspect.
fn small(loaded: &LoadedScene, width: u32) -> RenderSettings {
    let settings = &loaded.built.settings;
    let height = (settings.height * width / settings.width).max(1);
    RenderSettings { width, height, ..settings.clone() }
}

#[test]
fn the_issue_lists_these_examples() {
    let names: Vec<String> = examples().iter().map(|p| p.file_stem().unwrap().to_string_lossy().into_owned()).collect();
    for required in [
        "whitted",
        "refractive-indices",
        "water-glass",
        "diamond",
        "coloured-shadows",
        "many-spheres",
        "glass-dragon",
        "shapes",
        "dispersion",
        "absorption",
        "metals",
        "depth-of-field",
        "soft-shadows",
        "glossy",
        "motion-blur",
    ] {
        assert!(names.iter().any(|name| name == required), "examples/{required}.toml is missing");
    }
}

#[test]
fn every_example_loads_and_renders_at_64_pixels() {
    for path in examples().into_iter().filter(|path| common::renderable(path)) {
        let loaded = load(&path);
        let output = render(&loaded.built.scene, &small(&loaded, 64), &Unobserved).unwrap();
        assert_eq!(output.film.width(), 64);
        assert!(output.film.pixels().iter().all(|color| color.is_finite()), "{}", path.display());
        // Something is in view: not every pixel is the background.
        let background = loaded.built.scene.environment().background;
        assert!(output.film.pixels().iter().any(|color| *color != background), "{} shows nothing", path.display());
        assert_eq!(output.stats.rays.non_finite_samples, 0);
    }
}

#[test]
fn many_spheres_has_at_least_a_thousand_spheres_and_three_lights() {
    let loaded = load(&examples().into_iter().find(|p| p.ends_with("many-spheres.toml")).unwrap());
    let spheres = loaded.built.scene.primitives().iter().filter(|p| p.shape.kind_name() == "sphere").count();
    assert!(spheres >= 1000, "{spheres} spheres");
    assert_eq!(loaded.built.scene.lights().len(), 3);
}

#[test]
fn thread_count_and_tile_size_never_change_a_bit() {
    for name in ["whitted.toml", "water-glass.toml", "coloured-shadows.toml", "soft-shadows.toml"] {
        let loaded = load(&examples().into_iter().find(|p| p.ends_with(name)).unwrap());
        let base = small(&loaded, 48);
        let one_thread = RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() };
        let two_threads = RenderSettings { threads: Some(2), tile_size: 5, ..base.clone() };
        let first = render(&loaded.built.scene, &one_thread, &Unobserved).unwrap();
        let second = render(&loaded.built.scene, &two_threads, &Unobserved).unwrap();
        let bits = |film: &glint_core::film::Film| -> Vec<[u32; 3]> {
            film.pixels().iter().map(|c| c.to_array().map(f32::to_bits)).collect()
        };
        assert_eq!(bits(&first.film), bits(&second.film), "{name}");
        assert_eq!(first.stats.rays, second.stats.rays, "{name}");
    }
}
