//! Surface colour: a solid colour or a procedural pattern.
//!
//! A texture is evaluated at a [`TextureContext`]: what is known of the surface at a hit.
//! Patterns are evaluated in pattern space, `pattern_from_object` applied to either the
//! hit's pattern coordinates `(u, v, 0)` ([`PatternSpace::Surface`]) or its object-space
//! point ([`PatternSpace::Solid`]).

mod checker;
mod gradient;
mod rings;
mod stripes;

pub use checker::Checker;
pub use gradient::Gradient;
pub use rings::Rings;
pub use stripes::Stripes;

use crate::geometry::SurfaceHit;
use crate::math::{Color, Transform, Vec2, Vec3A};

/// What a texture is evaluated at: the surface at one hit, as the shape and the tracer know
/// it (in the spirit of pbrt-v4's `TextureEvalContext`, chapter 10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureContext {
    /// The point in the object's own space, where solid patterns are evaluated (for the
    /// book's model, its over point: see `integrator/book.rs`).
    pub object_point: Vec3A,
    /// The unit shading normal in world space, as the hit gives it (not yet turned towards
    /// the ray).
    pub normal: Vec3A,
    /// The surface coordinates, in the one convention of [`crate::geometry::LocalHit::uv`]:
    /// what an image map reads.
    pub uv: Vec2,
    /// Where surface patterns lay their cells ([`crate::geometry::LocalHit::pattern_uv`]).
    pub pattern_uv: Vec2,
    /// How the surface and its coordinates change across the pixel: what a texture needs to
    /// filter rather than point sample.
    pub differentials: TextureDifferentials,
}

/// The derivatives a texture filter reads. Empty for now: every field is zero, which is a
/// point sample, and no texture reads them yet. Ray differentials will fill them (pbrt-v4,
/// section 10.1): the camera gives each ray the offsets of its neighbours one pixel over
/// in x and in y, reflection and refraction carry them on (10.1.3), and at a hit they meet
/// the tangent plane, which gives how far `(u, v)` moves a pixel (10.1.1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TextureDifferentials {
    /// The surface's partial derivatives `dp/du` and `dp/dv` at the hit, in world space:
    /// the tangents along which `(u, v)` grow, from the shape.
    pub dpdu: Vec3A,
    pub dpdv: Vec3A,
    /// The footprint of the pixel in surface coordinates: how `(u, v)` change for one
    /// pixel's step in image x (`(du/dx, dv/dx)`) and in image y (`(du/dy, dv/dy)`).
    pub footprint: UvFootprint,
}

/// A pixel's footprint in `(u, v)`: the change of the surface coordinates for a step of one
/// pixel along each image axis (pbrt-v4, section 10.1.1, `dudx` .. `dvdy`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UvFootprint {
    pub along_x: Vec2,
    pub along_y: Vec2,
}

impl TextureContext {
    /// The context of a hit, as the tracer's local colour looks it up: its object-space
    /// point, shading normal and coordinates, with no differentials yet.
    #[inline]
    pub fn at(hit: &SurfaceHit) -> Self {
        Self {
            object_point: hit.object_point,
            normal: hit.shading_normal,
            uv: hit.uv,
            pattern_uv: hit.pattern_uv,
            differentials: TextureDifferentials::default(),
        }
    }

    /// A context that knows only an object-space point, for solid patterns evaluated away
    /// from any hit (tests, and looking a colour up at a point): the rest is zero.
    pub fn at_object_point(object_point: Vec3A) -> Self {
        Self {
            object_point,
            normal: Vec3A::ZERO,
            uv: Vec2::ZERO,
            pattern_uv: Vec2::ZERO,
            differentials: TextureDifferentials::default(),
        }
    }
}

/// Which coordinates a pattern reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PatternSpace {
    /// The hit's pattern coordinates ([`TextureContext::pattern_uv`]): follows the surface,
    /// no acne on planes. These are the coordinates patterns have always read, kept so that
    /// no pixel moves: on a box's faces, disks and caps the point's coordinates across the
    /// face in object units, not the normalised `uv` (a normalised coordinate scaled back
    /// by the face's extent would differ from them in the last bits, and move cells'
    /// edges); on a sphere its own turn around y, not `uv`'s.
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
            PatternSpace::Surface => Vec3A::new(context.pattern_uv.x, context.pattern_uv.y, 0.0),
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

    /// Whether the texture reads the hit's surface coordinates (`uv` or `pattern_uv`), which
    /// not every surface record computes (see [`crate::geometry::Intersect::surface_without_uv`]).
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
