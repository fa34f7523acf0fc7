//! Light sources. Each answers one query, [`Light::sample_incident`]: for a point being
//! shaded and a sample in `[0, 1)^2`, a point of the light (the direction and distance to it,
//! and where its shadow feeler ends), how much light arrives from it before any shadowing,
//! and the probability density with which the sample picked it. This is pbrt-v4's
//! `Light::SampleLi` (section 12.1): an area light (a later issue) draws its point from the
//! sample, and a hit sends it [`Light::feelers`] feelers, each with its own sample
//! ([`crate::integrator::SamplePurpose::Light`]); the point, spot and directional lights are
//! its one-sample case, a delta distribution that ignores the sample, with density 1 and one
//! feeler. The rectangle, disk and sphere lights are sampled over their area in N x N strata
//! (`area.rs`), each sample a point light of `1 / N^2` of the intensity, POV-Ray's
//! `area_light` model.

mod area;
mod directional;
mod disk;
mod point;
mod rect;
mod sphere;
mod spot;

pub use area::{AreaSampling, MAX_AREA_SAMPLES_PER_AXIS};
pub use directional::DirectionalLight;
pub use disk::DiskLight;
pub use point::PointLight;
pub use rect::RectLight;
pub use sphere::SphereLight;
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

/// What one sample of a light gives one point: pbrt-v4's `LightLiSample`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// Unit vector from the point towards the light's sampled point (the seed's `L`).
    pub to_light: Vec3A,
    /// How far that point is: infinite for a light in a direction.
    pub distance: f32,
    /// Where the shadow feeler goes.
    pub target: LightTarget,
    /// Light arriving at the point if nothing is in the way.
    pub radiance: Color,
    /// The density with which the sample chose this point, with respect to the measure the
    /// light integrates over; 1 for a delta light, whose one point is certain. The estimate
    /// of the light's contribution is `radiance / pdf`, averaged over the feelers.
    pub pdf: f32,
}

/// The sample a delta light is given: it ignores it, so none is drawn from the stream.
pub const DELTA_SAMPLE: [f32; 2] = [0.5, 0.5];

/// Every light glint knows.
///
/// Its tag is one explicit byte (`repr(u8)`), as [`crate::geometry::Shape`]'s is: a match loads it and jumps.
#[derive(Clone, Debug, PartialEq)]
#[repr(u8)]
pub enum Light {
    Point(PointLight),
    Directional(DirectionalLight),
    Spot(SpotLight),
    Rect(RectLight),
    Disk(DiskLight),
    Sphere(SphereLight),
}

impl Light {
    /// The light at `point` from the light's point that `sample` picks (pbrt-v4's
    /// `SampleLi`), or `None` where it gives nothing at all (the point is the light's own
    /// position). A delta light ([`Light::is_delta`]) ignores `sample`; an area light maps
    /// it, a point of the unit square ([`AreaSampling::stratum`]), onto its area. Always
    /// inlined, so a delta light's sample is as cheap as before area lights came; an area
    /// light's own sampler is a call, small beside the feeler it aims.
    #[inline(always)]
    pub fn sample_incident(&self, point: Vec3A, sample: [f32; 2]) -> Option<LightSample> {
        match self {
            Light::Point(light) => light.sample_incident(point),
            Light::Directional(light) => Some(light.sample_incident()),
            Light::Spot(light) => light.sample_incident(point),
            Light::Rect(light) => light.sample_incident(point, sample),
            Light::Disk(light) => light.sample_incident(point, sample),
            Light::Sphere(light) => light.sample_incident(point, sample),
        }
    }

    /// How an area light is sampled; `None` for a delta light.
    #[inline]
    pub fn area_sampling(&self) -> Option<&AreaSampling> {
        match self {
            Light::Point(_) | Light::Directional(_) | Light::Spot(_) => None,
            Light::Rect(light) => Some(&light.sampling),
            Light::Disk(light) => Some(&light.sampling),
            Light::Sphere(light) => Some(&light.sampling),
        }
    }

    /// Whether the light is a single point or direction (a delta distribution): its one
    /// sample is certain, needs no numbers, and a shadow feeler to it is one fixed ray.
    #[inline]
    pub fn is_delta(&self) -> bool {
        match self {
            Light::Point(_) | Light::Directional(_) | Light::Spot(_) => true,
            Light::Rect(_) | Light::Disk(_) | Light::Sphere(_) => false,
        }
    }

    /// How many shadow feelers a hit sends to the light, each with its own sample: one for a
    /// delta light, `N^2` for an area light's soft shadow (an adaptive one sends at most
    /// that many, and always records that many samples).
    #[inline]
    pub fn feelers(&self) -> u32 {
        match self.area_sampling() {
            None => 1,
            Some(sampling) => sampling.feelers(),
        }
    }

    /// The seed's "ambient due to light source": added where the light is not shadowed.
    #[inline]
    pub fn ambient(&self) -> Color {
        match self {
            Light::Point(light) => light.ambient,
            Light::Directional(light) => light.ambient,
            Light::Spot(light) => light.ambient,
            Light::Rect(light) => light.ambient,
            Light::Disk(light) => light.ambient,
            Light::Sphere(light) => light.ambient,
        }
    }

    pub fn kind_name(&self) -> &'static str {
        match self {
            Light::Point(_) => "point",
            Light::Directional(_) => "directional",
            Light::Spot(_) => "spot",
            Light::Rect(_) => "rect",
            Light::Disk(_) => "disk",
            Light::Sphere(_) => "sphere",
        }
    }
}

/// What a light of `color` and `intensity` at `position` sends `point` before any shadowing
/// (its falloff by distance), as the one certain sample of a point light or one stratum's of
/// an area light; `None` where the two points coincide.
#[inline(always)]
fn sample_from(point: Vec3A, position: Vec3A, color: Color, intensity: f32, falloff: Falloff) -> Option<LightSample> {
    let (to_light, distance) = towards(point, position)?;
    Some(LightSample {
        to_light,
        distance,
        target: LightTarget::Point(position),
        radiance: color * (intensity * falloff.attenuation(distance)),
        pdf: 1.0,
    })
}

/// Direction and distance from `point` to `position`, or `None` when they coincide.
#[inline]
fn towards(point: Vec3A, position: Vec3A) -> Option<(Vec3A, f32)> {
    let offset = position - point;
    let distance = offset.length();
    (distance > 0.0).then(|| (offset / distance, distance))
}
