//! Rendered pixels of issue 30's optics against their closed forms: a glass slab with exact
//! Fresnel seen head-on (the two interfaces' multiple-reflection series, cut at the depth
//! limit), the same slab absorbing, a shadow through an absorbing block, a dispersive 60-degree
//! prism (each wavelength's deviation by Snell's law with Cauchy's index, and where each band
//! of the spectrum lands in the image), and a metal's reflection.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use glint_core::camera::Camera;
use glint_core::explain::{RayNode, explain_pixel};
use glint_core::geometry::{AxisBox, MeshData, Plane, Shape, Sphere, TriangleMesh};
use glint_core::integrator::RayKind;
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::material::{Absorption, Dispersion, FresnelMode, Material, Metal, ReadyMaterial};
use glint_core::math::fresnel::{conductor_reflectance_rgb, dielectric_reflectance};
use glint_core::math::optics::refract;
use glint_core::math::spectrum::spectral_bands;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderSettings, Unobserved, render};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;
use std::sync::Arc;

const MAX_DEPTH: u32 = 8;
const BACKGROUND: Color = Color::new(0.3, 0.6, 0.9);

fn settings(width: u32, height: u32) -> RenderSettings {
    let mut settings = RenderSettings { width, height, ..RenderSettings::default() };
    settings.tracer.max_depth = MAX_DEPTH;
    settings.tracer.min_weight = 0.0;
    settings
}

fn pixel(scene: &Scene, x: u32, y: u32, width: u32, height: u32) -> Color {
    render(scene, &settings(width, height), &Unobserved).unwrap().film.pixel(x, y)
}

fn assert_close(got: Color, expected: Color, tolerance: f32) {
    for (got, expected) in got.to_array().into_iter().zip(expected.to_array()) {
        assert!((got - expected).abs() <= tolerance, "got {got}, expected {expected}");
    }
}

/// A clear dielectric that adds no local colour: only its secondary rays count.
fn clear(ior: f32, fresnel: FresnelMode) -> Material {
    Material {
        color: Texture::Solid(Color::BLACK),
        ambient: Color::BLACK,
        diffuse: 0.0,
        specular: Color::BLACK,
        reflective: if fresnel.is_on() { Color::WHITE } else { Color::BLACK },
        transparency: Color::WHITE,
        ior,
        fresnel,
        ..Material::default()
    }
}

fn head_on_camera() -> Camera {
    Camera::look_at(Vec3A::new(0.0, 0.0, -5.0), Vec3A::ZERO, Vec3A::Y, 30.0).unwrap()
}

/// A slab from z = 0 to z = `thickness`, seen head-on against the background.
fn slab(material: Material, thickness: f32) -> Scene {
    let mut builder = SceneBuilder::new(head_on_camera());
    builder.environment(Environment { background: BACKGROUND, ambient: Color::BLACK, outside_ior: 1.0 });
    let material = builder.add_material(material);
    let shape = Shape::Box(AxisBox::new(Vec3A::new(-10.0, -10.0, 0.0), Vec3A::new(10.0, 10.0, thickness)));
    builder.add_object("slab", shape, Transform::IDENTITY, material, true).unwrap();
    builder.build()
}

/// The slab's pixel by the series: the front face reflects `r` of the background back and
/// lets `1 - r` in; inside, each pass keeps `kept` (the absorption over the thickness), and
/// at each face `1 - r` leaves to the background and `r` turns back, until a ray reaches the
/// depth limit, which adds nothing more (it is inside a transparent object, so it has no
/// local colour, and spawns nothing).
fn slab_series(r: f32, kept: f32) -> Color {
    // The ray inside at depth `depth`, by the tracer's rule: a hit below maxRecursion spawns
    // its children at depth + 1; the rays that leave hit nothing and bring the background.
    fn inside(depth: u32, r: f32, kept: f32) -> f32 {
        if depth >= MAX_DEPTH {
            return 0.0;
        }
        kept * ((1.0 - r) + r * inside(depth + 1, r, kept))
    }
    BACKGROUND * (r + (1.0 - r) * inside(1, r, kept))
}

