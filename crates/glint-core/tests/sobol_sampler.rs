//! The Owen-scrambled Sobol sampler (integrator/stream.rs, "Samplers") against the
//! properties that make it worth having: for `2^m` samples a pixel the 2-D dimensions of a
//! purpose are a (0, m, 2)-net in base 2 and each 1-D dimension has one point in each of the
//! `2^m` intervals; pixels, purposes and paths get different points; a smooth integrand's
//! mean has a smaller error than the independent sampler's; the pixel position is the
//! independent jitter bit for bit; and a render with a lens, an area light and a glossy
//! surface is the same bits on any thread count, tile size or part of the image.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::film_bits;
use glint_core::camera::{Aperture, Camera, ThinLens};
use glint_core::film::Tile;
use glint_core::geometry::{Plane, Shape, Sphere};
use glint_core::integrator::{RayKind, SamplePurpose, SampleStream, Sampler};
use glint_core::light::{AreaSampling, Falloff, Light, RectLight};
use glint_core::material::Material;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderPart, RenderSettings, Unobserved, combine_means, render, render_part};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;
use std::collections::HashSet;
use std::f64::consts::PI;

/// What a test draws from a stream.
type Draw<T> = fn(&SampleStream) -> T;

/// The stream of sample `index` of pixel `(x, y)` drawing Sobol points, down `edges`.
fn sobol_stream(x: u32, y: u32, index: u32, edges: &[RayKind]) -> SampleStream {
    edges.iter().fold(SampleStream::new(x, y, index).with_sampler(Sampler::Sobol), |stream, &kind| stream.child(kind))
}

/// Whether `points` (`2^m` of them) put exactly one point in every elementary interval
/// `[a / 2^i, (a + 1) / 2^i) x [b / 2^j, (b + 1) / 2^j)` with `i + j = m`.
fn is_a_zero_m_two_net(points: &[[f32; 2]], m: u32) -> bool {
    assert_eq!(points.len(), 1 << m);
    (0..=m).all(|i| {
        let j = m - i;
        let cells: HashSet<(u32, u32)> =
            points.iter().map(|&[u, v]| ((u * (1u32 << i) as f32) as u32, (v * (1u32 << j) as f32) as u32)).collect();
        cells.len() == points.len()
    })
}

/// Whether `numbers` (`2^m` of them) put one in each interval `[k / 2^m, (k + 1) / 2^m)`.
fn is_stratified(numbers: &[f32], m: u32) -> bool {
    let cells: HashSet<u32> = numbers.iter().map(|&u| (u * (1u32 << m) as f32) as u32).collect();
    numbers.len() == 1 << m && cells.len() == numbers.len()
}

#[test]
fn a_pixel_s_lens_points_are_a_zero_m_two_net_for_every_power_of_two() {
    for (x, y) in [(0, 0), (3, 7), (479, 269), (16_383, 16_383)] {
        for m in 0..=10 {
            let points: Vec<[f32; 2]> =
                (0..1 << m).map(|index| sobol_stream(x, y, index, &[]).get_2d(SamplePurpose::Lens)).collect();
            assert!(is_a_zero_m_two_net(&points, m), "pixel ({x}, {y}), 2^{m} samples");
            assert!(points.iter().flatten().all(|u| (0.0..1.0).contains(u)));
        }
    }
}

#[test]
fn a_hit_s_light_and_lobe_numbers_stay_the_independent_ones() {
    // A hit's feelers and glossy rays are stratified at the hit already; Sobol across the
    // pixel's samples bought them under 1 dB for 18 to 44 % more instructions
    // (docs/performance.md, "Low-discrepancy sampling"), so they draw the independent numbers.
    let path = [RayKind::Reflected, RayKind::Refracted];
    for index in 0..64 {
        let sobol = sobol_stream(11, 5, index, &path);
        let plain = sobol.with_sampler(Sampler::Independent);
        for purpose in [
            SamplePurpose::Light { light: 0, feeler: 0 },
            SamplePurpose::Light { light: 2, feeler: 7 },
            SamplePurpose::Lobe { sample: 0 },
            SamplePurpose::Lobe { sample: 5 },
        ] {
            assert_eq!(sobol.get_2d(purpose), plain.get_2d(purpose), "{purpose:?}, sample {index}");
        }
    }
}

