use crate::srgb::Srgb8Encoder;
use glint_core::film::Film;

/// Binary PPM (P6, Netpbm), maximum value 255, sRGB-encoded like the PNG.
pub(crate) fn encode(film: &Film) -> Vec<u8> {
    let mut out = format!("P6\n{} {}\n255\n", film.width(), film.height()).into_bytes();
    out.reserve(film.pixels().len() * 3);
    let encoder = Srgb8Encoder::new();
    for color in film.pixels() {
        out.extend(color.to_array().map(|value| encoder.encode(value)));
    }
    out
}

/// The Ray Tracer Challenge's 8-bit code of a linear value (chapter 2, "canvas_to_ppm"):
/// scaled to 0..255 and rounded, clamped, with no transfer curve.
pub(crate) fn book_code(value: f32) -> u8 {
    (value * 255.0).round().clamp(0.0, 255.0) as u8
}

/// ASCII PPM (P3) exactly as The Ray Tracer Challenge writes it (chapter 2): the header
/// `P3`, `width height`, `255`; then each row of pixels as [`book_code`]s separated by
/// spaces, starting a new line before a value that would make a line longer than 70
/// characters; a newline at the end.
pub(crate) fn encode_book_ascii(film: &Film) -> Vec<u8> {
    const LINE_LIMIT: usize = 70;
    let mut out = format!("P3\n{} {}\n255\n", film.width(), film.height());
    for row in film.pixels().chunks(film.width().max(1) as usize) {
        let mut line = String::new();
        for value in row.iter().flat_map(|color| color.to_array()) {
            let code = book_code(value).to_string();
            if !line.is_empty() && line.len() + 1 + code.len() > LINE_LIMIT {
                out.push_str(&line);
                out.push('\n');
                line.clear();
            }
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(&code);
        }
        out.push_str(&line);
        out.push('\n');
    }
    out.into_bytes()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use glint_core::math::Color;

    #[test]
    fn the_book_s_ppm_pixel_data_and_line_splitting() {
        // "Constructing the PPM pixel data": a 5 x 3 canvas with three pixels set.
        let mut film = Film::new(5, 3);
        film.set_pixel(0, 0, Color::new(1.5, 0.0, 0.0));
        film.set_pixel(2, 1, Color::new(0.0, 0.5, 0.0));
        film.set_pixel(4, 2, Color::new(-0.5, 0.0, 1.0));
        let text = String::from_utf8(encode_book_ascii(&film)).unwrap();
        assert_eq!(
            text,
            "P3\n5 3\n255\n255 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 128 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 255\n"
        );
        // "Splitting long lines in PPM files": a 10 x 2 canvas of (1, 0.8, 0.6).
        let mut film = Film::new(10, 2);
        for y in 0..2 {
            for x in 0..10 {
                film.set_pixel(x, y, Color::new(1.0, 0.8, 0.6));
            }
        }
        let text = String::from_utf8(encode_book_ascii(&film)).unwrap();
        let row = "255 204 153 255 204 153 255 204 153 255 204 153 255 204 153 255 204\n153 255 204 153 255 204 153 255 204 153 255 204 153\n";
        assert_eq!(text, format!("P3\n10 2\n255\n{row}{row}"));
        assert!(text.ends_with('\n'));
    }

    #[test]
    fn header_then_one_triple_per_pixel() {
        let mut film = Film::new(2, 1);
        film.set_pixel(1, 0, Color::new(1.0, 0.5, 0.0));
        assert_eq!(encode(&film), b"P6\n2 1\n255\n\x00\x00\x00\xff\xbc\x00".to_vec());
    }
}
