//! The hierarchy as traversal reads it: four children per node, or eight in a build for
//! AVX ([`WIDTH`]), their boxes tested at once.
//!
//! The binned SAH builder makes a binary tree (32-byte [`BvhNode`]s); it is then collapsed
//! into a 4-wide tree, each node pulling up its children's children by surface area until
//! it has four (the collapse of Wald et al., "Getting rid of packets", IEEE RT 2008, as in
//! Embree's BVH4). A node stores its children's boxes as structure of arrays, so one SIMD
//! slab test covers all four, and the tree has half the levels: for incoherent rays, which
//! pay a cache miss per level, that is what counts.

use super::TraversalCounter;
use super::node::BvhNode;
use crate::math::float::SLAB_FAR_WIDENING;
use crate::math::{Bounds3, Ray, Vec3A};
use arrayvec::ArrayVec;
use std::ops::ControlFlow;

#[cfg(feature = "packets")]
mod packet;

#[cfg(feature = "packets")]
pub use packet::{PACKET_RAYS, PacketLimits, PacketMask, RayPacket, for_each_ray};

/// Children per node: four in the portable build (SSE2 on x86-64, NEON on aarch64), eight
/// where the build targets a CPU with AVX (`RUSTFLAGS="-C target-cpu=x86-64-v3"`, see
/// docs/performance.md), whose 256-bit registers test all eight in one slab test. Eight as
/// two vectors of four measured worse overall, and eight in one AVX vector better for
/// every kind of ray (docs/performance.md, "What issue 6 changed").
#[cfg(not(target_feature = "avx"))]
pub const WIDTH: usize = 4;
#[cfg(target_feature = "avx")]
pub const WIDTH: usize = 8;

/// A node's coordinates along one axis, one lane a child: a vector of the `wide` crate,
/// whose operations are SSE's or AVX's instructions as the build's target allows.
#[cfg(not(target_feature = "avx"))]
type Lanes = ::wide::f32x4;
#[cfg(target_feature = "avx")]
type Lanes = ::wide::f32x8;

/// A node of the wide tree: two cache lines (128 bytes) for every four children.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct WideNode {
    min_x: Lanes,
    min_y: Lanes,
    min_z: Lanes,
    max_x: Lanes,
    max_y: Lanes,
    max_z: Lanes,
    /// Interior child: its node index. Leaf child: its first item slot.
    child: [u32; WIDTH],
    /// Leaf child: how many items; interior child: 0.
    count: [u16; WIDTH],
    /// Which lanes hold a child.
    occupied: u8,
    /// Which lanes hold a leaf child (`count > 0`).
    leaves: u8,
}

const _: () = assert!((WIDTH == 4 || WIDTH == 8) && std::mem::size_of::<WideNode>() == 32 * WIDTH);

/// Room for the pending children of one root-to-leaf path: at most `WIDTH - 1` per level,
/// and the wide tree is no deeper than the binary one (`MEDIAN_DEPTH + 32` levels). The stack
/// is not cleared for each ray (see [`WideTree::walk`]), so a small tree pays nothing for its
/// size.
const STACK_DEPTH: usize = (WIDTH - 1) * (super::build::MEDIAN_DEPTH + 32) + 1;

/// The smallest tree whose walks prefetch: 512 nodes, about 1,500 leaves. Below it the
/// nodes stay in the caches, and the prefetches only add instructions (docs/performance.md,
/// the row on prefetching).
const PREFETCH_MIN_BYTES: usize = 64 * 1024;

impl WideNode {
    fn empty() -> Self {
        Self {
            min_x: Lanes::ZERO,
            min_y: Lanes::ZERO,
            min_z: Lanes::ZERO,
            max_x: Lanes::ZERO,
            max_y: Lanes::ZERO,
            max_z: Lanes::ZERO,
            child: [0; WIDTH],
            count: [0; WIDTH],
            occupied: 0,
            leaves: 0,
        }
    }

