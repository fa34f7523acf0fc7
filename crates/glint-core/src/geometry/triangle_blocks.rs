//! A mesh's triangle corners, four triangles to a block, laid out so that one SIMD operation
//! covers the same coordinate of four triangles.
//!
//! The triangles are in the order of the hierarchy's leaves, so a leaf's triangles are one
//! contiguous run of slots: one, two or three blocks (a leaf holds at most 8 and need not
//! start at a block boundary). A block is 144 bytes, 36 a triangle, the same as three corners
//! stored one after the other; only the last block is padded.

use crate::math::Vec3A;
use glam::Vec4;

/// Triangles per block.
pub const LANES: u32 = 4;

/// Corners of four consecutive triangles, structure of arrays: `corner[v][axis]` holds the
/// `axis` coordinate of corner `v` of each lane's triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct TriangleBlock {
    pub corner: [[Vec4; 3]; 3],
}

const _: () = assert!(std::mem::size_of::<TriangleBlock>() == 144);

/// All of a mesh's triangle corners, in blocks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleBlocks {
    blocks: Vec<TriangleBlock>,
}

impl TriangleBlocks {
    /// Stores `corners` in order: triangle `i` goes to block `i / 4`, lane `i % 4`. Lanes past
    /// the last triangle are zero, a degenerate triangle no ray hits.
    pub fn new(corners: impl ExactSizeIterator<Item = [[f32; 3]; 3]>) -> Self {
        let triangles = corners.len();
        let empty = TriangleBlock { corner: [[Vec4::ZERO; 3]; 3] };
        let mut blocks = vec![empty; triangles.div_ceil(LANES as usize)];
        for (slot, triangle) in corners.enumerate() {
            let (block, lane) = (slot / LANES as usize, slot % LANES as usize);
            for (vertex, point) in triangle.iter().enumerate() {
                for (axis, coordinate) in point.iter().enumerate() {
                    blocks[block].corner[vertex][axis][lane] = *coordinate;
                }
            }
        }
        Self { blocks }
    }

    pub fn memory_bytes(&self) -> usize {
        self.blocks.len() * std::mem::size_of::<TriangleBlock>()
    }

    /// The block holding slots `4 * index .. 4 * index + 4`.
    #[inline]
    pub fn block(&self, index: u32) -> &TriangleBlock {
        &self.blocks[index as usize]
    }

    /// The three corners of the triangle in `slot`.
    #[inline]
    pub fn corners(&self, slot: u32) -> [Vec3A; 3] {
        let (block, lane) = (&self.blocks[(slot / LANES) as usize], (slot % LANES) as usize);
        block.corner.map(|axes| {
            let [x, y, z] = axes.map(|lanes| lanes.to_array()[lane]);
            Vec3A::new(x, y, z)
        })
    }

    /// Starts loading the blocks of a leaf's slots `first..first + count` into the cache:
    /// a block is 144 bytes, so its first, fifth and ninth vectors lie on each cache line
    /// it covers but for at most 8 bytes of a fourth.
    #[inline(always)]
    pub fn prefetch_leaf(&self, first: u32, count: u32) {
        let first_block = (first / LANES) as usize;
        let blocks = self.blocks.get(first_block..first_block + count.div_ceil(LANES) as usize).unwrap_or_default();
        for block in blocks {
            for vector in [&block.corner[0][0], &block.corner[1][1], &block.corner[2][2]] {
                prefetch_index::prefetch_index(std::slice::from_ref(vector), 0);
            }
        }
    }

    /// The blocks of a leaf's slots `first..first + count`, each with a bit per lane that is
    /// one of those slots. A leaf starts a block (`first` is a multiple of [`LANES`], see
    /// [`crate::bvh::BuildOptions::group`]), so only its last block may be partly used.
    #[inline]
    pub fn blocks_of(first: u32, count: u32) -> impl Iterator<Item = (u32, u32)> {
        debug_assert!(first.is_multiple_of(LANES), "a leaf at slot {first} does not start a block");
        let first_block = first / LANES;
        (0..count.div_ceil(LANES)).map(move |index| {
            let left = count - index * LANES;
            let lanes = if left >= LANES { (1 << LANES) - 1 } else { (1 << left) - 1 };
            (first_block + index, lanes)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangle(slot: u32) -> [[f32; 3]; 3] {
        let s = slot as f32;
        [[s, 1.0, 2.0], [3.0, s, 5.0], [6.0, 7.0, s]]
    }

    #[test]
    fn every_slot_reads_back_its_corners() {
        let blocks = TriangleBlocks::new((0..11).map(triangle));
        assert_eq!(blocks.memory_bytes(), 3 * 144);
        for slot in 0..11 {
            let expected = triangle(slot).map(Vec3A::from_array);
            assert_eq!(blocks.corners(slot), expected, "slot {slot}");
        }
        // The padding lane of the last block is the zero triangle.
        assert_eq!(blocks.block(2).corner[0][0].to_array()[3], 0.0);
    }

    #[test]
    fn a_leaf_covers_its_blocks_with_exactly_its_lanes() {
        let lanes = |first, count| TriangleBlocks::blocks_of(first, count).collect::<Vec<_>>();
        assert_eq!(lanes(0, 4), vec![(0, 0b1111)]);
        assert_eq!(lanes(0, 1), vec![(0, 0b0001)]);
        assert_eq!(lanes(4, 7), vec![(1, 0b1111), (2, 0b0111)]);
        assert_eq!(lanes(8, 12), vec![(2, 0b1111), (3, 0b1111), (4, 0b1111)]);
        // Each slot in exactly one (block, lane), none outside the leaf.
        for first in (0..16).step_by(4) {
            for count in 1..=12 {
                let slots: Vec<u32> = TriangleBlocks::blocks_of(first, count)
                    .flat_map(|(block, mask)| {
                        (0..4).filter(move |lane| mask & (1 << lane) != 0).map(move |l| block * 4 + l)
                    })
                    .collect();
                assert_eq!(slots, (first..first + count).collect::<Vec<_>>());
            }
        }
    }
}
