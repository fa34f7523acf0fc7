//! Building the hierarchy: binned surface area heuristic (Wald, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies", IEEE Symposium on Interactive Ray Tracing 2007).
//!
//! At each node, the primitives' centroids are sorted into 16 bins per axis, and the split
//! between bins that minimises `C_trav + (A_left N_left + A_right N_right) / A_node` wins,
//! unless a leaf is cheaper. Subtrees of more than `PARALLEL_THRESHOLD` primitives are built
//! in parallel (rayon::join); the result does not depend on the thread count.

use super::node::BvhNode;
use crate::math::{Bounds3, Vec3A};

const BINS: usize = 16;
const PARALLEL_THRESHOLD: usize = 4096;

/// How a hierarchy trades depth for leaf size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BuildOptions {
    /// Cost of visiting a node, relative to intersecting one primitive.
    pub traversal_cost: f32,
    /// Leaves never hold more than this, even when a split does not pay (at most 65535).
    pub max_leaf_size: usize,
}
/// Below this depth the SAH decides; from it on, splits are at the median, which bounds the
/// depth by `MEDIAN_DEPTH + log2(N) <= 56` for any `u32` count of primitives: within the
/// traversal stack whatever the distribution (exponentially spaced centroids would
/// otherwise make one level per primitive).
pub const MEDIAN_DEPTH: usize = 24;

/// What the builder needs of each primitive.
#[derive(Clone, Copy, Debug)]
pub struct BuildItem {
    pub bounds: Bounds3,
    pub centroid: Vec3A,
    pub index: u32,
}

enum BuildNode {
    Leaf { bounds: Bounds3, items: Vec<u32> },
    Interior { bounds: Bounds3, axis: usize, children: Box<(BuildNode, BuildNode)> },
}

/// Builds the nodes and the primitive order their leaves refer to.
pub fn build(mut items: Vec<BuildItem>, options: BuildOptions) -> (Vec<BvhNode>, Vec<u32>) {
    if items.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let options = BuildOptions { max_leaf_size: options.max_leaf_size.clamp(1, usize::from(u16::MAX)), ..options };
    let tree = build_node(&mut items, 0, &options);
    let mut nodes = Vec::with_capacity(2 * items.len());
    let mut order = Vec::with_capacity(items.len());
    flatten(tree, &mut nodes, &mut order);
    (nodes, order)
}

fn flatten(node: BuildNode, nodes: &mut Vec<BvhNode>, order: &mut Vec<u32>) {
    match node {
        BuildNode::Leaf { bounds, items } => {
            nodes.push(BvhNode::leaf(bounds, order.len() as u32, items.len() as u16));
            order.extend(items);
        }
        BuildNode::Interior { bounds, axis, children } => {
            let here = nodes.len();
            nodes.push(BvhNode::interior(bounds, axis));
            let (first, second) = *children;
            flatten(first, nodes, order);
            let second_index = nodes.len() as u32;
            nodes[here].set_second_child(second_index);
            flatten(second, nodes, order);
        }
    }
}

fn surface_area(bounds: &Bounds3) -> f32 {
    let extent = (bounds.max - bounds.min).max(Vec3A::ZERO);
    2.0 * (extent.x * extent.y + extent.y * extent.z + extent.z * extent.x)
}

fn leaf(items: &[BuildItem], bounds: Bounds3) -> BuildNode {
    BuildNode::Leaf { bounds, items: items.iter().map(|item| item.index).collect() }
}

fn build_node(items: &mut [BuildItem], depth: usize, options: &BuildOptions) -> BuildNode {
    let bounds = items.iter().fold(Bounds3::EMPTY, |bounds, item| bounds.union(item.bounds));
    if items.len() == 1 {
        return leaf(items, bounds);
    }
    let centroid_bounds = items.iter().fold(Bounds3::EMPTY, |bounds, item| bounds.include(item.centroid));
    if depth >= MEDIAN_DEPTH {
        if items.len() <= options.max_leaf_size {
            return leaf(items, bounds);
        }
        let axis = (centroid_bounds.max - centroid_bounds.min).max_position();
        let middle = items.len() / 2;
        items.select_nth_unstable_by(middle, |a, b| a.centroid[axis].total_cmp(&b.centroid[axis]));
        return interior(items, bounds, axis, middle, depth, options);
    }
    let split = best_split(items, &bounds, &centroid_bounds, options.traversal_cost);
    let (axis, middle) = match split {
        Some(Split { cost, axis, bin }) => {
            let leaf_cost = items.len() as f32;
            if cost >= leaf_cost && items.len() <= options.max_leaf_size {
                return leaf(items, bounds);
            }
            let middle = partition(items, |item| bin_of(item.centroid, &centroid_bounds, axis) <= bin);
            (axis, middle)
        }
        // Every centroid in one place: no plane separates them.
        None if items.len() <= options.max_leaf_size => return leaf(items, bounds),
        None => (0, items.len() / 2),
    };
    interior(items, bounds, axis, middle, depth, options)
}

