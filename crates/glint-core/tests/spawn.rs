//! DESIGN.md principle 6 as a property: a ray spawned from a hit point never re-hits the
//! surface it leaves, for any shape under any transform, far from the origin or near it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::{shape, torus, unit_vector, vector};
use glint_core::geometry::{Cone, Cylinder, MeshData, Primitive, Reentry, Shape, Sphere, SurfaceHit, TriangleMesh};
use glint_core::math::{Ray, Transform, Vec3A, spawn_ray};
use proptest::prelude::*;
use std::sync::Arc;

/// Random rotation, scale and translation up to 1000 away. Scales differ by at most 25:1
/// between axes: stretched further, a ray that leaves a curved surface at a moderate angle in
/// world space leaves it almost exactly tangentially in object space, where no f32 quadric
/// solver (pbrt's included) can tell which side it is on.
fn transform() -> impl Strategy<Value = Transform> {
    (unit_vector(), -3.2f32..3.2, (0.05f32..20.0, 0.05f32..20.0, 0.05f32..20.0), vector(1000.0))
        .prop_filter("anisotropy of at most 25:1", |(_, _, (x, y, z), _)| x.max(*y).max(*z) <= 25.0 * x.min(*y).min(*z))
        .prop_map(|(axis, angle, (sx, sy, sz), offset)| {
            Transform::scale(Vec3A::new(sx, sy, sz))
                .expect("positive factors")
                .then(&Transform::rotation_axis(axis, angle))
                .then(&Transform::translation(offset))
        })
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
        Shape::Cylinder(cylinder) => {
            let angle = aim.x * std::f32::consts::PI;
            Vec3A::new(
                cylinder.radius * angle.cos(),
                cylinder.bottom + (aim.y * 0.5 + 0.5) * (cylinder.top - cylinder.bottom),
                cylinder.radius * angle.sin(),
            )
        }
        Shape::Cone(cone) => {
            let y = (aim.y * 0.5 + 0.5) * cone.height;
            let radius = cone.bottom_radius + (cone.top_radius - cone.bottom_radius) * y / cone.height;
            let angle = aim.x * std::f32::consts::PI;
            Vec3A::new(radius * angle.cos(), y, radius * angle.sin())
        }
        Shape::Disk(disk) => Vec3A::new(aim.x, 0.0, aim.z) * disk.radius * 0.7,
        Shape::Quad(quad) => quad.corner + quad.edge_u * (aim.x * 0.5 + 0.5) + quad.edge_v * (aim.y * 0.5 + 0.5),
        Shape::Capsule(capsule) => {
            Vec3A::new(0.0, (aim.y * 0.5 + 0.5) * capsule.length, 0.0)
                + aim.try_normalize().unwrap_or(Vec3A::X) * capsule.radius
        }
        Shape::Torus(torus) => {
            let (around, tube) = (aim.x * std::f32::consts::PI, aim.y * std::f32::consts::PI);
            let ring = torus.major_radius + torus.minor_radius * tube.cos();
            Vec3A::new(ring * around.cos(), torus.minor_radius * tube.sin(), ring * around.sin())
        }
        Shape::Mesh(_) | Shape::Csg(_) => Vec3A::ZERO,
    }
}

/// A ray from outside the shape's bounds aimed at a point of its surface.
fn aimed_ray(primitive: &Primitive, from: Vec3A, aim: Vec3A) -> Ray {
    let target = primitive.world_from_object().point(surface_point(&primitive.shape, aim));
    let bounds = primitive.world_bounds();
    let distance = if bounds.is_finite() { 1.0 + (bounds.max - bounds.min).length() } else { 50.0 };
    Ray::new(target + from * distance, (-from).normalize())
}

