//! Glossy reflection and refraction against their closed forms: the Phong lobe's sampled
//! directions have the mean and spread of `cos^e`; roughness 0 is the mirror bit for bit and
//! a tiny roughness is the mirror within the lobe's error; a glossy mirror blurs a reflected
//! edge by the width the lobe predicts, wider as it is rougher; and a glossy render is the
//! same bits on any thread count, tile size or part of the image, explained or layered.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::scenes;
use glint_core::camera::Camera;
use glint_core::explain::explain_pixel;
use glint_core::film::{Film, Tile};
use glint_core::geometry::{AxisBox, Shape};
use glint_core::integrator::{RayKind, SamplePurpose, SampleStream};
use glint_core::material::{Material, ReadyMaterial, glossy_rays_at_depth};
use glint_core::math::lobe::{PhongLobe, stratified};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderPart, RenderSettings, Unobserved, render, render_layers, render_part};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;

fn bits(film: &Film) -> Vec<[u32; 3]> {
    film.pixels().iter().map(|color| color.to_array().map(f32::to_bits)).collect()
}

/// Mean and standard error of the mean of `values`.
fn mean_and_error(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt())
}

#[test]
fn sampled_directions_have_the_lobes_mean_cosine_and_spread() {
    // 64 hits of 64 glossy rays each (stratified as a hit draws them), numbers from the
    // sample stream at fixed keys. Each statistic within 5 standard errors of its closed form
    // (the errors from the samples themselves; stratification only makes them smaller).
    let axis = Vec3A::new(0.3, -0.5, 0.8).normalize();
    for roughness in [1.0_f32, 0.5, 0.2, 0.05] {
        let lobe = PhongLobe::from_roughness(roughness);
        let (mut cosines, mut squared_cosines, mut across, mut spread) = (vec![], vec![], vec![], vec![]);
        let (first, _) = axis.any_orthonormal_pair();
        for hit in 0..64 {
            let stream = SampleStream::new(hit % 8, hit / 8, 3).child(RayKind::Reflected);
            for sample in 0..64 {
                let numbers = stratified(sample, 64, stream.get_2d(SamplePurpose::Lobe { sample }));
                let direction = lobe.sample(axis, numbers);
                assert!((direction.length() - 1.0).abs() < 1e-5);
                let cosine = f64::from(direction.dot(axis));
                assert!(cosine >= 0.0, "{roughness}: below the lobe's hemisphere");
                cosines.push(cosine);
                squared_cosines.push(cosine * cosine);
                across.push(f64::from(direction.dot(first)));
                // On a plane at distance 1 across the axis, the offset along `first`.
                spread.push((f64::from(direction.dot(first)) / cosine).powi(2));
            }
        }
        let e = f64::from(lobe.exponent);
        let (mean, error) = mean_and_error(&cosines);
        assert!((mean - (e + 1.0) / (e + 2.0)).abs() < 5.0 * error, "{roughness}: E[cos] {mean}");
        assert!((mean - lobe.mean_cosine()).abs() < 5.0 * error);
        let (mean_square, error) = mean_and_error(&squared_cosines);
        assert!((mean_square - (e + 1.0) / (e + 3.0)).abs() < 5.0 * error, "{roughness}: E[cos^2] {mean_square}");
        // Azimuth uniform: no drift across the axis.
        let (drift, error) = mean_and_error(&across);
        assert!(drift.abs() < 5.0 * error, "{roughness}: drift {drift}");
        if e > 5.0 {
            // E[tan^2 theta cos^2 phi] = 1 / (e - 1) (math::lobe::PhongLobe::spread_on_a_plane).
            let (mean, error) = mean_and_error(&spread);
            let expected = lobe.spread_on_a_plane().powi(2);
            assert!((mean - expected).abs() < 5.0 * error, "{roughness}: spread {mean} against {expected}");
            assert!((mean - 1.0 / (e - 1.0)).abs() < 5.0 * error);
        }
    }
    // Rough 0.5's mean cosine by hand: e = 6, 7 / 8.
    assert_eq!(PhongLobe::from_roughness(0.5).mean_cosine(), 0.875);
}

#[test]
fn the_number_of_glossy_rays_shrinks_with_depth() {
    assert_eq!(glossy_rays_at_depth(16, 0), 16);
    assert_eq!(glossy_rays_at_depth(16, 1), 4);
    assert_eq!(glossy_rays_at_depth(3, 1), 3);
    assert_eq!(glossy_rays_at_depth(16, 2), 1);
    assert_eq!(glossy_rays_at_depth(16, 7), 1);
}

