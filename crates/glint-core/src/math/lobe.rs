//! The glossy lobe: a Phong lobe `cos^e` about the mirror (or refracted) direction, as Cook,
//! Porter and Carpenter's distributed ray tracing (SIGGRAPH 1984) spreads a reflected ray,
//! sampled exactly by inverting its distribution.
//!
//! **Why Phong and not GGX.** glint's secondary rays are the seed's: a reflected ray weighted
//! by the material's fixed reflective coefficient, a refracted one by its transparency (each
//! times Fresnel's weight where that is on). A glossy surface keeps that model and spreads the
//! one ray into `N`, each weighted `1/N` of the coefficient, as POV-Ray's blurred reflection
//! does, so roughness 0 is the mirror exactly and the coefficients keep their meaning. GGX
//! (Walter et al. 2007) is a microfacet BRDF: its samples need the BRDF over the pdf, a
//! shadowing term and a Fresnel weight per microfacet, an estimator of radiance that a
//! Whitted tracer's coefficients do not define. The Phong lobe is a distribution of
//! directions only, which is what a fixed-weight tracer needs.
//!
//! **Roughness to exponent.** `e = 2 / r^2 - 2`, the Phong exponent that matches a Beckmann
//! distribution of roughness `r` (Walter et al. 2007, "Microfacet models for refraction
//! through rough surfaces", EGSR, section 5.2: `alpha_p = 2 alpha_b^-2 - 2`).
//! Roughness 1 is `e = 0`, directions uniform over the hemisphere about the axis; roughness
//! towards 0 makes the lobe a spike.

use glam::Vec3A;

/// A Phong lobe `cos^e(theta)` about an axis: its directions' density over the solid angle is
/// `(e + 1) / (2 pi) cos^e(theta)` on the hemisphere about the axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhongLobe {
    pub exponent: f32,
}

impl PhongLobe {
    /// The lobe of roughness `roughness` in `(0, 1]`: `e = 2 / r^2 - 2` (module doc).
    #[inline]
    pub fn from_roughness(roughness: f32) -> Self {
        Self { exponent: (2.0 / (roughness * roughness) - 2.0).max(0.0) }
    }

    /// The mean of `cos(theta)` over the lobe, `(e + 1) / (e + 2)`: the integral of
    /// `(e + 1) c^(e + 1)` over `c` in `[0, 1]`.
    pub fn mean_cosine(self) -> f64 {
        let e = f64::from(self.exponent);
        (e + 1.0) / (e + 2.0)
    }

    /// The variance of `cos(theta)`: `E[c^2] - E[c]^2` with `E[c^2] = (e + 1) / (e + 3)`.
    pub fn cosine_variance(self) -> f64 {
        let e = f64::from(self.exponent);
        (e + 1.0) / (e + 3.0) - self.mean_cosine().powi(2)
    }

    /// The spread on a plane at distance 1 across the axis, along one direction in it: the
    /// standard deviation of `tan(theta) cos(phi)`, `sqrt(1 / (e - 1))` for `e > 1`
    /// (`E[tan^2] = (e + 1) (1 / (e - 1) - 1 / (e + 1)) = 2 / (e - 1)`, `E[cos^2 phi] = 1/2`).
    pub fn spread_on_a_plane(self) -> f64 {
        (1.0 / (f64::from(self.exponent) - 1.0)).sqrt()
    }

    /// The direction of numbers `[u0, u1]` in `[0, 1)^2` about the unit `axis`: by the
    /// inverse of the lobe's distribution, `cos(theta) = (1 - u0)^(1 / (e + 1))` (the
    /// distribution of `c` is `c^(e + 1)`; `1 - u0` keeps `u0 = 0` off the rim) and
    /// `phi = 2 pi u1`. A unit vector.
    #[inline]
    pub fn sample(self, axis: Vec3A, [u0, u1]: [f32; 2]) -> Vec3A {
        let cos_theta = (1.0 - u0).powf(1.0 / (self.exponent + 1.0));
        let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
        let (sin_phi, cos_phi) = (std::f32::consts::TAU * u1).sin_cos();
        let (across, up) = axis.any_orthonormal_pair();
        (axis * cos_theta + (across * cos_phi + up * sin_phi) * sin_theta).normalize()
    }
}

/// Sample `index` of `count`'s numbers, stratified: where `count` is a square `m^2`, the
/// cell `(index mod m, index / m)` of an `m x m` grid, jittered by `jitter`; otherwise one of
/// `count` strata of the first number, the second free. Either way each stratum has measure
/// `1 / count` and one sample, so the mean over the samples is unbiased.
#[inline]
pub fn stratified(index: u32, count: u32, [j0, j1]: [f32; 2]) -> [f32; 2] {
    let side = (count as f32).sqrt() as u32;
    if side * side == count {
        let scale = 1.0 / side as f32;
        [((index % side) as f32 + j0) * scale, ((index / side) as f32 + j1) * scale]
    } else {
        [(index as f32 + j0) / count as f32, j1]
    }
    .map(|u| u.min(1.0 - f32::EPSILON / 2.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roughness_maps_to_the_beckmann_matched_exponent() {
        assert_eq!(PhongLobe::from_roughness(1.0).exponent, 0.0);
        assert_eq!(PhongLobe::from_roughness(0.5).exponent, 6.0);
        assert!((PhongLobe::from_roughness(0.1).exponent - 198.0).abs() < 1e-3);
    }

    #[test]
    fn the_grid_covers_every_cell_once() {
        let mut cells: Vec<(u32, u32)> = (0..16)
            .map(|index| {
                let [u, v] = stratified(index, 16, [0.5, 0.5]);
                ((u * 4.0) as u32, (v * 4.0) as u32)
            })
            .collect();
        cells.sort();
        cells.dedup();
        assert_eq!(cells.len(), 16);
        assert_eq!(stratified(5, 16, [0.0, 0.0]), [0.25, 0.25]);
        assert_eq!(stratified(2, 3, [0.5, 0.25]), [2.5 / 3.0, 0.25]);
    }

    #[test]
    fn a_sample_of_the_centre_is_the_axis_tilted_by_the_inverse_cdf() {
        let axis = Vec3A::new(0.0, 0.6, 0.8);
        let lobe = PhongLobe::from_roughness(0.5);
        let direction = lobe.sample(axis, [0.75, 0.3]);
        // cos theta = 0.25^(1/7)
        assert!((direction.dot(axis) - 0.25_f32.powf(1.0 / 7.0)).abs() < 1e-6);
        assert!((direction.length() - 1.0).abs() < 1e-6);
    }
}
