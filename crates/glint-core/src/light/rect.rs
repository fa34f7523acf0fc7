use super::{AreaSampling, Falloff, LightSample, sample_from};
use crate::math::{Color, Vec3A};

/// A rectangle of light: the parallelogram `position + a u + b v` for `a, b` in
/// `[-1/2, 1/2]`, emitting from both faces like POV-Ray's `area_light` (no cosine at the
/// emitter: each sampled point is a point light of its share of the intensity).
#[derive(Clone, Debug, PartialEq)]
pub struct RectLight {
    /// The rectangle's centre.
    pub position: Vec3A,
    /// Its two edge vectors (full lengths, as POV-Ray's axis vectors).
    pub u: Vec3A,
    pub v: Vec3A,
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
    pub sampling: AreaSampling,
}

impl RectLight {
    /// [`super::Light::sample_incident`]: the point `sample` picks on the rectangle, drawn
    /// uniformly by area, so its density in the fraction of the light it stands for is 1.
    #[inline(never)]
    pub fn sample_incident(&self, point: Vec3A, sample: [f32; 2]) -> Option<LightSample> {
        let position = self.position + (sample[0] - 0.5) * self.u + (sample[1] - 0.5) * self.v;
        sample_from(point, position, self.color, self.intensity, self.falloff)
    }
}
