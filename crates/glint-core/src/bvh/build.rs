//! Building the hierarchy: binned surface area heuristic (Wald, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies", IEEE Symposium on Interactive Ray Tracing 2007).
//!
//! At each node, the items' centroids are sorted into 16 bins per axis, and the split
//! between bins that minimises `C_trav + (A_left C(N_left) + A_right C(N_right)) / A_node` wins,
//! unless a leaf, `C(N)`, is cheaper. `C(N)` counts the tests a leaf of `N` items costs:
//! `N` where items are tested one at a time, `ceil(N / 4)` where a leaf's items are tested
//! four at once (a mesh's triangle blocks), as Embree's SAH builders count leaves in blocks
//! of its four-triangle leaf primitives (their `logBlockSize` setting).
//!
//! Each node costs two passes over its items: one bins them on all three axes at once, the
//! other partitions them and gathers both children's bounds and centroid bounds on the way,
//! so no child pass is spent on bounds. Subtrees of more than
//! `PARALLEL_THRESHOLD` items are built in parallel (rayon::join); the result does not
//! depend on the thread count.

use super::node::BvhNode;
use crate::math::{Bounds3, Vec3A};
use glam::Vec4;

/// Bins per axis for large nodes; small nodes use fewer (one per item, at least 4), since
/// 16 bins for 6 items cost more to clear and sweep than they can gain.
const BINS: usize = 16;
const MIN_BINS: usize = 4;
const PARALLEL_THRESHOLD: usize = 4096;
/// Below this depth the SAH decides; from it on, splits are at the median, which bounds the
/// depth by `MEDIAN_DEPTH + log2(N) <= 56` for any `u32` count of items: within the
/// traversal stack whatever the distribution (exponentially spaced centroids would
/// otherwise make one level per item).
pub const MEDIAN_DEPTH: usize = 24;

/// How a hierarchy trades depth for leaf size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BuildOptions {
    /// Cost of visiting a node, relative to intersecting one item.
    pub traversal_cost: f32,
    /// Leaves never hold more than this, even when a split does not pay (at most 65535).
    pub max_leaf_size: usize,
    /// Items a leaf tests at once: a leaf of `n` items costs `ceil(n / group)` tests, and
    /// its first item sits at a multiple of `group` in the item order, which is padded with
    /// [`PADDING`] in between (so a leaf of four triangles is one block, not two halves).
    /// 1 for items tested one at a time.
    pub group: usize,
}

/// An item slot that holds no item: the padding before a leaf that starts a group.
pub const PADDING: u32 = u32::MAX;

impl BuildOptions {
    /// The tests a leaf of `items` costs.
    #[inline]
    fn leaf_cost(&self, items: usize) -> f32 {
        items.div_ceil(self.group) as f32
    }
}

/// What the builder needs of each item: its bounds (the centroid is their centre) and its
/// index. The index rides in the fourth lane of the minimum, as Embree's `PrimRef` keeps its
/// ids: 32 bytes an item, not 48, and the build's passes over a large mesh's items are bound
/// by memory.
#[derive(Clone, Copy, Debug)]
pub struct BuildItem {
    min_and_index: Vec4,
    max: Vec3A,
}

impl BuildItem {
    #[inline]
    pub fn new(bounds: Bounds3, index: u32) -> Self {
        Self { min_and_index: bounds.min.extend(f32::from_bits(index)), max: bounds.max }
    }

    #[inline]
    pub fn bounds(&self) -> Bounds3 {
        // The index lane is a `Vec3A`'s unused fourth lane: no operation reads it.
        Bounds3 { min: Vec3A::from_vec4(self.min_and_index), max: self.max }
    }

    #[inline]
    pub fn index(&self) -> u32 {
        self.min_and_index.w.to_bits()
    }

    #[inline]
    fn centroid(&self) -> Vec3A {
        (Vec3A::from_vec4(self.min_and_index) + self.max) * 0.5
    }
}

