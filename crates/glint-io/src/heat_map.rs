//! Heat maps of a per-pixel scalar (rays traced, ray-tree depth...) with a legend strip
//! under the picture: the colour ramp, and tick labels saying what the colours mean, drawn
//! with the built-in bitmap font (`bitmap_font.rs`).
//!
//! The ramp is matplotlib's viridis (Smith and van der Walt, "A Better Default Colormap for
//! Matplotlib", SciPy 2015; the data is CC0): perceptually uniform, readable in grey and by
//! the colour blind. Its 256-entry table is sampled every 32 entries and interpolated
//! linearly, which stays within a code or two of the full table.

use crate::bitmap_font::{draw_text, text_height, text_width};
use crate::png_file::Rgb8Image;

/// How values map onto the ramp.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeatScale {
    /// Linear from the smallest to the largest finite value in the image.
    Linear,
    /// Whole steps `0..=max`, each its own colour (counts such as the ray-tree depth).
    /// Values are rounded to the nearest whole number; negative ones count as 0.
    Integer,
}

/// The legend strip's background.
pub const LEGEND_BACKGROUND: [u8; 3] = [24, 24, 24];
/// The colour of the legend's text and tick marks.
pub const LEGEND_TEXT: [u8; 3] = [240, 240, 240];
/// Pixels whose value is not finite (or missing) have no place on the ramp.
pub const NO_VALUE: [u8; 3] = [0, 0, 0];

/// Viridis at entries 0, 32, ..., 224 and 255 of matplotlib's `_viridis_data`
/// (`lib/matplotlib/_cm_listed.py`), as 8-bit codes. The table is display (sRGB) colours,
/// so it is interpolated code by code, as matplotlib does.
const VIRIDIS: [(u8, [u8; 3]); 9] = [
    (0, [68, 1, 84]),
    (32, [71, 45, 123]),
    (64, [59, 82, 139]),
    (96, [44, 114, 142]),
    (128, [33, 145, 140]),
    (160, [40, 174, 128]),
    (192, [94, 201, 98]),
    (224, [173, 220, 48]),
    (255, [253, 231, 37]),
];

const FONT_SCALE: u32 = 2;
const PADDING: u32 = 4;
/// Space left and right of the ramp bar, so end labels can centre on their ticks.
const BAR_MARGIN: u32 = 10;
const BAR_HEIGHT: u32 = 12;
const TICK_HEIGHT: u32 = 3;
/// Narrower images are padded on the right so the legend stays readable.
const MINIMUM_WIDTH: u32 = 160;
/// Labelled intervals on a linear legend: min, max and three values between.
const LINEAR_INTERVALS: u32 = 4;
/// The least space between two tick labels.
const LABEL_GAP: i64 = 6;
/// The least space between a tick label and the image's side.
const LABEL_EDGE: i64 = 2;

/// The ramp's colour at `position` in `[0, 1]` (clamped; NaN gives the first colour).
pub fn ramp_color(position: f64) -> [u8; 3] {
    let index = if position.is_nan() { 0.0 } else { position.clamp(0.0, 1.0) * 255.0 };
    for pair in VIRIDIS.windows(2) {
        let [(start, low), (end, high)] = [pair[0], pair[1]];
        if index <= f64::from(end) {
            let fraction = (index - f64::from(start)) / f64::from(end - start);
            return std::array::from_fn(|channel| {
                let (low, high) = (f64::from(low[channel]), f64::from(high[channel]));
                (low + (high - low) * fraction).round() as u8
            });
        }
    }
    VIRIDIS[VIRIDIS.len() - 1].1
}

/// The height of the legend strip added under the picture.
pub fn legend_height() -> u32 {
    tick_labels_top() + text_height(FONT_SCALE) + PADDING
}

/// `values` (row by row from the top-left, `width * height` of them) as a heat map, with a
/// legend strip under it titled `label`. The result is `legend_height()` taller than the
/// picture, and at least 160 pixels wide (a narrower picture is padded on the right).
pub fn heat_map_with_legend(width: u32, height: u32, values: &[f64], label: &str, scale: HeatScale) -> Rgb8Image {
    let range = ValueRange::of(values, scale);
    let out_width = width.max(MINIMUM_WIDTH);
    let out_height = height + legend_height();
    let mut image = Rgb8Image {
        width: out_width,
        height: out_height,
        pixels: vec![LEGEND_BACKGROUND; pixel_count(out_width, out_height)],
    };
    for y in 0..height {
        for x in 0..width {
            let value = values.get(y as usize * width as usize + x as usize).copied().unwrap_or(f64::NAN);
            let color = if value.is_finite() { ramp_color(range.position(value)) } else { NO_VALUE };
            set_pixel(&mut image, x, y, color);
        }
    }
    draw_text(&mut image, i64::from(BAR_MARGIN), i64::from(height + PADDING), label, FONT_SCALE, LEGEND_TEXT);
    draw_legend(&mut image, height, &range);
    image
}

