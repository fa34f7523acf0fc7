//! The one convention of surface coordinates (`LocalHit::uv`): every bounded shape's `(u, v)`
//! in `[0, 1]^2`, the plane's in object units, a triangle's from its texture coordinates or
//! barycentric; seen from outside, `u` to the right and `v` upwards on every shape glint
//! parametrises itself; and the pattern coordinates surface patterns read
//! (`LocalHit::pattern_uv`), which keep what they were before the convention.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use approx::assert_relative_eq;
use glint_core::geometry::{
    AxisBox, Candidate, Capsule, Cone, Csg, CsgOperation, Cylinder, Disk, Intersect, LocalHit, MeshData, Plane,
    Primitive, Quad, Shape, Sphere, Torus, Triangle, TriangleMesh,
};
use glint_core::math::{Ray, Transform, Vec2, Vec3A};
use proptest::prelude::*;
use std::sync::Arc;

/// The full surface record where a ray from `origin` towards `target` first meets `shape`.
fn hit_towards(shape: &Shape, origin: Vec3A, target: Vec3A) -> LocalHit {
    let ray = Ray::new(origin, (target - origin).normalize());
    let candidate = shape.intersect(&ray, f32::INFINITY).unwrap_or_else(|| panic!("{} missed", shape.kind_name()));
    shape.surface(&ray, &candidate)
}

/// The record where a ray straight down (along -y) from above `point` meets `shape`.
fn hit_from_above(shape: &Shape, point: Vec3A) -> LocalHit {
    hit_towards(shape, point + Vec3A::new(0.0, 10.0, 0.0), point)
}

fn assert_uv(hit: &LocalHit, expected: (f32, f32)) {
    assert_relative_eq!(hit.uv.x, expected.0, epsilon = 1e-6);
    assert_relative_eq!(hit.uv.y, expected.1, epsilon = 1e-6);
}

/// That at `point` on `shape`, whose outward normal there is `normal`, an image laid on by
/// `(u, v)` reads unmirrored from outside: looking along `-normal` with `up` upwards, `u`
/// grows to the right (`normal x up` in glint's left-handed view) and `v` upwards. The
/// rays start a little outside the surface (inside a torus's hole), aimed along `-normal`.
fn assert_reads_unmirrored(shape: &Shape, point: Vec3A, normal: Vec3A, up: Vec3A) {
    let right = normal.cross(up);
    let at = |target: Vec3A| hit_towards(shape, target + normal * 0.25, target);
    let here = at(point).uv;
    let to_the_right = at(point + right * 1e-2).uv - here;
    let above = at(point + up * 1e-2).uv - here;
    let name = shape.kind_name();
    assert!(to_the_right.x > 0.0 && to_the_right.y.abs() < to_the_right.x, "{name} at {point}: right {to_the_right}");
    assert!(above.y > 0.0 && above.x.abs() < above.y, "{name} at {point}: up {above}");
}

#[test]
fn a_sphere_s_poles_and_equator() {
    let sphere = Shape::Sphere(Sphere::new(Vec3A::new(1.0, 2.0, 3.0), 2.0));
    let center = Vec3A::new(1.0, 2.0, 3.0);
    // The north pole: v = 1; the pattern's u = atan2(0, 0) / 2 pi + 1/2 exactly, and u a
    // quarter turn on, 5/4 - 1/2.
    let north = hit_from_above(&sphere, center);
    assert_eq!(north.uv, Vec2::new(0.75, 1.0));
    assert_eq!(north.pattern_uv, Vec2::new(0.5, 1.0));
    let south = hit_towards(&sphere, center - Vec3A::new(0.0, 10.0, 0.0), center);
    assert_relative_eq!(south.uv.y, 0.0, epsilon = 1e-6);
    // Around the equator as every shape around y: -z (1/4), +x (1/2), +z (3/4); the
    // pattern coordinates keep the sphere's own turn: -z (0 = 1, its seam, where
    // atan2(+0, -1) = pi gives 1), -x (1/4), +z (1/2), +x (3/4).
    for (side, u, pattern_u) in [(-Vec3A::Z, 0.25, 1.0), (Vec3A::X, 0.5, 0.75), (Vec3A::Z, 0.75, 0.5)] {
        let hit = hit_towards(&sphere, center + side * 10.0, center);
        assert_uv(&hit, (u, 0.5));
        assert_relative_eq!(hit.pattern_uv.x, pattern_u, epsilon = 1e-6);
        assert_eq!(hit.pattern_uv.y, hit.uv.y);
    }
    let west = hit_towards(&sphere, center - Vec3A::X * 10.0, center);
    assert!(west.uv.x < 1e-6 || west.uv.x > 1.0 - 1e-6, "-x is the seam, u = 0 = 1: {:?}", west.uv);
    assert_relative_eq!(west.pattern_uv.x, 0.25, epsilon = 1e-6);
    for side in [-Vec3A::Z, Vec3A::X, Vec3A::Z, Vec3A::new(-0.6, 0.0, -0.8)] {
        assert_reads_unmirrored(&sphere, center + side * 2.0, side, Vec3A::Y);
    }
}