/// The top of the tree while it is built in parallel; below the parallel levels, subtrees
/// are built straight into node arrays (`Chunk`). Second-child offsets are relative to their
/// node, so a chunk keeps its meaning wherever it lands in the final array.
enum BuildNode {
    Chunk(Vec<BvhNode>),
    Interior { bounds: Bounds3, axis: usize, children: Box<(BuildNode, BuildNode)> },
}

/// A set of items with their bounds and their centroids' bounds.
#[derive(Clone, Copy)]
struct Extent {
    bounds: Bounds3,
    centroids: Bounds3,
}

impl Extent {
    const EMPTY: Self = Self { bounds: Bounds3::EMPTY, centroids: Bounds3::EMPTY };

    #[inline]
    fn include(&mut self, item: &BuildItem) {
        self.bounds = self.bounds.union(item.bounds());
        self.centroids = self.centroids.include(item.centroid());
    }

    fn of(items: &[BuildItem]) -> Self {
        let mut extent = Self::EMPTY;
        for item in items {
            extent.include(item);
        }
        extent
    }
}

/// Builds the nodes and the item order their leaves refer to. Leaves are ranges of the
/// items as the build leaves them partitioned, so the order is read off at the end.
pub fn build(mut items: Vec<BuildItem>, options: BuildOptions) -> (Vec<BvhNode>, Vec<u32>) {
    if items.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let options = BuildOptions {
        max_leaf_size: options.max_leaf_size.clamp(1, usize::from(u16::MAX)),
        group: options.group.max(1),
        ..options
    };
    let extent = Extent::of(&items);
    let tree = build_top(&mut items, 0, extent, 0, &options);
    let mut nodes = Vec::with_capacity(2 * items.len() / options.max_leaf_size.max(1) + 1);
    flatten(tree, &mut nodes);
    let order = if options.group == 1 {
        items.iter().map(BuildItem::index).collect()
    } else {
        grouped_order(&mut nodes, &items, options.group)
    };
    (nodes, order)
}

/// The item order with every leaf moved to start at a multiple of `group`, [`PADDING`] in
/// the gaps, and the leaves' first slots changed to match. Leaves lie in depth-first order
/// with increasing, disjoint item ranges, so one pass moves them all.
fn grouped_order(nodes: &mut [BvhNode], items: &[BuildItem], group: usize) -> Vec<u32> {
    let mut order = Vec::with_capacity(items.len() + items.len() / 2);
    for node in nodes.iter_mut().filter(|node| node.is_leaf()) {
        let first = order.len().next_multiple_of(group);
        order.resize(first, PADDING);
        let items = &items[node.offset() as usize..(node.offset() + node.count()) as usize];
        order.extend(items.iter().map(BuildItem::index));
        node.set_first_item(first as u32);
    }
    order
}

fn flatten(node: BuildNode, nodes: &mut Vec<BvhNode>) {
    match node {
        BuildNode::Chunk(chunk) => nodes.extend(chunk),
        BuildNode::Interior { bounds, axis, children } => {
            let here = nodes.len();
            nodes.push(BvhNode::interior(bounds, axis));
            let (first, second) = *children;
            flatten(first, nodes);
            let offset = (nodes.len() - here) as u32;
            nodes[here].set_second_child(offset);
            flatten(second, nodes);
        }
    }
}

#[inline]
fn surface_area(bounds: &Bounds3) -> f32 {
    let extent = (bounds.max - bounds.min).max(Vec3A::ZERO);
    2.0 * (extent.x * extent.y + extent.y * extent.z + extent.z * extent.x)
}

/// Maps centroids to bins along each axis of a node's centroid bounds.
struct Binning {
    origin: Vec3A,
    /// `count / extent` per axis; zero on an axis where all centroids coincide.
    scale: Vec3A,
    count: usize,
}

