//! Packets of rays from one point, such as camera rays: the walk tests each node once for the
//! whole packet, and only the leaves for each of its rays.
//!
//! A node's children are tested against the packet with interval arithmetic (Boulos et al.,
//! "Packet-based Whitted and Distribution Ray Tracing", Graphics Interface 2007; Wald, Boulos
//! and Shirley, "Ray Tracing Deformable Scenes Using Dynamic Bounding Volume Hierarchies", ACM
//! TOG 26(1), 2007): with one origin and, along each axis, direction reciprocals of one sign
//! in `[low, high]`, the smallest entry and the largest exit any ray of the packet can have
//! follow from the box's planes times `low` and `high`. A child no ray can enter is culled
//! for all of them by one four-lane (eight with AVX) test, as a single ray's walk culls it.
//! Rounded products are monotonic in each factor, so the bounds hold for each ray's own
//! rounded slab test: the packet never culls a box one of its rays' own walk would enter.
//!
//! At a leaf, each ray of the packet takes its own slab test of the leaf's box, the one a
//! single ray's walk uses, and only the rays that enter it are handed to the visitor. Most of
//! the nodes above the leaves are shared by all the rays of a small tile of pixels, which is
//! where a camera ray spends its walk; the many rays that miss the model altogether (the
//! background) are culled a packet at a time near the root.
//!
//! Only the crate's `packets` feature compiles this module and the packet queries built on it
//! (each in a `packet.rs` beside the single-ray one it mirrors): the renderer traces one ray at
//! a time, and `glint bench` enables the feature to time camera rays in packets.

use super::super::Bvh;
use super::{Entry, Lanes, STACK_DEPTH, WIDTH, WideNode, WideTree, sort_farthest_first};
use crate::math::float::SLAB_FAR_WIDENING;
use crate::math::{Bounds3, Ray, Vec3A};
use arrayvec::ArrayVec;
use std::cell::OnceCell;

/// The most rays in a packet: 8 x 8 pixels of camera rays.
pub const PACKET_RAYS: usize = 64;

/// Each ray's distance limit in a packet walk, by the ray's place in the packet. A ray with a
/// negative limit takes no part: no box is entered at a distance below 0.
pub type PacketLimits = [f32; PACKET_RAYS];

/// A mask of a packet's rays: bit `i` for ray `i`.
pub type PacketMask = u64;

/// Vectors of [`WIDTH`] rays in a full packet.
const GROUPS: usize = PACKET_RAYS / WIDTH;

/// Calls `visit(ray)` for each ray in `rays`, in order.
#[inline]
pub fn for_each_ray(mut rays: PacketMask, mut visit: impl FnMut(usize)) {
    while rays != 0 {
        let ray = rays.trailing_zeros() as usize;
        rays &= rays - 1;
        visit(ray);
    }
}

/// Rays with one origin, prepared for [`WideTree::traverse_packet`].
#[derive(Clone, Debug)]
pub struct RayPacket<'rays> {
    rays: &'rays [Ray],
    origin: Vec3A,
    /// The smallest and largest direction reciprocal along each axis.
    low: [f32; 3],
    high: [f32; 3],
    /// Whether the directions point down each axis (all the packet's rays alike).
    negative: [bool; 3],
    /// Each ray's direction reciprocals, by axis, [`WIDTH`] rays a vector: the slab test's
    /// factors, as a single ray's walk computes them (`1 / d`). Computed when a walk first
    /// tests the rays one by one, at a leaf: a packet that meets no leaf (the background)
    /// never needs them.
    inverse: OnceCell<[[Lanes; GROUPS]; 3]>,
}

impl<'rays> RayPacket<'rays> {
    /// The packet of `rays`, or `None` where the interval test cannot bound them: no rays, more
    /// than [`PACKET_RAYS`], origins that are not all the same point, a direction that is not
    /// finite, or an axis along which
    /// directions differ in sign, or one is zero or so small its reciprocal is infinite (such
    /// rays take the single-ray walk).
    pub fn new(rays: &'rays [Ray]) -> Option<Self> {
        let first = rays.first()?;
        if rays.len() > PACKET_RAYS {
            return None;
        }
        let negative = first.direction.is_negative_bitmask();
        let (mut smallest, mut largest) = (first.direction, first.direction);
        for ray in rays {
            if ray.origin != first.origin
                || !ray.direction.is_finite()
                || ray.direction.is_negative_bitmask() != negative
            {
                return None;
            }
            smallest = smallest.min(ray.direction);
            largest = largest.max(ray.direction);
        }
        // Along an axis the directions share a sign, where `1 / d` falls as `d` grows; a
        // correctly rounded quotient falls with it, so the rays' own reciprocals lie between
        // these two. A zero or tiny component makes one of them infinite.
        let (low, high) = (Vec3A::ONE / largest, Vec3A::ONE / smallest);
        if !low.is_finite() || !high.is_finite() {
            return None;
        }
        Some(Self {
            rays,
            origin: first.origin,
            low: low.to_array(),
            high: high.to_array(),
            negative: [0, 1, 2].map(|axis| negative & (1 << axis) != 0),
            inverse: OnceCell::new(),
        })
    }

