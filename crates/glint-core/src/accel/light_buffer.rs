//! The light buffer (Haines and Greenberg 1986, "The Light Buffer: A Shadow-Testing
//! Accelerator", IEEE CG&A 6(9)): a cube around a light at a point, each face divided into
//! square cells, each cell listing the objects whose bounds the light sees through it.
//!
//! A shadow feeler to a point light ends at the light, so every point of it is seen from the
//! light in one direction, the feeler's own reversed: only the objects of that direction's
//! cell can be in its way, and of those only the ones nearer the light than the feeler's
//! origin. One cell lookup replaces the walk down the hierarchy that a feeler would make
//! otherwise. POV-Ray has the same device under the same name.
//!
//! The camera has one as well, POV-Ray's vista buffer: every camera ray starts at the eye, so
//! the cell of its direction lists the objects it can hit, nearest the eye first, and the
//! search stops at the first object farther than the nearest hit found.

use super::cell_lists::{CellLists, CellOccluders, MAX_ENTRIES, Occluder, WIDE_SHARE};
use crate::math::{Bounds3, Ray, Vec3A};

/// How far past a cell's edge an object's projection is stretched, in face coordinates
/// (which run from -1 to 1): well above the rounding of the lookup's two products and of
/// the build's quotients, so an object seen through a cell's edge lands in both cells.
const EDGE_MARGIN: f32 = 1e-4;

/// The cells around one point: a point light's, read by its feelers, or the camera's, read
/// by camera rays. Built once with the scene.
#[derive(Clone, Debug, Default)]
pub struct LightBuffer {
    /// Cells along each edge of a cube face.
    resolution: usize,
    /// Half the resolution, for turning face coordinates into cells.
    half_resolution: f32,
    /// Each cell's objects nearest the light first; every ray tests those whose bounds hold
    /// the light, and those that cover much of the cube.
    lists: CellLists,
}

impl LightBuffer {
    /// Cells for a light at `light` over the bounded objects `bounds` (their primitive index
    /// and world bounds), `resolution` cells along each edge of each face; `None` if the
    /// objects would fill more than `MAX_ENTRIES` (2^20) entries.
    pub fn build(light: Vec3A, bounds: &[(u32, Bounds3)], resolution: usize) -> Option<Self> {
        let resolution = resolution.max(1);
        let cell_count = 6 * resolution * resolution;
        let wide_cells = (WIDE_SHARE * cell_count as f32) as usize;
        let mut listed: Vec<(u32, u32)> = Vec::new();
        let mut objects = Vec::new();
        let mut everywhere = Vec::new();
        for &(index, object) in bounds {
            let from_light = Bounds3 { min: object.min - light, max: object.max - light };
            let occluder = Occluder { bounds: object, index, near: nearest_distance(&from_light) };
            if from_light.min.cmple(Vec3A::ZERO).all() && from_light.max.cmpge(Vec3A::ZERO).all() {
                everywhere.push(occluder);
                continue;
            }
            let rectangles: Vec<FaceRectangle> =
                (0..6).filter_map(|face| FaceRectangle::of(&from_light, face, resolution)).collect();
            if rectangles.iter().map(FaceRectangle::cells).sum::<usize>() > wide_cells {
                everywhere.push(occluder);
                continue;
            }
            let object = objects.len() as u32;
            objects.push(occluder);
            for rectangle in &rectangles {
                for row in rectangle.rows.0..=rectangle.rows.1 {
                    for column in rectangle.columns.0..=rectangle.columns.1 {
                        let cell = (rectangle.face * resolution + row) * resolution + column;
                        listed.push((cell as u32, object));
                    }
                }
            }
            if listed.len() > MAX_ENTRIES {
                return None;
            }
        }
        let lists = CellLists::new(cell_count, &listed, &objects, everywhere);
        Some(Self { resolution, half_resolution: 0.5 * resolution as f32, lists })
    }