#[test]
fn the_plane_keeps_object_units() {
    let hit = hit_from_above(&Shape::Plane(Plane), Vec3A::new(3.0, 0.0, -7.0));
    assert_eq!(hit.uv, Vec2::new(3.0, -7.0));
    assert_eq!(hit.pattern_uv, hit.uv);
}

#[test]
fn a_box_face_runs_from_its_min_corner_to_its_max_corner() {
    let cuboid = Shape::Box(AxisBox::new(Vec3A::ZERO, Vec3A::new(2.0, 4.0, 8.0)));
    // The +z face: u along -x (reversed), v along y; the pattern coordinates are x and y
    // themselves, as on the -z face.
    let back = hit_towards(&cuboid, Vec3A::new(0.5, 3.0, 20.0), Vec3A::new(0.5, 3.0, 8.0));
    assert_eq!(back.uv, Vec2::new(0.75, 0.75));
    assert_eq!(back.pattern_uv, Vec2::new(0.5, 3.0));
    let front = hit_towards(&cuboid, Vec3A::new(0.5, 3.0, -20.0), Vec3A::new(0.5, 3.0, 0.0));
    assert_eq!(front.uv, Vec2::new(0.25, 0.75));
    assert_eq!(front.pattern_uv, Vec2::new(0.5, 3.0));
    // The -x face: u along -z (reversed), v along y.
    let left = hit_towards(&cuboid, Vec3A::new(-10.0, 1.0, 2.0), Vec3A::new(0.0, 1.0, 2.0));
    assert_eq!(left.uv, Vec2::new(0.75, 0.25));
    assert_eq!(left.pattern_uv, Vec2::new(2.0, 1.0));
    // The +y face: u along x, v along z, as on the plane; the -y face reverses u.
    let top = hit_from_above(&cuboid, Vec3A::new(1.5, 4.0, 6.0));
    assert_eq!(top.uv, Vec2::new(0.75, 0.75));
    assert_eq!(top.pattern_uv, Vec2::new(1.5, 6.0));
    let bottom = hit_towards(&cuboid, Vec3A::new(1.5, -10.0, 6.0), Vec3A::new(1.5, 0.0, 6.0));
    assert_eq!(bottom.uv, Vec2::new(0.25, 0.75));
    assert_eq!(bottom.pattern_uv, Vec2::new(1.5, 6.0));
    // A face's corners: near the +y face's max corner, (1, 1); near the -z face's min
    // corner, (0, 0).
    assert_uv(&hit_from_above(&cuboid, Vec3A::new(1.998, 4.0, 7.992)), (0.999, 0.999));
    assert_uv(&hit_towards(&cuboid, Vec3A::new(0.002, 0.004, -1.0), Vec3A::new(0.002, 0.004, 0.0)), (0.001, 0.001));
    // Each face reads unmirrored from outside, the y faces with +z up.
    let centre = Vec3A::new(1.0, 2.0, 4.0);
    let half = Vec3A::new(1.0, 2.0, 4.0);
    for normal in [Vec3A::X, -Vec3A::X, Vec3A::Z, -Vec3A::Z] {
        assert_reads_unmirrored(&cuboid, centre + normal * half, normal, Vec3A::Y);
    }
    for normal in [Vec3A::Y, -Vec3A::Y] {
        assert_reads_unmirrored(&cuboid, centre + normal * half, normal, Vec3A::Z);
    }
}

