use super::{Falloff, LightSample, sample_from};
use crate::math::{Color, Vec3A};

/// A light at a point, shining equally in every direction.
#[derive(Clone, Debug, PartialEq)]
pub struct PointLight {
    pub position: Vec3A,
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
}

impl PointLight {
    /// The one sample of [`super::Light::sample_incident`]: the light's position, certainly.
    #[inline]
    pub fn sample_incident(&self, point: Vec3A) -> Option<LightSample> {
        sample_from(point, self.position, self.color, self.intensity, self.falloff)
    }
}
