use super::{Falloff, LightSample, LightTarget, towards};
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
    #[inline]
    pub fn illuminate(&self, point: Vec3A) -> Option<LightSample> {
        let (to_light, distance) = towards(point, self.position)?;
        Some(LightSample {
            to_light,
            target: LightTarget::Point(self.position),
            radiance: self.color * (self.intensity * self.falloff.attenuation(distance)),
        })
    }
}