/// A convex mesh around the origin: an `n`-sided bipyramid (a ring of `n` corners with an
/// apex above and below), flat or stretched, of 2n triangles. Prepared meshes face outwards
/// whichever way they are wound, and these are convex (`MeshReport::convex`).
fn convex_mesh() -> impl Strategy<Value = Shape> {
    (3u32..12, 0.1f32..3.0, 0.05f32..3.0, 0.05f32..3.0).prop_map(|(n, radius, up, down)| {
        let mut positions: Vec<[f32; 3]> = (0..n)
            .map(|k| {
                let angle = std::f32::consts::TAU * k as f32 / n as f32;
                [radius * angle.cos(), 0.0, radius * angle.sin()]
            })
            .collect();
        positions.push([0.0, up, 0.0]);
        positions.push([0.0, -down, 0.0]);
        let (top, bottom) = (n, n + 1);
        let triangles = (0..n).flat_map(|k| [[k, (k + 1) % n, top], [(k + 1) % n, k, bottom]]).collect();
        let mesh = TriangleMesh::new(MeshData { positions, triangles, ..MeshData::default() }, false).unwrap();
        assert!(mesh.report().convex, "{:?}", mesh.report());
        Shape::Mesh(Arc::new(mesh))
    })
}

fn first_hit(primitive: &Primitive, ray: &Ray) -> Option<SurfaceHit> {
    primitive.intersect(ray, f32::INFINITY).map(|candidate| primitive.surface_hit(ray, &candidate, 0))
}

/// Every crossing of the ray with the shape's surface, nearest first: its distance, whether
/// it goes in (against the outward normal), and the length of its point's error bound.
fn crossings(primitive: &Primitive, ray: &Ray) -> Vec<(f32, bool, f32)> {
    let mut found = Vec::new();
    let _ = primitive.for_each_hit(ray, f32::INFINITY, &mut |candidate| {
        let hit = primitive.surface_hit(ray, &candidate, 0);
        found.push((candidate.t, hit.geometric_normal.dot(ray.direction) < 0.0, hit.point_error.length()));
        std::ops::ControlFlow::Continue(())
    });
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    found
}

/// Whether a ray moved across by 16 times the hit point's error bound, in any of four
/// directions, meets a different part of the shape (another face, the cap past a rim) or
/// none: the hit is that close to an edge.
fn near_an_edge(primitive: &Primitive, ray: &Ray, hit: &SurfaceHit) -> bool {
    let Some(part) = primitive.intersect(ray, f32::INFINITY).map(|candidate| candidate.part) else { return true };
    moved_across(ray, 16.0 * hit.point_error.length())
        .iter()
        .any(|moved| primitive.intersect(moved, f32::INFINITY).map(|candidate| candidate.part) != Some(part))
}