    /// The rays, in the order of their bits in a [`PacketMask`].
    pub fn rays(&self) -> &'rays [Ray] {
        self.rays
    }

    /// The rays' direction reciprocals, computed on first use.
    #[inline]
    fn inverse(&self) -> &[[Lanes; GROUPS]; 3] {
        self.inverse.get_or_init(|| {
            let mut inverse = [[Lanes::ONE; GROUPS]; 3];
            for (index, ray) in self.rays.iter().enumerate() {
                // All three in one vector division; each lane is correctly rounded.
                let reciprocal = (Vec3A::ONE / ray.direction).to_array();
                for (axis, value) in reciprocal.into_iter().enumerate() {
                    inverse[axis][index / WIDTH].as_mut_array()[index % WIDTH] = value;
                }
            }
            inverse
        })
    }

    /// How many rays.
    pub fn len(&self) -> usize {
        self.rays.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rays.is_empty()
    }

    /// The mask of all its rays.
    pub fn all(&self) -> PacketMask {
        if self.len() == PACKET_RAYS { PacketMask::MAX } else { (1 << self.len()) - 1 }
    }

    /// The rays that enter `bounds` before their limits: each ray's own slab test, as
    /// a single ray's walk computes it, [`WIDTH`] rays at a time.
    #[inline]
    pub fn entering(&self, bounds: &Bounds3, limits: &PacketLimits) -> PacketMask {
        self.entering_box(bounds.min.to_array(), bounds.max.to_array(), limits)
    }

    /// [`RayPacket::entering`] the box `min..max`.
    #[inline]
    fn entering_box(&self, min: [f32; 3], max: [f32; 3], limits: &PacketLimits) -> PacketMask {
        let mut mask = 0;
        let [inverse_x, inverse_y, inverse_z] = self.inverse();
        let groups = inverse_x.iter().zip(inverse_y).zip(inverse_z).take(self.len().div_ceil(WIDTH));
        for (group, ((&inverse_x, &inverse_y), &inverse_z)) in groups.enumerate() {
            let limit = limits_of(limits, group);
            let slab = |axis: usize, inverse: Lanes| {
                let origin = Lanes::splat(self.origin.to_array()[axis]);
                let t0 = (Lanes::splat(min[axis]) - origin) * inverse;
                let t1 = (Lanes::splat(max[axis]) - origin) * inverse;
                (t0.fast_min(t1), t0.fast_max(t1))
            };
            let ((x0, x1), (y0, y1), (z0, z1)) = (slab(0, inverse_x), slab(1, inverse_y), slab(2, inverse_z));
            let near = x0.fast_max(y0).fast_max(z0).fast_max(Lanes::ZERO);
            let far = x1.fast_min(y1).fast_min(z1) * Lanes::splat(SLAB_FAR_WIDENING);
            let hits = near.simd_le(far.fast_min(limit)).to_bitmask();
            mask |= PacketMask::from(hits) << (group * WIDTH);
        }
        mask & self.all()
    }
}

impl WideNode {
    /// The interval slab test of all the children against a packet whose farthest limit is
    /// `t_max`: a bit per child some ray may enter, and the nearest entry any ray can have.
    #[inline]
    fn hit_by_packet(&self, packet: &RayPacket, t_max: f32) -> (u32, [f32; WIDTH]) {
        let bounds = |axis: usize, min: Lanes, max: Lanes| {
            let (near_plane, far_plane) = if packet.negative[axis] { (max, min) } else { (min, max) };
            let origin = Lanes::splat(packet.origin.to_array()[axis]);
            let (low, high) = (Lanes::splat(packet.low[axis]), Lanes::splat(packet.high[axis]));
            let (near, far) = (near_plane - origin, far_plane - origin);
            ((near * low).fast_min(near * high), (far * low).fast_max(far * high))
        };
        let (x0, x1) = bounds(0, self.min_x, self.max_x);
        let (y0, y1) = bounds(1, self.min_y, self.max_y);
        let (z0, z1) = bounds(2, self.min_z, self.max_z);
        let near = x0.fast_max(y0).fast_max(z0).fast_max(Lanes::ZERO);
        let far = x1.fast_min(y1).fast_min(z1) * Lanes::splat(SLAB_FAR_WIDENING);
        let hits = near.simd_le(far.fast_min(Lanes::splat(t_max))).to_bitmask();
        (hits & u32::from(self.occupied), near.to_array())
    }

