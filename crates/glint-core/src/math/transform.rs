use super::float::gamma;
use super::ray::Ray;
use glam::{Affine3A, Mat3A, Vec3A};

/// Why a matrix cannot be a transform.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TransformError {
    #[error("the matrix has non-finite entries")]
    NotFinite,
    #[error("the transform is singular (determinant {determinant}): a scale of zero flattens the object")]
    Singular { determinant: f32 },
}

/// An invertible affine map with its inverse precomputed. A field holding one is named for
/// what it maps, `a_from_b` (DESIGN.md principle 3): `world_from_object.point(p_object)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    forward: Affine3A,
    inverse: Affine3A,
    kind: Kind,
    /// How far the stored inverse is from inverting `forward` exactly: the largest row sum
    /// of `|M - N^-1|`, with `M` the linear part of `forward` and `N^-1` the exact inverse
    /// of the inverse's (both f32, so they never quite agree). Rays meet the surface the
    /// inverse defines while hit points are mapped out with `forward`; this bounds the gap
    /// between the two, a point `p` in object space moving by up to `mismatch max|p|` per
    /// axis ([`Transform::point_with_error`]).
    mismatch: f32,
}

/// Which maps a transform can skip. A product by the identity matrix gives back its vector
/// (up to the sign of a zero), so a pure translation is mapped by adding and subtracting
/// alone: a CSG's or a cylinder's placement is most often one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Identity,
    /// The linear part is the identity matrix, the translation is not zero.
    Translation,
    General,
}

impl Kind {
    fn of(forward: &Affine3A) -> Self {
        match (forward.matrix3 == Mat3A::IDENTITY, forward.translation == Vec3A::ZERO) {
            (true, true) => Kind::Identity,
            (true, false) => Kind::Translation,
            (false, _) => Kind::General,
        }
    }
}

impl Default for Transform {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// Determinants below this are treated as singular: the inverse would overflow `f32` range
/// for any point of a sane scene.
const MIN_DETERMINANT: f32 = 1e-18;

impl Transform {
    pub const IDENTITY: Self =
        Self { forward: Affine3A::IDENTITY, inverse: Affine3A::IDENTITY, kind: Kind::Identity, mismatch: 0.0 };

    /// The pair `forward`, `inverse`, with what they share worked out.
    fn pair(forward: Affine3A, inverse: Affine3A) -> Self {
        let kind = Kind::of(&forward);
        let mismatch = if kind == Kind::General { mismatch(&forward.matrix3, &inverse.matrix3) } else { 0.0 };
        Self { forward, inverse, kind, mismatch }
    }

    /// The map `forward`, rejecting matrices without a finite inverse.
    pub fn from_affine(forward: Affine3A) -> Result<Self, TransformError> {
        if !forward.is_finite() {
            return Err(TransformError::NotFinite);
        }
        let determinant = forward.matrix3.determinant();
        if determinant.abs() < MIN_DETERMINANT || !determinant.is_finite() {
            return Err(TransformError::Singular { determinant });
        }
        let inverse = forward.inverse();
        if !inverse.is_finite() {
            return Err(TransformError::NotFinite);
        }
        Ok(Self::pair(forward, inverse))
    }

    pub fn translation(offset: Vec3A) -> Self {
        let forward = Affine3A::from_translation(offset.into());
        Self::pair(forward, Affine3A::from_translation((-offset).into()))
    }

    /// A scale by `factors` per axis; zero factors are an error.
    pub fn scale(factors: Vec3A) -> Result<Self, TransformError> {
        Self::from_affine(Affine3A::from_scale(factors.into()))
    }

    /// A right-handed rotation by `radians` about the x axis.
    pub fn rotation_x(radians: f32) -> Self {
        Self::rotation(Mat3A::from_rotation_x(radians))
    }

    pub fn rotation_y(radians: f32) -> Self {
        Self::rotation(Mat3A::from_rotation_y(radians))
    }

    pub fn rotation_z(radians: f32) -> Self {
        Self::rotation(Mat3A::from_rotation_z(radians))
    }

    /// A rotation about a unit `axis`.
    pub fn rotation_axis(axis: Vec3A, radians: f32) -> Self {
        Self::rotation(Mat3A::from_axis_angle(axis.normalize().into(), radians))
    }