#[test]
fn every_one_dimensional_dimension_has_one_point_in_each_interval() {
    for m in 0..=8 {
        let draws: [(&str, Draw<f32>); 4] = [
            ("time", |s| s.get_1d(SamplePurpose::Time)),
            ("wavelength", |s| s.get_1d(SamplePurpose::Wavelength)),
            ("lens u", |s| s.get_2d(SamplePurpose::Lens)[0]),
            ("lens v", |s| s.get_2d(SamplePurpose::Lens)[1]),
        ];
        for (name, draw) in draws {
            let numbers: Vec<f32> = (0..1 << m).map(|index| draw(&sobol_stream(40, 9, index, &[]))).collect();
            assert!(is_stratified(&numbers, m), "{name}, 2^{m} samples");
        }
    }
}

#[test]
fn nine_and_twenty_five_samples_are_a_prefix_whose_power_of_two_runs_are_nets() {
    // 3 x 3 and 5 x 5 samples take the sequence's first 9 and 25 points: the first 8 (16) of
    // them a net, the next run of 8 a net of its own, the last one point.
    let lens = |index| sobol_stream(7, 2, index, &[]).get_2d(SamplePurpose::Lens);
    let nine: Vec<[f32; 2]> = (0..9).map(lens).collect();
    assert!(is_a_zero_m_two_net(&nine[..8], 3));
    let twenty_five: Vec<[f32; 2]> = (0..25).map(lens).collect();
    assert!(is_a_zero_m_two_net(&twenty_five[..16], 4));
    assert!(is_a_zero_m_two_net(&twenty_five[16..24], 3));
    // So each eighth of the lens's u holds 3 of the 25 (two from the net of 16, one from the
    // run of 8) or 4 (the last point's eighth).
    let mut per_eighth = [0u32; 8];
    for [u, _] in &twenty_five {
        per_eighth[(u * 8.0) as usize] += 1;
    }
    assert_eq!(per_eighth.iter().filter(|&&count| count == 3).count(), 7, "{per_eighth:?}");
    assert_eq!(per_eighth.iter().filter(|&&count| count == 4).count(), 1, "{per_eighth:?}");
}

#[test]
fn pixels_purposes_and_paths_get_different_points() {
    let lens_points = |x, y| -> Vec<[f32; 2]> {
        (0..16).map(|index| sobol_stream(x, y, index, &[]).get_2d(SamplePurpose::Lens)).collect()
    };
    let mut seen = HashSet::new();
    for (x, y) in [(0, 0), (1, 0), (0, 1), (200, 100), (100, 200)] {
        let points = lens_points(x, y);
        assert!(seen.insert(points.iter().flatten().map(|u| u.to_bits()).collect::<Vec<_>>()), "({x}, {y})");
    }
    // At one pixel and sample, every purpose and path draws its own first number.
    let root = sobol_stream(3, 4, 5, &[]);
    let mut numbers = HashSet::new();
    for stream in [root, root.child(RayKind::Reflected), root.child(RayKind::Refracted)] {
        for light in 0..8 {
            for feeler in 0..4 {
                assert!(numbers.insert(stream.get_1d(SamplePurpose::Light { light, feeler }).to_bits()));
            }
        }
        for sample in 0..8 {
            assert!(numbers.insert(stream.get_1d(SamplePurpose::Lobe { sample }).to_bits()));
        }
    }
    for purpose in [SamplePurpose::Lens, SamplePurpose::Time, SamplePurpose::Wavelength] {
        assert!(numbers.insert(root.get_1d(purpose).to_bits()), "{purpose:?}");
    }
}

