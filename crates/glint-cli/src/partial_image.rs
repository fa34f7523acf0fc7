//! What a stopped render writes: the finished tiles, and in 8-bit images a hatching over the
//! unfinished ones, so nobody mistakes them for a black part of the scene.

use glint_core::film::{Film, Tile};
use glint_core::math::Color;

/// The stripes' colour: a dark grey, linear 0.05 (sRGB code 63).
const HATCH: Color = Color::gray(0.05);
/// A stripe every this many pixels along a diagonal...
const HATCH_PERIOD: u32 = 8;
/// ...this many pixels wide.
const HATCH_WIDTH: u32 = 2;

/// Draws diagonal stripes over every tile of `tiles` that is not `finished`, leaving the
/// rest black.
pub fn hatch_unfinished(film: &mut Film, tiles: &[Tile], finished: &[bool]) {
    hatch_unfinished_with(tiles, finished, |x, y, color| film.set_pixel(x, y, color));
}

/// [`hatch_unfinished`] for any image: `set(x, y, colour)` for each pixel of the unfinished
/// tiles.
pub fn hatch_unfinished_with(tiles: &[Tile], finished: &[bool], mut set: impl FnMut(u32, u32, Color)) {
    for (tile, _) in tiles.iter().zip(finished).filter(|(_, finished)| !**finished) {
        for y in tile.y0..tile.y1 {
            for x in tile.x0..tile.x1 {
                set(x, y, if (x + y) % HATCH_PERIOD < HATCH_WIDTH { HATCH } else { Color::BLACK });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_core::film::tiles;

    #[test]
    fn only_unfinished_tiles_are_hatched() {
        let mut film = Film::new(16, 8);
        let all = tiles(16, 8, 8);
        for tile in &all {
            film.write_tile(tile, &vec![Color::WHITE; tile.pixel_count()]);
        }
        hatch_unfinished(&mut film, &all, &[true, false]);
        assert_eq!(film.pixel(3, 3), Color::WHITE);
        assert_eq!(film.pixel(8, 0), HATCH);
        assert_eq!(film.pixel(10, 0), Color::BLACK);
    }
}
