//! The thin-lens camera against its closed forms: aperture 0 is the pinhole bit for bit; an
//! edge in the plane of focus stays sharp; an edge off it blurs to the circle of confusion of
//! the thin-lens formula, `c = 2 r |d - f| / d` on the plane of focus; the aperture samplers
//! are uniform by area; every lens ray passes through its pinhole ray's point on the plane of
//! focus (a property); and a lens render is the same bits on any thread count, tile size or
//! part of the image, explained or layered.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::scenes;
use glint_core::camera::{Aperture, Camera, CameraError, ThinLens, concentric_disk, polygon_point};
use glint_core::explain::explain_pixel;
use glint_core::film::Film;
use glint_core::film::Tile;
use glint_core::geometry::{AxisBox, Shape};
use glint_core::integrator::{SamplePurpose, SampleStream};
use glint_core::material::{Material, ReadyMaterial};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderPart, RenderSettings, Unobserved, render, render_layers, render_part};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;
use proptest::prelude::*;
use std::f64::consts::PI;

/// The strip the edge tests render: 160 x 32 pixels, a vertical field of view whose half
/// height at distance 1 is 0.02, so half the width is 0.1 and a pixel is 1/800 wide at
/// distance 1 (f/800 on the plane of focus at distance f).
const WIDTH: u32 = 160;
const HEIGHT: u32 = 32;
const HALF_HEIGHT: f64 = 0.02;
const PIXELS_PER_UNIT_AT_DISTANCE_1: f64 = 800.0;

fn strip_camera() -> Camera {
    let fov = (2.0 * HALF_HEIGHT.atan()).to_degrees() as f32;
    Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, fov).unwrap()
}

fn lens(radius: f32, focus_distance: f32) -> ThinLens {
    ThinLens { radius, focus_distance, aperture: Aperture::Disk }
}

/// A self-lit white wall filling `x > edge_x` at depth `depth`, on black: no lights, no
/// ambient, so a pixel's value is the share of its rays that meet the wall.
fn edge_scene(camera: Camera, edge_x: f32, depth: f32) -> Scene {
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let glow = builder.add_material(Material {
        color: Texture::Solid(Color::BLACK),
        ambient: Color::BLACK,
        diffuse: 0.0,
        specular: Color::BLACK,
        emissive: Color::WHITE,
        ..Material::default()
    });
    let wall = AxisBox::new(Vec3A::new(edge_x, -50.0, depth), Vec3A::new(edge_x + 100.0, 50.0, depth + 1e-4));
    builder.add_object("wall", Shape::Box(wall), Transform::IDENTITY, glow, false).unwrap();
    builder.build()
}