impl Binning {
    fn new(centroids: &Bounds3, items: usize) -> Self {
        let count = items.clamp(MIN_BINS, BINS);
        let extent = centroids.max - centroids.min;
        let scale = Vec3A::select(extent.cmpgt(Vec3A::ZERO), Vec3A::splat(count as f32) / extent, Vec3A::ZERO);
        Self { origin: centroids.min, scale, count }
    }

    /// The bin of `centroid` on every axis.
    #[inline]
    fn bins(&self, centroid: Vec3A) -> [usize; 3] {
        let relative = ((centroid - self.origin) * self.scale).to_array();
        relative.map(|x| (x as usize).min(self.count - 1))
    }
}

/// How a node's items are split: a leaf, or an axis and how many go to the first child
/// with both children's extents.
enum Decision {
    Leaf,
    Split { axis: usize, middle: usize, extents: [Extent; 2] },
}

fn decide(items: &mut [BuildItem], extent: &Extent, depth: usize, options: &BuildOptions) -> Decision {
    let Extent { bounds, centroids } = *extent;
    if items.len() == 1 {
        return Decision::Leaf;
    }
    if depth >= MEDIAN_DEPTH {
        if items.len() <= options.max_leaf_size {
            return Decision::Leaf;
        }
        let axis = (centroids.max - centroids.min).max_position();
        let middle = items.len() / 2;
        items.select_nth_unstable_by(middle, |a, b| a.centroid()[axis].total_cmp(&b.centroid()[axis]));
        let (left, right) = items.split_at(middle);
        return Decision::Split { axis, middle, extents: [Extent::of(left), Extent::of(right)] };
    }
    let binning = Binning::new(&centroids, items.len());
    match best_split(items, &bounds, &binning, options) {
        Some(Split { cost, .. }) if cost >= options.leaf_cost(items.len()) && items.len() <= options.max_leaf_size => {
            Decision::Leaf
        }
        Some(Split { axis, bin, .. }) => {
            let (middle, extents) = partition(items, |item| binning.bins(item.centroid())[axis] <= bin);
            Decision::Split { axis, middle, extents }
        }
        // Every centroid in one place: no plane separates them.
        None if items.len() <= options.max_leaf_size => Decision::Leaf,
        None => {
            let middle = items.len() / 2;
            let (left, right) = items.split_at(middle);
            Decision::Split { axis: 0, middle, extents: [Extent::of(left), Extent::of(right)] }
        }
    }
}

/// The parallel top of the tree. `offset` is where `items` starts in the whole item list.
fn build_top(
    items: &mut [BuildItem],
    offset: usize,
    extent: Extent,
    depth: usize,
    options: &BuildOptions,
) -> BuildNode {
    if items.len() <= PARALLEL_THRESHOLD {
        let mut chunk = Vec::with_capacity(2 * items.len() / options.max_leaf_size + 1);
        build_into(items, offset, extent, depth, options, &mut chunk);
        return BuildNode::Chunk(chunk);
    }
    match decide(items, &extent, depth, options) {
        Decision::Leaf => BuildNode::Chunk(vec![BvhNode::leaf(extent.bounds, offset as u32, items.len() as u16)]),
        Decision::Split { axis, middle, extents: [left_extent, right_extent] } => {
            let (left, right) = items.split_at_mut(middle);
            let (first, second) = rayon::join(
                || build_top(left, offset, left_extent, depth + 1, options),
                || build_top(right, offset + middle, right_extent, depth + 1, options),
            );
            BuildNode::Interior { bounds: extent.bounds, axis, children: Box::new((first, second)) }
        }
    }
}

