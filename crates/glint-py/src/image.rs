//! `glint.write(path, array)`: linear RGB float pixels to PNG (8-bit sRGB), OpenEXR (32-bit
//! float) or PPM, by the path's extension, with glint-io's writers (atomic, as the `glint`
//! command writes).

use crate::errors::value_error;
use glint_core::film::Film;
use glint_core::math::Color;
use glint_io::{DisplayEncoding, WriteError, write_image_as};
use pyo3::exceptions::PyOSError;
use pyo3::prelude::*;
use std::path::PathBuf;

/// Writes `width` x `height` pixels given as native-endian `f32` RGB triples, row by row
/// from the top left (a C-contiguous float32 array of shape (height, width, 3)); `rtc`
/// writes the 8-bit formats by The Ray Tracer Challenge's rules, as `glint render` does for
/// that book's scenes.
#[allow(unsafe_code)] // PyO3's function wrapper.
#[pyfunction]
pub fn write_image(py: Python<'_>, path: PathBuf, pixels: &[u8], width: u32, height: u32, rtc: bool) -> PyResult<()> {
    let expected = width as usize * height as usize * 12;
    if pixels.len() != expected || width == 0 || height == 0 {
        return Err(value_error(format!(
            "{} bytes are not the pixels of a {width}x{height} RGB float32 image ({expected} bytes)",
            pixels.len()
        )));
    }
    let mut film = Film::new(width, height);
    for (index, rgb) in pixels.chunks_exact(12).enumerate() {
        let channel = |at: usize| f32::from_ne_bytes([rgb[at], rgb[at + 1], rgb[at + 2], rgb[at + 3]]);
        let (x, y) = (index as u32 % width, index as u32 / width);
        film.set_pixel(x, y, Color::new(channel(0), channel(4), channel(8)));
    }
    let encoding = if rtc { DisplayEncoding::RayTracerChallenge } else { DisplayEncoding::Srgb };
    let written = py.detach(|| write_image_as(&path, &film, encoding));
    written.map(|_| ()).map_err(|error| match error {
        WriteError::UnknownFormat { .. } | WriteError::Encode { .. } => value_error(error),
        WriteError::Io { .. } => PyOSError::new_err(error.to_string()),
    })
}

/// A film's pixels as native-endian `f32` RGB triples, row by row.
pub fn film_bytes(film: &Film) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(film.pixels().len() * 12);
    for color in film.pixels() {
        for channel in color.to_array() {
            bytes.extend_from_slice(&channel.to_ne_bytes());
        }
    }
    bytes
}
