use super::{Candidate, Intersect, LocalHit};
use crate::math::float::gamma;
use crate::math::roots::quadratic;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::f32::consts::TAU;
use std::ops::ControlFlow;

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
    /// Every hit, in no order: up to two on the side, and on the caps when capped.
    #[inline]
    fn hits(&self, ray: &Ray) -> [Option<Candidate>; 4] {
        let (o, d) = (ray.origin, ray.direction);
        let mut found = [None; 4];
        let a = d.x * d.x + d.z * d.z;
        if a > 0.0 {
            // The 2D circle test with the precise discriminant of the sphere's (see
            // sphere.rs): r^2 minus the squared distance of the line from the axis.
            let half_b = o.x * d.x + o.z * d.z;
            let (px, pz) = (o.x - half_b / a * d.x, o.z - half_b / a * d.z);
            let discriminant_over_a = self.radius * self.radius - (px * px + pz * pz);
            if discriminant_over_a >= 0.0 {
                let c = o.x * o.x + o.z * o.z - self.radius * self.radius;
                if let Some((t0, t1)) = quadratic(a, half_b, c) {
                    for (slot, t) in [t0, t1].into_iter().enumerate() {
                        let y = o.y + t * d.y;
                        if (self.bottom..=self.top).contains(&y) {
                            found[slot] = Some(Candidate { t, part: SIDE, u: 0.0, v: 0.0 });
                        }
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

impl Intersect for Cylinder {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        nearest(self.hits(ray), t_max)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_all(self.hits(ray), t_max, visit)
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        if candidate.part != SIDE {
            return hit;
        }
        let u = hit.point.z.atan2(hit.point.x) / TAU + 0.5;
        LocalHit { uv: Vec2::new(u, self.along(hit.point.y)), ..hit }
    }

    /// The side's `uv` is left zero; a cap's is its `(x, z)`.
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
            return LocalHit { point, point_error, normal, shading_normal: normal, uv: Vec2::ZERO };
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
/// +y: the point snapped onto the cap's plane, which removes its error along y.
#[inline]
pub(super) fn cap(mut point: Vec3A, mut point_error: Vec3A, top: bool, y: f32) -> LocalHit {
    let normal = if top { Vec3A::Y } else { -Vec3A::Y };
    point.y = y;
    point_error.y = 0.0;
    LocalHit { point, point_error, normal, shading_normal: normal, uv: Vec2::new(point.x, point.z) }
}

/// The nearest of a shape's hits with `0 < t < t_max`.
#[inline]
pub(super) fn nearest<const N: usize>(hits: [Option<Candidate>; N], t_max: f32) -> Option<Candidate> {
    // The hits `visit_all` passes, not `flatten().filter().min_by()`: glass-stack, 0.9 % fewer
    // instructions. Of equal distances the first is kept, as `min_by` keeps it; `t > 0` leaves
    // no zero or NaN for `<` to order differently from `total_cmp`.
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
