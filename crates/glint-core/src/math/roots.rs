//! Real roots of polynomials, robustly.

use arrayvec::ArrayVec;
use glam::Vec3A;

/// The real roots of `a t^2 + 2 half_b t + c = 0`, ordered, from the stable pair `q / a`,
/// `c / q` that avoids cancellation (Press et al., Numerical Recipes, section 5.6). `None`
/// when there are none or `a` is zero.
#[inline]
pub fn quadratic(a: f32, half_b: f32, c: f32) -> Option<(f32, f32)> {
    if a == 0.0 {
        return None;
    }
    let discriminant = half_b * half_b - a * c;
    if discriminant < 0.0 {
        return None;
    }
    let q = -(half_b + discriminant.sqrt().copysign(half_b));
    if q == 0.0 {
        let t = -half_b / a;
        return Some((t, t));
    }
    let (t0, t1) = (q / a, c / q);
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}

/// Both roots of `|f + t d|^2 = r^2`, ordered, or `None` for a miss: a line from `f` (its
/// start relative to a ball's centre) in direction `d` and a ball of squared radius
/// `radius_squared`. With `y` zero in both, the same for a circle around the y axis: a
/// cylinder's side.
///
/// The discriminant is formed as `r^2 - |f_perp|^2`, the squared distance between the line
/// and the centre subtracted from `r^2`, which keeps its precision for small balls far away
/// and for lines almost along a cylinder's axis (where `half_b^2 - a c` cancels to a few
/// correct digits), and the roots come from the stable pair `q / a`, `c / q` (Haines et al.,
/// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems, chapter 7).
#[inline]
pub fn line_ball_roots(f: Vec3A, d: Vec3A, radius_squared: f32) -> Option<(f32, f32)> {
    let a = d.length_squared();
    let half_b = f.dot(d);
    let f_perp = f - (half_b / a) * d;
    let discriminant = radius_squared - f_perp.length_squared();
    if discriminant < 0.0 || a == 0.0 {
        return None;
    }
    let c = f.length_squared() - radius_squared;
    let q = -(half_b + (a * discriminant).sqrt().copysign(half_b));
    if q == 0.0 {
        let t = -half_b / a;
        return Some((t, t));
    }
    let (t0, t1) = (q / a, c / q);
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}

/// Evaluates the polynomial with coefficients `c[0] + c[1] x + c[2] x^2 + ...` (Horner).
#[inline]
fn evaluate(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |sum, c| sum * x + c)
}

/// The highest degree [`polynomial_roots`] solves: a torus's quartic.
pub const MAX_DEGREE: usize = 4;

/// The real roots of `c[0] + c[1] x + ... + c[4] x^4` (leading coefficients may be zero, for
/// a lower degree) in `[low, high]`, ascending. Fixed-size arrays throughout, no heap: it runs
/// for every ray that enters a torus's bounds.
///
/// Root isolation by derivatives: the roots of the derivative split the interval into pieces
/// on which the polynomial is monotonic, so each piece holds at most one root, found by
/// safeguarded Newton iteration inside its bracket. This never misses a simple root and never
/// diverges, unlike closed-form quartic formulas, which lose roots to cancellation. A root
/// touched only at a tangent (an extremum that just reaches zero) is not reported: a ray that
/// grazes a surface exactly does not enter it.
pub fn polynomial_roots(coefficients: &[f64; MAX_DEGREE + 1], low: f64, high: f64) -> ArrayVec<f64, MAX_DEGREE> {
    let mut roots = ArrayVec::new();
    let degree = coefficients.iter().rposition(|c| *c != 0.0).unwrap_or(0);
    let polynomial = &coefficients[..=degree];
    if degree == 0 {
        return roots;
    }
    if degree == 1 {
        let root = -polynomial[0] / polynomial[1];
        if root >= low && root <= high {
            roots.push(root);
        }
        return roots;
    }
    let mut derivative = [0.0; MAX_DEGREE + 1];
    for (power, c) in polynomial.iter().enumerate().skip(1) {
        derivative[power - 1] = power as f64 * c;
    }
    let slope_at = &derivative[..degree];
    // The ends and the derivative's roots between them: at most MAX_DEGREE + 1 edges.
    let mut edges: ArrayVec<f64, { MAX_DEGREE + 1 }> = ArrayVec::new();
    edges.push(low);
    edges.extend(polynomial_roots(&derivative, low, high));
    edges.push(high);
    for pair in edges.windows(2) {
        let (mut a, mut b) = (pair[0], pair[1]);
        let (value_a, value_b) = (evaluate(polynomial, a), evaluate(polynomial, b));
        if value_a == 0.0 {
            if roots.last() != Some(&a) {
                roots.push(a);
            }
            continue;
        }
        if value_a.signum() == value_b.signum() {
            continue;
        }
        let rising = value_b > value_a;
        let mut x = 0.5 * (a + b);
        for _ in 0..64 {
            let value = evaluate(polynomial, x);
            if value == 0.0 {
                break;
            }
            if (value > 0.0) == rising {
                b = x;
            } else {
                a = x;
            }
            let slope = evaluate(slope_at, x);
            let newton = x - value / slope;
            // Newton when it stays in the bracket, bisection otherwise.
            let next = if slope != 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
            if (next - x).abs() <= 1e-15 * x.abs().max(1e-300) {
                x = next;
                break;
            }
            x = next;
        }
        roots.push(x);
    }
    roots
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots_are_stable_when_one_is_tiny() {
        // t^2 - 1e4 t + 1 = 0: roots 1e-4 (to 8 digits) and ~1e4; the naive formula loses the small one.
        let (small, large) = quadratic(1.0, -5.0e3, 1.0).unwrap();
        assert!((small - 1.0e-4).abs() < 1e-10, "{small}");
        assert!((large - 1.0e4).abs() < 1.0);
        assert!(quadratic(1.0, 0.0, 1.0).is_none());
    }

    #[test]
    fn quartic_roots_of_known_products() {
        // (x - 1)(x - 2)(x - 3)(x - 4) = x^4 - 10x^3 + 35x^2 - 50x + 24
        let roots = polynomial_roots(&[24.0, -50.0, 35.0, -10.0, 1.0], -10.0, 10.0);
        assert_eq!(roots.len(), 4);
        for (root, expected) in roots.iter().zip([1.0, 2.0, 3.0, 4.0]) {
            assert!((root - expected).abs() < 1e-12, "{roots:?}");
        }
        // Close roots 1 and 1.001 with x^2 + 1 having none: (x^2 + 1)(x - 1)(x - 1.001).
        let close = polynomial_roots(&[1.001, -2.001, 2.001, -2.001, 1.0], 0.0, 5.0);
        assert_eq!(close.len(), 2, "{close:?}");
        assert!((close[0] - 1.0).abs() < 1e-9 && (close[1] - 1.001).abs() < 1e-9);
        // Only roots inside the interval.
        assert_eq!(polynomial_roots(&[24.0, -50.0, 35.0, -10.0, 1.0], 2.5, 10.0).len(), 2);
    }
}
