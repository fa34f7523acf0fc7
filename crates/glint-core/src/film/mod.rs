//! The image being made: linear RGB per pixel, the tiles it is rendered in, and the layers
//! a render can split it into.

mod bands;
mod layers;
mod tile;

pub use bands::TileBands;
pub use layers::{LayerPixel, LayeredFilm};
pub use tile::{Tile, copy_into, tiles};

use crate::math::Color;

/// Linear RGB pixels, row by row from the top-left corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: u32,
    height: u32,
    pixels: Vec<Color>,
}

impl Film {
    /// A black film, of zeroed memory from the allocator: large, it is pages the system
    /// zeroes as they are first touched, which a render does tile by tile on all its
    /// threads, where clearing it first would be one thread's work before the render
    /// (docs/performance.md).
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, pixels: bytemuck::zeroed_vec(width as usize * height as usize) }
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

    /// The pixels to fill, row by row from the top-left corner ([`TileBands`] shares them
    /// among a render's threads).
    pub fn pixels_mut(&mut self) -> &mut [Color] {
        &mut self.pixels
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
        tile::copy_into(&mut self.pixels, self.width, tile, pixels);
    }
}