    fn rotation(matrix: Mat3A) -> Self {
        // The inverse of a rotation is its transpose: exact, no division.
        let forward = Affine3A::from_mat3(matrix.into());
        Self::pair(forward, Affine3A::from_mat3(matrix.transpose().into()))
    }

    /// The map that applies `self` first and `next` after it.
    pub fn then(&self, next: &Transform) -> Transform {
        if self.is_identity() {
            return *next;
        }
        if next.is_identity() {
            return *self;
        }
        let forward = next.forward * self.forward;
        Self::pair(forward, self.inverse * next.inverse)
    }

    /// The map back.
    pub fn inverse(&self) -> Transform {
        Self::pair(self.inverse, self.forward)
    }

    pub fn is_identity(&self) -> bool {
        self.kind == Kind::Identity
    }

    pub fn matrix(&self) -> Affine3A {
        self.forward
    }

    #[inline]
    pub fn point(&self, point: Vec3A) -> Vec3A {
        match self.kind {
            Kind::Identity => point,
            Kind::Translation => point + self.forward.translation,
            Kind::General => self.forward.transform_point3a(point),
        }
    }

    #[inline]
    pub fn vector(&self, vector: Vec3A) -> Vec3A {
        match self.kind {
            Kind::Identity | Kind::Translation => vector,
            Kind::General => self.forward.transform_vector3a(vector),
        }
    }

    /// Maps a surface normal by the inverse transpose, so it stays perpendicular to the
    /// mapped surface under non-uniform scale. The result is not normalised.
    #[inline]
    pub fn normal(&self, normal: Vec3A) -> Vec3A {
        match self.kind {
            Kind::Identity | Kind::Translation => normal,
            Kind::General => self.inverse.matrix3.transpose() * normal,
        }
    }

    /// Maps origin and direction. The direction is not renormalised, so a ray parameter `t`
    /// names the same point before and after.
    #[inline]
    pub fn ray(&self, ray: &Ray) -> Ray {
        if self.is_identity() { *ray } else { Ray::new(self.point(ray.origin), self.vector(ray.direction)) }
    }

    /// Maps a point by the inverse as `M^-1 (p - t)`: subtracting the translation first is
    /// exact-ish near the object, where `p - t` is small, whereas `M^-1 p + (-M^-1 t)` adds
    /// two large terms that cancel, for objects far from the origin.
    #[inline]
    pub fn inverse_point(&self, point: Vec3A) -> Vec3A {
        match self.kind {
            Kind::Identity => point,
            Kind::Translation => point - self.forward.translation,
            Kind::General => self.inverse.matrix3 * (point - self.forward.translation),
        }
    }

    /// Maps a ray by the inverse (as [`Transform::inverse_point`] maps points), then moves
    /// its origin forward past the rounding error of that map (pbrt-v3, section 3.9.4), so
    /// that a spawned ray cannot land back on its surface in object space. Returns the ray
    /// and the parameter `shift` it was advanced by: a parameter `t` of the returned ray is
    /// `t + shift` of the original.
    #[inline]
    pub fn inverse_ray_past_error(&self, ray: &Ray) -> (Ray, f32) {
        if self.is_identity() {
            return (*ray, 0.0);
        }
        let relative = ray.origin - self.forward.translation;
        // One rounding in the subtraction, carried through the product, plus the product's.
        let error_factor = gamma(3) + (gamma(3) + 1.0) * gamma(1);
        let (origin, error, direction) = match self.kind {
            Kind::Identity | Kind::Translation => (relative, error_factor * relative.abs(), ray.direction),
            Kind::General => {
                let m = self.inverse.matrix3;
                let abs_m = absolute(&m);
                (m * relative, error_factor * (abs_m * relative.abs()), m * ray.direction)
            }
        };
        let length_squared = direction.length_squared();
        if length_squared == 0.0 {
            return (Ray::new(origin, direction), 0.0);
        }
        let shift = direction.abs().dot(error) / length_squared;
        (Ray::new(origin + direction * shift, direction), shift)
    }