/// A white self-lit wall filling `x > 0` at `z = -distance` (behind the camera), facing a
/// mirror at `z = 1` of `roughness`; no lights, no ambient, so a pixel's value is the share
/// of its glossy rays that meet the wall. The camera at the origin looks along `+z` through
/// a strip whose pixel is 1/800 wide at distance 1.
fn reflected_edge_scene(roughness: f32, distance: f32) -> Scene {
    let fov = (2.0 * 0.02_f32.atan()).to_degrees();
    let camera = Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, fov).unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let dark = Material {
        color: Texture::Solid(Color::BLACK),
        ambient: Color::BLACK,
        diffuse: 0.0,
        specular: Color::BLACK,
        ..Material::default()
    };
    let glow = builder.add_material(Material { emissive: Color::WHITE, ..dark.clone() });
    let mirror = builder.add_material(Material { reflective: Color::WHITE, reflect_roughness: roughness, ..dark });
    let wall = AxisBox::new(Vec3A::new(0.0, -500.0, -distance - 1e-3), Vec3A::new(500.0, 500.0, -distance));
    builder.add_object("wall", Shape::Box(wall), Transform::IDENTITY, glow, false).unwrap();
    let glass = AxisBox::new(Vec3A::new(-500.0, -500.0, 1.0), Vec3A::new(500.0, 500.0, 2.0));
    builder.add_object("mirror", Shape::Box(glass), Transform::IDENTITY, mirror, false).unwrap();
    builder.build()
}

/// Each column's mean over the rows (the red channel: the wall is white).
fn column_profile(film: &Film) -> Vec<f64> {
    (0..film.width())
        .map(|x| {
            (0..film.height()).map(|y| f64::from(film.pixel(x, y).to_array()[0])).sum::<f64>()
                / f64::from(film.height())
        })
        .collect()
}

/// The film column (pixel centres at `i + 0.5`) where the rising `profile` first reaches
/// `level`, by linear interpolation.
fn crossing(profile: &[f64], level: f64) -> f64 {
    let i = profile.iter().position(|value| *value >= level).unwrap();
    assert!(i > 0, "the profile starts above {level}");
    let (a, b) = (profile[i - 1], profile[i]);
    i as f64 - 0.5 + (level - a) / (b - a)
}

#[test]
fn a_glossy_mirror_blurs_a_reflected_edge_by_the_lobes_width() {
    // A camera ray at film slope `a` meets the mirror at x = a and comes back along
    // (a, -1) to the wall at x = a (2 + D): the edge is at the middle column. A glossy ray
    // deviates across the edge by (1 + D) tan(theta) cos(phi) on the wall, whose standard
    // deviation is (1 + D) / sqrt(e - 1); on the film that is (1 + D) / (2 + D) / sqrt(e - 1)
    // of slope, 800 pixels a unit. For the large exponents here cos^e(theta) is
    // exp(-e theta^2 / 2) to within 1 / e, so the edge's profile is a Gaussian's integral and
    // its 16% to 84% width is twice that deviation. The pixel's box jitter (standard
    // deviation 1 / sqrt(12) pixel) adds in quadrature. Tolerance: 8% of the width.
    let distance = 9.0_f32;
    let settings = RenderSettings { width: 160, height: 32, samples_per_axis: 4, ..RenderSettings::default() };
    let mut widths = vec![];
    for roughness in [0.01_f32, 0.02, 0.04] {
        let film = render(&reflected_edge_scene(roughness, distance), &settings, &Unobserved).unwrap().film;
        let profile = column_profile(&film);
        let width = crossing(&profile, 0.8413) - crossing(&profile, 0.1587);
        let e = f64::from(PhongLobe::from_roughness(roughness).exponent);
        let d = f64::from(distance);
        let deviation_pixels = 800.0 * (1.0 + d) / (2.0 + d) / (e - 1.0).sqrt();
        let predicted = 2.0 * (deviation_pixels.powi(2) + 1.0 / 12.0).sqrt();
        assert!((width - predicted).abs() < 0.08 * predicted, "roughness {roughness}: {width} px against {predicted}");
        // The edge stays where the mirror puts it: the middle column.
        assert!((crossing(&profile, 0.5) - 80.0).abs() < 0.5, "{roughness}");
        widths.push(width);
    }
    assert!(widths[0] < widths[1] && widths[1] < widths[2], "{widths:?}");
}

