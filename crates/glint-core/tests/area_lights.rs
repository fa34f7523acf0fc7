//! Area lights (issue 31 item 1) against closed forms: a disk light half hidden by an edge,
//! the penumbra of a rectangle light by similar triangles, a one-sample rectangle against
//! the point light at its centre, and the same bits for any thread count and tile size.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use glint_core::camera::Camera;
use glint_core::geometry::{AxisBox, Plane, Shape, Sphere};
use glint_core::light::{AreaSampling, DiskLight, Falloff, Light, PointLight, RectLight, SphereLight};
use glint_core::material::{FresnelMode, Material};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderSettings, Unobserved, render};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;

/// A white Lambert surface that shows only what the lights give it.
fn matte_white() -> Material {
    Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::BLACK,
        diffuse: 1.0,
        specular: Color::BLACK,
        ..Material::default()
    }
}

fn dark_environment() -> Environment {
    Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 }
}

fn sampling(samples_per_axis: u32) -> AreaSampling {
    AreaSampling { samples_per_axis, jitter: true, adaptive: None }
}

fn settings(width: u32, height: u32, samples_per_axis: u32) -> RenderSettings {
    let mut settings = RenderSettings { width, height, samples_per_axis, ..RenderSettings::default() };
    settings.tracer.min_weight = 0.0;
    settings
}

/// A floor under `light`, with an opaque plate at height `plate_height` over `x < 0` (when
/// `occluded`), `plate_depth` either side of `z = 0`, seen by `camera`.
fn floor_under(light: Light, camera: Camera, plate_height: f32, plate_depth: f32, occluded: bool) -> Scene {
    let mut builder = SceneBuilder::new(camera);
    builder.environment(dark_environment());
    let white = builder.add_material(matte_white());
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, white, true).unwrap();
    if occluded {
        let plate = AxisBox::new(
            Vec3A::new(-20.0, plate_height - 0.01, -plate_depth),
            Vec3A::new(0.0, plate_height + 0.01, plate_depth),
        );
        builder.add_object("plate", Shape::Box(plate), Transform::IDENTITY, white, true).unwrap();
    }
    builder.add_light(light);
    builder.build()
}

#[test]
fn a_disk_light_half_hidden_by_an_edge_gives_half_within_the_predicted_error() {
    // The floor's point at the origin looks up at a disk of radius 1 at height 10; a plate at
    // height 5 over x < 0 hides the disk's half x < 0 exactly (a line from the origin to
    // (x, 10, z) crosses height 5 at x / 2). The camera sees a speck of floor about the
    // origin (a 0.01 degree field of view), and each of its 8 x 8 pixel samples is an
    // independent estimate from 6 x 6 strata of the disk. Against the same render without the
    // plate (the same samples, so the ratio keeps only the shadow) the fraction seen is 1/2.
    let disk = |samples| {
        Light::Disk(DiskLight {
            position: Vec3A::new(0.0, 10.0, 0.0),
            normal: -Vec3A::Y,
            radius: 1.0,
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::None,
            ambient: Color::BLACK,
            sampling: sampling(samples),
        })
    };
    let camera = Camera::look_at(Vec3A::new(0.0, 3.0, -0.001), Vec3A::ZERO, Vec3A::Y, 0.01).unwrap();
    let (strata_per_axis, pixel_samples_per_axis) = (6u32, 8u32);
    let pixel = |occluded| {
        let scene = floor_under(disk(strata_per_axis), camera, 5.0, 20.0, occluded);
        render(&scene, &settings(1, 1, pixel_samples_per_axis), &Unobserved).unwrap().film.pixel(0, 0)
    };
    let fraction = pixel(true).red() / pixel(false).red();
    // The error the sample count predicts: of the N x N strata only those the edge crosses
    // vary (the others are wholly seen or hidden), at most 2 N of them (a chord crosses each
    // ring of the concentric map twice, in one stratum of the ring each time, though the
    // ring's strata may be cut twice more at the chord's ends); each is a Bernoulli trial of
    // weight 1 / N^2 and variance at most 1/4. One estimate's standard deviation is so at
    // most sqrt(4 N / 4) / N^2, and the mean of the M = 64 pixel samples' estimates
    // sqrt(N) / (N^2 sqrt(M)): 0.0085 for N = 6. The bound is 4 of them.
    let n = strata_per_axis as f32;
    let standard_error = n.sqrt() / (n * n * (pixel_samples_per_axis as f32));
    assert!((fraction - 0.5).abs() <= 4.0 * standard_error, "fraction {fraction}, bound {}", 4.0 * standard_error);
    // And the estimate is no accident of the edge: without the plate every sample sees it.
    assert!(pixel(false).red() > 0.99, "{:?}", pixel(false));
}

