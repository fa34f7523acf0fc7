//! Shadow feelers through their light's buffer, to a point light or a directional one, find
//! what they find down the hierarchy: the same light, blocked or attenuated alike; camera
//! rays through the camera's vista buffer find the same hits.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use glint_core::bvh::{TraversalStats, Uncounted};
use glint_core::camera::Camera;
use glint_core::geometry::{Plane, Shape, Sphere};
use glint_core::light::{DirectionalLight, Falloff, Light, PointLight};
use glint_core::material::Material;
use glint_core::math::{Color, Ray, Transform, Vec3A};
use glint_core::scene::{Scene, SceneBuilder};
use glint_core::texture::Texture;
use proptest::prelude::*;

const LIGHT: Vec3A = Vec3A::new(0.5, 3.0, -0.5);

/// A floor, then 64 balls on a grid around and below the light, every third of glass (some
/// overlapping their neighbours), one that casts no shadow, 8 small balls on the floor, and
/// a glass ball around the light itself.
/// The directional light shines down and a little sideways: towards it is up and back.
const TOWARDS_SUN: Vec3A = Vec3A::new(-0.19245009, 0.9622505, -0.19245009);

const EYE: Vec3A = Vec3A::new(0.0, 6.0, -12.0);

fn balls_around_a_light() -> Scene {
    let camera = Camera::look_at(EYE, Vec3A::ZERO, Vec3A::Y, 50.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let glass = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        transparency: Color::new(0.9, 0.8, 0.7),
        ior: 1.5,
        ..Material::default()
    });
    let matte = builder.add_material(Material::default());
    builder.add_object("floor", Shape::Plane(Plane), Transform::translation(-Vec3A::Y), matte, true).unwrap();
    for index in 0..64 {
        let center = Vec3A::new((index % 8) as f32 - 3.5, ((index * 5) % 3) as f32 * 0.7, (index / 8) as f32 - 3.5);
        let radius = 0.3 + 0.05 * (index % 5) as f32;
        let material = if index % 3 == 0 { glass } else { matte };
        let shape = Shape::Sphere(Sphere::new(center, radius));
        builder.add_object(format!("ball {index}"), shape, Transform::IDENTITY, material, index != 10).unwrap();
    }
    // Balls resting on the floor: a ray that grazes one meets the floor just behind it.
    for index in 0..8 {
        let ball = Shape::Sphere(Sphere::new(Vec3A::new(index as f32 - 3.5, -0.8, -4.5), 0.2));
        builder.add_object(format!("pebble {index}"), ball, Transform::IDENTITY, matte, true).unwrap();
    }
    let around = Shape::Sphere(Sphere::new(LIGHT + Vec3A::new(0.1, 0.0, 0.0), 0.4));
    builder.add_object("around the light", around, Transform::IDENTITY, glass, true).unwrap();
    builder.add_light(Light::Point(PointLight {
        position: LIGHT,
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }));
    builder.add_light(Light::Directional(DirectionalLight {
        direction: -TOWARDS_SUN,
        color: Color::WHITE,
        intensity: 1.0,
        ambient: Color::BLACK,
    }));
    builder.build()
}

/// Blocked alike, free alike, and attenuated alike up to the order of the factors' products.
fn same_light(walked: Color, looked_up: Color, origin: Vec3A) -> Result<(), TestCaseError> {
    prop_assert_eq!(walked.is_black(), looked_up.is_black());
    prop_assert_eq!(walked == Color::WHITE, looked_up == Color::WHITE);
    let difference =
        walked.to_array().iter().zip(looked_up.to_array()).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    prop_assert!(difference < 1e-6, "{walked:?} against {looked_up:?} from {origin}");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_feeler_through_the_light_buffer_sees_what_it_sees_down_the_hierarchy(
        origins in prop::collection::vec((-5.0f32..5.0, -1.0f32..3.0, -5.0f32..5.0), 64),
    ) {
        let scene = balls_around_a_light();
        for (x, y, z) in origins {
            let origin = Vec3A::new(x, y, z);
            let feeler = Ray::new(origin, LIGHT - origin);
            let walked = scene.transmittance(&feeler, 1.0, &mut Uncounted);
            let looked_up = scene.transmittance_to_light(0, &feeler, 0.0, 1.0, None, &mut Uncounted);
            same_light(walked, looked_up, origin)?;
        }
    }
}

