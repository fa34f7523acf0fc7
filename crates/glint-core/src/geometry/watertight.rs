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
    /// `|d[kx]|` and `|d[ky]|`: the shear adds `d[kx] z'` to a corner's x', whose rounding
    /// the bound on `t` carries.
    direction_x_abs: f32,
    direction_y_abs: f32,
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
        Self {
            origin: ray.origin,
            kz,
            shear_x: -d[kx] / d[kz],
            shear_y: -d[ky] / d[kz],
            shear_z: 1.0 / d[kz],
            direction_x_abs: d[kx].abs(),
            direction_y_abs: d[ky].abs(),
        }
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
        // pbrt-v4 (section 6.8.7) bounds the error of t and accepts only hits beyond it,
        // which keeps a spawned ray off the triangle it leaves. Two changes make the bound
        // tighter and keep it a bound:
        // - pbrt takes each quantity's maximum over the triangle. Here each term keeps its
        //   own vertices' values, the same derivation without the maxima: the error of edge
        //   function i comes from the two corners it is made of and is weighted by the third
        //   corner's z.
        // - pbrt bounds the sheared term S_x z of x' = x + S_x z by |z'| = |z / d[kz]|,
        //   which assumes |d[kz]| <= 1. The term is -d[kx] z', so its rounding is bounded by
        //   |d[kx]| |z'| for any length: tighter for the short directions of a ray mapped
        //   into a scaled-up object, and still a bound for the long ones of a scaled-down one.
        // With pbrt's bound, a ray into a thin convex solid near an edge had its way out, on
        // the tall facet beside it, rejected as rounding at a thousandth of the facet's length.
        let (x, y, z) =
            (Vec3A::new(a.x, b.x, c.x).abs(), Vec3A::new(a.y, b.y, c.y).abs(), Vec3A::new(a.z, b.z, c.z).abs());
        let of_edges = |v: Vec3A| Vec3A::new(v.y, v.z, v.x).max(Vec3A::new(v.z, v.x, v.y));
        let delta_x = gamma(5) * of_edges(x + self.direction_x_abs * z);
        let delta_y = gamma(5) * of_edges(y + self.direction_y_abs * z);
        let (edge_x, edge_y) = (of_edges(x), of_edges(y));
        let delta_e = 2.0 * (gamma(2) * edge_x * edge_y + delta_y * edge_x + delta_x * edge_y);
        let e = Vec3A::new(e0, e1, e2).abs();
        // Each term e_i z_i: the product's and the sum's rounding (gamma(3)), the edge
        // function's error, and z's own (gamma(3) |z|).
        let delta_t = ((2.0 * gamma(3)) * e * z + delta_e * z).element_sum() * inverse.abs();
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

    /// The exact parameter of the triangle's plane along the ray, in f64: the inputs are f32,
    /// so their differences and products are exact or nearly so.
    fn plane_t(corners: [Vec3A; 3], origin: Vec3A, direction: Vec3A) -> f64 {
        let wide = |v: Vec3A| glam::DVec3::new(v.x.into(), v.y.into(), v.z.into());
        let [p0, p1, p2] = corners.map(wide);
        let normal = (p1 - p0).cross(p2 - p0);
        normal.dot(p0 - wide(origin)) / normal.dot(wide(direction))
    }

    proptest! {
        /// The bound on t stays a bound: every hit reported lies truly in front of the ray,
        /// for rays that start within rounding of the triangle's plane (as spawned rays do)
        /// with directions from a thousandth to a thousand long (as rays mapped into scaled
        /// objects are).
        #[test]
        fn every_hit_reported_is_truly_in_front_of_the_ray(
            corners in [point(), point(), point()],
            weights in (0.0f32..1.0, 0.0f32..1.0),
            offset in -64i32..64,
            direction in point(),
            length_exponent in -10i32..10,
        ) {
            let corners = corners.map(Vec3A::from_array);
            let normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
            prop_assume!(normal.length() > 1e-3);
            let (u, v) = if weights.0 + weights.1 > 1.0 { (1.0 - weights.0, 1.0 - weights.1) } else { weights };
            let on_plane = corners[0] + (corners[1] - corners[0]) * u + (corners[2] - corners[0]) * v;
            let origin = on_plane + normal.normalize() * (offset as f32 * 1e-7 * on_plane.abs().max_element().max(1.0));
            let direction = Vec3A::from_array(direction) * 2f32.powi(length_exponent);
            prop_assume!(direction.length_squared() > 0.0);
            let exact = plane_t(corners, origin, direction);
            let reported = WatertightRay::new(&Ray::new(origin, direction)).intersect(corners[0], corners[1], corners[2], f32::INFINITY);
            if let Some((t, _, _)) = reported {
                prop_assert!(exact > 0.0, "a hit at t = {} reported, exactly at {}", t, exact);
            }
        }
    }

    /// A tall facet seen almost edge-on, met just past the ray's origin by a ray a tenth
    /// long (a ray mapped into an object scaled ten times): pbrt-v4's bound, which takes the
    /// far corner's z (210 along the ray) into every term, put this hit at t = 0.026 within
    /// its own rounding (the bound was 0.22); the bound term by term does not.
    #[test]
    fn a_near_hit_on_a_tall_oblique_facet_is_found() {
        let near = 0.0026f32;
        // The plane z = near - 30 y, crossed by the ray up the z axis at y = 0.
        let corners =
            [Vec3A::new(-0.2, -0.1, near + 3.0), Vec3A::new(0.2, -0.1, near + 3.0), Vec3A::new(0.0, 0.7, near - 21.0)];
        let ray = WatertightRay::new(&Ray::new(Vec3A::ZERO, Vec3A::Z * 0.1));
        let (t, _, _) = ray.intersect(corners[0], corners[1], corners[2], f32::INFINITY).expect("crossed at t = 0.026");
        assert!((t - near / 0.1).abs() < 1e-4, "t = {t}");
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
