use crate::srgb::srgb8_from_linear;
use glint_core::film::Film;

/// Binary PPM (P6, Netpbm), maximum value 255, sRGB-encoded like the PNG.
pub(crate) fn encode(film: &Film) -> Vec<u8> {
    let mut out = format!("P6\n{} {}\n255\n", film.width(), film.height()).into_bytes();
    out.reserve(film.pixels().len() * 3);
    for color in film.pixels() {
        out.extend(color.to_array().map(srgb8_from_linear));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_core::math::Color;

    #[test]
    fn header_then_one_triple_per_pixel() {
        let mut film = Film::new(2, 1);
        film.set_pixel(1, 0, Color::new(1.0, 0.5, 0.0));
        assert_eq!(encode(&film), b"P6\n2 1\n255\n\x00\x00\x00\xff\xbc\x00".to_vec());
    }
}