#[test]
fn a_disk_spans_its_bounding_square() {
    let disk = Shape::Disk(Disk { radius: 2.0, inner_radius: 0.5 });
    let hit = hit_from_above(&disk, Vec3A::new(1.0, 0.0, -1.0));
    assert_eq!(hit.uv, Vec2::new(0.75, 0.25));
    assert_eq!(hit.pattern_uv, Vec2::new(1.0, -1.0));
    // The rim's +x point lies on the square's edge u = 1.
    assert_eq!(hit_from_above(&disk, Vec3A::new(2.0, 0.0, 0.0)).uv, Vec2::new(1.0, 0.5));
    assert_reads_unmirrored(&disk, Vec3A::new(1.0, 0.0, -1.0), Vec3A::Y, Vec3A::Z);
}

#[test]
fn the_plane_reads_unmirrored_from_above() {
    assert_reads_unmirrored(&Shape::Plane(Plane), Vec3A::new(3.0, 0.0, -7.0), Vec3A::Y, Vec3A::Z);
}

#[test]
fn a_quad_gives_its_edge_coordinates() {
    let quad =
        Shape::Quad(Quad { corner: Vec3A::ZERO, edge_u: Vec3A::new(2.0, 0.0, 0.0), edge_v: Vec3A::new(0.0, 0.0, 4.0) });
    let hit = hit_from_above(&quad, Vec3A::new(1.5, 0.0, 1.0));
    assert_uv(&hit, (0.75, 0.25));
    assert_eq!(hit.pattern_uv, hit.uv);
    // Near the corner `corner + edge_u`, (1, 0).
    assert_uv(&hit_from_above(&quad, Vec3A::new(1.998, 0.0, 0.004)), (0.999, 0.001));
}

#[test]
fn a_cylinder_s_side_and_caps() {
    let cylinder = Shape::Cylinder(Cylinder { radius: 1.0, bottom: -1.0, top: 3.0, capped: true });
    // The side from -x (0) through -z (1/4) and +x (1/2) to +z (3/4); v from the bottom up.
    let side = hit_towards(&cylinder, Vec3A::new(10.0, 1.0, 0.0), Vec3A::new(0.0, 1.0, 0.0));
    assert_uv(&side, (0.5, 0.5));
    assert_eq!(side.pattern_uv, side.uv);
    let back = hit_towards(&cylinder, Vec3A::new(0.0, 2.0, -10.0), Vec3A::new(0.0, 2.0, 0.0));
    assert_uv(&back, (0.25, 0.75));
    let top = hit_from_above(&cylinder, Vec3A::new(0.5, 3.0, -0.5));
    assert_eq!(top.uv, Vec2::new(0.75, 0.25));
    assert_eq!(top.pattern_uv, Vec2::new(0.5, -0.5));
    // The bottom cap, seen from below, reverses u.
    let bottom = hit_towards(&cylinder, Vec3A::new(-0.5, -10.0, 0.0), Vec3A::new(-0.5, -1.0, 0.0));
    assert_eq!(bottom.uv, Vec2::new(0.75, 0.5));
    assert_eq!(bottom.pattern_uv, Vec2::new(-0.5, 0.0));
    for side in [Vec3A::X, -Vec3A::Z, Vec3A::Z, Vec3A::new(-0.6, 0.0, 0.8)] {
        assert_reads_unmirrored(&cylinder, side + Vec3A::new(0.0, 1.0, 0.0), side, Vec3A::Y);
    }
    assert_reads_unmirrored(&cylinder, Vec3A::new(0.5, 3.0, -0.5), Vec3A::Y, Vec3A::Z);
    assert_reads_unmirrored(&cylinder, Vec3A::new(0.5, -1.0, -0.5), -Vec3A::Y, Vec3A::Z);
    // An infinite cylinder cannot normalise its height: v is y itself.
    let endless =
        Shape::Cylinder(Cylinder { radius: 1.0, bottom: f32::NEG_INFINITY, top: f32::INFINITY, capped: false });
    let far_up = hit_towards(&endless, Vec3A::new(10.0, 5.0, 0.0), Vec3A::new(0.0, 5.0, 0.0));
    assert_uv(&far_up, (0.5, 5.0));
}