    /// Child `lane`'s box corners.
    #[inline]
    fn corners(&self, lane: usize) -> ([f32; 3], [f32; 3]) {
        let at = |lanes: &Lanes| lanes.as_array()[lane];
        ([at(&self.min_x), at(&self.min_y), at(&self.min_z)], [at(&self.max_x), at(&self.max_y), at(&self.max_z)])
    }
}

/// A child waiting in a packet walk: a node, or a leaf with the node and lane that hold its
/// box, for its rays' own tests.
#[derive(Clone, Copy, Debug)]
struct PacketPending {
    index: u32,
    count: u32,
    entry: f32,
    parent: u32,
    lane: u32,
}

/// The farthest limit among the rays taking part (0 when none does), [`WIDTH`] at a time.
#[inline]
fn farthest(limits: &PacketLimits, len: usize) -> f32 {
    let farthest =
        (0..len.div_ceil(WIDTH)).fold(Lanes::ZERO, |farthest, group| farthest.fast_max(limits_of(limits, group)));
    farthest.to_array().into_iter().fold(0.0, f32::max)
}

/// The limits of the rays of vector `group`.
#[inline(always)]
fn limits_of(limits: &PacketLimits, group: usize) -> Lanes {
    Lanes::from(std::array::from_fn::<f32, WIDTH, _>(|lane| limits[group * WIDTH + lane]))
}

impl WideTree {
    /// Visits, nearest child first, every leaf that some ray of `packet` may enter before
    /// its limit: `visit(first, count, rays, limits)` gets the leaf's item slots
    /// `first..first + count` and the rays that enter its box (with `RAYS_AT_LEAVES`, each
    /// ray's own test; without, all the packet's rays, for items that test their rays
    /// themselves), and may lower their limits as it finds hits. A ray's walk through the
    /// packet meets every leaf its single-ray walk would test, possibly more and in another
    /// order.
    pub fn traverse_packet<const RAYS_AT_LEAVES: bool, F>(
        &self,
        packet: &RayPacket,
        limits: &mut PacketLimits,
        visit: &mut F,
    ) where
        F: FnMut(u32, u32, PacketMask, &mut PacketLimits),
    {
        if self.nodes.is_empty() || packet.is_empty() {
            return;
        }
        let mut t_max = farthest(limits, packet.len());
        let mut stack: ArrayVec<PacketPending, STACK_DEPTH> = ArrayVec::new();
        let mut current = PacketPending { index: 0, count: 0, entry: 0.0, parent: 0, lane: 0 };
        'walk: loop {
            'visit: {
                if current.entry > t_max {
                    break 'visit;
                }
                if current.count > 0 {
                    let rays = if RAYS_AT_LEAVES {
                        let (min, max) = self.nodes[current.parent as usize].corners(current.lane as usize);
                        packet.entering_box(min, max, limits)
                    } else {
                        packet.all()
                    };
                    if rays != 0 {
                        visit(current.index, current.count, rays, limits);
                        t_max = farthest(limits, packet.len());
                    }
                    break 'visit;
                }
                let parent = current.index;
                let node = &self.nodes[parent as usize];
                let (mut hits, near) = node.hit_by_packet(packet, t_max);
                let mut pending = [current; WIDTH];
                let mut pending_count = 0;
                while hits != 0 {
                    let lane = hits.trailing_zeros() as usize;
                    hits &= hits - 1;
                    pending[pending_count] = PacketPending {
                        index: node.child[lane],
                        count: u32::from(node.count[lane]),
                        entry: near[lane],
                        parent,
                        lane: lane as u32,
                    };
                    pending_count += 1;
                }
                let pending = &mut pending[..pending_count];
                sort_farthest_first(pending);
                let Some((&nearest, others)) = pending.split_last() else {
                    break 'visit;
                };
                for &other in others {
                    // Never fails: STACK_DEPTH holds WIDTH - 1 entries for every level.
                    let _ = stack.try_push(other);
                }
                current = nearest;
                continue 'walk;
            }
            match stack.pop() {
                Some(pending) => current = pending,
                None => return,
            }
        }
    }
}

/// The hierarchy's packet walks: [`WideTree::traverse_packet`] with the items in leaf order.
impl Bvh {
    /// Visits, nearest first, the items of every leaf that some ray of `packet` may enter
    /// before its limit: `visit(item, limits)` tests its rays itself (a ray with a negative
    /// limit takes no part) and may lower their limits (see [`WideTree::traverse_packet`]).
    pub fn traverse_packet<F>(&self, packet: &RayPacket, limits: &mut PacketLimits, visit: &mut F)
    where
        F: FnMut(u32, &mut PacketLimits),
    {
        let order = &self.order;
        self.tree.traverse_packet::<false, _>(packet, limits, &mut |first, count, _, limits: &mut PacketLimits| {
            for slot in first..first + count {
                visit(order.get(slot as usize).copied().unwrap_or(slot), limits);
            }
        });
    }

