use super::{PatternFrame, TextureContext, cell};
use crate::math::Color;

/// Unit-wide stripes of two colours across the pattern-space x axis, the first colour on
/// `0 <= x < 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct Stripes {
    pub colors: [Color; 2],
    pub frame: PatternFrame,
}

impl Stripes {
    #[inline]
    pub fn evaluate(&self, context: &TextureContext) -> Color {
        let p = self.frame.point(context);
        self.colors[(cell(p.x) & 1) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Transform, Vec3A};
    use crate::texture::PatternSpace;

    #[test]
    fn stripes_alternate_along_x_only() {
        let stripes = Stripes {
            colors: [Color::WHITE, Color::BLACK],
            frame: PatternFrame { space: PatternSpace::Solid, pattern_from_object: Transform::IDENTITY },
        };
        let at = |x, y| TextureContext::at_object_point(Vec3A::new(x, y, 0.0));
        assert_eq!(stripes.evaluate(&at(0.2, 5.0)), Color::WHITE);
        assert_eq!(stripes.evaluate(&at(1.2, 0.0)), Color::BLACK);
        assert_eq!(stripes.evaluate(&at(-0.2, 0.0)), Color::BLACK);
    }
}
