/// A rectangle of pixels `x0..x1` by `y0..y1`, rendered as one unit of work.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tile {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}

impl Tile {
    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    pub fn pixel_count(&self) -> usize {
        self.width() as usize * self.height() as usize
    }
}

/// The film cut into `size` x `size` tiles (smaller at the right and bottom edges), row by
/// row from the top-left.
pub fn tiles(width: u32, height: u32, size: u32) -> Vec<Tile> {
    let size = size.max(1);
    let mut result = Vec::new();
    for y0 in (0..height).step_by(size as usize) {
        for x0 in (0..width).step_by(size as usize) {
            result.push(Tile { x0, y0, x1: (x0 + size).min(width), y1: (y0 + size).min(height) });
        }
    }
    result
}

/// Copies a tile's pixels (row by row within the tile) into `image`, `width` pixels to a row.
pub fn copy_into<P: Copy>(image: &mut [P], width: u32, tile: &Tile, pixels: &[P]) {
    let (image_width, tile_width) = (width as usize, tile.width() as usize);
    for (row, y) in (tile.y0..tile.y1).enumerate() {
        let start = y as usize * image_width + tile.x0 as usize;
        image[start..start + tile_width].copy_from_slice(&pixels[row * tile_width..(row + 1) * tile_width]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_every_pixel_exactly_once() {
        let all = tiles(37, 20, 16);
        assert_eq!(all.len(), 3 * 2);
        assert_eq!(all.iter().map(Tile::pixel_count).sum::<usize>(), 37 * 20);
        assert_eq!(all[2], Tile { x0: 32, y0: 0, x1: 37, y1: 16 });
    }
}