#[test]
fn a_cone_s_side_and_caps_of_two_radii() {
    let cone = Shape::Cone(Cone { bottom_radius: 2.0, top_radius: 1.0, height: 2.0, capped: true });
    // The bottom cap reverses u: (2 - 1) / 4.
    let bottom = hit_towards(&cone, Vec3A::new(1.0, -10.0, 1.0), Vec3A::new(1.0, 0.0, 1.0));
    assert_eq!(bottom.uv, Vec2::new(0.25, 0.75));
    assert_eq!(bottom.pattern_uv, Vec2::new(1.0, 1.0));
    let top = hit_from_above(&cone, Vec3A::new(0.5, 2.0, 0.0));
    assert_eq!(top.uv, Vec2::new(0.75, 0.5));
    assert_eq!(top.pattern_uv, Vec2::new(0.5, 0.0));
    // Halfway up the side, radius 1.5, at -z.
    let side = hit_towards(&cone, Vec3A::new(0.0, 1.0, -10.0), Vec3A::new(0.0, 1.0, -1.5));
    assert_uv(&side, (0.25, 0.5));
    // The side's normal leans up by the slope; its v still grows upwards, along it.
    // There the gradient of x^2 + z^2 - r(y)^2 is (0, 1.5, -3), and (0, 1, 1/2) runs up
    // the side.
    let slope_normal = Vec3A::new(0.0, 0.5, -1.0).normalize();
    assert_reads_unmirrored(&cone, Vec3A::new(0.0, 1.0, -1.5), slope_normal, Vec3A::new(0.0, 1.0, 0.5).normalize());
}

#[test]
fn a_capsule_runs_from_pole_to_pole() {
    let capsule = Shape::Capsule(Capsule { radius: 0.5, length: 1.0 });
    assert_uv(&hit_from_above(&capsule, Vec3A::ZERO), (0.5, 1.0));
    let bottom = hit_towards(&capsule, Vec3A::new(0.0, -10.0, 0.0), Vec3A::ZERO);
    assert_relative_eq!(bottom.uv.y, 0.0, epsilon = 1e-6);
    // The middle of the side at +x: v = (0.5 + 0.5) / 2.
    assert_uv(&hit_towards(&capsule, Vec3A::new(10.0, 0.5, 0.0), Vec3A::new(0.0, 0.5, 0.0)), (0.5, 0.5));
    assert_reads_unmirrored(&capsule, Vec3A::new(0.0, 0.5, -0.5), -Vec3A::Z, Vec3A::Y);
}

#[test]
fn a_torus_around_its_axis_and_its_tube() {
    let torus = Shape::Torus(Torus { major_radius: 2.0, minor_radius: 0.5 });
    // The outer equator at +x: u = 1/2, v = 1/2; the tube's top above it: v = 3/4.
    let outer = hit_towards(&torus, Vec3A::new(10.0, 0.0, 0.0), Vec3A::new(2.5, 0.0, 0.0));
    assert_uv(&outer, (0.5, 0.5));
    assert_uv(&hit_from_above(&torus, Vec3A::new(2.0, 0.5, 0.0)), (0.5, 0.75));
    let inner = hit_towards(&torus, Vec3A::ZERO, Vec3A::new(0.0, 0.0, 1.0));
    assert_relative_eq!(inner.uv.x, 0.75, epsilon = 1e-6);
    assert!(inner.uv.y < 1e-6 || inner.uv.y > 1.0 - 1e-6, "the inner equator is v = 0 = 1: {:?}", inner.uv);
    // Outside, v grows upwards; inside, seen from the hole, downwards: 30 degrees below
    // the inner equator at +x, the tube's point (2 - cos 30 / 2, -sin 30 / 2, 0).
    assert_reads_unmirrored(&torus, Vec3A::new(0.0, 0.0, -2.5), -Vec3A::Z, Vec3A::Y);
    let (sin, cos) = 30f32.to_radians().sin_cos();
    let below_inner = Vec3A::new(2.0 - 0.5 * cos, -0.5 * sin, 0.0);
    assert_reads_unmirrored(&torus, below_inner, Vec3A::new(-cos, -sin, 0.0), Vec3A::new(sin, -cos, 0.0));
}

