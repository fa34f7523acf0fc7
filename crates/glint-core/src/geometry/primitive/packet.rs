//! A primitive's nearest hits for a packet of rays (the crate's `packets` feature).

use super::super::{Candidate, Shape};
use super::Primitive;
use crate::bvh::{PacketLimits, RayPacket, Uncounted, for_each_ray};

impl Primitive {
    /// The nearest hit of each ray of `packet` with `0 < t < limits[ray]` (a ray with a
    /// negative limit takes no part): `found(ray, hit)` for each that meets the shape before
    /// its limit, which is lowered to the hit's [`Candidate::reach`]. A mesh in world
    /// coordinates takes the packet walk; any other shape, and a transformed mesh (whose
    /// rays' origins move apart as they are mapped past their error bounds), tests the rays
    /// that enter its bounds one at a time, and an unbounded one (a plane, an endless
    /// cylinder, whose bounds are kept in its own space) all of them.
    pub fn nearest_in_packet<F>(&self, packet: &RayPacket, limits: &mut PacketLimits, found: &mut F)
    where
        F: FnMut(usize, Candidate),
    {
        if let (Shape::Mesh(mesh), true) = (&self.shape, self.shape_in_world) {
            mesh.nearest_in_packet(packet, limits, found);
            return;
        }
        let entering =
            if self.world_bounds.is_finite() { packet.entering(&self.world_bounds, limits) } else { packet.all() };
        for_each_ray(entering, |ray| {
            if let Some(candidate) = self.intersect_counted(&packet.rays()[ray], limits[ray], &mut Uncounted) {
                limits[ray] = limits[ray].min(candidate.reach());
                found(ray, candidate);
            }
        });
    }
}
