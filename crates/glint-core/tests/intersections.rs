//! Ray-shape intersections under transforms, against analytic answers.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::geometry::{AxisBox, Candidate, Plane, Primitive, Shape, Sphere, Triangle};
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

#[test]
fn a_record_without_uv_differs_from_the_full_one_in_uv_alone() {
    use glint_core::geometry::{Capsule, Cone, Csg, CsgOperation, Cylinder, Disk, SurfaceHit, Torus, UvNeed};
    // A tumbler: a cylinder minus a narrower one moved up, whose hits are its children's.
    let outer = Primitive::new(
        Shape::Cylinder(Cylinder { radius: 0.8, bottom: -1.0, top: 1.0, capped: true }),
        Transform::IDENTITY,
    );
    let inner = Primitive::new(
        Shape::Cylinder(Cylinder { radius: 0.6, bottom: -1.0, top: 1.0, capped: true }),
        Transform::translation(Vec3A::new(0.0, 0.3, 0.0)),
    );
    let tumbler = Csg::new(CsgOperation::Difference, vec![outer, inner]).unwrap();
    let shapes = [
        Shape::Csg(tumbler),
        Shape::Sphere(Sphere::new(Vec3A::new(0.1, 0.2, -0.1), 1.0)),
        Shape::Cylinder(Cylinder { radius: 0.8, bottom: -1.0, top: 1.0, capped: true }),
        Shape::Cone(Cone { bottom_radius: 1.0, top_radius: 0.3, height: 1.5, capped: true }),
        Shape::Capsule(Capsule { radius: 0.5, length: 1.0 }),
        Shape::Torus(Torus { major_radius: 1.0, minor_radius: 0.3 }),
        Shape::Box(AxisBox::new(Vec3A::new(-0.9, -1.0, -0.7), Vec3A::new(0.8, 1.1, 0.6))),
        Shape::Disk(Disk { radius: 3.0, inner_radius: 0.2 }),
    ];
    for shape in shapes {
        let name = shape.kind_name();
        let primitive = Primitive::new(shape, Transform::rotation_y(0.3));
        let mut hits = 0;
        let mut varied_uv = std::collections::HashSet::new();
        let mut varied_points = std::collections::HashSet::new();
        for step in 0..400 {
            // Rays from a ring around the shape, aimed at points scattered through it.
            let angle = step as f32 * 0.37;
            let origin = Vec3A::new(4.0 * angle.cos(), (step % 9) as f32 * 0.4 - 1.6, 4.0 * angle.sin());
            let target = Vec3A::new(((step * 7) % 11) as f32 * 0.1 - 0.5, ((step * 3) % 13) as f32 * 0.15 - 0.9, 0.0);
            let ray = Ray::new(origin, (target - origin).normalize());
            let Some(candidate) = primitive.intersect(&ray, f32::INFINITY) else { continue };
            let full = primitive.surface_hit(&ray, &candidate, 0);
            let without = primitive.surface_hit_with(&ray, &candidate, 0, UvNeed::Unneeded);
            assert_eq!(SurfaceHit { uv: full.uv, pattern_uv: full.pattern_uv, ..without }, full, "{name}, ray {step}");
            assert_eq!(full, primitive.surface_hit_with(&ray, &candidate, 0, UvNeed::Needed));
            varied_uv.insert((full.uv.x.to_bits(), full.uv.y.to_bits()));
            varied_points.insert(full.point.to_array().map(f32::to_bits));
            hits += 1;
        }
        assert!(hits > 100, "{name}: only {hits} hits");
        // The full records really carry coordinates, different nearly wherever the points
        // are (rays aimed at a target on the disk's plane all meet it there, and a division
        // by the disk's width can round two neighbouring points to one fraction).
        assert!(
            varied_uv.len() * 10 >= varied_points.len() * 9,
            "{name}: {} of {}",
            varied_uv.len(),
            varied_points.len()
        );
    }
}

#[test]
fn a_scene_computes_surface_coordinates_only_for_objects_whose_material_reads_them() {
    use glint_core::camera::Camera;
    use glint_core::material::Material;
    use glint_core::math::Color;
    use glint_core::scene::{ObjectId, SceneBuilder};
    use glint_core::texture::{Checker, PatternFrame, PatternSpace, Texture};
    let checker = |space| {
        Texture::Checker(Checker {
            colors: [Color::WHITE, Color::BLACK],
            frame: PatternFrame { space, pattern_from_object: Transform::IDENTITY },
        })
    };
    let mut builder = SceneBuilder::new(Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 45.0).unwrap());
    let materials = [
        builder.add_material(Material { color: checker(PatternSpace::Surface), ..Material::default() }),
        builder.add_material(Material { color: checker(PatternSpace::Solid), ..Material::default() }),
        builder.add_material(Material::default()),
    ];
    for (index, material) in materials.into_iter().enumerate() {
        let center = Vec3A::new(3.0 * index as f32, 0.0, 0.0);
        builder
            .add_object("ball", Shape::Sphere(Sphere::new(center, 1.0)), Transform::IDENTITY, material, true)
            .unwrap();
    }
    let scene = builder.build();
    for index in 0..3u32 {
        // From above the ball, a little off its top: u = 0.5 + atan2(0.1, 0.1) / 2 pi = 0.625.
        let ray = Ray::new(Vec3A::new(3.0 * index as f32 + 0.1, 5.0, 0.1), -Vec3A::Y);
        let hit = scene.closest_hit(&ray, f32::INFINITY, &mut glint_core::bvh::Uncounted).unwrap();
        assert_eq!(ObjectId(hit.primitive), ObjectId(index));
        let full = scene.primitives()[index as usize].surface_hit(&ray, &Candidate::at(hit.t), index);
        assert_relative_eq!(full.uv.x, 0.625, epsilon = 1e-6);
        let (expected_uv, expected_pattern_uv) = if index == 0 {
            (full.uv, full.pattern_uv)
        } else {
            (glint_core::math::Vec2::ZERO, glint_core::math::Vec2::ZERO)
        };
        assert_eq!(
            hit,
            glint_core::geometry::SurfaceHit { uv: expected_uv, pattern_uv: expected_pattern_uv, ..full },
            "ball {index}"
        );
    }
}
