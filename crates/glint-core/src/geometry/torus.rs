use super::cylinder::visit_all;
use super::{Candidate, Intersect, LocalHit, around_y};
use crate::math::roots::polynomial_roots;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::f32::consts::TAU;
use std::ops::ControlFlow;

/// A torus around the object-space y axis: the circle of radius `minor_radius` whose centre
/// runs round the circle of radius `major_radius` in the plane `y = 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Torus {
    pub major_radius: f32,
    pub minor_radius: f32,
}

impl Torus {
    /// Every crossing, ascending: the roots of the torus quartic along the ray.
    ///
    /// The ray is first clipped to the bounding box and its origin moved to just before it
    /// enters it (the box touches the torus, so starting exactly at the box could start on
    /// the surface), and the quartic is set up in f64 for a unit direction from there:
    /// coefficients built at the ray's original origin, far away, would lose the roots to
    /// cancellation.
    /// The roots are isolated by [`polynomial_roots`], which never misses a simple root.
    fn crossings(&self, ray: &Ray) -> [Option<Candidate>; 4] {
        let mut found = [None; 4];
        let Some((t_enter, t_exit)) = self.bounds_interval(ray) else { return found };
        let scale = f64::from(ray.direction.length());
        let lead = 0.1 * (self.major_radius + self.minor_radius) / scale as f32;
        let t_start = (t_enter - lead).max(0.0);
        let direction = ray.direction.as_dvec3() / scale;
        let origin = (ray.origin + ray.direction * t_start).as_dvec3();
        let (major, minor) = (f64::from(self.major_radius), f64::from(self.minor_radius));
        // (|p|^2 + R^2 - r^2)^2 - 4 R^2 (p_x^2 + p_z^2) = 0 with p = origin + u direction.
        let n = origin.dot(direction);
        let q = origin.length_squared() + major * major - minor * minor;
        let a2 = direction.x * direction.x + direction.z * direction.z;
        let a1 = 2.0 * (origin.x * direction.x + origin.z * direction.z);
        let a0 = origin.x * origin.x + origin.z * origin.z;
        let four_r2 = 4.0 * major * major;
        let coefficients =
            [q * q - four_r2 * a0, 4.0 * n * q - four_r2 * a1, 4.0 * n * n + 2.0 * q - four_r2 * a2, 4.0 * n, 1.0];
        let span = f64::from(t_exit - t_start) * scale;
        // A root this close to the start is the surface the ray starts on: the offset a
        // spawned ray's origin has, measured in the f32 precision of its coordinates.
        let floor = 8.0 * f64::from(f32::EPSILON) * (origin.abs().max_element() + major + minor);
        let roots = polynomial_roots(&coefficients, 0.0, span * 1.000_001 + floor);
        for (slot, u) in roots.into_iter().filter(|u| *u > floor).take(4).enumerate() {
            found[slot] = Some(Candidate::at(t_start + (u / scale) as f32));
        }
        found
    }

    /// Where the ray is inside the bounding box (slab test).
    fn bounds_interval(&self, ray: &Ray) -> Option<(f32, f32)> {
        let bounds = self.bounds();
        let (mut near, mut far) = (f32::NEG_INFINITY, f32::INFINITY);
        for axis in 0..3 {
            let inverse = 1.0 / ray.direction[axis];
            let t0 = (bounds.min[axis] - ray.origin[axis]) * inverse;
            let t1 = (bounds.max[axis] - ray.origin[axis]) * inverse;
            let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
            // NaN (a parallel ray on a slab plane) constrains nothing.
            if t0 > near {
                near = t0;
            }
            if t1 < far {
                far = t1;
            }
        }
        (near <= far && far > 0.0).then_some((near, far))
    }

    fn implicit(&self, p: glam::DVec3) -> (f64, glam::DVec3) {
        let (major, minor) = (f64::from(self.major_radius), f64::from(self.minor_radius));
        let sum = p.length_squared() + major * major - minor * minor;
        let value = sum * sum - 4.0 * major * major * (p.x * p.x + p.z * p.z);
        let gradient = 4.0 * sum * p - 8.0 * major * major * glam::DVec3::new(p.x, 0.0, p.z);
        (value, gradient)
    }
}

