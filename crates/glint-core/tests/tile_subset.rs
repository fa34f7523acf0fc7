//! Rendering a subset of tiles (what `glint render --resume` does): the tiles rendered get the
//! same bits as in a full render, the skipped ones are reported and left black, and the
//! observer sees every rendered tile's pixels.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::scenes::glass_and_matte_balls;

use glint_core::film::{Tile, tiles};
use glint_core::math::Color;
use glint_core::render::{RenderObserver, RenderSettings, TileOutcome, Unobserved, render, render_tiles};
use std::sync::Mutex;

fn settings() -> RenderSettings {
    RenderSettings { width: 37, height: 29, samples_per_axis: 2, tile_size: 8, ..RenderSettings::default() }
}

fn bits(color: Color) -> [u32; 3] {
    color.to_array().map(f32::to_bits)
}

/// Collects the pixels the observer is handed, by tile index.
#[derive(Default)]
struct Collector {
    tiles: Mutex<Vec<(usize, Tile, Vec<Color>)>>,
}

impl RenderObserver for Collector {
    fn tile_rendered(&self, index: usize, tile: &Tile, pixels: &[Color]) {
        self.tiles.lock().unwrap().push((index, *tile, pixels.to_vec()));
    }
}

#[test]
fn skipped_and_rendered_halves_make_the_full_render_bit_for_bit() {
    let scene = glass_and_matte_balls();
    let settings = settings();
    let full = render(&scene, &settings, &Unobserved).unwrap();
    assert!(full.tile_outcomes.iter().all(|outcome| *outcome == TileOutcome::Rendered));

    let even = render_tiles(&scene, &settings, &Unobserved, &|index| index % 2 == 1).unwrap();
    let odd = render_tiles(&scene, &settings, &Unobserved, &|index| index % 2 == 0).unwrap();
    assert!(!even.stopped && !odd.stopped, "skipped tiles are not a stopped render");
    for (index, tile) in tiles(settings.width, settings.height, settings.tile_size).iter().enumerate() {
        let (part, other) = if index % 2 == 0 { (&even, &odd) } else { (&odd, &even) };
        assert_eq!(part.tile_outcomes[index], TileOutcome::Rendered);
        assert_eq!(other.tile_outcomes[index], TileOutcome::Skipped);
        for y in tile.y0..tile.y1 {
            for x in tile.x0..tile.x1 {
                assert_eq!(bits(part.film.pixel(x, y)), bits(full.film.pixel(x, y)), "pixel ({x}, {y})");
                assert_eq!(other.film.pixel(x, y), Color::BLACK);
            }
        }
    }
    // The statistics cover the rendered tiles only, so the halves sum to the whole.
    assert_eq!(even.stats.rays.camera + odd.stats.rays.camera, full.stats.rays.camera);
}

#[test]
fn the_observer_is_handed_every_rendered_tile_with_its_pixels() {
    let scene = glass_and_matte_balls();
    let settings = settings();
    let full = render(&scene, &settings, &Unobserved).unwrap();
    let collector = Collector::default();
    render_tiles(&scene, &settings, &collector, &|index| index < 3).unwrap();
    let mut handed = collector.tiles.into_inner().unwrap();
    handed.sort_by_key(|(index, _, _)| *index);
    let all = tiles(settings.width, settings.height, settings.tile_size);
    assert_eq!(handed.iter().map(|(index, _, _)| *index).collect::<Vec<_>>(), (3..all.len()).collect::<Vec<_>>());
    for (index, tile, pixels) in handed {
        assert_eq!(tile, all[index]);
        let expected: Vec<[u32; 3]> = (tile.y0..tile.y1)
            .flat_map(|y| (tile.x0..tile.x1).map(move |x| (x, y)))
            .map(|(x, y)| bits(full.film.pixel(x, y)))
            .collect();
        assert_eq!(pixels.into_iter().map(bits).collect::<Vec<_>>(), expected);
    }
}
