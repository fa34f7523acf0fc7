//! Floating-point error bounds (pbrt-v4, section 6.8.1).

/// Half the distance between 1 and the next larger `f32`: the relative error bound of one
/// correctly rounded operation.
pub const MACHINE_EPSILON: f32 = f32::EPSILON * 0.5;

/// Bound on the relative error of `n` successive floating-point operations,
/// `gamma(n) = n eps / (1 - n eps)` (pbrt-v4, equation 6.27; Higham 2002).
#[inline]
pub fn gamma(n: u32) -> f32 {
    let n_eps = n as f32 * MACHINE_EPSILON;
    n_eps / (1.0 - n_eps)
}

/// `1 + 2 gamma(3)`: a slab test's far distance is widened by this so that its rounding
/// never culls a box the exact line touches (pbrt-v4, section 6.8.2).
pub const SLAB_FAR_WIDENING: f32 = 1.0 + 2.0 * (3.0 * MACHINE_EPSILON) / (1.0 - 3.0 * MACHINE_EPSILON);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_grows_slightly_faster_than_linear() {
        assert!(gamma(1) > MACHINE_EPSILON);
        assert!(gamma(1) < 1.0001 * MACHINE_EPSILON);
        assert!(gamma(5) > 5.0 * MACHINE_EPSILON);
        assert!(gamma(5) < 5.0001 * MACHINE_EPSILON);
    }

    #[test]
    fn the_slab_widening_is_one_plus_two_gamma_3() {
        assert_eq!(SLAB_FAR_WIDENING, 1.0 + 2.0 * gamma(3));
    }
}