    fn set(&mut self, lane: usize, bounds: Bounds3, child: u32, count: u16) {
        self.min_x.as_mut_array()[lane] = bounds.min.x;
        self.min_y.as_mut_array()[lane] = bounds.min.y;
        self.min_z.as_mut_array()[lane] = bounds.min.z;
        self.max_x.as_mut_array()[lane] = bounds.max.x;
        self.max_y.as_mut_array()[lane] = bounds.max.y;
        self.max_z.as_mut_array()[lane] = bounds.max.z;
        self.child[lane] = child;
        self.count[lane] = count;
        self.occupied |= 1 << lane;
        if count > 0 {
            self.leaves |= 1 << lane;
        }
    }

    /// Starts loading the node into the cache: the fields that begin each of its 64-byte
    /// lines (two for four children, four for eight).
    #[inline(always)]
    fn prefetch(&self) {
        fn line<T>(field: &T) {
            prefetch_index::prefetch_index(std::slice::from_ref(field), 0);
        }
        line(&self.min_x);
        line(&self.max_y);
        if WIDTH == 8 {
            line(&self.min_z);
            line(&self.child);
        }
    }

    /// Lane `lane` as a pending child, entered at `entry`.
    #[inline]
    fn pending(&self, lane: usize, entry: f32) -> Pending {
        Pending { index: self.child[lane], count: u32::from(self.count[lane]), entry }
    }

    fn bounds(&self) -> Bounds3 {
        (0..WIDTH).filter(|lane| self.occupied & (1 << lane) != 0).fold(Bounds3::EMPTY, |bounds, lane| {
            let lane_of = |lanes: &Lanes| lanes.as_array()[lane];
            bounds.union(Bounds3 {
                min: Vec3A::new(lane_of(&self.min_x), lane_of(&self.min_y), lane_of(&self.min_z)),
                max: Vec3A::new(lane_of(&self.max_x), lane_of(&self.max_y), lane_of(&self.max_z)),
            })
        })
    }

    /// The slab test of all the children, four at a time: a bit per child the ray enters in
    /// `(0, t_max)`, and the entry distances.
    ///
    /// With `PARALLEL`, the ray has a direction component that is exactly zero and its
    /// reciprocal is infinite: a slab plane through the origin then gives `0 * inf`, NaN,
    /// which is opened to the whole line (pbrt-v4, section 6.1.2), so a box the ray only
    /// touches along a face or an edge is still entered. Without, no NaN can arise.
    #[inline]
    fn hit_by<const PARALLEL: bool>(&self, ray: &WideRay, t_max: f32) -> (u32, [f32; WIDTH]) {
        let slab = |min: Lanes, max: Lanes, origin: Lanes, inverse: Lanes| {
            let (t0, t1) = ((min - origin) * inverse, (max - origin) * inverse);
            if PARALLEL {
                (
                    t0.is_nan().select(Lanes::splat(f32::NEG_INFINITY), t0),
                    t1.is_nan().select(Lanes::splat(f32::INFINITY), t1),
                )
            } else {
                (t0, t1)
            }
        };
        // `fast_min` and `fast_max` are SSE's `minps` and `maxps` (AVX's with 8 lanes).
        let (tx0, tx1) = slab(self.min_x, self.max_x, ray.origin_x, ray.inverse_x);
        let (ty0, ty1) = slab(self.min_y, self.max_y, ray.origin_y, ray.inverse_y);
        let (tz0, tz1) = slab(self.min_z, self.max_z, ray.origin_z, ray.inverse_z);
        let near = tx0.fast_min(tx1).fast_max(ty0.fast_min(ty1)).fast_max(tz0.fast_min(tz1)).fast_max(Lanes::ZERO);
        let far =
            tx0.fast_max(tx1).fast_min(ty0.fast_max(ty1)).fast_min(tz0.fast_max(tz1)) * Lanes::splat(SLAB_FAR_WIDENING);
        let hits = near.simd_le(far.fast_min(Lanes::splat(t_max))).to_bitmask();
        // An array, not a vector: the walk indexes it by a run-time lane, which on a vector
        // is a jump table, an indirect branch the predictor misses about once a node.
        (hits & u32::from(self.occupied), near.to_array())
    }
}

/// A ray prepared for the slab test of a node's children, four lanes at a time.
#[derive(Clone, Copy, Debug)]
struct WideRay {
    origin_x: Lanes,
    origin_y: Lanes,
    origin_z: Lanes,
    inverse_x: Lanes,
    inverse_y: Lanes,
    inverse_z: Lanes,
    /// Some direction component is exactly zero (its reciprocal is infinite).
    parallel: bool,
}

