use super::{Candidate, Intersect, LocalHit, visit_one};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A parallelogram `corner + a edge_u + b edge_v` for `a, b` in `[0, 1]`, facing
/// `edge_u x edge_v`. An open surface.
#[derive(Clone, Debug, PartialEq)]
pub struct Quad {
    pub corner: Vec3A,
    pub edge_u: Vec3A,
    pub edge_v: Vec3A,
}

impl Quad {
    fn normal(&self) -> Vec3A {
        self.edge_u.cross(self.edge_v)
    }
}

impl Intersect for Quad {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        // The plane, then the point's coordinates along the edges: with n = u x v and
        // w = n / (n . n), a = w . (p x v) and b = w . (u x p) for p relative to the corner
        // (Shirley, Ray Tracing: The Next Week, section 6).
        let normal = self.normal();
        let denominator = normal.dot(ray.direction);
        if denominator == 0.0 {
            return None;
        }
        let t = normal.dot(self.corner - ray.origin) / denominator;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let relative = ray.at(t) - self.corner;
        let w = normal / normal.length_squared();
        let a = w.dot(relative.cross(self.edge_v));
        let b = w.dot(self.edge_u.cross(relative));
        ((0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b)).then_some(Candidate { t, part: 0, u: a, v: b })
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_one(self.intersect(ray, t_max), visit)
    }

    fn surface(&self, _ray: &Ray, candidate: &Candidate) -> LocalHit {
        let (a, b) = (candidate.u, candidate.v);
        let (u, v) = (self.edge_u * a, self.edge_v * b);
        let point = self.corner + u + v;
        let point_error = gamma(6) * (self.corner.abs() + u.abs() + v.abs());
        let normal = self.normal();
        // (u, v) are the point's coordinates along the edges, in [0, 1] by the test above:
        // (0, 0) at the corner, (1, 0) at `corner + edge_u`.
        let uv = Vec2::new(a, b);
        LocalHit { point, point_error, normal, shading_normal: normal, uv, pattern_uv: uv }
    }

    fn bounds(&self) -> Bounds3 {
        let (c, u, v) = (self.corner, self.edge_u, self.edge_v);
        Bounds3::new(c, c + u).include(c + v).include(c + u + v)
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
    fn a_skewed_quad_reports_its_edge_coordinates() {
        let quad = Quad { corner: Vec3A::ZERO, edge_u: Vec3A::new(2.0, 0.0, 0.0), edge_v: Vec3A::new(1.0, 1.0, 0.0) };
        let ray = Ray::new(Vec3A::new(1.5, 0.5, 3.0), -Vec3A::Z);
        let hit = quad.intersect(&ray, f32::INFINITY).unwrap();
        assert_eq!(hit.t, 3.0);
        assert!((hit.u - 0.5).abs() < 1e-6 && (hit.v - 0.5).abs() < 1e-6, "{hit:?}");
        assert!(quad.intersect(&Ray::new(Vec3A::new(0.2, 0.5, 3.0), -Vec3A::Z), f32::INFINITY).is_none());
    }
}
