//! The hierarchy against brute force, and the triangle test's watertightness.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::bvh::TraversalStats;
use glint_core::geometry::{Intersect, MeshData, Primitive, Shape, TriangleMesh};
use glint_core::math::{Ray, Transform, Vec3A};
use glint_core::scene::SceneBuilder;
use proptest::prelude::*;
use std::ops::ControlFlow;
use std::sync::Arc;

fn point(range: f32) -> impl Strategy<Value = Vec3A> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3A::new(x, y, z))
}

fn direction() -> impl Strategy<Value = Vec3A> {
    point(1.0).prop_filter_map("not zero", |v| v.try_normalize())
}

/// A soup of up to 300 triangles, mostly small, some large, scattered in a box.
fn soup() -> impl Strategy<Value = MeshData> {
    proptest::collection::vec((point(10.0), point(1.5), point(1.5), prop::bool::weighted(0.05)), 1..300).prop_map(
        |triangles| {
            let mut data = MeshData::default();
            for (corner, a, b, large) in triangles {
                let scale = if large { 6.0 } else { 1.0 };
                let base = data.positions.len() as u32;
                data.positions.extend([corner, corner + a * scale, corner + b * scale].map(|p| p.to_array()));
                data.triangles.push([base, base + 1, base + 2]);
            }
            data
        },
    )
}

/// Every triangle of the data, tested one by one.
fn brute_force(data: &MeshData, ray: &Ray) -> Option<f32> {
    data.triangles
        .iter()
        .filter_map(|&[a, b, c]| {
            let triangle =
                glint_core::geometry::Triangle::new([a, b, c].map(|i| Vec3A::from_array(data.positions[i as usize])));
            triangle.intersect(ray, f32::INFINITY).map(|hit| hit.t)
        })
        .min_by(f32::total_cmp)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn closest_hit_and_occlusion_agree_with_brute_force(
        data in soup(),
        rays in proptest::collection::vec((point(14.0), direction()), 64),
    ) {
        let mut cleaned = data.clone();
        cleaned.drop_degenerate();
        prop_assume!(!cleaned.triangles.is_empty());
        let mesh = TriangleMesh::new(cleaned.clone(), false).unwrap();
        for (origin, direction) in rays {
            let ray = Ray::new(origin, direction);
            let expected = brute_force(&cleaned, &ray);
            let found = mesh.intersect(&ray, f32::INFINITY).map(|hit| hit.t);
            prop_assert_eq!(found, expected, "ray from {:?} along {:?}", origin, direction);
            prop_assert_eq!(mesh.occluded(&ray, f32::INFINITY), expected.is_some());
            if let Some(t) = expected {
                // Occlusion up to just before the nearest hit sees nothing.
                prop_assert!(!mesh.occluded(&ray, t * 0.999));
            }
            let mut every = Vec::new();
            let _ = mesh.for_each_hit(&ray, f32::INFINITY, &mut |hit| { every.push(hit.t); ControlFlow::Continue(()) });
            prop_assert_eq!(every.iter().copied().reduce(f32::min), expected);
        }
    }

    #[test]
    fn the_two_levels_agree_with_brute_force_through_instances(
        data in soup(),
        offsets in proptest::collection::vec(point(30.0), 1..6),
        rays in proptest::collection::vec((point(40.0), direction()), 32),
    ) {
        let mut cleaned = data.clone();
        cleaned.drop_degenerate();
        prop_assume!(!cleaned.triangles.is_empty());
        let mesh = Arc::new(TriangleMesh::new(cleaned.clone(), false).unwrap());
        let camera = glint_core::camera::Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 45.0).unwrap();
        let mut builder = SceneBuilder::new(camera);
        let material = builder.add_material(glint_core::material::Material::default());
        let instances: Vec<Transform> =
            offsets.iter().map(|offset| Transform::rotation_y(offset.x).then(&Transform::translation(*offset))).collect();
        for world_from_object in &instances {
            builder.add_object("instance", Shape::Mesh(mesh.clone()), *world_from_object, material, true).unwrap();
        }
        let scene = builder.build();
        for (origin, direction) in rays {
            let ray = Ray::new(origin, direction);
            let expected = instances
                .iter()
                .filter_map(|world_from_object| {
                    let primitive = Primitive::new(Shape::Mesh(mesh.clone()), *world_from_object);
                    primitive.intersect(&ray, f32::INFINITY).map(|hit| hit.t)
                })
                .min_by(f32::total_cmp);
            let mut stats = TraversalStats::default();
            let found = scene.closest_hit(&ray, f32::INFINITY, &mut stats).map(|hit| hit.t);
            prop_assert_eq!(found, expected);
            // A hit needs at least one triangle tested, inside at least one mesh node.
            if found.is_some() {
                prop_assert!(stats.items >= 1 && stats.nodes >= 1, "{stats:?}");
            }
            let occluded = scene.occluded(&ray, f32::INFINITY, &mut TraversalStats::default());
            prop_assert_eq!(occluded, expected.is_some());
        }
    }
}

