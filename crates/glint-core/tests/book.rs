//! The Ray Tracer Challenge's published expectations, as whole scenes traced with the book's
//! shading model (`ShadingModel::RayTracerChallenge`). Each test names the book's scenario
//! (chapters 7, 8 and 11) and compares at the tolerance, 1e-4 on linear colour. A
//! "ray" of the book is the camera ray of a one-pixel image looking along it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::camera::{Camera, FieldOfView};
use glint_core::explain::{PixelExplanation, RayNode, explain_pixel};
use glint_core::geometry::{Plane, Shape, Sphere};
use glint_core::integrator::{Interface, RayKind, ShadingModel, TracerOptions};
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::material::Material;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderSettings, Unobserved, render};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;

const TOLERANCE: f32 = 1e-4;

fn assert_color(got: Color, expected: [f32; 3]) {
    let got = got.to_array();
    assert!(
        got.iter().zip(expected).all(|(got, expected)| (got - expected).abs() <= TOLERANCE),
        "got {got:?}, the book says {expected:?}"
    );
}

/// The book's material defaults (chapter 6).
fn book_material(color: [f32; 3]) -> Material {
    Material {
        color: Texture::Solid(Color::from_array(color)),
        ambient: Color::gray(0.1),
        diffuse: 0.9,
        specular: Color::gray(0.9),
        shininess: 200.0,
        ..Material::default()
    }
}

fn light(at: [f32; 3]) -> Light {
    Light::Point(PointLight {
        position: Vec3A::from_array(at),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    })
}

/// A scene builder whose camera is the book's ray from `origin` along `direction`.
fn looking(origin: [f32; 3], direction: [f32; 3]) -> SceneBuilder {
    let origin = Vec3A::from_array(origin);
    let direction = Vec3A::from_array(direction);
    let up = if direction.cross(Vec3A::Y).length() > 1e-3 { Vec3A::Y } else { Vec3A::Z };
    let camera = Camera::looking(origin, origin + direction, up, FieldOfView::LongerSideRadians(1.0)).unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    builder
}

/// The book's "default world" (chapter 7): a light at (-10, 10, -10); a unit sphere of colour
/// (0.8, 1.0, 0.6), diffuse 0.7, specular 0.2; and inside it a sphere scaled by 0.5.
/// `outer` and `inner` adjust the two materials.
fn default_world(builder: &mut SceneBuilder, outer: impl FnOnce(&mut Material), inner: impl FnOnce(&mut Material)) {
    builder.add_light(light([-10.0, 10.0, -10.0]));
    let mut first = Material { diffuse: 0.7, specular: Color::gray(0.2), ..book_material([0.8, 1.0, 0.6]) };
    outer(&mut first);
    let mut second = book_material([1.0, 1.0, 1.0]);
    inner(&mut second);
    let (first, second) = (builder.add_material(first), builder.add_material(second));
    let unit = || Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0));
    builder.add_object("outer", unit(), Transform::IDENTITY, first, true).unwrap();
    let half = Transform::scale(Vec3A::splat(0.5)).unwrap();
    builder.add_object("inner", unit(), half, second, true).unwrap();
}

fn book_settings(width: u32, height: u32) -> RenderSettings {
    RenderSettings {
        width,
        height,
        samples_per_axis: 1,
        tracer: TracerOptions {
            model: ShadingModel::RayTracerChallenge,
            max_depth: 5,
            min_weight: 0.0,
            ..TracerOptions::default()
        },
        ..RenderSettings::default()
    }
}

/// The one pixel's tree, checked against the render bit for bit.
fn traced(scene: &Scene) -> PixelExplanation {
    let settings = book_settings(1, 1);
    let explanation = explain_pixel(scene, &settings, 0, 0).unwrap();
    let rendered = render(scene, &settings, &Unobserved).unwrap().film.pixel(0, 0);
    assert_eq!(explanation.pixel_color.to_array().map(f32::to_bits), rendered.to_array().map(f32::to_bits));
    explanation
}

fn color_at(builder: SceneBuilder) -> Color {
    traced(&builder.build()).pixel_color
}

