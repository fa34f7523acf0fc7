//! Explained pixels and layers of tiny scenes whose trees and colours are worked out by hand
//! in each test's comment. Images are one pixel, sampled at its centre.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use approx::assert_relative_eq;
use common::scenes;
use glint_core::camera::Camera;
use glint_core::explain::{GlossyGroup, HitNode, PixelExplanation, RayEnd, RayNode, explain_pixel};
use glint_core::film::LayerPixel;
use glint_core::geometry::{AxisBox, Plane, Shape, Sphere};
use glint_core::integrator::{FeelerOutcome, Interface, RayKind};
use glint_core::light::{AreaSampling, Falloff, Light, LightTarget, PointLight, RectLight};
use glint_core::material::{Material, ReadyMaterial, glossy_rays_at_depth};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderSettings, Unobserved, render, render_layers};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;

fn camera(position: [f32; 3], look_at: [f32; 3]) -> Camera {
    Camera::look_at(Vec3A::from_array(position), Vec3A::from_array(look_at), Vec3A::Y, 30.0).unwrap()
}

fn assert_color(got: Color, expected: [f32; 3]) {
    for (got, expected) in got.to_array().into_iter().zip(expected) {
        assert_relative_eq!(got, expected, epsilon = 2e-5, max_relative = 2e-5);
    }
}

fn one_pixel() -> RenderSettings {
    RenderSettings { width: 1, height: 1, ..RenderSettings::default() }
}

/// Explains the pixel and checks it against the render: the same colour, bit for bit.
fn explained(scene: &Scene, settings: &RenderSettings) -> PixelExplanation {
    let explanation = explain_pixel(scene, settings, 0, 0).unwrap();
    let rendered = render(scene, settings, &Unobserved).unwrap().film.pixel(0, 0);
    assert_eq!(explanation.pixel_color.to_array().map(f32::to_bits), rendered.to_array().map(f32::to_bits));
    explanation
}

/// The layers of the one pixel, checked against the render: beauty bit for bit, and the
/// additive layers summing to it.
fn layers(scene: &Scene, settings: &RenderSettings) -> LayerPixel {
    let pixel = *render_layers(scene, settings, &Unobserved).unwrap().layers.pixel(0, 0);
    let rendered = render(scene, settings, &Unobserved).unwrap().film.pixel(0, 0);
    assert_eq!(pixel.beauty.to_array().map(f32::to_bits), rendered.to_array().map(f32::to_bits));
    assert_color(pixel.sum_of_parts(), pixel.beauty.to_array());
    pixel
}

/// Seen through a clear slab (transparency 0.8, index 1.5) at normal incidence.
fn slab_scene() -> Scene {
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::new(0.2, 0.4, 0.6), ..Environment::default() });
    let glass = builder.add_named_material(
        "clear glass",
        Material {
            color: Texture::Solid(Color::WHITE),
            ambient: Color::BLACK,
            diffuse: 0.0,
            transparency: Color::gray(0.8),
            ior: 1.5,
            ..Material::default()
        },
    );
    let slab = Shape::Box(AxisBox::new(Vec3A::new(-5.0, -5.0, 0.0), Vec3A::new(5.0, 5.0, 1.0)));
    builder.add_object("slab", slab, Transform::IDENTITY, glass, true).unwrap();
    builder.build()
}

