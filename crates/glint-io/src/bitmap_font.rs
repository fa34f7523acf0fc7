//! A tiny built-in bitmap font, so image legends can carry numbers and words without a font
//! library: 3 x 5 pixel glyphs for digits, capital letters and a little punctuation, drawn
//! at an integer scale. Lower-case letters are drawn as capitals; any other character is
//! drawn as `?`, so a missing glyph shows rather than silently vanishing.

use crate::png_file::Rgb8Image;

/// Glyph width in font pixels.
pub(crate) const GLYPH_WIDTH: u32 = 3;
/// Glyph height in font pixels.
pub(crate) const GLYPH_HEIGHT: u32 = 5;
/// One blank font pixel between glyphs.
const GLYPH_ADVANCE: u32 = GLYPH_WIDTH + 1;

/// Five rows, top first; bit 2 is the left column, bit 0 the right.
type Glyph = [u8; 5];

const QUESTION_MARK: Glyph = [0b111, 0b001, 0b011, 0b000, 0b010];

fn glyph(character: char) -> Glyph {
    match character.to_ascii_uppercase() {
        '0' => [0b111, 0b101, 0b101, 0b101, 0b111],
        '1' => [0b010, 0b110, 0b010, 0b010, 0b111],
        '2' => [0b111, 0b001, 0b111, 0b100, 0b111],
        '3' => [0b111, 0b001, 0b111, 0b001, 0b111],
        '4' => [0b101, 0b101, 0b111, 0b001, 0b001],
        '5' => [0b111, 0b100, 0b111, 0b001, 0b111],
        '6' => [0b111, 0b100, 0b111, 0b101, 0b111],
        '7' => [0b111, 0b001, 0b001, 0b001, 0b001],
        '8' => [0b111, 0b101, 0b111, 0b101, 0b111],
        '9' => [0b111, 0b101, 0b111, 0b001, 0b111],
        'A' => [0b010, 0b101, 0b111, 0b101, 0b101],
        'B' => [0b110, 0b101, 0b110, 0b101, 0b110],
        'C' => [0b011, 0b100, 0b100, 0b100, 0b011],
        'D' => [0b110, 0b101, 0b101, 0b101, 0b110],
        'E' => [0b111, 0b100, 0b110, 0b100, 0b111],
        'F' => [0b111, 0b100, 0b110, 0b100, 0b100],
        'G' => [0b011, 0b100, 0b101, 0b101, 0b011],
        'H' => [0b101, 0b101, 0b111, 0b101, 0b101],
        'I' => [0b111, 0b010, 0b010, 0b010, 0b111],
        'J' => [0b001, 0b001, 0b001, 0b101, 0b010],
        'K' => [0b101, 0b101, 0b110, 0b101, 0b101],
        'L' => [0b100, 0b100, 0b100, 0b100, 0b111],
        'M' => [0b101, 0b111, 0b111, 0b101, 0b101],
        'N' => [0b110, 0b101, 0b101, 0b101, 0b101],
        'O' => [0b010, 0b101, 0b101, 0b101, 0b010],
        'P' => [0b110, 0b101, 0b110, 0b100, 0b100],
        'Q' => [0b010, 0b101, 0b101, 0b110, 0b011],
        'R' => [0b110, 0b101, 0b110, 0b101, 0b101],
        'S' => [0b011, 0b100, 0b010, 0b001, 0b110],
        'T' => [0b111, 0b010, 0b010, 0b010, 0b010],
        'U' => [0b101, 0b101, 0b101, 0b101, 0b111],
        'V' => [0b101, 0b101, 0b101, 0b101, 0b010],
        'W' => [0b101, 0b101, 0b111, 0b111, 0b101],
        'X' => [0b101, 0b101, 0b010, 0b101, 0b101],
        'Y' => [0b101, 0b101, 0b010, 0b010, 0b010],
        'Z' => [0b111, 0b001, 0b010, 0b100, 0b111],
        '.' => [0b000, 0b000, 0b000, 0b000, 0b010],
        ',' => [0b000, 0b000, 0b000, 0b010, 0b100],
        ':' => [0b000, 0b010, 0b000, 0b010, 0b000],
        '-' => [0b000, 0b000, 0b111, 0b000, 0b000],
        '+' => [0b000, 0b010, 0b111, 0b010, 0b000],
        '/' => [0b001, 0b001, 0b010, 0b100, 0b100],
        '(' => [0b010, 0b100, 0b100, 0b100, 0b010],
        ')' => [0b010, 0b001, 0b001, 0b001, 0b010],
        ' ' => [0; 5],
        _ => QUESTION_MARK,
    }
}