    /// [`Bvh::traverse_packet`] a leaf at a time, for a caller that stores its items in leaf
    /// order: `visit(first, count, rays, limits)` gets the leaf's slots `first..first + count`
    /// and the rays that enter the leaf's box, each by its own test.
    pub fn traverse_packet_leaves<F>(&self, packet: &RayPacket, limits: &mut PacketLimits, visit: &mut F)
    where
        F: FnMut(u32, u32, PacketMask, &mut PacketLimits),
    {
        debug_assert!(self.order.is_empty(), "leaf slots are items only once the leaf order is adopted");
        self.tree.traverse_packet::<true, _>(packet, limits, visit);
    }
}

impl Entry for PacketPending {
    #[inline]
    fn entry(&self) -> f32 {
        self.entry
    }
}

#[cfg(test)]
mod tests {
    use super::super::WideRay;
    use super::*;
    use proptest::prelude::*;

    fn fan(origin: Vec3A, axis: Vec3A, count: usize) -> Vec<Ray> {
        (0..count)
            .map(|i| {
                let (u, v) = ((i % 8) as f32 - 3.5, (i / 8) as f32 - 3.5);
                Ray::new(origin, (axis + Vec3A::new(u, v, 0.0) * 0.01).normalize())
            })
            .collect()
    }

    #[test]
    fn a_packet_needs_one_origin_and_one_sign_per_axis() {
        let axis = Vec3A::new(0.3, -0.2, 1.0);
        let tile = fan(Vec3A::new(1.0, 2.0, 3.0), axis, 64);
        let packet = RayPacket::new(&tile).unwrap();
        assert_eq!((packet.len(), packet.all()), (64, u64::MAX));
        assert_eq!(RayPacket::new(&tile[..5]).map(|packet| packet.all()), Some(0b11111));
        assert!(RayPacket::new(&[]).is_none());
        assert!(RayPacket::new(&fan(Vec3A::ZERO, axis, 65)).is_none());
        let mut moved = tile.clone();
        moved[9].origin.x += 1e-6;
        assert!(RayPacket::new(&moved).is_none());
        // The fan's x components straddle 0 around an axis with x = 0, and one ray along
        // the axis has a zero component.
        assert!(RayPacket::new(&fan(Vec3A::ZERO, Vec3A::new(0.0, 0.2, 1.0), 64)).is_none());
        assert!(RayPacket::new(&[Ray::new(Vec3A::ZERO, Vec3A::new(0.0, 0.5, 1.0))]).is_none());
        assert!(RayPacket::new(&[Ray::new(Vec3A::ZERO, Vec3A::new(f32::NAN, 0.5, 1.0))]).is_none());
    }

    fn corner(range: f32) -> impl Strategy<Value = Vec3A> {
        (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3A::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]

        /// The interval test keeps every child that some ray's own slab test enters, and the
        /// leaf test picks exactly the rays whose own slab test enters the box.
        #[test]
        fn the_packet_keeps_every_box_one_of_its_rays_enters(
            corners in proptest::collection::vec((corner(10.0), corner(3.0)), WIDTH),
            origin in corner(20.0),
            target in corner(5.0),
            count in 1..=PACKET_RAYS,
            limits in proptest::collection::vec(-1.0f32..60.0, PACKET_RAYS),
        ) {
            let mut node = WideNode::empty();
            for (lane, (low, size)) in corners.iter().enumerate() {
                node.set(lane, Bounds3::new(*low, *low + size.abs()), 0, 1);
            }
            let rays = fan(origin, (target - origin).normalize(), count);
            let Some(packet) = RayPacket::new(&rays) else { return Ok(()) };
            let limits: PacketLimits = limits.try_into().unwrap();
            let farthest = farthest(&limits, count);
            let (kept, _) = node.hit_by_packet(&packet, farthest);
            for (index, ray) in rays.iter().enumerate() {
                let (entered, _) = node.hit_by::<false>(&WideRay::new(ray), limits[index]);
                prop_assert_eq!(entered & !kept, 0, "ray {} enters lanes {:b}, the packet keeps {:b}", index, entered, kept);
                for lane in 0..WIDTH {
                    let (min, max) = node.corners(lane);
                    let alone = entered & (1 << lane) != 0;
                    prop_assert_eq!(packet.entering_box(min, max, &limits) & (1 << index) != 0, alone);
                }
            }
        }
    }
}
