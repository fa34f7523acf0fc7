//! A mesh's nearest hits for a packet of rays (the crate's `packets` feature): the packet walks
//! the mesh's hierarchy together, and each ray that enters a leaf takes the leaf's triangles
//! by the single-ray test.

use super::super::Candidate;
use super::super::watertight::WatertightRay;
use super::TriangleMesh;
use crate::bvh::{PACKET_RAYS, PacketLimits, PacketMask, RayPacket, for_each_ray};
use std::ops::ControlFlow;

impl TriangleMesh {
    /// The nearest hit of each ray of `packet` with `0 < t < limits[ray]`: `found(ray, hit)`
    /// for each ray that meets a triangle before its limit, which is lowered to the hit's
    /// [`Candidate::reach`]; the last call for a ray is its nearest. A ray with a negative
    /// limit takes no part. Each ray finds the hit its single-ray query
    /// [`TriangleMesh::intersect_counted`] finds.
    pub fn nearest_in_packet<F>(&self, packet: &RayPacket, limits: &mut PacketLimits, found: &mut F)
    where
        F: FnMut(usize, Candidate),
    {
        let rays = packet.rays();
        // Each ray's triangle test is prepared when it first enters a leaf: most rays of a
        // packet at the model's edge never do.
        let mut prepared = [WatertightRay::new(&rays[0]); PACKET_RAYS];
        let mut ready: PacketMask = 0;
        // Each ray's nearest hit so far, which a hit must precede to be kept; none yet is one
        // at infinity, which every hit precedes.
        let mut best = [Candidate::at(f32::INFINITY); PACKET_RAYS];
        self.bvh.traverse_packet_leaves(packet, limits, &mut |first, count, entering, limits| {
            for_each_ray(entering & !ready, |ray| prepared[ray] = WatertightRay::new(&rays[ray]));
            ready |= entering;
            for_each_ray(entering, |ray| {
                let (prepared, limit, best) = (&prepared[ray], &mut limits[ray], &mut best[ray]);
                let mut nearest = None;
                let mut keep = |candidate: Candidate, limit: &mut f32| {
                    if candidate.precedes(best) {
                        *limit = limit.min(candidate.reach());
                        *best = candidate;
                        nearest = Some(candidate);
                    }
                    ControlFlow::Continue(())
                };
                let _ = match prepared.z_axis() {
                    0 => self.leaf_hits::<1, 2, 0, _>(prepared, first, count, limit, &mut keep),
                    1 => self.leaf_hits::<2, 0, 1, _>(prepared, first, count, limit, &mut keep),
                    _ => self.leaf_hits::<0, 1, 2, _>(prepared, first, count, limit, &mut keep),
                };
                if let Some(candidate) = nearest {
                    found(ray, candidate);
                }
            });
        });
    }
}