#[test]
fn a_ray_through_a_slab_is_a_chain_of_two_refractions_ending_in_the_background() {
    // camera -> hits the front face at distance 5, refracts 1 -> 1.5 (weight 0.8)
    //   T    -> hits the back face from inside at distance 1, no local colour,
    //           refracts 1.5 -> 1 (weight 0.64)
    //   T    -> misses: returns the background (0.2, 0.4, 0.6).
    // Returned colours: 0.64 bg, 0.8 bg, bg; the only contribution is the background's.
    let scene = slab_scene();
    let explanation = explained(&scene, &one_pixel());
    assert_eq!(explanation.trees.len(), 1);
    let camera_ray = &explanation.trees[0];
    assert_eq!((camera_ray.kind, camera_ray.depth, camera_ray.size()), (RayKind::Camera, 0, 3));

    let front = camera_ray.hit().unwrap();
    assert_relative_eq!(front.distance, 5.0, max_relative = 1e-6);
    assert!(!front.inside);
    assert_eq!(scene.object(front.object).name, "slab");
    assert_eq!(scene.material_name(front.material), "clear glass");
    assert_eq!(front.interface, Some(Interface::Refraction { mu1: 1.0, mu2: 1.5 }));
    assert!(front.local.is_some());
    assert_relative_eq!(front.normal.z, -1.0);

    let inside = &camera_ray.children[0];
    assert_eq!((inside.kind, inside.depth), (RayKind::Refracted, 1));
    assert_color(inside.weight, [0.8; 3]);
    let back = inside.hit().unwrap();
    assert!(back.inside);
    assert!(back.local.is_none(), "seed: no local colour inside a transparent object");
    assert_relative_eq!(back.distance, 1.0, max_relative = 1e-5);
    // The flipped normal faces the ray, which travels along +z.
    assert_relative_eq!(back.normal.z, -1.0);
    assert_eq!(back.interface, Some(Interface::Refraction { mu1: 1.5, mu2: 1.0 }));

    let out = &inside.children[0];
    assert_eq!(out.end, RayEnd::Missed { background: Color::new(0.2, 0.4, 0.6) });
    assert_color(out.weight, [0.64; 3]);
    assert_color(out.color, [0.2, 0.4, 0.6]);
    assert_color(inside.color, [0.16, 0.32, 0.48]);
    assert_color(camera_ray.color, [0.128, 0.256, 0.384]);
    assert_color(contributions(camera_ray), [0.128, 0.256, 0.384]);

    // The counters of the explained pixel are its tree's.
    assert_eq!((explanation.rays.camera, explanation.rays.refracted, explanation.rays.shadow), (1, 2, 0));
}

/// Every node's own contribution, summed.
fn contributions(tree: &RayNode) -> Color {
    tree.walk().fold(Color::BLACK, |sum, node| sum + node.own_contribution())
}

#[test]
fn a_slab_pixel_is_all_refracted_in_the_layers() {
    // The camera ray's hit adds no local colour; all of the pixel comes through T.
    let pixel = layers(&slab_scene(), &one_pixel());
    assert_color(pixel.refracted, [0.128, 0.256, 0.384]);
    assert_color(pixel.emissive_and_ambient + pixel.diffuse + pixel.specular + pixel.reflected, [0.0; 3]);
    assert_relative_eq!(pixel.depth, 5.0, max_relative = 1e-6);
    assert_eq!(pixel.tree_depth, 2);
    assert_eq!(pixel.rays, 3);
    assert_relative_eq!(pixel.normal.z, -1.0);
}

/// A sphere of colour C = (1, 0.5, 0.25) lit from the camera, and an opaque ball hiding a
/// second light.
fn lit_sphere_scene() -> Scene {
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    let material = builder.add_material(Material {
        color: Texture::Solid(Color::new(1.0, 0.5, 0.25)),
        ambient: Color::gray(0.1),
        diffuse: 0.9,
        specular: Color::gray(0.5),
        shininess: 10.0,
        ..Material::default()
    });
    builder
        .add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::IDENTITY, material, true)
        .unwrap();
    let blocker = builder.add_material(Material::default());
    let hidden = Shape::Sphere(Sphere::new(Vec3A::new(0.0, 3.0, -3.0), 0.5));
    builder.add_object("blocker", hidden, Transform::IDENTITY, blocker, true).unwrap();
    for position in [[0.0, 0.0, -10.0], [0.0, 5.0, -5.0]] {
        builder.add_light(Light::Point(PointLight {
            position: Vec3A::from_array(position),
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::None,
            ambient: Color::BLACK,
        }));
    }
    builder.build()
}