#[test]
fn a_glass_slab_head_on_with_exact_fresnel_is_the_two_interface_series() {
    // R at normal incidence, ((1.5 - 1) / (1.5 + 1))^2 = 0.04, at both faces.
    let r = 0.04;
    let got = pixel(&slab(clear(1.5, FresnelMode::Exact), 2.0), 0, 0, 1, 1);
    assert_close(got, slab_series(r, 1.0), 1e-5);
    // Without Fresnel the seed's weights (transparency 1, no reflection) give the background.
    let seed = pixel(&slab(clear(1.5, FresnelMode::None), 2.0), 0, 0, 1, 1);
    assert_close(seed, BACKGROUND, 1e-6);
}

#[test]
fn an_absorbing_slab_keeps_color_to_the_thickness_over_the_distance_on_every_pass() {
    // attenuation 0.5 at distance 1 through a thickness of 2: each pass keeps 0.5^2 = 0.25.
    let absorbing = Material {
        absorption: Absorption::BeerLambert { color: Color::gray(0.5), distance: 1.0 },
        ..clear(1.5, FresnelMode::Exact)
    };
    let got = pixel(&slab(absorbing, 2.0), 0, 0, 1, 1);
    assert_close(got, slab_series(0.04, 0.25), 1e-5);
    // POV-Ray's fade at its distance halves (black fade colour): 0.5 a pass.
    let faded = Material {
        absorption: Absorption::PovRayFade { color: Color::BLACK, distance: 2.0, power: 2.0 },
        ..clear(1.5, FresnelMode::Exact)
    };
    assert_close(pixel(&slab(faded, 2.0), 0, 0, 1, 1), slab_series(0.04, 0.5), 1e-5);
}

/// A white floor at y = 0 under a light at (0, 10, 0), seen at its point below the light;
/// `block` (if any) hangs between them, from y = 4 to y = 6.
fn floor_under(block: Option<Material>) -> Color {
    floor_lit_from([0.0, 10.0, 0.0], [1.0, 1.0], block)
}

/// [`floor_under`] with the light at `light` and the block `half_width` wide in x and z.
fn floor_lit_from(light: [f32; 3], [half_x, half_z]: [f32; 2], block: Option<Material>) -> Color {
    let camera = Camera::look_at(Vec3A::new(0.0, 3.0, -8.0), Vec3A::ZERO, Vec3A::Y, 30.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let floor = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::BLACK,
        diffuse: 1.0,
        ..Material::default()
    });
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    if let Some(block) = block {
        let block = builder.add_material(block);
        let shape = Shape::Box(AxisBox::new(Vec3A::new(-half_x, 4.0, -half_z), Vec3A::new(half_x, 6.0, half_z)));
        builder.add_object("block", shape, Transform::IDENTITY, block, true).unwrap();
    }
    builder.add_light(Light::Point(PointLight {
        position: Vec3A::from_array(light),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }));
    pixel(&builder.build(), 0, 0, 1, 1)
}

#[test]
fn a_shadow_through_an_absorbing_block_keeps_what_the_block_lets_through() {
    let lit = floor_under(None);
    assert!(lit.red() > 0.5, "the floor below the light is lit: {lit:?}");
    let colored = Absorption::BeerLambert { color: Color::new(0.5, 0.8, 1.0), distance: 1.0 };
    // The feeler goes straight up through 2 units of the block: 0.5^2, 0.8^2, 1^2.
    let absorbing = Material { absorption: colored, ..clear(1.5, FresnelMode::None) };
    assert_close(floor_under(Some(absorbing)), lit * Color::new(0.25, 0.64, 1.0), 1e-5);
    // With exact Fresnel each of its two crossings keeps 1 - R0 as well.
    let fresnel = Material { absorption: colored, ..clear(1.5, FresnelMode::Exact) };
    let both_faces = (1.0 - 0.04f32) * (1.0 - 0.04);
    assert_close(floor_under(Some(fresnel)), lit * Color::new(0.25, 0.64, 1.0) * both_faces, 1e-5);
}

