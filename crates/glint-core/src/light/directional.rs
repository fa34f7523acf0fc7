use super::{LightSample, LightTarget};
use crate::math::{Color, Vec3A};

/// A light infinitely far away, like the sun: parallel rays travelling along `direction`.
#[derive(Clone, Debug, PartialEq)]
pub struct DirectionalLight {
    /// Unit direction the light travels in (from the light into the scene).
    pub direction: Vec3A,
    pub color: Color,
    pub intensity: f32,
    pub ambient: Color,
}

impl DirectionalLight {
    #[inline]
    pub fn illuminate(&self) -> LightSample {
        LightSample {
            to_light: -self.direction,
            target: LightTarget::Direction(-self.direction),
            radiance: self.color * self.intensity,
        }
    }
}
