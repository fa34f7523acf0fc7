//! Issue 30's material keys as a scene file writes them, read into the core's material:
//! each key's value, its defaults, and the rules that join them (an unset `reflective`
//! becomes 1 when Fresnel or a metal is asked for; `fresnel = "none"` on a ready
//! dielectric gives back its fixed split).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::material::{Absorption, FresnelMode, Material, Metal};
use glint_core::math::Color;
use glint_scene::{SceneFormat, SourceFile, load_str};

/// The material of the one sphere of a scene whose `[materials.m]` is `keys`.
fn material(keys: &str) -> Material {
    let text = format!(
        "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n\n[materials.m]\n{keys}\n\n[[object]]\ntype = \"sphere\"\nmaterial = \"m\"\n"
    );
    let loaded = load_str(SourceFile::new("optics.toml", &text), SceneFormat::Toml).unwrap();
    loaded.built.scene.material_of(glint_core::scene::ObjectId(0)).clone()
}

#[test]
fn fresnel_on_makes_an_unset_reflective_one_and_keeps_a_written_one() {
    let exact = material("transparency = 0.9\nior = 1.5\nfresnel = \"exact\"");
    assert_eq!(
        (exact.fresnel, exact.reflective, exact.transparency),
        (FresnelMode::Exact, Color::WHITE, Color::gray(0.9))
    );
    let schlick = material("reflective = 0.5\nfresnel = \"schlick\"");
    assert_eq!((schlick.fresnel, schlick.reflective), (FresnelMode::Schlick, Color::gray(0.5)));
    // A user-written material keeps the seed's fixed weights unless it asks.
    let plain = material("reflective = 0.3\ntransparency = 0.6");
    assert_eq!((plain.fresnel, plain.reflective), (FresnelMode::None, Color::gray(0.3)));
}

#[test]
fn fresnel_none_on_ready_glass_is_its_old_fixed_split() {
    // ((1.51 - 1) / (1.51 + 1))^2 = 0.041286 reflected, the rest transmitted.
    let old = material("preset = \"glass\"\nfresnel = \"none\"");
    assert_eq!(old.fresnel, FresnelMode::None);
    assert!((old.reflective.red() - 0.041286).abs() < 1e-6);
    assert!((old.transparency.red() - (1.0 - 0.041286)).abs() < 1e-6);
}

#[test]
fn absorption_keys_give_each_curve_with_its_defaults() {
    let beer = material("attenuation_color = [0.5, 0.8, 0.9]\nattenuation_distance = 2");
    assert_eq!(beer.absorption, Absorption::BeerLambert { color: Color::new(0.5, 0.8, 0.9), distance: 2.0 });
    let unit = material("attenuation_color = [0.5, 0.8, 0.9]");
    assert_eq!(unit.absorption, Absorption::BeerLambert { color: Color::new(0.5, 0.8, 0.9), distance: 1.0 });
    let fade = material("fade_distance = 3");
    assert_eq!(fade.absorption, Absorption::PovRayFade { color: Color::BLACK, distance: 3.0, power: 2.0 });
    let exponential = material("fade_distance = 3\nfade_power = 1001\nfade_color = [0.3, 0.9, 0.6]");
    assert_eq!(
        exponential.absorption,
        Absorption::PovRayFade { color: Color::new(0.3, 0.9, 0.6), distance: 3.0, power: 1001.0 }
    );
}

#[test]
fn dispersion_is_twenty_over_the_abbe_number_and_samples_default_to_seven() {
    let gltf = material("ior = 2.417\ndispersion = 0.4");
    let dispersion = gltf.dispersion.unwrap();
    assert_eq!((dispersion.abbe, dispersion.samples), (50.0, 7));
    let abbe = material("abbe = 55.3\ndispersion_samples = 12").dispersion.unwrap();
    assert_eq!((abbe.abbe, abbe.samples), (55.3, 12));
    assert!(material("dispersion = 0").dispersion.is_none(), "glTF's 0 is no dispersion");
}

#[test]
fn a_metal_by_name_or_by_index_is_a_conductor_reflecting_by_its_fresnel() {
    let gold = material("metal = \"gold\"");
    let conductor = gold.conductor.unwrap();
    assert_eq!((conductor.n, conductor.k), Metal::Gold.complex_ior());
    assert_eq!(gold.reflective, Color::WHITE);
    let own = material("metal = { n = [0.2, 0.5, 1.3], k = [3.4, 2.2, 1.9] }\nreflective = 0.8").conductor.unwrap();
    assert_eq!((own.n, own.k), (Color::new(0.2, 0.5, 1.3), Color::new(3.4, 2.2, 1.9)));
    // The ready metals are materials by name.
    let text = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n\n[[object]]\ntype = \"sphere\"\nmaterial = \"copper\"\n";
    let loaded = load_str(SourceFile::new("copper.toml", text), SceneFormat::Toml).unwrap();
    let copper = loaded.built.scene.material_of(glint_core::scene::ObjectId(0)).conductor.unwrap();
    assert_eq!((copper.n, copper.k), Metal::Copper.complex_ior());
}
