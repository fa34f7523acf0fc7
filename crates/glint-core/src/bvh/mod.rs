//! A bounding volume hierarchy over anything with bounds: the one tree both levels use,
//! the per-mesh hierarchy over triangles and the scene's over objects.
//!
//! It knows boxes and indices only; a traversal hands each leaf's item indices to a
//! visitor, which intersects whatever the items are.

mod build;
mod node;

pub use build::{BuildItem, BuildOptions};
pub use node::{BvhNode, RayBoxTest};

use crate::math::{Bounds3, Ray};
use std::ops::ControlFlow;

/// Room for the far children of one root-to-leaf path: more than the builder's depth bound
/// of `MEDIAN_DEPTH + 32`.
const STACK_DEPTH: usize = 64;
const _: () = assert!(build::MEDIAN_DEPTH + 32 < STACK_DEPTH);

/// A built hierarchy: nodes depth first, and the item order its leaves refer to.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bvh {
    nodes: Vec<BvhNode>,
    order: Vec<u32>,
}

impl Bvh {
    /// Builds over `items` (binned SAH; see [`BuildOptions`]).
    pub fn build(items: Vec<BuildItem>, options: BuildOptions) -> Self {
        let (nodes, order) = build::build(items, options);
        Self { nodes, order }
    }

    pub fn nodes(&self) -> &[BvhNode] {
        &self.nodes
    }

    /// Item indices in leaf order: `order()[i]` is the item in the `i`-th leaf slot.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// Forgets the item order once the caller has stored its items in that order, so that
    /// leaf slot `i` is item `i` (saves an indirection and 4 bytes an item).
    pub fn adopt_leaf_order(&mut self) {
        self.order.clear();
    }

    pub fn bounds(&self) -> Bounds3 {
        self.nodes.first().map_or(Bounds3::EMPTY, BvhNode::bounds)
    }

    /// Bytes used by nodes and order.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<BvhNode>() + self.order.len() * std::mem::size_of::<u32>()
    }

    /// Visits the items of every leaf whose box the ray enters before `t_max`, which
    /// `visit(item, t_max)` may lower as it finds hits. With `near_first`, the child nearer
    /// along the ray is visited first, which lets a closest-hit search cull more. Stops when
    /// `visit` breaks.
    #[inline]
    pub fn traverse<F>(&self, ray: &Ray, t_max: &mut f32, near_first: bool, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(u32, &mut f32) -> ControlFlow<()>,
    {
        if self.nodes.is_empty() {
            return ControlFlow::Continue(());
        }
        let test = RayBoxTest::new(ray);
        let mut stack = [0u32; STACK_DEPTH];
        let mut depth = 0usize;
        let mut current = 0u32;
        loop {
            let node = &self.nodes[current as usize];
            if node.hit_by(&test, *t_max) {
                if node.is_leaf() {
                    let first = node.offset();
                    for slot in first..first + node.count() {
                        let item = if self.order.is_empty() { slot } else { self.order[slot as usize] };
                        visit(item, t_max)?;
                    }
                } else {
                    let (first, second) = (current + 1, current + node.offset());
                    let (near, far) =
                        if near_first && test.negative[node.axis()] { (second, first) } else { (first, second) };
                    // Always true: the builder bounds the tree's depth below STACK_DEPTH.
                    if depth < STACK_DEPTH {
                        stack[depth] = far;
                        depth += 1;
                    }
                    current = near;
                    continue;
                }
            }
            if depth == 0 {
                return ControlFlow::Continue(());
            }
            depth -= 1;
            current = stack[depth];
        }
    }
}
