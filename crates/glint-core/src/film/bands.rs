//! An image's pixels shared by the threads of a render: cut into bands of rows, each behind
//! its own lock, so that the thread that finishes a tile copies it straight into place.
//!
//! So no tile keeps its pixels until the render ends, and no second image-sized buffer is
//! cleared and filled from them after it, on one thread while the others wait
//! (docs/performance.md).

use super::Tile;
use std::sync::{Mutex, PoisonError};

/// The rows of an image `width` pixels wide, in bands of `band_height` rows (the last may
/// be shorter), each band locked on its own.
#[derive(Debug)]
pub struct TileBands<'image, P> {
    width: usize,
    band_height: usize,
    bands: Vec<Mutex<&'image mut [P]>>,
}

impl<'image, P: Copy> TileBands<'image, P> {
    /// Bands over `pixels`, row by row from the top-left, `width` to a row. With
    /// `band_height` the tile size, a tile of [`super::tiles`] lies in one band, so a
    /// thread placing it waits only for another placing a tile of the same band.
    pub fn new(pixels: &'image mut [P], width: u32, band_height: u32) -> Self {
        let width = (width as usize).max(1);
        let band_height = (band_height as usize).max(1);
        let bands = pixels.chunks_mut(width * band_height).map(Mutex::new).collect();
        Self { width, band_height, bands }
    }

    /// The band of rows that holds row `y` (a tile of [`super::tiles`] with the tile size as
    /// the band height lies in one band: the band of its first row).
    pub fn band_of_row(&self, y: u32) -> usize {
        y as usize / self.band_height
    }

    /// `read` of band `band`'s pixels, row by row, while no tile is placed in it; `None` past
    /// the last band.
    pub fn read_band<R>(&self, band: usize, read: impl FnOnce(&[P]) -> R) -> Option<R> {
        let band = self.bands.get(band)?.lock().unwrap_or_else(PoisonError::into_inner);
        Some(read(&band))
    }

    /// Copies a tile's pixels (row by row within the tile) into place. Rows outside the
    /// image, and columns past its width, are left out.
    pub fn place(&self, tile: &Tile, pixels: &[P]) {
        let tile_width = tile.width() as usize;
        let (x0, x1) = (tile.x0 as usize, (tile.x1 as usize).min(self.width));
        if x0 >= x1 {
            return;
        }
        let mut rows = pixels.chunks_exact(tile_width).zip(tile.y0 as usize..tile.y1 as usize).peekable();
        while let Some(&(_, first_y)) = rows.peek() {
            let band_index = first_y / self.band_height;
            let Some(band) = self.bands.get(band_index) else { return };
            // A panic elsewhere cannot leave a band half written in a way that matters
            // here: each row is copied whole, and the render fails with that panic anyway.
            let mut band = band.lock().unwrap_or_else(PoisonError::into_inner);
            let band_y0 = band_index * self.band_height;
            while let Some((row, y)) = rows.next_if(|&(_, y)| y / self.band_height == band_index) {
                let start = (y - band_y0) * self.width;
                if let Some(target) = band.get_mut(start + x0..start + x1) {
                    target.copy_from_slice(&row[..x1 - x0]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Film, tiles};
    use super::*;
    use crate::math::Color;
    use rayon::prelude::*;

    #[test]
    fn tiles_placed_from_many_threads_land_where_one_at_a_time_puts_them() {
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
        let mut banded = Film::new(width, height);
        let bands = TileBands::new(banded.pixels_mut(), width, 8);
        all.par_iter().zip(&pixels).with_max_len(1).for_each(|(tile, pixels)| {
            if let Some(pixels) = pixels {
                bands.place(tile, pixels);
            }
        });
        drop(bands);
        assert_eq!(banded, one_at_a_time);
        // Tiles left out stay black (the third, and the last, in the short bottom band); the
        // bottom band's tile 13 (x 24..32, y 16..20) ends with its 32nd pixel.
        assert_eq!((all.len(), all[13]), (15, Tile { x0: 24, y0: 16, x1: 32, y1: 20 }));
        assert_eq!(banded.pixel(16, 0), Color::BLACK);
        assert_eq!(banded.pixel(36, 19), Color::BLACK);
        assert_eq!(banded.pixel(31, 19), Color::new(13.0, 31.0, 1.0));
        assert_eq!(banded.pixel(24, 16), Color::new(13.0, 0.0, 1.0));
    }

    #[test]
    fn a_tile_across_bands_is_placed_row_by_row_and_what_lies_outside_is_left_out() {
        let (width, height) = (5, 7);
        let mut film = Film::new(width, height);
        let bands = TileBands::new(film.pixels_mut(), width, 3);
        // Rows 2 to 8 cross three bands (0-2, 3-5, 6) and run past the image's 7 rows;
        // columns 3 to 6 run past its 5 columns.
        let tile = Tile { x0: 3, y0: 2, x1: 7, y1: 9 };
        let pixels: Vec<Color> = (0..tile.pixel_count()).map(|i| Color::gray(i as f32 + 1.0)).collect();
        bands.place(&tile, &pixels);
        drop(bands);
        for y in 0..height {
            for x in 0..width {
                let expected =
                    if x >= 3 && y >= 2 { Color::gray(((y - 2) * 4 + (x - 3)) as f32 + 1.0) } else { Color::BLACK };
                assert_eq!(film.pixel(x, y), expected, "({x}, {y})");
            }
        }
    }
}
