//! A bounding volume hierarchy over anything with bounds: the one tree both levels use,
//! the per-mesh hierarchy over triangles and the scene's over objects.
//!
//! It knows boxes and indices only; a traversal hands each leaf's item indices to a
//! visitor, which intersects whatever the items are.

mod build;
mod node;
mod wide;

pub use build::{BuildItem, BuildOptions, PADDING};
pub use node::BvhNode;
#[cfg(feature = "packets")]
pub use wide::{PACKET_RAYS, PacketLimits, PacketMask, RayPacket, for_each_ray};
pub use wide::{WIDTH, WideTree};

/// What traversals cost: nodes visited and items tested (objects at the top level,
/// triangles inside meshes). Summed per kind of ray into the render statistics.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TraversalStats {
    /// Four-wide nodes whose children's boxes were tested.
    pub nodes: u64,
    /// Items (objects, triangles) whose own intersection was tested.
    pub items: u64,
}

impl TraversalStats {
    pub fn merge(&mut self, other: &TraversalStats) {
        self.nodes += other.nodes;
        self.items += other.items;
    }
}

/// Where traversals count their work. Traversals are generic over it, so a render that
/// does not ask for the figures passes [`Uncounted`] and its counting compiles away.
pub trait TraversalCounter: Default {
    fn add(&mut self, nodes: u64, items: u64);
    fn merge_from(&mut self, other: &Self);
}

impl TraversalCounter for TraversalStats {
    #[inline(always)]
    fn add(&mut self, nodes: u64, items: u64) {
        self.nodes += nodes;
        self.items += items;
    }

    #[inline(always)]
    fn merge_from(&mut self, other: &Self) {
        self.merge(other);
    }
}

/// Counts nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Uncounted;

impl TraversalCounter for Uncounted {
    #[inline(always)]
    fn add(&mut self, _nodes: u64, _items: u64) {}

