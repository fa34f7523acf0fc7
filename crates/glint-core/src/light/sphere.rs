use super::{AreaSampling, Falloff, LightSample, sample_from, towards};
use crate::math::{Color, Vec3A};

/// A ball of light of `radius` about `position`. A point outside it sees a disc: the cone of
/// directions the sphere subtends, which the light samples uniformly by solid angle, each
/// direction ending on the near surface (pbrt-v4 section 6.2.4, `Sphere::Sample` with a
/// reference point), so a sample's share is the fraction of the sphere's visible disc it
/// stands for, as a disk light facing the point would give. Inside the sphere the whole
/// sphere is seen and sampled uniformly.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereLight {
    pub position: Vec3A,
    pub radius: f32,
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
    pub sampling: AreaSampling,
}

impl SphereLight {
    /// [`super::Light::sample_incident`]: the point of the sphere that `sample` picks as seen
    /// from `point`, with density 1 in the fraction of the visible sphere it stands for.
    #[inline(never)]
    pub fn sample_incident(&self, point: Vec3A, sample: [f32; 2]) -> Option<LightSample> {
        let (axis, centre_distance) = towards(point, self.position)?;
        let sin2_max = (self.radius * self.radius) / (centre_distance * centre_distance);
        let (tangent, bitangent) = axis.any_orthonormal_pair();
        let phi = std::f32::consts::TAU * sample[1];
        let position = if sin2_max >= 1.0 {
            // Inside: a uniform point of the whole sphere (cos theta uniform in [-1, 1]).
            let cos_theta = 1.0 - 2.0 * sample[0];
            let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
            self.position + self.radius * (sin_theta * (phi.cos() * tangent + phi.sin() * bitangent) + cos_theta * axis)
        } else {
            // cos theta uniform in [cos theta_max, 1]; `1 - cos theta_max` written as
            // `sin^2 / (1 + cos)` so a small, far sphere loses no precision.
            let cos_max = (1.0 - sin2_max).sqrt();
            let one_minus_cos = sample[0] * (sin2_max / (1.0 + cos_max));
            let cos_theta = 1.0 - one_minus_cos;
            let sin_theta = (one_minus_cos * (2.0 - one_minus_cos)).max(0.0).sqrt();
            let direction = sin_theta * (phi.cos() * tangent + phi.sin() * bitangent) + cos_theta * axis;
            // The near crossing of the ray `point + t direction` with the sphere.
            let along = centre_distance * cos_theta;
            let across2 = (centre_distance * sin_theta).powi(2);
            let t = along - (self.radius * self.radius - across2).max(0.0).sqrt();
            point + t.max(0.0) * direction
        };
        sample_from(point, position, self.color, self.intensity, self.falloff)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::LightTarget;

    fn ball() -> SphereLight {
        SphereLight {
            position: Vec3A::new(0.0, 10.0, 0.0),
            radius: 2.0,
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::None,
            ambient: Color::BLACK,
            sampling: AreaSampling { samples_per_axis: 4, jitter: true, adaptive: None },
        }
    }

    #[test]
    fn samples_lie_on_the_near_side_within_the_subtended_cone() {
        let light = ball();
        let cos_max = (1.0f32 - 0.04).sqrt();
        for index in 0..64 {
            let sample = [(index % 8) as f32 / 8.0 + 0.03, (index / 8) as f32 / 8.0 + 0.05];
            let drawn = light.sample_incident(Vec3A::ZERO, sample).unwrap();
            let LightTarget::Point(position) = drawn.target else { panic!() };
            assert!(((position - light.position).length() - 2.0).abs() < 1e-4, "{position}");
            assert!(position.y <= 10.0 + 1e-4, "far side: {position}");
            assert!(drawn.to_light.y >= cos_max - 1e-5);
        }
        // The sample [0, *] is the axis: the sphere's nearest point.
        let nearest = light.sample_incident(Vec3A::ZERO, [0.0, 0.3]).unwrap();
        assert!((nearest.distance - 8.0).abs() < 1e-5);
    }
}
