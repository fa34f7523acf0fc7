use super::{Candidate, Intersect, LocalHit, round_face_uv, visit_one};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A flat disk (or ring, with an inner radius) in the object-space plane `y = 0`, centred
/// on the origin, facing +y. An open surface: transparent, it is a thin sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct Disk {
    pub radius: f32,
    pub inner_radius: f32,
}

impl Intersect for Disk {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        if ray.direction.y == 0.0 {
            return None;
        }
        let t = -ray.origin.y / ray.direction.y;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let (x, z) = (ray.origin.x + t * ray.direction.x, ray.origin.z + t * ray.direction.z);
        let squared = x * x + z * z;
        (squared <= self.radius * self.radius && squared >= self.inner_radius * self.inner_radius)
            .then(|| Candidate::at(t))
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_one(self.intersect(ray, t_max), visit)
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        // Surface patterns read the point's (x, z), as on the plane.
        LocalHit { uv: round_face_uv(hit.point, self.radius), pattern_uv: Vec2::new(hit.point.x, hit.point.z), ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let travel = ray.direction * candidate.t;
        let mut point = ray.origin + travel;
        point.y = 0.0;
        let mut point_error = gamma(3) * (ray.origin.abs() + travel.abs());
        point_error.y = 0.0;
        LocalHit::without_uv(point, point_error, Vec3A::Y)
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3::new(Vec3A::new(-self.radius, 0.0, -self.radius), Vec3A::new(self.radius, 0.0, self.radius))
    }

    fn is_closed(&self) -> bool {
        false
    }

    fn contains(&self, _point: Vec3A) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_has_a_hole() {
        let ring = Disk { radius: 2.0, inner_radius: 1.0 };
        let down = |x: f32| Ray::new(Vec3A::new(x, 3.0, 0.0), -Vec3A::Y);
        assert_eq!(ring.intersect(&down(1.5), f32::INFINITY).unwrap().t, 3.0);
        assert!(ring.intersect(&down(0.5), f32::INFINITY).is_none());
        assert!(ring.intersect(&down(2.5), f32::INFINITY).is_none());
    }
}
