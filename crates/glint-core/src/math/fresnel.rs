//! How much light a smooth interface reflects and transmits: the Fresnel equations for
//! dielectrics and conductors, and Schlick's approximation.
//!
//! Every function takes `cos_incident = |I . N|`, the cosine of the angle between the ray
//! and the normal, and clamps it to `[0, 1]`. Light goes from a medium of index `mu1` into
//! one of index `mu2`, the seed's names; indices are positive. The amplitude coefficients
//! and the power ratios follow Hecht, Optics, section 4.6 (the Fresnel equations, then
//! reflectance and transmittance), with `s` the component perpendicular to the plane of
//! incidence and `p` the one parallel to it.

use crate::math::Color;

/// The cosine of the transmitted angle by Snell's law, `cos_t = sqrt(1 - (mu1/mu2)^2 sin_i^2)`
/// (Hecht 4.4), or `None` for total internal reflection (the radicand reaches zero or below,
/// so no real transmitted direction exists; the seed spawns no refracted ray there).
fn transmitted_cosine(cos_incident: f32, mu1: f32, mu2: f32) -> Option<f32> {
    let ratio = mu1 / mu2;
    let sin2_transmitted = ratio * ratio * (1.0 - cos_incident * cos_incident).max(0.0);
    (sin2_transmitted < 1.0).then(|| (1.0 - sin2_transmitted).sqrt())
}

/// Reflectances `[R_s, R_p]` of a dielectric interface, the squares of the amplitude
/// coefficients `r_s = (mu1 cos_i - mu2 cos_t) / (mu1 cos_i + mu2 cos_t)` and
/// `r_p = (mu2 cos_i - mu1 cos_t) / (mu2 cos_i + mu1 cos_t)` (Hecht 4.6).
///
/// `None` under total internal reflection, where both are 1. Equal indices are no
/// interface at all and reflect nothing (the formulas would read 0 / 0 at grazing).
pub fn dielectric_reflectance_polarised(cos_incident: f32, mu1: f32, mu2: f32) -> Option<[f32; 2]> {
    if mu1 == mu2 {
        return Some([0.0, 0.0]);
    }
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let cos_t = transmitted_cosine(cos_i, mu1, mu2)?;
    let r_s = (mu1 * cos_i - mu2 * cos_t) / (mu1 * cos_i + mu2 * cos_t);
    let r_p = (mu2 * cos_i - mu1 * cos_t) / (mu2 * cos_i + mu1 * cos_t);
    Some([r_s * r_s, r_p * r_p])
}

/// Fraction of unpolarised light a dielectric interface reflects: the mean of `R_s` and
/// `R_p` (Hecht 4.6: natural light carries both components equally), and 1 under total
/// internal reflection.
pub fn dielectric_reflectance(cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    match dielectric_reflectance_polarised(cos_incident, mu1, mu2) {
        Some([s, p]) => 0.5 * (s + p),
        None => 1.0,
    }
}

/// Fraction of unpolarised light a dielectric interface transmits, from the transmission
/// amplitude coefficients `t_s = 2 mu1 cos_i / (mu1 cos_i + mu2 cos_t)` and
/// `t_p = 2 mu1 cos_i / (mu2 cos_i + mu1 cos_t)` (Hecht 4.6) and the ratio of the
/// beams' power, `T = (mu2 cos_t) / (mu1 cos_i) t^2` (Hecht 4.6, transmittance). It never reads the
/// reflection coefficients, so `R + T = 1` is a check of both.
///
/// 0 under total internal reflection, and at grazing incidence, where no power crosses the
/// interface (`t` is 0 there and the power ratio's denominator too). Equal indices are no
/// interface and transmit everything.
pub fn dielectric_transmittance(cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    if mu1 == mu2 {
        return 1.0;
    }
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let Some(cos_t) = transmitted_cosine(cos_i, mu1, mu2) else {
        return 0.0;
    };
    if cos_i == 0.0 {
        return 0.0;
    }
    let t_s = 2.0 * mu1 * cos_i / (mu1 * cos_i + mu2 * cos_t);
    let t_p = 2.0 * mu1 * cos_i / (mu2 * cos_i + mu1 * cos_t);
    let power_ratio = (mu2 * cos_t) / (mu1 * cos_i);
    power_ratio * 0.5 * (t_s * t_s + t_p * t_p)
}