#[test]
fn feelers_through_the_light_buffer_walk_no_nodes_and_test_about_as_many_objects() {
    let scene = balls_around_a_light();
    let (mut walked, mut looked_up) = (TraversalStats::default(), TraversalStats::default());
    let mut blocked = 0;
    for step in 0..2_000 {
        let angle = step as f32 * 0.37;
        let origin = Vec3A::new(4.5 * angle.cos(), -0.99 + (step % 11) as f32 * 0.05, 4.5 * angle.sin());
        let feeler = Ray::new(origin, LIGHT - origin);
        let through = scene.transmittance(&feeler, 1.0, &mut walked);
        assert_eq!(through, scene.transmittance_to_light(0, &feeler, 0.0, 1.0, None, &mut looked_up));
        blocked += usize::from(through.is_black());
    }
    // A feeler from the floor near the grid's edge meets a ball now and then.
    assert!(blocked > 100 && blocked < 1_900, "{blocked} of 2,000 blocked");
    assert_eq!(looked_up.nodes, 0);
    assert!(walked.nodes >= 2_000);
    // The buffer tests the objects whose boxes the feeler enters, as the hierarchy does, so
    // the counts differ only by the order in which the walks meet a blocker.
    let (walked_items, looked_up_items) = (walked.items as f64, looked_up.items as f64);
    assert!((looked_up_items / walked_items - 1.0).abs() < 0.25, "{looked_up_items} against {walked_items}");
}

/// The nearest hit by testing every object, in order: the first of equal distances wins.
fn nearest_of_all(scene: &Scene, ray: &Ray) -> Option<(u32, f32)> {
    let mut nearest: Option<(u32, f32)> = None;
    for (index, primitive) in scene.primitives().iter().enumerate() {
        let limit = nearest.map_or(f32::INFINITY, |(_, t)| t);
        if let Some(candidate) = primitive.intersect(ray, limit) {
            nearest = Some((index as u32, candidate.t));
        }
    }
    nearest
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_camera_ray_through_the_vista_buffer_finds_the_hit_it_finds_down_the_hierarchy(
        directions in prop::collection::vec((-1.0f32..1.0, -1.0f32..0.3, 0.2f32..1.0), 64),
    ) {
        let scene = balls_around_a_light();
        for (x, y, z) in directions {
            let ray = Ray::new(EYE, Vec3A::new(x, y, z).normalize());
            let looked_up = scene.closest_hit(&ray, f32::INFINITY, &mut Uncounted).map(|hit| (hit.primitive, hit.t));
            prop_assert_eq!(looked_up, nearest_of_all(&scene, &ray));
        }
    }
}

#[test]
fn rays_from_the_eye_take_the_vista_buffer_and_others_walk_the_hierarchy() {
    let scene = balls_around_a_light();
    let (mut from_eye, mut elsewhere) = (TraversalStats::default(), TraversalStats::default());
    let mut hits = 0;
    for step in 0..1_000 {
        let (column, row) = ((step % 40) as f32 / 40.0, (step / 40) as f32 / 25.0);
        let direction = (Vec3A::new(column - 0.5, -0.2 - 0.6 * row, 1.0)).normalize();
        let from_eye_hit = scene.closest_hit(&Ray::new(EYE, direction), f32::INFINITY, &mut from_eye);
        hits += usize::from(from_eye_hit.is_some());
        // A ray from anywhere else is no camera ray of this camera: it takes the hierarchy.
        let _ = scene.closest_hit(&Ray::new(EYE + Vec3A::X, direction), f32::INFINITY, &mut elsewhere);
    }
    assert!(hits > 500, "{hits} of 1,000 hit");
    assert_eq!(from_eye.nodes, 0);
    assert!(from_eye.items >= 1_000, "the floor, at least, is tested by every ray");
    assert!(elsewhere.nodes >= 1_000);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_feeler_to_a_directional_light_through_its_buffer_sees_what_it_sees_down_the_hierarchy(
        origins in prop::collection::vec((-6.0f32..6.0, -1.0f32..3.0, -6.0f32..6.0), 64),
    ) {
        let scene = balls_around_a_light();
        for (x, y, z) in origins {
            let origin = Vec3A::new(x, y, z);
            let feeler = Ray::new(origin, TOWARDS_SUN);
            let walked = scene.transmittance(&feeler, f32::INFINITY, &mut Uncounted);
            let looked_up = scene.transmittance_to_light(1, &feeler, 0.0, f32::INFINITY, None, &mut Uncounted);
            same_light(walked, looked_up, origin)?;
        }
    }
}

#[test]
fn feelers_to_a_directional_light_walk_no_nodes_and_others_walk_the_hierarchy() {
    let scene = balls_around_a_light();
    let (mut along, mut askew) = (TraversalStats::default(), TraversalStats::default());
    let mut blocked = 0;
    for step in 0..2_000 {
        let origin = Vec3A::new((step % 50) as f32 * 0.2 - 5.0, -0.99, (step / 50) as f32 * 0.25 - 5.0);
        let through =
            scene.transmittance_to_light(1, &Ray::new(origin, TOWARDS_SUN), 0.0, f32::INFINITY, None, &mut along);
        blocked += usize::from(through.is_black());
        // Not the light's own direction: no feeler of it, so down the hierarchy.
        let _ = scene.transmittance_to_light(1, &Ray::new(origin, Vec3A::Y), 0.0, f32::INFINITY, None, &mut askew);
    }
    assert!(blocked > 100 && blocked < 1_900, "{blocked} of 2,000 blocked");
    assert_eq!(along.nodes, 0);
    assert!(askew.nodes >= 2_000);
}
