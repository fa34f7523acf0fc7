use super::watertight::WatertightRay;
use super::{Candidate, Intersect, LocalHit, visit_one};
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
    /// The watertight test (see [`WatertightRay`]).
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        let [p0, p1, p2] = self.vertices;
        let (t, u, v) = WatertightRay::new(ray).intersect(p0, p1, p2, t_max)?;
        Some(Candidate { t, part: 0, u, v })
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        visit_one(self.intersect(ray, t_max), visit)
    }

    fn surface(&self, _ray: &Ray, candidate: &Candidate) -> LocalHit {
        barycentric_surface(self.vertices, self.normals, self.uvs, candidate.u, candidate.v)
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

/// The surface at barycentric `(b1, b2)` of a triangle: the point with its error bound
/// (pbrt-v4, section 6.8.4, eq. 6.31), the geometric normal, the interpolated shading normal
/// kept on the geometric side, and interpolated texture coordinates (or `(b1, b2)`).
#[inline]
pub(super) fn barycentric_surface(
    [v0, v1, v2]: [Vec3A; 3],
    normals: Option<[Vec3A; 3]>,
    uvs: Option<[Vec2; 3]>,
    b1: f32,
    b2: f32,
) -> LocalHit {
    let b0 = 1.0 - b1 - b2;
    let (w0, w1, w2) = (b0 * v0, b1 * v1, b2 * v2);
    let point = w0 + w1 + w2;
    let point_error = gamma(7) * (w0.abs() + w1.abs() + w2.abs());
    let normal = (v1 - v0).cross(v2 - v0);
    let shading_normal = match normals {
        Some([n0, n1, n2]) => {
            let interpolated = b0 * n0 + b1 * n1 + b2 * n2;
            if interpolated.dot(normal) < 0.0 { -interpolated } else { interpolated }
        }
        None => normal,
    };
    let uv = match uvs {
        Some([t0, t1, t2]) => b0 * t0 + b1 * t1 + b2 * t2,
        None => Vec2::new(b1, b2),
    };
    LocalHit { point, point_error, normal, shading_normal, uv, pattern_uv: uv }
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