impl WideRay {
    #[inline]
    fn new(ray: &Ray) -> Self {
        let d = ray.direction;
        // One vector division for the three reciprocals: each lane rounds as `1.0 / d.x` does.
        let inverse = d.recip();
        Self {
            origin_x: Lanes::splat(ray.origin.x),
            origin_y: Lanes::splat(ray.origin.y),
            origin_z: Lanes::splat(ray.origin.z),
            inverse_x: Lanes::splat(inverse.x),
            inverse_y: Lanes::splat(inverse.y),
            inverse_z: Lanes::splat(inverse.z),
            parallel: d.cmpeq(Vec3A::ZERO).any(),
        }
    }
}

/// A child waiting to be visited: a node (`count` 0) or a leaf's item slots
/// `index..index + count`, and the distance at which the ray enters its box.
#[derive(Clone, Copy, Debug)]
struct Pending {
    index: u32,
    count: u32,
    entry: f32,
}

/// The wide tree.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WideTree {
    nodes: Vec<WideNode>,
    /// Levels from the root to the deepest node.
    levels: usize,
    /// Whether a walk prefetches the children it enters: only a tree too large for the
    /// caches ([`PREFETCH_MIN_BYTES`]) gains by it.
    prefetches: bool,
}

impl WideTree {
    /// Collapses a binary tree (depth first, relative second-child offsets).
    ///
    /// A node's interior children are stored next to each other, so the siblings a ray
    /// visits after the nearest child are close in memory.
    pub fn collapse(binary: &[BvhNode]) -> Self {
        let mut tree = Self { nodes: Vec::with_capacity(binary.len() / 3 + 1), levels: 0, prefetches: false };
        if let Some(root) = binary.first() {
            tree.nodes.push(WideNode::empty());
            if root.is_leaf() {
                tree.nodes[0].set(0, root.bounds(), root.offset(), root.count() as u16);
                tree.levels = 1;
            } else {
                tree.fill(binary, 0, 0, 1);
            }
        }
        tree.prefetches = tree.memory_bytes() >= PREFETCH_MIN_BYTES;
        tree
    }

    /// Fills wide node `here` from binary interior node `index` at `level`, its interior
    /// children in consecutive new nodes.
    fn fill(&mut self, binary: &[BvhNode], index: usize, here: usize, level: usize) {
        self.levels = self.levels.max(level);
        let children = |i: usize| [i + 1, i + binary[i].offset() as usize];
        let mut lanes: Vec<usize> = children(index).to_vec();
        // Pull up the grandchildren of the largest interior child until there are WIDTH.
        while lanes.len() < WIDTH {
            let largest = lanes
                .iter()
                .enumerate()
                .filter(|(_, child)| !binary[**child].is_leaf())
                .max_by(|a, b| area(&binary[*a.1]).total_cmp(&area(&binary[*b.1])))
                .map(|(lane, _)| lane);
            let Some(lane) = largest else { break };
            let opened = lanes.remove(lane);
            lanes.extend(children(opened));
        }
        let mut interior = Vec::with_capacity(WIDTH);
        for (lane, &child) in lanes.iter().enumerate() {
            let node = &binary[child];
            if node.is_leaf() {
                self.nodes[here].set(lane, node.bounds(), node.offset(), node.count() as u16);
            } else {
                let slot = self.nodes.len();
                self.nodes.push(WideNode::empty());
                self.nodes[here].set(lane, node.bounds(), slot as u32, 0);
                interior.push((child, slot));
            }
        }
        for (child, slot) in interior {
            self.fill(binary, child, slot, level + 1);
        }
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Levels from the root to the deepest node.
    pub fn levels(&self) -> usize {
        self.levels
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn bounds(&self) -> Bounds3 {
        self.nodes.first().map_or(Bounds3::EMPTY, WideNode::bounds)
    }

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<WideNode>()
    }

    /// Leaf counts, for statistics: `(leaves, items)`.
    pub fn leaf_statistics(&self) -> (usize, usize) {
        self.nodes.iter().fold((0, 0), |(leaves, items), node| {
            let leaf_lanes = (0..WIDTH).filter(|lane| node.leaves & (1 << lane) != 0);
            leaf_lanes.fold((leaves, items), |(l, i), lane| (l + 1, i + usize::from(node.count[lane])))
        })
    }

    /// Visits the item slots of every leaf the ray enters before `t_max`, which `visit`
    /// may lower. With `near_first`, children are visited nearest entry first and pending
    /// ones beyond the current `t_max` are skipped.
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
        self.traverse_leaves(
            ray,
            t_max,
            near_first,
            stats,
            &|_, _| {},
            &mut |first: u32, count: u32, t_max: &mut f32| {
                (first..first + count).try_for_each(|slot| visit(slot, t_max))
            },
        )
    }