#[test]
fn an_oblique_feeler_through_a_fresnel_slab_keeps_one_minus_f_from_the_rarer_side_at_both_faces() {
    // The light at (6, 10, 0): the feeler leaves the floor at cos 0.857 to the slab's faces,
    // crosses 2 / cos of it, and at each face keeps 1 - F for that angle seen from the air
    // (Fresnel's reciprocity), not the total internal reflection its far face would give a
    // straight ray from inside.
    let light = [6.0, 10.0, 0.0];
    let wide = [20.0, 20.0];
    let lit = floor_lit_from(light, wide, None);
    let absorbing = Material {
        absorption: Absorption::BeerLambert { color: Color::gray(0.5), distance: 1.0 },
        ..clear(1.5, FresnelMode::Exact)
    };
    let cos = 10.0 / (6.0f32 * 6.0 + 10.0 * 10.0).sqrt();
    let kept = (1.0 - dielectric_reflectance(cos, 1.0, 1.5)).powi(2) * 0.5f32.powf(2.0 / cos);
    assert_close(floor_lit_from(light, wide, Some(absorbing)), lit * kept, 1e-5);
}

/// A glass prism with a 60-degree apex, its edges along y, whose faces' outward normals in
/// the xz-plane point at 315, 75 and 195 degrees: a ray along +z at x = 0 enters the first at
/// 45 degrees and leaves by the second.
fn prism_mesh() -> TriangleMesh {
    let corner = |degrees: f32, y: f32| {
        let radians = degrees.to_radians();
        [1.2 * radians.cos(), y, 1.2 * radians.sin()]
    };
    let angles = [255.0, 15.0, 135.0];
    let mut positions = Vec::new();
    for y in [-3.0, 3.0] {
        for angle in angles {
            positions.push(corner(angle, y));
        }
    }
    let mut triangles = vec![[0, 2, 1], [3, 4, 5]];
    for side in 0..3u32 {
        let next = (side + 1) % 3;
        triangles.push([side, next, side + 3]);
        triangles.push([next, next + 3, side + 3]);
    }
    TriangleMesh::new(MeshData { positions, triangles, ..MeshData::default() }, false).unwrap()
}

fn face_normal(degrees: f32) -> Vec3A {
    let radians = degrees.to_radians();
    Vec3A::new(radians.cos(), 0.0, radians.sin())
}

const PRISM_IOR: f32 = 1.5;
const PRISM_ABBE: f32 = 10.0;
const BANDS: u32 = 4;

fn prism_material() -> Material {
    Material {
        dispersion: Some(Dispersion { abbe: PRISM_ABBE, samples: BANDS }),
        ..clear(PRISM_IOR, FresnelMode::None)
    }
}

/// The prism in front of the camera; `beyond` adds what stands behind it.
fn prism_scene(camera: Camera, beyond: impl FnOnce(&mut SceneBuilder)) -> Scene {
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let glass = builder.add_material(prism_material());
    builder.add_object("prism", Shape::Mesh(Arc::new(prism_mesh())), Transform::IDENTITY, glass, true).unwrap();
    beyond(&mut builder);
    builder.build()
}

/// The direction a ray along `incoming` leaves the prism in at `wavelength`, by Snell's law
/// at both faces with Cauchy's index.
fn through_prism(incoming: Vec3A, wavelength: f32) -> Option<Vec3A> {
    let n = prism_material().dispersion.unwrap().cauchy(PRISM_IOR).index_at(wavelength);
    let inside = refract(incoming, face_normal(315.0), 1.0 / n)?.normalize();
    // The exit face's normal faces the ray from inside: the inward normal.
    refract(inside, -face_normal(75.0), n).map(Vec3A::normalize)
}

fn refracted_children(node: &RayNode) -> Vec<&RayNode> {
    node.children.iter().filter(|child| child.kind == RayKind::Refracted).collect()
}

