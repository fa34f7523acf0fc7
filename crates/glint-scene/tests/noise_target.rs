//! The noise target (issue 31's variance-based mode) on examples/depth-of-field.toml: as
//! good as the full grid against a converged reference for fewer camera rays; a flat pixel
//! stops at the first measurement, a blurred edge goes on; the same bits for any threads,
//! tiles or region parts; a lone pixel (explained, or in layers) as the render makes it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::film::Tile;
use glint_core::integrator::RayCounters;
use glint_core::render::{
    MIN_SAMPLES, PixelRenderer, PixelSampling, RenderOutput, RenderPart, RenderSettings, Unobserved, render,
    render_part,
};
use glint_io::Rgb8Image;
use glint_io::metrics::compare;
use glint_scene::{LoadedScene, load_file};

const WIDTH: u32 = 128;
const HEIGHT: u32 = 72;
const TARGET: PixelSampling = PixelSampling::NoiseTarget { target: 0.01 };

fn depth_of_field() -> LoadedScene {
    let examples = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    load_file(&examples.join("depth-of-field.toml")).unwrap()
}

fn settings(loaded: &LoadedScene, samples_per_axis: u32, sampling: PixelSampling) -> RenderSettings {
    RenderSettings { width: WIDTH, height: HEIGHT, samples_per_axis, sampling, ..loaded.built.settings.clone() }
}

fn rendered(loaded: &LoadedScene, settings: &RenderSettings) -> RenderOutput {
    render(&loaded.built.scene, settings, &Unobserved).unwrap()
}

fn psnr(image: &RenderOutput, reference: &RenderOutput) -> f64 {
    compare(&Rgb8Image::from_film(&image.film), &Rgb8Image::from_film(&reference.film), 2).unwrap().psnr
}

#[test]
fn a_noise_target_beats_the_full_grid_of_as_many_camera_rays() {
    let loaded = depth_of_field();
    let reference = rendered(&loaded, &settings(&loaded, 16, PixelSampling::Stratified));
    let targeted = rendered(&loaded, &settings(&loaded, 8, TARGET));
    let pixels = f64::from(WIDTH * HEIGHT);
    let rays_per_pixel = targeted.stats.rays.camera as f64 / pixels;
    // The whole grid with no more camera rays a pixel than the target took.
    let side = rays_per_pixel.sqrt().floor() as u32;
    let grid = rendered(&loaded, &settings(&loaded, side, PixelSampling::Stratified));
    let (grid_psnr, targeted_psnr) = (psnr(&grid, &reference), psnr(&targeted, &reference));
    eprintln!(
        "{side}x{side}: {grid_psnr:.2} dB at {} camera rays a pixel; target 0.01: {targeted_psnr:.2} dB at {rays_per_pixel:.2}, {} pixels settled early",
        side * side,
        targeted.stats.rays.settled_pixels
    );
    // Measured 38.97 dB at 37.5 rays against 6 x 6's 37.40 dB at 36.
    assert!(targeted_psnr > grid_psnr + 0.5, "{targeted_psnr:.2} dB against the grid's {grid_psnr:.2} dB");
    assert!(rays_per_pixel < 0.75 * 64.0, "{rays_per_pixel:.2} camera rays a pixel");
    assert!(rays_per_pixel >= f64::from(MIN_SAMPLES));
    // A looser target takes fewer rays and is worse: the target is what decides.
    let loose = rendered(&loaded, &settings(&loaded, 8, PixelSampling::NoiseTarget { target: 0.1 }));
    assert!(loose.stats.rays.camera < targeted.stats.rays.camera);
    assert!(psnr(&loose, &reference) < targeted_psnr);
    // The settled pixels are counted: every pixel took its grid or stopped early.
    assert!(targeted.stats.rays.settled_pixels > 0 && targeted.stats.rays.settled_pixels < u64::from(WIDTH * HEIGHT));
}

#[test]
fn a_flat_pixel_stops_at_the_first_measurement_and_an_edge_goes_on() {
    let loaded = depth_of_field();
    let settings = settings(&loaded, 8, TARGET);
    let renderer = PixelRenderer::new(&loaded.built.scene, &settings);
    let image = rendered(&loaded, &settings);
    let camera_rays = |x: u32, y: u32| {
        let mut counters = RayCounters::default();
        let color = renderer.pixel(x, y, &mut counters);
        // A lone pixel is the rendered one.
        assert_eq!(color, image.film.pixel(x, y), "({x}, {y})");
        counters.camera
    };
    let counts: Vec<u64> = (0..WIDTH).map(|x| camera_rays(x, HEIGHT / 2)).collect();
    let (fewest, most) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
    // Some pixel of a row through the balls settles at the first measurement, and some
    // blurred edge needs more: every count is the minimum plus whole checks, at most 64.
    assert_eq!(*fewest, u64::from(MIN_SAMPLES), "{counts:?}");
    assert!(*most > u64::from(MIN_SAMPLES), "{counts:?}");
    assert!(counts.iter().all(|&count| count == 64 || (count - u64::from(MIN_SAMPLES)) % 4 == 0), "{counts:?}");
    // The sky in the top corner is one colour: it stops at the minimum.
    assert_eq!(camera_rays(0, 0), u64::from(MIN_SAMPLES));
}

#[test]
fn a_noise_target_gives_the_same_bits_for_any_threads_tiles_and_region_parts() {
    let loaded = depth_of_field();
    let base = settings(&loaded, 6, TARGET);
    let one = rendered(&loaded, &RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() });
    let two = rendered(&loaded, &RenderSettings { threads: Some(2), tile_size: 5, ..base.clone() });
    assert_eq!(one.film.pixels(), two.film.pixels());
    assert_eq!(one.stats.rays.camera, two.stats.rays.camera);
    assert_eq!(one.stats.rays.settled_pixels, two.stats.rays.settled_pixels);
    let region = Tile { x0: 17, y0: 9, x1: 101, y1: 50 };
    let part = RenderPart { region, ..RenderPart::whole(&base) };
    let rendered_part = render_part(&loaded.built.scene, &base, &part, &Unobserved).unwrap();
    for y in region.y0..region.y1 {
        for x in region.x0..region.x1 {
            assert_eq!(rendered_part.film.pixel(x - region.x0, y - region.y0), one.film.pixel(x, y), "({x}, {y})");
        }
    }
    // A run of the samples alone is refused: the pixel decides how many it takes.
    let run = RenderPart { sample_count: 4, ..part };
    let error = render_part(&loaded.built.scene, &base, &run, &Unobserved).unwrap_err().to_string();
    assert!(error.contains("a noise target renders all of a pixel's samples at once"), "{error}");
}

#[test]
fn a_target_outside_zero_to_a_half_is_refused() {
    let loaded = depth_of_field();
    for target in [0.0, -0.01, 0.6, f32::NAN] {
        let settings = settings(&loaded, 4, PixelSampling::NoiseTarget { target });
        let error = render(&loaded.built.scene, &settings, &Unobserved).unwrap_err().to_string();
        assert!(error.contains("noise target must be a number above 0"), "{error}");
    }
}
