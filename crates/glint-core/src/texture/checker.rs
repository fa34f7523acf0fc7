use super::{PatternFrame, PatternSpace, TextureContext, cell};
use crate::math::Color;

/// Alternating unit squares (surface) or unit cubes (solid) of two colours, the first colour
/// on the cell whose corner is the origin. A transform in the frame sizes and turns them.
#[derive(Clone, Debug, PartialEq)]
pub struct Checker {
    pub colors: [Color; 2],
    pub frame: PatternFrame,
}

impl Checker {
    #[inline]
    pub fn evaluate(&self, context: &TextureContext) -> Color {
        let p = self.frame.point(context);
        let parity = match self.frame.space {
            PatternSpace::Surface => cell(p.x) + cell(p.y),
            PatternSpace::Solid => cell(p.x) + cell(p.y) + cell(p.z),
        };
        self.colors[(parity & 1) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Transform, Vec2, Vec3A};

    fn checker(space: PatternSpace, pattern_from_object: Transform) -> Checker {
        Checker { colors: [Color::WHITE, Color::BLACK], frame: PatternFrame { space, pattern_from_object } }
    }

    fn at_uv(u: f32, v: f32) -> TextureContext {
        TextureContext { pattern_uv: Vec2::new(u, v), ..TextureContext::at_object_point(Vec3A::ZERO) }
    }

    #[test]
    fn surface_squares_alternate_in_u_and_v_across_the_origin() {
        let board = checker(PatternSpace::Surface, Transform::IDENTITY);
        assert_eq!(board.evaluate(&at_uv(0.5, 0.5)), Color::WHITE);
        assert_eq!(board.evaluate(&at_uv(1.5, 0.5)), Color::BLACK);
        assert_eq!(board.evaluate(&at_uv(0.5, 1.5)), Color::BLACK);
        assert_eq!(board.evaluate(&at_uv(-0.5, 0.5)), Color::BLACK);
        assert_eq!(board.evaluate(&at_uv(-0.5, -0.5)), Color::WHITE);
    }

    #[test]
    fn surface_squares_lie_on_the_pattern_coordinates_not_the_normalised_ones() {
        // A box face's context: uv normalised across the face, pattern_uv in object units.
        let board = checker(PatternSpace::Surface, Transform::IDENTITY);
        let context = TextureContext { uv: Vec2::new(0.25, 0.5), ..at_uv(1.5, 0.5) };
        assert_eq!(board.evaluate(&context), Color::BLACK);
        assert_eq!(board.evaluate(&TextureContext { pattern_uv: Vec2::new(2.5, 0.5), ..context }), Color::WHITE);
    }

    #[test]
    fn a_scaled_frame_makes_larger_squares() {
        let pattern_from_object = Transform::scale(Vec3A::splat(0.5)).unwrap();
        let board = checker(PatternSpace::Surface, pattern_from_object);
        assert_eq!(board.evaluate(&at_uv(1.5, 0.5)), Color::WHITE);
        assert_eq!(board.evaluate(&at_uv(2.5, 0.5)), Color::BLACK);
    }

    #[test]
    fn solid_cubes_alternate_along_every_axis() {
        let board = checker(PatternSpace::Solid, Transform::IDENTITY);
        let at = |x, y, z| TextureContext::at_object_point(Vec3A::new(x, y, z));
        assert_eq!(board.evaluate(&at(0.5, 0.5, 0.5)), Color::WHITE);
        assert_eq!(board.evaluate(&at(0.5, 1.5, 0.5)), Color::BLACK);
        assert_eq!(board.evaluate(&at(0.5, 1.5, 1.5)), Color::WHITE);
    }
}
