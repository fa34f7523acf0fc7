//! A material's optics keys (issue 30): `fresnel`, the absorption of its medium
//! (`attenuation_color` and `attenuation_distance`, or POV-Ray's `fade_color`,
//! `fade_distance` and `fade_power`), `dispersion` or `abbe` with `dispersion_samples`, and
//! `metal`. docs/scene-format.md gives each formula and its source.

use crate::decode::Fields;
use crate::decode::values::{Bound, choice, color, integer_in, number_in, numbers, string};
use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use crate::suggest;
use glint_core::material::{
    Absorption, Conductor, DEFAULT_DISPERSION_SAMPLES, Dispersion, FresnelMode, MAX_DISPERSION_SAMPLES, Material, Metal,
};
use glint_core::math::Color;
use glint_core::math::optics::normal_incidence_reflectance;
use glint_core::math::spectrum::abbe_from_dispersion;

/// The optics keys of one material, as written.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OpticsDto {
    pub fresnel: Option<FresnelMode>,
    pub absorption: Option<Absorption>,
    /// The Abbe number, from `abbe` or `dispersion`; infinite for `dispersion = 0`.
    pub abbe: Option<f32>,
    pub dispersion_samples: Option<u32>,
    pub conductor: Option<Conductor>,
}

const FRESNEL_MODES: [(&str, FresnelMode); 3] =
    [("none", FresnelMode::None), ("schlick", FresnelMode::Schlick), ("exact", FresnelMode::Exact)];

/// The `fade_power` a material with `fade_distance` and no power gets: POV-Ray's usual
/// inverse-square choice.
const DEFAULT_FADE_POWER: f32 = 2.0;

impl OpticsDto {
    /// Whether the material asks for weights that depend on the angle, so that an unset
    /// `reflective` means 1 (the rule: "default 1 when Fresnel is on").
    fn turns_on_angular_weights(&self) -> bool {
        self.fresnel.is_some_and(FresnelMode::is_on) || self.conductor.is_some()
    }

    /// `material` with these keys applied; `reflective_given` and `transparency_given` say
    /// whether the material wrote its own `reflective` and `transparency`.
    pub fn apply(&self, mut material: Material, reflective_given: bool, transparency_given: bool) -> Material {
        if self.turns_on_angular_weights() && !reflective_given && !material.has_angular_weights() {
            material.reflective = Color::WHITE;
        }
        // `fresnel = "none"` on a Fresnel base (`preset = "glass"`) gives the fixed split
        // glint's ready dielectrics had before: R0 = ((n - 1) / (n + 1))^2 reflected, the
        // rest transmitted, unless the material writes its own weights.
        if self.fresnel == Some(FresnelMode::None) && material.fresnel.is_on() {
            let reflectance = normal_incidence_reflectance(1.0, material.ior);
            if !reflective_given {
                material.reflective = material.reflective * reflectance;
            }
            if !transparency_given {
                material.transparency = material.transparency * (1.0 - reflectance);
            }
        }
        if let Some(fresnel) = self.fresnel {
            material.fresnel = fresnel;
        }
        if let Some(absorption) = self.absorption {
            material.absorption = absorption;
        }
        let samples = self
            .dispersion_samples
            .or(material.dispersion.map(|dispersion| dispersion.samples))
            .unwrap_or(DEFAULT_DISPERSION_SAMPLES);
        match self.abbe {
            Some(abbe) if abbe.is_finite() => material.dispersion = Some(Dispersion { abbe, samples }),
            Some(_) => material.dispersion = None,
            None => {
                if let Some(dispersion) = &mut material.dispersion {
                    dispersion.samples = samples;
                }
            }
        }
        if let Some(conductor) = self.conductor {
            material.conductor = Some(conductor);
        }
        material
    }
}