#[test]
fn purposes_of_one_pixel_are_uncorrelated() {
    // Over 64 pixels of 16 samples the lens's u against the time, and a light's u against a
    // lobe's, have a sample correlation within 4 standard errors (1 / sqrt(n)) of 0: each
    // purpose's sequence is shuffled by a seed of its own (Burley's padding), so the nets do
    // not line up.
    let pairs: [(&str, Draw<(f32, f32)>); 2] = [
        ("lens and time", |s| (s.get_2d(SamplePurpose::Lens)[0], s.get_1d(SamplePurpose::Time))),
        ("light and lobe", |s| {
            let hit = s.child(RayKind::Reflected);
            (hit.get_1d(SamplePurpose::Light { light: 0, feeler: 0 }), hit.get_1d(SamplePurpose::Lobe { sample: 0 }))
        }),
    ];
    for (name, pair) in pairs {
        let values: Vec<(f64, f64)> = (0..64 * 16)
            .map(|k| {
                let (a, b) = pair(&sobol_stream(k / 16 % 8, k / 128, k % 16, &[]));
                (f64::from(a) - 0.5, f64::from(b) - 0.5)
            })
            .collect();
        let n = values.len() as f64;
        let covariance: f64 = values.iter().map(|(a, b)| a * b).sum::<f64>() / n;
        let correlation = covariance / (1.0 / 12.0);
        assert!(correlation.abs() < 4.0 / n.sqrt(), "{name}: {correlation}");
    }
}

#[test]
fn a_smooth_integrand_s_mean_has_under_a_third_of_the_independent_error() {
    // sin(pi u) sin(pi v) over the unit square has mean (2 / pi)^2. Over 256 pixels, the
    // root-mean-square error of each pixel's mean of 16 lens points: the independent
    // sampler's is near the standard deviation over 4 (sqrt(1/4 - (2/pi)^4) / 4 = 0.077);
    // Sobol's, whose error falls faster than 1 / sqrt(n), is below a third of it (0.021
    // measured, with these fixed pixels).
    let exact = (2.0 / PI).powi(2);
    let rms_error = |sampler: Sampler| {
        let squared: f64 = (0..256u32)
            .map(|pixel| {
                let mean = (0..16)
                    .map(|index| {
                        let stream = SampleStream::new(pixel % 16, pixel / 16, index).with_sampler(sampler);
                        let [u, v] = stream.get_2d(SamplePurpose::Lens);
                        (PI * f64::from(u)).sin() * (PI * f64::from(v)).sin()
                    })
                    .sum::<f64>()
                    / 16.0;
                (mean - exact).powi(2)
            })
            .sum();
        (squared / 256.0).sqrt()
    };
    let (independent, sobol) = (rms_error(Sampler::Independent), rms_error(Sampler::Sobol));
    assert!((independent - 0.077).abs() < 0.015, "independent {independent}");
    assert!(sobol < independent / 3.0, "sobol {sobol} against independent {independent}");
}

#[test]
fn the_pixel_position_and_the_independent_numbers_are_those_of_before() {
    let plain = SampleStream::new(3, 7, 2);
    let sobol = plain.with_sampler(Sampler::Sobol);
    assert_eq!(plain.sampler(), Sampler::Independent);
    assert_eq!(sobol.sampler(), Sampler::Sobol);
    // The pixel jitter is the independent hash in both (hand-computed in stream.rs's tests).
    assert_eq!(sobol.get_2d(SamplePurpose::PixelPosition), [8_543_886.0 / 16_777_216.0, 6_814_259.0 / 16_777_216.0]);
    assert_eq!(
        sobol.child(RayKind::Reflected).get_2d(SamplePurpose::PixelPosition),
        plain.get_2d(SamplePurpose::PixelPosition)
    );
    // The flag moves no independent bits, and taking it off gives the stream of before.
    assert_eq!(sobol.with_sampler(Sampler::Independent), plain);
    let purpose = SamplePurpose::Light { light: 1, feeler: 2 };
    assert_eq!(sobol.child(RayKind::Refracted).bits(purpose, 1), plain.child(RayKind::Refracted).bits(purpose, 1));
    // While Sobol's points are other numbers.
    assert_ne!(sobol.get_2d(SamplePurpose::Lens), plain.get_2d(SamplePurpose::Lens));
}

