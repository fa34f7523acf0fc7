use crate::png_rows::PngRows;
use crate::srgb::Srgb8Encoder;
use glint_core::film::Film;
use rayon::prelude::*;
use std::path::Path;

/// An 8-bit RGB image as read from a file, row by row from the top-left.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rgb8Image {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<[u8; 3]>,
}

impl Rgb8Image {
    /// The film as 8-bit sRGB codes, converted on the current rayon pool (the render's
    /// `--threads`, when the caller runs it there): it is most of the time an image takes
    /// to write.
    pub fn from_film(film: &Film) -> Self {
        let encoder = Srgb8Encoder::new();
        let pixels = film.pixels().par_iter().map(|color| encoder.encode_color(*color)).collect();
        Self { width: film.width(), height: film.height(), pixels }
    }

    /// An image of `width` x `height` black pixels (zeroed memory, touched as it is filled).
    pub fn black(width: u32, height: u32) -> Self {
        Self { width, height, pixels: vec![[0; 3]; width as usize * height as usize] }
    }
}

pub(crate) fn encode(film: &Film) -> Result<Vec<u8>, String> {
    encode_rgb8(&Rgb8Image::from_film(film))
}

/// The film as PNG with each channel mapped to its 8-bit code by `code`.
pub(crate) fn encode_with(film: &Film, code: fn(f32) -> u8) -> Result<Vec<u8>, String> {
    let pixels = film.pixels().iter().map(|color| color.to_array().map(code)).collect();
    encode_rgb8(&Rgb8Image { width: film.width(), height: film.height(), pixels })
}

/// An 8-bit RGB image as PNG bytes, the codes as they are (no transfer curve applied).
///
/// Fast deflate with the Sub filter ([`PngRows`]): a fraction of the instructions of the
/// `image` crate's default (balanced deflate, adaptive filters), for a somewhat larger file
/// (docs/performance.md).
pub(crate) fn encode_rgb8(image: &Rgb8Image) -> Result<Vec<u8>, String> {
    let mut png = PngRows::new(image.width, image.height)?;
    png.push_rows(&image.pixels)?;
    png.finish(image)
}

/// Reads a PNG as 8-bit RGB (dropping alpha, expanding grey).
pub fn read_png(path: &Path) -> Result<Rgb8Image, String> {
    let decoded = image::open(path).map_err(|error| format!("cannot read `{}`: {error}", path.display()))?;
    let rgb = decoded.to_rgb8();
    Ok(Rgb8Image { width: rgb.width(), height: rgb.height(), pixels: rgb.pixels().map(|pixel| pixel.0).collect() })
}