/// Reads the optics keys of the material whose fields are `fields`.
pub fn decode(fields: &mut Fields, diagnostics: &mut Diagnostics) -> OpticsDto {
    let positive =
        |node: &Node, diagnostics: &mut Diagnostics| number_in(node, Bound::Exclusive(0.0), Bound::None, diagnostics);
    let fresnel = fields.optional("fresnel").and_then(|node| choice(node, &FRESNEL_MODES, diagnostics));

    let attenuation_color = fields.optional("attenuation_color");
    let attenuation_distance = fields.optional("attenuation_distance");
    let fade_color = fields.optional("fade_color");
    let fade_distance = fields.optional("fade_distance");
    let fade_power = fields.optional("fade_power");
    let beer_lambert = attenuation_color.or(attenuation_distance);
    let fade = fade_distance.or(fade_color).or(fade_power);
    let absorption = match (beer_lambert, fade) {
        (Some(_), Some(fade)) => {
            diagnostics
                .error(fade.span.clone(), "a material's medium absorbs by one curve: `attenuation_*` or `fade_*`")
                .set_help("`attenuation_color`/`attenuation_distance` is glTF's Beer-Lambert law, `fade_*` POV-Ray's curve; keep one");
            None
        }
        (Some(_), None) => {
            let color = attenuation_color.map_or(Some(Color::WHITE), |node| absorption_color(node, diagnostics));
            let distance = attenuation_distance.map_or(Some(1.0), |node| positive(node, diagnostics));
            color.zip(distance).map(|(color, distance)| Absorption::BeerLambert { color, distance })
        }
        (None, Some(first)) => {
            let distance = match fade_distance {
                Some(node) => positive(node, diagnostics),
                None => {
                    diagnostics
                        .error(first.span.clone(), "`fade_color` and `fade_power` need a `fade_distance`")
                        .set_help("add `fade_distance = D`: the distance at which POV-Ray's fade reaches half");
                    None
                }
            };
            let color = fade_color.map_or(Some(Color::BLACK), |node| absorption_color(node, diagnostics));
            let power = fade_power.map_or(Some(DEFAULT_FADE_POWER), |node| positive(node, diagnostics));
            match (color, distance, power) {
                (Some(color), Some(distance), Some(power)) => Some(Absorption::PovRayFade { color, distance, power }),
                _ => None,
            }
        }
        (None, None) => None,
    };

    let abbe = match (fields.optional("dispersion"), fields.optional("abbe")) {
        (Some(_), Some(abbe)) => {
            diagnostics
                .error(abbe.span.clone(), "a material gives `dispersion` or `abbe`, not both")
                .set_help("`dispersion` is glTF's 20 / V_d, `abbe` the Abbe number V_d itself; keep one");
            None
        }
        (Some(dispersion), None) => number_in(dispersion, Bound::Inclusive(0.0), Bound::Inclusive(20.0), diagnostics)
            .map(|dispersion| if dispersion == 0.0 { f32::INFINITY } else { abbe_from_dispersion(dispersion) }),
        (None, Some(abbe)) => number_in(abbe, Bound::Inclusive(1.0), Bound::None, diagnostics),
        (None, None) => None,
    };
    let dispersion_samples = fields
        .optional("dispersion_samples")
        .and_then(|node| integer_in(node, 1, i64::from(MAX_DISPERSION_SAMPLES), diagnostics))
        .map(|samples| samples as u32);

    let conductor = fields.optional("metal").and_then(|node| metal(node, diagnostics));
    OpticsDto { fresnel, absorption, abbe, dispersion_samples, conductor }
}

/// An absorption colour: every channel in `[0, 1]`, what is left after one distance.
fn absorption_color(node: &Node, diagnostics: &mut Diagnostics) -> Option<Color> {
    let value = color(node, diagnostics)?;
    if value.to_array().iter().any(|channel| !(0.0..=1.0).contains(channel)) {
        diagnostics
            .error(node.span.clone(), "an absorption colour has every channel between 0 and 1")
            .set_help("it is the share of light left after one distance: 1 keeps everything, 0 nothing");
        return None;
    }
    Some(value)
}

/// `metal = "gold"`, a measured metal by name, or `metal = { n = [r, g, b], k = [r, g, b] }`.
fn metal(node: &Node, diagnostics: &mut Diagnostics) -> Option<Conductor> {
    if let Value::Table(_) = node.value {
        let mut fields = Fields::of(node, "a metal's complex index".to_string(), diagnostics)?;
        let n = fields.required("n", diagnostics).and_then(|node| numbers::<3>(node, diagnostics));
        let k = fields.required("k", diagnostics).and_then(|node| numbers::<3>(node, diagnostics));
        fields.finish(diagnostics);
        let (n, k) = (n?, k?);
        if n.iter().chain(&k).any(|value| *value <= 0.0) {
            diagnostics
                .error(node.span.clone(), "a metal's `n` and `k` are positive in every channel")
                .set_help("they are the real and imaginary parts of its refractive index at red, green and blue");
            return None;
        }
        return Some(Conductor { n: Color::from_array(n), k: Color::from_array(k) });
    }
    let name = string(node, diagnostics)?;
    if let Some(metal) = Metal::from_name(name) {
        let (n, k) = metal.complex_ior();
        return Some(Conductor { n, k });
    }
    let names: Vec<&str> = Metal::ALL.iter().map(|metal| metal.name()).collect();
    diagnostics.error(node.span.clone(), format!("unknown metal `{name}`")).set_help(suggest::hint(name, &names));
    None
}
