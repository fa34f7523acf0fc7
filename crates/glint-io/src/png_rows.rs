//! A PNG written row by row: the rows are filtered and compressed as they come, so an image
//! can be encoded behind a render that finishes it from the top down, and only what is left
//! when the render ends is encoded after it.
//!
//! The bytes are those the `png` crate writes for the whole image at once with the Sub filter
//! and its fastest compression (fdeflate), which `glint` has always written (the test
//! `rows_give_the_bytes_of_the_whole_image_encoder`): a signature, the IHDR chunk, the zlib
//! stream in IDAT chunks, IEND (PNG specification, ISO/IEC 15948, sections 5 and 11).

use crate::png_file::Rgb8Image;
use std::io::Cursor;

/// The eight bytes every PNG starts with (PNG specification, section 5.2).
const SIGNATURE: [u8; 8] = [137, 80, 78, 71, 13, 10, 26, 10];
/// The longest chunk the `png` crate writes: a chunk's length is a 31-bit number.
const MAX_CHUNK_LENGTH: usize = (u32::MAX >> 1) as usize;
/// The Sub filter's type byte (PNG specification, section 9.2).
const SUB: u8 = 1;
/// The None filter's type byte, for rows stored uncompressed.
const NONE: u8 = 0;
/// Bytes of one RGB pixel, the distance the Sub filter looks back.
const PIXEL_BYTES: usize = 3;

/// An 8-bit RGB PNG being written: the rows given so far, filtered and compressed.
pub struct PngRows {
    width: u32,
    height: u32,
    rows_written: u32,
    compressor: fdeflate::Compressor<Vec<u8>>,
    /// One row's filter type and filtered bytes, reused row after row.
    filtered: Vec<u8>,
}

impl std::fmt::Debug for PngRows {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter
            .debug_struct("PngRows")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("rows_written", &self.rows_written)
            .finish_non_exhaustive()
    }
}

impl PngRows {
    /// An empty image of `width` x `height` pixels.
    pub fn new(width: u32, height: u32) -> Result<Self, String> {
        let compressor = fdeflate::Compressor::new(Vec::new()).map_err(|error| error.to_string())?;
        let filtered = vec![0; 1 + row_bytes(width)];
        Ok(Self { width, height, rows_written: 0, compressor, filtered })
    }

    /// How many rows have been given.
    pub fn rows_written(&self) -> u32 {
        self.rows_written
    }

    /// Filters and compresses the next whole rows, `width` pixels each; an error when they are
    /// not whole rows or run past the image's height.
    pub fn push_rows(&mut self, pixels: &[[u8; 3]]) -> Result<(), String> {
        let width = self.width as usize;
        let rows = pixels.len().checked_div(width).unwrap_or(0);
        if rows * width != pixels.len() || self.rows_written as usize + rows > self.height as usize {
            return Err(format!(
                "{} pixels are not whole rows of {width} within the {} left of the image",
                pixels.len(),
                self.height - self.rows_written
            ));
        }
        for row in pixels.chunks_exact(width.max(1)) {
            sub_filter(row.as_flattened(), &mut self.filtered);
            self.compressor.write_data(&self.filtered).map_err(|error| error.to_string())?;
        }
        self.rows_written += rows as u32;
        Ok(())
    }

    /// The PNG file's bytes once every row is in; `image` holds the same rows, for the one
    /// case the `png` crate stores them uncompressed instead: where compressing them made
    /// them larger.
    pub fn finish(self, image: &Rgb8Image) -> Result<Vec<u8>, String> {
        if self.rows_written != self.height {
            return Err(format!("the PNG has {} of its {} rows", self.rows_written, self.height));
        }
        let mut zlib = self.compressor.finish().map_err(|error| error.to_string())?;
        let raw_length = (1 + row_bytes(self.width)) * self.height as usize;
        if zlib.len() > fdeflate::StoredOnlyCompressor::<()>::compressed_size(raw_length) {
            zlib = stored(image)?;
        }
        let mut file = Vec::with_capacity(zlib.len() + 64);
        file.extend_from_slice(&SIGNATURE);
        let mut header = Vec::with_capacity(13);
        header.extend_from_slice(&self.width.to_be_bytes());
        header.extend_from_slice(&self.height.to_be_bytes());
        // Bit depth 8, colour type 2 (RGB), deflate, adaptive filtering, no interlace.
        header.extend_from_slice(&[8, 2, 0, 0, 0]);
        write_chunk(&mut file, b"IHDR", &header);
        for part in zlib.chunks(MAX_CHUNK_LENGTH) {
            write_chunk(&mut file, b"IDAT", part);
        }
        write_chunk(&mut file, b"IEND", &[]);
        Ok(file)
    }
}

/// Bytes of one row of pixels, without its filter type.
fn row_bytes(width: u32) -> usize {
    width as usize * PIXEL_BYTES
}

