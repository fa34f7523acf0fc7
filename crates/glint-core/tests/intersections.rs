//! Ray-shape intersections under transforms, against analytic answers.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::geometry::{AxisBox, Plane, Primitive, Shape, Sphere, Triangle};
use glint_core::math::{Ray, Transform, Vec3A};

fn hit(primitive: &Primitive, ray: &Ray) -> Option<glint_core::geometry::SurfaceHit> {
    primitive.intersect(ray, f32::INFINITY).map(|candidate| primitive.surface_hit(ray, &candidate, 0))
}

#[test]
fn an_ellipsoid_from_a_scaled_sphere_has_the_analytic_hit_and_normal() {
    // x^2/4 + y^2 + z^2/9 = 1: the unit sphere scaled by (2, 1, 3), moved to (1, 2, 3).
    let world_from_object =
        Transform::scale(Vec3A::new(2.0, 1.0, 3.0)).unwrap().then(&Transform::translation(Vec3A::new(1.0, 2.0, 3.0)));
    let ellipsoid = Primitive::new(Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), world_from_object);
    // Straight down the local y axis from above: hits the top at (1, 3, 3).
    let down = Ray::new(Vec3A::new(1.0, 10.0, 3.0), -Vec3A::Y);
    let top = hit(&ellipsoid, &down).unwrap();
    assert_relative_eq!(top.t, 7.0, epsilon = 1e-5);
    assert_relative_eq!(top.geometric_normal.y, 1.0, epsilon = 1e-6);
    // Along the diagonal direction (1, 0, 1) from the centre: the point p = s (1, 0, 1) with
    // s^2/4 + s^2/9 = 1, s = 6 / sqrt(13); the normal is proportional to (x/4, y, z/9).
    let diagonal = Ray::new(Vec3A::new(1.0, 2.0, 3.0), Vec3A::new(1.0, 0.0, 1.0).normalize());
    let side = hit(&ellipsoid, &diagonal).unwrap();
    let s = 6.0 / 13f32.sqrt();
    assert_relative_eq!(side.t, s * 2f32.sqrt(), epsilon = 1e-5);
    let expected_normal = Vec3A::new(s / 4.0, 0.0, s / 9.0).normalize();
    assert_relative_eq!(side.geometric_normal.dot(expected_normal), 1.0, epsilon = 1e-6);
}

#[test]
fn a_rotated_box_is_hit_on_its_turned_face() {
    // A unit cube turned 45 degrees about y: its corner points at -z, 1/cos(45) from the centre.
    let cube = Primitive::new(
        Shape::Box(AxisBox::new(Vec3A::splat(-1.0), Vec3A::splat(1.0))),
        Transform::rotation_y(45f32.to_radians()),
    );
    let ray = Ray::new(Vec3A::new(0.0, 0.0, -10.0), Vec3A::Z);
    let corner = hit(&cube, &ray).unwrap();
    assert_relative_eq!(corner.t, 10.0 - 2f32.sqrt(), epsilon = 1e-5);
    // Slightly off the corner to the left: the face whose normal is (-1, 0, -1)/sqrt 2.
    let left = hit(&cube, &Ray::new(Vec3A::new(-0.3, 0.0, -10.0), Vec3A::Z)).unwrap();
    assert_relative_eq!(left.geometric_normal.x, -std::f32::consts::FRAC_1_SQRT_2, epsilon = 1e-6);
    assert_relative_eq!(left.geometric_normal.z, -std::f32::consts::FRAC_1_SQRT_2, epsilon = 1e-6);
}

#[test]
fn a_tilted_plane_is_hit_where_its_equation_says() {
    // Turned -90 degrees about x, the plane y = 0 becomes z = 0 with its normal along -z;
    // then moved to z = 5.
    let plane = Primitive::new(
        Shape::Plane(Plane),
        Transform::rotation_x(-90f32.to_radians()).then(&Transform::translation(Vec3A::new(0.0, 0.0, 5.0))),
    );
    let ray = Ray::new(Vec3A::new(3.0, -2.0, 0.0), Vec3A::new(0.0, 0.0, 2.0));
    let found = hit(&plane, &ray).unwrap();
    // t is a ray parameter: direction length 2, distance 5, so t = 2.5.
    assert_relative_eq!(found.t, 2.5, epsilon = 1e-6);
    assert_relative_eq!(found.point.z, 5.0, epsilon = 1e-6);
    assert_relative_eq!(found.geometric_normal.z, -1.0, epsilon = 1e-6);
}

#[test]
fn a_sheared_triangle_keeps_its_barycentric_point() {
    let shear =
        glint_core::math::Affine3A::from_cols(Vec3A::X, Vec3A::new(0.5, 1.0, 0.0), Vec3A::Z, Vec3A::new(0.0, 0.0, 2.0));
    let triangle = Primitive::new(
        Shape::Triangle(Triangle::new([Vec3A::ZERO, Vec3A::X, Vec3A::Y])),
        Transform::from_affine(shear).unwrap(),
    );
    // The object point (0.25, 0.5, 0) maps to (0.25 + 0.25, 0.5, 2).
    let ray = Ray::new(Vec3A::new(0.5, 0.5, 0.0), Vec3A::Z);
    let found = hit(&triangle, &ray).unwrap();
    assert_relative_eq!(found.t, 2.0, epsilon = 1e-6);
    assert_relative_eq!(found.object_point.x, 0.25, epsilon = 1e-6);
    assert_relative_eq!(found.object_point.y, 0.5, epsilon = 1e-6);
    assert!(hit(&triangle, &Ray::new(Vec3A::new(0.2, 0.6, 0.0), Vec3A::Z)).is_none());
}

#[test]
fn world_bounds_contain_every_hit() {
    let sphere = Primitive::new(
        Shape::Sphere(Sphere::new(Vec3A::new(1.0, 0.0, 0.0), 0.5)),
        Transform::rotation_z(0.7).then(&Transform::translation(Vec3A::new(0.0, 3.0, 0.0))),
    );
    let bounds = sphere.world_bounds();
    for index in 0..50 {
        let angle = index as f32 * 0.13;
        let origin = Vec3A::new(angle.cos() * 10.0, 3.0 + angle.sin() * 10.0, 0.3);
        let target = sphere.world_from_object().point(Vec3A::new(1.0, 0.0, 0.0));
        if let Some(found) = hit(&sphere, &Ray::new(origin, target - origin)) {
            assert!(found.point.cmpge(bounds.min - 1e-5).all() && found.point.cmple(bounds.max + 1e-5).all());
        }
    }
}
