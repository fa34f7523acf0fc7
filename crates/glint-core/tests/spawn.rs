//! DESIGN.md principle 6 as a property: a ray spawned from a hit point never re-hits the
//! surface it leaves, for any shape under any transform, far from the origin or near it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::geometry::{AxisBox, Plane, Primitive, Shape, Sphere, SurfaceHit, Triangle};
use glint_core::math::{Ray, Transform, Vec3A, spawn_ray};
use proptest::prelude::*;

fn vector(range: f32) -> impl Strategy<Value = Vec3A> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3A::new(x, y, z))
}

fn unit_vector() -> impl Strategy<Value = Vec3A> {
    vector(1.0).prop_filter_map("not zero", |v| v.try_normalize())
}

fn shape() -> impl Strategy<Value = Shape> {
    prop_oneof![
        (vector(2.0), 0.01f32..5.0).prop_map(|(center, radius)| Shape::Sphere(Sphere::new(center, radius))),
        Just(Shape::Plane(Plane)),
        (vector(2.0), vector(2.0))
            .prop_filter("a box with volume", |(a, b)| (*a - *b).abs().min_element() > 0.01)
            .prop_map(|(a, b)| Shape::Box(AxisBox::new(a, b))),
        (vector(3.0), vector(3.0), vector(3.0))
            .prop_map(|(a, b, c)| Triangle::new([a, b, c]))
            .prop_filter("a triangle with area", |t| t.doubled_area() > 1e-2)
            .prop_map(Shape::Triangle),
    ]
}

fn transform() -> impl Strategy<Value = Transform> {
    (unit_vector(), -3.2f32..3.2, (0.05f32..20.0, 0.05f32..20.0, 0.05f32..20.0), vector(1000.0)).prop_map(
        |(axis, angle, (sx, sy, sz), offset)| {
            Transform::scale(Vec3A::new(sx, sy, sz))
                .expect("positive factors")
                .then(&Transform::rotation_axis(axis, angle))
                .then(&Transform::translation(offset))
        },
    )
}

/// A point on the shape's surface in object space, chosen by `aim` in [-1, 1]^3.
fn surface_point(shape: &Shape, aim: Vec3A) -> Vec3A {
    match shape {
        Shape::Sphere(sphere) => sphere.center + aim.try_normalize().unwrap_or(Vec3A::Y) * sphere.radius,
        Shape::Plane(_) => Vec3A::new(aim.x * 3.0, 0.0, aim.z * 3.0),
        Shape::Box(cuboid) => {
            let mut point = cuboid.min + (cuboid.max - cuboid.min) * (aim * 0.5 + 0.5);
            let axis = (aim.x.to_bits() % 3) as usize;
            point[axis] = if aim.y > 0.0 { cuboid.max[axis] } else { cuboid.min[axis] };
            point
        }
        Shape::Triangle(triangle) => {
            let (u, v) = (aim.x.abs(), aim.y.abs());
            let (u, v) = if u + v > 1.0 { (1.0 - u, 1.0 - v) } else { (u, v) };
            let [a, b, c] = triangle.vertices;
            a + (b - a) * u + (c - a) * v
        }
    }
}

/// A ray from outside the shape's bounds aimed at a point of its surface.
fn aimed_ray(primitive: &Primitive, from: Vec3A, aim: Vec3A) -> Ray {
    let target = primitive.world_from_object().point(surface_point(&primitive.shape, aim));
    let bounds = primitive.world_bounds();
    let distance = if bounds.is_finite() { 1.0 + (bounds.max - bounds.min).length() } else { 50.0 };
    Ray::new(target + from * distance, (-from).normalize())
}

fn first_hit(primitive: &Primitive, ray: &Ray) -> Option<SurfaceHit> {
    primitive.intersect(ray, f32::INFINITY).map(|candidate| primitive.surface_hit(ray, &candidate, 0))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, max_global_rejects: 1 << 20, ..ProptestConfig::default() })]

    #[test]
    fn rays_leaving_a_surface_outwards_never_come_back(
        shape in shape(),
        world_from_object in transform(),
        from in unit_vector(),
        aim in vector(1.0),
        out in unit_vector(),
    ) {
        let primitive = Primitive::new(shape, world_from_object);
        let ray = aimed_ray(&primitive, from, aim);
        let Some(hit) = first_hit(&primitive, &ray) else { return Ok(()) };
        // Leave on the side the ray came from (a reflection, or a shadow feeler): for convex
        // shapes and flat ones, nothing of the same shape is out there. Directions within a
        // degree of the tangent plane are left out: there the computed normal's own error
        // (a 1 cm ball 1 km away has its normal right to about 1e-3 radians in f32) decides.
        // The same goes for the ray arriving: at grazing incidence the side it came from is
        // within rounding of the tangent plane.
        prop_assume!(hit.geometric_normal.dot(ray.direction).abs() > 0.02);
        let facing = if hit.geometric_normal.dot(ray.direction) < 0.0 { hit.geometric_normal } else { -hit.geometric_normal };
        let direction = if out.dot(facing) > 0.02 { out } else { (out + facing * 2.0).normalize() };
        prop_assume!(direction.dot(facing) > 0.02);
        let leaving = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, direction);
        let again = primitive.intersect(&leaving, f32::INFINITY);
        prop_assert!(again.is_none(), "re-hit at t = {:?} from {:?}", again.map(|c| c.t), hit.point);
    }

    #[test]
    fn rays_going_in_reach_the_far_side_not_the_near_one(
        center in vector(500.0),
        radius in 0.01f32..100.0,
        from in unit_vector(),
        aim in vector(0.9),
        bend in unit_vector(),
    ) {
        let sphere = Primitive::new(Shape::Sphere(Sphere::new(center, radius)), Transform::IDENTITY);
        let ray = aimed_ray(&sphere, from, aim);
        let Some(hit) = first_hit(&sphere, &ray) else { return Ok(()) };
        // Go into the sphere (a refracted ray): the next hit is across the sphere, at a chord
        // length of 2 r cos(angle to the inward normal), never back at the entry point.
        let inward = -hit.geometric_normal;
        let direction = (inward * 1.5 + bend).normalize();
        prop_assume!(direction.dot(inward) > 0.05);
        let entering = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, direction);
        let exit = sphere.intersect(&entering, f32::INFINITY);
        prop_assert!(exit.is_some(), "the ray inside found no way out");
        let chord = 2.0 * radius * direction.dot(inward);
        let t = exit.map_or(0.0, |c| c.t);
        // Allowed: a relative 1e-3, plus a few ulps of the coordinates (a 1 cm ball 500 m
        // away is only resolved to 60 microns in f32).
        let tolerance = 1e-3 * chord + 4.0 * f32::EPSILON * hit.point.abs().max_element();
        prop_assert!((t - chord).abs() <= tolerance, "t = {t}, chord = {chord}");
    }
}
