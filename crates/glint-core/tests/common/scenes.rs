//! Small hand-built scenes shared by the rendering tests (parts.rs, tile_subset.rs, and the
//! still life of explain.rs, glossy.rs and thin_lens.rs).

use glint_core::camera::Camera;
use glint_core::geometry::{Plane, Shape, Sphere};
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::material::Material;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::scene::{Environment, Scene, SceneBuilder};
use glint_core::texture::Texture;

/// A glass ball in front of a diffuse one, lit by a point light: reflected, refracted and
/// shadow rays in every tile.
pub fn glass_and_matte_balls() -> Scene {
    let camera = Camera::look_at(Vec3A::new(0.0, 0.5, -6.0), Vec3A::ZERO, Vec3A::Y, 40.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let glass = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        diffuse: 0.1,
        transparency: Color::gray(0.8),
        ior: 1.5,
        ..Material::default()
    });
    let matte =
        builder.add_material(Material { color: Texture::Solid(Color::new(0.8, 0.3, 0.1)), ..Material::default() });
    builder
        .add_object(
            "glass",
            Shape::Sphere(Sphere::new(Vec3A::new(-0.5, 0.0, 0.0), 1.0)),
            Transform::IDENTITY,
            glass,
            true,
        )
        .unwrap();
    builder
        .add_object(
            "matte",
            Shape::Sphere(Sphere::new(Vec3A::new(1.0, 0.0, 2.0), 1.2)),
            Transform::IDENTITY,
            matte,
            true,
        )
        .unwrap();
    builder.add_light(Light::Point(PointLight {
        position: Vec3A::new(-3.0, 4.0, -4.0),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }));
    builder.build()
}

/// Every optic of issue 30 at once: an absorbing glass ball with exact Fresnel, a dispersive
/// one with Schlick's, and a gold ball, over a diffuse floor under a point light.
pub fn optics_showcase() -> Scene {
    use glint_core::geometry::Plane;
    use glint_core::material::{Absorption, Dispersion, FresnelMode, Metal, ReadyMaterial};
    let camera = Camera::look_at(Vec3A::new(0.0, 1.5, -6.0), Vec3A::new(0.0, 0.5, 0.0), Vec3A::Y, 45.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let tinted = builder.add_material(Material {
        absorption: Absorption::BeerLambert { color: Color::new(0.4, 0.8, 0.6), distance: 0.7 },
        ..ReadyMaterial::Glass.material()
    });
    let dispersive = builder.add_material(Material {
        fresnel: FresnelMode::Schlick,
        dispersion: Some(Dispersion { abbe: 12.0, samples: 5 }),
        ..ReadyMaterial::Glass.material()
    });
    let gold = builder.add_material(ReadyMaterial::Polished(Metal::Gold).material());
    let floor =
        builder.add_material(Material { color: Texture::Solid(Color::new(0.8, 0.8, 0.7)), ..Material::default() });
    let ball = |x: f32| Shape::Sphere(Sphere::new(Vec3A::new(x, 0.8, 0.0), 0.8));
    for (name, x, material) in [("tinted", -1.8, tinted), ("dispersive", 0.0, dispersive), ("gold", 1.8, gold)] {
        builder.add_object(name, ball(x), Transform::IDENTITY, material, true).unwrap();
    }
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    builder.add_light(Light::Point(PointLight {
        position: Vec3A::new(-3.0, 6.0, -4.0),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }));
    builder.build()
}

/// The camera the still life is seen by: from in front and a little above.
pub fn still_life_camera() -> Camera {
    Camera::look_at(Vec3A::new(0.0, 1.2, -5.0), Vec3A::new(0.0, 0.8, 0.0), Vec3A::Y, 40.0).unwrap()
}

/// The still life's floor material: a matte grey.
pub fn still_life_floor() -> Material {
    Material { color: Texture::Solid(Color::gray(0.7)), ..Material::default() }
}

/// The still life's light: a white point light above, to the left and in front.
pub fn still_life_light() -> Light {
    Light::Point(PointLight {
        position: Vec3A::new(-3.0, 5.0, -4.0),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    })
}

/// A mirror ball, a glass ball and a matte ball on a floor under a sky-blue background, of
/// the materials given, seen by `camera`, lit by `light` (the still life's is
/// [`still_life_light`]).
pub fn still_life(camera: Camera, floor: Material, mirror: Material, glass: Material, light: Light) -> Scene {
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::new(0.3, 0.5, 0.8), ..Environment::default() });
    let floor = builder.add_material(floor);
    let matte =
        builder.add_material(Material { color: Texture::Solid(Color::new(0.9, 0.3, 0.2)), ..Material::default() });
    let mirror = builder.add_material(mirror);
    let glass = builder.add_material(glass);
    builder.add_object("floor", Shape::Plane(Plane), Transform::IDENTITY, floor, true).unwrap();
    let ball = |x: f32, z: f32| Shape::Sphere(Sphere::new(Vec3A::new(x, 0.8, z), 0.8));
    builder.add_object("mirror", ball(-1.0, 0.0), Transform::IDENTITY, mirror, true).unwrap();
    builder.add_object("glass", ball(1.2, -1.5), Transform::IDENTITY, glass, true).unwrap();
    builder.add_object("matte", ball(0.5, 3.0), Transform::IDENTITY, matte, true).unwrap();
    builder.add_light(light);
    builder.build()
}

/// [`glass_and_matte_balls`] with the matte ball rolling to the left and spinning while the
/// shutter is open over `[0, 1]`: moving objects in every tile's secondary rays.
pub fn moving_balls() -> Scene {
    use glint_core::math::motion::{ObjectMotion, Shutter, Track};
    let camera = Camera::look_at(Vec3A::new(0.0, 0.5, -6.0), Vec3A::ZERO, Vec3A::Y, 40.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let glass = builder.add_material(Material {
        color: Texture::Solid(Color::WHITE),
        diffuse: 0.1,
        transparency: Color::gray(0.8),
        ior: 1.5,
        ..Material::default()
    });
    let matte =
        builder.add_material(Material { color: Texture::Solid(Color::new(0.8, 0.3, 0.1)), ..Material::default() });
    let motion = ObjectMotion {
        translate: Track::new(vec![(0.0, Vec3A::new(1.0, 0.0, 2.0)), (1.0, Vec3A::new(-1.5, 0.0, 2.0))]),
        rotate_z: Track::new(vec![(0.0, 0.0), (1.0, 90.0)]),
        ..ObjectMotion::default()
    };
    builder
        .add_object(
            "glass",
            Shape::Sphere(Sphere::new(Vec3A::new(-0.5, 0.0, 0.0), 1.0)),
            Transform::IDENTITY,
            glass,
            true,
        )
        .unwrap();
    let ball = builder
        .add_object("matte", Shape::Sphere(Sphere::new(Vec3A::ZERO, 1.2)), motion.at(0.0).unwrap(), matte, true)
        .unwrap();
    builder.object_motion(ball, motion).shutter(Shutter::new(0.0, 1.0).unwrap());
    builder.add_light(Light::Point(PointLight {
        position: Vec3A::new(-3.0, 4.0, -4.0),
        color: Color::WHITE,
        intensity: 1.0,
        falloff: Falloff::None,
        ambient: Color::BLACK,
    }));
    builder.build()
}
