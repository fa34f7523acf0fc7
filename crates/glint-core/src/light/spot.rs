use super::{Falloff, LightSample, LightTarget, towards};
use crate::math::{Color, Vec3A};

/// A point light limited to a cone: full strength inside the inner cone, fading smoothly to
/// nothing at the outer cone.
#[derive(Clone, Debug, PartialEq)]
pub struct SpotLight {
    pub position: Vec3A,
    /// Unit axis of the cone, pointing from the light into the scene.
    pub direction: Vec3A,
    /// Cosines of the inner and outer half-angles (`cos_inner >= cos_outer`).
    pub cos_inner: f32,
    pub cos_outer: f32,
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
}

impl SpotLight {
    /// The one sample of [`super::Light::sample_incident`]: the light's position, certainly.
    #[inline]
    pub fn sample_incident(&self, point: Vec3A) -> Option<LightSample> {
        let (to_light, distance) = towards(point, self.position)?;
        let cos_angle = (-to_light).dot(self.direction);
        let strength = self.cone(cos_angle) * self.falloff.attenuation(distance);
        Some(LightSample {
            to_light,
            distance,
            target: LightTarget::Point(self.position),
            radiance: self.color * (self.intensity * strength),
            pdf: 1.0,
        })
    }

    /// Smoothstep from the outer to the inner cone (the falloff of Direct3D and glTF spots,
    /// eased so the edge has no visible ring).
    #[inline]
    fn cone(&self, cos_angle: f32) -> f32 {
        if cos_angle >= self.cos_inner {
            return 1.0;
        }
        if cos_angle <= self.cos_outer {
            return 0.0;
        }
        let x = (cos_angle - self.cos_outer) / (self.cos_inner - self.cos_outer);
        x * x * (3.0 - 2.0 * x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spot() -> SpotLight {
        SpotLight {
            position: Vec3A::new(0.0, 10.0, 0.0),
            direction: -Vec3A::Y,
            cos_inner: 20f32.to_radians().cos(),
            cos_outer: 30f32.to_radians().cos(),
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::None,
            ambient: Color::BLACK,
        }
    }

    #[test]
    fn full_inside_the_inner_cone_and_dark_outside_the_outer() {
        let light = spot();
        assert_eq!(light.sample_incident(Vec3A::ZERO).unwrap().radiance, Color::WHITE);
        let far_out = Vec3A::new(10.0, 0.0, 0.0); // 45 degrees off the axis
        assert_eq!(light.sample_incident(far_out).unwrap().radiance, Color::BLACK);
        let between = Vec3A::new(10.0 * 25f32.to_radians().tan(), 0.0, 0.0);
        let strength = light.sample_incident(between).unwrap().radiance.red();
        assert!(strength > 0.3 && strength < 0.7, "{strength}");
    }
}