#[test]
fn a_triangle_gives_its_texture_coordinates_or_barycentric_ones() {
    let vertices = [Vec3A::ZERO, Vec3A::new(4.0, 0.0, 0.0), Vec3A::new(0.0, 0.0, 4.0)];
    let plain = Shape::Triangle(Triangle::new(vertices));
    // At (1, 0, 2): b1 = 1/4 (towards v1), b2 = 1/2 (towards v2).
    let point = Vec3A::new(1.0, 0.0, 2.0);
    assert_uv(&hit_from_above(&plain, point), (0.25, 0.5));
    let uvs = [Vec2::new(1.0, 1.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0)];
    let textured = Shape::Triangle(Triangle { uvs: Some(uvs), ..Triangle::new(vertices) });
    // b0 (1, 1) + b1 (0, 1) + b2 (1, 0) = (b0 + b2, b0 + b1) with b0 = 1/4.
    let hit = hit_from_above(&textured, point);
    assert_uv(&hit, (0.75, 0.5));
    assert_eq!(hit.pattern_uv, hit.uv);
    // Next to v1, its texture coordinates.
    let near_v1 = hit_from_above(&textured, Vec3A::new(3.996, 0.0, 0.002));
    assert_relative_eq!(near_v1.uv.x, 0.0, epsilon = 1e-3);
    assert_relative_eq!(near_v1.uv.y, 1.0, epsilon = 1e-3);
}

/// A square of two triangles in y = 0, from (0, 0, 0) to (2, 0, 2).
fn square(uvs: Option<Vec<[f32; 2]>>) -> Shape {
    let data = MeshData {
        positions: vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 0.0, 2.0], [0.0, 0.0, 2.0]],
        uvs,
        triangles: vec![[0, 2, 1], [0, 3, 2]],
        ..MeshData::default()
    };
    Shape::Mesh(Arc::new(TriangleMesh::new(data, false).unwrap()))
}

#[test]
fn a_mesh_interpolates_its_file_s_texture_coordinates() {
    // The file's coordinates stretch the square over [0, 1]^2, v along -z (a flipped image).
    let mesh = square(Some(vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]));
    for (x, z) in [(0.5, 0.5), (1.5, 0.25), (0.25, 1.75)] {
        assert_uv(&hit_from_above(&mesh, Vec3A::new(x, 0.0, z)), (x / 2.0, 1.0 - z / 2.0));
    }
    // Without them, each triangle's barycentric coordinates, in [0, 1].
    let plain = hit_from_above(&square(None), Vec3A::new(1.5, 0.0, 0.25));
    assert!(
        plain.uv.cmpge(Vec2::ZERO).all() && plain.uv.cmple(Vec2::ONE).all() && plain.uv.x + plain.uv.y <= 1.0 + 1e-6
    );
}

#[test]
fn a_csg_gives_its_hit_child_s_coordinates() {
    let child = |shape| Primitive::new(shape, Transform::IDENTITY);
    let lens = Csg::new(
        CsgOperation::Intersection,
        vec![
            child(Shape::Box(AxisBox::new(Vec3A::splat(-1.0), Vec3A::splat(1.0)))),
            child(Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.2))),
        ],
    )
    .unwrap();
    // From above through the middle: the box's top face, at its centre.
    let top = hit_from_above(&Shape::Csg(lens), Vec3A::ZERO);
    assert_eq!(top.uv, Vec2::splat(0.5));
    assert_eq!(top.pattern_uv, Vec2::ZERO);
}

/// The bounded shapes of the property tests, and a torus.
fn bounded_shape() -> impl Strategy<Value = Shape> {
    prop_oneof![common::shape().prop_filter("bounded", |shape| shape.bounds().is_finite()), common::torus()]
}

/// The object axis that `hit`'s face lies across, if it is one of the faces whose pattern
/// coordinates are object units: a box's face, a disk, a cylinder's or cone's cap (whose
/// normals are exactly +-y, as no point of their sides' is).
fn flat_axis_face(shape: &Shape, hit: &LocalHit) -> Option<usize> {
    let n = hit.normal;
    let across_y = n.x == 0.0 && n.z == 0.0 && n.y != 0.0;
    match shape {
        Shape::Box(_) => Some(if n.x != 0.0 {
            0
        } else if n.y != 0.0 {
            1
        } else {
            2
        }),
        Shape::Disk(_) => Some(1),
        Shape::Cylinder(_) | Shape::Cone(_) if across_y => Some(1),
        _ => None,
    }
}