fn strip_settings(samples_per_axis: u32) -> RenderSettings {
    RenderSettings { width: WIDTH, height: HEIGHT, samples_per_axis, ..RenderSettings::default() }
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

/// The share of the unit disk left of the line `x = t`: the segment's area over pi.
fn disk_share_left_of(t: f64) -> f64 {
    let t = t.clamp(-1.0, 1.0);
    (t * (1.0 - t * t).sqrt() + t.asin() + PI / 2.0) / PI
}

/// The profile a disk blur of radius `blur_radius` pixels gives an edge at film column
/// `edge_column`: each pixel's mean of the disk's share on the bright side, over the
/// pixel's width (a box: the strata's jitter is uniform over the pixel), by the midpoint
/// rule on 64 points.
fn blurred_edge_profile(edge_column: f64, blur_radius: f64) -> Vec<f64> {
    (0..WIDTH)
        .map(|column| {
            (0..64)
                .map(|k| {
                    let s = f64::from(column) + (f64::from(k) + 0.5) / 64.0 - edge_column;
                    if blur_radius == 0.0 { f64::from(u8::from(s > 0.0)) } else { disk_share_left_of(s / blur_radius) }
                })
                .sum::<f64>()
                / 64.0
        })
        .collect()
}

fn squared_error(measured: &[f64], model: &[f64]) -> f64 {
    measured.iter().zip(model).map(|(m, e)| (m - e) * (m - e)).sum()
}

/// The blur diameter in pixels that fits `measured` best: least squares over radii in
/// steps of 0.01 pixel up to 20 pixels.
fn fitted_blur_diameter(measured: &[f64], edge_column: f64) -> f64 {
    let best = (0..=2000)
        .map(|step| f64::from(step) * 0.01)
        .map(|radius| (squared_error(measured, &blurred_edge_profile(edge_column, radius)), radius))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap();
    2.0 * best.1
}

/// The circle of confusion of an edge at `depth` through `lens`, in pixels of the strip:
/// `2 r |d - f| / d` on the plane of focus, where a pixel is `f / 800` wide.
fn circle_of_confusion_pixels(lens: &ThinLens, depth: f32) -> f64 {
    let on_focus_plane =
        2.0 * f64::from(lens.radius) * f64::from((depth - lens.focus_distance).abs()) / f64::from(depth);
    assert!((on_focus_plane - f64::from(lens.blur_diameter_at(depth))).abs() < 1e-6);
    on_focus_plane * PIXELS_PER_UNIT_AT_DISTANCE_1 / f64::from(lens.focus_distance)
}

fn bits(film: &Film) -> Vec<[u32; 3]> {
    film.pixels().iter().map(|color| color.to_array().map(f32::to_bits)).collect()
}

#[test]
fn aperture_zero_is_the_pinhole_bit_for_bit() {
    let pinhole = strip_camera();
    let zero = pinhole.with_thin_lens(lens(0.0, 3.0)).unwrap();
    assert_eq!(zero, pinhole);
    assert_eq!(zero.lens(), None);
    // The rays themselves, and a render with jittered samples, reflections and shadows.
    let (rays, zero_rays) = (pinhole.film_rays(WIDTH, HEIGHT), zero.film_rays(WIDTH, HEIGHT));
    assert!(!zero_rays.has_lens());
    for (x, y) in [(0.5, 0.5), (13.25, 7.75), (159.9, 31.1)] {
        assert_eq!(rays.ray(x, y), zero_rays.lens_ray(x, y, [0.3, 0.9]));
    }
    let settings = RenderSettings { width: 64, height: 48, samples_per_axis: 2, ..RenderSettings::default() };
    let one = render(&still_life(pinhole_looking_at_still_life()), &settings, &Unobserved).unwrap();
    let other = render(
        &still_life(pinhole_looking_at_still_life().with_thin_lens(lens(0.0, 4.0)).unwrap()),
        &settings,
        &Unobserved,
    )
    .unwrap();
    assert_eq!(bits(&one.film), bits(&other.film));
}

#[test]
fn an_edge_in_the_plane_of_focus_stays_sharp() {
    // A lens of radius 0.15 focused at 4, the edge at depth 4 half a pixel right of the
    // centre column's left side, so the pinhole image has the edge across column 80's middle.
    let focus = 4.0;
    let edge_x = 0.5 * focus / PIXELS_PER_UNIT_AT_DISTANCE_1 as f32;
    let camera = strip_camera().with_thin_lens(lens(0.15, focus)).unwrap();
    let film = render(&edge_scene(camera, edge_x, focus), &strip_settings(16), &Unobserved).unwrap().film;
    let profile = column_profile(&film);
    // Every column but the edge's is all dark or all bright: the spread is under a pixel.
    for (column, value) in profile.iter().enumerate() {
        match column {
            0..80 => assert_eq!(*value, 0.0, "column {column}"),
            80 => assert!((value - 0.5).abs() < 0.03, "column 80: {value}"),
            _ => assert_eq!(*value, 1.0, "column {column}"),
        }
    }
    // A blur of any diameter under a pixel leaves column 80 alone grey, so the fit can only
    // say "under a pixel": it does.
    assert!(fitted_blur_diameter(&profile, 80.5) < 1.0);
}

#[test]
fn an_edge_off_the_plane_of_focus_blurs_to_the_circle_of_confusion() {
    // Focused at 4 with radius 0.03: an edge at depth 2 blurs to 2 * 0.03 * 2 / 2 = 0.06 on
    // the plane of focus, where a pixel is 4 / 800 = 0.005 wide: 12 pixels; at depth 8 to
    // 2 * 0.03 * 4 / 8 = 0.03, 6 pixels.
    let lens = lens(0.03, 4.0);
    for (depth, expected) in [(2.0f32, 12.0), (8.0, 6.0)] {
        let pixels = circle_of_confusion_pixels(&lens, depth);
        assert!((pixels - expected).abs() < 1e-5, "{pixels}");
        let camera = strip_camera().with_thin_lens(lens).unwrap();
        // The edge on the view axis: its image is centred on the film's middle, column 80's
        // left side, at every depth.
        let film = render(&edge_scene(camera, 0.0, depth), &strip_settings(16), &Unobserved).unwrap().film;
        let profile = column_profile(&film);
        let measured = fitted_blur_diameter(&profile, 80.0);
        // Within 0.15 pixel (2.5 % of the smaller disk): rendered with 8, 12, 16 and 20
        // samples a side, the fitted diameters were 12.00-12.04 and 5.98-6.08 pixels.
        assert!((measured - expected).abs() <= 0.15, "depth {depth}: measured {measured}, expected {expected}");
        // And the whole profile is the disk's: no column more than 0.03 from the model.
        let model = blurred_edge_profile(80.0, expected / 2.0);
        for (column, (got, want)) in profile.iter().zip(&model).enumerate() {
            assert!((got - want).abs() < 0.03, "depth {depth}, column {column}: {got} against {want}");
        }
    }
}

proptest! {
    /// For any camera, lens, film point and lens sample: the ray starts on the lens (in the
    /// plane through the camera square to the view, within the aperture's radius) and
    /// reaches the point where the pinhole ray through the same film point meets the plane
    /// of focus, to within float rounding of the distances involved.
    #[test]
    fn lens_rays_pass_through_the_pinhole_ray_s_point_on_the_plane_of_focus(
        position in prop::array::uniform3(-5.0f32..5.0),
        toward in prop::array::uniform3(-1.0f32..1.0),
        fov in 10.0f32..120.0,
        radius in 0.01f32..1.0,
        focus in 0.5f32..50.0,
        blades in prop::option::of(3u32..12),
        rotation in -3.0f32..3.0,
        film in (0.0f32..90.0, 0.0f32..60.0),
        sample in prop::array::uniform2(0.0f32..1.0),
    ) {
        let position = Vec3A::from_array(position);
        let toward = Vec3A::from_array(toward);
        prop_assume!(toward.length() > 0.1 && toward.normalize().dot(Vec3A::Y).abs() < 0.95);
        let camera = Camera::look_at(position, position + toward, Vec3A::Y, fov).unwrap();
        let aperture = blades.map_or(Aperture::Disk, |blades| Aperture::Polygon { blades, rotation_radians: rotation });
        let lensed = camera.with_thin_lens(ThinLens { radius, focus_distance: focus, aperture }).unwrap();
        let (pinhole_rays, lens_rays) = (camera.film_rays(90, 60), lensed.film_rays(90, 60));
        let pinhole = pinhole_rays.ray(film.0, film.1);
        let at_focus = pinhole.origin + pinhole.direction * (focus / pinhole.direction.dot(camera.forward()));
        let ray = lens_rays.lens_ray(film.0, film.1, sample);
        let scale = 1.0 + position.length() + (at_focus - position).length();
        let offset = ray.origin - camera.position();
        prop_assert!(offset.dot(camera.forward()).abs() <= 1e-6 * scale, "{offset:?} is off the lens plane");
        prop_assert!(offset.length() <= radius * (1.0 + 1e-5), "{offset:?} is outside the radius {radius}");
        let t = (focus - camera.view_distance(ray.origin)) / ray.direction.dot(camera.forward());
        let reached = ray.origin + ray.direction * t;
        prop_assert!((reached - at_focus).length() <= 4e-6 * scale, "{reached:?} against {at_focus:?}");
    }
}

#[test]
fn bad_lenses_are_refused() {
    let camera = strip_camera();
    assert_eq!(camera.with_thin_lens(lens(-0.1, 2.0)), Err(CameraError::ApertureRadius(-0.1)));
    assert_eq!(camera.with_thin_lens(lens(0.1, 0.0)), Err(CameraError::FocusDistance(0.0)));
    let two_blades = ThinLens { aperture: Aperture::Polygon { blades: 2, rotation_radians: 0.0 }, ..lens(0.1, 2.0) };
    assert_eq!(camera.with_thin_lens(two_blades), Err(CameraError::ApertureBlades(2)));
}

/// `count` lens samples as the renderer draws them: the Lens numbers of sample 0 of pixels
/// in rows of 256.
fn lens_samples(count: u32) -> impl Iterator<Item = [f32; 2]> {
    (0..count).map(|i| SampleStream::new(i % 256, i / 256, 0).get_2d(SamplePurpose::Lens))
}

/// The 99.99th percentile of chi-square with `dof` degrees of freedom (Wilson and Hilferty's
/// cube-root approximation, z = 3.719): the tolerance of the tests below, which a uniform
/// sampler exceeds with probability 1e-4 (their seeds are fixed, so they pass or fail for good).
fn chi_square_limit(dof: f64) -> f64 {
    let k = 2.0 / (9.0 * dof);
    dof * (1.0 - k + 3.719 * k.sqrt()).powi(3)
}

fn chi_square(counts: &[u32], expected: f64) -> f64 {
    counts.iter().map(|&count| (f64::from(count) - expected).powi(2) / expected).sum()
}

#[test]
fn the_concentric_map_is_uniform_by_area() {
    // 8 rings of equal area (r^2 in steps of 1/8) by 16 sectors: 128 cells of equal area.
    let (rings, sectors, n) = (8usize, 16usize, 64_000u32);
    let mut counts = vec![0u32; rings * sectors];
    for sample in lens_samples(n) {
        let [x, y] = concentric_disk(sample).map(f64::from);
        let r2 = x * x + y * y;
        assert!(r2 <= 1.0 + 1e-6);
        let ring = ((r2 * rings as f64) as usize).min(rings - 1);
        let sector = (((y.atan2(x) + PI) / (2.0 * PI) * sectors as f64) as usize).min(sectors - 1);
        counts[ring * sectors + sector] += 1;
    }
    let statistic = chi_square(&counts, f64::from(n) / (rings * sectors) as f64);
    assert!(statistic < chi_square_limit((rings * sectors - 1) as f64), "chi-square {statistic}");
}

#[test]
fn the_polygon_sampler_is_uniform_by_area() {
    for (blades, rotation) in [(6u32, 0.0f64), (5, 0.4), (3, -1.0)] {
        let n = 60_000u32;
        let step = 2.0 * PI / f64::from(blades);
        let vertex = |k: u32| {
            let angle = rotation + f64::from(k) * step;
            [angle.cos(), angle.sin()]
        };
        let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
        // Cells of equal area: each of the n triangles from the centre cut into 4 by
        // equal stretches of its outer edge, and into 5 rings by similar polygons of area
        // 1/5, 2/5... of the whole (scale^2 in steps of 1/5).
        let (stretches, rings) = (4usize, 5usize);
        let mut counts = vec![0u32; blades as usize * stretches * rings];
        let apothem = (PI / f64::from(blades)).cos();
        let (mut inside_incircle, mut sum_r2, mut sum_r4) = (0u32, 0.0f64, 0.0f64);
        for sample in lens_samples(n) {
            let p = polygon_point(sample, blades, rotation as f32).map(f64::from);
            let turned = (p[1].atan2(p[0]) - rotation).rem_euclid(2.0 * PI);
            let wedge = ((turned / step) as u32).min(blades - 1);
            let (a, b) = (vertex(wedge), vertex(wedge + 1));
            let edge = [b[0] - a[0], b[1] - a[1]];
            // Where the ray from the centre through p meets the outer edge, and how far out.
            let t = (cross(a, p) / cross(p, edge)).clamp(0.0, 1.0);
            let on_edge = [a[0] + t * edge[0], a[1] + t * edge[1]];
            let scale2 = (p[0] * p[0] + p[1] * p[1]) / (on_edge[0] * on_edge[0] + on_edge[1] * on_edge[1]);
            assert!(scale2 <= 1.0 + 1e-5, "{p:?} is outside the polygon");
            let stretch = ((t * stretches as f64) as usize).min(stretches - 1);
            let ring = ((scale2 * rings as f64) as usize).min(rings - 1);
            counts[(wedge as usize * stretches + stretch) * rings + ring] += 1;
            let r2 = p[0] * p[0] + p[1] * p[1];
            inside_incircle += u32::from(r2 < apothem * apothem);
            sum_r2 += r2;
            sum_r4 += r2 * r2;
        }
        let cells = counts.len();
        let statistic = chi_square(&counts, f64::from(n) / cells as f64);
        assert!(statistic < chi_square_limit((cells - 1) as f64), "{blades} blades: chi-square {statistic}");
        // Two closed forms the cells do not build in, each within 4 standard errors: the
        // share inside the inscribed circle, pi cos^2(pi / n) over the area (n / 2) sin(2 pi / n),
        // and the mean squared distance from the centre, (1 + 2 cos^2(pi / n)) / 6 (each
        // triangle's second moment).
        let area = f64::from(Aperture::Polygon { blades, rotation_radians: 0.0 }.area());
        assert!((area - 0.5 * f64::from(blades) * (2.0 * PI / f64::from(blades)).sin()).abs() < 1e-6);
        let share = PI * apothem * apothem / area;
        let measured_share = f64::from(inside_incircle) / f64::from(n);
        let share_error = (share * (1.0 - share) / f64::from(n)).sqrt();
        assert!((measured_share - share).abs() < 4.0 * share_error, "{blades}: {measured_share} against {share}");
        let mean_r2 = sum_r2 / f64::from(n);
        let expected_r2 = (1.0 + 2.0 * apothem * apothem) / 6.0;
        let r2_error = ((sum_r4 / f64::from(n) - mean_r2 * mean_r2) / f64::from(n)).sqrt();
        assert!((mean_r2 - expected_r2).abs() < 4.0 * r2_error, "{blades}: {mean_r2} against {expected_r2}");
    }
}

fn pinhole_looking_at_still_life() -> Camera {
    scenes::still_life_camera()
}

/// The still life (tests/common): a mirror ball, a glass ball and a matte ball on a grey
/// floor under a point light.
fn still_life(camera: Camera) -> Scene {
    scenes::still_life(
        camera,
        scenes::still_life_floor(),
        ReadyMaterial::Mirror.material(),
        ReadyMaterial::Glass.material(),
        scenes::still_life_light(),
    )
}

#[test]
fn a_lens_render_is_the_same_on_any_thread_count_and_tile_size_and_when_explained() {
    let camera = pinhole_looking_at_still_life()
        .with_thin_lens(ThinLens {
            radius: 0.2,
            focus_distance: 5.0,
            aperture: Aperture::Polygon { blades: 6, rotation_radians: 0.3 },
        })
        .unwrap();
    let scene = still_life(camera);
    let base = RenderSettings { width: 48, height: 36, samples_per_axis: 3, ..RenderSettings::default() };
    let reference =
        render(&scene, &RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() }, &Unobserved).unwrap();
    for (threads, tile_size) in [(2, 16), (1, 7), (2, 7)] {
        let other =
            render(&scene, &RenderSettings { threads: Some(threads), tile_size, ..base.clone() }, &Unobserved).unwrap();
        assert_eq!(bits(&reference.film), bits(&other.film), "{threads} threads, tiles of {tile_size}");
    }
    // A part of the image off the tile grid (as a Dask task renders one) has the render's
    // pixels there.
    let region = Tile { x0: 5, y0: 3, x1: 29, y1: 22 };
    let part =
        render_part(&scene, &base, &RenderPart { region, first_sample: 0, sample_count: 9 }, &Unobserved).unwrap();
    for y in region.y0..region.y1 {
        for x in region.x0..region.x1 {
            let (got, want) = (part.film.pixel(x - region.x0, y - region.y0), reference.film.pixel(x, y));
            assert_eq!(got.to_array().map(f32::to_bits), want.to_array().map(f32::to_bits), "pixel ({x}, {y})");
        }
    }
    // The lens blurs: the render is not the pinhole's.
    let pinhole = render(&still_life(pinhole_looking_at_still_life()), &base, &Unobserved).unwrap();
    assert_ne!(bits(&reference.film), bits(&pinhole.film));
    // Explain and the layers trace the same lens rays as the render.
    let layered = render_layers(&scene, &base, &Unobserved).unwrap();
    for (x, y) in [(10, 10), (24, 20), (40, 30)] {
        let rendered = reference.film.pixel(x, y).to_array().map(f32::to_bits);
        let explained = explain_pixel(&scene, &base, x, y).unwrap().pixel_color;
        assert_eq!(explained.to_array().map(f32::to_bits), rendered);
        assert_eq!(layered.layers.pixel(x, y).beauty.to_array().map(f32::to_bits), rendered);
    }
}