/// The ray moved by `step` across itself, both ways along two directions perpendicular to it.
fn moved_across(ray: &Ray, step: f32) -> [Ray; 4] {
    let first = ray.direction.any_orthonormal_vector();
    let second = ray.direction.cross(first);
    [first, -first, second, -second].map(|offset| Ray::new(ray.origin + offset * step, ray.direction))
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
        // Inside an open tube the far wall is fair game: only rays from outside count there.
        let open_tube = matches!(&primitive.shape,
            Shape::Cylinder(Cylinder { capped: false, .. }) | Shape::Cone(Cone { capped: false, .. }));
        prop_assume!(!open_tube || hit.is_front_face(ray.direction));
        let facing = if hit.geometric_normal.dot(ray.direction) < 0.0 { hit.geometric_normal } else { -hit.geometric_normal };
        let direction = if out.dot(facing) > 0.02 { out } else { (out + facing * 2.0).normalize() };
        prop_assume!(direction.dot(facing) > 0.02);
        let leaving = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, direction);
        let again = primitive.intersect(&leaving, f32::INFINITY);
        prop_assert!(again.is_none(), "re-hit at t = {:?} from {:?}", again.map(|c| c.t), hit.point);
    }

    /// What lets the queries skip the object a ray starts on ([`Shape::reentry`]): a flat
    /// shape is not met again by a ray leaving it on either side, a convex one by a ray
    /// leaving it outwards; and a convex one is closed, so a ray going in does meet it again.
    #[test]
    fn a_shape_that_a_ray_cannot_meet_again_is_not_met_again(
        shape in prop_oneof![shape(), convex_mesh()],
        world_from_object in transform(),
        from in unit_vector(),
        aim in vector(1.0),
        out in unit_vector(),
        through in any::<bool>(),
    ) {
        let reentry = shape.reentry();
        prop_assume!(reentry != Reentry::Possible);
        let primitive = Primitive::new(shape, world_from_object);
        let ray = aimed_ray(&primitive, from, aim);
        let Some(hit) = first_hit(&primitive, &ray) else { return Ok(()) };
        // Within a degree of the tangent plane the normal's own rounding decides (above).
        prop_assume!(hit.geometric_normal.dot(ray.direction).abs() > 0.02);
        let outward = hit.geometric_normal;
        // A flat shape is left on either side; a convex one outwards, or inwards to check
        // that it is met again. Within rounding of an edge (a cylinder's rim, a facet's
        // side) a ray into the solid by one face's normal may be out through the other face
        // already: which face it starts on is the rounding's choice there. So entering rays
        // start only on hits whose face stays the same when the ray moves 16 times the
        // point's error bound across.
        prop_assume!(!through || !near_an_edge(&primitive, &ray, &hit));
        let side = if through { -outward } else { outward };
        let direction = if out.dot(side) > 0.05 { out } else { (out + side * 2.0).normalize() };
        prop_assume!(direction.dot(side) > 0.05);
        let leaving = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, direction);
        let again = primitive.intersect(&leaving, f32::INFINITY);
        match (reentry, through) {
            (Reentry::Inwards, true) => prop_assert!(again.is_some(), "a ray into a convex solid found no way out"),
            _ => prop_assert!(again.is_none(), "met again at t = {:?} from {:?}", again.map(|c| c.t), hit.point),
        }
    }

    /// Watertightness: a ray from outside a closed bounded shape crosses its surface an even number
    /// of times, in and out by turns (a cylinder's side and cap meeting at the rim, a mesh's
    /// facets at their edges). Within rounding of an edge a crossing may be counted on both
    /// faces or on neither, so rays whose crossings change when moved across by 16 times
    /// the largest crossing's error bound are left out.
    #[test]
    fn a_ray_through_a_closed_shape_leaves_it_as_often_as_it_enters(
        shape in prop_oneof![shape(), convex_mesh(), torus()],
        world_from_object in transform(),
        from in unit_vector(),
        aim in vector(1.0),
    ) {
        let primitive = Primitive::new(shape, world_from_object);
        // Bounded: a plane is a closed half-space, which a ray from outside crosses once.
        prop_assume!(primitive.is_closed() && primitive.world_bounds().is_finite());
        let ray = aimed_ray(&primitive, from, aim);
        let found = crossings(&primitive, &ray);
        prop_assume!(!found.is_empty());
        let step = 16.0 * found.iter().map(|(_, _, error)| *error).fold(0.0, f32::max);
        let turns = |found: &[(f32, bool, f32)]| found.iter().map(|(_, entering, _)| *entering).collect::<Vec<_>>();
        let stable = moved_across(&ray, step).iter().all(|moved| turns(&crossings(&primitive, moved)) == turns(&found));
        prop_assume!(stable);
        prop_assert!(found.len().is_multiple_of(2), "{} crossings: {:?}", found.len(), found);
        for (index, (t, entering, _)) in found.iter().enumerate() {
            prop_assert_eq!(*entering, index.is_multiple_of(2), "crossing {} at t = {} out of turn: {:?}", index, t, found);
        }
    }

    #[test]
    fn rays_leaving_a_torus_never_re_hit_where_they_left(
        shape in torus(),
        world_from_object in transform(),
        from in unit_vector(),
        aim in vector(1.0),
        out in unit_vector(),
    ) {
        // Not convex: a ray may legitimately meet the torus again further on, but never
        // within a small fraction of the tube's size (that would be the surface it left).
        let Shape::Torus(torus) = &shape else { unreachable!() };
        let minor = torus.minor_radius;
        let primitive = Primitive::new(shape.clone(), world_from_object);
        let ray = aimed_ray(&primitive, from, aim);
        let Some(hit) = first_hit(&primitive, &ray) else { return Ok(()) };
        prop_assume!(hit.geometric_normal.dot(ray.direction).abs() > 0.02);
        let facing = if hit.geometric_normal.dot(ray.direction) < 0.0 { hit.geometric_normal } else { -hit.geometric_normal };
        let direction = if out.dot(facing) > 0.02 { out } else { (out + facing * 2.0).normalize() };
        prop_assume!(direction.dot(facing) > 0.02);
        let leaving = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, direction);
        if let Some(again) = primitive.intersect(&leaving, f32::INFINITY) {
            let travelled = (leaving.at(again.t) - leaving.origin).length();
            let smallest_scale = minor * 0.05;
            prop_assert!(travelled > 1e-3 * smallest_scale, "re-hit {travelled} from {:?}", hit.point);
        }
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
