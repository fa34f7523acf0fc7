//! A material's `color`: a colour, or a pattern table
//! `{ pattern = "checker", colors = [a, b], scale = 1, transform = [...] }`.

use super::transform;
use crate::decode::Fields;
use crate::decode::values::{Bound, choice, color, number_in, two_colors, vec3};
use crate::diagnostic::Diagnostics;
use crate::document::{Node, Value};
use glint_core::math::{Transform, Vec3A};
use glint_core::texture::{Checker, Gradient, PatternFrame, PatternSpace, Rings, Stripes, Texture};

#[derive(Clone, Copy)]
enum PatternKind {
    Checker,
    Checker3d,
    Stripes,
    Gradient,
    Rings,
}

const PATTERNS: [(&str, PatternKind); 5] = [
    ("checker", PatternKind::Checker),
    ("checker3d", PatternKind::Checker3d),
    ("stripes", PatternKind::Stripes),
    ("gradient", PatternKind::Gradient),
    ("rings", PatternKind::Rings),
];

pub fn decode(node: &Node, context: &str, diagnostics: &mut Diagnostics) -> Option<Texture> {
    if !matches!(node.value, Value::Table(_)) {
        return color(node, diagnostics).map(Texture::Solid);
    }
    let mut fields = Fields::of(node, format!("the pattern of {context}"), diagnostics)?;
    let kind = fields.required("pattern", diagnostics).and_then(|n| choice(n, &PATTERNS, diagnostics));
    let colors =
        fields.required("colors", diagnostics).and_then(|n| two_colors(n, "expected [colour, colour]", diagnostics));
    let scale = match fields.optional("scale") {
        None => Some(Vec3A::ONE),
        Some(n) if matches!(n.value, Value::Array(_)) => positive_vec3(n, diagnostics),
        Some(n) => number_in(n, Bound::Exclusive(0.0), Bound::None, diagnostics).map(Vec3A::splat),
    };
    let placement =
        fields.optional("transform").map_or(Some(Transform::IDENTITY), |n| transform::decode(n, diagnostics));
    fields.finish(diagnostics);

    // The pattern's cells have size `scale` and are then placed by `transform`; a point is
    // looked up by undoing both.
    let object_from_pattern = Transform::scale(scale?).ok()?.then(&placement?);
    let kind = kind?;
    let space = match kind {
        PatternKind::Checker => PatternSpace::Surface,
        PatternKind::Checker3d | PatternKind::Stripes | PatternKind::Gradient | PatternKind::Rings => {
            PatternSpace::Solid
        }
    };
    let frame = PatternFrame { space, pattern_from_object: object_from_pattern.inverse() };
    let colors = colors?;
    Some(match kind {
        PatternKind::Checker | PatternKind::Checker3d => Texture::Checker(Checker { colors, frame }),
        PatternKind::Stripes => Texture::Stripes(Stripes { colors, frame }),
        PatternKind::Gradient => Texture::Gradient(Gradient { colors, frame }),
        PatternKind::Rings => Texture::Rings(Rings { colors, frame }),
    })
}

fn positive_vec3(node: &Node, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    let value = vec3(node, diagnostics)?;
    if value.cmpgt(Vec3A::ZERO).all() {
        Some(value)
    } else {
        diagnostics.error(node.span.clone(), "a pattern scale must be positive on every axis");
        None
    }
}