/// Schlick's approximation (Schlick 1994, "An Inexpensive BRDF Model for Physically-based
/// Rendering", Computer Graphics Forum 13(3)): `R = R0 + (1 - R0) (1 - cos)^5` with
/// `R0 = ((mu1 - mu2) / (mu1 + mu2))^2`.
///
/// Going into a lower index the curve is read at the transmitted angle, which the formula
/// needs to reach 1 at the critical angle rather than at grazing (as The Ray Tracer
/// Challenge, chapter 11, "Fresnel Effect", does); 1 under total internal reflection.
pub fn schlick_reflectance(cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let cosine = if mu1 > mu2 {
        match transmitted_cosine(cos_i, mu1, mu2) {
            Some(cos_t) => cos_t,
            None => return 1.0,
        }
    } else {
        cos_i
    };
    let r0 = crate::math::optics::normal_incidence_reflectance(mu1, mu2);
    r0 + (1.0 - r0) * (1.0 - cosine).powi(5)
}

/// A complex number, for the conductor's Fresnel equations only.
#[derive(Clone, Copy, Debug)]
struct Complex {
    re: f32,
    im: f32,
}

impl Complex {
    fn real(re: f32) -> Self {
        Self { re, im: 0.0 }
    }

    fn add(self, other: Self) -> Self {
        Self { re: self.re + other.re, im: self.im + other.im }
    }

    fn sub(self, other: Self) -> Self {
        Self { re: self.re - other.re, im: self.im - other.im }
    }

    fn mul(self, other: Self) -> Self {
        Self { re: self.re * other.re - self.im * other.im, im: self.re * other.im + self.im * other.re }
    }

    fn scale(self, factor: f32) -> Self {
        Self { re: self.re * factor, im: self.im * factor }
    }

    fn norm_squared(self) -> f32 {
        self.re * self.re + self.im * self.im
    }

    /// `1 / z = conj(z) / |z|^2`.
    fn reciprocal(self) -> Self {
        let norm = self.norm_squared();
        Self { re: self.re / norm, im: -self.im / norm }
    }

    /// The principal square root (real part >= 0). With `r = |z|`, the larger of the two
    /// parts is `sqrt((r + |re|) / 2)` and the smaller `|im| / (2 larger)`: the textbook
    /// `sqrt((r - |re|) / 2)` for the smaller cancels to noise when `im` is small, which is
    /// exactly a metal's `cos_t` (Press et al., Numerical Recipes, 3rd ed., section 5.5).
    fn sqrt(self) -> Self {
        let modulus = self.norm_squared().sqrt();
        let larger = (0.5 * (modulus + self.re.abs())).sqrt();
        if larger == 0.0 {
            return Self::real(0.0);
        }
        let smaller = self.im.abs() / (2.0 * larger);
        if self.re >= 0.0 {
            Self { re: larger, im: smaller.copysign(self.im) }
        } else {
            Self { re: smaller, im: larger.copysign(self.im) }
        }
    }
}

/// `|numerator|^2 / |denominator|^2`, the power in an amplitude ratio. The denominator is
/// zero only where there is no interface (index 1 + 0i at grazing), which reflects nothing.
fn power_ratio(numerator: Complex, denominator: Complex) -> f32 {
    let below = denominator.norm_squared();
    if below > 0.0 { numerator.norm_squared() / below } else { 0.0 }
}

