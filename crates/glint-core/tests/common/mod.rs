//! Random shapes for the property tests (spawn.rs, robustness.rs), and the bits of a film
//! for the tests that compare renders bit for bit (parts.rs, render_pool.rs).

#![allow(dead_code)] // Each test file uses its own subset.

pub mod scenes;

use glint_core::film::Film;
use glint_core::geometry::{AxisBox, Capsule, Cone, Cylinder, Disk, Plane, Quad, Shape, Sphere, Torus, Triangle};
use glint_core::math::Vec3A;
use proptest::prelude::*;

/// Every pixel's channels as their float bits, to compare two renders exactly.
pub fn film_bits(film: &Film) -> Vec<[u32; 3]> {
    film.pixels().iter().map(|color| color.to_array().map(f32::to_bits)).collect()
}

pub fn vector(range: f32) -> impl Strategy<Value = Vec3A> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3A::new(x, y, z))
}

pub fn unit_vector() -> impl Strategy<Value = Vec3A> {
    vector(1.0).prop_filter_map("not zero", |v| v.try_normalize())
}

pub fn shape() -> impl Strategy<Value = Shape> {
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
        (0.05f32..3.0, 0.05f32..5.0, any::<bool>()).prop_map(|(radius, height, capped)| Shape::Cylinder(Cylinder {
            radius,
            bottom: 0.0,
            top: height,
            capped
        })),
        (0.0f32..3.0, 0.0f32..3.0, 0.05f32..5.0, any::<bool>())
            .prop_filter("a cone with some radius", |(a, b, _, _)| a.max(*b) > 0.05)
            .prop_map(|(bottom_radius, top_radius, height, capped)| Shape::Cone(Cone {
                bottom_radius,
                top_radius,
                height,
                capped
            })),
        (0.05f32..3.0, 0.0f32..0.9)
            .prop_map(|(radius, hole)| Shape::Disk(Disk { radius, inner_radius: radius * hole })),
        (vector(2.0), vector(3.0), vector(3.0))
            .prop_filter("a quad with area", |(_, u, v)| u.cross(*v).length() > 1e-2)
            .prop_map(|(corner, edge_u, edge_v)| Shape::Quad(Quad { corner, edge_u, edge_v })),
        (0.05f32..2.0, 0.0f32..4.0).prop_map(|(radius, length)| Shape::Capsule(Capsule { radius, length })),
    ]
}

pub fn torus() -> impl Strategy<Value = Shape> {
    (0.2f32..4.0, 0.05f32..0.95)
        .prop_map(|(major, ratio)| Shape::Torus(Torus { major_radius: major, minor_radius: major * ratio }))
}