#[test]
fn a_lit_sphere_has_one_free_and_one_blocked_feeler_and_splits_into_its_terms() {
    // Hit at (0, 0, -1), N = V = -z. Light 0 at (0, 0, -10): N.L = 1, feeler free,
    // diffuse 0.9 C = (0.9, 0.45, 0.225), Phong highlight 0.5 * 1^10 = 0.5.
    // Light 1 at (0, 5, -5): the feeler from (0, 0, -1) along (0, 5, -4) comes nearest the
    // blocker's centre (0, 3, -3) at (0, 2.805, -3.244), 0.31 away, inside its radius 0.5:
    // blocked.
    // Ambient: environment white * 0.1 C = (0.1, 0.05, 0.025). Total (1.5, 1.0, 0.75).
    let scene = lit_sphere_scene();
    let explanation = explained(&scene, &one_pixel());
    let tree = &explanation.trees[0];
    assert_eq!(tree.size(), 1);
    assert_eq!(tree.feelers(), 2);
    let hit = tree.hit().unwrap();
    assert_eq!(hit.lights.len(), 2);
    assert_eq!(hit.lights[0].feeler, Some(FeelerOutcome::Free));
    assert_color(hit.lights[0].diffuse, [0.9, 0.45, 0.225]);
    assert_color(hit.lights[0].specular, [0.5; 3]);
    assert_eq!(hit.lights[1].feeler, Some(FeelerOutcome::Blocked));
    assert_color(hit.lights[1].diffuse + hit.lights[1].specular, [0.0; 3]);
    assert_color(hit.local.unwrap().emissive_and_ambient, [0.1, 0.05, 0.025]);
    assert_color(tree.color, [1.5, 1.0, 0.75]);
    assert_eq!((explanation.rays.shadow_free, explanation.rays.shadow_blocked), (1, 1));

    let pixel = layers(&scene, &one_pixel());
    assert_color(pixel.emissive_and_ambient, [0.1, 0.05, 0.025]);
    assert_color(pixel.diffuse, [0.9, 0.45, 0.225]);
    assert_color(pixel.specular, [0.5; 3]);
    assert_color(pixel.albedo, [1.0, 0.5, 0.25]);
    assert_eq!(pixel.object.map(|object| scene.object(object).name.as_str()), Some("ball"));
    assert_eq!(pixel.rays, 3, "one camera ray and two feelers");
}

#[test]
fn at_the_depth_limit_a_mirror_spawns_nothing_and_says_so() {
    let mut builder = SceneBuilder::new(camera([0.0, 0.0, -5.0], [0.0, 0.0, 0.0]));
    let mirror = builder.add_material(Material { reflective: Color::gray(0.9), ..Material::default() });
    builder
        .add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.0)), Transform::IDENTITY, mirror, true)
        .unwrap();
    let scene = builder.build();
    let mut settings = one_pixel();
    settings.tracer.max_depth = 0;
    let limited = explained(&scene, &settings);
    assert!(limited.trees[0].hit().unwrap().at_depth_limit);
    assert!(limited.trees[0].children.is_empty());
    // One level deeper, the reflected ray (straight back at the camera) misses.
    settings.tracer.max_depth = 1;
    let deeper = explained(&scene, &settings);
    let tree = &deeper.trees[0];
    assert!(!tree.hit().unwrap().at_depth_limit);
    assert_eq!(tree.children.len(), 1);
    assert_eq!(tree.children[0].kind, RayKind::Reflected);
    assert_color(tree.children[0].coefficient, [0.9; 3]);
    assert_relative_eq!(tree.children[0].direction.z, -1.0, max_relative = 1e-6);
}

