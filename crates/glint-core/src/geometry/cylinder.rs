use super::{Candidate, Intersect, LocalHit, around_y, round_face_uv};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;
use wide::f32x4;

/// A cylinder around the object-space y axis, from `y = bottom` to `y = top`; a transform
/// places it (glint's scenes give its start and end points, so `bottom` is 0 there). Capped,
/// it is closed; open, it is a tube. Either end may be infinite (The Ray Tracer Challenge's
/// default cylinder is infinite both ways), and an infinite end has no cap.
#[derive(Clone, Debug, PartialEq)]
pub struct Cylinder {
    pub radius: f32,
    pub bottom: f32,
    pub top: f32,
    pub capped: bool,
}

/// Candidate parts.
const SIDE: u32 = 0;
const BOTTOM: u32 = 1;
const TOP: u32 = 2;

impl Cylinder {
    /// Every hit: the side's two in slots 0 and 1, the bottom cap's in slot 2 and the top's in
    /// slot 3, each slot's distance in a lane and the slots that hold a hit as bits of a mask.
    ///
    /// The four divisions go in one vector division, and the side's height tests and the
    /// caps' circle tests on the four lanes at once. Each lane does what the scalar code
    /// ([`Cylinder::hits_one_by_one`], kept as the tests' reference) does for its slot, in
    /// the same order, so every distance and every decision is the same bit for bit, and the
    /// hits are visited in the same order (the test `the_lanes_find_what_the_slots_found`).
    /// Every ray into a cylinder's bounds pays for this test, as glass-stack's tumbler, a CSG
    /// of two cylinders, shows (docs/performance.md).
    #[inline]
    fn hits(&self, ray: &Ray) -> FourHits {
        let (o, d) = (ray.origin, ray.direction);
        let radius_squared = self.radius * self.radius;
        // The side's two roots as numerator over denominator, q / a and c / q (Numerical
        // Recipes' stable form, as math::roots::quadratic computes them), or -b / a twice
        // where q is zero; `None` where the ray's line misses the side.
        let mut side = None;
        let a = d.x * d.x + d.z * d.z;
        if a > 0.0 {
            // The 2D circle test and roots with the precise discriminant of `line_ball_roots`:
            // a times r^2 minus the squared distance of the line from the axis. The naive
            // `half_b^2 - a c` cancels for a ray almost along the axis, where it put a side
            // hit just below the rim above it, past the top, and the ray slipped in unseen
            // between the side and the cap.
            let half_b = o.x * d.x + o.z * d.z;
            let (px, pz) = (o.x - half_b / a * d.x, o.z - half_b / a * d.z);
            let discriminant_over_a = radius_squared - (px * px + pz * pz);
            // Where it is NaN no root is formed: no hit.
            if discriminant_over_a >= 0.0 {
                let c = o.x * o.x + o.z * o.z - radius_squared;
                let q = -(half_b + (a * discriminant_over_a).sqrt().copysign(half_b));
                side = Some(if q == 0.0 { ([-half_b, -half_b], [a, a]) } else { ([q, c], [a, q]) });
            }
        }
        let ([side_0, side_1], [side_over_0, side_over_1]) = side.unwrap_or(([0.0; 2], [1.0; 2]));
        // The roots are left in the order of their formulas; `FourHits::visit` visits the
        // nearer first, as the scalar code's sort puts it first.
        let t = f32x4::new([side_0, side_1, self.bottom - o.y, self.top - o.y])
            / f32x4::new([side_over_0, side_over_1, d.y, d.y]);
        let along = |origin: f32, direction: f32| f32x4::splat(origin) + t * f32x4::splat(direction);
        let y = along(o.y, d.y);
        let (x, z) = (along(o.x, d.x), along(o.z, d.z));
        // Lanes 0 and 1: the height on the side within [bottom, top]. Lanes 2 and 3: the
        // point on the cap's plane within the radius; an infinite end has no cap.
        let on_side = f32x4::splat(self.bottom).simd_le(y) & y.simd_le(f32x4::splat(self.top));
        let on_cap = (x * x + z * z).simd_le(f32x4::splat(radius_squared));
        let sides = if side.is_some() { 0b0011 } else { 0 };
        let caps = u32::from(self.capped && d.y != 0.0)
            * (u32::from(self.bottom.is_finite()) << 2 | u32::from(self.top.is_finite()) << 3);
        let kept = (on_side.to_bitmask() & sides) | (on_cap.to_bitmask() & caps);
        FourHits { t, kept }
    }

