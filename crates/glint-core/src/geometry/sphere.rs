use super::{Candidate, Intersect, LocalHit, visit_pair};
use crate::math::float::gamma;
use crate::math::roots::line_ball_roots;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::f32::consts::{PI, TAU};
use std::ops::ControlFlow;

/// A sphere given by centre and radius in object space.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    pub center: Vec3A,
    pub radius: f32,
}

impl Sphere {
    pub fn new(center: Vec3A, radius: f32) -> Self {
        Self { center, radius }
    }

    /// Both roots of `|o + t d - c|^2 = r^2`, ordered, or `None` for a miss, in the precise
    /// form of [`line_ball_roots`].
    #[inline]
    pub(super) fn roots(&self, ray: &Ray) -> Option<(f32, f32)> {
        line_ball_roots(ray.origin - self.center, ray.direction, self.radius * self.radius)
    }
}

impl Intersect for Sphere {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        let (near, far) = self.roots(ray)?;
        if near > 0.0 && near < t_max {
            Some(Candidate::at(near))
        } else if far > 0.0 && far < t_max {
            Some(Candidate::at(far))
        } else {
            None
        }
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        match self.roots(ray) {
            Some((near, far)) => visit_pair(Candidate::at(near), Candidate::at(far), t_max, visit),
            None => ControlFlow::Continue(()),
        }
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        // Surface patterns keep the sphere's own turn, from -z (0) through -x (1/4), +z (1/2)
        // and +x (3/4), which runs the other way from `around_y` and a quarter behind it;
        // v from the south pole (0) to the north pole (1).
        let pattern_u = hit.normal.x.atan2(hit.normal.z) / TAU + 0.5;
        let v = 1.0 - hit.normal.y.clamp(-1.0, 1.0).acos() / PI;
        // `around_y` of the normal, from the pattern's turn without a second atan2:
        // atan2(z, x) = pi/2 - atan2(x, z), so u = 5/4 - pattern_u, wrapped into [0, 1).
        let turned = 1.25 - pattern_u;
        let u = if turned >= 1.0 { turned - 1.0 } else { turned };
        LocalHit { uv: Vec2::new(u, v), pattern_uv: Vec2::new(pattern_u, v), ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        // Re-project the hit onto the sphere, which bounds its error by gamma(5) of the
        // offset from the centre (pbrt-v4, section 6.8.5), plus the rounding of adding the
        // centre back.
        let offset = ray.at(candidate.t) - self.center;
        let length = offset.length();
        let offset = if length > 0.0 { offset * (self.radius / length) } else { Vec3A::Y * self.radius };
        let point = self.center + offset;
        let point_error = gamma(5) * offset.abs() + gamma(1) * point.abs();
        let normal = offset / self.radius;
        LocalHit::without_uv(point, point_error, normal)
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3::new(self.center - Vec3A::splat(self.radius), self.center + Vec3A::splat(self.radius))
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, point: Vec3A) -> bool {
        (point - self.center).length_squared() < self.radius * self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn a_ray_through_the_centre_hits_at_distance_minus_radius() {
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, 5.0), 2.0);
        let ray = Ray::new(Vec3A::ZERO, Vec3A::Z);
        assert_relative_eq!(sphere.intersect(&ray, f32::INFINITY).unwrap().t, 3.0);
        let hit = sphere.surface(&ray, &Candidate::at(3.0));
        assert_relative_eq!(hit.normal.z, -1.0);
    }

    #[test]
    fn from_inside_the_far_root_is_the_hit() {
        let sphere = Sphere::new(Vec3A::ZERO, 1.0);
        let ray = Ray::new(Vec3A::ZERO, Vec3A::X);
        assert_relative_eq!(sphere.intersect(&ray, f32::INFINITY).unwrap().t, 1.0);
        let mut hits = Vec::new();
        let _ = sphere.for_each_hit(&ray, f32::INFINITY, &mut |c| {
            hits.push(c.t);
            ControlFlow::Continue(())
        });
        assert_eq!(hits, vec![1.0]);
    }

    #[test]
    fn misses_and_hits_beyond_t_max_are_not_reported() {
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, 5.0), 1.0);
        assert!(sphere.intersect(&Ray::new(Vec3A::new(0.0, 1.01, 0.0), Vec3A::Z), f32::INFINITY).is_none());
        assert!(sphere.intersect(&Ray::new(Vec3A::ZERO, Vec3A::Z), 3.9).is_none());
        assert!(sphere.intersect(&Ray::new(Vec3A::ZERO, -Vec3A::Z), f32::INFINITY).is_none());
    }

    #[test]
    fn a_tiny_sphere_far_away_is_still_hit() {
        // The naive discriminant b^2 - 4ac loses this sphere entirely in f32.
        let sphere = Sphere::new(Vec3A::new(0.0, 0.0, 1.0e5), 0.01);
        let ray = Ray::new(Vec3A::ZERO, Vec3A::Z);
        let t = sphere.intersect(&ray, f32::INFINITY).unwrap().t;
        assert_relative_eq!(t, 1.0e5 - 0.01, max_relative = 1e-6);
    }
}
