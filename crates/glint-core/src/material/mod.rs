//! What a surface does with light: the coefficients of the seed's local model, and the
//! reflective and transparent weights of the rays it spawns.

mod medium;
mod metal;
mod optics;
mod ready;

pub use medium::Medium;
pub use metal::Metal;
pub use optics::{Absorption, Conductor, DEFAULT_DISPERSION_SAMPLES, Dispersion, FresnelMode, MAX_DISPERSION_SAMPLES};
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
    /// Whether the reflected and refracted weights follow Fresnel's equations: `F` times
    /// `reflective` and `1 - F` times `transparency`. Off: the seed's fixed weights.
    pub fresnel: FresnelMode,
    /// What light keeps travelling through the interior.
    pub absorption: Absorption,
    /// An index that depends on wavelength: `ior` is the index at the d-line (587.56 nm).
    pub dispersion: Option<Dispersion>,
    /// A metal: the reflected weight and the highlight are tinted by the conductor's Fresnel
    /// reflectance, whatever `fresnel` says.
    pub conductor: Option<Conductor>,
    /// How rough the reflection is, in `[0, 1]`: 0 is the seed's mirror ray, more spreads it
    /// into [`Material::glossy_samples`] rays over a Phong lobe ([`crate::math::lobe`]).
    pub reflect_roughness: f32,
    /// How rough the refraction is, in `[0, 1]`, as `reflect_roughness` is for reflection.
    pub transmit_roughness: f32,
    /// How many glossy rays a rough surface sends at the first hit of a camera ray; fewer
    /// deeper ([`glossy_rays_at_depth`]).
    pub glossy_samples: u32,
}

/// The default [`Material::glossy_samples`].
pub const DEFAULT_GLOSSY_SAMPLES: u32 = 16;

/// The most [`Material::glossy_samples`] a material may ask for.
pub const MAX_GLOSSY_SAMPLES: u32 = 1024;

/// The glossy rays a rough surface sends at a hit of a ray at tree depth `depth` (camera
/// rays are 0): all `glossy_samples` at depth 0, at most 4 at depth 1, one deeper. A tree of
/// depth `d` then has at most `N * 4` glossy rays at its first two levels and no further
/// growth from gloss below, so the cost stays bounded by `4 N` times the mirror's.
#[inline]
pub fn glossy_rays_at_depth(glossy_samples: u32, depth: u32) -> u32 {
    match depth {
        0 => glossy_samples,
        1 => glossy_samples.min(4),
        _ => 1,
    }
    .max(1)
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
            fresnel: FresnelMode::None,
            absorption: Absorption::None,
            dispersion: None,
            conductor: None,
            reflect_roughness: 0.0,
            transmit_roughness: 0.0,
            glossy_samples: DEFAULT_GLOSSY_SAMPLES,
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

    /// Whether its weights depend on the angle: Fresnel for a dielectric, or a metal.
    #[inline]
    pub fn has_angular_weights(&self) -> bool {
        self.fresnel.is_on() || self.conductor.is_some()
    }
}