    /// Maps a point known to within `error` per axis, returning the mapped point and a
    /// conservative bound on its error (pbrt-v4, section 6.8.5, equation 6.32).
    pub fn point_with_error(&self, point: Vec3A, error: Vec3A) -> (Vec3A, Vec3A) {
        let translation = self.forward.translation;
        let (mapped, rounding, carried) = match self.kind {
            Kind::Identity => return (point, error),
            Kind::Translation => {
                (point + translation, gamma(3) * (point.abs() + translation.abs()), (gamma(3) + 1.0) * error)
            }
            Kind::General => {
                let m = self.forward.matrix3;
                let abs_m = absolute(&m);
                // The map's own rounding, and the gap between the surface the inverse
                // defines, which rays meet, and the one `forward` maps the point onto.
                let rounding = gamma(3) * (abs_m * point.abs() + translation.abs())
                    + Vec3A::splat(self.mismatch * point.abs().max_element());
                (self.forward.transform_point3a(point), rounding, (gamma(3) + 1.0) * (abs_m * error))
            }
        };
        (mapped, rounding + carried)
    }
}

/// The largest row sum of `|forward - inverse^-1|`, worked out in f64 (whose own rounding,
/// about 1e-16 of the entries, is far below the f32 gap it measures) and rounded up.
fn mismatch(forward: &Mat3A, inverse: &Mat3A) -> f32 {
    let wide = |m: &Mat3A| glam::DMat3::from_cols(m.x_axis.as_dvec3(), m.y_axis.as_dvec3(), m.z_axis.as_dvec3());
    let gap = wide(forward) - wide(inverse).inverse();
    let rows = gap.transpose();
    let largest =
        [rows.x_axis, rows.y_axis, rows.z_axis].map(|row| row.abs().element_sum()).into_iter().fold(0.0, f64::max);
    // f32 rounds to nearest: one step more keeps the bound above the f64 value.
    (largest as f32).next_up()
}

/// The matrix of the entries' absolute values, which bounds how a map carries errors.
#[inline]
fn absolute(m: &Mat3A) -> Mat3A {
    Mat3A::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn close(a: Vec3A, b: Vec3A) -> bool {
        (a - b).abs().max_element() < 1e-5
    }

    #[test]
    fn then_applies_in_the_order_written() {
        // Scale by 2, then move by +1 in x: the point 1 maps to 3 (not 4).
        let scale = Transform::scale(Vec3A::splat(2.0)).unwrap();
        let shift = Transform::translation(Vec3A::X);
        let both = scale.then(&shift);
        assert!(close(both.point(Vec3A::X), Vec3A::new(3.0, 0.0, 0.0)));
        assert!(close(both.inverse().point(Vec3A::new(3.0, 0.0, 0.0)), Vec3A::X));
    }

    #[test]
    fn a_translation_maps_as_the_general_matrix_path_does() {
        let moves = [Vec3A::new(-1.55, 0.002, 0.7), Vec3A::new(0.0, 0.16, 0.0), Vec3A::new(3.0e4, -2.5, 1.0e-3)];
        for offset in moves {
            let translation = Transform::translation(offset).then(&Transform::translation(Vec3A::new(0.0, 0.5, 0.0)));
            assert_eq!(translation.kind, Kind::Translation);
            let general = Transform { kind: Kind::General, ..translation };
            for step in 0..200 {
                let k = step as f32;
                let point =
                    Vec3A::new((k * 0.731).sin() * 3.0, (k * 1.37).cos() * 0.01 + k, -(k * 0.291).sin() * 1.0e3);
                let direction = Vec3A::new((k * 0.9).cos(), (k * 0.4).sin() - 0.2, (k * 2.1).sin()).normalize();
                let error = point.abs() * 1.0e-6;
                assert_eq!(translation.point(point), general.point(point));
                assert_eq!(translation.vector(direction), general.vector(direction));
                assert_eq!(translation.normal(direction), general.normal(direction));
                assert_eq!(translation.inverse_point(point), general.inverse_point(point));
                assert_eq!(translation.point_with_error(point, error), general.point_with_error(point, error));
                let ray = Ray::new(point, direction);
                assert_eq!(translation.inverse_ray_past_error(&ray), general.inverse_ray_past_error(&ray));
            }
        }
        assert_eq!(Transform::translation(Vec3A::ZERO).kind, Kind::Identity);
        assert_eq!(Transform::scale(Vec3A::splat(2.0)).unwrap().kind, Kind::General);
    }

    #[test]
    fn rotation_about_y_turns_x_to_minus_z() {
        let turn = Transform::rotation_y(std::f32::consts::FRAC_PI_2);
        assert!(close(turn.point(Vec3A::X), Vec3A::new(0.0, 0.0, -1.0)));
    }

    #[test]
    fn normals_stay_perpendicular_under_non_uniform_scale() {
        let squash = Transform::scale(Vec3A::new(1.0, 4.0, 1.0)).unwrap();
        // A surface with tangent (1,1,0) and normal (1,-1,0).
        let tangent = squash.vector(Vec3A::new(1.0, 1.0, 0.0));
        let normal = squash.normal(Vec3A::new(1.0, -1.0, 0.0));
        assert_relative_eq!(tangent.dot(normal), 0.0, epsilon = 1e-6);
    }

    #[test]
    fn singular_and_non_finite_matrices_are_rejected() {
        assert!(matches!(Transform::scale(Vec3A::new(1.0, 0.0, 1.0)), Err(TransformError::Singular { .. })));
        assert_eq!(
            Transform::from_affine(Affine3A::from_translation(glam::Vec3::new(f32::NAN, 0.0, 0.0))),
            Err(TransformError::NotFinite)
        );
    }

    #[test]
    fn error_bounds_cover_the_rounding_of_the_map() {
        let map = Transform::rotation_axis(Vec3A::new(1.0, 2.0, 3.0), 0.7)
            .then(&Transform::translation(Vec3A::new(100.0, -50.0, 3.0)));
        let point = Vec3A::new(0.3, -7.0, 12.5);
        let (mapped, error) = map.point_with_error(point, Vec3A::ZERO);
        let exact = map.matrix().as_dmat4_point(point);
        for axis in 0..3 {
            assert!((mapped[axis] as f64 - exact[axis]).abs() <= error[axis] as f64);
        }
    }

    /// The failure the spawn property found: a plane stretched 10, 3.3 and 4.6 times along
    /// skewed axes, hit 22 from the origin. The point `forward` maps out lay 3.7e-6 off the
    /// surface that rays meet (the one the stored inverse defines), across the plane, where
    /// the map's rounding alone allowed 3.6e-8; a ray spawned from it crossed the plane again.
    /// The surface rays meet is `t + N^-1 p`, with `N^-1` the exact inverse of the stored
    /// inverse's matrix: the error bound covers it.
    #[test]
    fn error_bounds_cover_the_surface_the_inverse_defines() {
        let forward = Affine3A::from_mat3(glam::Mat3::from_cols(
            glam::Vec3::new(-0.011523255, 9.724417, 2.4907036),
            glam::Vec3::new(3.318345, 0.007411423, -0.013581733),
            glam::Vec3::new(-0.020922586, 1.1487259, -4.48505),
        ));
        let maps = [
            Transform::from_affine(forward).unwrap(),
            Transform::scale(Vec3A::new(0.05, 3.0, 17.0))
                .unwrap()
                .then(&Transform::rotation_axis(Vec3A::new(0.3, -1.0, 0.2), 2.1))
                .then(&Transform::translation(Vec3A::new(-640.0, 12.0, 900.0))),
        ];
        for map in maps {
            let inverse = map.inverse().matrix();
            let wide = |v: Vec3A| v.as_dvec3();
            let n = glam::DMat3::from_cols(
                wide(inverse.matrix3.x_axis),
                wide(inverse.matrix3.y_axis),
                wide(inverse.matrix3.z_axis),
            );
            let (n_inverse, translation) = (n.inverse(), wide(map.matrix().translation));
            for step in 0..64 {
                let k = step as f32;
                let point = Vec3A::new((k * 0.37).sin() * 2.3, (k * 0.91).cos() * 0.8, (k * 0.13).sin() * 3.1);
                let (mapped, error) = map.point_with_error(point, Vec3A::ZERO);
                let met = translation + n_inverse * wide(point);
                for axis in 0..3 {
                    let gap = (f64::from(mapped[axis]) - met[axis]).abs();
                    assert!(gap <= f64::from(error[axis]), "{point:?} axis {axis}: {gap} > {}", error[axis]);
                }
            }
        }
    }

    trait AsDouble {
        fn as_dmat4_point(&self, point: Vec3A) -> [f64; 3];
    }

    impl AsDouble for Affine3A {
        fn as_dmat4_point(&self, point: Vec3A) -> [f64; 3] {
            let m = glam::Mat4::from(*self).as_dmat4();
            let p = m.transform_point3(glam::DVec3::new(point.x as f64, point.y as f64, point.z as f64));
            [p.x, p.y, p.z]
        }
    }
}