#[test]
fn every_sample_of_a_supersampled_pixel_has_its_tree_and_they_average_to_the_pixel() {
    let scene = lit_sphere_scene();
    let settings = RenderSettings { width: 3, height: 3, samples_per_axis: 3, ..RenderSettings::default() };
    let rendered = render(&scene, &settings, &Unobserved).unwrap();
    let layered = render_layers(&scene, &settings, &Unobserved).unwrap();
    for (y, x) in (0..3).flat_map(|y| (0..3).map(move |x| (y, x))) {
        let explanation = explain_pixel(&scene, &settings, x, y).unwrap();
        assert_eq!(explanation.trees.len(), 9);
        let bits = |color: Color| color.to_array().map(f32::to_bits);
        assert_eq!(bits(explanation.pixel_color), bits(rendered.film.pixel(x, y)));
        assert_eq!(bits(layered.layers.pixel(x, y).beauty), bits(rendered.film.pixel(x, y)));
        let mean = (0..9).fold(Color::BLACK, |sum, index| sum + explanation.sample_color(index).unwrap()) / 9.0;
        assert_color(mean, explanation.pixel_color.to_array());
    }
    let total: u64 = layered.layers.pixels().iter().map(|pixel| pixel.rays).sum();
    assert_eq!(total, layered.stats.rays.total());
}

#[test]
fn a_pixel_outside_the_image_is_an_error() {
    let error = explain_pixel(&slab_scene(), &one_pixel(), 1, 0).unwrap_err();
    assert_eq!(error.to_string(), "pixel (1, 0) is outside the 1x1 image (x runs 0 to 0, y 0 to 0)");
}

/// A white matte floor seen at (0, 0, 0) by a one-pixel camera, under a 2 x 2 rectangle light
/// 4 above it sampled at the centres of 4 x 4 strata (no jitter); with `hidden`, an opaque
/// sheet at height 1.9 to 2 covering `x < 0` hides the half of the light at `x < 0`.
fn half_hidden_rect_light(hidden: bool) -> Scene {
    let mut builder = SceneBuilder::new(camera([0.0, 1.0, -3.0], [0.0, 0.0, 0.0]));
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let matte = Material {
        color: Texture::Solid(Color::WHITE),
        ambient: Color::BLACK,
        diffuse: 0.8,
        specular: Color::BLACK,
        ..Material::default()
    };
    let floor = builder.add_material(matte.clone());
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    if hidden {
        let sheet = builder.add_material(matte);
        let shape = Shape::Box(AxisBox::new(Vec3A::new(-10.0, 1.9, -10.0), Vec3A::new(0.0, 2.0, 10.0)));
        builder.add_object("sheet", shape, Transform::IDENTITY, sheet, true).unwrap();
    }
    builder.add_light(Light::Rect(RectLight {
        position: Vec3A::new(0.0, 4.0, 0.0),
        u: Vec3A::new(2.0, 0.0, 0.0),
        v: Vec3A::new(0.0, 0.0, 2.0),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
        sampling: AreaSampling { samples_per_axis: 4, jitter: false, adaptive: None },
    }));
    builder.build()
}

