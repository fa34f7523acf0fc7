//! Pixels of tiny scenes, computed by hand in each test's comment. Every image here is one
//! pixel, sampled at its centre, so the camera ray is the camera's forward direction.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::camera::Camera;
use glint_core::geometry::{AxisBox, Plane, Shape, Sphere, Triangle};
use glint_core::integrator::TirMode;
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::material::{Material, SpecularModel};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderOutput, RenderSettings, Unobserved, render};
use glint_core::scene::{Environment, SceneBuilder};
use glint_core::texture::{PatternFrame, PatternSpace, Stripes, Texture};

fn camera(position: [f32; 3], look_at: [f32; 3]) -> Camera {
    Camera::look_at(Vec3A::from_array(position), Vec3A::from_array(look_at), Vec3A::Y, 30.0).unwrap()
}

fn point_light(position: [f32; 3]) -> Light {
    Light::Point(PointLight {
        position: Vec3A::from_array(position),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    })
}

fn one_pixel(builder: SceneBuilder, configure: impl FnOnce(&mut RenderSettings)) -> RenderOutput {
    let mut settings = RenderSettings { width: 1, height: 1, ..RenderSettings::default() };
    configure(&mut settings);
    render(&builder.build(), &settings, &Unobserved).unwrap()
}

fn assert_color(got: Color, expected: [f32; 3]) {
    for (got, expected) in got.to_array().into_iter().zip(expected) {
        assert_relative_eq!(got, expected, epsilon = 2e-5, max_relative = 2e-5);
    }
}

/// A matte-and-shiny sphere of colour (1, 0.5, 0.25).
fn sphere_material(model: SpecularModel) -> Material {
    Material {
        color: Texture::Solid(Color::new(1.0, 0.5, 0.25)),
        ambient: Color::gray(0.1),
        diffuse: 0.9,
        specular: Color::gray(0.5),
        shininess: 10.0,
        specular_model: model,
        ..Material::default()
    }
}

fn lit_sphere(light: [f32; 3], model: SpecularModel) -> Color {
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    let material = builder.add_material(sphere_material(model));
    builder
        .add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::IDENTITY, material, true)
        .unwrap();
    builder.add_light(point_light(light));
    one_pixel(builder, |_| {}).film.pixel(0, 0)
}

#[test]
fn a_sphere_lit_from_the_camera_has_ambient_diffuse_and_a_full_highlight_at_its_centre() {
    // Hit at (0, 0, -1), N = L = V = -z: N.L = 1, R = 2(N.L)N - L = N, R.V = 1.
    // ambient 0.1 C + diffuse 0.9 C * 1 + specular 0.5 * 1^10 = C + 0.5 = (1.5, 1.0, 0.75).
    assert_color(lit_sphere([0.0, 0.0, -10.0], SpecularModel::Phong), [1.5, 1.0, 0.75]);
    assert_color(lit_sphere([0.0, 0.0, -10.0], SpecularModel::BlinnPhong), [1.5, 1.0, 0.75]);
}

#[test]
fn phong_and_blinn_differ_for_a_light_60_degrees_off_the_normal() {
    // Light from P + 10 (0, sin 60, -cos 60): L = (0, 0.866025, -0.5), N.L = 0.5.
    // Phong: R = 2(N.L)N - L = (0, -0.866025, -0.5), R.V = 0.5, 0.5^10 = 0.000976563.
    //   0.1 C + 0.9 * 0.5 C + 0.5 * 0.000976563 = 0.55 C + 0.000488281.
    // Blinn: H = (L + V)/|L + V| = (0, 0.5, -0.866025), N.H = 0.866025, ^10 = 0.237305.
    //   0.55 C + 0.5 * 0.237305 = 0.55 C + 0.118652.
    let light = [0.0, 8.660254, -6.0];
    assert_color(lit_sphere(light, SpecularModel::Phong), [0.550488, 0.275488, 0.137988]);
    assert_color(lit_sphere(light, SpecularModel::BlinnPhong), [0.668652, 0.393652, 0.256152]);
}

