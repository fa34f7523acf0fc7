//! Small hand-built scenes shared by the rendering tests (parts.rs, tile_subset.rs).

use glint_core::camera::Camera;
use glint_core::geometry::{Shape, Sphere};
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::material::Material;
use glint_core::math::{Color, Transform, Vec3A};
use glint_core::scene::{Scene, SceneBuilder};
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