/// A glossy ball and a matte ball on a floor under a rectangle light, through a thin lens.
fn lens_light_and_gloss() -> Scene {
    let camera = Camera::look_at(Vec3A::new(0.0, 2.0, -6.0), Vec3A::new(0.0, 0.8, 0.0), Vec3A::Y, 40.0)
        .unwrap()
        .with_thin_lens(ThinLens { radius: 0.15, focus_distance: 6.0, aperture: Aperture::Disk })
        .unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::new(0.3, 0.5, 0.8), ..Environment::default() });
    let floor = builder.add_material(Material { color: Texture::Solid(Color::gray(0.7)), ..Material::default() });
    let glossy = builder.add_material(Material {
        color: Texture::Solid(Color::gray(0.2)),
        reflective: Color::gray(0.8),
        reflect_roughness: 0.3,
        glossy_samples: 4,
        ..Material::default()
    });
    let matte =
        builder.add_material(Material { color: Texture::Solid(Color::new(0.9, 0.3, 0.2)), ..Material::default() });
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    let ball = |x: f32, z: f32| Shape::Sphere(Sphere::new(Vec3A::new(x, 0.8, z), 0.8));
    builder.add_object("glossy", ball(-0.9, 0.0), Transform::IDENTITY, glossy, true).unwrap();
    builder.add_object("matte", ball(1.0, 1.5), Transform::IDENTITY, matte, true).unwrap();
    builder.add_light(Light::Rect(RectLight {
        position: Vec3A::new(-1.0, 4.0, -1.0),
        u: Vec3A::new(1.5, 0.0, 0.0),
        v: Vec3A::new(0.0, 0.0, 1.5),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::gray(0.05),
        sampling: AreaSampling { samples_per_axis: 2, jitter: true, adaptive: None },
    }));
    builder.build()
}

#[test]
fn a_sobol_render_is_the_same_bits_on_any_threads_tiles_and_parts() {
    let scene = lens_light_and_gloss();
    let base = RenderSettings {
        width: 40,
        height: 30,
        samples_per_axis: 2,
        sampler: Sampler::Sobol,
        ..RenderSettings::default()
    };
    let reference =
        render(&scene, &RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() }, &Unobserved).unwrap();
    for (threads, tile_size) in [(2, 16), (1, 7), (2, 7)] {
        let other =
            render(&scene, &RenderSettings { threads: Some(threads), tile_size, ..base.clone() }, &Unobserved).unwrap();
        assert_eq!(film_bits(&reference.film), film_bits(&other.film), "{threads} threads, tiles of {tile_size}");
    }
    // A rectangle off the tile grid, and the pixel's samples in two runs of two.
    let region = Tile { x0: 3, y0: 5, x1: 27, y1: 21 };
    let whole =
        render_part(&scene, &base, &RenderPart { region, first_sample: 0, sample_count: 4 }, &Unobserved).unwrap();
    let runs = [0, 2].map(|first_sample| {
        render_part(&scene, &base, &RenderPart { region, first_sample, sample_count: 2 }, &Unobserved).unwrap()
    });
    for y in region.y0..region.y1 {
        for x in region.x0..region.x1 {
            let want = reference.film.pixel(x, y).to_array().map(f32::to_bits);
            let (px, py) = (x - region.x0, y - region.y0);
            assert_eq!(whole.film.pixel(px, py).to_array().map(f32::to_bits), want, "pixel ({x}, {y})");
            let halves = combine_means(runs[0].film.pixel(px, py), 2, runs[1].film.pixel(px, py), 2);
            assert_eq!(halves.to_array().map(f32::to_bits), want, "pixel ({x}, {y}) from two runs");
        }
    }
    // The sampler is the render's: the independent one gives another image of the scene.
    let independent =
        render(&scene, &RenderSettings { sampler: Sampler::Independent, ..base.clone() }, &Unobserved).unwrap();
    assert_ne!(film_bits(&independent.film), film_bits(&reference.film));
    // One sample a pixel draws the independent numbers whatever the setting.
    let one = RenderSettings { samples_per_axis: 1, ..base.clone() };
    let one_independent = RenderSettings { sampler: Sampler::Independent, ..one.clone() };
    assert_eq!(
        film_bits(&render(&scene, &one, &Unobserved).unwrap().film),
        film_bits(&render(&scene, &one_independent, &Unobserved).unwrap().film)
    );
}