#[test]
fn each_band_leaves_a_60_degree_prism_deviated_as_snells_law_with_cauchys_index_says() {
    let scene = prism_scene(head_on_camera(), |_| {});
    let explained = explain_pixel(&scene, &settings(1, 1), 0, 0).unwrap();
    let camera_ray = &explained.trees[0];
    let split = refracted_children(camera_ray);
    let bands = spectral_bands(BANDS);
    assert_eq!(split.len(), bands.len(), "one refracted ray a band");
    for (ray, band) in split.iter().zip(&bands) {
        // One sample per pixel traces each band's centre.
        let wavelength = ray.wavelength.expect("a split ray carries its wavelength");
        assert!((wavelength - band.wavelength_at(0.5)).abs() < 1e-3);
        assert_eq!(ray.coefficient, band.weight);
        // Inside, it meets the second face and leaves by one refracted ray, still at its
        // wavelength.
        let out = refracted_children(ray);
        assert_eq!(out.len(), 1);
        assert_eq!(out[0].wavelength, Some(wavelength));
        let expected = through_prism(Vec3A::Z, wavelength).unwrap();
        assert!(
            (out[0].direction - expected).length() < 2e-5,
            "{wavelength} nm: {:?} vs {expected:?}",
            out[0].direction
        );
        // The deviation by the prism formula: delta = theta1 + theta4 - A, with theta1 = 45.
        let n = prism_material().dispersion.unwrap().cauchy(PRISM_IOR).index_at(wavelength);
        let theta1 = 45f32.to_radians();
        let theta2 = (theta1.sin() / n).asin();
        let theta4 = (n * (60f32.to_radians() - theta2).sin()).asin();
        let deviation = theta1 + theta4 - 60f32.to_radians();
        assert!((out[0].direction.dot(Vec3A::Z).acos() - deviation).abs() < 5e-5);
    }
    // Blue bends more than red.
    let first = through_prism(Vec3A::Z, bands[0].wavelength_at(0.5)).unwrap();
    let last = through_prism(Vec3A::Z, bands[3].wavelength_at(0.5)).unwrap();
    assert!(first.dot(Vec3A::Z) < last.dot(Vec3A::Z));
}

#[test]
fn the_bands_of_a_white_light_seen_through_the_prism_land_where_snells_law_puts_them() {
    // A small white emissive ball far along the deviated direction of green light: seen
    // through the prism, each band's image of it is at the column whose camera ray the prism
    // turns towards it.
    // A strip 240 columns wide, about 19 degrees across, whose middle row (12) looks along
    // the horizon the ball is on.
    let (width, height, row) = (240, 25, 12);
    let camera = Camera::look_at(Vec3A::new(0.0, 0.0, -5.0), Vec3A::ZERO, Vec3A::Y, 2.0).unwrap();
    let toward = through_prism(Vec3A::Z, 550.0).unwrap();
    let distance = 400.0;
    let light_centre = toward * distance;
    let scene = prism_scene(camera, |builder| {
        let white = builder.add_material(Material {
            color: Texture::Solid(Color::BLACK),
            ambient: Color::BLACK,
            diffuse: 0.0,
            emissive: Color::WHITE,
            ..Material::default()
        });
        let ball = Shape::Sphere(Sphere::new(light_centre, 2.0));
        builder.add_object("white light", ball, Transform::IDENTITY, white, true).unwrap();
    });
    let image = render(&scene, &settings(width, height), &Unobserved).unwrap().film;
    let rays = camera.film_rays(width, height);
    let bands = spectral_bands(BANDS);
    for band in &bands {
        let wavelength = band.wavelength_at(0.5);
        // The predicted column: the camera ray whose exit direction points nearest the ball,
        // by the test's own Snell and Cauchy, with the ball's parallax from where the ray
        // leaves the prism ignored (it is 400 units away, under a hundredth of a column).
        let predicted = (0..width)
            .filter_map(|x| {
                let exit = through_prism(rays.ray(x as f32 + 0.5, row as f32 + 0.5).direction, wavelength)?;
                Some((x, exit.dot(toward)))
            })
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(x, _)| x)
            .unwrap();
        // The rendered columns showing this band: their colour is the band's own weight.
        let showing: Vec<u32> = (0..width)
            .filter(|&x| {
                let color = image.pixel(x, row);
                !color.is_black() && (color - band.weight).to_array().iter().all(|channel| channel.abs() < 1e-3)
            })
            .collect();
        let lit: Vec<(u32, [f32; 3])> = (0..width)
            .filter(|&x| !image.pixel(x, row).is_black())
            .map(|x| (x, image.pixel(x, row).to_array()))
            .collect();
        assert!(
            !showing.is_empty(),
            "{wavelength} nm (weight {:?}, predicted {predicted}): no column shows the band; lit {lit:?}",
            band.weight
        );
        let centre = showing.iter().sum::<u32>() as f32 / showing.len() as f32;
        assert!((centre - predicted as f32).abs() <= 1.0, "{wavelength} nm at column {centre}, predicted {predicted}");
    }
}

