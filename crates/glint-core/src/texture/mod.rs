//! Surface colour: a solid colour or a procedural pattern.
//!
//! Patterns are evaluated in pattern space, `pattern_from_object` applied to either the
//! surface coordinates `(u, v, 0)` of the hit ([`PatternSpace::Surface`]) or its
//! object-space point ([`PatternSpace::Solid`]).

mod checker;
mod gradient;
mod rings;
mod stripes;

pub use checker::Checker;
pub use gradient::Gradient;
pub use rings::Rings;
pub use stripes::Stripes;

use crate::math::{Color, Transform, Vec2, Vec3A};

/// What a texture is evaluated at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureContext {
    pub object_point: Vec3A,
    pub uv: Vec2,
}

/// Which coordinates a pattern reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PatternSpace {
    /// The hit's surface coordinates `(u, v)`: follows the surface, no acne on planes.
    Surface,
    /// The hit's object-space point: the pattern is carved through the solid.
    Solid,
}

/// Coordinates and placement shared by every pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternFrame {
    pub space: PatternSpace,
    pub pattern_from_object: Transform,
}

impl PatternFrame {
    #[inline]
    fn point(&self, context: &TextureContext) -> Vec3A {
        let source = match self.space {
            PatternSpace::Surface => Vec3A::new(context.uv.x, context.uv.y, 0.0),
            PatternSpace::Solid => context.object_point,
        };
        self.pattern_from_object.point(source)
    }
}

/// Every texture glint knows.
///
/// Its tag is one explicit byte (`repr(u8)`), as [`crate::geometry::Shape`]'s is: a match loads it and jumps.
#[derive(Clone, Debug, PartialEq)]
#[repr(u8)]
pub enum Texture {
    Solid(Color),
    Checker(Checker),
    Stripes(Stripes),
    Gradient(Gradient),
    Rings(Rings),
}

impl Texture {
    #[inline]
    pub fn evaluate(&self, context: &TextureContext) -> Color {
        match self {
            Texture::Solid(color) => *color,
            Texture::Checker(checker) => checker.evaluate(context),
            Texture::Stripes(stripes) => stripes.evaluate(context),
            Texture::Gradient(gradient) => gradient.evaluate(context),
            Texture::Rings(rings) => rings.evaluate(context),
        }
    }

    /// Whether the texture reads the hit's surface coordinates (`uv`), which not every
    /// surface record computes (see [`crate::geometry::Intersect::surface_without_uv`]).
    pub fn reads_uv(&self) -> bool {
        match self {
            Texture::Solid(_) => false,
            Texture::Checker(Checker { frame, .. })
            | Texture::Stripes(Stripes { frame, .. })
            | Texture::Gradient(Gradient { frame, .. })
            | Texture::Rings(Rings { frame, .. }) => frame.space == PatternSpace::Surface,
        }
    }

    /// Whether any evaluation can give a non-black colour.
    pub fn is_black(&self) -> bool {
        match self {
            Texture::Solid(color) => color.is_black(),
            Texture::Checker(Checker { colors, .. })
            | Texture::Stripes(Stripes { colors, .. })
            | Texture::Gradient(Gradient { colors, .. })
            | Texture::Rings(Rings { colors, .. }) => colors.iter().all(|color| color.is_black()),
        }
    }
}

/// `floor` as an integer, saturating far from the origin instead of overflowing (and 0 for
/// NaN): `coordinate.floor() as i64` for every input. Written with the truncating
/// conversion, since on the baseline x86-64 target (SSE2, no `roundss`) `f32::floor` is a
/// call into the runtime library, which a checkerboard would make for every point it
/// shades (docs/performance.md).
#[inline]
fn cell(coordinate: f32) -> i64 {
    let truncated = coordinate as i64;
    // Truncation rounds a negative fraction up; a saturated or integral value is exact.
    if (truncated as f32) > coordinate { truncated.saturating_sub(1) } else { truncated }
}

#[cfg(test)]
mod tests {
    use super::cell;

    /// `cell` against `floor` on a stride through every `f32` bit pattern (both signs, the
    /// subnormals, the infinities and NaNs), and on the values either side of each integer
    /// near the origin, where truncation and flooring part.
    #[test]
    fn a_cell_is_the_floor_for_every_kind_of_float() {
        let stride = 65_537;
        let patterns = (0..=u32::MAX / stride).map(|step| step * stride);
        let near_integers = (-300..=300).flat_map(|whole| {
            let whole = whole as f32;
            [whole, whole.next_down(), whole.next_up(), whole - 0.5, whole + 0.5].map(f32::to_bits)
        });
        let specials = [0.0f32, -0.0, f32::MAX, f32::MIN, 9.3e18, -9.3e18, 8_388_607.5, -8_388_607.5].map(f32::to_bits);
        for bits in patterns.chain(near_integers).chain(specials) {
            let coordinate = f32::from_bits(bits);
            assert_eq!(cell(coordinate), coordinate.floor() as i64, "{coordinate:e} ({bits:#010x})");
        }
    }
}