/// Fraction of unpolarised light a conductor reflects, with the complex index of the
/// conductor relative to the outside, `eta + i k` (both already divided by the outside
/// medium's real index).
///
/// The same Fresnel equations as a dielectric's with the index complex (Born and Wolf,
/// Principles of Optics, 7th ed., section 14.2; pbrt-v4 section 9.3.6 writes them this way):
/// Snell's law gives the complex `sin_t^2 = sin_i^2 / eta^2` and `cos_t = sqrt(1 - sin_t^2)`,
/// then `r_s = (cos_i - eta cos_t) / (cos_i + eta cos_t)` and
/// `r_p = (eta cos_i - cos_t) / (eta cos_i + cos_t)`, and `R` is the mean of their squared
/// moduli. With `k = 0` it is the dielectric reflectance, total internal reflection included
/// (`cos_t` comes out imaginary and both moduli are 1).
pub fn conductor_reflectance(cos_incident: f32, eta: f32, k: f32) -> f32 {
    let cos_i = cos_incident.clamp(0.0, 1.0);
    let index = Complex { re: eta, im: k };
    let sin2_incident = (1.0 - cos_i * cos_i).max(0.0);
    let inverse_square = index.mul(index).reciprocal();
    let sin2_transmitted = inverse_square.scale(sin2_incident);
    let cos_t = Complex::real(1.0).sub(sin2_transmitted).sqrt();
    let cos_i = Complex::real(cos_i);
    let eta_cos_t = index.mul(cos_t);
    let eta_cos_i = index.mul(cos_i);
    let r_s = power_ratio(cos_i.sub(eta_cos_t), cos_i.add(eta_cos_t));
    let r_p = power_ratio(eta_cos_i.sub(cos_t), eta_cos_i.add(cos_t));
    0.5 * (r_s + r_p)
}

