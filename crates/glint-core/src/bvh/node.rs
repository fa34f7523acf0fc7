use crate::math::{Bounds3, Vec3A};

/// One node of the hierarchy, 32 bytes so two fit a cache line (DESIGN.md principle 5).
///
/// Nodes are stored depth first: an interior node's first child is the next node, and its
/// second child is `offset` nodes after it (relative, so that subtrees built apart can be
/// joined without renumbering). A leaf's `offset` is the first of its `count` entries in the
/// item order.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct BvhNode {
    min: [f32; 3],
    offset: u32,
    max: [f32; 3],
    /// Primitives in a leaf; zero for an interior node.
    count: u16,
    /// The axis an interior node was split on, for visiting the nearer child first.
    axis: u16,
}

const _: () = assert!(std::mem::size_of::<BvhNode>() == 32);
const _: () = assert!(std::mem::align_of::<BvhNode>() == 32);

impl BvhNode {
    pub fn leaf(bounds: Bounds3, first: u32, count: u16) -> Self {
        Self { min: bounds.min.to_array(), offset: first, max: bounds.max.to_array(), count, axis: 0 }
    }

    pub fn interior(bounds: Bounds3, axis: usize) -> Self {
        Self { min: bounds.min.to_array(), offset: 0, max: bounds.max.to_array(), count: 0, axis: axis as u16 }
    }

    /// Sets the second child to be `distance` nodes after this one.
    pub fn set_second_child(&mut self, distance: u32) {
        self.offset = distance;
    }

    /// Moves a leaf's items to start at slot `first`.
    pub fn set_first_item(&mut self, first: u32) {
        debug_assert!(self.is_leaf());
        self.offset = first;
    }

    pub fn bounds(&self) -> Bounds3 {
        Bounds3 { min: Vec3A::from_array(self.min), max: Vec3A::from_array(self.max) }
    }

    #[inline]
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }

    #[inline]
    pub fn offset(&self) -> u32 {
        self.offset
    }

    #[inline]
    pub fn count(&self) -> u32 {
        u32::from(self.count)
    }

    #[inline]
    pub fn axis(&self) -> usize {
        self.axis as usize
    }
}