#[test]
fn the_penumbra_of_a_rectangle_light_has_the_width_of_similar_triangles() {
    // A light L = 1.5 wide (along x) at height H = 4 over a plate's edge at height h = 1:
    // a floor point at x sees the light's part beyond the line through the edge, so the
    // umbra ends at x = -L h / (2 (H - h)) and the light is whole from x = +L h / (2 (H - h)):
    // the penumbra is W = L h / (H - h) = 0.5 wide, and the fraction seen rises linearly
    // across it. The camera looks along z from low down (its rays to the floor's line z = 0
    // pass under the plate), so a pixel's floor x is linear in its column.
    let (light_width, light_height, edge_height) = (1.5f32, 4.0f32, 1.0f32);
    let penumbra = light_width * edge_height / (light_height - edge_height);
    let rect = Light::Rect(RectLight {
        position: Vec3A::new(0.0, light_height, 0.0),
        u: Vec3A::new(light_width, 0.0, 0.0),
        v: Vec3A::new(0.0, 0.0, light_width),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
        sampling: sampling(16),
    });
    let camera = Camera::look_at(Vec3A::new(0.0, 1.5, -10.0), Vec3A::ZERO, Vec3A::Y, 0.14).unwrap();
    let (width, height) = (241u32, 3u32);
    let row = |occluded| {
        // The plate reaches 0.4 either side of z = 0: past every line from the floor's line
        // to the light, which crosses height h within L h / (2 H) = 0.19 of it.
        let scene = floor_under(rect.clone(), camera, edge_height, 0.4, occluded);
        let film = render(&scene, &settings(width, height, 2), &Unobserved).unwrap().film;
        (0..width).map(|x| film.pixel(x, 1).red()).collect::<Vec<_>>()
    };
    let (shadowed, lit) = (row(true), row(false));
    let fraction: Vec<f32> = shadowed.iter().zip(&lit).map(|(s, l)| s / l).collect();
    // The floor x of each column's centre, from the camera's own rays (row 1 is z = 0).
    let rays = camera.film_rays(width, height);
    let floor_x = |column: f32| {
        let ray = rays.ray(column + 0.5, 1.5);
        let t = -ray.origin.y / ray.direction.y;
        ray.origin.x + t * ray.direction.x
    };
    let pixel_width = (floor_x(1.0) - floor_x(0.0)).abs();
    assert!(penumbra / pixel_width > 40.0, "the penumbra spans {} pixels", penumbra / pixel_width);
    // Where the fraction crosses a level, by linear interpolation between columns, in x.
    let crossing = |level: f32| {
        let columns: Vec<usize> = (0..fraction.len() - 1)
            .filter(|&c| (fraction[c] - level) * (fraction[c + 1] - level) <= 0.0 && fraction[c] != fraction[c + 1])
            .collect();
        assert_eq!(columns.len(), 1, "level {level} crossed at columns {columns:?}");
        let c = columns[0];
        let t = (level - fraction[c]) / (fraction[c + 1] - fraction[c]);
        floor_x(c as f32) + t * (floor_x(c as f32 + 1.0) - floor_x(c as f32))
    };
    let (low, high) = (crossing(0.1), crossing(0.9));
    // Linear from 0 at -W/2 to 1 at +W/2: 0.1 and 0.9 are crossed 0.8 W apart, about x = 0.
    let measured = (high - low).abs() / 0.8;
    assert!((measured - penumbra).abs() < pixel_width, "penumbra {measured}, expected {penumbra} within {pixel_width}");
    assert!(((high + low) / 2.0).abs() < pixel_width, "centred at {}", (high + low) / 2.0);
    // Deep in the umbra nothing arrives, and well clear of the penumbra all of the light does.
    let (umbra, clear) = (crossing_column(&floor_x, width, -penumbra), crossing_column(&floor_x, width, penumbra));
    assert_eq!(fraction[umbra], 0.0);
    assert_eq!(fraction[clear], 1.0);
}

/// The column whose floor x is nearest `x`.
fn crossing_column(floor_x: &impl Fn(f32) -> f32, width: u32, x: f32) -> usize {
    (0..width as usize)
        .min_by(|&a, &b| (floor_x(a as f32) - x).abs().total_cmp(&(floor_x(b as f32) - x).abs()))
        .unwrap()
}

/// A floor, an opaque ball and a glass ball with Fresnel (so feelers take the ordered walk)
/// under `light`.
fn balls_under(light: Light) -> Scene {
    let camera = Camera::look_at(Vec3A::new(0.0, 2.5, -6.0), Vec3A::new(0.0, 0.5, 0.0), Vec3A::Y, 45.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment {
        background: Color::new(0.3, 0.5, 0.8),
        ambient: Color::gray(0.2),
        outside_ior: 1.0,
    });
    let floor = builder.add_material(Material { color: Texture::Solid(Color::gray(0.8)), ..Material::default() });
    let clay = builder.add_material(Material {
        color: Texture::Solid(Color::new(0.8, 0.4, 0.2)),
        specular: Color::gray(0.5),
        ..Material::default()
    });
    let glass = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        diffuse: 0.05,
        transparency: Color::new(0.9, 0.95, 0.9),
        ior: 1.5,
        fresnel: FresnelMode::Exact,
        ..Material::default()
    });
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    let ball = |x: f32| Shape::Sphere(Sphere::new(Vec3A::new(x, 1.0, 0.5), 1.0));
    builder.add_object("clay", ball(-1.2), Transform::IDENTITY, clay, true).unwrap();
    builder.add_object("glass", ball(1.2), Transform::IDENTITY, glass, true).unwrap();
    builder.add_light(light);
    builder.build()
}