/// A subtree built sequentially, depth first, onto the end of `nodes`.
fn build_into(
    items: &mut [BuildItem],
    offset: usize,
    extent: Extent,
    depth: usize,
    options: &BuildOptions,
    nodes: &mut Vec<BvhNode>,
) {
    match decide(items, &extent, depth, options) {
        Decision::Leaf => nodes.push(BvhNode::leaf(extent.bounds, offset as u32, items.len() as u16)),
        Decision::Split { axis, middle, extents: [left_extent, right_extent] } => {
            let here = nodes.len();
            nodes.push(BvhNode::interior(extent.bounds, axis));
            let (left, right) = items.split_at_mut(middle);
            build_into(left, offset, left_extent, depth + 1, options, nodes);
            let second = (nodes.len() - here) as u32;
            nodes[here].set_second_child(second);
            build_into(right, offset + middle, right_extent, depth + 1, options, nodes);
        }
    }
}

struct Split {
    cost: f32,
    axis: usize,
    /// Bins `0..=bin` go to the first child.
    bin: usize,
}

/// The cheapest split over all three axes, from one pass that bins every item on each.
fn best_split(items: &[BuildItem], bounds: &Bounds3, binning: &Binning, options: &BuildOptions) -> Option<Split> {
    let bins = binning.count;
    let mut bin_bounds = [[Bounds3::EMPTY; BINS]; 3];
    let mut bin_counts = [[0u32; BINS]; 3];
    for item in items {
        let bin = binning.bins(item.centroid());
        for axis in 0..3 {
            bin_bounds[axis][bin[axis]] = bin_bounds[axis][bin[axis]].union(item.bounds());
            bin_counts[axis][bin[axis]] += 1;
        }
    }
    let parent_area = surface_area(bounds).max(f32::MIN_POSITIVE);
    let mut best: Option<Split> = None;
    for axis in 0..3 {
        if binning.scale[axis] == 0.0 {
            continue;
        }
        let (bin_bounds, bin_counts) = (&bin_bounds[axis], &bin_counts[axis]);
        // Sweep from the right: the area and count of everything right of each split.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0u32; BINS];
        let (mut accumulated, mut count) = (Bounds3::EMPTY, 0);
        for bin in (1..bins).rev() {
            accumulated = accumulated.union(bin_bounds[bin]);
            count += bin_counts[bin];
            right_area[bin] = surface_area(&accumulated);
            right_count[bin] = count;
        }
        let (mut accumulated, mut count) = (Bounds3::EMPTY, 0);
        for bin in 0..bins - 1 {
            accumulated = accumulated.union(bin_bounds[bin]);
            count += bin_counts[bin];
            if count == 0 || right_count[bin + 1] == 0 {
                continue;
            }
            let (left_cost, right_cost) =
                (options.leaf_cost(count as usize), options.leaf_cost(right_count[bin + 1] as usize));
            let cost = options.traversal_cost
                + (surface_area(&accumulated) * left_cost + right_area[bin + 1] * right_cost) / parent_area;
            if best.as_ref().is_none_or(|best| cost < best.cost) {
                best = Some(Split { cost, axis, bin });
            }
        }
    }
    best
}

