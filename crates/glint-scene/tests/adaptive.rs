//! Adaptive anti-aliasing (issue 31) on whitted.toml: as good as the full 3x3 grid against
//! a converged reference, for fewer camera rays; the same bits for any threads, tiles or
//! parts; a lone pixel decided as its tile decides it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::film::Tile;
use glint_core::integrator::RayCounters;
use glint_core::render::{
    PixelRenderer, PixelSampling, RenderOutput, RenderPart, RenderSettings, Unobserved, render, render_part,
};
use glint_io::Rgb8Image;
use glint_io::metrics::compare;
use glint_scene::{LoadedScene, load_file};

fn whitted() -> LoadedScene {
    load_file(&std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/whitted.toml")).unwrap()
}

fn settings(loaded: &LoadedScene, samples_per_axis: u32, sampling: PixelSampling) -> RenderSettings {
    RenderSettings { width: 240, height: 135, samples_per_axis, sampling, ..loaded.built.settings.clone() }
}

fn rendered(loaded: &LoadedScene, settings: &RenderSettings) -> RenderOutput {
    render(&loaded.built.scene, settings, &Unobserved).unwrap()
}

fn psnr(image: &RenderOutput, reference: &RenderOutput) -> f64 {
    compare(&Rgb8Image::from_film(&image.film), &Rgb8Image::from_film(&reference.film), 2).unwrap().psnr
}

const ADAPTIVE: PixelSampling = PixelSampling::Adaptive { threshold: 0.1 };

#[test]
fn adaptive_sampling_is_within_half_a_decibel_of_the_full_grid_for_fewer_rays() {
    let loaded = whitted();
    let reference = rendered(&loaded, &settings(&loaded, 8, PixelSampling::Stratified));
    let grid = rendered(&loaded, &settings(&loaded, 3, PixelSampling::Stratified));
    let adaptive = rendered(&loaded, &settings(&loaded, 3, ADAPTIVE));
    let (grid_psnr, adaptive_psnr) = (psnr(&grid, &reference), psnr(&adaptive, &reference));
    let pixels = 240.0 * 135.0;
    let rays_per_pixel = adaptive.stats.rays.camera as f64 / pixels;
    eprintln!(
        "3x3: {grid_psnr:.2} dB; adaptive 0.1: {adaptive_psnr:.2} dB at {rays_per_pixel:.2} camera rays a pixel, {} pixels supersampled",
        adaptive.stats.rays.supersampled_pixels
    );
    assert!(adaptive_psnr > grid_psnr - 0.5, "{adaptive_psnr:.2} dB against the grid's {grid_psnr:.2} dB");
    // The probes and the ring of each tile cost rays, and a third of the pixels take the grid.
    assert!(rays_per_pixel < 6.5, "{rays_per_pixel:.2} camera rays a pixel");
    let supersampled = adaptive.stats.rays.supersampled_pixels as f64 / pixels;
    assert!((0.05..0.6).contains(&supersampled), "{:.1} % supersampled", 100.0 * supersampled);
    // The one-sample image is far worse: the comparison can tell them apart.
    let one = rendered(&loaded, &settings(&loaded, 1, PixelSampling::Stratified));
    assert!(psnr(&one, &reference) < grid_psnr - 5.0);
}

#[test]
fn a_supersampled_pixel_is_the_grids_and_every_other_the_mean_of_its_probes() {
    let loaded = whitted();
    let grid = rendered(&loaded, &settings(&loaded, 3, PixelSampling::Stratified));
    let settings = settings(&loaded, 3, ADAPTIVE);
    let adaptive = rendered(&loaded, &settings);
    let renderer = PixelRenderer::new(&loaded.built.scene, &settings);
    let (mut from_grid, mut from_probes) = (0, 0);
    for y in 0..135 {
        for x in 0..240 {
            let pixel = adaptive.film.pixel(x, y);
            if pixel == grid.film.pixel(x, y) {
                from_grid += 1;
            } else {
                let mut counters = RayCounters::default();
                let probes = renderer.probes(x, y, &mut counters, &mut glint_core::integrator::NoRecorder);
                assert_eq!(pixel, probes.mean(), "({x}, {y})");
                from_probes += 1;
            }
        }
    }
    // Pixels whose probes and grid agree to the bit count as the grid's: at least as many as
    // were supersampled.
    assert!(from_grid as u64 >= adaptive.stats.rays.supersampled_pixels, "{from_grid}");
    assert!(from_probes > 1000, "{from_probes}");
    // A lone pixel (explained, or in layers) traces its neighbours' probes and decides alike:
    // a row across the horizon and the ball, and the tiles' corners.
    for (x, y) in (0..240).map(|x| (x, 70)).chain([(0, 0), (15, 15), (16, 16), (239, 134), (31, 32)]) {
        let mut counters = RayCounters::default();
        assert_eq!(renderer.pixel(x, y, &mut counters), adaptive.film.pixel(x, y), "({x}, {y})");
    }
}

#[test]
fn adaptive_sampling_gives_the_same_bits_for_any_threads_tiles_and_parts() {
    let loaded = whitted();
    let base = settings(&loaded, 3, ADAPTIVE);
    let one = rendered(&loaded, &RenderSettings { threads: Some(1), tile_size: 16, ..base.clone() });
    let two = rendered(&loaded, &RenderSettings { threads: Some(2), tile_size: 5, ..base.clone() });
    assert_eq!(one.film.pixels(), two.film.pixels());
    assert_eq!(one.stats.rays.supersampled_pixels, two.stats.rays.supersampled_pixels);
    // A region rendered as a part (a Dask task) holds the whole render's pixels.
    let region = Tile { x0: 37, y0: 51, x1: 131, y1: 99 };
    let part = RenderPart { region, ..RenderPart::whole(&base) };
    let rendered_part = render_part(&loaded.built.scene, &base, &part, &Unobserved).unwrap();
    for y in region.y0..region.y1 {
        for x in region.x0..region.x1 {
            assert_eq!(rendered_part.film.pixel(x - region.x0, y - region.y0), one.film.pixel(x, y), "({x}, {y})");
        }
    }
    // A run of the samples alone is refused: an adaptive pixel is one unit of work.
    let run = RenderPart { sample_count: 4, ..part };
    let error = render_part(&loaded.built.scene, &base, &run, &Unobserved).unwrap_err().to_string();
    assert!(error.contains("adaptive sampling renders all of a pixel's samples at once"), "{error}");
}

#[test]
fn a_threshold_outside_zero_to_three_is_refused() {
    let loaded = whitted();
    for threshold in [-0.1, 3.5, f32::NAN] {
        let settings = settings(&loaded, 3, PixelSampling::Adaptive { threshold });
        let error = render(&loaded.built.scene, &settings, &Unobserved).unwrap_err().to_string();
        assert!(error.contains("adaptive sampling threshold"), "{error}");
    }
}