/// The width in image pixels of `text` drawn at `scale`, without trailing spacing.
pub(crate) fn text_width(text: &str, scale: u32) -> u32 {
    let count = text.chars().count() as u32;
    if count == 0 { 0 } else { (count * GLYPH_ADVANCE - 1) * scale }
}

/// The height in image pixels of a line of text drawn at `scale`.
pub(crate) fn text_height(scale: u32) -> u32 {
    GLYPH_HEIGHT * scale
}

/// Draws `text` with its top-left corner at (`left`, `top`), each font pixel a `scale` x
/// `scale` square of `color`. Whatever falls outside the image is clipped.
pub(crate) fn draw_text(image: &mut Rgb8Image, left: i64, top: i64, text: &str, scale: u32, color: [u8; 3]) {
    let scale = i64::from(scale.max(1));
    for (index, character) in text.chars().enumerate() {
        let glyph_left = left + index as i64 * i64::from(GLYPH_ADVANCE) * scale;
        for (row, bits) in glyph(character).into_iter().enumerate() {
            for column in 0..GLYPH_WIDTH {
                if bits & (0b100 >> column) == 0 {
                    continue;
                }
                let x = glyph_left + i64::from(column) * scale;
                let y = top + row as i64 * scale;
                fill_square(image, x, y, scale, color);
            }
        }
    }
}

fn fill_square(image: &mut Rgb8Image, left: i64, top: i64, size: i64, color: [u8; 3]) {
    let (width, height) = (i64::from(image.width), i64::from(image.height));
    for y in top.max(0)..(top + size).min(height) {
        for x in left.max(0)..(left + size).min(width) {
            if let Some(pixel) = image.pixels.get_mut((y * width + x) as usize) {
                *pixel = color;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHITE: [u8; 3] = [255, 255, 255];

    fn blank(width: u32, height: u32) -> Rgb8Image {
        Rgb8Image { width, height, pixels: vec![[0; 3]; (width * height) as usize] }
    }

    fn lit(image: &Rgb8Image, x: u32, y: u32) -> bool {
        image.pixels[(y * image.width + x) as usize] == WHITE
    }

    #[test]
    fn widths_count_glyphs_and_the_gaps_between_them() {
        assert_eq!(text_width("", 2), 0);
        assert_eq!(text_width("1", 1), 3);
        assert_eq!(text_width("10", 2), (4 + 3) * 2);
        assert_eq!(text_height(2), 10);
    }

    #[test]
    fn a_one_is_drawn_at_scale_two() {
        let mut image = blank(8, 12);
        draw_text(&mut image, 1, 1, "1", 2, WHITE);
        // Row 0 of '1' is 0b010: only the middle column, i.e. image x 3..5 at y 1..3.
        assert!(!lit(&image, 1, 1) && lit(&image, 3, 1) && lit(&image, 4, 2) && !lit(&image, 5, 1));
        // Row 4 is 0b111: the full width, x 1..7 at y 9..11.
        assert!((1..7).all(|x| lit(&image, x, 9) && lit(&image, x, 10)));
        assert_eq!(image.pixels.iter().filter(|pixel| **pixel == WHITE).count(), 8 * 4);
    }

    #[test]
    fn lower_case_is_drawn_as_capitals_and_unknown_characters_as_a_question_mark() {
        assert_eq!(glyph('k'), glyph('K'));
        assert_eq!(glyph('~'), QUESTION_MARK);
        assert_eq!(glyph(' '), [0; 5]);
    }

    #[test]
    fn text_outside_the_image_is_clipped() {
        let mut image = blank(4, 4);
        draw_text(&mut image, -5, -3, "888", 2, WHITE);
        draw_text(&mut image, 3, 3, "8", 3, WHITE);
        assert!(lit(&image, 3, 3));
        assert_eq!(image.pixels.len(), 16);
    }
}
