//! How much memory a render will take for its images, known before it starts, so that a huge
//! resolution is refused with a message instead of failing an allocation halfway.

use super::RenderSettings;
use crate::film::LayerPixel;
use crate::math::Color;

/// What a render of `settings` takes for its pixels, and writing them: the film (each tile
/// is copied into it as it is finished, so the tiles in flight are one a thread, a few KB),
/// and the image as written, at most an OpenEXR file's three 32-bit floats a pixel (a PNG's
/// 8-bit codes and compressed bytes take less). With layers, twice the layered film: the
/// film, and its file's 31 channels of 32-bit floats (124 bytes a pixel against the film's
/// 176) with their compressed bytes.
pub fn image_bytes(settings: &RenderSettings, layers: bool) -> u64 {
    let pixels = u64::from(settings.width) * u64::from(settings.height);
    let per_pixel = if layers {
        2 * std::mem::size_of::<LayerPixel>()
    } else {
        std::mem::size_of::<Color>() + WRITTEN_BYTES_PER_PIXEL
    };
    pixels * per_pixel as u64
}

/// An OpenEXR file's red, green and blue, 32-bit floats, uncompressed.
const WRITTEN_BYTES_PER_PIXEL: usize = 3 * 4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_film_and_the_image_written() {
        let settings = RenderSettings { width: 100, height: 50, ..RenderSettings::default() };
        // A 16-byte colour a pixel in the film, 12 bytes a pixel written.
        assert_eq!(std::mem::size_of::<Color>(), 16);
        assert_eq!(image_bytes(&settings, false), 5_000 * (16 + 12));
        assert_eq!(image_bytes(&settings, true), 5_000 * 2 * std::mem::size_of::<LayerPixel>() as u64);
        assert!(image_bytes(&settings, true) > image_bytes(&settings, false));
        // The largest image glint accepts, with layers, is far beyond this machine's memory:
        // the check has something to refuse.
        let largest = RenderSettings { width: 16_384, height: 16_384, ..RenderSettings::default() };
        assert!(image_bytes(&largest, true) > 24 << 30);
    }
}