/// Up to 64 rays from `origin`, fanned around the way to `target` like a tile of camera rays.
#[cfg(feature = "packets")]
fn fan() -> impl Strategy<Value = Vec<Ray>> {
    (point(40.0), point(10.0), proptest::collection::vec(point(0.05), 1..=64)).prop_map(|(origin, target, offsets)| {
        let axis = (target - origin).normalize_or(Vec3A::Z);
        offsets.into_iter().filter_map(|offset| (axis + offset).try_normalize()).map(|d| Ray::new(origin, d)).collect()
    })
}

#[cfg(feature = "packets")]
proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// A packet of rays from one point finds, for each ray, the object and distance its own
    /// query finds: through a mesh in world space (the packet walk), a moved instance of it
    /// and a sphere (ray by ray), and outside the hierarchy a plane and a tilted endless
    /// cylinder (whose bounds are infinite along its axis only, and in its own space).
    #[test]
    fn a_packet_finds_what_each_of_its_rays_finds_alone(data in soup(), offset in point(20.0), rays in fan()) {
        let mut cleaned = data.clone();
        cleaned.drop_degenerate();
        prop_assume!(!cleaned.triangles.is_empty() && !rays.is_empty());
        let mesh = Arc::new(TriangleMesh::new(cleaned, false).unwrap());
        let camera = glint_core::camera::Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 45.0).unwrap();
        let mut builder = SceneBuilder::new(camera);
        let material = builder.add_material(glint_core::material::Material::default());
        let moved = Transform::rotation_y(offset.y).then(&Transform::translation(offset));
        let ball = Shape::Sphere(glint_core::geometry::Sphere { center: -offset, radius: 3.0 });
        let endless = Shape::Cylinder(glint_core::geometry::Cylinder {
            radius: 2.0,
            bottom: f32::NEG_INFINITY,
            top: f32::INFINITY,
            capped: false,
        });
        for (shape, world_from_object) in [
            (Shape::Mesh(mesh.clone()), Transform::IDENTITY),
            (Shape::Mesh(mesh), moved),
            (ball, Transform::IDENTITY),
            (Shape::Plane(glint_core::geometry::Plane), Transform::translation(Vec3A::new(0.0, -15.0, 0.0))),
            (endless, Transform::rotation_z(1.2).then(&Transform::translation(offset * 0.5))),
        ] {
            builder.add_object("object", shape, world_from_object, material, true).unwrap();
        }
        let scene = builder.build();
        let mut found = vec![Some((glint_core::scene::ObjectId(99), -1.0)); rays.len()];
        scene.nearest_in_packet(&rays, f32::INFINITY, &mut found);
        for (ray, found) in rays.iter().zip(&found) {
            let alone = scene.nearest(ray, f32::INFINITY, &mut TraversalStats::default());
            prop_assert_eq!(*found, alone, "ray {:?}", ray);
        }
    }
}

/// A closed box of `cells x cells` squares per face, each split into two triangles, its
/// vertices shared: a mesh full of shared edges and vertices.
fn tessellated_cube(cells: u32) -> MeshData {
    let mut data = MeshData::default();
    let mut index = std::collections::HashMap::new();
    let mut vertex = |p: [i32; 3], data: &mut MeshData| -> u32 {
        *index.entry(p).or_insert_with(|| {
            data.positions.push(p.map(|c| c as f32 / cells as f32 * 2.0 - 1.0));
            (data.positions.len() - 1) as u32
        })
    };
    let n = cells as i32;
    for axis in 0..3 {
        for side in [0, n] {
            for i in 0..n {
                for j in 0..n {
                    let at = |di: i32, dj: i32| {
                        let mut p = [0; 3];
                        p[axis] = side;
                        p[(axis + 1) % 3] = i + di;
                        p[(axis + 2) % 3] = j + dj;
                        p
                    };
                    let [a, b, c, d] = [at(0, 0), at(1, 0), at(1, 1), at(0, 1)].map(|p| vertex(p, &mut data));
                    let (first, second) = if side == 0 { ([a, c, b], [a, d, c]) } else { ([a, b, c], [a, c, d]) };
                    data.triangles.extend([first, second]);
                }
            }
        }
    }
    data
}

