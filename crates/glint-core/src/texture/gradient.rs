use super::{PatternFrame, TextureContext};
use crate::math::Color;

/// A linear blend from the first colour to the second across each unit of pattern-space x,
/// starting again at every integer: `a + (b - a) * (x - floor(x))` (The Ray Tracer
/// Challenge, chapter 10, "Gradient").
#[derive(Clone, Debug, PartialEq)]
pub struct Gradient {
    pub colors: [Color; 2],
    pub frame: PatternFrame,
}

impl Gradient {
    #[inline]
    pub fn evaluate(&self, context: &TextureContext) -> Color {
        let p = self.frame.point(context);
        let fraction = p.x - p.x.floor();
        let (a, b) = (self.colors[0].to_array(), self.colors[1].to_array());
        Color::from_array([0, 1, 2].map(|channel| a[channel] + (b[channel] - a[channel]) * fraction))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Transform, Vec3A};
    use crate::texture::PatternSpace;

    #[test]
    fn the_book_s_gradient_values() {
        let gradient = Gradient {
            colors: [Color::WHITE, Color::BLACK],
            frame: PatternFrame { space: PatternSpace::Solid, pattern_from_object: Transform::IDENTITY },
        };
        let at = |x| TextureContext::at_object_point(Vec3A::new(x, 0.0, 0.0));
        assert_eq!(gradient.evaluate(&at(0.0)), Color::WHITE);
        assert_eq!(gradient.evaluate(&at(0.25)), Color::gray(0.75));
        assert_eq!(gradient.evaluate(&at(0.5)), Color::gray(0.5));
        assert_eq!(gradient.evaluate(&at(0.75)), Color::gray(0.25));
    }
}
