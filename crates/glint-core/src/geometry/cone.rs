use super::cylinder::{cap, cap_uv, nearest, visit_all};
use super::{Candidate, Intersect, LocalHit, around_y};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A finite cone (a frustum when both radii are positive) around the object-space y axis,
/// radius `bottom_radius` at `y = 0` and `top_radius` at `y = height`, like POV-Ray's cone.
/// Capped, it is closed; an end of radius zero is a point and needs no cap.
#[derive(Clone, Debug, PartialEq)]
pub struct Cone {
    pub bottom_radius: f32,
    pub top_radius: f32,
    pub height: f32,
    pub capped: bool,
}

const SIDE: u32 = 0;
const BOTTOM: u32 = 1;
const TOP: u32 = 2;

impl Cone {
    /// The slope `dr/dy`.
    fn slope(&self) -> f32 {
        (self.top_radius - self.bottom_radius) / self.height
    }

    #[inline]
    fn radius_at(&self, y: f32) -> f32 {
        self.bottom_radius + self.slope() * y
    }

    fn hits(&self, ray: &Ray) -> [Option<Candidate>; 4] {
        let mut found = [None; 4];
        // x^2 + z^2 = (r0 + k y)^2 along the ray, in f64: the double cone's quadratic loses
        // much precision near the apex in f32.
        let (o, d) = (ray.origin.as_dvec3(), ray.direction.as_dvec3());
        let (r0, k) = (f64::from(self.bottom_radius), f64::from(self.slope()));
        let radius_at_origin = r0 + k * o.y;
        let a = d.x * d.x + d.z * d.z - k * k * d.y * d.y;
        let half_b = o.x * d.x + o.z * d.z - k * d.y * radius_at_origin;
        let c = o.x * o.x + o.z * o.z - radius_at_origin * radius_at_origin;
        let side_roots: [Option<f64>; 2] = if a.abs() > 1e-300 {
            let discriminant = half_b * half_b - a * c;
            if discriminant >= 0.0 {
                let q = -(half_b + discriminant.sqrt().copysign(half_b));
                [Some(q / a), (q != 0.0).then(|| c / q)]
            } else {
                [None, None]
            }
        } else if half_b != 0.0 {
            // Parallel to a generator line: one root.
            [Some(-c / (2.0 * half_b)), None]
        } else {
            [None, None]
        };
        for (slot, t) in side_roots.into_iter().enumerate() {
            let Some(t) = t else { continue };
            let y = o.y + t * d.y;
            // On the finite cone, and on its own nappe (radius not negative there).
            if (0.0..=f64::from(self.height)).contains(&y) && r0 + k * y >= 0.0 {
                found[slot] = Some(Candidate { t: t as f32, part: SIDE, u: 0.0, v: 0.0 });
            }
        }
        if self.capped && ray.direction.y != 0.0 {
            for (slot, (part, y, radius)) in
                [(BOTTOM, 0.0, self.bottom_radius), (TOP, self.height, self.top_radius)].into_iter().enumerate()
            {
                let t = (y - ray.origin.y) / ray.direction.y;
                let (x, z) = (ray.origin.x + t * ray.direction.x, ray.origin.z + t * ray.direction.z);
                if radius > 0.0 && x * x + z * z <= radius * radius {
                    found[2 + slot] = Some(Candidate { t, part, u: 0.0, v: 0.0 });
                }
            }
        }
        found
    }
}

impl Intersect for Cone {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        nearest(self.hits(ray), t_max)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_all(self.hits(ray), t_max, visit)
    }

    /// The side's `u` runs around the y axis as a cylinder's does, and `v` from the bottom
    /// (0) to the top (1); a cap's `(u, v)` are `cylinder::cap_uv`'s,
    /// for its own radius.
    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        match candidate.part {
            SIDE => {
                let u = around_y(hit.point.x, hit.point.z);
                let uv = Vec2::new(u, hit.point.y / self.height);
                LocalHit { uv, pattern_uv: uv, ..hit }
            }
            TOP => cap_uv(hit, self.top_radius),
            _ => cap_uv(hit, self.bottom_radius),
        }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let travel = ray.direction * candidate.t;
        let point = ray.origin + travel;
        // The root was found in f64; the point carries the f32 evaluation's error, widened
        // for the conversion of t.
        let point_error = gamma(5) * (ray.origin.abs() + travel.abs());
        if candidate.part == SIDE {
            // The gradient of x^2 + z^2 - r(y)^2: (x, -k r(y), z).
            let normal = Vec3A::new(point.x, -self.slope() * self.radius_at(point.y), point.z);
            return LocalHit::without_uv(point, point_error, normal);
        }
        let y = if candidate.part == TOP { self.height } else { 0.0 };
        cap(point, point_error, candidate.part == TOP, y)
    }

    fn bounds(&self) -> Bounds3 {
        let r = self.bottom_radius.max(self.top_radius);
        Bounds3::new(Vec3A::new(-r, 0.0, -r), Vec3A::new(r, self.height, r))
    }

    fn is_closed(&self) -> bool {
        self.capped
    }

    fn contains(&self, p: Vec3A) -> bool {
        let radius = self.radius_at(p.y);
        self.capped && p.y > 0.0 && p.y < self.height && p.x * p.x + p.z * p.z < radius * radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cone_with_its_apex_up_is_hit_at_the_slant() {
        // Radius 1 at y = 0 to a point at y = 2: at height 1 the radius is 0.5.
        let cone = Cone { bottom_radius: 1.0, top_radius: 0.0, height: 2.0, capped: true };
        let ray = Ray::new(Vec3A::new(-5.0, 1.0, 0.0), Vec3A::X);
        let hit = cone.intersect(&ray, f32::INFINITY).unwrap();
        assert!((hit.t - 4.5).abs() < 1e-5, "{}", hit.t);
        let normal = cone.surface(&ray, &hit).normal.normalize();
        // The slant rises 2 over 1: the normal is (-2, 1, 0)/sqrt 5.
        assert!((normal - Vec3A::new(-2.0, 1.0, 0.0).normalize()).length() < 1e-5, "{normal:?}");
        // Above the apex: nothing (the other nappe of the double cone is not part of it).
        assert!(cone.intersect(&Ray::new(Vec3A::new(-5.0, 3.0, 0.0), Vec3A::X), f32::INFINITY).is_none());
        let up = Ray::new(Vec3A::new(0.2, -1.0, 0.0), Vec3A::Y);
        assert_eq!(cone.intersect(&up, f32::INFINITY).unwrap().part, BOTTOM);
        assert!(cone.contains(Vec3A::new(0.0, 1.0, 0.2)) && !cone.contains(Vec3A::new(0.6, 1.0, 0.0)));
    }
}
