//! Formats others defined, for glint: images out (PNG, OpenEXR, PPM), meshes in (OBJ with
//! MTL, PLY), images in for comparison, and image metrics.
//!
//! Every writer encodes into memory first and then [`atomic::write_atomically`] puts the
//! bytes in place, so a failed or interrupted write never leaves a half-written image under
//! the requested name.

pub mod atomic;
mod bitmap_font;
mod exr_file;
pub mod heat_map;
pub mod layers_file;
pub mod mesh;
pub mod metrics;
mod png_file;
mod png_rows;
mod ppm_file;
pub mod srgb;
pub mod system_memory;

pub use heat_map::{HeatScale, heat_map_with_legend};
pub use layers_file::{encode_layers_exr, write_layer_pngs, write_layers_exr};
pub use png_file::{Rgb8Image, read_png};
pub use png_rows::PngRows;

use glint_core::film::Film;
use std::path::{Path, PathBuf};

/// The image formats glint writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// 8-bit sRGB, for viewing.
    Png,
    /// 32-bit float linear RGB, for compositing and measuring.
    Exr,
    /// Binary 8-bit sRGB PPM (P6), for the classic course tools.
    Ppm,
}

impl ImageFormat {
    pub const ALL: [ImageFormat; 3] = [ImageFormat::Png, ImageFormat::Exr, ImageFormat::Ppm];

    pub fn extension(self) -> &'static str {
        match self {
            ImageFormat::Png => "png",
            ImageFormat::Exr => "exr",
            ImageFormat::Ppm => "ppm",
        }
    }

    /// The format named by a path's extension, ignoring case.
    pub fn from_path(path: &Path) -> Option<ImageFormat> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        ImageFormat::ALL.into_iter().find(|format| format.extension() == extension)
    }
}

/// How the 8-bit formats (PNG, PPM) store the film's linear colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DisplayEncoding {
    /// sRGB codes (IEC 61966-2-1), binary PPM (P6): what viewers expect.
    #[default]
    Srgb,
    /// The Ray Tracer Challenge's: the linear value times 255, rounded and clamped, with no
    /// transfer curve, and PPM as ASCII P3 with lines of at most 70 characters, as the
    /// book's `canvas_to_ppm` writes it. A student's own tracer writes the same codes.
    RayTracerChallenge,
}

/// Why an image could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error("cannot tell the image format of `{}`: use a .png, .exr or .ppm name", path.display())]
    UnknownFormat { path: PathBuf },
    #[error("cannot encode {format:?}: {reason}")]
    Encode { format: ImageFormat, reason: String },
    #[error("cannot write `{}`: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
}

/// The encoded bytes of `film` in `format`, 8-bit formats in sRGB.
pub fn encode(film: &Film, format: ImageFormat) -> Result<Vec<u8>, WriteError> {
    encode_as(film, format, DisplayEncoding::Srgb)
}

/// The encoded bytes of `film` in `format`, 8-bit formats as `encoding` says (OpenEXR is
/// always linear float).
pub fn encode_as(film: &Film, format: ImageFormat, encoding: DisplayEncoding) -> Result<Vec<u8>, WriteError> {
    let encoded = match (format, encoding) {
        (ImageFormat::Png, DisplayEncoding::Srgb) => png_file::encode(film),
        (ImageFormat::Png, DisplayEncoding::RayTracerChallenge) => png_file::encode_with(film, ppm_file::book_code),
        (ImageFormat::Exr, _) => exr_file::encode(film),
        (ImageFormat::Ppm, DisplayEncoding::Srgb) => Ok(ppm_file::encode(film)),
        (ImageFormat::Ppm, DisplayEncoding::RayTracerChallenge) => Ok(ppm_file::encode_book_ascii(film)),
    };
    encoded.map_err(|reason| WriteError::Encode { format, reason })
}

/// Writes `film` to `path` in the format its extension names, 8-bit formats in sRGB.
pub fn write_image(path: &Path, film: &Film) -> Result<ImageFormat, WriteError> {
    write_image_as(path, film, DisplayEncoding::Srgb)
}