#[test]
fn a_half_hidden_area_light_is_one_group_of_sixteen_samples_eight_of_them_blocked() {
    // The feeler from the origin to the light's point (x, 4, z) crosses height 2 at x / 2:
    // the sheet blocks it exactly where x < 0. The strata centres are at x = +-0.25, +-0.75:
    // two columns of four are blocked, two seen. The scene is symmetric about x = 0, so the
    // seen half adds half the open light's diffuse.
    let open = explained(&half_hidden_rect_light(false), &one_pixel());
    let hidden = explained(&half_hidden_rect_light(true), &one_pixel());
    let open_hit = open.trees[0].hit().unwrap();
    let hit = hidden.trees[0].hit().unwrap();
    let groups: Vec<_> = hit.light_groups().collect();
    assert_eq!(groups.len(), 1);
    let group = &groups[0];
    assert!(group.is_sampled());
    assert_eq!(group.samples.len(), 16);
    let tally = group.tally();
    assert_eq!((tally.visible, tally.attenuated, tally.blocked, tally.not_sent, tally.blended), (8, 0, 8, 0, 0));
    assert_relative_eq!(tally.mean(), 0.5);
    for sample in group.samples {
        let LightTarget::Point(point) = sample.target else { panic!("a rect light's sample is a point") };
        assert_relative_eq!(point.y, 4.0);
        let expected = if point.x < 0.0 { FeelerOutcome::Blocked } else { FeelerOutcome::Free };
        assert_eq!(sample.feeler, Some(expected), "sample {} at {point}", sample.sample);
        assert!([0.25_f32, 0.75].iter().any(|x| (point.x.abs() - x).abs() < 1e-6), "{point}");
    }
    let open_tally = open_hit.light_groups().next().unwrap().tally();
    assert_eq!(open_tally.visible, 16);
    assert_color(tally.diffuse * 2.0, open_tally.diffuse.to_array());
    // The listed samples' terms add up to the group's, which is all the hit's local colour
    // (no ambient anywhere), which is the sample.
    let listed = group.samples.iter().fold(Color::BLACK, |sum, sample| sum + sample.ambient + sample.diffuse);
    assert_color(listed, tally.total().to_array());
    assert_color(hit.local_total(), tally.total().to_array());
    assert_color(hidden.trees[0].color, tally.total().to_array());
    // The counters saw the same 16 feelers, all to the area light.
    let rays = &hidden.rays;
    assert_eq!((rays.shadow, rays.area_shadow, rays.shadow_free, rays.shadow_blocked), (16, 16, 8, 8));
}

#[test]
fn a_still_life_under_an_area_light_explains_every_sample_of_the_light() {
    // The still life (tests/common) under a jittered 3 x 3 rect light instead of its point
    // light: at every hit of every pixel the light is one group of 9 samples whose outcomes
    // add up to 9 and whose terms add up to the group's, and over a pixel's trees the
    // outcomes are the counters'. The balls' shadows have penumbrae.
    let light = Light::Rect(RectLight {
        position: Vec3A::new(-3.0, 5.0, -4.0),
        u: Vec3A::new(1.5, 0.0, 0.0),
        v: Vec3A::new(0.0, 0.0, 1.5),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
        sampling: AreaSampling { samples_per_axis: 3, jitter: true, adaptive: None },
    });
    let scene = scenes::still_life(
        scenes::still_life_camera(),
        scenes::still_life_floor(),
        ReadyMaterial::Mirror.material(),
        ReadyMaterial::Glass.material(),
        light,
    );
    let settings = RenderSettings { width: 24, height: 18, samples_per_axis: 2, ..RenderSettings::default() };
    let rendered = render(&scene, &settings, &Unobserved).unwrap();
    let mut penumbra = 0;
    for (x, y) in (0..18).flat_map(|y| (0..24).map(move |x| (x, y))) {
        let explanation = explain_pixel(&scene, &settings, x, y).unwrap();
        let bits = |color: Color| color.to_array().map(f32::to_bits);
        assert_eq!(bits(explanation.pixel_color), bits(rendered.film.pixel(x, y)), "pixel ({x}, {y})");
        let (mut free, mut blocked, mut attenuated) = (0, 0, 0);
        for tree in &explanation.trees {
            assert_color(contributions(tree), tree.color.to_array());
            for hit in tree.walk().filter_map(RayNode::hit) {
                for group in hit.light_groups() {
                    assert_eq!(group.samples.len(), 9);
                    let tally = group.tally();
                    assert_eq!(tally.sent() + tally.not_sent, 9);
                    let listed =
                        group.samples.iter().fold(Color::BLACK, |sum, s| sum + s.ambient + s.diffuse + s.specular);
                    assert_color(listed, tally.total().to_array());
                    if tally.visible > 0 && tally.blocked > 0 {
                        penumbra += 1;
                    }
                    free += tally.visible;
                    blocked += tally.blocked;
                    attenuated += tally.attenuated;
                }
            }
        }
        let rays = &explanation.rays;
        assert_eq!(
            (rays.shadow_free, rays.shadow_blocked, rays.shadow_attenuated),
            (free.into(), blocked.into(), attenuated.into())
        );
        assert_eq!(rays.area_shadow, rays.shadow);
    }
    assert!(penumbra > 0, "some hit is in a penumbra");
}

