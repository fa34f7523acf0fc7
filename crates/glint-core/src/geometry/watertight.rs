//! The watertight ray-triangle test of Woop, Benthin and Wald, "Watertight Ray/Triangle
//! Intersection" (Journal of Computer Graphics Techniques 2(1), 2013), with pbrt-v4's
//! conservative bound on `t` (section 6.8.7).
//!
//! The triangle is sheared into a space where the ray is the +z axis from the origin, and
//! 2D edge functions decide inside or outside, so a ray through an edge shared by two
//! triangles hits exactly one of them: no ray slips through a closed mesh. A hit counts only
//! if `t` is beyond the bound on its own rounding error, which keeps a ray spawned from a
//! triangle off it, even on thin slivers.

use crate::math::float::gamma;
use crate::math::{Ray, Vec3A};

/// What the test needs of a ray, computed once for all the triangles it meets.
#[derive(Clone, Copy, Debug)]
pub struct WatertightRay {
    origin: Vec3A,
    /// The axis of the largest direction component becomes z; x and y follow it cyclically.
    kz: usize,
    shear_x: f32,
    shear_y: f32,
    shear_z: f32,
}

impl WatertightRay {
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        let d = ray.direction;
        let kz = d.abs().max_position();
        let kx = (kz + 1) % 3;
        let ky = (kx + 1) % 3;
        Self { origin: ray.origin, kz, shear_x: -d[kx] / d[kz], shear_y: -d[ky] / d[kz], shear_z: 1.0 / d[kz] }
    }

    /// `(t, b1, b2)` for a hit with `0 < t < t_max`: the ray parameter and the barycentric
    /// weights of `p1` and `p2`.
    #[inline]
    pub fn intersect(&self, p0: Vec3A, p1: Vec3A, p2: Vec3A, t_max: f32) -> Option<(f32, f32, f32)> {
        // The axis permutation is the same for every triangle a ray meets; with the axes as
        // constants each component access is direct, not a run-time index.
        match self.kz {
            0 => self.intersect_axes::<1, 2, 0>(p0, p1, p2, t_max),
            1 => self.intersect_axes::<2, 0, 1>(p0, p1, p2, t_max),
            _ => self.intersect_axes::<0, 1, 2>(p0, p1, p2, t_max),
        }
    }

    #[inline]
    fn intersect_axes<const KX: usize, const KY: usize, const KZ: usize>(
        &self,
        p0: Vec3A,
        p1: Vec3A,
        p2: Vec3A,
        t_max: f32,
    ) -> Option<(f32, f32, f32)> {
        let relative = |p: Vec3A| {
            let q = (p - self.origin).to_array();
            Vec3A::new(q[KX] + self.shear_x * q[KZ], q[KY] + self.shear_y * q[KZ], q[KZ] * self.shear_z)
        };
        let (a, b, c) = (relative(p0), relative(p1), relative(p2));
        let mut e0 = b.x * c.y - b.y * c.x;
        let mut e1 = c.x * a.y - c.y * a.x;
        let mut e2 = a.x * b.y - a.y * b.x;
        // Exactly on an edge in f32: decide in f64, so a shared edge is never missed by both.
        if e0 == 0.0 || e1 == 0.0 || e2 == 0.0 {
            let product =
                |p: f32, q: f32, r: f32, s: f32| (f64::from(p) * f64::from(q) - f64::from(r) * f64::from(s)) as f32;
            e0 = product(b.x, c.y, b.y, c.x);
            e1 = product(c.x, a.y, c.y, a.x);
            e2 = product(a.x, b.y, a.y, b.x);
        }
        if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) {
            return None;
        }
        let determinant = e0 + e1 + e2;
        if determinant == 0.0 {
            return None;
        }
        let t_scaled = e0 * a.z + e1 * b.z + e2 * c.z;
        if determinant < 0.0 && (t_scaled >= 0.0 || t_scaled < t_max * determinant) {
            return None;
        }
        if determinant > 0.0 && (t_scaled <= 0.0 || t_scaled > t_max * determinant) {
            return None;
        }
        let inverse = 1.0 / determinant;
        let t = t_scaled * inverse;
        // pbrt-v4: bound the error of t, and accept only hits beyond it.
        let max_z = Vec3A::new(a.z, b.z, c.z).abs().max_element();
        let max_x = Vec3A::new(a.x, b.x, c.x).abs().max_element();
        let max_y = Vec3A::new(a.y, b.y, c.y).abs().max_element();
        let delta_z = gamma(3) * max_z;
        let delta_x = gamma(5) * (max_x + max_z);
        let delta_y = gamma(5) * (max_y + max_z);
        let delta_e = 2.0 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
        let max_e = Vec3A::new(e0, e1, e2).abs().max_element();
        let delta_t = 3.0 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * inverse.abs();
        if t <= delta_t || t >= t_max {
            return None;
        }
        Some((t, e1 * inverse, e2 * inverse))
    }
}
