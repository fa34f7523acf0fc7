use super::{Candidate, Intersect, LocalHit};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Transform, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A single triangle. Counter-clockwise vertices (seen from the front) give the geometric
/// normal `(v1 - v0) x (v2 - v0)`. An open surface: it bounds no volume, so a transparent
/// triangle is an infinitely thin sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct Triangle {
    pub vertices: [Vec3A; 3],
    /// Per-vertex normals for smooth shading.
    pub normals: Option<[Vec3A; 3]>,
    /// Per-vertex texture coordinates; barycentric `(u, v)` without them.
    pub uvs: Option<[Vec2; 3]>,
}

impl Triangle {
    pub fn new(vertices: [Vec3A; 3]) -> Self {
        Self { vertices, normals: None, uvs: None }
    }

    /// The same triangle mapped by `transform` (normals by its inverse transpose).
    pub fn transformed(&self, transform: &Transform) -> Triangle {
        Triangle {
            vertices: self.vertices.map(|vertex| transform.point(vertex)),
            normals: self.normals.map(|normals| normals.map(|normal| transform.normal(normal).normalize())),
            uvs: self.uvs,
        }
    }

    /// Twice the area; zero for a degenerate triangle.
    pub fn doubled_area(&self) -> f32 {
        let [v0, v1, v2] = self.vertices;
        (v1 - v0).cross(v2 - v0).length()
    }
}

