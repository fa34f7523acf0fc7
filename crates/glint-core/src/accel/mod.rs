//! Finding what a ray hits among all objects of a scene: the top level of a two-level
//! hierarchy (meshes carry their own, see [`crate::geometry::TriangleMesh`]).
//!
//! The three traversals DESIGN.md principle 4 asks for: the nearest hit (camera, reflected and
//! refracted rays), every hit (shadow feelers that multiply transparencies) and any hit (pure
//! occlusion). Bounded primitives sit in a [`Bvh`]; unbounded ones (planes) are few and are
//! tested on every ray. In scenes of many objects, shadow feelers and camera rays skip the
//! hierarchy: a [`LightBuffer`] lists, for each direction from a point light or the eye, the
//! primitives that way, and a [`ParallelBuffer`] does the same across a directional light.

mod cell_lists;
mod light_buffer;
#[cfg(feature = "packets")]
mod packet;
mod parallel_buffer;

pub use cell_lists::{CellOccluders, Occluder, RaySlabs};
pub use light_buffer::LightBuffer;
pub use parallel_buffer::ParallelBuffer;

use crate::bvh::{BuildItem, BuildOptions, Bvh, TraversalCounter};
use crate::geometry::{Candidate, Primitive};
use crate::math::{Bounds3, Ray, Vec3A};
use std::ops::ControlFlow;

/// Objects are costly to test (a transform, maybe a whole mesh), so the top level splits
/// down to single objects where the area heuristic allows.
const TOP_LEVEL: BuildOptions = BuildOptions { traversal_cost: 0.5, max_leaf_size: 4, group: 1 };

/// Below this many bounded primitives the top level is one wide node of leaves, which costs
/// a ray less than a buffer's lookup; at and above it, the lights and the camera get buffers.
const LIGHT_BUFFER_MIN_PRIMITIVES: usize = 17;

/// A light buffer's cells along each edge of a cube face, per square root of the bounded
/// primitives: 128 for 1,024 balls.
const LIGHT_BUFFER_CELLS_PER_ROOT: f32 = 4.0;

/// The same for the single face of a directional light's buffer, which sees the whole scene:
/// 256 for 1,024 balls.
const PARALLEL_BUFFER_CELLS_PER_ROOT: f32 = 8.0;

/// The most cells along a directional light buffer's edge: 256 x 256 cells, 262 KB of cell
/// starts.
const PARALLEL_BUFFER_MAX_RESOLUTION: usize = 256;

/// Whether hit `candidate` on primitive `index` comes before `nearest`, the nearest hit found
/// so far: nearer, or at exactly the same distance and on a lower primitive, or a lower part
/// of the same one ([`Candidate::precedes`]). Of coincident surfaces, the nearest hit is then
/// the same whichever order a traversal tests them in.
#[inline]
pub fn precedes(index: u32, candidate: &Candidate, nearest: Option<(u32, Candidate)>) -> bool {
    nearest.is_none_or(|(nearest_index, best)| {
        candidate.t < best.t || (candidate.t == best.t && (index, candidate.part) < (nearest_index, best.part))
    })
}

/// The cells a light's shadow feelers read instead of walking the hierarchy.
///
/// Its tag is one explicit byte (`repr(u8)`), as [`crate::geometry::Shape`]'s is: a match loads it and jumps.
#[derive(Clone, Debug)]
#[repr(u8)]
pub enum FeelerCells {
    /// For a light at a point.
    Point(LightBuffer),
    /// For a light in a direction.
    Direction(ParallelBuffer),
}

impl FeelerCells {
    /// The objects that may stand in the way of `ray` with `0 < t < t_max`, if it is a
    /// feeler of this light; `None` for any other ray.
    #[inline(always)]
    pub fn along_feeler(&self, ray: &Ray, t_max: f32) -> Option<CellOccluders<'_>> {
        match self {
            FeelerCells::Point(buffer) => buffer.along_feeler(ray, t_max),
            FeelerCells::Direction(buffer) => buffer.along_feeler(ray, t_max),
        }
    }
}

