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

/// The halving tree of a run of samples as a loop: for each sample in order, how many
/// combinations of two runs ([`combine_means`]) follow it. Evaluating it with a stack of
/// (mean, count) entries makes the same combinations in the same order as recursing over
/// [`sample_halves`], so the bits are the same, without a call for every node of the tree
/// (docs/performance.md). One sample a pixel skips the stack.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SamplePlan {
    combinations_after: Vec<u8>,
}

/// Stack entries a plan's evaluation can need: a tree of `u32` samples is at most 32 levels
/// deep, and its evaluation holds at most one entry a level and one more.
const PLAN_STACK: usize = 33;

impl SamplePlan {
    /// The plan of a run of `count` samples (at least one).
    pub fn new(count: u32) -> Self {
        fn lay_out(count: u32, combinations_after: &mut Vec<u8>) {
            match sample_halves(0, count) {
                None => combinations_after.push(0),
                Some(((_, left), (_, right))) => {
                    lay_out(left, combinations_after);
                    lay_out(right, combinations_after);
                    if let Some(last) = combinations_after.last_mut() {
                        *last += 1;
                    }
                }
            }
        }
        let mut combinations_after = Vec::with_capacity(count.max(1) as usize);
        lay_out(count.max(1), &mut combinations_after);
        Self { combinations_after }
    }

    /// Samples in the run.
    pub fn count(&self) -> u32 {
        self.combinations_after.len() as u32
    }

    /// The run's mean: `sample(i)` for each sample `i` of the run in order, combined by the
    /// halving tree.
    #[inline]
    pub fn mean(&self, mut sample: impl FnMut(u32) -> Color) -> Color {
        // One sample a pixel, the common case, takes no stack.
        if let [_] = self.combinations_after[..] {
            return sample(0);
        }
        let mut stack = arrayvec::ArrayVec::<(Color, u32), PLAN_STACK>::new();
        for (index, &combinations) in self.combinations_after.iter().enumerate() {
            // Never full: see PLAN_STACK.
            let _ = stack.try_push((sample(index as u32), 1));
            for _ in 0..combinations {
                if let (Some((right, right_count)), Some((left, left_count))) = (stack.pop(), stack.pop()) {
                    let _ =
                        stack.try_push((combine_means(left, left_count, right, right_count), left_count + right_count));
                }
            }
        }
        stack.first().map_or(Color::BLACK, |(mean, _)| *mean)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The mean by recursion over the halves, as the plan's definition.
    fn recursive_mean(first: u32, count: u32, sample: &impl Fn(u32) -> Color) -> Color {
        match sample_halves(first, count) {
            None => sample(first),
            Some(((first_left, left), (first_right, right))) => combine_means(
                recursive_mean(first_left, left, sample),
                left,
                recursive_mean(first_right, right, sample),
                right,
            ),
        }
    }

    #[test]
    fn a_plan_combines_as_the_recursion_over_halves_does() {
        // Values whose sums round differently in different orders.
        let sample = |index: u32| {
            let value = 1.0 / (1.0 + index as f32 * 0.37) + (index % 3) as f32 * 1.0e7;
            Color::new(value, value * 0.5 + 0.1, 1.0 / value)
        };
        for count in 1..=300 {
            let plan = SamplePlan::new(count);
            assert_eq!(plan.count(), count);
            let planned = plan.mean(sample);
            let recursive = recursive_mean(0, count, &sample);
            assert_eq!(planned.to_array().map(f32::to_bits), recursive.to_array().map(f32::to_bits), "{count}");
        }
        assert_eq!(SamplePlan::new(4096).count(), 4096);
        assert_eq!(SamplePlan::new(9).combinations_after, [0, 1, 0, 2, 0, 1, 0, 0, 4]);
    }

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
