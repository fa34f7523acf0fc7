//! The thin lens: depth of field. A camera with one starts each ray at a point of its
//! aperture and aims it at the point of the plane of focus that the pinhole ray through the
//! same film point reaches, so that plane is sharp and everything nearer or farther blurs
//! (pbrt-v4, section 5.2.3, "The Thin Lens Model and Depth of Field"; Cook, Porter and
//! Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984).

use super::CameraError;
use super::aperture::{Aperture, MAX_APERTURE_BLADES, MIN_APERTURE_BLADES};
use crate::math::{Ray, Vec3A};

/// A thin lens: the radius of its aperture in scene units, the distance along the view at
/// which it focuses, and the aperture's shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThinLens {
    /// The aperture's radius (for a polygon, its circumradius). 0 is a pinhole.
    pub radius: f32,
    /// The distance of the plane of focus from the lens, along the view direction.
    pub focus_distance: f32,
    pub aperture: Aperture,
}

impl ThinLens {
    /// The aperture radius of a lens of `focal_length` at f-number `f_number`: the f-number
    /// is the focal length over the aperture's diameter, so the radius is
    /// `focal_length / (2 f_number)` (both lengths in scene units).
    pub fn radius_from_f_number(focal_length: f32, f_number: f32) -> f32 {
        focal_length / (2.0 * f_number)
    }

    /// The diameter, in scene units on the plane of focus, of the disk a point at
    /// `depth` along the view blurs to: by similar triangles the cone from the aperture
    /// (diameter `2 r`) to the point, continued to the plane of focus at `f`, is
    /// `2 r |depth - f| / depth` across there (the circle of confusion, as pbrt-v4 section
    /// 5.2.3 derives it, measured on the plane of focus rather than the film).
    pub fn blur_diameter_at(&self, depth: f32) -> f32 {
        2.0 * self.radius * (depth - self.focus_distance).abs() / depth
    }

    pub(super) fn check(&self) -> Result<(), CameraError> {
        if !(self.radius.is_finite() && self.radius >= 0.0) {
            return Err(CameraError::ApertureRadius(self.radius));
        }
        if !(self.focus_distance.is_finite() && self.focus_distance > 0.0) {
            return Err(CameraError::FocusDistance(self.focus_distance));
        }
        if let Aperture::Polygon { blades, rotation_radians } = self.aperture {
            if !(MIN_APERTURE_BLADES..=MAX_APERTURE_BLADES).contains(&blades) {
                return Err(CameraError::ApertureBlades(blades));
            }
            if !rotation_radians.is_finite() {
                return Err(CameraError::ApertureRotation(rotation_radians));
            }
        }
        Ok(())
    }
}

/// A thin lens placed in the world, prepared for one film's rays.
#[derive(Clone, Copy, Debug)]
pub(super) struct LensRays {
    /// The camera's right and up, each scaled by the aperture's radius.
    right: Vec3A,
    up: Vec3A,
    focus_distance: f32,
    aperture: Aperture,
}

impl LensRays {
    pub(super) fn new(lens: &ThinLens, right: Vec3A, up: Vec3A) -> Self {
        Self {
            right: right * lens.radius,
            up: up * lens.radius,
            focus_distance: lens.focus_distance,
            aperture: lens.aperture,
        }
    }

    /// The ray from the lens point of `sample` through the plane of focus where the pinhole
    /// ray from `centre` along `through_film` meets it. `through_film` is the pinhole's
    /// unnormalised direction, whose component along the view is 1 (the film is at distance
    /// 1), so that ray meets the plane of focus at `centre + focus_distance * through_film`
    /// (pbrt-v4's `ft = focalDistance / d.z` with `d.z = 1`).
    #[inline]
    pub(super) fn ray(&self, centre: Vec3A, through_film: Vec3A, sample: [f32; 2]) -> Ray {
        let focus = centre + self.focus_distance * through_film;
        let [across, upwards] = self.aperture.point(sample);
        let origin = centre + across * self.right + upwards * self.up;
        Ray::new(origin, (focus - origin).normalize())
    }
}