/// The most cells along a light buffer's face edge: 6 x 128 x 128 cells, 393 KB of cell
/// starts a light.
const LIGHT_BUFFER_MAX_RESOLUTION: usize = 128;

/// All primitives of a scene, searchable.
#[derive(Clone, Debug, Default)]
pub struct Aggregate {
    primitives: Vec<Primitive>,
    bvh: Bvh,
    /// Primitives with infinite bounds, outside the hierarchy.
    unbounded: Vec<u32>,
    /// The primitives in the hierarchy, which the buffers list.
    bounded_still: Vec<u32>,
}

impl Aggregate {
    pub fn new(primitives: Vec<Primitive>) -> Self {
        Self::with_still(primitives, |_| true)
    }

    /// An aggregate whose hierarchy, unbounded list and buffers hold only the primitives
    /// `still` accepts (by index); the others are kept (for their surfaces and materials)
    /// but searched elsewhere: objects moving during the exposure (scene/motion.rs).
    pub fn with_still(primitives: Vec<Primitive>, still: impl Fn(u32) -> bool) -> Self {
        let mut items = Vec::with_capacity(primitives.len());
        let mut unbounded = Vec::new();
        for (index, primitive) in primitives.iter().enumerate() {
            if !still(index as u32) {
                continue;
            }
            let bounds = primitive.world_bounds();
            if bounds.is_finite() {
                items.push(BuildItem::new(bounds, index as u32));
            } else {
                unbounded.push(index as u32);
            }
        }
        let bounded_still = items.iter().map(|item| item.index()).collect();
        Self { primitives, bvh: Bvh::build(items, TOP_LEVEL), unbounded, bounded_still }
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The top-level hierarchy (for statistics and tests).
    pub fn bvh(&self) -> &Bvh {
        &self.bvh
    }

    /// Which primitive is hit nearest with `0 < t < t_max`, and where on it, without the
    /// surface record: what a ray tracing library's intersection query returns. Of hits at
    /// one distance, the one that [`precedes`] the others. Primitive `left_behind`, which the
    /// ray starts on and cannot meet again, is not tested.
    pub fn nearest<C: TraversalCounter>(
        &self,
        ray: &Ray,
        t_max: f32,
        left_behind: Option<u32>,
        stats: &mut C,
    ) -> Option<(u32, Candidate)> {
        let mut nearest: Option<(u32, Candidate)> = None;
        let mut t_nearest = t_max;
        let mut inner = C::default();
        let mut test = |index: u32, t_limit: &mut f32| {
            if Some(index) == left_behind {
                return ControlFlow::Continue(());
            }
            if let Some(candidate) = self.primitives[index as usize].intersect_counted(ray, *t_limit, &mut inner)
                && precedes(index, &candidate, nearest)
            {
                *t_limit = candidate.reach();
                nearest = Some((index, candidate));
            }
            ControlFlow::Continue(())
        };
        for &index in &self.unbounded {
            stats.add(0, 1);
            let _ = test(index, &mut t_nearest);
        }
        let _ = self.bvh.traverse(ray, &mut t_nearest, true, stats, &mut test);
        stats.merge_from(&inner);
        nearest
    }

    /// [`Aggregate::nearest`] for a ray from the point of `buffer` (a camera ray from the
    /// eye): the unbounded primitives, then those the buffer lists for the ray's direction,
    /// nearest the point first, until one is farther than the nearest hit found. Any other
    /// ray (or a zero direction) takes the hierarchy. Kept out of line: the closest-hit
    /// query it branches from is inlined into the tracer, and a camera ray is one of many.
    #[inline(never)]
    pub fn nearest_seen_from<C: TraversalCounter>(
        &self,
        buffer: &LightBuffer,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
    ) -> Option<(u32, Candidate)> {
        let Some(lists) = buffer.from_point(ray.direction) else {
            return self.nearest(ray, t_max, None, stats);
        };
        let mut nearest: Option<(u32, Candidate)> = None;
        let mut t_nearest = t_max;
        let mut inner = C::default();
        let mut test = |index: u32, t_limit: &mut f32| {
            if let Some(candidate) = self.primitives[index as usize].intersect_counted(ray, *t_limit, &mut inner)
                && precedes(index, &candidate, nearest)
            {
                *t_limit = candidate.reach();
                nearest = Some((index, candidate));
            }
        };
        for &index in &self.unbounded {
            stats.add(0, 1);
            test(index, &mut t_nearest);
        }
        let slabs = RaySlabs::new(ray.origin, ray.direction);
        for list in [lists.everywhere, lists.cell] {
            for occluder in list {
                if occluder.near > t_nearest * lists.limit {
                    break;
                }
                if slabs.enters(&occluder.bounds, t_nearest) {
                    stats.add(0, 1);
                    test(occluder.index, &mut t_nearest);
                }
            }
        }
        stats.merge_from(&inner);
        nearest
    }

    /// Calls `visit(primitive, candidate)` for every hit with `0 < t < t_max`, in no
    /// particular order, until it breaks.
    pub fn for_each_hit<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
        mut visit: F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &Candidate) -> ControlFlow<()>,
    {
        self.for_each_primitive_along(ray, t_max, stats, |index, primitive, inner| {
            primitive.for_each_hit_counted(ray, t_max, inner, &mut |candidate| visit(index, &candidate))
        })
    }