    /// Every hit, slot by slot: up to two on the side, and on the caps when capped. The
    /// reference [`Cylinder::hits`] is tested against.
    #[cfg(test)]
    fn hits_one_by_one(&self, ray: &Ray) -> [Option<Candidate>; 4] {
        let (o, d) = (ray.origin, ray.direction);
        let mut found = [None; 4];
        let a = d.x * d.x + d.z * d.z;
        if a > 0.0 {
            // `line_ball_roots` in two dimensions, written out: its dot product would add the
            // zero y terms, which turns a -0 `half_b` into +0 and swaps the stable pair's roles.
            let half_b = o.x * d.x + o.z * d.z;
            let (px, pz) = (o.x - half_b / a * d.x, o.z - half_b / a * d.z);
            let discriminant_over_a = self.radius * self.radius - (px * px + pz * pz);
            if discriminant_over_a >= 0.0 {
                let c = o.x * o.x + o.z * o.z - self.radius * self.radius;
                let q = -(half_b + (a * discriminant_over_a).sqrt().copysign(half_b));
                let (t0, t1) = if q == 0.0 { (-half_b / a, -half_b / a) } else { (q / a, c / q) };
                let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
                for (slot, t) in [t0, t1].into_iter().enumerate() {
                    let y = o.y + t * d.y;
                    if (self.bottom..=self.top).contains(&y) {
                        found[slot] = Some(Candidate { t, part: SIDE, u: 0.0, v: 0.0 });
                    }
                }
            }
        }
        if self.capped && d.y != 0.0 {
            for (slot, (part, y)) in [(BOTTOM, self.bottom), (TOP, self.top)].into_iter().enumerate() {
                if !y.is_finite() {
                    continue;
                }
                let t = (y - o.y) / d.y;
                let (x, z) = (o.x + t * d.x, o.z + t * d.z);
                if x * x + z * z <= self.radius * self.radius {
                    found[2 + slot] = Some(Candidate { t, part, u: 0.0, v: 0.0 });
                }
            }
        }
        found
    }
}

/// A cylinder's up to four hits: the distance of each slot in a lane, and a bit for each slot
/// that holds a hit ([`Cylinder::hits`]).
#[derive(Clone, Copy, Debug)]
struct FourHits {
    t: f32x4,
    kept: u32,
}

impl FourHits {
    /// The part of each slot's hit.
    const PARTS: [u32; 4] = [SIDE, SIDE, BOTTOM, TOP];

    /// The hits with `0 < t < t_max`, in slot order, as `visit_all` passes the scalar code's:
    /// of the side's two, the nearer first (where the two are equal, which comes first makes
    /// no difference: they are the same candidate).
    #[inline]
    fn visit<F>(&self, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        let in_range = self.t.simd_gt(f32x4::ZERO) & self.t.simd_lt(f32x4::splat(t_max));
        let mut slots = self.kept & in_range.to_bitmask();
        let t = self.t.to_array();
        // The scalar code sorts the roots with `t0 <= t1`; a NaN root is never in range.
        if slots & 0b0011 == 0b0011 && t[1] < t[0] {
            visit(Candidate { t: t[1], part: SIDE, u: 0.0, v: 0.0 })?;
            slots &= !0b0010;
        }
        while slots != 0 {
            let slot = slots.trailing_zeros() as usize;
            slots &= slots - 1;
            visit(Candidate { t: t[slot], part: Self::PARTS[slot], u: 0.0, v: 0.0 })?;
        }
        ControlFlow::Continue(())
    }

    /// The nearest hit with `0 < t < t_max`; of equal distances the first slot's, as
    /// `nearest` keeps it.
    #[inline]
    fn nearest(&self, t_max: f32) -> Option<Candidate> {
        let mut best: Option<Candidate> = None;
        let _ = self.visit(t_max, &mut |candidate: Candidate| {
            if best.is_none_or(|best| candidate.t < best.t) {
                best = Some(candidate);
            }
            ControlFlow::Continue(())
        });
        best
    }
}