/// [`conductor_reflectance`] per channel, with the conductor's absolute `n` and `k` per
/// channel and the real index of the medium outside it.
pub fn conductor_reflectance_rgb(cos_incident: f32, n: Color, k: Color, outside_ior: f32) -> Color {
    let n = n.to_array();
    let k = k.to_array();
    Color::from_array(std::array::from_fn(|channel| {
        conductor_reflectance(cos_incident, n[channel] / outside_ior, k[channel] / outside_ior)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::Medium;
    use crate::math::optics::critical_angle;
    use proptest::prelude::*;

    /// Index pairs for the angle sweeps: both directions of common interfaces.
    const PAIRS: [(f32, f32); 8] = [
        (1.0, 1.5),
        (1.5, 1.0),
        (1.0, 2.417),
        (2.417, 1.0),
        (1.333, 1.5),
        (1.5, 1.333),
        (1.0003, 1.31),
        (1.76, 1.0003),
    ];

    fn expected_normal(n1: f32, n2: f32) -> f32 {
        ((n1 - n2) / (n1 + n2)).powi(2)
    }

    #[test]
    fn normal_incidence_matches_closed_form_for_every_medium() {
        for medium in Medium::ALL {
            let n = medium.ior();
            for (n1, n2) in [(1.0, n), (n, 1.0)] {
                let expected = expected_normal(n1, n2);
                let exact = dielectric_reflectance(1.0, n1, n2);
                assert!((exact - expected).abs() < 1e-6, "{}: {exact} vs {expected}", medium.name());
                assert!((schlick_reflectance(1.0, n1, n2) - expected).abs() < 1e-6);
                let [s, p] = dielectric_reflectance_polarised(1.0, n1, n2).unwrap();
                assert!((s - p).abs() < 1e-6, "s and p agree at normal incidence");
            }
        }
        // Glass in air by hand: (0.5 / 2.5)^2 = 0.04.
        assert!((dielectric_reflectance(1.0, 1.0, 1.5) - 0.04).abs() < 1e-7);
    }

    #[test]
    fn p_reflectance_vanishes_at_brewster_angle() {
        for (n1, n2) in PAIRS {
            let brewster = (n2 / n1).atan();
            let [s, p] = dielectric_reflectance_polarised(brewster.cos(), n1, n2).unwrap();
            assert!(p.abs() < 1e-6, "{n1} -> {n2}: R_p = {p}");
            assert!(s > 0.01, "R_s stays positive there");
        }
    }

    #[test]
    fn reflectance_and_transmittance_sum_to_one() {
        for (n1, n2) in PAIRS {
            for step in 0..10 {
                let angle = step as f32 / 10.0 * std::f32::consts::FRAC_PI_2;
                let cos_i = angle.cos();
                let sum = dielectric_reflectance(cos_i, n1, n2) + dielectric_transmittance(cos_i, n1, n2);
                assert!((sum - 1.0).abs() < 1e-5, "{n1} -> {n2} at {angle}: {sum}");
            }
        }
        // Glass in air at normal incidence by hand: T = 1.5 * (2 / 2.5)^2 = 0.96.
        assert!((dielectric_transmittance(1.0, 1.0, 1.5) - 0.96).abs() < 1e-6);
    }

    #[test]
    fn total_internal_reflection_beyond_the_critical_angle() {
        for (n1, n2) in PAIRS.into_iter().filter(|(n1, n2)| n1 > n2) {
            let critical = critical_angle(n1, n2).unwrap();
            for step in 1..=10 {
                let angle = critical + (std::f32::consts::FRAC_PI_2 - critical) * step as f32 / 10.0;
                let cos_i = angle.cos();
                assert_eq!(dielectric_reflectance(cos_i, n1, n2), 1.0);
                assert_eq!(dielectric_reflectance_polarised(cos_i, n1, n2), None);
                assert_eq!(dielectric_transmittance(cos_i, n1, n2), 0.0);
                assert_eq!(schlick_reflectance(cos_i, n1, n2), 1.0);
                let as_conductor = conductor_reflectance(cos_i, n2 / n1, 0.0);
                assert!((as_conductor - 1.0).abs() < 1e-5, "{as_conductor}");
            }
            // Just inside the critical angle some light still crosses.
            let cos_i = (critical * 0.99).cos();
            assert!(dielectric_reflectance(cos_i, n1, n2) < 1.0);
        }
    }

    #[test]
    fn reflectance_rises_monotonically_to_one_at_grazing() {
        for (n1, n2) in PAIRS.into_iter().filter(|(n1, n2)| n1 < n2) {
            let mut previous = 0.0;
            for step in 0..=900 {
                let angle = step as f32 / 900.0 * std::f32::consts::FRAC_PI_2;
                let reflectance = dielectric_reflectance(angle.cos(), n1, n2);
                assert!(reflectance >= previous - 1e-6, "{n1} -> {n2} at {angle}");
                previous = reflectance;
            }
            assert_eq!(dielectric_reflectance(0.0, n1, n2), 1.0);
            assert_eq!(dielectric_transmittance(0.0, n1, n2), 0.0);
        }
    }

    #[test]
    fn conductor_at_normal_incidence_matches_closed_form() {
        for (n, k) in [(0.18f32, 3.4f32), (1.43, 7.51), (3.15, 3.31), (0.05, 4.25), (2.0, 0.5)] {
            let expected = ((n - 1.0).powi(2) + k * k) / ((n + 1.0).powi(2) + k * k);
            let exact = conductor_reflectance(1.0, n, k);
            assert!((exact - expected).abs() < 1e-6, "{n} + {k}i: {exact} vs {expected}");
        }
    }

    /// The conductor's reflectance in real arithmetic, a second derivation to check the
    /// complex one against: with `a^2 + b^2 = sqrt((eta^2 - k^2 - sin^2)^2 + 4 eta^2 k^2)` and
    /// `a^2 = (a^2 + b^2 + eta^2 - k^2 - sin^2) / 2`,
    /// `R_s = (a^2 + b^2 - 2 a cos + cos^2) / (a^2 + b^2 + 2 a cos + cos^2)` and
    /// `R_p = R_s (cos^2 (a^2 + b^2) - 2 a cos sin^2 + sin^4) / (cos^2 (a^2 + b^2) + 2 a cos sin^2 + sin^4)`
    /// (Born and Wolf, section 14.2, with the tangent multiplied through by `cos^2`).
    fn conductor_by_real_parts(cos_i: f64, eta: f64, k: f64) -> f64 {
        let sin2 = 1.0 - cos_i * cos_i;
        let t = eta * eta - k * k - sin2;
        let a2_plus_b2 = (t * t + 4.0 * eta * eta * k * k).sqrt();
        let a = (0.5 * (a2_plus_b2 + t)).sqrt();
        let cos2 = cos_i * cos_i;
        let r_s = (a2_plus_b2 - 2.0 * a * cos_i + cos2) / (a2_plus_b2 + 2.0 * a * cos_i + cos2);
        let r_p = r_s * (cos2 * a2_plus_b2 - 2.0 * a * cos_i * sin2 + sin2 * sin2)
            / (cos2 * a2_plus_b2 + 2.0 * a * cos_i * sin2 + sin2 * sin2);
        0.5 * (r_s + r_p)
    }

    #[test]
    fn conductor_matches_the_real_arithmetic_form_at_every_angle() {
        for (eta, k) in [(0.1884f32, 3.4034f32), (1.4303, 7.5081), (3.1452, 3.3124), (0.0569, 4.2543)] {
            for step in 0..=10 {
                let cos_i = step as f32 / 10.0;
                let exact = conductor_reflectance(cos_i, eta, k);
                let expected = conductor_by_real_parts(f64::from(cos_i), f64::from(eta), f64::from(k));
                assert!(
                    (f64::from(exact) - expected).abs() < 1e-6,
                    "{eta} + {k}i at cos {cos_i}: {exact} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn conductor_reaches_one_at_grazing() {
        assert!((conductor_reflectance(0.0, 0.18, 3.4) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn conductor_rgb_divides_by_the_outside_index() {
        let n = Color::new(0.2, 1.0, 1.3);
        let k = Color::new(3.4, 2.2, 1.9);
        let in_water = conductor_reflectance_rgb(0.7, n, k, 1.333);
        let by_hand = conductor_reflectance(0.7, 1.0 / 1.333, 2.2 / 1.333);
        assert_eq!(in_water.green(), by_hand);
        let in_vacuum = conductor_reflectance_rgb(0.7, n, k, 1.0);
        assert_eq!(in_vacuum.red(), conductor_reflectance(0.7, 0.2, 3.4));
    }

    #[test]
    fn schlick_is_close_to_exact_for_glass() {
        for degrees in 0..=60 {
            let cos_i = (degrees as f32).to_radians().cos();
            let outside_in = schlick_reflectance(cos_i, 1.0, 1.5) - dielectric_reflectance(cos_i, 1.0, 1.5);
            assert!(outside_in.abs() < 0.02, "into glass at {degrees} degrees: {outside_in}");
        }
        for degrees in 0..=30 {
            let cos_i = (degrees as f32).to_radians().cos();
            let inside_out = schlick_reflectance(cos_i, 1.5, 1.0) - dielectric_reflectance(cos_i, 1.5, 1.0);
            assert!(inside_out.abs() < 0.02, "out of glass at {degrees} degrees: {inside_out}");
        }
    }

    #[test]
    fn equal_indices_are_no_interface() {
        for cos_i in [0.0, 0.3, 1.0] {
            assert_eq!(dielectric_reflectance(cos_i, 1.5, 1.5), 0.0);
            assert_eq!(dielectric_transmittance(cos_i, 1.5, 1.5), 1.0);
            assert!(conductor_reflectance(cos_i, 1.0, 0.0) < 1e-6);
        }
    }

    proptest! {
        // 1e-4, not 1e-6: just inside the critical angle R rises with infinite slope in
        // cos_t, so the two derivations' different f32 rounding of sin_t^2 shows there.
        #[test]
        fn conductor_without_absorption_is_the_dielectric(
            cos_i in 0.0f32..=1.0,
            n1 in 1.0f32..2.5,
            n2 in 1.0f32..2.5,
        ) {
            let dielectric = dielectric_reflectance(cos_i, n1, n2);
            let conductor = conductor_reflectance(cos_i, n2 / n1, 0.0);
            prop_assert!((dielectric - conductor).abs() < 1e-4, "{} vs {}", dielectric, conductor);
        }

        #[test]
        fn energy_is_conserved(cos_i in 0.0f32..=1.0, n1 in 1.0f32..2.5, n2 in 1.0f32..2.5) {
            let sum = dielectric_reflectance(cos_i, n1, n2) + dielectric_transmittance(cos_i, n1, n2);
            prop_assert!((sum - 1.0).abs() < 1e-4, "{}", sum);
        }

        #[test]
        fn reflectances_stay_in_unit_range(
            cos_i in -2.0f32..2.0,
            n1 in 1.0f32..3.0,
            n2 in 1.0f32..3.0,
            k in 0.0f32..10.0,
        ) {
            for value in [
                dielectric_reflectance(cos_i, n1, n2),
                dielectric_transmittance(cos_i, n1, n2),
                schlick_reflectance(cos_i, n1, n2),
                conductor_reflectance(cos_i, n2, k),
            ] {
                prop_assert!((0.0..=1.0 + 1e-5).contains(&value), "{}", value);
            }
        }
    }
}
