//! Reflection and refraction as the seed writes them, with `I` the unit incoming ray
//! direction and `N` the unit normal facing the incoming ray (`I . N <= 0`). Inside an
//! object the caller flips the normal first (seed: "reverse the sign of the normal").

use glam::Vec3A;

/// Mirror direction, seed: `R = I - 2 (I . N) N`.
#[inline]
pub fn reflect(incident: Vec3A, normal: Vec3A) -> Vec3A {
    incident - 2.0 * incident.dot(normal) * normal
}

/// Transmitted direction by Snell's law, seed: `T = mu I - (mu (I . N) + cos phi) N` with
/// `mu = mu1 / mu2` and `cos phi = sqrt(1 - mu^2 (1 - (I . N)^2))`.
///
/// Returns `None` for total internal reflection: the radicand is negative, `cos phi` is
/// imaginary, and the seed says not to spawn a refracted ray. Always inlined: out of line it
/// cost whitted 0.4 % of its instructions (callgrind).
#[inline(always)]
pub fn refract(incident: Vec3A, normal: Vec3A, mu: f32) -> Option<Vec3A> {
    let i_dot_n = incident.dot(normal);
    let radicand = 1.0 - mu * mu * (1.0 - i_dot_n * i_dot_n);
    if radicand < 0.0 {
        return None;
    }
    let cos_phi = radicand.sqrt();
    Some(mu * incident - (mu * i_dot_n + cos_phi) * normal)
}

/// The critical angle in radians, seed: `theta_c = asin(mu2 / mu1)`. Only light going into
/// a medium with a lower index has one.
pub fn critical_angle(mu1: f32, mu2: f32) -> Option<f32> {
    (mu2 < mu1).then(|| (mu2 / mu1).asin())
}

/// Fraction of light reflected at normal incidence between indices `n1` and `n2`,
/// `R0 = ((n1 - n2) / (n1 + n2))^2` (Fresnel; Hecht, Optics, section 4.6.2). The ready
/// materials use it for their reflective coefficient.
pub fn normal_incidence_reflectance(n1: f32, n2: f32) -> f32 {
    let r = (n1 - n2) / (n1 + n2);
    r * r
}