#[test]
fn the_color_when_a_ray_hits_and_when_it_misses() {
    // "The color when a ray hits": (0.38066, 0.47583, 0.2855).
    let mut hits = looking([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
    default_world(&mut hits, |_| {}, |_| {});
    assert_color(color_at(hits), [0.38066, 0.47583, 0.2855]);
    // "The color when a ray misses": black, whatever glint's background would be.
    let mut misses = looking([0.0, 0.0, -5.0], [0.0, 1.0, 0.0]);
    default_world(&mut misses, |_| {}, |_| {});
    assert_color(color_at(misses), [0.0, 0.0, 0.0]);
}

#[test]
fn the_color_with_an_intersection_behind_the_ray() {
    // Both ambients 1, the ray from inside the outer sphere towards the inner one: the
    // inner sphere's colour (its far side is in the outer sphere's shadow: ambient only).
    let mut builder = looking([0.0, 0.0, 0.75], [0.0, 0.0, -1.0]);
    default_world(&mut builder, |outer| outer.ambient = Color::WHITE, |inner| inner.ambient = Color::WHITE);
    assert_color(color_at(builder), [1.0, 1.0, 1.0]);
}

#[test]
fn shading_an_intersection_from_the_inside() {
    // The light at (0, 0.25, 0), the ray from the centre along +z meets the inner sphere
    // from inside at t = 0.5: (0.90498, 0.90498, 0.90498).
    let mut builder = looking([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    builder.add_light(light([0.0, 0.25, 0.0]));
    let first =
        builder.add_material(Material { diffuse: 0.7, specular: Color::gray(0.2), ..book_material([0.8, 1.0, 0.6]) });
    let second = builder.add_material(book_material([1.0, 1.0, 1.0]));
    let unit = || Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0));
    builder.add_object("outer", unit(), Transform::IDENTITY, first, true).unwrap();
    builder.add_object("inner", unit(), Transform::scale(Vec3A::splat(0.5)).unwrap(), second, true).unwrap();
    let explanation = traced(&builder.build());
    assert!(explanation.trees[0].hit().unwrap().inside);
    assert_color(explanation.pixel_color, [0.90498, 0.90498, 0.90498]);
}

#[test]
fn shade_hit_is_given_an_intersection_in_shadow() {
    // Chapter 8: the light at (0, 0, -10), a sphere at the origin and one at z = 10; the ray
    // from (0, 0, 5) along +z hits the second, whose lit side the first shadows: 0.1.
    let mut builder = looking([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
    builder.add_light(light([0.0, 0.0, -10.0]));
    let plain = builder.add_material(book_material([1.0, 1.0, 1.0]));
    let unit = || Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0));
    builder.add_object("s1", unit(), Transform::IDENTITY, plain, true).unwrap();
    builder.add_object("s2", unit(), Transform::translation(Vec3A::new(0.0, 0.0, 10.0)), plain, true).unwrap();
    assert_color(color_at(builder), [0.1, 0.1, 0.1]);
}

#[test]
fn rendering_the_default_world_with_the_book_s_camera() {
    // Chapter 7: an 11 x 11 camera with a field of view of pi / 2 from (0, 0, -5) towards
    // the origin; pixel (5, 5) is (0.38066, 0.47583, 0.2855).
    let camera = Camera::looking(
        Vec3A::new(0.0, 0.0, -5.0),
        Vec3A::ZERO,
        Vec3A::Y,
        FieldOfView::LongerSideRadians(std::f32::consts::FRAC_PI_2),
    )
    .unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    default_world(&mut builder, |_| {}, |_| {});
    let image = render(&builder.build(), &book_settings(11, 11), &Unobserved).unwrap().film;
    assert_color(image.pixel(5, 5), [0.38066, 0.47583, 0.2855]);
    // The corner looks past the spheres: black.
    assert_color(image.pixel(0, 0), [0.0, 0.0, 0.0]);
}

/// The default world with a plane at y = -1 made of `floor`, and the ray from (0, 0, -3)
/// down at 45 degrees onto it (chapter 11's reflection and refraction cases).
fn world_with_floor(floor: Material, more: impl FnOnce(&mut SceneBuilder)) -> PixelExplanation {
    let half = std::f32::consts::FRAC_1_SQRT_2;
    let mut builder = looking([0.0, 0.0, -3.0], [0.0, -half, half]);
    default_world(&mut builder, |_| {}, |_| {});
    let floor = builder.add_material(floor);
    builder
        .add_object("floor", Shape::Plane(Plane), Transform::translation(Vec3A::new(0.0, -1.0, 0.0)), floor, true)
        .unwrap();
    more(&mut builder);
    traced(&builder.build())
}

fn child(node: &RayNode, kind: RayKind) -> &RayNode {
    node.children.iter().find(|child| child.kind == kind).unwrap()
}

#[test]
fn shade_hit_with_a_reflective_material() {
    // "The reflected color for a reflective material": (0.19032, 0.2379, 0.14274), and
    // "shade_hit() with a reflective material": (0.87677, 0.92436, 0.82918).
    let explanation =
        world_with_floor(Material { reflective: Color::gray(0.5), ..book_material([1.0, 1.0, 1.0]) }, |_| {});
    let reflected = child(&explanation.trees[0], RayKind::Reflected);
    assert_color(reflected.coefficient * reflected.color, [0.19032, 0.2379, 0.14274]);
    assert_color(explanation.pixel_color, [0.87677, 0.92436, 0.82918]);
}

/// The red ball under the transparent floor of chapter 11: colour (1, 0, 0), ambient 0.5,
/// at (0, -3.5, -0.5).
fn ball_under_the_floor(builder: &mut SceneBuilder) {
    let red = builder.add_material(Material { ambient: Color::gray(0.5), ..book_material([1.0, 0.0, 0.0]) });
    let place = Transform::translation(Vec3A::new(0.0, -3.5, -0.5));
    builder.add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), place, red, true).unwrap();
}