/// A white matte floor lit from straight above, seen at the origin, with something between.
fn floor_behind(occluder: Option<(Shape, Material)>) -> Color {
    let mut builder = SceneBuilder::new(camera([0.0, 5.0, -5.0], [0.0, 0.0, 0.0]));
    let floor = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::gray(0.1),
        diffuse: 0.9,
        ..Material::default()
    });
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    if let Some((shape, material)) = occluder {
        let material = builder.add_material(material);
        builder.add_object("occluder", shape, Transform::IDENTITY, material, true).unwrap();
    }
    builder.add_light(point_light([0.0, 10.0, 0.0]));
    one_pixel(builder, |_| {}).film.pixel(0, 0)
}

fn half_transparent() -> Material {
    Material { transparency: Color::gray(0.5), ..Material::default() }
}

#[test]
fn a_floor_pixel_in_full_light_in_shadow_and_behind_half_transparent_occluders() {
    // The camera ray passes 3.5 units from (0, 5, 0), so the occluders there hide only the light.
    // Lit: ambient 0.1 + diffuse 0.9 * (N.L = 1) = 1.0.
    assert_color(floor_behind(None), [1.0; 3]);
    // Behind an opaque ball only the ambient remains: 0.1.
    let ball = Shape::Sphere(Sphere::new(Vec3A::new(0.0, 5.0, 0.0), 1.0));
    assert_color(floor_behind(Some((ball.clone(), Material::default()))), [0.1; 3]);
    // Behind a 50% transparent sheet (one crossing): 0.1 + 0.5 * 0.9 = 0.55.
    let sheet = Shape::Triangle(Triangle::new([
        Vec3A::new(-3.0, 5.0, -3.0),
        Vec3A::new(3.0, 5.0, -3.0),
        Vec3A::new(0.0, 5.0, 3.0),
    ]));
    assert_color(floor_behind(Some((sheet, half_transparent()))), [0.55; 3]);
    // Behind a 50% transparent ball the feeler crosses two surfaces: 0.1 + 0.25 * 0.9 = 0.325.
    assert_color(floor_behind(Some((ball, half_transparent()))), [0.325; 3]);
}

/// A clear slab that adds no colour of its own: only its transparency weights the rays.
fn clear(transparency: f32, ior: f32) -> Material {
    Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::BLACK,
        diffuse: 0.0,
        transparency: Color::gray(transparency),
        ior,
        ..Material::default()
    }
}

#[test]
fn the_background_through_a_glass_slab_at_normal_incidence_is_weighted_twice() {
    // Entering: transparency 0.8; leaving (from inside, no local colour): 0.8 again.
    // 0.64 * background (0.2, 0.4, 0.6) = (0.128, 0.256, 0.384).
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::new(0.2, 0.4, 0.6), ..Environment::default() });
    let glass = builder.add_material(clear(0.8, 1.5));
    let slab = Shape::Box(AxisBox::new(Vec3A::new(-5.0, -5.0, 0.0), Vec3A::new(5.0, 5.0, 1.0)));
    builder.add_object("slab", slab, Transform::IDENTITY, glass, true).unwrap();
    let output = one_pixel(builder, |_| {});
    assert_color(output.film.pixel(0, 0), [0.128, 0.256, 0.384]);
    assert_eq!((output.stats.rays.camera, output.stats.rays.refracted, output.stats.rays.deepest), (1, 2, 2));
}

/// A wall at z = 3 striped red for x < 2.75 and blue beyond, showing its colour as is.
fn striped_wall(builder: &mut SceneBuilder) {
    let frame = PatternFrame {
        space: PatternSpace::Solid,
        pattern_from_object: Transform::scale(Vec3A::splat(1.0 / 2.75)).unwrap(),
    };
    let wall = builder.add_material(Material {
        color: Texture::Stripes(Stripes { colors: [Color::new(1.0, 0.0, 0.0), Color::new(0.0, 0.0, 1.0)], frame }),
        ambient: Color::WHITE,
        diffuse: 0.0,
        ..Material::default()
    });
    let shape = Shape::Box(AxisBox::new(Vec3A::new(-100.0, -100.0, 3.0), Vec3A::new(100.0, 100.0, 4.0)));
    builder.add_object("wall", shape, Transform::IDENTITY, wall, true).unwrap();
}

