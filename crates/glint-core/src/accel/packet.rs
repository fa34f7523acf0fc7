//! The scene's nearest hits for a packet of rays (the crate's `packets` feature): the top
//! level's hierarchy walked once for the packet.

use super::Aggregate;
use crate::bvh::{PacketLimits, RayPacket};
use crate::geometry::Candidate;

impl Aggregate {
    /// [`Aggregate::nearest`] for each ray of `packet`, with `0 < t < limits[ray]`:
    /// `found(ray, primitive, hit)` for hits within the ray's limit, which each lowers to
    /// its [`Candidate::reach`]; the caller keeps, of those found for a ray, the one that
    /// [`precedes`](super::precedes) the others. The hierarchy is walked once for the packet; the unbounded
    /// primitives are tested first. The traversal is not counted.
    pub fn nearest_in_packet<F>(&self, packet: &RayPacket, limits: &mut PacketLimits, found: &mut F)
    where
        F: FnMut(usize, u32, Candidate),
    {
        for &index in &self.unbounded {
            self.primitives[index as usize]
                .nearest_in_packet(packet, limits, &mut |ray, candidate| found(ray, index, candidate));
        }
        self.bvh.traverse_packet(packet, limits, &mut |index, limits: &mut PacketLimits| {
            self.primitives[index as usize]
                .nearest_in_packet(packet, limits, &mut |ray, candidate| found(ray, index, candidate));
        });
    }
}
