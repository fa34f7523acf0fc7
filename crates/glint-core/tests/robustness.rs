//! Numeric robustness as a property: random scenes of every shape under extreme transforms
//! (scales from 1/1000 to 20, stretched up to 1000:1, sheared by rotation), with random
//! glass, mirrors and lights (with or without Fresnel, absorption, dispersion, a metal's
//! index), seen by random cameras under both shading models, at one sample a pixel or 2 x 2
//! drawn by either sampler (independent or Sobol), moving or not while a random shutter is
//! open (motion blur). Every sample of every pixel must be a finite colour: no NaN or
//! infinity reaches the film, so none is counted and replaced by black.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::{shape, torus, unit_vector, vector};
use glint_core::camera::{Camera, CameraMotion, CameraPose};
use glint_core::geometry::Shape;
use glint_core::integrator::{Sampler, ShadingModel, TracerOptions};
use glint_core::light::{
    AreaSampling, DirectionalLight, DiskLight, Falloff, Light, PointLight, RectLight, SphereLight,
};
use glint_core::material::{Absorption, Conductor, Dispersion, FresnelMode, Material, Metal};
use glint_core::math::motion::{ObjectMotion, Shutter, Track};
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::render::{RenderSettings, Unobserved, render};
use glint_core::scene::{Environment, SceneBuilder};
use glint_core::texture::Texture;
use proptest::prelude::*;

/// Scale, rotate, move within 6 units of the origin. Scales run from 0.001 to 20 per axis.
fn placement() -> impl Strategy<Value = Transform> {
    (
        unit_vector(),
        -3.2f32..3.2,
        (0.001f32..20.0, 0.001f32..20.0, 0.001f32..20.0),
        vector(6.0),
        unit_vector(),
        -3.2f32..3.2,
    )
        .prop_map(|(axis, angle, (sx, sy, sz), offset, second_axis, second_angle)| {
            // A rotation before the scale and one after it: a general affine map, sheared.
            Transform::rotation_axis(second_axis, second_angle)
                .then(&Transform::scale(Vec3A::new(sx, sy, sz)).expect("positive factors"))
                .then(&Transform::rotation_axis(axis, angle))
                .then(&Transform::translation(offset))
        })
}

/// Issue 30's optics, each off or on at random: Fresnel, absorption by either curve,
/// dispersion, a metal.
fn optics() -> impl Strategy<Value = (FresnelMode, Absorption, Option<Dispersion>, Option<Conductor>)> {
    let fresnel = prop_oneof![Just(FresnelMode::None), Just(FresnelMode::Schlick), Just(FresnelMode::Exact)];
    let absorption = prop_oneof![
        Just(Absorption::None),
        (0.0f32..1.0, 0.001f32..10.0)
            .prop_map(|(color, distance)| Absorption::BeerLambert { color: Color::gray(color), distance }),
        (0.0f32..1.0, 0.001f32..10.0, 0.1f32..2000.0).prop_map(|(color, distance, power)| Absorption::PovRayFade {
            color: Color::gray(color),
            distance,
            power
        }),
    ];
    let dispersion =
        prop::option::of((1.0f32..100.0, 1u32..8).prop_map(|(abbe, samples)| Dispersion { abbe, samples }));
    let conductor = prop::option::of(prop::sample::select(Metal::ALL.to_vec()).prop_map(|metal| {
        let (n, k) = metal.complex_ior();
        Conductor { n, k }
    }));
    (fresnel, absorption, dispersion, conductor)
}

/// Roughness: smooth half the time (the seed's rays), else anywhere in `(0, 1]`, with 1 to 4
/// glossy rays a hit to keep the trees small.
fn gloss() -> impl Strategy<Value = (f32, f32, u32)> {
    let roughness = || prop_oneof![Just(0.0f32), 1e-6f32..=1.0];
    (roughness(), roughness(), 1u32..=4)
}

fn material() -> impl Strategy<Value = Material> {
    (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 1.0f32..3.0, 1.0f32..2000.0, 0.0f32..1.0, optics(), gloss()).prop_map(
        |(
            reflective,
            transparency,
            diffuse,
            ior,
            shininess,
            specular,
            (fresnel, absorption, dispersion, conductor),
            (reflect_roughness, transmit_roughness, glossy_samples),
        )| Material {
            color: Texture::Solid(Color::new(0.9, 0.6, 0.3)),
            diffuse,
            specular: Color::gray(specular),
            shininess,
            reflective: Color::gray(reflective),
            transparency: Color::gray(transparency),
            ior,
            fresnel,
            absorption,
            dispersion,
            conductor,
            reflect_roughness,
            transmit_roughness,
            glossy_samples,
            ..Material::default()
        },
    )
}