impl Intersect for Triangle {
    /// The watertight test of Woop, Benthin and Wald, "Watertight Ray/Triangle
    /// Intersection" (JCGT 2(1), 2013): shear the triangle into a space where the ray is the
    /// +z axis, then evaluate 2D edge functions, so that rays through a shared edge hit one of
    /// its two triangles and never slip between them. The hit must also be conservatively in
    /// front of the origin, by pbrt-v4's bound on the error of `t` (section 6.8.7), which is
    /// what keeps a spawned ray off the triangle it leaves, even a thin sliver.
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        let d = ray.direction;
        let kz = d.abs().max_position();
        let kx = (kz + 1) % 3;
        let ky = (kx + 1) % 3;
        let permute = |v: Vec3A| Vec3A::new(v[kx], v[ky], v[kz]);
        let d = permute(d);
        let [mut p0, mut p1, mut p2] = self.vertices.map(|vertex| permute(vertex - ray.origin));
        let shear_x = -d.x / d.z;
        let shear_y = -d.y / d.z;
        let shear_z = 1.0 / d.z;
        for p in [&mut p0, &mut p1, &mut p2] {
            p.x += shear_x * p.z;
            p.y += shear_y * p.z;
        }
        let mut e0 = p1.x * p2.y - p1.y * p2.x;
        let mut e1 = p2.x * p0.y - p2.y * p0.x;
        let mut e2 = p0.x * p1.y - p0.y * p1.x;
        // Exactly on an edge in f32: decide in f64, so a shared edge is never missed by both.
        if e0 == 0.0 || e1 == 0.0 || e2 == 0.0 {
            let product =
                |a: f32, b: f32, c: f32, e: f32| (f64::from(a) * f64::from(b) - f64::from(c) * f64::from(e)) as f32;
            e0 = product(p1.x, p2.y, p1.y, p2.x);
            e1 = product(p2.x, p0.y, p2.y, p0.x);
            e2 = product(p0.x, p1.y, p0.y, p1.x);
        }
        if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) {
            return None;
        }
        let determinant = e0 + e1 + e2;
        if determinant == 0.0 {
            return None;
        }
        p0.z *= shear_z;
        p1.z *= shear_z;
        p2.z *= shear_z;
        let t_scaled = e0 * p0.z + e1 * p1.z + e2 * p2.z;
        if determinant < 0.0 && (t_scaled >= 0.0 || t_scaled < t_max * determinant) {
            return None;
        }
        if determinant > 0.0 && (t_scaled <= 0.0 || t_scaled > t_max * determinant) {
            return None;
        }
        let inverse = 1.0 / determinant;
        let t = t_scaled * inverse;
        // pbrt-v4: bound the error of t, and accept only hits beyond it.
        let max_z = Vec3A::new(p0.z, p1.z, p2.z).abs().max_element();
        let max_x = Vec3A::new(p0.x, p1.x, p2.x).abs().max_element();
        let max_y = Vec3A::new(p0.y, p1.y, p2.y).abs().max_element();
        let delta_z = gamma(3) * max_z;
        let delta_x = gamma(5) * (max_x + max_z);
        let delta_y = gamma(5) * (max_y + max_z);
        let delta_e = 2.0 * (gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
        let max_e = Vec3A::new(e0, e1, e2).abs().max_element();
        let delta_t = 3.0 * (gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * inverse.abs();
        if t <= delta_t || t >= t_max {
            return None;
        }
        Some(Candidate { t, part: 0, u: e1 * inverse, v: e2 * inverse })
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        match self.intersect(ray, t_max) {
            Some(candidate) => visit(candidate),
            None => ControlFlow::Continue(()),
        }
    }

    fn surface(&self, _ray: &Ray, candidate: &Candidate) -> LocalHit {
        let [v0, v1, v2] = self.vertices;
        let (b1, b2) = (candidate.u, candidate.v);
        let b0 = 1.0 - b1 - b2;
        // The point from barycentrics, and its bound (pbrt-v4, section 6.8.4, eq. 6.31).
        let (w0, w1, w2) = (b0 * v0, b1 * v1, b2 * v2);
        let point = w0 + w1 + w2;
        let point_error = gamma(7) * (w0.abs() + w1.abs() + w2.abs());
        let normal = (v1 - v0).cross(v2 - v0);
        let shading_normal = match self.normals {
            Some([n0, n1, n2]) => {
                let interpolated = b0 * n0 + b1 * n1 + b2 * n2;
                if interpolated.dot(normal) < 0.0 { -interpolated } else { interpolated }
            }
            None => normal,
        };
        let uv = match self.uvs {
            Some([t0, t1, t2]) => b0 * t0 + b1 * t1 + b2 * t2,
            None => Vec2::new(b1, b2),
        };
        LocalHit { point, point_error, normal, shading_normal, uv }
    }

    fn bounds(&self) -> Bounds3 {
        let [v0, v1, v2] = self.vertices;
        Bounds3::new(v0, v1).include(v2)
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
    use approx::assert_relative_eq;

    fn unit_triangle() -> Triangle {
        Triangle::new([Vec3A::ZERO, Vec3A::X, Vec3A::Y])
    }

    #[test]
    fn a_ray_through_the_interior_reports_barycentrics() {
        let ray = Ray::new(Vec3A::new(0.25, 0.5, 2.0), -Vec3A::Z);
        let hit = unit_triangle().intersect(&ray, f32::INFINITY).unwrap();
        assert_relative_eq!(hit.t, 2.0);
        assert_relative_eq!(hit.u, 0.25);
        assert_relative_eq!(hit.v, 0.5);
        let surface = unit_triangle().surface(&ray, &hit);
        assert_relative_eq!(surface.point.x, 0.25);
        assert_eq!(surface.normal.normalize(), Vec3A::Z);
    }

    #[test]
    fn rays_outside_the_edges_or_parallel_miss() {
        let outside = Ray::new(Vec3A::new(0.75, 0.5, 2.0), -Vec3A::Z);
        assert!(unit_triangle().intersect(&outside, f32::INFINITY).is_none());
        let parallel = Ray::new(Vec3A::new(0.2, 0.2, 0.0), Vec3A::X);
        assert!(unit_triangle().intersect(&parallel, f32::INFINITY).is_none());
    }

    #[test]
    fn the_shading_normal_is_interpolated_and_kept_on_the_geometric_side() {
        let mut triangle = unit_triangle();
        triangle.normals = Some([-Vec3A::Z, -Vec3A::Z, -(Vec3A::Z + Vec3A::X).normalize()]);
        let ray = Ray::new(Vec3A::new(0.2, 0.2, 1.0), -Vec3A::Z);
        let hit = triangle.intersect(&ray, f32::INFINITY).unwrap();
        let surface = triangle.surface(&ray, &hit);
        assert!(surface.shading_normal.dot(Vec3A::Z) > 0.0);
    }
}
