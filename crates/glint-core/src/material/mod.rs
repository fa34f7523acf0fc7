//! What a surface does with light: the coefficients of the seed's local model, and the
//! reflective and transparent weights of the rays it spawns.

mod medium;
mod metal;
mod ready;

pub use medium::Medium;
pub use metal::Metal;
pub use ready::ReadyMaterial;

use crate::math::Color;
use crate::texture::Texture;

/// Which highlight formula a material uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SpecularModel {
    /// Phong 1975: `(R . V)^n` with `R` the light vector mirrored about the normal.
    #[default]
    Phong,
    /// Blinn 1977: `(N . H)^n` with `H` the unit half vector of light and view.
    BlinnPhong,
}

/// A surface's response to light. Every colour is linear RGB.
///
/// The local colour at a hit is
/// `emissive + A * ambient * color + sum over lit lights of
///  S_j * (La_j * ambient * color + Lc_j * (diffuse * color * (N . L) + specular * highlight))`
/// with `A` the scene's ambient light, `La_j` a light's own ambient, `Lc_j` its colour at the
/// hit and `S_j` what its shadow feeler let through.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The surface colour, solid or a pattern.
    pub color: Texture,
    /// Ambient coefficient: scales the colour under ambient light.
    pub ambient: Color,
    /// Lambert diffuse coefficient: scales the colour under direct light.
    pub diffuse: f32,
    /// Highlight colour and strength (not scaled by the surface colour).
    pub specular: Color,
    /// Highlight exponent `n`.
    pub shininess: f32,
    pub specular_model: SpecularModel,
    /// Light the surface gives off by itself.
    pub emissive: Color,
    /// Weight of the reflected ray.
    pub reflective: Color,
    /// Weight of the refracted ray, and what a shadow feeler keeps at each crossing.
    pub transparency: Color,
    /// Absolute refractive index of the material's interior.
    pub ior: f32,
    /// Nested-dielectric priority (Schmidt and Budge 2002): where transparent objects
    /// overlap, the one with the higher priority fills the overlap.
    pub priority: i32,
}

impl Default for Material {
    /// A plain light-grey diffuse surface: what an object without a material gets.
    fn default() -> Self {
        Self {
            color: Texture::Solid(Color::gray(0.8)),
            ambient: Color::gray(0.1),
            diffuse: 0.9,
            specular: Color::BLACK,
            shininess: 32.0,
            specular_model: SpecularModel::Phong,
            emissive: Color::BLACK,
            reflective: Color::BLACK,
            transparency: Color::BLACK,
            ior: 1.0,
            priority: 0,
        }
    }
}

impl Material {
    #[inline]
    pub fn is_transparent(&self) -> bool {
        !self.transparency.is_black()
    }

    #[inline]
    pub fn is_reflective(&self) -> bool {
        !self.reflective.is_black()
    }
}