/// Writes `film` to `path` in the format its extension names, 8-bit formats as `encoding`
/// says.
pub fn write_image_as(path: &Path, film: &Film, encoding: DisplayEncoding) -> Result<ImageFormat, WriteError> {
    let format = format_of(path)?;
    let bytes = encode_as(film, format, encoding)?;
    write_bytes(path, &bytes)?;
    Ok(format)
}

/// [`write_image_as`] for a film not needed after it. A PNG in sRGB, once its 8-bit codes are
/// made (on the current rayon pool), is compressed and written on one thread while another
/// gives the film's memory back: a large film's release takes about as long as the PNG, and
/// on the same thread it would follow it (docs/performance.md).
pub fn write_image_releasing(path: &Path, film: Film, encoding: DisplayEncoding) -> Result<ImageFormat, WriteError> {
    let format = format_of(path)?;
    if (format, encoding) != (ImageFormat::Png, DisplayEncoding::Srgb) {
        return write_image_as(path, &film, encoding);
    }
    let codes = Rgb8Image::from_film(&film);
    let ((), written) = rayon::join(
        move || drop(film),
        || {
            let bytes = png_file::encode_rgb8(&codes).map_err(|reason| WriteError::Encode { format, reason })?;
            write_bytes(path, &bytes)
        },
    );
    written?;
    Ok(format)
}

/// Writes 8-bit codes made already (an sRGB PNG assembled tile by tile, for one) to `path`
/// as a PNG, the codes as they are.
pub fn write_png_codes(path: &Path, image: &Rgb8Image) -> Result<(), WriteError> {
    write_png_bytes(path, png_file::encode_rgb8(image))
}

/// Writes a PNG encoded already ([`PngRows::finish`]), or reports why encoding it failed.
pub fn write_png_bytes(path: &Path, encoded: Result<Vec<u8>, String>) -> Result<(), WriteError> {
    let bytes = encoded.map_err(|reason| WriteError::Encode { format: ImageFormat::Png, reason })?;
    write_bytes(path, &bytes)
}

fn format_of(path: &Path) -> Result<ImageFormat, WriteError> {
    ImageFormat::from_path(path).ok_or_else(|| WriteError::UnknownFormat { path: path.to_path_buf() })
}

fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    atomic::write_atomically(path, bytes).map_err(|source| WriteError::Io { path: path.to_path_buf(), source })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // Tests may fail loudly.
mod tests {
    use super::*;
    use glint_core::math::Color;

    #[test]
    fn a_film_written_and_released_is_the_file_written_from_a_borrowed_one() {
        let (width, height) = (23, 7);
        let mut film = Film::new(width, height);
        for y in 0..height {
            for x in 0..width {
                film.set_pixel(x, y, Color::new(x as f32 / 20.0, y as f32 / 6.0, 0.5 - x as f32 / 40.0));
            }
        }
        let folder = std::env::temp_dir().join(format!("glint-releasing-{}", std::process::id()));
        std::fs::create_dir_all(&folder).unwrap();
        for name in ["a.png", "a.ppm", "a.exr"] {
            for encoding in [DisplayEncoding::Srgb, DisplayEncoding::RayTracerChallenge] {
                let (borrowed, released) = (folder.join(format!("b-{name}")), folder.join(name));
                assert_eq!(
                    write_image_as(&borrowed, &film, encoding).unwrap(),
                    ImageFormat::from_path(&borrowed).unwrap()
                );
                write_image_releasing(&released, film.clone(), encoding).unwrap();
                let bytes = std::fs::read(&released).unwrap();
                assert!(!bytes.is_empty());
                assert_eq!(bytes, std::fs::read(&borrowed).unwrap(), "{name} {encoding:?}");
            }
        }
        // An sRGB PNG from codes made tile by tile is the file made from the film.
        let (codes, srgb) = (folder.join("codes.png"), folder.join("srgb.png"));
        write_png_codes(&codes, &Rgb8Image::from_film(&film)).unwrap();
        write_image(&srgb, &film).unwrap();
        assert_eq!(std::fs::read(&codes).unwrap(), std::fs::read(&srgb).unwrap());
        let unknown = write_image_releasing(&folder.join("a.bmp"), film, DisplayEncoding::Srgb);
        assert!(matches!(unknown, Err(WriteError::UnknownFormat { .. })));
        std::fs::remove_dir_all(&folder).unwrap();
    }
}
