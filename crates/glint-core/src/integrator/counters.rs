use super::recorder::RayKind;
use crate::bvh::TraversalStats;

/// Deepest recursion level a render may ask for.
pub const MAX_DEPTH_LIMIT: u32 = 64;

/// What the tracer did, counted per tile and summed: integer sums do not depend on the
/// order tiles finish in, so the totals are as reproducible as the image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RayCounters {
    pub camera: u64,
    pub reflected: u64,
    pub refracted: u64,
    /// The reflected and refracted rays among them that a rough surface sent over its lobe.
    pub glossy: u64,
    pub shadow: u64,
    /// The shadow feelers among them that went to area lights (a hit sends one a stratum
    /// cast; an adaptive light's blended strata send none).
    pub area_shadow: u64,
    /// Rays continued past a false hit (a surface inside a higher-priority medium).
    pub continued: u64,
    /// Reflected and refracted rays not traced because their weight fell below the cutoff.
    pub pruned: u64,
    /// Camera, reflected and refracted rays by the tree depth they start at (camera = 0).
    pub by_depth: [u64; MAX_DEPTH_LIMIT as usize + 1],
    /// The refracted rays among them (the rest below depth 0 are reflected).
    pub refracted_by_depth: [u64; MAX_DEPTH_LIMIT as usize + 1],
    pub total_internal_reflections: u64,
    /// The deepest tree level any ray reached.
    pub deepest: u32,
    /// Entries the media stack could not hold (more overlapping media than it has room for).
    pub media_overflows: u64,
    /// Samples whose colour came out NaN or infinite and were replaced by black.
    pub non_finite_samples: u64,
    /// Camera, reflected and refracted rays that hit a surface: the tree's hit nodes.
    pub hits: u64,
    /// Shadow feelers that reached their light unobstructed, partly, or not at all.
    pub shadow_free: u64,
    pub shadow_attenuated: u64,
    pub shadow_blocked: u64,
    /// Samples of adaptive area lights that took their agreeing corners' blended shadow
    /// instead of a feeler of their own.
    pub shadow_interpolated: u64,
    /// Traversal work (nodes, items tested) of each kind of ray; false-hit continuations
    /// count with the ray they continue.
    pub camera_traversal: TraversalStats,
    pub reflected_traversal: TraversalStats,
    pub refracted_traversal: TraversalStats,
    pub shadow_traversal: TraversalStats,
    /// The most camera, reflected and refracted rays one pixel's samples traced, and the
    /// pixels counted (for the average).
    pub most_tree_rays_per_pixel: u64,
    pub pixels: u64,
    /// Pixels adaptive sampling gave their full grid (the rest took one centre sample).
    pub supersampled_pixels: u64,
    /// Pixels a noise target stopped before their whole grid.
    pub settled_pixels: u64,
}

impl Default for RayCounters {
    fn default() -> Self {
        Self {
            camera: 0,
            reflected: 0,
            refracted: 0,
            glossy: 0,
            shadow: 0,
            area_shadow: 0,
            continued: 0,
            pruned: 0,
            by_depth: [0; MAX_DEPTH_LIMIT as usize + 1],
            refracted_by_depth: [0; MAX_DEPTH_LIMIT as usize + 1],
            total_internal_reflections: 0,
            deepest: 0,
            media_overflows: 0,
            non_finite_samples: 0,
            hits: 0,
            shadow_free: 0,
            shadow_attenuated: 0,
            shadow_blocked: 0,
            shadow_interpolated: 0,
            camera_traversal: TraversalStats::default(),
            reflected_traversal: TraversalStats::default(),
            refracted_traversal: TraversalStats::default(),
            shadow_traversal: TraversalStats::default(),
            most_tree_rays_per_pixel: 0,
            pixels: 0,
            supersampled_pixels: 0,
            settled_pixels: 0,
        }
    }
}

impl RayCounters {
    /// Every ray cast, of every kind.
    pub fn total(&self) -> u64 {
        self.camera + self.reflected + self.refracted + self.shadow + self.continued
    }

    pub fn merge(&mut self, other: &RayCounters) {
        self.camera += other.camera;
        self.reflected += other.reflected;
        self.refracted += other.refracted;
        self.glossy += other.glossy;
        self.shadow += other.shadow;
        self.area_shadow += other.area_shadow;
        self.continued += other.continued;
        self.pruned += other.pruned;
        for (mine, theirs) in self.by_depth.iter_mut().zip(other.by_depth.iter()) {
            *mine += theirs;
        }
        for (mine, theirs) in self.refracted_by_depth.iter_mut().zip(other.refracted_by_depth.iter()) {
            *mine += theirs;
        }
        self.total_internal_reflections += other.total_internal_reflections;
        self.deepest = self.deepest.max(other.deepest);
        self.media_overflows += other.media_overflows;
        self.non_finite_samples += other.non_finite_samples;
        self.hits += other.hits;
        self.shadow_free += other.shadow_free;
        self.shadow_attenuated += other.shadow_attenuated;
        self.shadow_blocked += other.shadow_blocked;
        self.shadow_interpolated += other.shadow_interpolated;
        self.camera_traversal.merge(&other.camera_traversal);
        self.reflected_traversal.merge(&other.reflected_traversal);
        self.refracted_traversal.merge(&other.refracted_traversal);
        self.shadow_traversal.merge(&other.shadow_traversal);
        self.most_tree_rays_per_pixel = self.most_tree_rays_per_pixel.max(other.most_tree_rays_per_pixel);
        self.pixels += other.pixels;
        self.supersampled_pixels += other.supersampled_pixels;
        self.settled_pixels += other.settled_pixels;
    }

    /// Camera, reflected and refracted rays: the nodes of the ray trees.
    pub fn tree_rays(&self) -> u64 {
        self.camera + self.reflected + self.refracted
    }

    /// Where a ray of `kind` adds its traversal work.
    #[inline]
    pub fn traversal_of(&mut self, kind: RayKind) -> &mut TraversalStats {
        match kind {
            RayKind::Camera => &mut self.camera_traversal,
            RayKind::Reflected => &mut self.reflected_traversal,
            RayKind::Refracted => &mut self.refracted_traversal,
        }
    }

    /// Counts a tree ray of `kind` starting at `depth`.
    #[inline]
    pub(crate) fn tree_ray(&mut self, kind: RayKind, depth: u32) {
        let level = depth.min(MAX_DEPTH_LIMIT) as usize;
        self.by_depth[level] += 1;
        if kind == RayKind::Refracted {
            self.refracted_by_depth[level] += 1;
        }
        self.deepest = self.deepest.max(depth);
    }
}