fn point_at(position: Vec3A) -> Light {
    Light::Point(PointLight {
        position,
        color: Color::WHITE,
        intensity: 0.9,
        falloff: Falloff::None,
        ambient: Color::gray(0.05),
    })
}

fn rect_at(position: Vec3A, size: f32, sampling: AreaSampling) -> Light {
    Light::Rect(RectLight {
        position,
        u: Vec3A::new(size, 0.0, 0.0),
        v: Vec3A::new(0.0, 0.0, size),
        color: Color::WHITE,
        intensity: 0.9,
        falloff: Falloff::None,
        ambient: Color::gray(0.05),
        sampling,
    })
}

#[test]
fn a_rect_light_of_one_unjittered_sample_is_the_point_light_at_its_centre_bit_for_bit() {
    let centre = Vec3A::new(-1.0, 5.0, -2.0);
    let one = AreaSampling { samples_per_axis: 1, jitter: false, adaptive: None };
    let settings = settings(64, 48, 2);
    let point = render(&balls_under(point_at(centre)), &settings, &Unobserved).unwrap();
    let rect = render(&balls_under(rect_at(centre, 2.0, one)), &settings, &Unobserved).unwrap();
    assert_eq!(common::film_bits(&point.film), common::film_bits(&rect.film));
    // Jittered, one sample lands anywhere on the rectangle: one a millionth wide is within
    // 1e-4 of the point light everywhere (the shadow edges moving by under a pixel's worth).
    let tiny = render(&balls_under(rect_at(centre, 1e-6, sampling(1))), &settings, &Unobserved).unwrap();
    for (a, b) in common::film_bits(&point.film).iter().zip(common::film_bits(&tiny.film)) {
        for (a, b) in a.iter().zip(b) {
            assert!((f32::from_bits(*a) - f32::from_bits(b)).abs() < 1e-4);
        }
    }
}

#[test]
fn area_lights_render_the_same_bits_for_any_thread_count_and_tile_size() {
    for light in [
        rect_at(Vec3A::new(-1.0, 5.0, -2.0), 2.0, sampling(4)),
        rect_at(
            Vec3A::new(-1.0, 5.0, -2.0),
            2.0,
            AreaSampling { samples_per_axis: 5, jitter: true, adaptive: Some(1) },
        ),
        Light::Sphere(SphereLight {
            position: Vec3A::new(2.0, 4.0, -1.0),
            radius: 0.7,
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::InverseSquare,
            ambient: Color::BLACK,
            sampling: sampling(3),
        }),
    ] {
        let scene = balls_under(light);
        let mut films = Vec::new();
        for (threads, tile_size) in [(1, 8), (2, 8), (2, 32), (1, 13)] {
            let mut settings = settings(48, 36, 2);
            settings.threads = Some(threads);
            settings.tile_size = tile_size;
            films.push(common::film_bits(&render(&scene, &settings, &Unobserved).unwrap().film));
        }
        assert!(films.iter().all(|film| *film == films[0]));
    }
}

#[test]
fn an_adaptive_light_fully_in_view_equals_its_full_grid_and_casts_fewer_feelers() {
    // Wholly seen from every point, every corner agrees: each stratum is blended from
    // corners that all saw all of it, so the image is the full grid's, for 4 feelers a hit
    // (adaptive 0) instead of 64.
    let full = sampling(8);
    let adaptive = AreaSampling { adaptive: Some(0), ..full };
    let camera = Camera::look_at(Vec3A::new(0.0, 3.0, -4.0), Vec3A::ZERO, Vec3A::Y, 30.0).unwrap();
    let light = |sampling| rect_at(Vec3A::new(0.0, 5.0, 0.0), 2.0, sampling);
    let mut settings = settings(16, 12, 1);
    settings.count_traversal = true;
    let of_full = render(&floor_under(light(full), camera, 1.0, 1.0, false), &settings, &Unobserved).unwrap();
    let of_adaptive = render(&floor_under(light(adaptive), camera, 1.0, 1.0, false), &settings, &Unobserved).unwrap();
    assert_eq!(common::film_bits(&of_full.film), common::film_bits(&of_adaptive.film));
    let hits = of_full.stats.rays.hits;
    assert_eq!(of_full.stats.rays.shadow, 64 * hits);
    assert_eq!(of_adaptive.stats.rays.shadow, 4 * hits);
    assert_eq!(of_adaptive.stats.rays.shadow_interpolated, 60 * hits);
}