    /// The objects a ray from the buffer's point in direction `direction` (any length) may
    /// hit, nearest the point first, with the limit at `t = 1`, the direction's length (and
    /// the margin of its rounding): an object whose key is at or past `t` times the limit is
    /// farther than the ray has gone at `t`. `None` for a zero or non-finite direction.
    #[inline(always)]
    pub fn from_point(&self, direction: Vec3A) -> Option<CellOccluders<'_>> {
        let cell = self.cell(direction)?;
        Some(self.lists.occluders(Some(cell), direction.length() * (1.0 + 1e-5)))
    }

    /// The objects that may stand in the way of a shadow feeler that ends at the buffer's
    /// point at `t = 1` (`ray.origin + ray.direction` is the light) and runs for `t < t_max`
    /// with `t_max <= 1`; `None` for any other ray. Every point of the feeler is seen from the
    /// light in its direction reversed, within its length of the light.
    #[inline(always)]
    pub fn along_feeler(&self, ray: &Ray, t_max: f32) -> Option<CellOccluders<'_>> {
        if t_max > 1.0 {
            return None;
        }
        self.from_point(-ray.direction)
    }

    /// The cell through which the light sees direction `from_light`: the face of its
    /// largest component (the first of equal ones), then the other two components divided
    /// by that one.
    #[inline(always)]
    fn cell(&self, from_light: Vec3A) -> Option<usize> {
        let size = from_light.abs();
        let (axis, major) = if size.x >= size.y && size.x >= size.z {
            (0, size.x)
        } else if size.y >= size.z {
            (1, size.y)
        } else {
            (2, size.z)
        };
        // Zero, infinite and NaN fail one of the two.
        if !(major > 0.0 && major < f32::INFINITY) {
            return None;
        }
        let components = from_light.to_array();
        let face = 2 * axis + usize::from(components[axis] < 0.0);
        let [u_axis, v_axis] = other_axes(axis);
        let scale = self.half_resolution / major;
        let column = cell_of(components[u_axis] * scale, self.half_resolution, self.resolution);
        let row = cell_of(components[v_axis] * scale, self.half_resolution, self.resolution);
        Some((face * self.resolution + row) * self.resolution + column)
    }

    /// Entries over all cells and of the list every feeler tests (for statistics).
    pub fn entries(&self) -> (usize, usize) {
        self.lists.entries()
    }
}

/// The cell along one edge of a face for face coordinate `scaled`, which is the coordinate
/// (from -1 to 1) times half the resolution. Saturates at both ends.
#[inline]
fn cell_of(scaled: f32, half_resolution: f32, resolution: usize) -> usize {
    // `as` saturates: anything below the first cell (and NaN) gives 0.
    ((scaled + half_resolution) as u32 as usize).min(resolution - 1)
}

/// The two axes of a face of axis `axis`, in the order its cells use them.
#[inline]
fn other_axes(axis: usize) -> [usize; 2] {
    [(axis + 1) % 3, (axis + 2) % 3]
}

/// The distance from the origin to the nearest point of `bounds`, rounded down a little.
fn nearest_distance(bounds: &Bounds3) -> f32 {
    let gap = bounds.min.max(-bounds.max).max(Vec3A::ZERO);
    gap.length() * (1.0 - 1e-5)
}

/// The cells of one face that see some of a box, as inclusive ranges.
struct FaceRectangle {
    face: usize,
    columns: (usize, usize),
    rows: (usize, usize),
}

impl FaceRectangle {
    /// The cells of face `face` (`2 * axis`, plus one for the negative side) through which
    /// the origin sees some point of `bounds`, or `None` if it sees none through that face.
    fn of(bounds: &Bounds3, face: usize, resolution: usize) -> Option<Self> {
        let axis = face / 2;
        let (min, max) = (bounds.min.to_array(), bounds.max.to_array());
        // The depth `w` of the box's points along the face's outward axis.
        let negative_side = face % 2 == 1;
        let (w_min, w_max) = if negative_side { (-max[axis], -min[axis]) } else { (min[axis], max[axis]) };
        if w_max <= 0.0 {
            return None;
        }
        let [u_axis, v_axis] = other_axes(axis);
        let columns = cell_range(coordinate_range(min[u_axis], max[u_axis], w_min, w_max), resolution)?;
        let rows = cell_range(coordinate_range(min[v_axis], max[v_axis], w_min, w_max), resolution)?;
        Some(Self { face, columns, rows })
    }

