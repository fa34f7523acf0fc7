//! An sRGB PNG compressed behind the render. The render finishes its tiles from the top down
//! (`glint_core::render`), so the bands of tile rows fill in order; the thread that places
//! the last tile of a band compresses every band that is complete from the first one not yet
//! compressed. What is left when the render ends (the last band or two, or, for a stopped or
//! resumed render, everything from the first band it left incomplete) is compressed after
//! it, from the finished image. So most of the compression overlaps the render, instead of
//! following it on one thread while the other cores idle (docs/performance.md).

use glint_core::film::{Tile, TileBands};
use glint_io::{PngRows, Rgb8Image};
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Mutex, PoisonError, TryLockError};

/// The PNG of an image being rendered, and which of its bands are complete.
#[derive(Debug)]
pub struct StreamedPng {
    /// Tiles placed in each band so far.
    placed: Vec<AtomicU32>,
    /// Tiles in a band: one row of them.
    tiles_per_band: u32,
    compressed: Mutex<Compressed>,
}

/// The rows compressed so far.
#[derive(Debug)]
struct Compressed {
    rows: PngRows,
    /// The first band not yet compressed.
    next_band: usize,
    /// Why compressing failed, for the image's writing to report.
    failure: Option<String>,
}

impl StreamedPng {
    /// For an image of `width` x `height` pixels rendered in tiles of `tile_size`.
    pub fn new(width: u32, height: u32, tile_size: u32) -> Result<Self, String> {
        let tile_size = tile_size.max(1);
        let bands = height.div_ceil(tile_size) as usize;
        Ok(Self {
            placed: (0..bands).map(|_| AtomicU32::new(0)).collect(),
            tiles_per_band: width.div_ceil(tile_size),
            compressed: Mutex::new(Compressed { rows: PngRows::new(width, height)?, next_band: 0, failure: None }),
        })
    }

    /// Counts `tile`, just placed in `bands`, and compresses the complete bands that come
    /// next, unless another thread is compressing (it then goes on to this band if it is
    /// next; if not, a later band's thread or the end of the render takes it).
    pub fn tile_placed(&self, tile: &Tile, bands: &TileBands<'_, [u8; 3]>) {
        let band = bands.band_of_row(tile.y0);
        let Some(placed) = self.placed.get(band) else { return };
        if placed.fetch_add(1, Ordering::AcqRel) + 1 < self.tiles_per_band {
            return;
        }
        let mut compressed = match self.compressed.try_lock() {
            Ok(compressed) => compressed,
            Err(TryLockError::WouldBlock) => return,
            Err(TryLockError::Poisoned(poisoned)) => poisoned.into_inner(),
        };
        while compressed.failure.is_none() && self.is_complete(compressed.next_band) {
            let next_band = compressed.next_band;
            let pushed = bands.read_band(next_band, |pixels| compressed.rows.push_rows(pixels));
            if let Some(Err(failure)) = pushed {
                compressed.failure = Some(failure);
            }
            compressed.next_band += 1;
        }
    }

    fn is_complete(&self, band: usize) -> bool {
        self.placed.get(band).is_some_and(|placed| placed.load(Ordering::Acquire) >= self.tiles_per_band)
    }

