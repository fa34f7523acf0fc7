//! A material's glossy keys (issue 31): `reflect_roughness`, `transmit_roughness`, or
//! `roughness` for both, each in `[0, 1]`, and `glossy_samples`. docs/scene-format.md gives the
//! lobe and the rule for the rays a hit sends.

use crate::decode::Fields;
use crate::decode::values::{Bound, integer_in, number_in};
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use glint_core::material::{MAX_GLOSSY_SAMPLES, Material};

/// The glossy keys of one material, as written.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GlossDto {
    /// `roughness`: both sides, where the side's own key is not given.
    pub roughness: Option<f32>,
    pub reflect_roughness: Option<f32>,
    pub transmit_roughness: Option<f32>,
    pub glossy_samples: Option<u32>,
}

impl GlossDto {
    /// `material` with these keys applied: a side's own key over `roughness`, over the base's.
    pub fn apply(&self, mut material: Material) -> Material {
        if let Some(roughness) = self.reflect_roughness.or(self.roughness) {
            material.reflect_roughness = roughness;
        }
        if let Some(roughness) = self.transmit_roughness.or(self.roughness) {
            material.transmit_roughness = roughness;
        }
        if let Some(samples) = self.glossy_samples {
            material.glossy_samples = samples;
        }
        material
    }
}

/// Reads the glossy keys of the material whose fields are `fields`.
pub fn decode(fields: &mut Fields, diagnostics: &mut Diagnostics) -> GlossDto {
    let unit = |node: &Node, diagnostics: &mut Diagnostics| {
        number_in(node, Bound::Inclusive(0.0), Bound::Inclusive(1.0), diagnostics)
    };
    GlossDto {
        roughness: fields.optional("roughness").and_then(|node| unit(node, diagnostics)),
        reflect_roughness: fields.optional("reflect_roughness").and_then(|node| unit(node, diagnostics)),
        transmit_roughness: fields.optional("transmit_roughness").and_then(|node| unit(node, diagnostics)),
        glossy_samples: fields
            .optional("glossy_samples")
            .and_then(|node| integer_in(node, 1, i64::from(MAX_GLOSSY_SAMPLES), diagnostics))
            .map(|samples| samples as u32),
    }
}