impl Intersect for Cylinder {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        self.hits(ray).nearest(t_max)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.hits(ray).visit(t_max, visit)
    }

    /// The side's `u` runs once around the y axis, from -x (0) through -z (0.25), +x and +z
    /// back to -x (1), and `v` from the bottom (0) to the top (1), or is `y` itself where an
    /// end is infinite; a cap's `(u, v)` are `cap_uv`'s.
    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        if candidate.part != SIDE {
            return cap_uv(hit, self.radius);
        }
        let u = around_y(hit.point.x, hit.point.z);
        let uv = Vec2::new(u, self.along(hit.point.y));
        LocalHit { uv, pattern_uv: uv, ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let travel = ray.direction * candidate.t;
        let mut point = ray.origin + travel;
        let mut point_error = gamma(3) * (ray.origin.abs() + travel.abs());
        if candidate.part == SIDE {
            // Project back onto the side: exact radius, error of the projection only.
            let radial = Vec2::new(point.x, point.z);
            let length = radial.length();
            let scale = if length > 0.0 { self.radius / length } else { 1.0 };
            point.x *= scale;
            point.z *= scale;
            point_error.x = gamma(5) * point.x.abs();
            point_error.z = gamma(5) * point.z.abs();
            let normal = Vec3A::new(point.x, 0.0, point.z) / self.radius;
            return LocalHit::without_uv(point, point_error, normal);
        }
        let y = if candidate.part == TOP { self.top } else { self.bottom };
        cap(point, point_error, candidate.part == TOP, y)
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3::new(
            Vec3A::new(-self.radius, self.bottom, -self.radius),
            Vec3A::new(self.radius, self.top, self.radius),
        )
    }

    fn is_closed(&self) -> bool {
        self.capped && self.bottom.is_finite() && self.top.is_finite()
    }

    fn contains(&self, p: Vec3A) -> bool {
        self.is_closed() && p.y > self.bottom && p.y < self.top && p.x * p.x + p.z * p.z < self.radius * self.radius
    }
}

impl Cylinder {
    /// How far up the side `y` is, 0 at the bottom and 1 at the top; `y` itself when an end
    /// is infinite.
    fn along(&self, y: f32) -> f32 {
        let height = self.top - self.bottom;
        if height.is_finite() && height > 0.0 { (y - self.bottom) / height } else { y }
    }
}

/// The surface of an end cap at height `y` of a shape around the y axis, the top one facing
/// +y: the point snapped onto the cap's plane, which removes its error along y. Its surface
/// coordinates are left zero ([`cap_uv`] adds them).
#[inline]
pub(super) fn cap(mut point: Vec3A, mut point_error: Vec3A, top: bool, y: f32) -> LocalHit {
    let normal = if top { Vec3A::Y } else { -Vec3A::Y };
    point.y = y;
    point_error.y = 0.0;
    LocalHit::without_uv(point, point_error, normal)
}

/// A cap's record with its surface coordinates: [`round_face_uv`] of its `radius`, with `u`
/// reversed on a bottom cap so that it too grows to the right seen from outside (from
/// below), and the point's `(x, z)` for surface patterns, as on a disk.
#[inline]
pub(super) fn cap_uv(hit: LocalHit, radius: f32) -> LocalHit {
    let mut uv = round_face_uv(hit.point, radius);
    if hit.normal.y < 0.0 {
        uv.x = 1.0 - uv.x;
    }
    LocalHit { uv, pattern_uv: Vec2::new(hit.point.x, hit.point.z), ..hit }
}

/// The nearest of a shape's hits with `0 < t < t_max`.
#[inline]
pub(super) fn nearest<const N: usize>(hits: [Option<Candidate>; N], t_max: f32) -> Option<Candidate> {
    // The hits `visit_all` passes, not `flatten().filter().min_by()`, whose flattening costs
    // more than the loop (docs/performance.md). Of equal distances the first is kept, as
    // `min_by` keeps it; `t > 0` leaves no zero or NaN for `<` to order differently from
    // `total_cmp`.
    let mut best: Option<Candidate> = None;
    let _ = visit_all(hits, t_max, &mut |candidate: Candidate| {
        if best.is_none_or(|best| candidate.t < best.t) {
            best = Some(candidate);
        }
        ControlFlow::Continue(())
    });
    best
}

