//! Nearest hits for rays from one point at once (the crate's `packets` feature), for
//! `glint bench`'s camera rays in packets.

use super::{ObjectId, Scene};
use crate::bvh::{PACKET_RAYS, PacketLimits, RayPacket, Uncounted};
use crate::math::Ray;

impl Scene {
    /// [`Scene::nearest`] for each of up to [`PACKET_RAYS`] rays at once, into `nearest`
    /// (as long as `rays`): rays from one point, such as the camera rays of a tile of pixels,
    /// walk the hierarchies as a packet ([`RayPacket`]); others, or more than [`PACKET_RAYS`],
    /// are traced one at a time. Each ray finds what its own query finds, the object too: of
    /// hits at one distance, both take the lowest object and part
    /// ([`crate::accel::precedes`]). The traversal is not counted.
    pub fn nearest_in_packet(&self, rays: &[Ray], t_max: f32, nearest: &mut [Option<(ObjectId, f32)>]) {
        let Some(packet) = RayPacket::new(rays) else {
            for (ray, found) in rays.iter().zip(nearest.iter_mut()) {
                *found = self.nearest(ray, t_max, &mut Uncounted);
            }
            return;
        };
        let mut limits: PacketLimits = [-1.0; PACKET_RAYS];
        limits[..rays.len()].fill(t_max);
        nearest.fill(None);
        self.aggregate.nearest_in_packet(&packet, &mut limits, &mut |ray, index, candidate| {
            // `accel::precedes` by object alone: a mesh reports a ray's hit again only where
            // the new one precedes its last, so one at the same distance on the same object
            // comes first.
            if let Some(slot) = nearest.get_mut(ray)
                && slot.is_none_or(|(object, t)| candidate.t < t || (candidate.t == t && index <= object.0))
            {
                *slot = Some((ObjectId(index), candidate.t));
            }
        });
    }
}
