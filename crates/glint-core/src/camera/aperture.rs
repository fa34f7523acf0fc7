//! The shape of a thin lens's aperture, and where on it a lens sample falls: a point of the
//! unit disk or of a regular polygon inscribed in it, each uniform by area, from two numbers
//! in `[0, 1)`.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

/// The fewest and most blades a polygonal aperture may have: a polygon has at least three
/// sides, and beyond 32 it is a disk to within a fraction of a per cent of its radius.
pub const MIN_APERTURE_BLADES: u32 = 3;
pub const MAX_APERTURE_BLADES: u32 = 32;

/// The aperture's shape, at unit radius (the lens scales it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Aperture {
    /// A round aperture: out-of-focus points blur to disks.
    Disk,
    /// A regular polygon of `blades` sides inscribed in the unit circle (its vertices on
    /// it), one vertex `rotation_radians` from the image's right towards its top: the
    /// polygonal bokeh of a diaphragm of straight blades.
    Polygon { blades: u32, rotation_radians: f32 },
}

impl Aperture {
    /// The point of the aperture (at unit radius) for the lens sample `sample`, uniform by
    /// area over the aperture when `sample` is uniform over `[0, 1)^2`.
    #[inline]
    pub fn point(self, sample: [f32; 2]) -> [f32; 2] {
        match self {
            Aperture::Disk => concentric_disk(sample),
            Aperture::Polygon { blades, rotation_radians } => polygon_point(sample, blades, rotation_radians),
        }
    }

    /// The aperture's area at unit radius: `pi` for the disk, `(n / 2) sin(2 pi / n)` for a
    /// regular n-gon inscribed in the unit circle.
    pub fn area(self) -> f32 {
        match self {
            Aperture::Disk => std::f32::consts::PI,
            Aperture::Polygon { blades, .. } => 0.5 * blades as f32 * (TAU / blades as f32).sin(),
        }
    }
}

/// Shirley and Chiu's concentric map of the square onto the unit disk (P. Shirley and
/// K. Chiu, "A Low Distortion Map Between Disk and Square", Journal of Graphics Tools 2(3),
/// 1997; pbrt-v4, section A.5.1, `SampleUniformDiskConcentric`). The square `[-1, 1]^2` is
/// cut into four triangles by its diagonals, and each concentric square of half-side `r`
/// goes to the circle of radius `r`, its points spread evenly round it. Concentric squares
/// of area `4 r^2` go to disks of area `pi r^2`, a constant ratio, so the map preserves
/// area up to that constant: a uniform square is a uniform disk, and strata of the square
/// stay compact on the disk (which the polar map `r = sqrt(u)` does not keep).
#[inline]
pub fn concentric_disk(sample: [f32; 2]) -> [f32; 2] {
    let x = 2.0 * sample[0] - 1.0;
    let y = 2.0 * sample[1] - 1.0;
    if x == 0.0 && y == 0.0 {
        return [0.0, 0.0];
    }
    // In the triangles left and right of the diagonals the radius is |x| and the angle
    // sweeps pi / 2 as y/x goes from -1 to 1; above and below, the same with x and y swapped.
    let (radius, angle) =
        if x.abs() > y.abs() { (x, FRAC_PI_4 * (y / x)) } else { (y, FRAC_PI_2 - FRAC_PI_4 * (x / y)) };
    let (sin, cos) = angle.sin_cos();
    [radius * cos, radius * sin]
}

