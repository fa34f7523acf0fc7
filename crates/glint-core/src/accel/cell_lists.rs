//! What the light and vista buffers ([`super::LightBuffer`], [`super::ParallelBuffer`]) keep:
//! for each cell, the objects seen through it, sorted by a key, and the objects seen
//! through so many cells that every ray tests them; and the box test a ray makes of them.

use crate::math::float::SLAB_FAR_WIDENING;
use crate::math::{Bounds3, Vec3A};

/// An object that covers more than this share of the cells is listed once, among those
/// every ray tests, rather than in every cell.
pub(super) const WIDE_SHARE: f32 = 0.25;

/// The most entries a buffer holds over all its cells (48 MB): past it, the rays it would
/// serve take the hierarchy.
pub(super) const MAX_ENTRIES: usize = 1 << 20;

/// One object of a cell: which primitive, its world bounds, and the key its cell is sorted
/// by: for a buffer around a point, how near the point the bounds come.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Occluder {
    pub bounds: Bounds3,
    pub index: u32,
    /// Rounded down: a ray that can meet the object has a limit above it.
    pub near: f32,
}

/// The objects a ray tests: those every ray tests, then its cell's, each sorted by
/// [`Occluder::near`]; none of either list at or past `limit` can be met.
#[derive(Clone, Copy, Debug)]
pub struct CellOccluders<'buffer> {
    pub everywhere: &'buffer [Occluder],
    pub cell: &'buffer [Occluder],
    pub limit: f32,
}

/// Cell lists in one array, as a compressed sparse row.
#[derive(Clone, Debug, Default)]
pub(super) struct CellLists {
    /// Cell `c` lists `occluders[starts[c]..starts[c + 1]]`.
    starts: Vec<u32>,
    occluders: Vec<Occluder>,
    everywhere: Vec<Occluder>,
}

impl CellLists {
    /// Lists for `cell_count` cells from `(cell, object)` pairs, `object` indexing `objects`,
    /// and the objects every ray tests, each list sorted by key, then index. The pairs are
    /// small so that building them for a scene of many objects moves little memory.
    pub(super) fn new(
        cell_count: usize,
        listed: &[(u32, u32)],
        objects: &[Occluder],
        mut everywhere: Vec<Occluder>,
    ) -> Self {
        // A counting sort by cell, then each cell's few objects by key.
        let mut starts = vec![0u32; cell_count + 1];
        for &(cell, _) in listed {
            starts[cell as usize + 1] += 1;
        }
        for cell in 0..cell_count {
            starts[cell + 1] += starts[cell];
        }
        let mut next = starts.clone();
        let mut occluders = vec![Occluder { bounds: Bounds3::EMPTY, index: 0, near: 0.0 }; listed.len()];
        for &(cell, object) in listed {
            occluders[next[cell as usize] as usize] = objects[object as usize];
            next[cell as usize] += 1;
        }
        let by_key = |a: &Occluder, b: &Occluder| a.near.total_cmp(&b.near).then(a.index.cmp(&b.index));
        for cell in 0..cell_count {
            let (start, end) = (starts[cell] as usize, starts[cell + 1] as usize);
            // Most cells of a cube hold no object or one.
            if end - start > 1 {
                occluders[start..end].sort_unstable_by(by_key);
            }
        }
        everywhere.sort_unstable_by(by_key);
        Self { starts, occluders, everywhere }
    }

    /// The lists for cell `cell` (`None`: only those every ray tests), with `limit`.
    #[inline(always)]
    pub(super) fn occluders(&self, cell: Option<usize>, limit: f32) -> CellOccluders<'_> {
        let cell = match cell {
            Some(cell) => &self.occluders[self.starts[cell] as usize..self.starts[cell + 1] as usize],
            None => &[],
        };
        CellOccluders { everywhere: &self.everywhere, cell, limit }
    }

    /// Entries over all cells and of the list every ray tests (for statistics).
    pub(super) fn entries(&self) -> (usize, usize) {
        (self.occluders.len(), self.everywhere.len())
    }
}

/// A ray, `origin + t * direction`, set up for slab tests against occluders' bounds: the
/// test the hierarchy makes of a box, so a ray tests the objects whose boxes it enters, as
/// it would down the hierarchy.
#[derive(Clone, Copy, Debug)]
pub struct RaySlabs {
    origin: Vec3A,
    inverse: Vec3A,
}

impl RaySlabs {
    #[inline]
    pub fn new(origin: Vec3A, direction: Vec3A) -> Self {
        Self { origin, inverse: direction.recip() }
    }

    /// Whether the ray enters `bounds` with `0 < t < t_max`. A direction component that is
    /// exactly zero gives an infinite reciprocal, and a slab plane through the origin then
    /// `0 * inf`, NaN, which is opened to the whole line (pbrt-v4, section 6.1.2).
    #[inline]
    pub fn enters(&self, bounds: &Bounds3, t_max: f32) -> bool {
        let t0 = (bounds.min - self.origin) * self.inverse;
        let t1 = (bounds.max - self.origin) * self.inverse;
        let t0 = Vec3A::select(t0.is_nan_mask(), Vec3A::NEG_INFINITY, t0);
        let t1 = Vec3A::select(t1.is_nan_mask(), Vec3A::INFINITY, t1);
        let near = t0.min(t1).max_element().max(0.0);
        let far = t0.max(t1).min_element() * SLAB_FAR_WIDENING;
        near <= far.min(t_max)
    }
}

/// What the buffers' property tests share: random boxes and points, and an exact answer to
/// whether a ray's stretch meets a box.
#[cfg(test)]
pub(super) mod test_support {
    use crate::math::{Bounds3, Vec3A};
    use proptest::prelude::*;

    /// Whether `start + t * direction` for `0 <= t <= t_end` meets the closed box: a slab
    /// test in exact division, with no widening.
    pub fn stretch_meets(start: Vec3A, direction: Vec3A, t_end: f32, bounds: &Bounds3) -> bool {
        let (mut enter, mut leave) = (0.0f32, t_end);
        let (start, along) = (start.to_array(), direction.to_array());
        let (min, max) = (bounds.min.to_array(), bounds.max.to_array());
        for axis in 0..3 {
            if along[axis] == 0.0 {
                if start[axis] < min[axis] || start[axis] > max[axis] {
                    return false;
                }
                continue;
            }
            let t0 = (min[axis] - start[axis]) / along[axis];
            let t1 = (max[axis] - start[axis]) / along[axis];
            enter = enter.max(t0.min(t1));
            leave = leave.min(t0.max(t1));
        }
        enter <= leave
    }

    pub fn point() -> impl Strategy<Value = Vec3A> {
        (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Vec3A::new(x, y, z))
    }

    /// A box up to 2 on each side, possibly flat.
    pub fn small_box() -> impl Strategy<Value = Bounds3> {
        (point(), 0.0f32..2.0, 0.0f32..2.0, 0.0f32..2.0)
            .prop_map(|(corner, x, y, z)| Bounds3::new(corner, corner + Vec3A::new(x, y, z)))
    }
}