    #[inline(always)]
    fn merge_from(&mut self, _other: &Self) {}
}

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

    /// Item indices in leaf order: `order()[i]` is the item in the `i`-th leaf slot, or
    /// [`PADDING`] for a slot before a leaf that starts a group (see [`BuildOptions::group`]).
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
    pub fn traverse<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: &mut f32,
        near_first: bool,
        stats: &mut C,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &mut f32) -> ControlFlow<()>,
    {
        if self.order.is_empty() {
            self.tree.traverse(ray, t_max, near_first, stats, visit)
        } else {
            let order = &self.order;
            self.tree.traverse(ray, t_max, near_first, stats, &mut |slot, t_max: &mut f32| {
                visit(order[slot as usize], t_max)
            })
        }
    }

    /// [`Bvh::traverse`] a leaf at a time, for a caller that stores its items in leaf order
    /// (see [`Bvh::adopt_leaf_order`]): `visit(first, count, t_max)` gets the leaf's slots
    /// `first..first + count`, and `prefetch_leaf(first, count)` hears of the leaf before, when
    /// the walk enters its box, so the caller can start loading the items (only in trees large
    /// enough for that to pay: [`WideTree::traverse_leaves`]).
    #[inline]
    pub fn traverse_leaves<C: TraversalCounter, P, F>(
        &self,
        ray: &Ray,
        t_max: &mut f32,
        near_first: bool,
        stats: &mut C,
        prefetch_leaf: &P,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        P: Fn(u32, u32),
        F: FnMut(u32, u32, &mut f32) -> ControlFlow<()>,
    {
        debug_assert!(self.order.is_empty(), "leaf slots are items only once the leaf order is adopted");
        self.tree.traverse_leaves(ray, t_max, near_first, stats, prefetch_leaf, visit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3A;

    /// Unit boxes on a 6 x 6 x 6 grid, touching face to face.
    fn grid() -> Vec<Bounds3> {
        (0..216)
            .map(|i| {
                let corner = Vec3A::new((i % 6) as f32, ((i / 6) % 6) as f32, (i / 36) as f32);
                Bounds3::new(corner, corner + Vec3A::ONE)
            })
            .collect()
    }

    fn visited(bvh: &Bvh, ray: &Ray) -> Vec<u32> {
        let mut found = Vec::new();
        let _ = bvh.traverse(ray, &mut f32::INFINITY.clone(), false, &mut TraversalStats::default(), &mut |item, _| {
            found.push(item);
            ControlFlow::Continue(())
        });
        found.sort_unstable();
        found
    }

    #[test]
    fn axis_parallel_rays_on_shared_faces_reach_every_box_they_touch() {
        let boxes = grid();
        let items = boxes.iter().enumerate().map(|(i, &bounds)| BuildItem::new(bounds, i as u32)).collect();
        let bvh = Bvh::build(items, BuildOptions { traversal_cost: 1.0, max_leaf_size: 2, group: 1 });
        // Along x at y = 2 and z = 3 exactly: on the faces and edges shared by four rows of
        // boxes (direction components exactly zero, origins exactly on slab planes).
        let ray = Ray::new(Vec3A::new(-1.0, 2.0, 3.0), Vec3A::X);
        let touched: Vec<u32> = boxes
            .iter()
            .enumerate()
            .filter(|(_, b)| b.min.y <= 2.0 && b.max.y >= 2.0 && b.min.z <= 3.0 && b.max.z >= 3.0)
            .map(|(i, _)| i as u32)
            .collect();
        assert_eq!(touched.len(), 24);
        let found = visited(&bvh, &ray);
        for item in &touched {
            assert!(found.contains(item), "box {item} missed");
        }
        // Beside the grid, parallel to it: nothing, and no NaN turning into a hit.
        assert!(visited(&bvh, &Ray::new(Vec3A::new(-1.0, 6.5, 3.0), Vec3A::X)).is_empty());
        assert!(visited(&bvh, &Ray::new(Vec3A::new(-1.0, 2.0, -0.5), Vec3A::X)).is_empty());
        // Pointing away from the grid: nothing.
        assert!(visited(&bvh, &Ray::new(Vec3A::new(-1.0, 2.0, 3.0), -Vec3A::X)).is_empty());
    }

    #[test]
    fn a_closest_hit_walk_tests_leaves_nearest_first_and_skips_those_beyond_a_hit() {
        // Eight unit boxes in a row along x, one a leaf, with gaps between them.
        let items = (0..8)
            .map(|i| {
                let corner = Vec3A::new(3.0 * i as f32, 0.0, 0.0);
                BuildItem::new(Bounds3::new(corner, corner + Vec3A::ONE), i)
            })
            .collect();
        let bvh = Bvh::build(items, BuildOptions { traversal_cost: 1.0, max_leaf_size: 1, group: 1 });
        for (origin, direction, nearest) in [(-1.0, 1.0, 0), (30.0, -1.0, 7)] {
            let ray = Ray::new(Vec3A::new(origin, 0.5, 0.5), Vec3A::X * direction);
            let mut tested = Vec::new();
            let mut t_max = f32::INFINITY;
            // Every box is "hit" at its entry: the first one tested lowers t_max below the
            // others' entries, so it must be the nearest and the only one.
            let _ = bvh.traverse(&ray, &mut t_max, true, &mut TraversalStats::default(), &mut |item, t_max| {
                tested.push(item);
                *t_max = t_max.min(
                    ((3.0 * item as f32 - origin) * direction).min((3.0 * item as f32 + 1.0 - origin) * direction),
                );
                ControlFlow::Continue(())
            });
            assert_eq!(tested, vec![nearest], "ray from x = {origin}");
            // Any order will do for every hit: all eight are tested.
            assert_eq!(visited(&bvh, &ray), (0..8).collect::<Vec<u32>>());
        }
    }

    /// The leaves a walk announced for prefetching, and those it visited with whether each
    /// had been announced by then, for a ray along the diagonal of a grid of `side`^3 unit
    /// boxes in leaves of two.
    fn announced_and_visited(side: usize, near_first: bool) -> (Vec<u32>, Vec<(u32, bool)>) {
        let items = (0..side * side * side)
            .map(|i| {
                let corner = Vec3A::new((i % side) as f32, ((i / side) % side) as f32, (i / side / side) as f32);
                BuildItem::new(Bounds3::new(corner, corner + Vec3A::ONE), i as u32)
            })
            .collect();
        let mut bvh = Bvh::build(items, BuildOptions { traversal_cost: 1.0, max_leaf_size: 2, group: 1 });
        bvh.adopt_leaf_order();
        let announced = std::cell::RefCell::new(Vec::new());
        let mut visited = Vec::new();
        let ray = Ray::new(Vec3A::splat(-1.0), Vec3A::new(1.0, 1.1, 1.2).normalize());
        let _ = bvh.traverse_leaves(
            &ray,
            &mut f32::INFINITY.clone(),
            near_first,
            &mut TraversalStats::default(),
            &|first, _count| announced.borrow_mut().push(first),
            &mut |first, _count, _t_max| {
                visited.push((first, announced.borrow().contains(&first)));
                ControlFlow::Continue(())
            },
        );
        (announced.into_inner(), visited)
    }

    #[test]
    fn a_large_tree_announces_each_leaf_before_the_walk_visits_it_and_a_small_one_none() {
        for near_first in [true, false] {
            // 24^3 boxes, 6,912 leaves: well past PREFETCH_MIN_BYTES of nodes.
            let (announced, visited) = announced_and_visited(24, near_first);
            assert!(visited.len() > 20, "{} leaves visited", visited.len());
            assert!(visited.iter().all(|&(_, was_announced)| was_announced), "{visited:?}");
            // Announced are the leaves entered; the closest-hit walk does not visit those
            // beyond a hit, but with no hit here it visits them all, once each.
            assert_eq!(announced.len(), visited.len());
            // 4^3 boxes, 32 leaves: the nodes fit in the caches, and nothing is announced.
            let (announced, visited) = announced_and_visited(4, near_first);
            assert!(announced.is_empty() && !visited.is_empty());
        }
    }
}