/// The row's filter type byte and its bytes under the Sub filter: each byte less the byte
/// of the same channel one pixel to the left, modulo 256, the first pixel as it is (PNG
/// specification, section 9.2).
fn sub_filter(row: &[u8], filtered: &mut [u8]) {
    filtered[0] = SUB;
    let out = &mut filtered[1..];
    let first = row.len().min(PIXEL_BYTES);
    out[..first].copy_from_slice(&row[..first]);
    for index in first..row.len() {
        out[index] = row[index].wrapping_sub(row[index - PIXEL_BYTES]);
    }
}

/// The image's rows unfiltered in stored deflate blocks, as the `png` crate falls back to.
fn stored(image: &Rgb8Image) -> Result<Vec<u8>, String> {
    let mut compressor =
        fdeflate::StoredOnlyCompressor::new(Cursor::new(Vec::new())).map_err(|error| error.to_string())?;
    for row in image.pixels.chunks_exact((image.width as usize).max(1)) {
        compressor.write_data(&[NONE]).map_err(|error| error.to_string())?;
        compressor.write_data(row.as_flattened()).map_err(|error| error.to_string())?;
    }
    Ok(compressor.finish().map_err(|error| error.to_string())?.into_inner())
}

/// A chunk: its length, its type, its data and the CRC-32 of type and data (section 5.3).
fn write_chunk(file: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    file.extend_from_slice(&(data.len() as u32).to_be_bytes());
    file.extend_from_slice(kind);
    file.extend_from_slice(data);
    let mut crc = crc32fast::Hasher::new();
    crc.update(kind);
    crc.update(data);
    file.extend_from_slice(&crc.finalize().to_be_bytes());
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // Tests may fail loudly.
mod tests {
    use super::*;
    use image::ImageEncoder;
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};

    /// What the `image` crate's encoder writes with the Sub filter and fast compression.
    fn whole_image_encoder(image: &Rgb8Image) -> Vec<u8> {
        let mut out = Vec::new();
        PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Sub)
            .write_image(image.pixels.as_flattened(), image.width, image.height, image::ExtendedColorType::Rgb8)
            .unwrap();
        out
    }

    fn image(width: u32, height: u32, pixel: impl Fn(u32, u32) -> [u8; 3]) -> Rgb8Image {
        let pixels = (0..height).flat_map(|y| (0..width).map(move |x| (x, y))).map(|(x, y)| pixel(x, y)).collect();
        Rgb8Image { width, height, pixels }
    }

    fn in_rows(image: &Rgb8Image, rows_at_a_time: usize) -> Vec<u8> {
        let mut png = PngRows::new(image.width, image.height).unwrap();
        for rows in image.pixels.chunks((image.width as usize * rows_at_a_time).max(1)) {
            png.push_rows(rows).unwrap();
        }
        png.finish(image).unwrap()
    }

    #[test]
    fn rows_give_the_bytes_of_the_whole_image_encoder() {
        let mut state = 0x9e37_79b9_u32;
        let mut noise = move || {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            state
        };
        let noisy: Vec<[u8; 3]> = (0..37 * 23).map(|_| noise().to_le_bytes()[..3].try_into().unwrap()).collect();
        let images = [
            // Smooth gradients and flat runs: compressed.
            image(64, 48, |x, y| [(x * 4) as u8, (y * 5) as u8, ((x + y) / 3) as u8]),
            image(33, 17, |_, _| [0, 0, 0]),
            image(1, 1, |_, _| [200, 100, 50]),
            image(5, 9, |x, y| if (x + y) % 2 == 0 { [255, 255, 255] } else { [0, 0, 0] }),
            // Noise: compressing makes it larger, so both store it.
            Rgb8Image { width: 37, height: 23, pixels: noisy },
        ];
        for image in &images {
            let expected = whole_image_encoder(image);
            for rows_at_a_time in [1, 2, 7, image.height as usize] {
                assert_eq!(in_rows(image, rows_at_a_time), expected, "{}x{}", image.width, image.height);
            }
        }
        // The noise takes the stored path and the gradient the compressed one: both are tested.
        let raw = |image: &Rgb8Image| (1 + 3 * image.width as usize) * image.height as usize;
        assert!(whole_image_encoder(&images[4]).len() > raw(&images[4]));
        assert!(whole_image_encoder(&images[0]).len() < raw(&images[0]) / 2);
    }

    #[test]
    fn rows_that_do_not_fit_are_refused() {
        let image = image(4, 2, |x, _| [x as u8, 0, 0]);
        let mut png = PngRows::new(4, 2).unwrap();
        assert!(png.push_rows(&image.pixels[..3]).is_err());
        png.push_rows(&image.pixels[..4]).unwrap();
        assert_eq!(png.rows_written(), 1);
        assert!(png.push_rows(&image.pixels).is_err());
        let unfinished = PngRows::new(4, 2).unwrap();
        assert!(unfinished.finish(&image).is_err());
    }
}