/// Every glossy group of the tree with the hit it belongs to and its parent ray.
fn glossy_groups(tree: &RayNode) -> Vec<(&RayNode, &HitNode, &GlossyGroup)> {
    tree.walk()
        .filter_map(|node| node.hit().map(|hit| (node, hit)))
        .flat_map(|(node, hit)| hit.glossy.iter().map(move |group| (node, hit, group)))
        .collect()
}

#[test]
fn a_rough_mirror_s_hit_groups_its_glossy_rays_and_they_shrink_with_depth() {
    // The still life with a rough mirror (0.2, 9 rays) over a rough floor (0.3, 16 rays): a
    // camera ray on the mirror ball spreads its R ray into 9 of weight 0.9 / 9 each; a
    // glossy ray that meets the floor spreads into glossy_rays_at_depth(16, 1) = 4, and so on.
    let mirror = Material { reflect_roughness: 0.2, glossy_samples: 9, ..ReadyMaterial::Mirror.material() };
    let floor = Material { reflective: Color::gray(0.3), reflect_roughness: 0.3, ..scenes::still_life_floor() };
    let scene = scenes::still_life(
        scenes::still_life_camera(),
        floor,
        mirror,
        ReadyMaterial::Glass.material(),
        scenes::still_life_light(),
    );
    let settings = RenderSettings { width: 40, height: 30, samples_per_axis: 1, ..RenderSettings::default() };
    let rendered = render(&scene, &settings, &Unobserved).unwrap();
    let mut on_the_mirror = 0;
    for x in (4..36).step_by(4) {
        let explanation = explain_pixel(&scene, &settings, x, 15).unwrap();
        let rendered = rendered.film.pixel(x, 15).to_array().map(f32::to_bits);
        assert_eq!(explanation.pixel_color.to_array().map(f32::to_bits), rendered);
        let tree = &explanation.trees[0];
        assert_color(contributions(tree), tree.color.to_array());
        let groups = glossy_groups(tree);
        let listed: u64 = groups.iter().map(|(_, _, group)| u64::from(group.count)).sum();
        assert_eq!(listed, explanation.rays.glossy, "pixel ({x}, 15)");
        for (parent, hit, group) in &groups {
            let material = scene.material_of(hit.object);
            assert_eq!(group.kind, RayKind::Reflected);
            assert_eq!(group.roughness, material.reflect_roughness);
            assert_eq!(group.count, glossy_rays_at_depth(material.glossy_samples, parent.depth));
            let rays = group.rays(parent);
            assert_eq!(rays.len(), group.count as usize);
            // Each carries 1 / N of the reflective weight, and the mean of what they return
            // times that weight is what the parent got from them.
            let share = material.reflective * (1.0 / group.count as f32);
            for ray in rays {
                assert_color(ray.coefficient, share.to_array());
            }
            let tally = group.tally(parent);
            assert_eq!(tally.hits + tally.misses, group.count);
            let subtrees = rays.iter().fold(Color::BLACK, |sum, ray| sum + contributions(ray));
            assert_color(tally.contribution, subtrees.to_array());
        }
        let camera_hit = tree.hit().unwrap();
        if scene.object(camera_hit.object).name == "mirror" {
            on_the_mirror += 1;
            assert_eq!(
                camera_hit.glossy,
                [GlossyGroup { kind: RayKind::Reflected, count: 9, roughness: 0.2, first_child: 0 }]
            );
            assert_eq!(tree.children.len(), 9);
        }
    }
    assert!(on_the_mirror > 0, "a pixel of row 15 is on the mirror ball");
}