#[test]
fn a_gold_ball_reflects_by_its_conductor_fresnel_per_channel() {
    // Gold seen head-on at its nearest point reflects the background straight back: the
    // pixel is F(0) per channel times the background, F by gold's measured n and k.
    let mut builder = SceneBuilder::new(head_on_camera());
    builder.environment(Environment { background: BACKGROUND, ambient: Color::BLACK, outside_ior: 1.0 });
    let gold = builder.add_material(ReadyMaterial::Polished(Metal::Gold).material());
    builder.add_object("gold", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::IDENTITY, gold, true).unwrap();
    let got = pixel(&builder.build(), 0, 0, 1, 1);
    let (n, k) = Metal::Gold.complex_ior();
    let expected = conductor_reflectance_rgb(1.0, n, k, 1.0) * BACKGROUND;
    assert_close(got, expected, 1e-5);
    assert!(got.red() / BACKGROUND.red() > got.blue() / BACKGROUND.blue(), "gold reflects red over blue");
    // A dielectric's Fresnel at the same angle is its normal-incidence reflectance.
    assert!((dielectric_reflectance(1.0, 1.0, 1.5) - 0.04).abs() < 1e-6);
}

/// Every node's own contribution, summed over a tree: the sample's colour.
fn contributions(tree: &RayNode) -> Color {
    tree.walk().fold(Color::BLACK, |sum, node| sum + node.own_contribution())
}

#[test]
fn with_every_optic_the_layers_and_the_ray_trees_still_sum_to_the_image() {
    // The showcase (Fresnel, absorption, dispersion, gold), and the absorbing slab seen from
    // inside it: the camera ray's own parts are absorbed too.
    let inside = {
        let mut builder = SceneBuilder::new(
            Camera::look_at(Vec3A::new(0.0, 0.0, 0.5), Vec3A::new(0.3, 0.2, 3.0), Vec3A::Y, 60.0).unwrap(),
        );
        builder.environment(Environment { background: BACKGROUND, ambient: Color::WHITE, outside_ior: 1.0 });
        let water = builder.add_material(Material {
            absorption: Absorption::BeerLambert { color: Color::new(0.6, 0.8, 0.9), distance: 1.0 },
            ..ReadyMaterial::Water.material()
        });
        let shape = Shape::Box(AxisBox::new(Vec3A::new(-10.0, -10.0, 0.0), Vec3A::new(10.0, 10.0, 2.0)));
        builder.add_object("water", shape, Transform::IDENTITY, water, true).unwrap();
        let sand =
            builder.add_material(Material { color: Texture::Solid(Color::new(0.8, 0.7, 0.5)), ..Material::default() });
        builder
            .add_object(
                "sand",
                Shape::Sphere(Sphere::new(Vec3A::new(0.3, 0.2, 1.6), 0.3)),
                Transform::IDENTITY,
                sand,
                true,
            )
            .unwrap();
        builder.build()
    };
    for scene in [common::scenes::optics_showcase(), inside] {
        let settings = RenderSettings { width: 24, height: 18, samples_per_axis: 2, ..RenderSettings::default() };
        let layers = glint_core::render::render_layers(&scene, &settings, &Unobserved).unwrap().layers;
        let image = render(&scene, &settings, &Unobserved).unwrap().film;
        let mut absorbed = 0;
        for y in 0..settings.height {
            for x in 0..settings.width {
                let pixel = layers.pixel(x, y);
                assert_eq!(pixel.beauty, image.pixel(x, y), "the layered render's beauty is the render");
                assert_close(pixel.sum_of_parts(), pixel.beauty, 2e-5);
                let explained = explain_pixel(&scene, &settings, x, y).unwrap();
                for tree in &explained.trees {
                    assert_close(contributions(tree), tree.color, 2e-5);
                    absorbed += tree.walk().filter(|node| node.absorption.is_some()).count();
                }
            }
        }
        assert!(absorbed > 0, "some rays crossed an absorbing medium");
    }
}