#[test]
fn roughness_zero_is_the_mirror_bit_for_bit_and_a_tiny_roughness_is_close() {
    let settings = RenderSettings { width: 40, height: 8, samples_per_axis: 2, ..RenderSettings::default() };
    let mirror = render(&reflected_edge_scene(0.0, 9.0), &settings, &Unobserved).unwrap();
    // The sharp edge: every column but the middle two is 0 or 1.
    let profile = column_profile(&mirror.film);
    assert!(profile.iter().enumerate().all(|(x, v)| (19..=20).contains(&x) || *v == 0.0 || *v == 1.0), "{profile:?}");
    assert_eq!(mirror.stats.rays.glossy, 0);
    assert_eq!(mirror.stats.rays.reflected, u64::from(40 * 8 * 4_u32));
    // A tiny roughness sends 16 rays a hit; its lobe (deviation 800 * 10/11 * 1e-6 / sqrt(2)
    // of a pixel) leaves the image the mirror's to within the pixels' share of rays that
    // cross the edge: the two middle columns alone may differ.
    let tiny = render(&reflected_edge_scene(1e-6, 9.0), &settings, &Unobserved).unwrap();
    assert_eq!(tiny.stats.rays.glossy, u64::from(40 * 8 * 4 * 16_u32));
    let tiny_profile = column_profile(&tiny.film);
    for x in 0..40 {
        if !(19..=20).contains(&x) {
            assert_eq!(profile[x], tiny_profile[x], "column {x}");
        } else {
            assert!((profile[x] - tiny_profile[x]).abs() < 0.2, "column {x}");
        }
    }
    // A ready mirror with `glossy_samples` changed but roughness 0: the same bits.
    let plain = still_life(ReadyMaterial::Mirror.material(), ReadyMaterial::Glass.material());
    let with_samples = still_life(
        Material { glossy_samples: 7, ..ReadyMaterial::Mirror.material() },
        Material { glossy_samples: 3, ..ReadyMaterial::Glass.material() },
    );
    let settings = RenderSettings { width: 48, height: 36, samples_per_axis: 2, ..RenderSettings::default() };
    let one = render(&plain, &settings, &Unobserved).unwrap();
    let other = render(&with_samples, &settings, &Unobserved).unwrap();
    assert_eq!(bits(&one.film), bits(&other.film));
    assert_eq!(one.stats.rays, other.stats.rays);
}

/// The still life (tests/common) with `mirror` and `glass` balls, on a floor that reflects
/// 0.3, rough (0.3) where the mirror is.
fn still_life(mirror: Material, glass: Material) -> Scene {
    let floor = Material {
        reflective: Color::gray(0.3),
        reflect_roughness: if mirror.reflect_roughness > 0.0 { 0.3 } else { 0.0 },
        ..scenes::still_life_floor()
    };
    scenes::still_life(scenes::still_life_camera(), floor, mirror, glass, scenes::still_life_light())
}

#[test]
fn a_glossy_render_is_the_same_on_any_thread_count_and_tile_size_and_when_explained() {
    let scene = still_life(
        Material { reflect_roughness: 0.2, glossy_samples: 9, ..ReadyMaterial::Mirror.material() },
        Material {
            reflect_roughness: 0.1,
            transmit_roughness: 0.25,
            glossy_samples: 5,
            ..ReadyMaterial::Glass.material()
        },
    );
    let base = RenderSettings { width: 40, height: 30, samples_per_axis: 2, ..RenderSettings::default() };
    let reference =
        render(&scene, &RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() }, &Unobserved).unwrap();
    assert!(reference.stats.rays.glossy > 0);
    for (threads, tile_size) in [(2, 16), (1, 7), (2, 7)] {
        let other =
            render(&scene, &RenderSettings { threads: Some(threads), tile_size, ..base.clone() }, &Unobserved).unwrap();
        assert_eq!(bits(&reference.film), bits(&other.film), "{threads} threads, tiles of {tile_size}");
        assert_eq!(reference.stats.rays.glossy, other.stats.rays.glossy);
    }
    let region = Tile { x0: 5, y0: 3, x1: 29, y1: 22 };
    let part =
        render_part(&scene, &base, &RenderPart { region, first_sample: 0, sample_count: 4 }, &Unobserved).unwrap();
    for y in region.y0..region.y1 {
        for x in region.x0..region.x1 {
            let (got, want) = (part.film.pixel(x - region.x0, y - region.y0), reference.film.pixel(x, y));
            assert_eq!(got.to_array().map(f32::to_bits), want.to_array().map(f32::to_bits), "pixel ({x}, {y})");
        }
    }
    // The gloss changes the picture.
    let smooth = still_life(ReadyMaterial::Mirror.material(), ReadyMaterial::Glass.material());
    assert_ne!(bits(&reference.film), bits(&render(&smooth, &base, &Unobserved).unwrap().film));
    let layered = render_layers(&scene, &base, &Unobserved).unwrap();
    for (x, y) in [(10, 10), (24, 20), (30, 12)] {
        let rendered = reference.film.pixel(x, y).to_array().map(f32::to_bits);
        let explained = explain_pixel(&scene, &base, x, y).unwrap().pixel_color;
        assert_eq!(explained.to_array().map(f32::to_bits), rendered);
        assert_eq!(layered.layers.pixel(x, y).beauty.to_array().map(f32::to_bits), rendered);
    }
}