fn light() -> impl Strategy<Value = Light> {
    prop_oneof![
        (vector(20.0), 0.1f32..3.0).prop_map(|(position, intensity)| Light::Point(PointLight {
            position,
            color: Color::WHITE,
            intensity,
            falloff: Falloff::None,
            ambient: Color::gray(0.05),
        })),
        (unit_vector(), 0.1f32..3.0).prop_map(|(direction, intensity)| Light::Directional(DirectionalLight {
            direction,
            color: Color::WHITE,
            intensity,
            ambient: Color::BLACK,
        })),
        // Area lights of any size, from a speck to larger than the scene, full or adaptive.
        (vector(20.0), vector(4.0), vector(4.0), 1u32..4, prop::option::of(0u32..3)).prop_map(
            |(position, u, v, samples_per_axis, adaptive)| Light::Rect(RectLight {
                position,
                u,
                v,
                color: Color::WHITE,
                intensity: 1.0,
                falloff: Falloff::InverseSquare,
                ambient: Color::gray(0.05),
                sampling: AreaSampling { samples_per_axis, jitter: true, adaptive },
            })
        ),
        (vector(20.0), unit_vector(), 0.001f32..5.0, 1u32..4).prop_map(
            |(position, normal, radius, samples_per_axis)| {
                Light::Disk(DiskLight {
                    position,
                    normal,
                    radius,
                    color: Color::WHITE,
                    intensity: 1.0,
                    falloff: Falloff::None,
                    ambient: Color::BLACK,
                    sampling: AreaSampling { samples_per_axis, jitter: true, adaptive: None },
                })
            }
        ),
        (vector(20.0), 0.001f32..30.0, 1u32..4).prop_map(|(position, radius, samples_per_axis)| {
            Light::Sphere(SphereLight {
                position,
                radius,
                color: Color::WHITE,
                intensity: 1.0,
                falloff: Falloff::InverseSquare,
                ambient: Color::BLACK,
                sampling: AreaSampling { samples_per_axis, jitter: false, adaptive: Some(1) },
            })
        }),
    ]
}

/// Motion blur's motion, half the time: travel, a turn about every axis (up to two turns),
/// and a scale that keeps its sign, keyed at random times in and around the shutter.
fn motion() -> impl Strategy<Value = Option<ObjectMotion>> {
    prop::option::of(
        (vector(5.0), vector(5.0), (-720.0f32..720.0, -720.0f32..720.0), (0.01f32..5.0, 0.01f32..5.0), -1.0f32..0.5)
            .prop_map(|(from, to, (turn_x, turn_y), (scale_from, scale_to), first)| ObjectMotion {
                translate: Track::new(vec![(first, from), (first + 1.5, to)]),
                rotate_x: Track::new(vec![(0.0, 0.0), (1.0, turn_x)]),
                rotate_y: Track::new(vec![(first, 0.0), (first + 0.7, turn_y)]),
                scale: Track::new(vec![(0.0, Vec3A::splat(scale_from)), (0.5, Vec3A::new(scale_to, 1.0, scale_from))]),
                ..ObjectMotion::default()
            }),
    )
}

fn any_shape() -> impl Strategy<Value = Shape> {
    prop_oneof![4 => shape(), 1 => torus()]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn every_sample_of_a_random_scene_is_finite(
        objects in prop::collection::vec((any_shape(), placement(), material(), motion()), 1..6),
        shutter in (-1.0f32..1.0, 0.0f32..2.0),
        eye_moves_to in prop::option::of(vector(12.0)),
        lights in prop::collection::vec(light(), 1..3),
        eye in vector(12.0),
        target in vector(3.0),
        fov in 10.0f32..150.0,
        book in any::<bool>(),
        max_depth in 0u32..12,
        sobol in any::<bool>(),
        samples_per_axis in 1u32..3,
    ) {
        prop_assume!((target - eye).length() > 0.1 && (target - eye).normalize().cross(Vec3A::Y).length() > 0.01);
        let mut builder = SceneBuilder::new(Camera::look_at(eye, target, Vec3A::Y, fov).unwrap());
        builder.environment(Environment { background: Color::new(0.2, 0.3, 0.5), ..Environment::default() });
        for light in lights {
            builder.add_light(light);
        }
        for (index, (shape, placement, material, motion)) in objects.into_iter().enumerate() {
            let material = builder.add_material(material);
            let world_from_object = match &motion {
                Some(motion) => placement.then(&motion.at(0.0).unwrap()),
                None => placement,
            };
            let object = builder.add_object(format!("object {index}"), shape, world_from_object, material, true).unwrap();
            if let Some(motion) = motion {
                builder.object_motion(object, motion);
            }
        }
        // Motion blur: a shutter (empty a tenth of the time) and a camera that may travel.
        if let Some(shutter) = Shutter::new(shutter.0, shutter.0 + shutter.1) {
            builder.shutter(shutter);
            let pose = |time: f32, position: Vec3A| {
                let camera = Camera::look_at(position, target, Vec3A::Y, fov).ok()?;
                Some(CameraPose { time, position, look_at: target, up: Vec3A::Y, vertical_fov_degrees: fov, camera })
            };
            let poses = eye_moves_to.and_then(|to| Some(vec![pose(shutter.open, eye)?, pose(shutter.close, to)?]));
            if let Some(motion) = poses.and_then(CameraMotion::new) {
                builder.camera_motion(motion);
            }
        }
        let scene = builder.build();
        let model = if book { ShadingModel::RayTracerChallenge } else { ShadingModel::Glint };
        let settings = RenderSettings {
            width: 12,
            height: 12,
            samples_per_axis,
            sampler: if sobol { Sampler::Sobol } else { Sampler::Independent },
            tracer: TracerOptions { model, max_depth, min_weight: 0.0, ..TracerOptions::default() },
            threads: Some(1),
            ..RenderSettings::default()
        };
        let rendered = render(&scene, &settings, &Unobserved).unwrap();
        prop_assert_eq!(rendered.stats.rays.non_finite_samples, 0, "samples that were not finite");
        prop_assert!(rendered.film.pixels().iter().all(|pixel| pixel.is_finite()));
    }
}