/// The values the ramp spans.
#[derive(Clone, Copy, Debug)]
struct ValueRange {
    low: f64,
    high: f64,
    scale: HeatScale,
}

impl ValueRange {
    fn of(values: &[f64], scale: HeatScale) -> Self {
        let finite = values.iter().copied().filter(|value| value.is_finite());
        let (low, high) =
            finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), value| (low.min(value), high.max(value)));
        let (low, high) = if low <= high { (low, high) } else { (0.0, 0.0) };
        match scale {
            HeatScale::Linear => Self { low, high, scale },
            HeatScale::Integer => Self { low: 0.0, high: high.round().max(0.0), scale },
        }
    }

    /// Where `value` falls on the ramp, in `[0, 1]`.
    fn position(&self, value: f64) -> f64 {
        let value = match self.scale {
            HeatScale::Linear => value,
            HeatScale::Integer => value.round(),
        };
        if self.high > self.low { ((value - self.low) / (self.high - self.low)).clamp(0.0, 1.0) } else { 0.0 }
    }

    /// The values to label, smallest first.
    fn ticks(&self, bar_width: u32) -> Vec<f64> {
        if self.high <= self.low {
            return vec![self.low];
        }
        match self.scale {
            HeatScale::Linear => (0..=LINEAR_INTERVALS)
                .map(|step| self.low + (self.high - self.low) * f64::from(step) / f64::from(LINEAR_INTERVALS))
                .collect(),
            HeatScale::Integer => {
                // Label every `stride`-th step (1, 2, 5, 10, 20, 50...) so the labels fit.
                let widest = i64::from(text_width(&tick_label(self.high), FONT_SCALE)) + LABEL_GAP;
                let room = (i64::from(bar_width) / widest.max(1)).max(2) as f64;
                let mut stride = 1.0;
                for multiplier in [2.0, 2.5, 2.0].into_iter().cycle() {
                    if self.high / stride + 1.0 <= room {
                        break;
                    }
                    stride *= multiplier;
                }
                let mut ticks: Vec<f64> =
                    (0..).map(|step| f64::from(step) * stride).take_while(|value| *value < self.high).collect();
                ticks.push(self.high);
                ticks
            }
        }
    }
}

fn tick_labels_top() -> u32 {
    bar_top() + BAR_HEIGHT + TICK_HEIGHT + 2
}

fn bar_top() -> u32 {
    PADDING + text_height(FONT_SCALE) + PADDING
}

/// The ramp bar, its tick marks and their labels, in the strip that starts at row `top`.
fn draw_legend(image: &mut Rgb8Image, top: u32, range: &ValueRange) {
    let bar_left = BAR_MARGIN;
    let bar_width = image.width.saturating_sub(2 * BAR_MARGIN).max(1);
    // Whole steps get a cell each while the cells are at least a pixel wide.
    let cells = match range.scale {
        HeatScale::Integer if range.high + 1.0 <= f64::from(bar_width) => Some(range.high as u32 + 1),
        _ => None,
    };
    for column in 0..bar_width {
        let position = match cells {
            Some(cells) if cells > 1 => f64::from(column * cells / bar_width) / f64::from(cells - 1),
            Some(_) => 0.0,
            None if bar_width > 1 => f64::from(column) / f64::from(bar_width - 1),
            None => 0.0,
        };
        let color = ramp_color(position);
        for row in 0..BAR_HEIGHT {
            set_pixel(image, bar_left + column, top + bar_top() + row, color);
        }
    }

    let tick_x = |value: f64| -> u32 {
        let position = range.position(value);
        let offset = match cells {
            // The centre of the value's cell.
            Some(cells) => ((position * f64::from(cells - 1) + 0.5) * f64::from(bar_width) / f64::from(cells)) as u32,
            None => (position * f64::from(bar_width - 1)).round() as u32,
        };
        bar_left + offset.min(bar_width - 1)
    };
    let ticks = range.ticks(bar_width);
    // The ends first, then the values between them where they fit.
    let mut order: Vec<usize> = vec![0];
    if ticks.len() > 1 {
        order.push(ticks.len() - 1);
    }
    order.extend(1..ticks.len().saturating_sub(1));
    let mut taken: Vec<(i64, i64)> = Vec::new();
    for index in order {
        let value = ticks[index];
        let text = tick_label(value);
        let x = tick_x(value);
        let text_span = i64::from(text_width(&text, FONT_SCALE));
        let rightmost = (i64::from(image.width) - text_span - LABEL_EDGE).max(LABEL_EDGE);
        let left = (i64::from(x) - text_span / 2).clamp(LABEL_EDGE, rightmost);
        let span = (left - LABEL_GAP / 2, left + text_span + LABEL_GAP / 2);
        if taken.iter().any(|other| span.0 < other.1 && other.0 < span.1) {
            continue;
        }
        taken.push(span);
        for row in 0..TICK_HEIGHT {
            set_pixel(image, x, top + bar_top() + BAR_HEIGHT + row, LEGEND_TEXT);
        }
        draw_text(image, left, i64::from(top + tick_labels_top()), &text, FONT_SCALE, LEGEND_TEXT);
    }
}

