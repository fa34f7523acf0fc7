//! Light sources. Each tells, for a point being shaded, where the light is and how much of
//! it arrives there before any shadowing.

mod directional;
mod point;
mod spot;

pub use directional::DirectionalLight;
pub use point::PointLight;
pub use spot::SpotLight;

use crate::math::{Color, Vec3A};

/// How a positioned light dims with distance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Falloff {
    /// Constant with distance: the classic Whitted and POV-Ray light.
    #[default]
    None,
    /// `1 / d^2`, as physical point sources do.
    InverseSquare,
}

impl Falloff {
    #[inline]
    fn attenuation(self, distance: f32) -> f32 {
        match self {
            Falloff::None => 1.0,
            Falloff::InverseSquare => 1.0 / (distance * distance),
        }
    }
}

/// Where a shadow feeler goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightTarget {
    /// A light at a point: the feeler ends there.
    Point(Vec3A),
    /// A light infinitely far away in a direction: the feeler never ends.
    Direction(Vec3A),
}

/// What one light gives one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// Unit vector from the point towards the light (the seed's `L`).
    pub to_light: Vec3A,
    pub target: LightTarget,
    /// Light arriving at the point if nothing is in the way.
    pub radiance: Color,
}

/// Every light glint knows.
///
/// Its tag is one explicit byte (`repr(u8)`), as [`crate::geometry::Shape`]'s is: a match loads it and jumps.
#[derive(Clone, Debug, PartialEq)]
#[repr(u8)]
pub enum Light {
    Point(PointLight),
    Directional(DirectionalLight),
    Spot(SpotLight),
}

impl Light {
    /// The light at `point`, or `None` where it gives nothing at all (the point is the
    /// light's own position).
    #[inline]
    pub fn illuminate(&self, point: Vec3A) -> Option<LightSample> {
        match self {
            Light::Point(light) => light.illuminate(point),
            Light::Directional(light) => Some(light.illuminate()),
            Light::Spot(light) => light.illuminate(point),
        }
    }

    /// The seed's "ambient due to light source": added where the light is not shadowed.
    #[inline]
    pub fn ambient(&self) -> Color {
        match self {
            Light::Point(light) => light.ambient,
            Light::Directional(light) => light.ambient,
            Light::Spot(light) => light.ambient,
        }
    }

    pub fn kind_name(&self) -> &'static str {
        match self {
            Light::Point(_) => "point",
            Light::Directional(_) => "directional",
            Light::Spot(_) => "spot",
        }
    }
}

/// Direction and distance from `point` to `position`, or `None` when they coincide.
#[inline]
fn towards(point: Vec3A, position: Vec3A) -> Option<(Vec3A, f32)> {
    let offset = position - point;
    let distance = offset.length();
    (distance > 0.0).then(|| (offset / distance, distance))
}
