//! The light buffer of a directional light: a square grid over the plane across the light's
//! direction, each cell listing the objects whose bounds project into it.
//!
//! A shadow feeler to a directional light runs along the light's direction, so all its
//! points project to the cell of its origin: only the objects of that cell can be in its
//! way, and of those only the ones that reach beyond the origin towards the light. It is the
//! light buffer of a point light ([`super::LightBuffer`]) with the point moved to infinity,
//! the cube's faces becoming one plane.

use super::cell_lists::{CellLists, CellOccluders, MAX_ENTRIES, Occluder, WIDE_SHARE};
use crate::math::{Bounds3, Ray, Vec3A};

/// The slack for rounding, as a share of the scene's size and distance from the origin:
/// the projections' dot products round by a few units of `f32::EPSILON` (1.2e-7) of the
/// coordinates, and the across axes are perpendicular to the light's direction to about as
/// much, so a feeler drifts by that share of its length.
const RELATIVE_MARGIN: f32 = 1e-5;

/// The cells of one directional light. Built once with the scene; read by every feeler to it.
#[derive(Clone, Debug)]
pub struct ParallelBuffer {
    /// The unit vector towards the light, exactly as the light's feelers carry it.
    towards_light: Vec3A,
    /// Two unit axes across it, perpendicular to it and to each other.
    across: [Vec3A; 2],
    /// The grid's lowest corner in the across coordinates.
    corner: [f32; 2],
    cells_per_unit: f32,
    /// Cells along each edge of the grid.
    resolution: usize,
    /// Each cell's objects, those that reach farthest towards the light first.
    lists: CellLists,
}

impl ParallelBuffer {
    /// Cells for a light towards `towards_light` (a unit vector) over the bounded objects
    /// `bounds` (their primitive index and world bounds), `resolution` cells along each edge;
    /// `None` without objects, or if they would fill more than `MAX_ENTRIES` (2^20) entries.
    pub fn build(towards_light: Vec3A, bounds: &[(u32, Bounds3)], resolution: usize) -> Option<Self> {
        let resolution = resolution.max(1);
        let across = <[Vec3A; 2]>::from(towards_light.any_orthonormal_pair());
        // Each object's rectangle across the light, and how far it reaches towards it.
        let projected: Vec<(u32, Bounds3, [f32; 4], f32)> = bounds
            .iter()
            .map(|&(index, object)| {
                let corners = object.corners();
                let across_range = |axis: Vec3A| {
                    corners
                        .iter()
                        .map(|corner| corner.dot(axis))
                        .fold((f32::INFINITY, f32::NEG_INFINITY), |(low, high), x| (low.min(x), high.max(x)))
                };
                let ((u_low, u_high), (v_low, v_high)) = (across_range(across[0]), across_range(across[1]));
                let (_, reach) = across_range(towards_light);
                (index, object, [u_low, u_high, v_low, v_high], reach)
            })
            .collect();
        let (mut low, mut high) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
        let mut largest_coordinate: f32 = 0.0;
        for (_, object, [u_low, u_high, v_low, v_high], _) in &projected {
            low = [low[0].min(*u_low), low[1].min(*v_low)];
            high = [high[0].max(*u_high), high[1].max(*v_high)];
            largest_coordinate = largest_coordinate.max(object.min.abs().max(object.max.abs()).max_element());
        }
        let size = (high[0] - low[0]).max(high[1] - low[1]);
        if !(size.is_finite() && largest_coordinate.is_finite()) {
            return None;
        }
        let margin = RELATIVE_MARGIN * (size + largest_coordinate).max(f32::MIN_POSITIVE);
        let corner = [low[0] - 2.0 * margin, low[1] - 2.0 * margin];
        let cells_per_unit = resolution as f32 / (size + 4.0 * margin);
        let mut buffer =
            Self { towards_light, across, corner, cells_per_unit, resolution, lists: CellLists::default() };
        let cell_count = resolution * resolution;
        let wide_cells = (WIDE_SHARE * cell_count as f32) as usize;
        let mut listed: Vec<(u32, u32)> = Vec::new();
        let mut objects = Vec::new();
        let mut everywhere = Vec::new();
        for (index, object, [u_low, u_high, v_low, v_high], reach) in projected {
            // Sorted ascending: the object reaching farthest towards the light first.
            let occluder = Occluder { bounds: object, index, near: -(reach + margin) };
            let columns = (buffer.clamped_cell(u_low - margin, 0), buffer.clamped_cell(u_high + margin, 0));
            let rows = (buffer.clamped_cell(v_low - margin, 1), buffer.clamped_cell(v_high + margin, 1));
            if (columns.1 - columns.0 + 1) * (rows.1 - rows.0 + 1) > wide_cells {
                everywhere.push(occluder);
                continue;
            }
            let object = objects.len() as u32;
            objects.push(occluder);
            for row in rows.0..=rows.1 {
                for column in columns.0..=columns.1 {
                    listed.push(((row * resolution + column) as u32, object));
                }
            }
            if listed.len() > MAX_ENTRIES {
                return None;
            }
        }
        buffer.lists = CellLists::new(cell_count, &listed, &objects, everywhere);
        Some(buffer)
    }