#[test]
fn shade_hit_with_a_transparent_material_with_and_without_schlick() {
    let glassy = Material { transparency: Color::gray(0.5), ior: 1.5, ..book_material([1.0, 1.0, 1.0]) };
    // "shade_hit() with a transparent material": (0.93642, 0.68642, 0.68642).
    let explanation = world_with_floor(glassy.clone(), ball_under_the_floor);
    let Some(Interface::Refraction { mu1, mu2 }) = explanation.trees[0].hit().unwrap().interface else { panic!() };
    assert_eq!((mu1, mu2), (1.0, 1.5));
    assert_color(explanation.pixel_color, [0.93642, 0.68642, 0.68642]);
    // "shade_hit() with a reflective, transparent material" (Schlick): (0.93391, 0.69643, 0.69243).
    let both = Material { reflective: Color::gray(0.5), ..glassy };
    assert_color(world_with_floor(both, ball_under_the_floor).pixel_color, [0.93391, 0.69643, 0.69243]);
}

#[test]
fn finding_n1_and_n2_at_various_intersections() {
    // Chapter 11: glass spheres A (scaled 2, index 1.5), B (at z = -0.25, 2.0) and C (at
    // z = 0.25, 2.5); the ray from (0, 0, -4) along +z crosses A, B, C, B, C, A. The T
    // chain's interfaces are the book's table.
    let mut builder = looking([0.0, 0.0, -4.0], [0.0, 0.0, 1.0]);
    builder.add_light(light([-10.0, 10.0, -10.0]));
    let glass = |ior: f32| Material { transparency: Color::WHITE, ior, ..book_material([1.0, 1.0, 1.0]) };
    let unit = || Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0));
    let (a, b, c) =
        (builder.add_material(glass(1.5)), builder.add_material(glass(2.0)), builder.add_material(glass(2.5)));
    builder.add_object("A", unit(), Transform::scale(Vec3A::splat(2.0)).unwrap(), a, true).unwrap();
    builder.add_object("B", unit(), Transform::translation(Vec3A::new(0.0, 0.0, -0.25)), b, true).unwrap();
    builder.add_object("C", unit(), Transform::translation(Vec3A::new(0.0, 0.0, 0.25)), c, true).unwrap();
    let explanation = traced(&builder.build());
    let mut node = &explanation.trees[0];
    let mut table = Vec::new();
    loop {
        let hit = node.hit().unwrap();
        let Some(Interface::Refraction { mu1, mu2 }) = hit.interface else { panic!("{:?}", hit.interface) };
        table.push((mu1, mu2));
        match node.children.iter().find(|child| child.kind == RayKind::Refracted) {
            Some(next) => node = next,
            None => break,
        }
    }
    assert_eq!(table, [(1.0, 1.5), (1.5, 2.0), (2.0, 2.5), (2.5, 2.5), (2.5, 1.5), (1.5, 1.0)]);
}