impl Intersect for Torus {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        // The crossings are ascending: the first in range is the nearest.
        self.crossings(ray).into_iter().flatten().find(|c| c.t > 0.0 && c.t < t_max)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_all(self.crossings(ray), t_max, visit)
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        let point = hit.point;
        // u runs around the y axis as a cylinder's does; v once around the tube, from its
        // inner equator (0) through its bottom (0.25), outer equator (0.5) and top (0.75).
        let around = around_y(point.x, point.z);
        let ring = (point.x * point.x + point.z * point.z).sqrt() - self.major_radius;
        let tube = point.y.atan2(ring) / TAU + 0.5;
        let uv = Vec2::new(around, tube);
        LocalHit { uv, pattern_uv: uv, ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        // One Newton step in f64 along the gradient takes the point onto the surface.
        let mut p = ray.at(candidate.t).as_dvec3();
        let (value, gradient) = self.implicit(p);
        if gradient.length_squared() > 0.0 {
            p -= gradient * (value / gradient.length_squared());
        }
        let (_, gradient) = self.implicit(p);
        let point = p.as_vec3a();
        let extent = f64::from(self.major_radius + self.minor_radius) + p.abs().max_element();
        let point_error = Vec3A::splat((16.0 * f64::from(f32::EPSILON) * extent) as f32);
        let normal = gradient.as_vec3a();
        LocalHit::without_uv(point, point_error, normal)
    }

    fn bounds(&self) -> Bounds3 {
        let (outer, r) = (self.major_radius + self.minor_radius, self.minor_radius);
        Bounds3::new(Vec3A::new(-outer, -r, -outer), Vec3A::new(outer, r, outer))
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, p: Vec3A) -> bool {
        let ring = (p.x * p.x + p.z * p.z).sqrt() - self.major_radius;
        ring * ring + p.y * p.y < self.minor_radius * self.minor_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn torus() -> Torus {
        Torus { major_radius: 2.0, minor_radius: 0.5 }
    }

    #[test]
    fn a_ray_along_x_through_the_centre_crosses_four_times() {
        let ray = Ray::new(Vec3A::new(-10.0, 0.0, 0.0), Vec3A::X);
        let ts: Vec<f32> = torus().crossings(&ray).into_iter().flatten().map(|c| c.t).collect();
        let expected = [7.5, 8.5, 11.5, 12.5];
        assert_eq!(ts.len(), 4, "{ts:?}");
        for (t, e) in ts.iter().zip(expected) {
            assert!((t - e).abs() < 1e-5, "{ts:?}");
        }
        let hit = torus().intersect(&ray, f32::INFINITY).unwrap();
        assert!((torus().surface(&ray, &hit).normal.normalize() + Vec3A::X).length() < 1e-5);
    }

    #[test]
    fn down_through_the_hole_nothing_and_through_the_tube_two() {
        assert!(torus().intersect(&Ray::new(Vec3A::new(0.0, 5.0, 0.0), -Vec3A::Y), f32::INFINITY).is_none());
        let through = Ray::new(Vec3A::new(2.0, 5.0, 0.0), -Vec3A::Y);
        assert!((torus().intersect(&through, f32::INFINITY).unwrap().t - 4.5).abs() < 1e-5);
        assert!(torus().contains(Vec3A::new(0.0, 0.0, 2.2)) && !torus().contains(Vec3A::ZERO));
    }

    #[test]
    fn far_away_rays_keep_their_precision() {
        // From 10^4 away, straight at the tube: the naive quartic loses these roots.
        let ray = Ray::new(Vec3A::new(-10_000.0, 0.0, 0.0), Vec3A::X);
        let hit = torus().intersect(&ray, f32::INFINITY).unwrap();
        assert!((hit.t - 9_997.5).abs() < 1e-2, "{}", hit.t);
    }
}