/// How many crossings a ray makes with the mesh.
fn crossings(mesh: &TriangleMesh, ray: &Ray) -> usize {
    let mut count = 0;
    let _ = mesh.for_each_hit(ray, f32::INFINITY, &mut |_| {
        count += 1;
        ControlFlow::Continue(())
    });
    count
}

#[test]
fn rays_through_shared_edges_and_vertices_never_leak_out_of_a_closed_mesh() {
    // Watertight means no ray slips between neighbouring triangles. (A ray exactly through
    // a shared edge or vertex may be counted by every triangle there: the edge functions
    // include the boundary on both sides, Woop et al. 2013, section 4.)
    let mesh = TriangleMesh::new(tessellated_cube(8), false).unwrap();
    assert!(mesh.report().closed, "{:?}", mesh.report());
    let mut aimed = 0;
    for face in 0..3 {
        for i in 0..=16 {
            for j in 0..=16 {
                // Every grid vertex and edge midpoint of three faces of the cube.
                let (u, v) = (i as f32 / 8.0 - 1.0, j as f32 / 8.0 - 1.0);
                let target = match face {
                    0 => Vec3A::new(u, v, 1.0),
                    1 => Vec3A::new(1.0, u, v),
                    _ => Vec3A::new(u, -1.0, v),
                };
                let from_inside = Ray::new(Vec3A::new(0.01, -0.02, 0.03), target - Vec3A::new(0.01, -0.02, 0.03));
                assert!(crossings(&mesh, &from_inside) >= 1, "leaked out towards {target:?}");
                let outside = target * 3.0 + Vec3A::new(0.3, 0.7, -0.2);
                let from_outside = Ray::new(outside, target - outside);
                assert!(crossings(&mesh, &from_outside) >= 1, "leaked in towards {target:?}");
                aimed += 1;
            }
        }
    }
    assert_eq!(aimed, 3 * 17 * 17);
    // Axis-parallel rays from inside, exactly through every interior vertex and edge
    // midpoint of the far face's grid.
    for i in 1..16 {
        for j in 1..16 {
            let (u, v) = (i as f32 / 8.0 - 1.0, j as f32 / 8.0 - 1.0);
            let along_z = Ray::new(Vec3A::new(u, v, 0.0), Vec3A::Z);
            assert!(crossings(&mesh, &along_z) >= 1, "leaked at ({u}, {v})");
        }
    }
}

/// Every hit of the ray on the mesh, as `(t, part)`.
fn every_hit(mesh: &TriangleMesh, ray: &Ray) -> Vec<(f32, u32)> {
    let mut hits = Vec::new();
    let _ = mesh.for_each_hit(ray, f32::INFINITY, &mut |candidate| {
        hits.push((candidate.t, candidate.part));
        ControlFlow::Continue(())
    });
    hits
}

#[test]
fn of_hits_at_one_distance_the_nearest_is_the_lowest_part_alone_and_in_a_packet() {
    // Rays from one point outside the cube exactly through the grid vertices and edge
    // midpoints of the three faces it sees: where two or more triangles are hit at one
    // distance, the walk may reach any of them first; the nearest must be the lowest part
    // (`Candidate::precedes`), alone and in packets of up to 64 rays alike.
    let mesh = TriangleMesh::new(tessellated_cube(8), false).unwrap();
    let origin = Vec3A::new(3.1, 2.7, -2.2);
    let mut rays = Vec::new();
    for face in 0..3 {
        for i in 0..=16 {
            for j in 0..=16 {
                let (u, v) = (i as f32 / 8.0 - 1.0, j as f32 / 8.0 - 1.0);
                let target = match face {
                    0 => Vec3A::new(u, v, -1.0),
                    1 => Vec3A::new(1.0, u, v),
                    _ => Vec3A::new(u, 1.0, v),
                };
                rays.push(Ray::new(origin, (target - origin).normalize()));
            }
        }
    }
    let mut ties = 0;
    let mut expected = Vec::new();
    for ray in &rays {
        let hits = every_hit(&mesh, ray);
        let first = hits.iter().copied().min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        ties += usize::from(first.is_some_and(|(t, _)| hits.iter().filter(|hit| hit.0 == t).count() > 1));
        let alone = mesh.intersect(ray, f32::INFINITY).map(|candidate| (candidate.t, candidate.part));
        assert_eq!(alone, first, "{ray:?}: {hits:?}");
        expected.push(first);
    }
    assert!(ties > 100, "only {ties} rays of {} meet a tie", rays.len());
    #[cfg(feature = "packets")]
    for (chunk, expected) in
        rays.chunks(glint_core::bvh::PACKET_RAYS).zip(expected.chunks(glint_core::bvh::PACKET_RAYS))
    {
        let packet = glint_core::bvh::RayPacket::new(chunk).unwrap();
        let mut limits = [-1.0; glint_core::bvh::PACKET_RAYS];
        limits[..chunk.len()].fill(f32::INFINITY);
        let mut found = vec![None; chunk.len()];
        mesh.nearest_in_packet(&packet, &mut limits, &mut |ray, candidate| {
            found[ray] = Some((candidate.t, candidate.part));
        });
        assert_eq!(found, expected);
    }
}

