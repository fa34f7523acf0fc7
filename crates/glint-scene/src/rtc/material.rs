//! Materials: `color`, `pattern`, and the coefficients of the book's Phong model (chapter 6,
//! "Light and Shading"), with the book's defaults for keys a material does not give.

use super::defines::Defines;
use super::transform;
use crate::decode::Fields;
use crate::decode::values::{Bound, choice, color, number_in, two_colors};
use crate::diagnostic::Diagnostics;
use crate::document::Node;
use glint_core::material::Material;
use glint_core::math::{Color, Transform};
use glint_core::texture::{Checker, Gradient, PatternFrame, PatternSpace, Rings, Stripes, Texture};

/// The keys a material gives; those it does not give come from what it extends, else from
/// the book's `material()` (chapter 6).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MaterialKeys {
    pub color: Option<Color>,
    pub pattern: Option<Texture>,
    pub ambient: Option<f32>,
    pub diffuse: Option<f32>,
    pub specular: Option<f32>,
    pub shininess: Option<f32>,
    pub reflective: Option<f32>,
    pub transparency: Option<f32>,
    pub refractive_index: Option<f32>,
}

/// The book's default material: white, ambient 0.1, diffuse 0.9, specular 0.9, shininess
/// 200 (chapter 6), reflective 0 (chapter 11), transparency 0 and refractive index 1
/// (chapter 11, "Transparency and Refraction").
const BOOK_AMBIENT: f32 = 0.1;
const BOOK_DIFFUSE: f32 = 0.9;
const BOOK_SPECULAR: f32 = 0.9;
const BOOK_SHININESS: f32 = 200.0;

impl MaterialKeys {
    /// These keys over `base`: a key given here wins.
    pub fn over(self, base: &MaterialKeys) -> MaterialKeys {
        MaterialKeys {
            color: self.color.or(base.color),
            pattern: self.pattern.or_else(|| base.pattern.clone()),
            ambient: self.ambient.or(base.ambient),
            diffuse: self.diffuse.or(base.diffuse),
            specular: self.specular.or(base.specular),
            shininess: self.shininess.or(base.shininess),
            reflective: self.reflective.or(base.reflective),
            transparency: self.transparency.or(base.transparency),
            refractive_index: self.refractive_index.or(base.refractive_index),
        }
    }

    /// glint's material. A pattern, where there is one, takes the place of the colour, as
    /// the book's `lighting` uses `pattern_at_shape` instead of `material.color` (chapter 10).
    pub fn material(&self) -> Material {
        let color = match &self.pattern {
            Some(pattern) => pattern.clone(),
            None => Texture::Solid(self.color.unwrap_or(Color::WHITE)),
        };
        Material {
            color,
            ambient: Color::gray(self.ambient.unwrap_or(BOOK_AMBIENT)),
            diffuse: self.diffuse.unwrap_or(BOOK_DIFFUSE),
            specular: Color::gray(self.specular.unwrap_or(BOOK_SPECULAR)),
            shininess: self.shininess.unwrap_or(BOOK_SHININESS),
            emissive: Color::BLACK,
            reflective: Color::gray(self.reflective.unwrap_or(0.0)),
            transparency: Color::gray(self.transparency.unwrap_or(0.0)),
            ior: self.refractive_index.unwrap_or(1.0),
            priority: 0,
            ..Material::default()
        }
    }
}

/// A material mapping's keys; `context` names it in messages ("define `glass`").
pub fn decode_keys(
    node: &Node,
    context: &str,
    defines: &mut Defines,
    diagnostics: &mut Diagnostics,
) -> Option<MaterialKeys> {
    let mut fields = Fields::of(node, context.to_string(), diagnostics)?;
    let non_negative = |fields: &mut Fields, key, diagnostics: &mut Diagnostics| {
        fields.optional(key).and_then(|n| number_in(n, Bound::Inclusive(0.0), Bound::None, diagnostics))
    };
    let keys = MaterialKeys {
        color: fields.optional("color").and_then(|n| color(n, diagnostics)),
        pattern: fields.optional("pattern").and_then(|n| pattern(n, context, defines, diagnostics)),
        ambient: non_negative(&mut fields, "ambient", diagnostics),
        diffuse: non_negative(&mut fields, "diffuse", diagnostics),
        specular: non_negative(&mut fields, "specular", diagnostics),
        shininess: fields
            .optional("shininess")
            .and_then(|n| number_in(n, Bound::Inclusive(0.0), Bound::Inclusive(100_000.0), diagnostics)),
        reflective: non_negative(&mut fields, "reflective", diagnostics),
        transparency: non_negative(&mut fields, "transparency", diagnostics),
        refractive_index: fields
            .optional("refractive-index")
            .and_then(|n| number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics)),
    };
    fields.finish(diagnostics);
    Some(keys)
}

#[derive(Clone, Copy, Debug)]
enum PatternKind {
    Stripes,
    Gradient,
    Rings,
    Checkers,
}

const PATTERNS: [(&str, PatternKind); 4] = [
    ("stripes", PatternKind::Stripes),
    ("gradient", PatternKind::Gradient),
    ("rings", PatternKind::Rings),
    ("checkers", PatternKind::Checkers),
];

/// `pattern: { type: stripes, colors: [[1, 1, 1], [0, 0, 0]], transform: [...] }` (chapter
/// 10). Every pattern is solid, evaluated at the object-space point: the book's patterns are
/// functions of a point, and its checkers are cubes (`floor(x) + floor(y) + floor(z)`).
fn pattern(node: &Node, context: &str, defines: &mut Defines, diagnostics: &mut Diagnostics) -> Option<Texture> {
    let mut fields = Fields::of(node, format!("the pattern of {context}"), diagnostics)?;
    let kind = fields.required("type", diagnostics).and_then(|n| choice(n, &PATTERNS, diagnostics));
    let colors = fields
        .required("colors", diagnostics)
        .and_then(|n| two_colors(n, "expected [[r, g, b], [r, g, b]]", diagnostics));
    let object_from_pattern =
        fields.optional("transform").map_or(Some(Transform::IDENTITY), |n| transform::decode(n, defines, diagnostics));
    fields.finish(diagnostics);
    let frame = PatternFrame { space: PatternSpace::Solid, pattern_from_object: object_from_pattern?.inverse() };
    let colors = colors?;
    Some(match kind? {
        PatternKind::Stripes => Texture::Stripes(Stripes { colors, frame }),
        PatternKind::Gradient => Texture::Gradient(Gradient { colors, frame }),
        PatternKind::Rings => Texture::Rings(Rings { colors, frame }),
        PatternKind::Checkers => Texture::Checker(Checker { colors, frame }),
    })
}