    fn cells(&self) -> usize {
        (self.columns.1 - self.columns.0 + 1) * (self.rows.1 - self.rows.0 + 1)
    }
}

/// The range of `b / w` over `b` in `[b_min, b_max]` and `w` in `[w_min, w_max]` with
/// `w > 0` (`w_max > 0`): a quotient is monotonic in each, so its extremes are at the
/// corners, and where `w` reaches zero it is unbounded on the side of `b`'s sign.
fn coordinate_range(b_min: f32, b_max: f32, w_min: f32, w_max: f32) -> (f32, f32) {
    let low = if b_min >= 0.0 {
        b_min / w_max
    } else if w_min > 0.0 {
        b_min / w_min
    } else {
        f32::NEG_INFINITY
    };
    let high = if b_max <= 0.0 {
        b_max / w_max
    } else if w_min > 0.0 {
        b_max / w_min
    } else {
        f32::INFINITY
    };
    (low, high)
}

/// The cells along one edge of a face that face coordinates `low..=high` touch, widened by
/// [`EDGE_MARGIN`]; `None` if the range misses the face's `[-1, 1]`.
fn cell_range((low, high): (f32, f32), resolution: usize) -> Option<(usize, usize)> {
    let (low, high) = (low - EDGE_MARGIN, high + EDGE_MARGIN);
    if low > 1.0 || high < -1.0 {
        return None;
    }
    let half = 0.5 * resolution as f32;
    Some((cell_of(low * half, half, resolution), cell_of(high * half, half, resolution)))
}

#[cfg(test)]
mod tests {
    use super::super::cell_lists::test_support::{point, small_box, stretch_meets};
    use super::*;
    use proptest::prelude::*;

    fn listed(buffer: &LightBuffer, from_light: Vec3A) -> Vec<u32> {
        let Some(lists) = buffer.from_point(from_light) else { return Vec::new() };
        lists.everywhere.iter().chain(lists.cell).map(|occluder| occluder.index).collect()
    }