/// Visits a shape's hits with `0 < t < t_max`, in slot order: a plain loop over the slots,
/// which costs less than `into_iter().flatten()` here.
#[inline]
pub(super) fn visit_all<const N: usize, F>(hits: [Option<Candidate>; N], t_max: f32, visit: &mut F) -> ControlFlow<()>
where
    F: FnMut(Candidate) -> ControlFlow<()>,
{
    for slot in &hits {
        if let Some(candidate) = slot
            && candidate.t > 0.0
            && candidate.t < t_max
        {
            visit(*candidate)?;
        }
    }
    ControlFlow::Continue(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(capped: bool) -> Cylinder {
        Cylinder { radius: 1.0, bottom: 0.0, top: 2.0, capped }
    }

    #[test]
    fn side_hits_and_cap_hits() {
        let across = Ray::new(Vec3A::new(-5.0, 1.0, 0.0), Vec3A::X);
        let hit = unit(true).intersect(&across, f32::INFINITY).unwrap();
        assert_eq!((hit.t, hit.part), (4.0, SIDE));
        assert_eq!(unit(true).surface(&across, &hit).normal, -Vec3A::X);
        let down = Ray::new(Vec3A::new(0.5, 5.0, 0.0), -Vec3A::Y);
        let top = unit(true).intersect(&down, f32::INFINITY).unwrap();
        assert_eq!((top.t, top.part), (3.0, TOP));
        // Open, the ray goes down the tube and meets nothing.
        assert!(unit(false).intersect(&down, f32::INFINITY).is_none());
        // Above the top, beside the cylinder: nothing.
        assert!(unit(true).intersect(&Ray::new(Vec3A::new(-5.0, 2.5, 0.0), Vec3A::X), f32::INFINITY).is_none());
    }

    #[test]
    fn inside_the_closed_cylinder_one_hit_leaves() {
        let cylinder = unit(true);
        assert!(cylinder.contains(Vec3A::new(0.0, 1.0, 0.0)));
        let mut count = 0;
        let _ = cylinder.for_each_hit(
            &Ray::new(Vec3A::new(0.0, 1.0, 0.0), Vec3A::new(1.0, 1.0, 0.3)),
            f32::INFINITY,
            &mut |_| {
                count += 1;
                ControlFlow::Continue(())
            },
        );
        assert_eq!(count, 1);
    }

    #[test]
    fn an_infinite_cylinder_has_no_caps_and_no_bounds_along_y() {
        let endless = Cylinder { radius: 1.0, bottom: f32::NEG_INFINITY, top: f32::INFINITY, capped: true };
        let across = Ray::new(Vec3A::new(-5.0, 1.0e3, 0.0), Vec3A::X);
        assert_eq!(endless.intersect(&across, f32::INFINITY).map(|hit| hit.t), Some(4.0));
        let down = Ray::new(Vec3A::new(0.5, 5.0, 0.0), -Vec3A::Y);
        assert!(endless.intersect(&down, f32::INFINITY).is_none(), "no cap at an infinite end");
        assert!(!endless.bounds().is_finite());
    }

    /// Rays of every kind against cylinders of every kind: random origins (inside and outside)
    /// and directions, directions along and across the axis, through the top cap's rim,
    /// tangent to the side, and with zeros, infinities and NaNs in them.
    fn awkward_rays() -> Vec<Ray> {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
        };
        let mut rays = Vec::new();
        let special = [0.0, -0.0, 1.0, -1.0, 2.0, 0.5, 1.0e-20, f32::INFINITY, f32::NAN];
        for &a in &special {
            for &b in &special {
                rays.push(Ray::new(Vec3A::new(a, b, -3.0), Vec3A::new(0.0, 0.0, 1.0)));
                rays.push(Ray::new(Vec3A::new(-3.0, a, b), Vec3A::new(1.0, a, b)));
                rays.push(Ray::new(Vec3A::new(a, 5.0, b), Vec3A::new(b, -1.0, a)));
            }
        }
        for _ in 0..20_000 {
            let origin = Vec3A::new(next() * 3.0, next() * 3.0 + 1.0, next() * 3.0);
            let direction = Vec3A::new(next(), next(), next());
            rays.push(Ray::new(origin, direction));
            // Along the axis, and flat across it.
            rays.push(Ray::new(origin, Vec3A::new(0.0, direction.y, 0.0)));
            rays.push(Ray::new(origin, Vec3A::new(direction.x, 0.0, direction.z)));
            // At the rim of the top cap, and tangent to the side.
            rays.push(Ray::new(origin, Vec3A::new(1.0, 2.0, 0.0) - origin));
            rays.push(Ray::new(Vec3A::new(1.0, origin.y, origin.z), Vec3A::new(0.0, direction.y, 1.0)));
        }
        rays
    }

    /// A ray almost along the axis (a ray mapped into a cylinder stretched 20 times along it)
    /// entering the side 1.3e-4 below the rim: with the naive discriminant its side hit came
    /// out 9e-5 above the rim, past the top, and it went in unseen, to hit the bottom cap
    /// from inside. Found by the outward property of tests/spawn.rs.
    #[test]
    fn a_ray_almost_along_the_axis_enters_through_the_side_just_below_the_rim() {
        let cylinder = Cylinder { radius: 1.4630326, bottom: 0.0, top: 0.45464393, capped: true };
        let (origin, direction) =
            (Vec3A::new(-1.6113081, 68.66379, -3.081251), Vec3A::new(0.03612073, -0.9953719, 0.027734198));
        let ray = Ray::new(origin, direction);
        // The entry in f64: the nearer root of |(o + t d)_xz|^2 = r^2.
        let wide = |v: f32| f64::from(v);
        let (ox, oz, dx, dz) = (wide(origin.x), wide(origin.z), wide(direction.x), wide(direction.z));
        let (a, half_b, c) = (dx * dx + dz * dz, ox * dx + oz * dz, ox * ox + oz * oz - wide(cylinder.radius).powi(2));
        let entry = (-half_b - (half_b * half_b - a * c).sqrt()) / a;
        let below_rim = wide(cylinder.top) - (wide(origin.y) + entry * wide(direction.y));
        assert!(below_rim > 1e-4 && below_rim < 2e-4, "{below_rim}");
        let hit = cylinder.intersect(&ray, f32::INFINITY).expect("the ray enters");
        assert_eq!(hit.part, SIDE);
        // The line passes 4e-4 inside the side's circle, almost tangent to it, from 68 away:
        // the closest point's f32 rounding alone moves the root by 1.4e-4 of 68.5.
        assert!((f64::from(hit.t) - entry).abs() < 2e-4, "t = {} against {entry}", hit.t);
    }

    #[test]
    fn the_lanes_find_what_the_slots_found() {
        let cylinders = [
            unit(true),
            unit(false),
            Cylinder { radius: 0.67, bottom: 0.0, top: 2.14, capped: true },
            Cylinder { radius: 1.0, bottom: f32::NEG_INFINITY, top: f32::INFINITY, capped: true },
            Cylinder { radius: 1.0, bottom: 0.0, top: f32::INFINITY, capped: true },
            Cylinder { radius: 1.0, bottom: f32::NEG_INFINITY, top: 1.0, capped: true },
            Cylinder { radius: 0.0, bottom: 0.0, top: 1.0, capped: true },
        ];
        fn record(hits: &mut Vec<(u32, u32)>) -> impl FnMut(Candidate) -> ControlFlow<()> + '_ {
            move |candidate: Candidate| {
                hits.push((candidate.t.to_bits(), candidate.part));
                ControlFlow::Continue(())
            }
        }
        let mut compared = 0;
        for cylinder in &cylinders {
            for ray in awkward_rays() {
                for t_max in [f32::INFINITY, 1.5, 0.0, f32::NAN] {
                    let (mut lanes, mut slots) = (Vec::new(), Vec::new());
                    let _ = cylinder.hits(&ray).visit(t_max, &mut record(&mut lanes));
                    let _ = visit_all(cylinder.hits_one_by_one(&ray), t_max, &mut record(&mut slots));
                    assert_eq!(lanes, slots, "{cylinder:?} {ray:?} {t_max}");
                    let key = |found: Option<Candidate>| found.map(|c| (c.t.to_bits(), c.part));
                    assert_eq!(
                        key(cylinder.hits(&ray).nearest(t_max)),
                        key(nearest(cylinder.hits_one_by_one(&ray), t_max)),
                        "{cylinder:?} {ray:?} {t_max}"
                    );
                    compared += slots.len();
                }
            }
        }
        assert!(compared > 100_000, "the rays hit: {compared} hits compared");
    }

    #[test]
    fn the_nearest_hit_in_range_is_the_first_of_equal_distances_and_the_visit_skips_the_rest() {
        let at = |t: f32, part: u32| Some(Candidate { t, part, u: 0.0, v: 0.0 });
        // Out of range: behind the origin, at it, at the limit, beyond it.
        let hits = [at(-1.0, 0), at(0.0, 1), at(3.0, 2), at(2.0, 3), None, at(1.5, 5), at(1.5, 6), at(4.0, 7)];
        let found = nearest(hits, 3.0).unwrap();
        assert_eq!((found.t, found.part), (1.5, 5), "the first of two at 1.5");
        assert!(nearest([at(-1.0, 0), at(3.0, 1), None], 3.0).is_none());
        let mut visited = Vec::new();
        let _ = visit_all(hits, 3.0, &mut |candidate: Candidate| {
            visited.push(candidate.part);
            ControlFlow::Continue(())
        });
        assert_eq!(visited, [3, 5, 6], "in range, in slot order");
        visited.clear();
        let _ = visit_all(hits, 3.0, &mut |candidate: Candidate| {
            visited.push(candidate.part);
            ControlFlow::Break(())
        });
        assert_eq!(visited, [3], "a break ends the visit");
    }
}