fn interior(
    items: &mut [BuildItem],
    bounds: Bounds3,
    axis: usize,
    middle: usize,
    depth: usize,
    options: &BuildOptions,
) -> BuildNode {
    let (left, right) = items.split_at_mut(middle);
    let (first, second) = if left.len() + right.len() > PARALLEL_THRESHOLD {
        rayon::join(|| build_node(left, depth + 1, options), || build_node(right, depth + 1, options))
    } else {
        (build_node(left, depth + 1, options), build_node(right, depth + 1, options))
    };
    BuildNode::Interior { bounds, axis, children: Box::new((first, second)) }
}

struct Split {
    cost: f32,
    axis: usize,
    /// Bins `0..=bin` go to the first child.
    bin: usize,
}

#[inline]
fn bin_of(centroid: Vec3A, centroid_bounds: &Bounds3, axis: usize) -> usize {
    let extent = centroid_bounds.max[axis] - centroid_bounds.min[axis];
    let relative = (centroid[axis] - centroid_bounds.min[axis]) / extent;
    ((relative * BINS as f32) as usize).min(BINS - 1)
}

fn best_split(items: &[BuildItem], bounds: &Bounds3, centroid_bounds: &Bounds3, traversal_cost: f32) -> Option<Split> {
    let parent_area = surface_area(bounds);
    let mut best: Option<Split> = None;
    for axis in 0..3 {
        if centroid_bounds.max[axis] <= centroid_bounds.min[axis] {
            continue;
        }
        let mut bin_bounds = [Bounds3::EMPTY; BINS];
        let mut bin_counts = [0usize; BINS];
        for item in items {
            let bin = bin_of(item.centroid, centroid_bounds, axis);
            bin_bounds[bin] = bin_bounds[bin].union(item.bounds);
            bin_counts[bin] += 1;
        }
        // Sweep from the right: the area and count of everything right of each split.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0usize; BINS];
        let (mut accumulated, mut count) = (Bounds3::EMPTY, 0);
        for bin in (1..BINS).rev() {
            accumulated = accumulated.union(bin_bounds[bin]);
            count += bin_counts[bin];
            right_area[bin] = surface_area(&accumulated);
            right_count[bin] = count;
        }
        let (mut accumulated, mut count) = (Bounds3::EMPTY, 0);
        for bin in 0..BINS - 1 {
            accumulated = accumulated.union(bin_bounds[bin]);
            count += bin_counts[bin];
            if count == 0 || right_count[bin + 1] == 0 {
                continue;
            }
            let cost = traversal_cost
                + (surface_area(&accumulated) * count as f32 + right_area[bin + 1] * right_count[bin + 1] as f32)
                    / parent_area.max(f32::MIN_POSITIVE);
            if best.as_ref().is_none_or(|best| cost < best.cost) {
                best = Some(Split { cost, axis, bin });
            }
        }
    }
    best
}

/// Moves the items that satisfy `goes_first` to the front; returns how many there are.
fn partition(items: &mut [BuildItem], goes_first: impl Fn(&BuildItem) -> bool) -> usize {
    let mut first = 0;
    for index in 0..items.len() {
        if goes_first(&items[index]) {
            items.swap(first, index);
            first += 1;
        }
    }
    first
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth(nodes: &[BvhNode], index: usize) -> usize {
        let node = &nodes[index];
        if node.is_leaf() { 1 } else { 1 + depth(nodes, index + 1).max(depth(nodes, node.offset() as usize)) }
    }

    #[test]
    fn exponentially_spaced_primitives_still_give_a_shallow_tree() {
        // Centroids at 2^-k: every SAH split cuts off one primitive, so without the median
        // fallback the tree would be 120 deep.
        let items: Vec<BuildItem> = (0..120)
            .map(|k| {
                let x = 0.5f32.powi(k);
                let bounds = Bounds3::new(Vec3A::splat(x), Vec3A::splat(x * 1.0001));
                BuildItem { bounds, centroid: Vec3A::splat(x), index: k as u32 }
            })
            .collect();
        let (nodes, order) = build(items, BuildOptions { traversal_cost: 1.0, max_leaf_size: 8 });
        assert_eq!(order.len(), 120);
        let mut sorted = order.clone();
        sorted.sort();
        assert_eq!(sorted, (0..120).collect::<Vec<u32>>());
        assert!(depth(&nodes, 0) <= MEDIAN_DEPTH + 8, "depth {}", depth(&nodes, 0));
    }
}
