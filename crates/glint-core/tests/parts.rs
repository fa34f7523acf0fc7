//! Rendering parts of an image (what a distributed render farms out): rectangles of pixels
//! and runs of each pixel's samples assemble to the whole render bit for bit.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::film_bits;
use common::scenes::{glass_and_matte_balls, optics_showcase};

use glint_core::film::{Film, Tile};
use glint_core::render::{
    PartError, RenderPart, RenderSettings, Unobserved, combine_means, render, render_part, sample_halves,
};
use glint_core::scene::Scene;

fn settings() -> RenderSettings {
    RenderSettings { width: 23, height: 17, samples_per_axis: 3, tile_size: 8, ..RenderSettings::default() }
}

fn part(region: Tile, first_sample: u32, sample_count: u32) -> RenderPart {
    RenderPart { region, first_sample, sample_count }
}

#[test]
fn the_whole_part_is_the_render() {
    let (scene, settings) = (glass_and_matte_balls(), settings());
    let full = render(&scene, &settings, &Unobserved).unwrap();
    let whole = render_part(&scene, &settings, &RenderPart::whole(&settings), &Unobserved).unwrap();
    assert_eq!(film_bits(&whole.film), film_bits(&full.film));
    assert_eq!(whole.stats.rays, full.stats.rays);
}

#[test]
fn rectangles_not_on_the_tile_grid_assemble_to_the_render() {
    let (scene, settings) = (glass_and_matte_balls(), settings());
    let full = render(&scene, &settings, &Unobserved).unwrap();
    let mut assembled = Film::new(settings.width, settings.height);
    let cuts = [(0, 0, 5, 17), (5, 0, 23, 9), (5, 9, 23, 17)];
    for (x0, y0, x1, y1) in cuts {
        let region = Tile { x0, y0, x1, y1 };
        let rendered = render_part(&scene, &settings, &part(region, 0, 9), &Unobserved).unwrap();
        assert_eq!((rendered.film.width(), rendered.film.height()), (x1 - x0, y1 - y0));
        for y in y0..y1 {
            for x in x0..x1 {
                assembled.set_pixel(x, y, rendered.film.pixel(x - x0, y - y0));
            }
        }
    }
    assert_eq!(film_bits(&assembled), film_bits(&full.film));
}

/// Renders the run `first..first + count` by rendering the leaves `depth` halvings down and
/// combining them back up, as a distributed render does.
fn by_halves(scene: &Scene, settings: &RenderSettings, region: Tile, first: u32, count: u32, depth: u32) -> Film {
    match sample_halves(first, count).filter(|_| depth > 0) {
        None => render_part(scene, settings, &part(region, first, count), &Unobserved).unwrap().film,
        Some(((first_left, left), (first_right, right))) => {
            let left_film = by_halves(scene, settings, region, first_left, left, depth - 1);
            let right_film = by_halves(scene, settings, region, first_right, right, depth - 1);
            let mut film = Film::new(region.width(), region.height());
            for y in 0..region.height() {
                for x in 0..region.width() {
                    let mean = combine_means(left_film.pixel(x, y), left, right_film.pixel(x, y), right);
                    film.set_pixel(x, y, mean);
                }
            }
            film
        }
    }
}

#[test]
fn runs_of_samples_combined_by_halves_give_the_render_bit_for_bit() {
    let (scene, settings) = (glass_and_matte_balls(), settings());
    let full = render(&scene, &settings, &Unobserved).unwrap();
    let region = Tile { x0: 0, y0: 0, x1: settings.width, y1: settings.height };
    for depth in 1..=4 {
        assert_eq!(
            film_bits(&by_halves(&scene, &settings, region, 0, 9, depth)),
            film_bits(&full.film),
            "depth {depth}"
        );
    }
}

#[test]
fn a_run_of_samples_is_their_mean() {
    let (scene, settings) = (glass_and_matte_balls(), settings());
    let region = Tile { x0: 10, y0: 8, x1: 11, y1: 9 };
    let one = |index| render_part(&scene, &settings, &part(region, index, 1), &Unobserved).unwrap().film.pixel(0, 0);
    let run = render_part(&scene, &settings, &part(region, 2, 3), &Unobserved).unwrap();
    let mean = (one(2) + one(3) + one(4)) / 3.0;
    approx::assert_relative_eq!(run.film.pixel(0, 0).red(), mean.red(), max_relative = 1e-5);
    assert_eq!(run.stats.samples_per_pixel, 3);
    assert_eq!(run.stats.rays.camera, 3);
}

#[test]
fn parts_outside_the_image_or_its_samples_are_errors() {
    let (scene, settings) = (glass_and_matte_balls(), settings());
    let outside = part(Tile { x0: 20, y0: 0, x1: 24, y1: 2 }, 0, 9);
    let error = render_part(&scene, &settings, &outside, &Unobserved).unwrap_err();
    assert!(matches!(error, PartError::Region { .. }), "{error}");
    let empty = part(Tile { x0: 3, y0: 3, x1: 3, y1: 5 }, 0, 9);
    assert!(matches!(render_part(&scene, &settings, &empty, &Unobserved), Err(PartError::Region { .. })));
    let past = part(Tile { x0: 0, y0: 0, x1: 1, y1: 1 }, 7, 3);
    let error = render_part(&scene, &settings, &past, &Unobserved).unwrap_err();
    assert_eq!(error.to_string(), "samples 7 to 9 are not among the pixel's 9 samples (0 to 8)");
    let none = part(Tile { x0: 0, y0: 0, x1: 1, y1: 1 }, 0, 0);
    assert!(matches!(render_part(&scene, &settings, &none, &Unobserved), Err(PartError::Samples { .. })));
}

#[test]
fn a_scene_of_every_optic_renders_the_same_bits_on_any_threads_tiles_and_parts() {
    // Fresnel, absorption, dispersion (its wavelengths jittered: 3 x 3 samples) and a metal.
    let scene = optics_showcase();
    let settings = settings();
    let full = render(&scene, &settings, &Unobserved).unwrap();
    assert!(full.film.pixels().iter().any(|pixel| pixel.red() != pixel.blue()), "the scene has colour");
    for (threads, tile_size) in [(1, 8), (2, 8), (2, 5), (1, 32)] {
        let other = RenderSettings { threads: Some(threads), tile_size, ..settings };
        let again = render(&scene, &other, &Unobserved).unwrap();
        assert_eq!(film_bits(&again.film), film_bits(&full.film), "{threads} threads, tiles of {tile_size}");
    }
    let region = Tile { x0: 0, y0: 0, x1: settings.width, y1: settings.height };
    let halves = by_halves(&scene, &settings, region, 0, 9, 3);
    assert_eq!(film_bits(&halves), film_bits(&full.film));
}