#[test]
fn a_slab_seen_at_45_degrees_shifts_the_ray_by_snells_law() {
    // From the origin along (1, 0, 1)/sqrt 2 through the slab 1 <= z <= 2 of index 1.5:
    // sin(phi) = sin(45)/1.5 = 0.471405, tan(phi) = 0.534522. The ray reaches z = 1 at
    // x = 1, leaves at x = 1.534522 and meets the wall z = 3 at x = 2.534522, where it is
    // red. Unbent it would meet the wall at x = 3, where it is blue.
    // Colour: 0.8 (in) * 0.8 (out) * red = (0.64, 0, 0).
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, 0.0], [1.0, 0.0, 1.0]));
    let glass = builder.add_material(clear(0.8, 1.5));
    let slab = Shape::Box(AxisBox::new(Vec3A::new(-100.0, -100.0, 1.0), Vec3A::new(100.0, 100.0, 2.0)));
    builder.add_object("slab", slab, Transform::IDENTITY, glass, true).unwrap();
    striped_wall(&mut builder);
    assert_color(one_pixel(builder, |_| {}).film.pixel(0, 0), [0.64, 0.0, 0.0]);

    // Without the slab the same pixel is blue: the test sees the bend, not just the slab.
    let mut unbent = SceneBuilder::new(camera([0.0, 0.0, 0.0], [1.0, 0.0, 1.0]));
    striped_wall(&mut unbent);
    assert_color(one_pixel(unbent, |_| {}).film.pixel(0, 0), [0.0, 0.0, 1.0]);
}

/// The camera inside a glass block looks up at 60 degrees from the vertical: past glass's
/// critical angle of 41.5 degrees, so the top face reflects totally, down onto an opaque
/// floor (inside the glass) of colour C = (0.5, 0.25, 1), lit by ambient light only.
fn total_internal_reflection(tir: TirMode) -> RenderOutput {
    let mut builder =
        SceneBuilder::new(camera([0.0, 0.0, 0.0], [0.0, 60f32.to_radians().cos(), 60f32.to_radians().sin()]));
    let glass = builder.add_material(Material { reflective: Color::gray(0.1), ..clear(0.8, 1.51) });
    let block = Shape::Box(AxisBox::new(Vec3A::new(-10.0, -10.0, -10.0), Vec3A::new(10.0, 1.0, 10.0)));
    builder.add_object("block", block, Transform::IDENTITY, glass, true).unwrap();
    let floor = builder.add_material(Material {
        color: Texture::Solid(Color::new(0.5, 0.25, 1.0)),
        ambient: Color::WHITE,
        diffuse: 0.0,
        ..Material::default()
    });
    let slab = Shape::Box(AxisBox::new(Vec3A::new(-10.0, -2.0, -10.0), Vec3A::new(10.0, -1.0, 10.0)));
    builder.add_object("floor", slab, Transform::IDENTITY, floor, true).unwrap();
    one_pixel(builder, |settings| settings.tracer.tir = tir)
}

#[test]
fn total_internal_reflection_reflects_the_transmitted_share_or_drops_it() {
    // The top face is hit from inside: no local colour. Reflected weight 0.1, and under
    // "reflect" the transparency 0.8 joins it: 0.9 C = (0.45, 0.225, 0.9); under "drop"
    // (the seed's literal rule) only 0.1 C = (0.05, 0.025, 0.1).
    let reflect = total_internal_reflection(TirMode::Reflect);
    assert_color(reflect.film.pixel(0, 0), [0.45, 0.225, 0.9]);
    assert_eq!(reflect.stats.rays.total_internal_reflections, 1);
    assert_eq!(reflect.stats.rays.refracted, 0);
    assert_color(total_internal_reflection(TirMode::Drop).film.pixel(0, 0), [0.05, 0.025, 0.1]);
}

#[test]
fn max_depth_zero_gives_local_colour_only() {
    // The mirror ball shows only its own ambient and diffuse when no ray may bounce.
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::WHITE, ..Environment::default() });
    let mirror =
        builder.add_material(Material { reflective: Color::gray(0.9), ..sphere_material(SpecularModel::Phong) });
    builder
        .add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::IDENTITY, mirror, true)
        .unwrap();
    builder.add_light(point_light([0.0, 0.0, -10.0]));
    let output = one_pixel(builder, |settings| settings.tracer.max_depth = 0);
    assert_color(output.film.pixel(0, 0), [1.5, 1.0, 0.75]);
    assert_eq!(output.stats.rays.reflected, 0);
}

