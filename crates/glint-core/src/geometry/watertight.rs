//! The watertight ray-triangle test of Woop, Benthin and Wald, "Watertight Ray/Triangle
//! Intersection" (Journal of Computer Graphics Techniques 2(1), 2013), with pbrt-v4's
//! conservative bound on `t` (section 6.8.7).
//!
//! The triangle is sheared into a space where the ray is the +z axis from the origin, and
//! 2D edge functions decide inside or outside, so a ray through an edge shared by two
//! triangles hits exactly one of them: no ray slips through a closed mesh. A hit counts only
//! if `t` is beyond the bound on its own rounding error, which keeps a ray spawned from a
//! triangle off it, even on thin slivers.

use super::triangle_blocks::TriangleBlock;
use crate::math::float::gamma;
use crate::math::{Ray, Vec3A};
use glam::Vec4;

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
        // An array: indexing a glam vector by a run-time axis is a jump table.
        let d = d.to_array();
        Self { origin: ray.origin, kz, shear_x: -d[kx] / d[kz], shear_y: -d[ky] / d[kz], shear_z: 1.0 / d[kz] }
    }

    /// The axis that becomes z: callers that test many triangles pick the matching
    /// [`WatertightRay::intersect_axes`] once (`kz` 0: `<1, 2, 0>`, 1: `<2, 0, 1>`, 2: `<0, 1, 2>`).
    #[inline]
    pub fn z_axis(&self) -> usize {
        self.kz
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

    /// [`WatertightRay::intersect`] with the axes of [`WatertightRay::z_axis`] as constants.
    #[inline]
    pub fn intersect_axes<const KX: usize, const KY: usize, const KZ: usize>(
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

    /// The lanes of `block` whose triangle [`WatertightRay::intersect_axes`] may hit with
    /// `t < t_max`, a bit each: the test's rejections (edge functions of mixed sign, a zero
    /// determinant, `t` outside `(0, t_max)`) on four triangles at once.
    ///
    /// They are the same f32 operations in the same order (Rust never fuses a multiply and an
    /// add), so every lane rejected here is rejected by the scalar test too, which a lower
    /// `t_max` only makes stricter. A lane with an edge function exactly zero is kept: the
    /// scalar test decides it in f64. The lanes kept still take the scalar test, which also
    /// bounds the error of `t`; they are few, since most triangles a ray meets lie beside it.
    #[inline]
    pub fn candidates<const KX: usize, const KY: usize, const KZ: usize>(
        &self,
        block: &TriangleBlock,
        t_max: f32,
    ) -> u32 {
        let origin = self.origin.to_array();
        let (ox, oy, oz) = (Vec4::splat(origin[KX]), Vec4::splat(origin[KY]), Vec4::splat(origin[KZ]));
        let (sx, sy, sz) = (Vec4::splat(self.shear_x), Vec4::splat(self.shear_y), Vec4::splat(self.shear_z));
        let relative = |corner: &[Vec4; 3]| {
            let (qx, qy, qz) = (corner[KX] - ox, corner[KY] - oy, corner[KZ] - oz);
            (qx + sx * qz, qy + sy * qz, qz * sz)
        };
        let (a, b, c) = (relative(&block.corner[0]), relative(&block.corner[1]), relative(&block.corner[2]));
        let e0 = b.0 * c.1 - b.1 * c.0;
        let e1 = c.0 * a.1 - c.1 * a.0;
        let e2 = a.0 * b.1 - a.1 * b.0;
        let zero = Vec4::ZERO;
        let on_edge = e0.cmpeq(zero) | e1.cmpeq(zero) | e2.cmpeq(zero);
        let mixed =
            (e0.cmplt(zero) | e1.cmplt(zero) | e2.cmplt(zero)) & (e0.cmpgt(zero) | e1.cmpgt(zero) | e2.cmpgt(zero));
        let determinant = e0 + e1 + e2;
        let t_scaled = e0 * a.2 + e1 * b.2 + e2 * c.2;
        let bound = Vec4::splat(t_max) * determinant;
        let outside_negative = determinant.cmplt(zero) & (t_scaled.cmpge(zero) | t_scaled.cmplt(bound));
        let outside_positive = determinant.cmpgt(zero) & (t_scaled.cmple(zero) | t_scaled.cmpgt(bound));
        let rejected = mixed | determinant.cmpeq(zero) | outside_negative | outside_positive;
        (on_edge | !rejected).bitmask()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::triangle_blocks::TriangleBlocks;
    use proptest::prelude::*;

    /// The scalar test's verdict on each lane, with the axes `ray` picks.
    fn scalar_hits(ray: &WatertightRay, corners: &[[Vec3A; 3]], t_max: f32) -> Vec<bool> {
        corners
            .iter()
            .map(|[p0, p1, p2]| match ray.z_axis() {
                0 => ray.intersect_axes::<1, 2, 0>(*p0, *p1, *p2, t_max),
                1 => ray.intersect_axes::<2, 0, 1>(*p0, *p1, *p2, t_max),
                _ => ray.intersect_axes::<0, 1, 2>(*p0, *p1, *p2, t_max),
            })
            .map(|hit| hit.is_some())
            .collect()
    }

    fn screened(ray: &WatertightRay, blocks: &TriangleBlocks, t_max: f32) -> u32 {
        match ray.z_axis() {
            0 => ray.candidates::<1, 2, 0>(blocks.block(0), t_max),
            1 => ray.candidates::<2, 0, 1>(blocks.block(0), t_max),
            _ => ray.candidates::<0, 1, 2>(blocks.block(0), t_max),
        }
    }

    /// Small integers, so corners often sit exactly on the ray or share edges with it.
    fn coordinate() -> impl Strategy<Value = f32> {
        prop_oneof![(-4i32..=4).prop_map(|v| v as f32 * 0.5), -4.0f32..4.0]
    }

    fn point() -> impl Strategy<Value = [f32; 3]> {
        [coordinate(), coordinate(), coordinate()]
    }

    proptest! {
        /// The four-lane screen never rejects a triangle the scalar test hits.
        #[test]
        fn the_screen_keeps_every_triangle_the_exact_test_hits(
            triangles in proptest::collection::vec([point(), point(), point()], 4),
            origin in point(),
            direction in point(),
            t_max in prop_oneof![Just(f32::INFINITY), 0.5f32..20.0],
        ) {
            let direction = Vec3A::from_array(direction);
            prop_assume!(direction.length_squared() > 0.0);
            let ray = WatertightRay::new(&Ray::new(Vec3A::from_array(origin), direction));
            let corners: Vec<[Vec3A; 3]> = triangles.iter().map(|t| t.map(Vec3A::from_array)).collect();
            let blocks = TriangleBlocks::new(triangles.into_iter());
            let kept = screened(&ray, &blocks, t_max);
            for (lane, hit) in scalar_hits(&ray, &corners, t_max).into_iter().enumerate() {
                prop_assert!(!hit || kept & (1 << lane) != 0, "lane {} hit but screened out", lane);
            }
        }
    }

    #[test]
    fn the_screen_rejects_triangles_beside_behind_and_beyond_the_ray() {
        let ray = WatertightRay::new(&Ray::new(Vec3A::ZERO, Vec3A::Z));
        let at = |x: f32, z: f32| [[x - 1.0, -1.0, z], [x + 1.0, -1.0, z], [x, 1.0, z]];
        // In front, beside, behind, beyond t_max = 10.
        let blocks = TriangleBlocks::new([at(0.0, 5.0), at(5.0, 5.0), at(0.0, -5.0), at(0.0, 15.0)].into_iter());
        assert_eq!(screened(&ray, &blocks, 10.0), 0b0001);
        assert_eq!(screened(&ray, &blocks, f32::INFINITY), 0b1001);
    }
}
