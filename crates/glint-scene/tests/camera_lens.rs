//! The thin lens as a scene file writes it, read into the core's camera: `aperture` as the
//! radius, `f_number` with `focal_length` by `radius = focal_length / (2 f_number)`,
//! `focus_distance`, `focus_on` by its distance along the view, the look_at's by default,
//! `aperture_blades` and `aperture_rotation`; and `aperture = 0` rendering the pinhole's bits.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::camera::{Aperture, Camera, ThinLens};
use glint_core::render::{Unobserved, render};
use glint_scene::{LoadedScene, SceneFormat, SourceFile, load_str};

const SCENE: &str = "[render]\nwidth = 48\nheight = 32\nsamples = 2\n\n[[light]]\ntype = \"point\"\nposition = [-3, 5, -4]\n\n[[object]]\ntype = \"sphere\"\ncenter = [0, 1, 0]\nmaterial = \"mirror\"\n\n[[object]]\ntype = \"plane\"\n";

fn load(camera_keys: &str) -> LoadedScene {
    let text = format!("[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n{camera_keys}\n{SCENE}");
    load_str(SourceFile::new("lens.toml", &text), SceneFormat::Toml).unwrap()
}

fn camera(camera_keys: &str) -> Camera {
    *load(camera_keys).built.scene.camera()
}

#[test]
fn the_lens_keys_make_the_core_s_thin_lens() {
    assert_eq!(camera("").lens(), None);
    // Focused on the look_at, 5 ahead, when no focus is given.
    assert_eq!(
        camera("aperture = 0.1").lens(),
        Some(ThinLens { radius: 0.1, focus_distance: 5.0, aperture: Aperture::Disk })
    );
    // A 50 mm lens at f/2 in a scene in metres: a radius of 0.05 / 4 = 0.0125.
    let f_number = camera("f_number = 2\nfocal_length = 0.05\nfocus_distance = 3").lens().unwrap();
    assert_eq!((f_number.radius, f_number.focus_distance), (0.0125, 3.0));
    // focus_on a point 7 ahead and 2 to the side: its distance along the view, 7.
    let on = camera("aperture = 0.2\nfocus_on = [2, 1, 2]").lens().unwrap();
    assert!((on.focus_distance - 7.0).abs() < 1e-6, "{}", on.focus_distance);
    let hexagon = camera("aperture = 0.2\naperture_blades = 6\naperture_rotation = 90").lens().unwrap();
    assert_eq!(hexagon.aperture, Aperture::Polygon { blades: 6, rotation_radians: 90f32.to_radians() });
    // A radius of 0 is the pinhole, whatever the other keys say.
    assert_eq!(camera("aperture = 0\nfocus_distance = 2\naperture_blades = 5").lens(), None);
}

#[test]
fn aperture_zero_renders_the_pinhole_s_bits() {
    let image = |keys: &str| {
        let loaded = load(keys);
        let film = render(&loaded.built.scene, &loaded.built.settings, &Unobserved).unwrap().film;
        film.pixels().iter().map(|color| color.to_array().map(f32::to_bits)).collect::<Vec<_>>()
    };
    let pinhole = image("");
    assert_eq!(image("aperture = 0\nfocus_distance = 2"), pinhole);
    assert_ne!(image("aperture = 0.1\nfocus_distance = 2"), pinhole);
}