    /// The objects that may stand in the way of a shadow feeler to this light: one that
    /// carries the light's own direction (any other ray gets `None`), from its origin
    /// onwards. Objects that reach no farther towards the light than the origin are past
    /// the limit.
    #[inline(always)]
    pub fn along_feeler(&self, ray: &Ray, _t_max: f32) -> Option<CellOccluders<'_>> {
        if ray.direction != self.towards_light {
            return None;
        }
        let column = self.cell(ray.origin.dot(self.across[0]), 0);
        let row = self.cell(ray.origin.dot(self.across[1]), 1);
        let cell = column.zip(row).map(|(column, row)| row * self.resolution + column);
        Some(self.lists.occluders(cell, -ray.origin.dot(self.towards_light)))
    }

    /// The cell along axis `axis` of across coordinate `coordinate`, if it is on the grid.
    #[inline(always)]
    fn cell(&self, coordinate: f32, axis: usize) -> Option<usize> {
        let scaled = (coordinate - self.corner[axis]) * self.cells_per_unit;
        // NaN fails both.
        (scaled >= 0.0 && scaled < self.resolution as f32).then_some(scaled as usize)
    }

    /// The cell along axis `axis` of across coordinate `coordinate`, the nearest one if it is
    /// off the grid.
    fn clamped_cell(&self, coordinate: f32, axis: usize) -> usize {
        let scaled = (coordinate - self.corner[axis]) * self.cells_per_unit;
        // `as` saturates: below the first cell (and NaN) gives 0.
        (scaled as usize).min(self.resolution - 1)
    }

    /// Entries over all cells and of the list every feeler tests (for statistics).
    pub fn entries(&self) -> (usize, usize) {
        self.lists.entries()
    }
}

#[cfg(test)]
mod tests {
    use super::super::cell_lists::test_support::{point, small_box, stretch_meets};
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Every box a feeler's half-line meets is listed for it, short of the limit.
        #[test]
        fn every_box_a_feeler_meets_is_listed_short_of_the_limit(
            direction in point().prop_filter_map("not zero", |v| v.try_normalize()),
            boxes in prop::collection::vec(small_box(), 1..40),
            origins in prop::collection::vec(point(), 1..40),
            resolution in 1usize..60,
        ) {
            let bounds: Vec<(u32, Bounds3)> = boxes.iter().enumerate().map(|(i, b)| (i as u32, *b)).collect();
            let buffer = ParallelBuffer::build(direction, &bounds, resolution).unwrap();
            for &origin in &origins {
                let feeler = Ray::new(origin, direction);
                let lists = buffer.along_feeler(&feeler, f32::INFINITY).unwrap();
                for (index, object) in &bounds {
                    if stretch_meets(origin, direction, f32::INFINITY, object) {
                        let entry = lists.everywhere.iter().chain(lists.cell).find(|occluder| occluder.index == *index);
                        prop_assert!(entry.is_some(), "box {index} {object:?} meets the feeler from {origin} but is not listed");
                        prop_assert!(entry.is_some_and(|entry| entry.near < lists.limit));
                    }
                }
            }
        }
    }

    #[test]
    fn a_feeler_lists_the_boxes_across_its_origin_farthest_towards_the_light_first() {
        // The light straight up: the grid lies across y.
        let low = Bounds3::new(Vec3A::new(-0.5, 1.0, -0.5), Vec3A::new(0.5, 2.0, 0.5));
        let high = Bounds3::new(Vec3A::new(-0.5, 5.0, -0.5), Vec3A::new(0.5, 6.0, 0.5));
        let aside = Bounds3::new(Vec3A::new(4.0, 1.0, 4.0), Vec3A::new(5.0, 2.0, 5.0));
        let buffer = ParallelBuffer::build(Vec3A::Y, &[(0, low), (1, high), (2, aside)], 16).unwrap();
        let listed = |origin: Vec3A| {
            let lists = buffer.along_feeler(&Ray::new(origin, Vec3A::Y), f32::INFINITY).unwrap();
            let limit = lists.limit;
            lists
                .cell
                .iter()
                .take_while(|occluder| occluder.near < limit)
                .map(|occluder| occluder.index)
                .collect::<Vec<_>>()
        };
        assert_eq!(listed(Vec3A::ZERO), vec![1, 0]);
        // From between the two boxes only the upper one is ahead.
        assert_eq!(listed(Vec3A::new(0.0, 3.0, 0.0)), vec![1]);
        assert_eq!(listed(Vec3A::new(4.5, 0.0, 4.5)), vec![2]);
        // Off the grid: nothing to test.
        assert_eq!(listed(Vec3A::new(40.0, 0.0, 0.0)), Vec::<u32>::new());
        // A ray in any other direction is no feeler of this light.
        assert!(buffer.along_feeler(&Ray::new(Vec3A::ZERO, Vec3A::X), f32::INFINITY).is_none());
    }
}
