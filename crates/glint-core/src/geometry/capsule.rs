use super::cylinder::{nearest, visit_all};
use super::{Candidate, Intersect, LocalHit, around_y};
use crate::math::float::gamma;
use crate::math::roots::line_ball_roots;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// All points within `radius` of the object-space segment from the origin to
/// `(0, length, 0)`: a cylinder with a hemisphere on each end. Closed and convex.
#[derive(Clone, Debug, PartialEq)]
pub struct Capsule {
    pub radius: f32,
    pub length: f32,
}

impl Capsule {
    /// The point of the core segment nearest to `p`.
    #[inline]
    fn core_point(&self, p: Vec3A) -> Vec3A {
        Vec3A::new(0.0, p.y.clamp(0.0, self.length), 0.0)
    }

    /// The surface crossings: the side where it lies along the segment, and each end's
    /// sphere where it lies beyond its end. A convex body: at most an entry and an exit, the
    /// nearest and the farthest of the crossings (kept as they are found, with no list: this
    /// runs for every ray that enters the capsule's bounds).
    fn hits(&self, ray: &Ray) -> [Option<Candidate>; 2] {
        let (o, d) = (ray.origin, ray.direction);
        let r2 = self.radius * self.radius;
        let (mut entry, mut exit): (Option<f32>, Option<f32>) = (None, None);
        let mut cross = |t: f32| {
            entry = Some(entry.map_or(t, |entry| entry.min(t)));
            exit = Some(exit.map_or(t, |exit| exit.max(t)));
        };
        if let Some((t0, t1)) = line_ball_roots(Vec3A::new(o.x, 0.0, o.z), Vec3A::new(d.x, 0.0, d.z), r2) {
            for t in [t0, t1] {
                if (0.0..=self.length).contains(&(o.y + t * d.y)) {
                    cross(t);
                }
            }
        }
        for (center_y, beyond) in [(0.0f32, -1.0f32), (self.length, 1.0)] {
            let f = o - Vec3A::new(0.0, center_y, 0.0);
            if let Some((t0, t1)) = line_ball_roots(f, d, r2) {
                for t in [t0, t1] {
                    if (o.y + t * d.y - center_y) * beyond > 0.0 {
                        cross(t);
                    }
                }
            }
        }
        match (entry, exit) {
            (Some(entry), Some(exit)) if exit > entry => [Some(Candidate::at(entry)), Some(Candidate::at(exit))],
            _ => [None, None],
        }
    }
}

impl Intersect for Capsule {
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
        // u runs around the y axis as a cylinder's does; v from the bottom pole (0) to the
        // top pole (1).
        let u = around_y(hit.normal.x, hit.normal.z);
        let uv = Vec2::new(u, (hit.point.y + self.radius) / (self.length + 2.0 * self.radius));
        LocalHit { uv, pattern_uv: uv, ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let point = ray.at(candidate.t);
        let core = self.core_point(point);
        let offset = point - core;
        let length = offset.length();
        let offset = if length > 0.0 { offset * (self.radius / length) } else { Vec3A::X * self.radius };
        // Re-projected onto the surface, as for spheres.
        let point = core + offset;
        let point_error = gamma(5) * offset.abs() + gamma(1) * point.abs();
        let normal = offset / self.radius;
        LocalHit::without_uv(point, point_error, normal)
    }

    fn bounds(&self) -> Bounds3 {
        let r = self.radius;
        Bounds3::new(Vec3A::new(-r, -r, -r), Vec3A::new(r, self.length + r, r))
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, p: Vec3A) -> bool {
        (p - self.core_point(p)).length_squared() < self.radius * self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_side_and_the_round_ends_are_hit() {
        let capsule = Capsule { radius: 0.5, length: 2.0 };
        let side = Ray::new(Vec3A::new(-3.0, 1.0, 0.0), Vec3A::X);
        assert!((capsule.intersect(&side, f32::INFINITY).unwrap().t - 2.5).abs() < 1e-6);
        // Along the axis from below: in through the bottom end's sphere, out through the top's,
        // with the side's crossings (none here) and the spheres' far roots between left out.
        let along_axis = Ray::new(Vec3A::new(0.0, -3.0, 0.0), Vec3A::Y);
        let mut crossings = Vec::new();
        let _ = capsule.for_each_hit(&along_axis, f32::INFINITY, &mut |hit| {
            crossings.push(hit.t);
            ControlFlow::Continue(())
        });
        assert_eq!(crossings, [2.5, 5.5]);
        let from_above = Ray::new(Vec3A::new(0.0, 5.0, 0.0), -Vec3A::Y);
        let top = capsule.intersect(&from_above, f32::INFINITY).unwrap();
        assert!((top.t - 2.5).abs() < 1e-6, "{top:?}");
        assert!((capsule.surface(&from_above, &top).normal - Vec3A::Y).length() < 1e-6);
        // Past the end's corner, where a capped cylinder would still be hit.
        let corner = Ray::new(Vec3A::new(-3.0, 2.45, 0.0), Vec3A::X);
        let hit = capsule.intersect(&corner, f32::INFINITY).unwrap();
        assert!(hit.t > 2.6, "{hit:?}");
        assert!(capsule.intersect(&Ray::new(Vec3A::new(-3.0, 2.6, 0.0), Vec3A::X), f32::INFINITY).is_none());
        assert!(capsule.contains(Vec3A::new(0.0, -0.4, 0.0)) && !capsule.contains(Vec3A::new(0.4, -0.4, 0.0)));
    }
}
