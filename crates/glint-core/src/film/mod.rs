//! The image being made: linear RGB per pixel, the tiles it is rendered in, and the layers
//! a render can split it into.

mod layers;
mod tile;

pub use layers::{LayerPixel, LayeredFilm};
pub use tile::{Tile, tiles};

use crate::math::Color;
use rayon::prelude::*;

/// Linear RGB pixels, row by row from the top-left corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: u32,
    height: u32,
    pixels: Vec<Color>,
}

impl Film {
    /// A black film.
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, pixels: vec![Color::BLACK; width as usize * height as usize] }
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn pixels(&self) -> &[Color] {
        &self.pixels
    }

    #[inline]
    pub fn pixel(&self, x: u32, y: u32) -> Color {
        self.pixels[self.index(x, y)]
    }

    #[inline]
    pub fn set_pixel(&mut self, x: u32, y: u32, color: Color) {
        let index = self.index(x, y);
        self.pixels[index] = color;
    }

    #[inline]
    fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Copies a tile's pixels (row by row within the tile) into place.
    pub fn write_tile(&mut self, tile: &Tile, pixels: &[Color]) {
        let first_row = tile.y0 as usize * self.width as usize;
        place_tile(&mut self.pixels[first_row..], self.width as usize, tile, pixels);
    }

    /// A film of `width` x `height` made of rendered tiles (`None`: a tile left out, black),
    /// on the current rayon pool: the film is cleared in parallel and filled a band of tile
    /// rows at a time. `tiles` are as [`tiles`] makes them: row by row, every row but the last
    /// as high as the first tile. Done by one thread, the clearing (with the first touch of the
    /// film's 33 MB at 1920x1080) and the copy were about 20 ms of whitted's 0.49 s while the
    /// other thread waited.
    pub fn from_tiles(width: u32, height: u32, tiles: &[Tile], pixels: &[Option<Vec<Color>>]) -> Self {
        let count = width as usize * height as usize;
        let mut film = Self { width, height, pixels: Vec::with_capacity(count) };
        film.pixels.par_extend(rayon::iter::repeat_n(Color::BLACK, count));
        film.write_tiles(tiles, pixels);
        film
    }

    fn write_tiles(&mut self, tiles: &[Tile], pixels: &[Option<Vec<Color>>]) {
        let Some(first) = tiles.first() else { return };
        let (width, band_height) = (self.width as usize, first.height() as usize);
        let per_band = tiles.iter().take_while(|tile| tile.y0 == first.y0).count();
        let bands = self.pixels.par_chunks_mut(width * band_height);
        bands.zip(tiles.par_chunks(per_band).zip(pixels.par_chunks(per_band))).for_each(|(band, (tiles, pixels))| {
            for (tile, pixels) in tiles.iter().zip(pixels) {
                let Some(pixels) = pixels else { continue };
                debug_assert_eq!(tile.y0 as usize % band_height, 0, "tiles not in the rows `tiles` makes");
                place_tile(band, width, tile, pixels);
            }
        });
    }
}

/// Copies a tile's pixels (row by row within the tile) into `rows`, the film's pixels from
/// the start of the tile's first row on, `film_width` to a row.
fn place_tile(rows: &mut [Color], film_width: usize, tile: &Tile, pixels: &[Color]) {
    let tile_width = tile.width() as usize;
    for row in 0..tile.height() as usize {
        let start = row * film_width + tile.x0 as usize;
        rows[start..start + tile_width].copy_from_slice(&pixels[row * tile_width..(row + 1) * tile_width]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_written_in_parallel_land_where_one_at_a_time_puts_them() {
        let (width, height) = (37, 20);
        let all = tiles(width, height, 8);
        let pixels: Vec<Option<Vec<Color>>> = all
            .iter()
            .enumerate()
            .map(|(index, tile)| {
                (index % 4 != 2)
                    .then(|| (0..tile.pixel_count()).map(|i| Color::new(index as f32, i as f32, 1.0)).collect())
            })
            .collect();
        let mut one_at_a_time = Film::new(width, height);
        for (tile, pixels) in all.iter().zip(&pixels) {
            if let Some(pixels) = pixels {
                one_at_a_time.write_tile(tile, pixels);
            }
        }
        let banded = Film::from_tiles(width, height, &all, &pixels);
        assert_eq!(banded, one_at_a_time);
        // Tiles left out stay black (the third, and the last, in the short bottom band); the
        // bottom band's tile 13 (x 24..32, y 16..20) ends with its 32nd pixel.
        assert_eq!((all.len(), all[13]), (15, Tile { x0: 24, y0: 16, x1: 32, y1: 20 }));
        assert_eq!(banded.pixel(16, 0), Color::BLACK);
        assert_eq!(banded.pixel(36, 19), Color::BLACK);
        assert_eq!(banded.pixel(31, 19), Color::new(13.0, 31.0, 1.0));
        assert_eq!(banded.pixel(24, 16), Color::new(13.0, 0.0, 1.0));
    }
}