/// A point of the regular `blades`-gon inscribed in the unit circle with a vertex at angle
/// `rotation_radians`, uniform by area. The polygon is `blades` equal triangles from its
/// centre; the first number picks one (each has the same area, so each is equally likely)
/// and, scaled back to `[0, 1)`, is reused with the second to place the point in it: at
/// `sqrt(s)` of the way from the centre towards the outer edge, whose parallel segment
/// there is `sqrt(s)` as long (so the density along the way is `2 sqrt(s) d sqrt(s)`, flat
/// in area), and a fraction `t` along that segment (pbrt-v4, section A.5.4, samples a
/// triangle's barycentrics the same way).
#[inline]
pub fn polygon_point(sample: [f32; 2], blades: u32, rotation_radians: f32) -> [f32; 2] {
    let sides = blades.max(MIN_APERTURE_BLADES);
    let scaled = sample[0] * sides as f32;
    // `scaled` is below `sides` for a sample below 1, but its rounding may reach it.
    let wedge = (scaled as u32).min(sides - 1);
    let s = (scaled - wedge as f32).clamp(0.0, 1.0);
    let t = sample[1];
    let step = TAU / sides as f32;
    let (sin_a, cos_a) = (rotation_radians + wedge as f32 * step).sin_cos();
    let (sin_b, cos_b) = (rotation_radians + (wedge + 1) as f32 * step).sin_cos();
    let along = s.sqrt();
    let x = (1.0 - t) * cos_a + t * cos_b;
    let y = (1.0 - t) * sin_a + t * sin_b;
    [along * x, along * y]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_concentric_map_sends_the_square_s_centre_edges_and_corners_to_the_disk_s() {
        assert_eq!(concentric_disk([0.5, 0.5]), [0.0, 0.0]);
        // The middle of the right edge is the disk's rightmost point; of the top, its top.
        let right = concentric_disk([1.0, 0.5]);
        assert_relative_eq!(right[0], 1.0);
        assert_relative_eq!(right[1], 0.0);
        let top = concentric_disk([0.5, 1.0]);
        assert_relative_eq!(top[0], 0.0, epsilon = 1e-7);
        assert_relative_eq!(top[1], 1.0);
        // A corner lands on the circle at 45 degrees.
        let corner = concentric_disk([1.0, 1.0]);
        assert_relative_eq!(corner[0], std::f32::consts::FRAC_1_SQRT_2, epsilon = 1e-6);
        assert_relative_eq!(corner[1], std::f32::consts::FRAC_1_SQRT_2, epsilon = 1e-6);
        // Half-way out along the diagonal is half-way out on the disk.
        let half = concentric_disk([0.75, 0.75]);
        assert_relative_eq!((half[0] * half[0] + half[1] * half[1]).sqrt(), 0.5, epsilon = 1e-6);
    }

    #[test]
    fn the_polygon_s_corners_are_its_vertices() {
        // Sample (0, 0) is the centre; s near 1 with t = 0 the first vertex, at the rotation.
        assert_eq!(polygon_point([0.0, 0.0], 6, 0.3), [0.0, 0.0]);
        let vertex = polygon_point([0.999_999 / 6.0, 0.0], 6, 0.3);
        assert_relative_eq!(vertex[0], 0.3f32.cos(), epsilon = 1e-3);
        assert_relative_eq!(vertex[1], 0.3f32.sin(), epsilon = 1e-3);
        // The middle of the last triangle's outer edge is at the apothem, cos(pi / n).
        let edge = polygon_point([(5.0 + 0.999_999) / 6.0, 0.5], 6, 0.0);
        let angle = edge[1].atan2(edge[0]);
        assert_relative_eq!(angle, -std::f32::consts::PI / 6.0, epsilon = 1e-3);
        assert_relative_eq!(
            (edge[0] * edge[0] + edge[1] * edge[1]).sqrt(),
            (std::f32::consts::PI / 6.0).cos(),
            epsilon = 1e-3
        );
    }

    #[test]
    fn areas_are_the_closed_forms() {
        assert_relative_eq!(Aperture::Disk.area(), std::f32::consts::PI);
        // A square inscribed in the unit circle has side sqrt 2, area 2; a hexagon 3 sqrt(3) / 2.
        assert_relative_eq!(Aperture::Polygon { blades: 4, rotation_radians: 0.0 }.area(), 2.0, epsilon = 1e-6);
        assert_relative_eq!(
            Aperture::Polygon { blades: 6, rotation_radians: 0.0 }.area(),
            1.5 * 3f32.sqrt(),
            epsilon = 1e-6
        );
    }
}
