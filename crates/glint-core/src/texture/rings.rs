use super::{PatternFrame, TextureContext, cell};
use crate::math::Color;

/// Concentric unit-wide rings of two colours around the pattern-space y axis, the first
/// colour where `floor(sqrt(x^2 + z^2))` is even (The Ray Tracer Challenge, chapter 10,
/// "Rings").
#[derive(Clone, Debug, PartialEq)]
pub struct Rings {
    pub colors: [Color; 2],
    pub frame: PatternFrame,
}

impl Rings {
    #[inline]
    pub fn evaluate(&self, context: &TextureContext) -> Color {
        let p = self.frame.point(context);
        self.colors[(cell(p.x.hypot(p.z)) & 1) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Transform, Vec3A};
    use crate::texture::PatternSpace;

    #[test]
    fn a_ring_extends_in_both_x_and_z() {
        let rings = Rings {
            colors: [Color::WHITE, Color::BLACK],
            frame: PatternFrame { space: PatternSpace::Solid, pattern_from_object: Transform::IDENTITY },
        };
        let at = |x, z| TextureContext::at_object_point(Vec3A::new(x, 0.0, z));
        assert_eq!(rings.evaluate(&at(0.0, 0.0)), Color::WHITE);
        assert_eq!(rings.evaluate(&at(1.0, 0.0)), Color::BLACK);
        assert_eq!(rings.evaluate(&at(0.0, 1.0)), Color::BLACK);
        // 0.708 = just slightly more than sqrt(2)/2
        assert_eq!(rings.evaluate(&at(0.708, 0.708)), Color::BLACK);
    }
}
