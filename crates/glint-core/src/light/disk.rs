use super::{AreaSampling, Falloff, LightSample, sample_from};
use crate::math::{Color, Vec3A};

/// A disk of light of `radius` about `position`, facing `normal`, emitting from both faces as
/// [`super::RectLight`] does (POV-Ray's `area_light ... circular`).
#[derive(Clone, Debug, PartialEq)]
pub struct DiskLight {
    pub position: Vec3A,
    /// Unit normal of the disk's plane.
    pub normal: Vec3A,
    pub radius: f32,
    pub color: Color,
    pub intensity: f32,
    pub falloff: Falloff,
    pub ambient: Color,
    pub sampling: AreaSampling,
}

impl DiskLight {
    /// [`super::Light::sample_incident`]: the point `sample` picks on the disk by Shirley and
    /// Chiu's concentric map (pbrt-v4 section A.5.1), which is uniform by area and keeps the
    /// strata of the square compact on the disk, so the density is 1 as a rectangle's is.
    #[inline(never)]
    pub fn sample_incident(&self, point: Vec3A, sample: [f32; 2]) -> Option<LightSample> {
        let [a, b] = concentric_disk(sample);
        let (tangent, bitangent) = self.normal.any_orthonormal_pair();
        let position = self.position + self.radius * (a * tangent + b * bitangent);
        sample_from(point, position, self.color, self.intensity, self.falloff)
    }
}

/// Shirley and Chiu's concentric map of `[0, 1]^2` onto the unit disk ("A Low Distortion Map
/// Between Disk and Square", 1997; pbrt-v4's `SampleUniformDiskConcentric`): each square about
/// the centre onto a ring, with area preserved.
#[inline]
pub(super) fn concentric_disk(sample: [f32; 2]) -> [f32; 2] {
    let (x, y) = (2.0 * sample[0] - 1.0, 2.0 * sample[1] - 1.0);
    if x == 0.0 && y == 0.0 {
        return [0.0, 0.0];
    }
    let (radius, angle) = if x.abs() > y.abs() {
        (x, std::f32::consts::FRAC_PI_4 * (y / x))
    } else {
        (y, std::f32::consts::FRAC_PI_2 - std::f32::consts::FRAC_PI_4 * (x / y))
    };
    [radius * angle.cos(), radius * angle.sin()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_concentric_map_keeps_area_and_the_rim() {
        assert_eq!(concentric_disk([0.5, 0.5]), [0.0, 0.0]);
        let [x, y] = concentric_disk([1.0, 0.5]);
        assert!((x - 1.0).abs() < 1e-6 && y.abs() < 1e-6);
        // The square's inner half (side 1/2 about the centre) maps onto radius 1/2: a quarter
        // of the area for a quarter of the square.
        for sample in [[0.75, 0.5], [0.5, 0.25], [0.75, 0.75], [0.25, 0.6]] {
            let [x, y] = concentric_disk(sample);
            assert!(((x * x + y * y).sqrt() - 0.5).abs() < 1e-6, "{sample:?}");
        }
    }
}