proptest! {
    /// Every hit on a bounded shape, from a ray aimed at a point of its bounds from far
    /// outside, has (u, v) in [0, 1]^2; its pattern coordinates are the same, except on
    /// the flat faces that measure in object units, where they are the point's own.
    #[test]
    fn a_bounded_shape_s_coordinates_lie_in_the_unit_square(
        shape in bounded_shape(),
        aim in common::vector(1.0),
        from in common::unit_vector(),
    ) {
        let bounds = shape.bounds();
        let target = bounds.min + (bounds.max - bounds.min) * (aim * 0.5 + 0.5);
        let origin = target + from * (1.0 + 2.0 * (bounds.max - bounds.min).length());
        let ray = Ray::new(origin, (target - origin).normalize());
        let mut hits: Vec<Candidate> = Vec::new();
        let _ = shape.for_each_hit(&ray, f32::INFINITY, &mut |candidate| {
            hits.push(candidate);
            std::ops::ControlFlow::Continue(())
        });
        for candidate in hits {
            let hit = shape.surface(&ray, &candidate);
            prop_assert!(
                hit.uv.cmpge(Vec2::ZERO).all() && hit.uv.cmple(Vec2::ONE).all(),
                "{}: uv {:?} at {:?}", shape.kind_name(), hit.uv, hit.point
            );
            if let Some(axis) = flat_axis_face(&shape, &hit) {
                let (u_axis, v_axis) = [(2, 1), (0, 2), (0, 1)][axis];
                prop_assert_eq!(hit.pattern_uv, Vec2::new(hit.point[u_axis], hit.point[v_axis]));
            } else if let Shape::Sphere(_) = shape {
                // The sphere's own turn, a quarter behind and the other way: u + pattern u
                // is 1/4 or 5/4.
                prop_assert_eq!(hit.pattern_uv.y, hit.uv.y);
                let sum = hit.uv.x + hit.pattern_uv.x;
                prop_assert!((sum - 0.25).abs() < 1e-5 || (sum - 1.25).abs() < 1e-5, "sphere: {:?}", hit);
            } else {
                prop_assert_eq!(hit.pattern_uv, hit.uv);
            }
        }
    }
}

#[test]
fn a_hit_s_texture_context_carries_its_coordinates_and_empty_differentials() {
    use glint_core::texture::{TextureContext, TextureDifferentials, UvFootprint};
    // A unit sphere moved to (0, 0, 5) and hit from the origin at its -z point, whose
    // object point is (0, 0, -1).
    let primitive =
        Primitive::new(Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::translation(Vec3A::new(0.0, 0.0, 5.0)));
    let ray = Ray::new(Vec3A::ZERO, Vec3A::Z);
    let candidate = primitive.intersect(&ray, f32::INFINITY).unwrap();
    let hit = primitive.surface_hit(&ray, &candidate, 0);
    let context = TextureContext::at(&hit);
    assert_eq!(context.object_point, hit.object_point);
    assert_relative_eq!(context.object_point.z, -1.0, epsilon = 1e-6);
    assert_eq!(context.normal, hit.shading_normal);
    assert_eq!((context.uv, context.pattern_uv), (hit.uv, hit.pattern_uv));
    // At -z: u = 1/4 around y, v = 1/2 on the equator.
    assert_relative_eq!(context.uv.x, 0.25, epsilon = 1e-6);
    assert_relative_eq!(context.uv.y, 0.5, epsilon = 1e-6);
    // No differentials yet: a point sample.
    let empty = TextureDifferentials {
        dpdu: Vec3A::ZERO,
        dpdv: Vec3A::ZERO,
        footprint: UvFootprint { along_x: Vec2::ZERO, along_y: Vec2::ZERO },
    };
    assert_eq!(context.differentials, empty);
    assert_eq!(context.differentials, TextureDifferentials::default());
    assert_eq!(TextureContext::at_object_point(Vec3A::ONE).differentials, empty);
}
