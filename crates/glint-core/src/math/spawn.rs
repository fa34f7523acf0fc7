//! Robust origins for secondary rays (pbrt-v4, section 6.8.6).
//!
//! A computed hit point lies within `error` of the true surface. Moving the origin along
//! the geometric normal by the projection of that error box onto the normal, to the side the
//! new ray leaves towards, and rounding one more ulp away, puts it strictly on that side of
//! the surface, so the ray cannot re-hit the surface it leaves. No fixed epsilon is involved;
//! the offset scales with the magnitude of the hit point.

use super::ray::Ray;
use glam::Vec3A;

/// The origin for a ray leaving `point` (known within `error`) in `direction`, on the side
/// of `normal` that `direction` points to.
#[inline]
pub fn offset_ray_origin(point: Vec3A, error: Vec3A, normal: Vec3A, direction: Vec3A) -> Vec3A {
    let distance = normal.abs().dot(error);
    let mut offset = distance * normal;
    if direction.dot(normal) < 0.0 {
        offset = -offset;
    }
    let moved = point + offset;
    // Round away from the surface so that the addition itself cannot land back on it.
    Vec3A::new(round_away(moved.x, offset.x), round_away(moved.y, offset.y), round_away(moved.z, offset.z))
}

#[inline]
fn round_away(value: f32, offset: f32) -> f32 {
    if offset > 0.0 {
        value.next_up()
    } else if offset < 0.0 {
        value.next_down()
    } else {
        value
    }
}

/// A ray leaving a surface point in `direction`.
#[inline]
pub fn spawn_ray(point: Vec3A, error: Vec3A, normal: Vec3A, direction: Vec3A) -> Ray {
    Ray::new(offset_ray_origin(point, error, normal, direction), direction)
}

/// A ray from a surface point to `target`: the target is at `t = 1`.
#[inline]
pub fn spawn_ray_to(point: Vec3A, error: Vec3A, normal: Vec3A, target: Vec3A) -> Ray {
    let origin = offset_ray_origin(point, error, normal, target - point);
    Ray::new(origin, target - origin)
}
