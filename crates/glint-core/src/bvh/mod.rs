//! A bounding volume hierarchy over anything with bounds: the one tree both levels use,
//! the per-mesh hierarchy over triangles and the scene's over objects.
//!
//! It knows boxes and indices only; a traversal hands each leaf's item indices to a
//! visitor, which intersects whatever the items are.

mod build;
mod node;
mod wide;

pub use build::{BuildItem, BuildOptions};
pub use node::{BvhNode, RayBoxTest};
pub use wide::WideTree;

use crate::math::{Bounds3, Ray};
use std::ops::ControlFlow;

/// A built hierarchy: built binary, traversed four wide (see [`WideTree`]), and the item
/// order its leaves refer to.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bvh {
    tree: WideTree,
    order: Vec<u32>,
    binary_nodes: usize,
}

impl Bvh {
    /// Builds over `items` (binned SAH; see [`BuildOptions`]), then collapses the binary
    /// tree four wide.
    pub fn build(items: Vec<BuildItem>, options: BuildOptions) -> Self {
        let (nodes, order) = build::build(items, options);
        Self { tree: WideTree::collapse(&nodes), order, binary_nodes: nodes.len() }
    }

    /// The traversal tree.
    pub fn tree(&self) -> &WideTree {
        &self.tree
    }

    /// Nodes of the binary tree the build made before collapsing.
    pub fn binary_node_count(&self) -> usize {
        self.binary_nodes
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
        self.tree.bounds()
    }

    /// Bytes used by nodes and order.
    pub fn memory_bytes(&self) -> usize {
        self.tree.memory_bytes() + self.order.len() * std::mem::size_of::<u32>()
    }

    /// Visits the items of every leaf whose box the ray enters before `t_max`, which
    /// `visit(item, t_max)` may lower as it finds hits. With `near_first`, nearer children
    /// are visited first, which lets a closest-hit search cull more. Stops when `visit`
    /// breaks.
    #[inline]
    pub fn traverse<F>(&self, ray: &Ray, t_max: &mut f32, near_first: bool, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(u32, &mut f32) -> ControlFlow<()>,
    {
        if self.order.is_empty() {
            self.tree.traverse(ray, t_max, near_first, visit)
        } else {
            let order = &self.order;
            self.tree.traverse(ray, t_max, near_first, &mut |slot, t_max: &mut f32| visit(order[slot as usize], t_max))
        }
    }
}