/// A scene of `shapes`, untransformed, objects numbered in order.
fn scene_of(shapes: Vec<Shape>) -> glint_core::scene::Scene {
    let camera = glint_core::camera::Camera::look_at(Vec3A::ZERO, Vec3A::Z, Vec3A::Y, 45.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let material = builder.add_material(glint_core::material::Material::default());
    for shape in shapes {
        builder.add_object("object", shape, Transform::IDENTITY, material, true).unwrap();
    }
    builder.build()
}

/// Which object each ray from `origin` towards `targets` hits nearest, checked (with the
/// `packets` feature) to be what the rays find in one packet too.
fn nearest_objects_alone_and_in_a_packet(
    scene: &glint_core::scene::Scene,
    origin: Vec3A,
    targets: &[Vec3A],
) -> Vec<Option<u32>> {
    let rays: Vec<Ray> = targets.iter().map(|target| Ray::new(origin, (*target - origin).normalize())).collect();
    let alone: Vec<_> =
        rays.iter().map(|ray| scene.nearest(ray, f32::INFINITY, &mut TraversalStats::default())).collect();
    #[cfg(feature = "packets")]
    {
        assert!(glint_core::bvh::RayPacket::new(&rays).is_some(), "the rays make no packet");
        let mut found = vec![None; rays.len()];
        scene.nearest_in_packet(&rays, f32::INFINITY, &mut found);
        for ((ray, found), alone) in rays.iter().zip(&found).zip(&alone) {
            assert_eq!(found, alone, "{ray:?}");
        }
    }
    alone.iter().map(|found| found.map(|(object, _)| object.0)).collect()
}

#[test]
fn of_coincident_objects_the_nearest_is_the_lowest_alone_and_in_a_packet() {
    // Twelve balls in a row, each given twice (objects i and 23 - i are the same ball), so
    // the hierarchy holds pairs of equal boxes: whichever of a pair the walk tests first,
    // a ray into a ball must name the lower object of the pair. The rays come from far off
    // to one side, so that their directions agree in sign and make one packet, and each
    // meets only the ball it is aimed at.
    let center = |i: usize| Vec3A::new(i as f32 * 2.5 - 14.0, 0.0, 10.0);
    let balls = (0..24).map(|object| {
        Shape::Sphere(glint_core::geometry::Sphere { center: center(object.min(23 - object)), radius: 1.0 })
    });
    let scene = scene_of(balls.collect());
    let targets: Vec<Vec3A> =
        (0..48).map(|k| center(k / 4) + Vec3A::new((k % 4) as f32 * 0.3 - 0.45, 0.2, -0.5)).collect();
    let objects = nearest_objects_alone_and_in_a_packet(&scene, Vec3A::new(-30.0, 0.5, -40.0), &targets);
    let expected: Vec<Option<u32>> = (0..48).map(|k| Some(k / 4)).collect();
    assert_eq!(objects, expected);
}

#[test]
fn a_disk_in_the_floor_plane_is_the_nearest_though_the_plane_is_tested_first() {
    // Object 0 a disk, object 1 the plane it lies in: every ray tests the unbounded plane
    // before the hierarchy's disk, and meets both at the same distance (both compute
    // `-o.y / d.y`); the lower object must win alone and in a packet.
    let disk = Shape::Disk(glint_core::geometry::Disk { radius: 50.0, inner_radius: 0.0 });
    let scene = scene_of(vec![disk, Shape::Plane(glint_core::geometry::Plane)]);
    let targets: Vec<Vec3A> = (0..64).map(|k| Vec3A::new((k % 8) as f32 - 3.5, 0.0, (k / 8) as f32 + 0.5)).collect();
    let objects = nearest_objects_alone_and_in_a_packet(&scene, Vec3A::new(-4.0, 3.0, -3.0), &targets);
    assert_eq!(objects, vec![Some(0); 64]);
}
