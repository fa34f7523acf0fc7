use super::{Candidate, Intersect, LocalHit, visit_one};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// The plane `y = 0` of object space with its normal along `+y`; a transform places it.
///
/// Like POV-Ray's plane it bounds a half-space: the side its normal points away from
/// (`y < 0`) is inside, so a transparent plane is a sea, not a pane.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Plane;

impl Intersect for Plane {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        if ray.direction.y == 0.0 {
            return None;
        }
        let t = -ray.origin.y / ray.direction.y;
        (t > 0.0 && t < t_max).then(|| Candidate::at(t))
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_one(self.intersect(ray, t_max), visit)
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let travel = ray.direction * candidate.t;
        let mut point = ray.origin + travel;
        // The hit is on y = 0 by construction; x and z carry the error of t = -o.y / d.y
        // (one rounding), the product and the sum.
        point.y = 0.0;
        let mut point_error = gamma(3) * (ray.origin.abs() + travel.abs());
        point_error.y = 0.0;
        // Unbounded, so its coordinates cannot be normalised: (u, v) are the point's (x, z)
        // in object units, and surface patterns read the same.
        let uv = Vec2::new(point.x, point.z);
        LocalHit { point, point_error, normal: Vec3A::Y, shading_normal: Vec3A::Y, uv, pattern_uv: uv }
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3::INFINITE
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, point: Vec3A) -> bool {
        point.y < 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_from_above_meets_the_plane_where_y_is_zero() {
        let ray = Ray::new(Vec3A::new(1.0, 2.0, 0.0), Vec3A::new(0.0, -1.0, 1.0));
        let candidate = Plane.intersect(&ray, f32::INFINITY).unwrap();
        assert_eq!(candidate.t, 2.0);
        let hit = Plane.surface(&ray, &candidate);
        assert_eq!(hit.point, Vec3A::new(1.0, 0.0, 2.0));
        assert_eq!(hit.uv, Vec2::new(1.0, 2.0));
        assert_eq!(hit.pattern_uv, hit.uv);
    }

    #[test]
    fn parallel_rays_and_rays_going_away_miss() {
        assert!(Plane.intersect(&Ray::new(Vec3A::Y, Vec3A::X), f32::INFINITY).is_none());
        assert!(Plane.intersect(&Ray::new(Vec3A::Y, Vec3A::Y), f32::INFINITY).is_none());
        assert!(Plane.contains(-Vec3A::Y) && !Plane.contains(Vec3A::Y));
    }
}