    /// [`WideTree::traverse`] a leaf at a time: `visit(first, count, t_max)` gets the leaf's
    /// slots `first..first + count`, so it can test several items at once. A leaf the ray
    /// enters is announced to `prefetch_leaf(first, count)` when its box is tested, before
    /// it is visited, so the items can start loading into the cache.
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
        if self.nodes.is_empty() {
            return ControlFlow::Continue(());
        }
        let wide = WideRay::new(ray);
        // Rays parallel to an axis are rare (but every shadow feeler of a sun straight
        // overhead is one): they take the NaN-safe slab test, the rest the plain one. The
        // order is a constant of the walk too, so an any-hit walk carries no sorting code.
        match (wide.parallel, near_first) {
            (true, true) => self.walk::<true, true, C, P, F>(&wide, t_max, stats, prefetch_leaf, visit),
            (true, false) => self.walk::<true, false, C, P, F>(&wide, t_max, stats, prefetch_leaf, visit),
            (false, true) => self.walk::<false, true, C, P, F>(&wide, t_max, stats, prefetch_leaf, visit),
            (false, false) => self.walk::<false, false, C, P, F>(&wide, t_max, stats, prefetch_leaf, visit),
        }
    }

    #[inline]
    fn walk<const PARALLEL: bool, const NEAR_FIRST: bool, C: TraversalCounter, P, F>(
        &self,
        wide: &WideRay,
        t_max: &mut f32,
        stats: &mut C,
        prefetch_leaf: &P,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        P: Fn(u32, u32),
        F: FnMut(u32, u32, &mut f32) -> ControlFlow<()>,
    {
        // Pending children and their entry distances. An `ArrayVec` leaves its array
        // uninitialised until pushed to: zeroing a plain array for every ray is a `memset`
        // call a walk, which costs more than its instructions suggest (docs/performance.md).
        let mut stack: ArrayVec<Pending, STACK_DEPTH> = ArrayVec::new();
        // Counted in locals, which stay in registers, and added to `stats` once.
        let (mut nodes, mut items) = (0u64, 0u64);
        // The child visited now: the nearest child of the last node comes here directly,
        // without a trip through the stack; the stack holds the others. A push never fails:
        // STACK_DEPTH holds WIDTH - 1 entries for every level of any tree.
        let mut current = Pending { index: 0, count: 0, entry: 0.0 };
        let flow = 'walk: loop {
            'visit: {
                if current.entry > *t_max {
                    break 'visit;
                }
                // Only a nearest-first walk stacks leaves.
                if NEAR_FIRST && current.count > 0 {
                    items += u64::from(current.count);
                    if visit(current.index, current.count, t_max).is_break() {
                        break 'walk ControlFlow::Break(());
                    }
                    break 'visit;
                }
                let node = &self.nodes[current.index as usize];
                nodes += 1;
                let (hits, near) = node.hit_by::<PARALLEL>(wide, *t_max);
                self.prefetch(node, hits, prefetch_leaf);
                if !NEAR_FIRST {
                    // Any order will do: leaves are tested at once, in lane order, and may
                    // end the walk; of the interior children, the last lane is visited next.
                    let mut leaf_hits = hits & u32::from(node.leaves);
                    while leaf_hits != 0 {
                        let lane = leaf_hits.trailing_zeros() as usize;
                        leaf_hits &= leaf_hits - 1;
                        let count = u32::from(node.count[lane]);
                        items += u64::from(count);
                        if visit(node.child[lane], count, t_max).is_break() {
                            break 'walk ControlFlow::Break(());
                        }
                    }
                    let mut inner = hits & !u32::from(node.leaves);
                    if inner == 0 {
                        break 'visit;
                    }
                    let last = (u32::BITS - 1 - inner.leading_zeros()) as usize;
                    inner &= !(1 << last);
                    while inner != 0 {
                        let lane = inner.trailing_zeros() as usize;
                        inner &= inner - 1;
                        let _ = stack.try_push(node.pending(lane, near[lane]));
                    }
                    current = node.pending(last, near[last]);
                    continue 'walk;
                }
                // Nearest first, leaves among the others, so a leaf beyond a hit found
                // nearer is never tested (Embree's BVH traversal orders its children the
                // same way, leaves included). One or two children, the common cases, take
                // no sort; the order is the insertion sort's of the general case either way.
                if hits == 0 {
                    break 'visit;
                }
                let first = hits.trailing_zeros() as usize;
                let rest = hits & (hits - 1);
                if rest == 0 {
                    current = node.pending(first, near[first]);
                    continue 'walk;
                }
                let second = rest.trailing_zeros() as usize;
                if rest & (rest - 1) == 0 {
                    let (a, b) = (node.pending(first, near[first]), node.pending(second, near[second]));
                    let (farther, nearer) = if a.entry < b.entry { (b, a) } else { (a, b) };
                    let _ = stack.try_push(farther);
                    current = nearer;
                    continue 'walk;
                }
                let mut pending = [current; WIDTH];
                let mut pending_count = 0;
                let mut lanes = hits;
                while lanes != 0 {
                    let lane = lanes.trailing_zeros() as usize;
                    lanes &= lanes - 1;
                    pending[pending_count] = node.pending(lane, near[lane]);
                    pending_count += 1;
                }
                // Farthest first: the nearest, last, is visited next, and the others come
                // off the stack nearest first.
                let pending = &mut pending[..pending_count];
                sort_farthest_first(pending);
                let Some((&nearest, others)) = pending.split_last() else {
                    break 'visit;
                };
                for &entry in others {
                    let _ = stack.try_push(entry);
                }
                current = nearest;
                continue 'walk;
            }
            match stack.pop() {
                Some(pending) => current = pending,
                None => break ControlFlow::Continue(()),
            }
        };
        stats.add(nodes, items);
        flow
    }

    /// Starts loading the children of `node` in lanes `entered` into the cache (in a tree that
    /// [`WideTree::prefetches`]): a node's two cache lines, a leaf's items by `prefetch_leaf`.
    /// Their misses then overlap one another and the work before each is reached, instead of
    /// stalling the walk one at a time.
    #[inline(always)]
    fn prefetch<P: Fn(u32, u32)>(&self, node: &WideNode, entered: u32, prefetch_leaf: &P) {
        let mut lanes = if self.prefetches { entered } else { 0 };
        while lanes != 0 {
            let lane = lanes.trailing_zeros() as usize;
            lanes &= lanes - 1;
            let child = node.child[lane];
            match node.count[lane] {
                0 => {
                    if let Some(child) = self.nodes.get(child as usize) {
                        child.prefetch();
                    }
                }
                count => prefetch_leaf(child, u32::from(count)),
            }
        }
    }
}

/// A pending child, as [`sort_farthest_first`] orders it: by the distance at which a ray
/// enters its box.
trait Entry {
    fn entry(&self) -> f32;
}

impl Entry for Pending {
    #[inline]
    fn entry(&self) -> f32 {
        self.entry
    }
}

/// Sorts a node's children by entry distance, farthest first: an insertion sort, which
/// for so few is a handful of compares and no call, unlike the general `sort_unstable_by`.
#[inline]
fn sort_farthest_first<T: Entry>(pending: &mut [T]) {
    for sorted in 1..pending.len() {
        let mut at = sorted;
        while at > 0 && pending[at - 1].entry() < pending[at].entry() {
            pending.swap(at - 1, at);
            at -= 1;
        }
    }
}

fn area(node: &BvhNode) -> f32 {
    let bounds = node.bounds();
    let extent = (bounds.max - bounds.min).max(Vec3A::ZERO);
    2.0 * (extent.x * extent.y + extent.y * extent.z + extent.z * extent.x)
}
