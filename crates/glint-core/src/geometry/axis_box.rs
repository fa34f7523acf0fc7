use super::{Candidate, Intersect, LocalHit, unit_fraction, visit_pair};
use crate::math::float::gamma;
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A box aligned with the object-space axes; a transform turns it.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisBox {
    pub min: Vec3A,
    pub max: Vec3A,
}

/// Faces are numbered `2 * axis + side`, side 0 for the `min` face and 1 for `max`.
fn face(axis: usize, is_max_side: bool) -> u32 {
    (2 * axis + usize::from(is_max_side)) as u32
}

/// The axes that `u` and `v` run along on the faces across `axis`: `(z, y)` on the x faces,
/// `(x, z)` on the y faces (as on the plane), `(x, y)` on the z faces.
fn face_axes(axis: usize) -> (usize, usize) {
    match axis {
        0 => (2, 1),
        1 => (0, 2),
        _ => (0, 1),
    }
}

impl AxisBox {
    pub fn new(min: Vec3A, max: Vec3A) -> Self {
        Self { min: min.min(max), max: min.max(max) }
    }

    /// Entry and exit of the slab intersection (Kay and Kajiya 1986), each with its face.
    /// A ray parallel to a slab is handled without dividing by zero, so no NaN appears for
    /// origins on a slab boundary.
    #[inline]
    pub(super) fn slabs(&self, ray: &Ray) -> Option<(Candidate, Candidate)> {
        let mut near = Candidate { t: f32::NEG_INFINITY, part: 0, u: 0.0, v: 0.0 };
        let mut far = Candidate { t: f32::INFINITY, part: 0, u: 0.0, v: 0.0 };
        for axis in 0..3 {
            let origin = ray.origin[axis];
            let direction = ray.direction[axis];
            if direction == 0.0 {
                if origin < self.min[axis] || origin > self.max[axis] {
                    return None;
                }
                continue;
            }
            let inverse = 1.0 / direction;
            let t_min_side = (self.min[axis] - origin) * inverse;
            let t_max_side = (self.max[axis] - origin) * inverse;
            let (t_enter, t_exit, enter_is_max) =
                if t_min_side <= t_max_side { (t_min_side, t_max_side, false) } else { (t_max_side, t_min_side, true) };
            if t_enter > near.t {
                near = Candidate { t: t_enter, part: face(axis, enter_is_max), u: 0.0, v: 0.0 };
            }
            if t_exit < far.t {
                far = Candidate { t: t_exit, part: face(axis, !enter_is_max), u: 0.0, v: 0.0 };
            }
        }
        (near.t <= far.t).then_some((near, far))
    }
}

impl Intersect for AxisBox {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        let (near, far) = self.slabs(ray)?;
        if near.t > 0.0 && near.t < t_max {
            Some(near)
        } else if far.t > 0.0 && far.t < t_max {
            Some(far)
        } else {
            None
        }
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        match self.slabs(ray) {
            Some((near, far)) => visit_pair(near, far, t_max, visit),
            None => ControlFlow::Continue(()),
        }
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let hit = self.surface_without_uv(ray, candidate);
        let axis = (candidate.part / 2) as usize;
        let (u_axis, v_axis) = face_axes(axis);
        let point = hit.point;
        // (u, v) run across the face in [0, 1] so that, seen from outside, u grows to the
        // right and v upwards (`LocalHit::uv`): along the face's axes on the +x, +y and -z
        // faces, with u reversed on the three opposite faces. Surface patterns read the
        // point's own coordinates across the face, alike on both faces of a slab.
        let along_u = unit_fraction(point[u_axis], self.min[u_axis], self.max[u_axis]);
        let is_max_side = candidate.part % 2 == 1;
        let reversed = if axis == 2 { is_max_side } else { !is_max_side };
        let u = if reversed { 1.0 - along_u } else { along_u };
        let uv = Vec2::new(u, unit_fraction(point[v_axis], self.min[v_axis], self.max[v_axis]));
        LocalHit { uv, pattern_uv: Vec2::new(point[u_axis], point[v_axis]), ..hit }
    }

    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        let axis = (candidate.part / 2) as usize;
        let is_max_side = candidate.part % 2 == 1;
        let travel = ray.direction * candidate.t;
        let mut point = ray.origin + travel;
        let mut point_error = gamma(3) * (ray.origin.abs() + travel.abs());
        // The hit lies on the face plane exactly; snapping removes the error along its axis.
        point[axis] = if is_max_side { self.max[axis] } else { self.min[axis] };
        point_error[axis] = 0.0;
        let mut normal = Vec3A::ZERO;
        normal[axis] = if is_max_side { 1.0 } else { -1.0 };
        LocalHit::without_uv(point, point_error, normal)
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3::new(self.min, self.max)
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, point: Vec3A) -> bool {
        point.cmpgt(self.min).all() && point.cmplt(self.max).all()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> AxisBox {
        AxisBox::new(Vec3A::splat(-1.0), Vec3A::splat(1.0))
    }

    #[test]
    fn a_ray_along_x_enters_the_min_x_face_and_leaves_the_max_x_face() {
        let ray = Ray::new(Vec3A::new(-5.0, 0.5, 0.0), Vec3A::X);
        let hit = unit_box().intersect(&ray, f32::INFINITY).unwrap();
        assert_eq!(hit.t, 4.0);
        let surface = unit_box().surface(&ray, &hit);
        assert_eq!(surface.normal, -Vec3A::X);
        assert_eq!(surface.point, Vec3A::new(-1.0, 0.5, 0.0));
        let inside = Ray::new(Vec3A::ZERO, Vec3A::X);
        let exit = unit_box().intersect(&inside, f32::INFINITY).unwrap();
        assert_eq!(unit_box().surface(&inside, &exit).normal, Vec3A::X);
    }

    #[test]
    fn a_ray_on_a_face_plane_parallel_to_it_gives_no_nan() {
        // origin.y == max.y and direction.y == 0: the classic 0 * inf case.
        let ray = Ray::new(Vec3A::new(-5.0, 1.0, 0.0), Vec3A::X);
        let hit = unit_box().intersect(&ray, f32::INFINITY).unwrap();
        assert_eq!(hit.t, 4.0);
        let above = Ray::new(Vec3A::new(-5.0, 1.5, 0.0), Vec3A::X);
        assert!(unit_box().intersect(&above, f32::INFINITY).is_none());
    }

    #[test]
    fn diagonal_rays_hit_corners_and_miss_beside_them() {
        let ray = Ray::new(Vec3A::new(-2.0, -2.0, 0.0), Vec3A::new(1.0, 1.0, 0.0));
        assert_eq!(unit_box().intersect(&ray, f32::INFINITY).unwrap().t, 1.0);
        let beside = Ray::new(Vec3A::new(-2.0, -1.0, 0.0), Vec3A::new(1.0, -1.0, 0.0));
        assert!(unit_box().intersect(&beside, f32::INFINITY).is_none());
    }
}