/// A glass block (transparency 0.9) with a water block (0.8) in its middle, seen straight
/// through against a white background.
fn water_in_glass(glass_priority: i32, water_priority: i32) -> RenderOutput {
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::WHITE, ..Environment::default() });
    let glass = builder.add_material(Material { priority: glass_priority, ..clear(0.9, 1.51) });
    let water = builder.add_material(Material { priority: water_priority, ..clear(0.8, 1.333) });
    let cube = |half: f32| Shape::Box(AxisBox::new(Vec3A::splat(-half), Vec3A::splat(half)));
    builder.add_object("glass", cube(1.0), Transform::IDENTITY, glass, true).unwrap();
    builder.add_object("water", cube(0.5), Transform::IDENTITY, water, true).unwrap();
    one_pixel(builder, |_| {})
}

#[test]
fn priorities_decide_which_overlapping_medium_owns_the_overlap() {
    // Water above glass: four real interfaces, air-glass-water-glass-air, each weighted by
    // the surface's own material: 0.9 * 0.8 * 0.8 * 0.9 = 0.5184.
    let water_wins = water_in_glass(1, 2);
    assert_color(water_wins.film.pixel(0, 0), [0.5184; 3]);
    assert_eq!((water_wins.stats.rays.refracted, water_wins.stats.rays.continued), (4, 0));
    // Glass above water: the water's surfaces lie inside the glass and are false hits
    // (Schmidt and Budge 2002), passed through without weight: 0.9 * 0.9 = 0.81.
    let glass_wins = water_in_glass(2, 1);
    assert_color(glass_wins.film.pixel(0, 0), [0.81; 3]);
    assert_eq!((glass_wins.stats.rays.refracted, glass_wins.stats.rays.continued), (2, 2));
}

/// Slabs made by CSG, seen straight through against a white background.
fn through_csg(operation: glint_core::geometry::CsgOperation, parts: [(glam::Vec3, glam::Vec3); 2]) -> RenderOutput {
    use glint_core::geometry::{Csg, Primitive};
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::WHITE, ..Environment::default() });
    let glass = builder.add_material(clear(0.8, 1.5));
    let children = parts
        .map(|(min, max)| Primitive::new(Shape::Box(AxisBox::new(min.into(), max.into())), Transform::IDENTITY))
        .to_vec();
    let csg = Csg::new(operation, children).unwrap();
    builder.add_object("csg", Shape::Csg(csg), Transform::IDENTITY, glass, true).unwrap();
    one_pixel(builder, |_| {})
}

#[test]
fn csg_solids_are_one_medium_entered_and_left_at_their_own_surfaces() {
    use glam::Vec3;
    use glint_core::geometry::CsgOperation;
    // The intersection of z <= 1 and z >= 0 is a slab: in (0.8), out (0.8): 0.64.
    let slab = through_csg(
        CsgOperation::Intersection,
        [
            (Vec3::new(-5.0, -5.0, -5.0), Vec3::new(5.0, 5.0, 1.0)),
            (Vec3::new(-5.0, -5.0, 0.0), Vec3::new(5.0, 5.0, 5.0)),
        ],
    );
    assert_color(slab.film.pixel(0, 0), [0.64; 3]);
    assert_eq!(slab.stats.rays.refracted, 2);
    // A box minus its middle third is two walls: four interfaces, 0.8^4 = 0.4096, each a
    // real boundary between glass and air (the turned normals of the carved faces make the
    // media stack leave at z = 1 and enter again at z = 2).
    let walls = through_csg(
        CsgOperation::Difference,
        [
            (Vec3::new(-5.0, -5.0, 0.0), Vec3::new(5.0, 5.0, 3.0)),
            (Vec3::new(-6.0, -6.0, 1.0), Vec3::new(6.0, 6.0, 2.0)),
        ],
    );
    assert_color(walls.film.pixel(0, 0), [0.4096; 3]);
    assert_eq!((walls.stats.rays.refracted, walls.stats.rays.continued), (4, 0));
}
