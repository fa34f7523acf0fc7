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
    /// The one sample of [`super::Light::sample_incident`]: the light's direction, certainly.
    #[inline]
    pub fn sample_incident(&self) -> LightSample {
        LightSample {
            to_light: -self.direction,
            distance: f32::INFINITY,
            target: LightTarget::Direction(-self.direction),
            radiance: self.color * self.intensity,
            pdf: 1.0,
        }
    }
}