/// A short label for a tick: whole numbers as they are, fractions to two significant places
/// or so, thousands and millions as `K` and `M`.
fn tick_label(value: f64) -> String {
    let magnitude = value.abs();
    let text = if magnitude >= 1.0e6 {
        format!("{}M", trimmed(&format!("{:.1}", value / 1.0e6)))
    } else if magnitude >= 1.0e4 {
        format!("{}K", trimmed(&format!("{:.1}", value / 1.0e3)))
    } else if magnitude >= 100.0 {
        format!("{value:.0}")
    } else if magnitude >= 1.0 {
        trimmed(&format!("{value:.1}")).to_string()
    } else {
        trimmed(&format!("{value:.2}")).to_string()
    };
    if text == "-0" { "0".to_string() } else { text }
}

/// `2.50` as `2.5`, `3.0` as `3`.
fn trimmed(number: &str) -> &str {
    if number.contains('.') { number.trim_end_matches('0').trim_end_matches('.') } else { number }
}

fn pixel_count(width: u32, height: u32) -> usize {
    width as usize * height as usize
}

fn set_pixel(image: &mut Rgb8Image, x: u32, y: u32, color: [u8; 3]) {
    if x >= image.width {
        return;
    }
    if let Some(pixel) = image.pixels.get_mut(y as usize * image.width as usize + x as usize) {
        *pixel = color;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIRST: [u8; 3] = [68, 1, 84];
    const LAST: [u8; 3] = [253, 231, 37];

    fn pixel(image: &Rgb8Image, x: u32, y: u32) -> [u8; 3] {
        image.pixels[(y * image.width + x) as usize]
    }

    fn text_pixels_in_rows(image: &Rgb8Image, rows: std::ops::Range<u32>) -> usize {
        rows.flat_map(|y| (0..image.width).map(move |x| (x, y)))
            .filter(|&(x, y)| pixel(image, x, y) == LEGEND_TEXT)
            .count()
    }

    #[test]
    fn the_ramp_runs_from_viridis_first_entry_to_its_last() {
        assert_eq!(ramp_color(0.0), FIRST);
        assert_eq!(ramp_color(1.0), LAST);
        assert_eq!(ramp_color(-3.0), FIRST);
        assert_eq!(ramp_color(f64::NAN), FIRST);
        // Entry 128 of the table is (0.127568, 0.566949, 0.550556) -> codes (33, 145, 140).
        assert_eq!(ramp_color(128.0 / 255.0), [33, 145, 140]);
        // A quarter is entry 63.75: 31.75/32 of the way from entry 32 (71, 45, 123) to entry
        // 64 (59, 82, 139), i.e. (59.09, 81.71, 138.88).
        assert_eq!(ramp_color(0.25), [59, 82, 139]);
    }

    #[test]
    fn linear_heat_map_colours_and_legend_ends() {
        let values: Vec<f64> = (0..8).map(|value| f64::from(value) * 10.0).collect();
        let image = heat_map_with_legend(4, 2, &values, "rays", HeatScale::Linear);
        assert_eq!((image.width, image.height), (MINIMUM_WIDTH, 2 + legend_height()));
        assert_eq!(pixel(&image, 0, 0), FIRST);
        assert_eq!(pixel(&image, 3, 1), LAST);
        // 40 of 0..70 is 4/7 of the way.
        assert_eq!(pixel(&image, 0, 1), ramp_color(4.0 / 7.0));
        // The picture is padded on the right with the legend's background.
        assert_eq!(pixel(&image, 4, 0), LEGEND_BACKGROUND);
        let bar_row = 2 + bar_top() + BAR_HEIGHT / 2;
        assert_eq!(pixel(&image, BAR_MARGIN, bar_row), FIRST);
        assert_eq!(pixel(&image, MINIMUM_WIDTH - BAR_MARGIN - 1, bar_row), LAST);
        assert_eq!(pixel(&image, BAR_MARGIN - 1, bar_row), LEGEND_BACKGROUND);
    }

    #[test]
    fn the_legend_draws_its_title_and_tick_labels() {
        let values = [0.0, 1000.0, 250.0, 5.0];
        let image = heat_map_with_legend(2, 2, &values, "rays", HeatScale::Linear);
        let title_rows = 2 + PADDING..2 + PADDING + text_height(FONT_SCALE);
        let label_rows = 2 + tick_labels_top()..2 + tick_labels_top() + text_height(FONT_SCALE);
        assert!(text_pixels_in_rows(&image, title_rows) > 20);
        assert!(text_pixels_in_rows(&image, label_rows.clone()) > 40);
        // The '0' at the left end: its left column is lit over the whole glyph height.
        let zero_left = BAR_MARGIN as i64 - i64::from(text_width("0", FONT_SCALE)) / 2;
        assert!(label_rows.clone().all(|y| pixel(&image, zero_left as u32, y) == LEGEND_TEXT));
        // Nothing is drawn in the bar's rows but the ramp and the background.
        let bar_rows = 2 + bar_top()..2 + bar_top() + BAR_HEIGHT;
        assert_eq!(text_pixels_in_rows(&image, bar_rows), 0);
    }

    #[test]
    fn integer_steps_each_get_their_own_colour() {
        let values = [0.0, 1.0, 2.0, 3.0];
        let image = heat_map_with_legend(4, 1, &values, "tree depth", HeatScale::Integer);
        assert_eq!(pixel(&image, 0, 0), FIRST);
        assert_eq!(pixel(&image, 1, 0), ramp_color(1.0 / 3.0));
        assert_eq!(pixel(&image, 3, 0), LAST);
        let bar_row = 1 + bar_top();
        let bar_width = MINIMUM_WIDTH - 2 * BAR_MARGIN;
        // Four cells of 35 pixels: the first and last in the ends' colours.
        assert_eq!(pixel(&image, BAR_MARGIN, bar_row), FIRST);
        assert_eq!(pixel(&image, BAR_MARGIN + bar_width / 4 - 1, bar_row), FIRST);
        assert_eq!(pixel(&image, BAR_MARGIN + bar_width / 4, bar_row), ramp_color(1.0 / 3.0));
        assert_eq!(pixel(&image, BAR_MARGIN + bar_width - 1, bar_row), LAST);
        let range = ValueRange::of(&values, HeatScale::Integer);
        assert_eq!(range.ticks(bar_width), vec![0.0, 1.0, 2.0, 3.0]);
    }

    #[test]
    fn integer_ticks_thin_out_to_fit() {
        let range = ValueRange { low: 0.0, high: 200.0, scale: HeatScale::Integer };
        let ticks = range.ticks(140);
        assert_eq!(ticks.first(), Some(&0.0));
        assert_eq!(ticks.last(), Some(&200.0));
        assert!(ticks.len() <= 140 / 30 + 1, "{ticks:?}");
        assert!(ticks.windows(2).all(|pair| pair[1] > pair[0]));
    }

    #[test]
    fn values_that_are_not_finite_are_black_and_do_not_stretch_the_range() {
        let values = [f64::NAN, 2.0, f64::INFINITY, 4.0];
        let image = heat_map_with_legend(4, 1, &values, "x", HeatScale::Linear);
        assert_eq!(pixel(&image, 0, 0), NO_VALUE);
        assert_eq!(pixel(&image, 2, 0), NO_VALUE);
        assert_eq!(pixel(&image, 1, 0), FIRST);
        assert_eq!(pixel(&image, 3, 0), LAST);
        // Too few values: the missing ones are treated like NaN, not a panic.
        let short = heat_map_with_legend(3, 1, &[1.0], "x", HeatScale::Linear);
        assert_eq!(pixel(&short, 2, 0), NO_VALUE);
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(0.0), "0");
        assert_eq!(tick_label(12.0), "12");
        assert_eq!(tick_label(2.5), "2.5");
        assert_eq!(tick_label(0.25), "0.25");
        assert_eq!(tick_label(137.6), "138");
        assert_eq!(tick_label(12_345.0), "12.3K");
        assert_eq!(tick_label(1_500_000.0), "1.5M");
        assert_eq!(tick_label(-0.001), "0");
    }
}