/// Moves the items that satisfy `goes_first` to the front, gathering both sides' extents;
/// returns how many go first.
fn partition(items: &mut [BuildItem], goes_first: impl Fn(&BuildItem) -> bool) -> (usize, [Extent; 2]) {
    let mut first = 0;
    let (mut left, mut right) = (Extent::EMPTY, Extent::EMPTY);
    for index in 0..items.len() {
        if goes_first(&items[index]) {
            left.include(&items[index]);
            items.swap(first, index);
            first += 1;
        } else {
            right.include(&items[index]);
        }
    }
    (first, [left, right])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth(nodes: &[BvhNode], index: usize) -> usize {
        let node = &nodes[index];
        if node.is_leaf() { 1 } else { 1 + depth(nodes, index + 1).max(depth(nodes, index + node.offset() as usize)) }
    }

    #[test]
    fn an_item_keeps_its_bounds_and_any_index_bit_for_bit() {
        let bounds = Bounds3::new(Vec3A::new(-1.5, 0.0, 2.0), Vec3A::new(3.0, 0.25, 2.5));
        // Indices whose bits are NaNs (quiet and signalling), infinities and negative zero.
        for index in [0, 1, 871_413, 0x7f80_0000, 0x7f80_0001, 0x7fc0_0000, 0x8000_0000, 0xffbf_ffff, u32::MAX] {
            let item = BuildItem::new(bounds, index);
            assert_eq!(item.index(), index);
            assert_eq!(item.bounds(), bounds);
            assert_eq!(item.centroid(), Vec3A::new(0.75, 0.125, 2.25));
            assert_eq!(std::mem::size_of_val(&item), 32);
        }
    }

    #[test]
    fn exponentially_spaced_primitives_still_give_a_shallow_tree() {
        // Centroids at 2^-k: every SAH split cuts off one primitive, so without the median
        // fallback the tree would be 120 deep.
        let items: Vec<BuildItem> = (0..120)
            .map(|k| {
                let x = 0.5f32.powi(k);
                let bounds = Bounds3::new(Vec3A::splat(x), Vec3A::splat(x * 1.0001));
                BuildItem::new(bounds, k as u32)
            })
            .collect();
        let (nodes, order) = build(items, BuildOptions { traversal_cost: 1.0, max_leaf_size: 8, group: 1 });
        assert_eq!(order.len(), 120);
        let mut sorted = order.clone();
        sorted.sort();
        assert_eq!(sorted, (0..120).collect::<Vec<u32>>());
        assert!(depth(&nodes, 0) <= MEDIAN_DEPTH + 8, "depth {}", depth(&nodes, 0));
    }

    /// Items scattered over a box, a few to a cluster, so leaves of every size arise.
    fn scattered(count: u32) -> Vec<BuildItem> {
        (0..count)
            .map(|i| {
                let corner = Vec3A::new((i * 37 % 101) as f32, (i * 53 % 89) as f32 * 0.5, (i % 7) as f32 * 3.0);
                BuildItem::new(Bounds3::new(corner, corner + Vec3A::splat(0.7)), i)
            })
            .collect()
    }

    #[test]
    fn grouped_leaves_start_on_a_group_and_hold_every_item_once() {
        let options = BuildOptions { traversal_cost: 2.0, max_leaf_size: 12, group: 4 };
        let (nodes, order) = build(scattered(1000), options);
        let leaves: Vec<&BvhNode> = nodes.iter().filter(|node| node.is_leaf()).collect();
        let mut seen = vec![false; 1000];
        let mut slots_in_leaves = 0;
        for leaf in &leaves {
            assert_eq!(leaf.offset() % 4, 0, "a leaf starts mid-block");
            assert!(leaf.count() as usize <= options.max_leaf_size);
            for &index in &order[leaf.offset() as usize..(leaf.offset() + leaf.count()) as usize] {
                assert_ne!(index, PADDING, "padding inside a leaf");
                assert!(!std::mem::replace(&mut seen[index as usize], true), "item {index} twice");
            }
            slots_in_leaves += leaf.count() as usize;
        }
        assert!(seen.iter().all(|&s| s), "an item in no leaf");
        // Everything outside the leaves is padding, and less than a block before each leaf.
        assert_eq!(order.iter().filter(|&&i| i == PADDING).count(), order.len() - slots_in_leaves);
        assert!(order.len() < slots_in_leaves + 3 * leaves.len() + 1);
        // Counted in blocks, a leaf of four costs what a leaf of one does: most leaves are
        // whole blocks (with items one at a time the same items give leaves of any size).
        let full = leaves.iter().filter(|leaf| leaf.count() % 4 == 0).count();
        assert!(full * 2 > leaves.len(), "{full} of {} leaves are whole blocks", leaves.len());
        let (ungrouped, _) = build(scattered(1000), BuildOptions { group: 1, ..options });
        let ungrouped_full = ungrouped.iter().filter(|node| node.is_leaf() && node.count() % 4 == 0).count();
        assert!(full > 2 * ungrouped_full, "{full} whole-block leaves grouped, {ungrouped_full} not");
    }
}
