//! The optics a material may ask for beyond the seed's fixed weights: Fresnel weighting of
//! the reflected and refracted rays, absorption inside its medium, dispersion, and the
//! complex index of a metal. Each is off by default, so a material that asks for none of
//! them is traced exactly as the seed says.

use crate::math::Color;
use crate::math::absorption::beer_lambert;
use crate::math::spectrum::{Cauchy, abbe_from_dispersion};

/// How a dielectric surface splits light between its reflected and refracted rays.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FresnelMode {
    /// The seed's fixed `reflective` and `transparency` weights.
    #[default]
    None,
    /// Schlick's approximation (Schlick 1994, "An Inexpensive BRDF Model for
    /// Physically-based Rendering").
    Schlick,
    /// The exact unpolarised Fresnel equations (Hecht, Optics, section 4.6).
    Exact,
}

impl FresnelMode {
    pub const ALL: [FresnelMode; 3] = [FresnelMode::None, FresnelMode::Schlick, FresnelMode::Exact];

    /// The name scene files use.
    pub fn name(self) -> &'static str {
        match self {
            FresnelMode::None => "none",
            FresnelMode::Schlick => "schlick",
            FresnelMode::Exact => "exact",
        }
    }

    pub fn is_on(self) -> bool {
        self != FresnelMode::None
    }
}

/// What light keeps after travelling through a material's interior.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Absorption {
    /// The medium is clear.
    #[default]
    None,
    /// Beer–Lambert: over a length `x` each channel keeps `color ^ (x / distance)`
    /// (glTF KHR_materials_volume's `attenuationColor` and `attenuationDistance`).
    BeerLambert { color: Color, distance: f32 },
    /// POV-Ray 3.7's `fade_color`, `fade_distance` and `fade_power`, a different curve:
    /// see [`crate::math::absorption::povray_fade`].
    PovRayFade { color: Color, distance: f32, power: f32 },
}

impl Absorption {
    pub fn is_none(&self) -> bool {
        matches!(self, Absorption::None)
    }

    /// What light keeps over `length` inside the medium.
    #[inline]
    pub fn transmittance(&self, length: f32) -> Color {
        match *self {
            Absorption::None => Color::WHITE,
            Absorption::BeerLambert { color, distance } => beer_lambert(color, distance, length),
            Absorption::PovRayFade { color, distance, power } => {
                crate::math::absorption::povray_fade(color, distance, power, length)
            }
        }
    }
}

/// A refractive index that depends on wavelength, and how many wavelength samples a
/// refraction into or out of it splits into.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dispersion {
    /// The Abbe number `V_d = (n_d - 1) / (n_F - n_C)`; KHR_materials_dispersion's
    /// `dispersion` is `20 / V_d`.
    pub abbe: f32,
    /// Wavelength samples a white ray splits into (POV-Ray's `dispersion_samples`, default 7).
    pub samples: u32,
}

/// POV-Ray's default `dispersion_samples`, glint's too.
pub const DEFAULT_DISPERSION_SAMPLES: u32 = 7;
/// The most wavelength samples one refraction may split into.
pub const MAX_DISPERSION_SAMPLES: u32 = 64;

impl Dispersion {
    /// From KHR_materials_dispersion's `dispersion`, `20 / V_d`.
    pub fn from_dispersion(dispersion: f32, samples: u32) -> Self {
        Self { abbe: abbe_from_dispersion(dispersion), samples }
    }

    /// Cauchy's two-term fit through `ior` at the d-line and this Abbe number.
    pub fn cauchy(&self, ior: f32) -> Cauchy {
        Cauchy::from_abbe(ior, self.abbe)
    }
}

/// A metal's complex refractive index `n + i k`, per RGB channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conductor {
    pub n: Color,
    pub k: Color,
}
