//! How a pixel's samples are averaged: by halves, each half's mean weighted by its count,
//! down to single samples. A half is then a unit of work of its own: rendered on another
//! machine ([`super::render_part`]) and combined with [`combine_means`], it gives the pixel
//! the same bits as one render of all the samples, which a running sum cannot (float
//! addition is not associative). Pairwise summation also rounds less than a running sum
//! (Higham, "The accuracy of floating point summation", 1993).

use crate::math::Color;

/// The two halves of the run of samples `first..first + count`, as `(first, count)` each:
/// the first half the smaller when `count` is odd. `None` for a single sample (or none).
#[inline]
pub fn sample_halves(first: u32, count: u32) -> Option<((u32, u32), (u32, u32))> {
    if count <= 1 {
        return None;
    }
    let left = count / 2;
    Some(((first, left), (first + left, count - left)))
}

/// The mean of two runs of samples from their means and counts: the one step by which a
/// pixel's mean is made, so anything that assembles halves must use it.
#[inline]
pub fn combine_means(left: Color, left_count: u32, right: Color, right_count: u32) -> Color {
    (left * left_count as f32 + right * right_count as f32) / (left_count + right_count) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halves_split_a_run_into_two_that_cover_it() {
        assert_eq!(sample_halves(0, 1), None);
        assert_eq!(sample_halves(0, 9), Some(((0, 4), (4, 5))));
        assert_eq!(sample_halves(4, 5), Some(((4, 2), (6, 3))));
    }

    #[test]
    fn equal_means_combine_to_themselves() {
        let color = Color::new(0.25, 0.5, 1.0);
        assert_eq!(combine_means(color, 3, color, 5), color);
    }
}