    /// Whether any primitive that `counts` accepts is hit with `0 < t < t_max`; stops at
    /// the first one found.
    pub fn any_hit<C: TraversalCounter, F>(&self, ray: &Ray, t_max: f32, stats: &mut C, counts: F) -> bool
    where
        F: Fn(u32) -> bool,
    {
        self.for_each_primitive_along(ray, t_max, stats, |index, primitive, inner| {
            if counts(index) && primitive.occluded_counted(ray, t_max, inner) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
        .is_break()
    }

    /// The light buffer of a light at `light` over this aggregate's bounded primitives, or
    /// `None` when they are too few for one to pay, or too many for its memory.
    pub fn light_buffer(&self, light: Vec3A) -> Option<LightBuffer> {
        let bounds = self.bounded_for_buffers()?;
        let resolution = (LIGHT_BUFFER_CELLS_PER_ROOT * (bounds.len() as f32).sqrt()).ceil() as usize;
        LightBuffer::build(light, &bounds, resolution.min(LIGHT_BUFFER_MAX_RESOLUTION))
    }

    /// The light buffer of a directional light towards `towards_light` (a unit vector, as
    /// its feelers carry it), or `None` as for [`Aggregate::light_buffer`].
    pub fn parallel_buffer(&self, towards_light: Vec3A) -> Option<ParallelBuffer> {
        let bounds = self.bounded_for_buffers()?;
        let resolution = (PARALLEL_BUFFER_CELLS_PER_ROOT * (bounds.len() as f32).sqrt()).ceil() as usize;
        ParallelBuffer::build(towards_light, &bounds, resolution.min(PARALLEL_BUFFER_MAX_RESOLUTION))
    }

    /// The bounded primitives and their bounds, if they are enough for buffers to pay.
    fn bounded_for_buffers(&self) -> Option<Vec<(u32, Bounds3)>> {
        let bounds: Vec<_> =
            self.bounded_still.iter().map(|&index| (index, self.primitives[index as usize].world_bounds())).collect();
        (bounds.len() >= LIGHT_BUFFER_MIN_PRIMITIVES).then_some(bounds)
    }

    /// What [`Aggregate::for_each_primitive_along`] does, for a shadow feeler of the light
    /// of `cells`: it visits the unbounded primitives, then those the cells list for the
    /// feeler that it may meet before the light and whose boxes it enters. Any other ray
    /// takes the hierarchy.
    pub fn for_each_primitive_seen_from<C: TraversalCounter, F>(
        &self,
        cells: &FeelerCells,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
        mut visit: F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &Primitive, &mut C) -> ControlFlow<()>,
    {
        let Some(lists) = cells.along_feeler(ray, t_max) else {
            return self.for_each_primitive_along(ray, t_max, stats, visit);
        };
        let slabs = RaySlabs::new(ray.origin, ray.direction);
        let mut inner = C::default();
        let mut visit_listed = || {
            self.visit_unbounded(stats, &mut inner, &mut visit)?;
            for list in [lists.everywhere, lists.cell] {
                for occluder in list.iter().take_while(|occluder| occluder.near < lists.limit) {
                    if slabs.enters(&occluder.bounds, t_max) {
                        stats.add(0, 1);
                        visit(occluder.index, &self.primitives[occluder.index as usize], &mut inner)?;
                    }
                }
            }
            ControlFlow::Continue(())
        };
        let flow = visit_listed();
        stats.merge_from(&inner);
        flow
    }

    /// Calls `visit(index, primitive, counter)` for every primitive the ray may hit with
    /// `0 < t < t_max` (the unbounded ones, then those whose boxes it enters, in no particular
    /// order) until it breaks: the visitor tests the primitive itself, counting a mesh's or a
    /// CSG's own traversal into `counter`. For queries that need every hit, or any, rather than
    /// the nearest.
    pub fn for_each_primitive_along<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
        mut visit: F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &Primitive, &mut C) -> ControlFlow<()>,
    {
        let mut inner = C::default();
        let mut flow = self.visit_unbounded(stats, &mut inner, &mut visit);
        if flow.is_continue() {
            let mut test = |index: u32, _t_limit: &mut f32| visit(index, &self.primitives[index as usize], &mut inner);
            let mut limit = t_max;
            flow = self.bvh.traverse(ray, &mut limit, false, stats, &mut test);
        }
        stats.merge_from(&inner);
        flow
    }

    /// Visits the unbounded primitives, which every ray tests, counting each as a test.
    #[inline]
    fn visit_unbounded<C: TraversalCounter, F>(&self, stats: &mut C, inner: &mut C, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(u32, &Primitive, &mut C) -> ControlFlow<()>,
    {
        for &index in &self.unbounded {
            stats.add(0, 1);
            visit(index, &self.primitives[index as usize], inner)?;
        }
        ControlFlow::Continue(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bvh::TraversalStats;
    use crate::geometry::{Plane, Shape, Sphere};
    use crate::math::{Transform, Vec3A};

    /// A grid of small spheres and a floor.
    fn scene() -> Aggregate {
        let mut primitives = vec![Primitive::new(Shape::Plane(Plane), Transform::translation(-Vec3A::Y))];
        for index in 0..400 {
            let center = Vec3A::new((index % 20) as f32, ((index * 7) % 5) as f32 * 0.3, (index / 20) as f32);
            primitives.push(Primitive::new(Shape::Sphere(Sphere::new(center, 0.35)), Transform::IDENTITY));
        }
        Aggregate::new(primitives)
    }

    fn brute_force_closest(aggregate: &Aggregate, ray: &Ray) -> Option<(u32, f32)> {
        aggregate
            .primitives()
            .iter()
            .enumerate()
            .filter_map(|(index, primitive)| primitive.intersect(ray, f32::INFINITY).map(|c| (index as u32, c.t)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    #[test]
    fn the_hierarchy_finds_what_brute_force_finds() {
        let aggregate = scene();
        assert!(aggregate.bvh().tree().len() > 20);
        for step in 0..2000 {
            let angle = step as f32 * 0.0137;
            let origin = Vec3A::new(10.0 + 14.0 * angle.cos(), 3.0 + (step % 7) as f32, 10.0 + 14.0 * angle.sin());
            let target = Vec3A::new((step % 23) as f32, 0.0, ((step * 3) % 21) as f32);
            let ray = Ray::new(origin, (target - origin).normalize());
            let expected = brute_force_closest(&aggregate, &ray);
            let stats = &mut TraversalStats::default();
            let found =
                aggregate.nearest(&ray, f32::INFINITY, None, stats).map(|(index, candidate)| (index, candidate.t));
            assert_eq!(found, expected, "ray {step}");
            let mut all = 0;
            let _ = aggregate.for_each_hit(&ray, f32::INFINITY, stats, |_, _| {
                all += 1;
                ControlFlow::Continue(())
            });
            assert_eq!(all > 0, expected.is_some());
            assert_eq!(aggregate.any_hit(&ray, f32::INFINITY, stats, |_| true), expected.is_some());
            assert!(stats.nodes > 0 && stats.items > 0);
        }
    }
}