    proptest! {
        /// Every box the segment from the light to a point meets is listed for that point's
        /// direction, at a distance no farther than the point.
        #[test]
        fn every_box_a_feeler_meets_is_listed_nearer_than_its_origin(
            light in point(),
            boxes in prop::collection::vec(small_box(), 1..40),
            points in prop::collection::vec(point(), 1..40),
            resolution in 1usize..40,
        ) {
            let bounds: Vec<(u32, Bounds3)> = boxes.iter().enumerate().map(|(i, b)| (i as u32, *b)).collect();
            let buffer = LightBuffer::build(light, &bounds, resolution).unwrap();
            for &origin in &points {
                let from_light = origin - light;
                let Some(lists) = buffer.from_point(from_light) else { continue };
                let (everywhere, cell) = (lists.everywhere, lists.cell);
                for (index, object) in &bounds {
                    if stretch_meets(light, origin - light, 1.0, object) {
                        let entry = everywhere.iter().chain(cell).find(|occluder| occluder.index == *index);
                        prop_assert!(entry.is_some(), "box {index} {object:?} meets the feeler from {origin} but is not listed");
                        if let Some(entry) = entry {
                            prop_assert!(entry.near <= from_light.length());
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_direction_goes_to_the_face_of_its_largest_component_and_the_cell_of_the_others() {
        let buffer = LightBuffer::build(Vec3A::ZERO, &[], 4).unwrap();
        // Face 0 (+x): u along y, v along z; u = 0.3 is column 2 of 4, v = -0.9 row 0.
        assert_eq!(buffer.cell(Vec3A::new(2.0, 0.6, -1.8)), Some(2));
        // Face 3 (-y): u along z, v along x; u = 0.9 column 3, v = -0.1 row 1.
        assert_eq!(buffer.cell(Vec3A::new(-0.1, -1.0, 0.9)), Some((3 * 4 + 1) * 4 + 3));
        // Equal components go to the first axis: face 0, the corner u = v = 1, its last cell.
        assert_eq!(buffer.cell(Vec3A::new(0.5, 0.5, 0.5)), Some(15));
        assert_eq!(buffer.cell(Vec3A::ZERO), None);
        assert_eq!(buffer.cell(Vec3A::new(f32::NAN, 0.0, 0.0)), None);
    }

    #[test]
    fn a_small_box_is_listed_in_its_own_cells_only_and_one_around_the_light_everywhere() {
        let around = Bounds3::new(Vec3A::splat(-1.0), Vec3A::splat(1.0));
        // Straight along +x at distance 10, a box 0.2 wide: u and v within +-0.01.
        let ahead = Bounds3::new(Vec3A::new(10.0, -0.1, -0.1), Vec3A::new(10.2, 0.1, 0.1));
        let buffer = LightBuffer::build(Vec3A::ZERO, &[(7, around), (9, ahead)], 8).unwrap();
        assert_eq!(listed(&buffer, Vec3A::new(20.0, 0.0, 0.0)), vec![7, 9]);
        assert_eq!(listed(&buffer, Vec3A::new(-20.0, 0.0, 0.0)), vec![7]);
        assert_eq!(listed(&buffer, Vec3A::new(20.0, 5.0, 0.0)), vec![7]);
        let lists = buffer.from_point(Vec3A::X).unwrap();
        let (everywhere, cell) = (lists.everywhere, lists.cell);
        assert_eq!(everywhere, [Occluder { bounds: around, index: 7, near: 0.0 }]);
        assert!((cell[0].near - 10.0).abs() < 1e-3 && cell[0].near <= 10.0);
        // Four cells of face +x meet at the axis: the box is in those four and no other.
        assert_eq!(buffer.entries(), (4, 1));
    }

    #[test]
    fn a_cell_lists_its_objects_nearest_the_light_first() {
        let far = Bounds3::new(Vec3A::new(-0.1, 8.0, -0.1), Vec3A::new(0.1, 8.2, 0.1));
        let near = Bounds3::new(Vec3A::new(-0.1, 3.0, -0.1), Vec3A::new(0.1, 3.2, 0.1));
        let buffer = LightBuffer::build(Vec3A::ZERO, &[(0, far), (1, near)], 2).unwrap();
        let lists = buffer.from_point(Vec3A::new(0.01, 1.0, 0.01)).unwrap();
        let order: Vec<u32> = lists.cell.iter().map(|occluder| occluder.index).collect();
        assert_eq!(order, vec![1, 0]);
    }

    #[test]
    fn an_object_over_a_quarter_of_the_cube_is_tested_everywhere() {
        // A floor just below the light, 100 wide: seen through all of face -y and the lower
        // halves of the four side faces, half the cube.
        let floor = Bounds3::new(Vec3A::new(-50.0, -1.5, -50.0), Vec3A::new(50.0, -1.0, 50.0));
        let buffer = LightBuffer::build(Vec3A::ZERO, &[(3, floor)], 8).unwrap();
        assert_eq!(buffer.entries(), (0, 1));
        assert_eq!(listed(&buffer, Vec3A::new(0.0, 1.0, 0.0)), vec![3]);
    }

    #[test]
    fn objects_that_would_fill_more_than_the_entry_budget_give_no_buffer() {
        // Each box fills face +x, a sixth of the cells, and its rim is seen through the edge
        // row of the four faces around it: 16,384 + 4 x 128 entries at 128 cells an edge.
        let wall = |index: u32| {
            let x = 1.0 + index as f32 * 0.01;
            (index, Bounds3::new(Vec3A::new(x, -x, -x), Vec3A::new(x + 0.005, x, x)))
        };
        let fits: Vec<_> = (0..60).map(wall).collect();
        assert_eq!(LightBuffer::build(Vec3A::ZERO, &fits, 128).map(|buffer| buffer.entries()), Some((60 * 16_896, 0)));
        let too_many: Vec<_> = (0..70).map(wall).collect();
        assert!(LightBuffer::build(Vec3A::ZERO, &too_many, 128).is_none());
    }
}