#[test]
fn the_refracted_color_under_total_internal_reflection_is_black() {
    // Chapter 11: the default world's outer sphere made glass (transparency 1, index 1.5);
    // from (0, 0, sqrt2/2) up +y the ray meets it from inside past the critical angle.
    let half = std::f32::consts::FRAC_1_SQRT_2;
    let mut builder = looking([0.0, 0.0, half], [0.0, 1.0, 0.0]);
    default_world(
        &mut builder,
        |outer| {
            outer.transparency = Color::WHITE;
            outer.ior = 1.5;
        },
        |_| {},
    );
    let explanation = traced(&builder.build());
    let tree = &explanation.trees[0];
    let hit = tree.hit().unwrap();
    assert!(hit.inside);
    assert_eq!(hit.interface, Some(Interface::TotalInternalReflection { mu1: 1.5, mu2: 1.0 }));
    assert!(tree.children.iter().all(|child| child.kind != RayKind::Refracted), "no T ray under TIR");
    // What is left is the surface's own lighting: no reflected or refracted colour.
    assert_color(explanation.pixel_color, hit.local_total().to_array());
}

#[test]
fn color_at_with_mutually_reflective_surfaces_stops_at_the_depth_limit() {
    // Chapter 11: two parallel mirrors at y = -1 and y = 1 and a ray straight up between
    // them; the recursion stops after the camera ray and 5 reflections.
    let mut builder = looking([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    builder.add_light(light([0.0, 0.0, 0.0]));
    let mirror = builder.add_material(Material { reflective: Color::WHITE, ..book_material([1.0, 1.0, 1.0]) });
    builder
        .add_object("lower", Shape::Plane(Plane), Transform::translation(Vec3A::new(0.0, -1.0, 0.0)), mirror, true)
        .unwrap();
    let upper = Transform::rotation_x(std::f32::consts::PI).then(&Transform::translation(Vec3A::new(0.0, 1.0, 0.0)));
    builder.add_object("upper", Shape::Plane(Plane), upper, mirror, true).unwrap();
    let explanation = traced(&builder.build());
    assert_eq!(explanation.trees[0].size(), 6);
    assert_eq!(explanation.trees[0].walk().map(|node| node.depth).max(), Some(5));
}

#[test]
fn layers_of_a_book_scene_sum_to_its_image() {
    // The transparent, reflective floor over the red ball: surface, Schlick-weighted
    // reflection and refraction all in one pixel.
    let half = std::f32::consts::FRAC_1_SQRT_2;
    let mut builder = looking([0.0, 0.0, -3.0], [0.0, -half, half]);
    default_world(&mut builder, |_| {}, |_| {});
    let floor = builder.add_material(Material {
        reflective: Color::gray(0.5),
        transparency: Color::gray(0.5),
        ior: 1.5,
        ..book_material([1.0, 1.0, 1.0])
    });
    builder
        .add_object("floor", Shape::Plane(Plane), Transform::translation(Vec3A::new(0.0, -1.0, 0.0)), floor, true)
        .unwrap();
    ball_under_the_floor(&mut builder);
    let scene = builder.build();
    let layers = glint_core::render::render_layers(&scene, &book_settings(1, 1), &Unobserved).unwrap().layers;
    let pixel = layers.pixel(0, 0);
    assert_color(pixel.beauty, [0.93391, 0.69643, 0.69243]);
    assert_color(pixel.sum_of_parts(), pixel.beauty.to_array());
    assert!(!pixel.reflected.is_black() && !pixel.refracted.is_black());
}
