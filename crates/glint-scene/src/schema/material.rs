//! `[materials.NAME]` and inline `material = { ... }` tables.

use super::gloss::{self, GlossDto};
use super::optics::{self, OpticsDto};
use super::texture;
use crate::decode::Fields;
use crate::decode::values::{Bound, choice, color, integer_in, ior, number_in, string};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::Node;
use crate::suggest;
use glint_core::material::{Material, ReadyMaterial, SpecularModel};
use glint_core::math::Color;
use glint_core::texture::Texture;

/// What a material starts from before its own keys apply.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialBase {
    /// The plain default material.
    Default,
    /// `preset = "glass"`: a ready material.
    Preset(ReadyMaterial),
    /// `extends = "other"`: another material of the file, resolved when building.
    Extends { name: String, span: Span },
}

/// A material as written: a base, and the keys that override it.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialDto {
    pub base: MaterialBase,
    pub color: Option<Texture>,
    pub ambient: Option<Color>,
    pub diffuse: Option<f32>,
    pub specular: Option<Color>,
    pub shininess: Option<f32>,
    pub specular_model: Option<SpecularModel>,
    pub emissive: Option<Color>,
    pub reflective: Option<Color>,
    pub transparency: Option<Color>,
    pub ior: Option<f32>,
    pub priority: Option<i32>,
    /// Fresnel, absorption, dispersion and metal keys (`optics.rs`).
    pub optics: OpticsDto,
    /// Roughness keys (`gloss.rs`).
    pub gloss: GlossDto,
}

impl MaterialDto {
    /// `base` with this material's own keys applied.
    pub fn apply(&self, base: Material) -> Material {
        let material = Material {
            color: self.color.clone().unwrap_or(base.color),
            ambient: self.ambient.unwrap_or(base.ambient),
            diffuse: self.diffuse.unwrap_or(base.diffuse),
            specular: self.specular.unwrap_or(base.specular),
            shininess: self.shininess.unwrap_or(base.shininess),
            specular_model: self.specular_model.unwrap_or(base.specular_model),
            emissive: self.emissive.unwrap_or(base.emissive),
            reflective: self.reflective.unwrap_or(base.reflective),
            transparency: self.transparency.unwrap_or(base.transparency),
            ior: self.ior.unwrap_or(base.ior),
            priority: self.priority.unwrap_or(base.priority),
            ..base
        };
        let material = self.optics.apply(material, self.reflective.is_some(), self.transparency.is_some());
        self.gloss.apply(material)
    }
}

const SPECULAR_MODELS: [(&str, SpecularModel); 2] =
    [("phong", SpecularModel::Phong), ("blinn", SpecularModel::BlinnPhong)];

pub fn decode(node: &Node, context: &str, diagnostics: &mut Diagnostics) -> Option<MaterialDto> {
    let mut fields = Fields::of(node, context.to_string(), diagnostics)?;
    let preset = fields.optional("preset");
    let extends = fields.optional("extends");
    let base = match (preset, extends) {
        (Some(_), Some(extends)) => {
            diagnostics
                .error(extends.span.clone(), "a material has either `preset` or `extends`, not both")
                .set_help("`preset` starts from a ready material, `extends` from one of this file's; keep one");
            MaterialBase::Default
        }
        (Some(preset), None) => ready_material(preset, diagnostics).map_or(MaterialBase::Default, MaterialBase::Preset),
        (None, Some(extends)) => match string(extends, diagnostics) {
            Some(name) => MaterialBase::Extends { name: name.to_string(), span: extends.span.clone() },
            None => MaterialBase::Default,
        },
        (None, None) => MaterialBase::Default,
    };
    let non_negative = |fields: &mut Fields, key, diagnostics: &mut Diagnostics| {
        fields.optional(key).and_then(|n| number_in(n, Bound::Inclusive(0.0), Bound::None, diagnostics))
    };
    let dto = MaterialDto {
        base,
        color: fields.optional("color").and_then(|n| texture::decode(n, context, diagnostics)),
        ambient: fields.optional("ambient").and_then(|n| color(n, diagnostics)),
        diffuse: non_negative(&mut fields, "diffuse", diagnostics),
        specular: fields.optional("specular").and_then(|n| color(n, diagnostics)),
        shininess: fields
            .optional("shininess")
            .and_then(|n| number_in(n, Bound::Exclusive(0.0), Bound::Inclusive(100_000.0), diagnostics)),
        specular_model: fields.optional("specular_model").and_then(|n| choice(n, &SPECULAR_MODELS, diagnostics)),
        emissive: fields.optional("emissive").and_then(|n| color(n, diagnostics)),
        reflective: fields.optional("reflective").and_then(|n| color(n, diagnostics)),
        transparency: fields.optional("transparency").and_then(|n| color(n, diagnostics)),
        ior: fields.optional("ior").and_then(|n| ior(n, diagnostics)),
        priority: fields
            .optional("priority")
            .and_then(|n| integer_in(n, -1000, 1000, diagnostics))
            .map(|priority| priority as i32),
        optics: optics::decode(&mut fields, diagnostics),
        gloss: gloss::decode(&mut fields, diagnostics),
    };
    fields.finish(diagnostics);
    Some(dto)
}

/// A ready material's name, with "did you mean" for a misspelling.
pub fn ready_material(node: &Node, diagnostics: &mut Diagnostics) -> Option<ReadyMaterial> {
    let name = string(node, diagnostics)?;
    if let Some(ready) = ReadyMaterial::from_name(name) {
        return Some(ready);
    }
    let names: Vec<&str> = ReadyMaterial::ALL.iter().map(|ready| ready.name()).collect();
    diagnostics.error(node.span.clone(), format!("unknown preset `{name}`")).set_help(suggest::hint(name, &names));
    None
}
