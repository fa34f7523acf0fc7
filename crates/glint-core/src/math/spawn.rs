//! Robust origins for secondary rays (pbrt-v4, section 6.8.6).
//!
//! A computed hit point lies within `error` of the true surface. Moving the origin along
//! the geometric normal by the projection of that error box onto the normal, to the side the
//! new ray leaves towards, and rounding one more ulp away, puts it strictly on that side of
//! the surface, so the ray cannot re-hit the surface it leaves. No fixed epsilon is involved;
//! the offset scales with the magnitude of the hit point.

use super::ray::Ray;
use glam::Vec3A;
use wide::{f32x4, i32x4};

/// The origin for a ray leaving `point` (known within `error`) in `direction`, on the side
/// of `normal` that `direction` points to.
#[inline]
pub fn offset_ray_origin(point: Vec3A, error: Vec3A, normal: Vec3A, direction: Vec3A) -> Vec3A {
    let distance = normal.abs().dot(error);
    let mut offset = distance * normal;
    if direction.dot(normal) < 0.0 {
        offset = -offset;
    }
    // Round away from the surface so that the addition itself cannot land back on it.
    round_away_lanes(point + offset, offset)
}

/// Each lane of `value` one float further in the direction of the sign of `offset`'s lane
/// (`next_up` where it is positive, `next_down` where negative, unchanged where zero), all
/// three at once: a float's bits count floats, so one step adds or subtracts one, towards a
/// larger magnitude where the direction and the value's sign agree and a smaller one where
/// they do not. Zeros step to the smallest subnormal of the direction's sign; a step past an
/// infinity, and any step of a NaN, give the value back. Bit for bit [`f32::next_up`] and
/// [`f32::next_down`] (the test `the_vector_step_is_next_up_and_next_down`), without their
/// branches, which every spawned ray would take lane by lane (docs/performance.md).
#[inline]
fn round_away_lanes(value: Vec3A, offset: Vec3A) -> Vec3A {
    let lanes = |v: Vec3A| f32x4::new([v.x, v.y, v.z, 0.0]);
    let (value, offset) = (lanes(value), lanes(offset));
    let bits_of = |mask: f32x4| -> i32x4 { bytemuck::cast(mask) };
    let up = bits_of(offset.simd_gt(f32x4::ZERO));
    let down = bits_of(offset.simd_lt(f32x4::ZERO));
    let moving = up | down;
    let bits = bits_of(value);
    let negative: i32x4 = bits >> 31;
    // Masks are -1 where true: bits - grow + shrink adds one where the magnitude grows and
    // takes one away where it shrinks.
    let grow: i32x4 = (up ^ negative) & moving;
    let shrink = moving & !grow;
    let stepped = bits - grow + shrink;
    let smallest = (down & i32x4::splat(i32::MIN)) | i32x4::splat(1);
    let from_zero = bits_of(value.simd_eq(f32x4::ZERO)) & moving;
    let stepped = from_zero.select(smallest, stepped);
    let stepped: f32x4 = bytemuck::cast(stepped);
    let [x, y, z, _] = (value.is_nan() | stepped.is_nan()).select(value, stepped).to_array();
    Vec3A::new(x, y, z)
}

/// `value` one float further in the direction of the sign of `offset`: the definition
/// [`round_away_lanes`] is tested against.
#[cfg(test)]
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Bit patterns that cover every case of a step: both zeros, subnormals, normals near
    /// the ends of the range, both infinities, NaNs of both signs, and random ones.
    fn awkward_floats() -> Vec<f32> {
        let mut bits = vec![
            0,
            1,
            2,
            0x007f_ffff,
            0x0080_0000,
            0x3f80_0000,
            0x7f7f_fffe,
            0x7f7f_ffff,
            0x7f80_0000,
            0x7f80_0001,
            0x7fc0_0000,
            0x7fff_ffff,
        ];
        let negatives: Vec<u32> = bits.iter().map(|bits| bits | 0x8000_0000).collect();
        bits.extend(negatives);
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            bits.push(state as u32);
        }
        bits.into_iter().map(f32::from_bits).collect()
    }

    #[test]
    fn the_vector_step_is_next_up_and_next_down() {
        let floats = awkward_floats();
        let offsets = [1.0e-6, -1.0e-6, 0.0, -0.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        for (index, window) in floats.windows(3).enumerate() {
            let value = Vec3A::new(window[0], window[1], window[2]);
            let offset = Vec3A::new(
                offsets[index % offsets.len()],
                offsets[(index / 7) % offsets.len()],
                offsets[(index / 49) % offsets.len()],
            );
            let stepped = round_away_lanes(value, offset);
            for lane in 0..3 {
                let expected = round_away(value[lane], offset[lane]);
                assert_eq!(
                    stepped[lane].to_bits(),
                    expected.to_bits(),
                    "{:#010x} stepped by {}",
                    value[lane].to_bits(),
                    offset[lane]
                );
            }
        }
    }

    #[test]
    fn an_origin_moves_off_the_surface_to_the_side_the_ray_leaves_towards() {
        let normal = Vec3A::Y;
        let point = Vec3A::new(0.25, 0.0, -3.0);
        let error = Vec3A::splat(1.0e-6);
        let above = offset_ray_origin(point, error, normal, Vec3A::new(0.0, 1.0, 1.0));
        let below = offset_ray_origin(point, error, normal, Vec3A::new(0.0, -1.0, 1.0));
        assert!(above.y > 1.0e-6 && below.y < -1.0e-6, "{above} {below}");
        // The normal has no x or z: those coordinates are the point's, unrounded.
        assert_eq!((above.x, above.z, below.x, below.z), (0.25, -3.0, 0.25, -3.0));
    }
}