    /// The PNG file's bytes: the rows not compressed during the render compressed from
    /// `image`, the finished image (hatched where a stopped render left tiles unrendered).
    pub fn finish(self, image: &Rgb8Image) -> Result<Vec<u8>, String> {
        let Compressed { mut rows, failure, .. } = self.compressed.into_inner().unwrap_or_else(PoisonError::into_inner);
        if let Some(failure) = failure {
            return Err(failure);
        }
        let start = rows.rows_written() as usize * image.width as usize;
        rows.push_rows(image.pixels.get(start..).unwrap_or_default())?;
        rows.finish(image)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // Tests may fail loudly.
mod tests {
    use super::*;
    use glint_core::film::tiles;
    use rayon::prelude::*;

    /// An image of codes that differ from pixel to pixel.
    fn codes(width: u32, height: u32) -> Rgb8Image {
        let pixels = (0..width * height).map(|i| [i as u8, (i / 7) as u8, (i * 13) as u8]).collect();
        Rgb8Image { width, height, pixels }
    }

    /// The pixels of `tile` in `image`, row by row.
    fn tile_pixels(image: &Rgb8Image, tile: &Tile) -> Vec<[u8; 3]> {
        (tile.y0..tile.y1)
            .flat_map(|y| (tile.x0..tile.x1).map(move |x| image.pixels[(y * image.width + x) as usize]))
            .collect()
    }

    /// The file of `finished` when its tiles are placed in `order` (on the current pool) while
    /// the PNG is compressed behind them, and how many bands were compressed before the end.
    fn placed_in_order(order: &[usize], finished: &Rgb8Image, tile_size: u32) -> (Vec<u8>, usize) {
        let (width, height) = (finished.width, finished.height);
        let all = tiles(width, height, tile_size);
        let mut image = Rgb8Image { width, height, pixels: vec![[0; 3]; finished.pixels.len()] };
        let streamed = StreamedPng::new(width, height, tile_size).unwrap();
        {
            let bands = TileBands::new(&mut image.pixels, width, tile_size);
            order.par_iter().with_max_len(1).for_each(|&index| {
                let tile = &all[index];
                bands.place(tile, &tile_pixels(finished, tile));
                streamed.tile_placed(tile, &bands);
            });
        }
        let during = streamed.compressed.lock().unwrap().next_band;
        (streamed.finish(&image).unwrap(), during)
    }

    /// 37 x 20 in tiles of 8: tiles cut by the right and bottom edges, three bands.
    #[test]
    fn the_bands_compressed_behind_the_render_give_the_file_of_the_whole_image() {
        let finished = codes(37, 20);
        let whole = {
            let mut png = PngRows::new(37, 20).unwrap();
            png.push_rows(&finished.pixels).unwrap();
            png.finish(&finished).unwrap()
        };
        let count = tiles(37, 20, 8).len();
        let in_order: Vec<usize> = (0..count).collect();
        let (bytes, during) = placed_in_order(&in_order, &finished, 8);
        assert_eq!(bytes, whole);
        // Placed one at a time in order, every band is compressed as its last tile lands.
        let (one_thread, during_one) = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| placed_in_order(&in_order, &finished, 8));
        assert_eq!((one_thread, during_one), (whole.clone(), 3));
        assert!(during <= 3);
        // Backwards, no band is next until the first is done, which is the last placed.
        let backwards: Vec<usize> = (0..count).rev().collect();
        let (bytes, _) = placed_in_order(&backwards, &finished, 8);
        assert_eq!(bytes, whole);
    }

    #[test]
    fn a_band_left_incomplete_and_those_after_it_are_compressed_at_the_end() {
        let finished = codes(37, 20);
        let width = 37;
        let all = tiles(width, 20, 8);
        let mut image = Rgb8Image { width, height: 20, pixels: vec![[0; 3]; finished.pixels.len()] };
        let streamed = StreamedPng::new(width, 20, 8).unwrap();
        {
            let bands = TileBands::new(&mut image.pixels, width, 8);
            // Every tile but the second: band 0 stays incomplete, so nothing is compressed.
            for tile in all.iter().enumerate().filter(|(index, _)| *index != 1).map(|(_, tile)| tile) {
                bands.place(tile, &tile_pixels(&finished, tile));
                streamed.tile_placed(tile, &bands);
            }
        }
        assert_eq!(streamed.compressed.lock().unwrap().rows.rows_written(), 0);
        // The missing tile arrives afterwards (as a resumed render's tiles do), then the end.
        glint_core::film::copy_into(&mut image.pixels, width, &all[1], &tile_pixels(&finished, &all[1]));
        let mut whole = PngRows::new(width, 20).unwrap();
        whole.push_rows(&finished.pixels).unwrap();
        assert_eq!(streamed.finish(&image).unwrap(), whole.finish(&finished).unwrap());
    }
}
