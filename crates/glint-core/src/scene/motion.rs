//! Motion blur's part of a scene: the shutter, the camera's motion, and the objects that
//! move during the exposure (Cook, Porter and Carpenter, "Distributed Ray Tracing",
//! SIGGRAPH 1984: each sample at its own time in the shutter interval).
//!
//! A moving object keeps its primitive as the frame rendered places it (time 0), outside
//! the scene's hierarchy, in a hierarchy of its own over the boxes the moving objects
//! sweep over the shutter interval. At a ray's time `t` the object is its frame's primitive
//! moved by `world_from_frame(t) = motion(t) motion(0)^-1`, so the ray is mapped back by
//! that map (advanced past its rounding, as an object's own transform maps rays) and meets
//! the frame's primitive; where `motion(t)` is `motion(0)` bit for bit (at the frame, or
//! wherever no track changes) the ray is not mapped at all, so the hit is the still's.
//! Objects that do not move stay in the scene's hierarchy and buffers as before.

use super::{ObjectId, Scene, ShadowRole};
use crate::accel::precedes;
use crate::bvh::{BuildItem, BuildOptions, Bvh, TraversalCounter};
use crate::camera::CameraMotion;
use crate::geometry::{Candidate, Primitive, SurfaceHit, UvNeed};
use crate::math::motion::{ObjectMotion, Shutter};
use crate::math::{Bounds3, Color, Ray, Transform};
use std::ops::ControlFlow;

/// The moving objects' hierarchy: few objects, each costly to test.
const MOVING: BuildOptions = BuildOptions { traversal_cost: 0.5, max_leaf_size: 2, group: 1 };

/// What a scene with a shutter and something that moves adds.
#[derive(Clone, Debug)]
pub struct SceneMotion {
    pub shutter: Shutter,
    /// `None` where the camera stands still over the interval.
    pub camera: Option<CameraMotion>,
    moving: Vec<MovingObject>,
    /// Over the swept boxes of the moving objects with finite bounds; items index `moving`.
    bvh: Bvh,
    /// The moving objects with infinite bounds (a plane), tested on every ray.
    unbounded: Vec<u32>,
    /// For each object of the scene, its index in `moving`, or `u32::MAX` if it stays still.
    slot_of_object: Vec<u32>,
}

/// An object that moves during the exposure.
#[derive(Clone, Debug)]
struct MovingObject {
    object: u32,
    motion: ObjectMotion,
    /// `motion(0)`: where the object's primitive is.
    frame_motion: Transform,
    /// Its inverse.
    motion_from_frame: Transform,
}

/// Where a moving object is at one time.
enum Placement {
    /// Where the frame has it: its primitive as it is.
    AsInFrame,
    /// Its primitive moved by this map.
    Moved(Transform),
    /// Nowhere (a scale of 0, which the scene format refuses).
    Absent,
}

impl MovingObject {
    fn at(&self, time: f32) -> Placement {
        match self.motion.at(time) {
            None => Placement::Absent,
            Some(now) if now == self.frame_motion => Placement::AsInFrame,
            Some(now) => Placement::Moved(self.motion_from_frame.then(&now)),
        }
    }
}

impl SceneMotion {
    /// The motion of a scene with `shutter`, whose camera moves by `camera` and whose objects
    /// listed move by their motions (objects that do not move over the interval are left out
    /// and stay still). `None` where nothing moves: the scene renders as a still.
    pub(super) fn new(
        shutter: Shutter,
        camera: Option<CameraMotion>,
        motions: Vec<(u32, ObjectMotion)>,
        primitives: &[Primitive],
    ) -> Option<Self> {
        let mut moving = Vec::new();
        let mut items = Vec::new();
        let mut unbounded = Vec::new();
        let mut slot_of_object = vec![u32::MAX; primitives.len()];
        for (object, motion) in motions {
            if motion.is_still_over(shutter.open, shutter.close) {
                continue;
            }
            let Some(frame_motion) = motion.at(0.0) else { continue };
            let motion_from_frame = frame_motion.inverse();
            let slot = moving.len() as u32;
            let frame_bounds = primitives[object as usize].world_bounds();
            if frame_bounds.is_finite() {
                // The box in the space the motion moves: the frame's box moved back.
                let moved = frame_bounds
                    .corners()
                    .into_iter()
                    .fold(Bounds3::EMPTY, |bounds, corner| bounds.include(motion_from_frame.point(corner)));
                items.push(BuildItem::new(motion.swept_bounds(moved, shutter.open, shutter.close), slot));
            } else {
                unbounded.push(slot);
            }
            slot_of_object[object as usize] = slot;
            moving.push(MovingObject { object, motion, frame_motion, motion_from_frame });
        }
        if moving.is_empty() && camera.is_none() {
            return None;
        }
        Some(Self { shutter, camera, moving, bvh: Bvh::build(items, MOVING), unbounded, slot_of_object })
    }

    /// Whether object `object` moves during the exposure (and is outside the scene's
    /// hierarchy).
    pub fn moves(&self, object: u32) -> bool {
        self.slot_of_object.get(object as usize).is_some_and(|&slot| slot != u32::MAX)
    }

    /// The moving objects' indices.
    pub fn moving_objects(&self) -> impl Iterator<Item = ObjectId> + '_ {
        self.moving.iter().map(|moving| ObjectId(moving.object))
    }

    /// Calls `visit(object, primitive, ray, shift, counter)` for every moving object whose
    /// swept box `ray` enters with `0 < t < t_max`, with the ray mapped to where the
    /// object's primitive is at `time` and the parameter shift that took (a parameter `s` of
    /// the mapped ray is `s + shift` of `ray`), until it breaks.
    fn for_each_along<C: TraversalCounter, F>(
        &self,
        primitives: &[Primitive],
        ray: &Ray,
        time: f32,
        t_max: f32,
        stats: &mut C,
        mut visit: F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &Primitive, &Ray, f32, &mut f32) -> ControlFlow<()>,
    {
        let mut test = |slot: u32, t_limit: &mut f32| {
            let moving = &self.moving[slot as usize];
            let primitive = &primitives[moving.object as usize];
            match moving.at(time) {
                Placement::Absent => ControlFlow::Continue(()),
                Placement::AsInFrame => visit(moving.object, primitive, ray, 0.0, t_limit),
                Placement::Moved(world_from_frame) => {
                    let (frame_ray, shift) = world_from_frame.inverse_ray_past_error(ray);
                    visit(moving.object, primitive, &frame_ray, shift, t_limit)
                }
            }
        };
        for &slot in &self.unbounded {
            stats.add(0, 1);
            let mut limit = t_max;
            test(slot, &mut limit)?;
        }
        let mut limit = t_max;
        self.bvh.traverse(ray, &mut limit, true, stats, &mut test)
    }

    /// The nearest of `nearest` (the still objects' nearest hit) and the moving objects'
    /// hits at `time` with `0 < t < t_max`, by [`precedes`]; `t` of the world ray.
    pub(super) fn nearest<C: TraversalCounter>(
        &self,
        primitives: &[Primitive],
        ray: &Ray,
        time: f32,
        left_behind: Option<u32>,
        mut nearest: Option<(u32, Candidate)>,
        stats: &mut C,
    ) -> Option<(u32, Candidate)> {
        let t_max = nearest.map_or(f32::INFINITY, |(_, candidate)| candidate.reach());
        let mut inner = C::default();
        let _ = self.for_each_along(primitives, ray, time, t_max, stats, |object, primitive, moved, shift, t_limit| {
            if Some(object) == left_behind {
                return ControlFlow::Continue(());
            }
            if let Some(candidate) = primitive.intersect_counted(moved, *t_limit - shift, &mut inner) {
                let candidate = Candidate { t: candidate.t + shift, ..candidate };
                if precedes(object, &candidate, nearest) {
                    *t_limit = candidate.reach();
                    nearest = Some((object, candidate));
                }
            }
            ControlFlow::Continue(())
        });
        stats.merge_from(&inner);
        nearest
    }

    /// The world surface record of a moving object's hit `candidate` along `ray` at `time`;
    /// `None` for an object that does not move.
    pub(super) fn surface_hit(
        &self,
        primitives: &[Primitive],
        ray: &Ray,
        time: f32,
        object: u32,
        candidate: &Candidate,
        uv: UvNeed,
    ) -> Option<SurfaceHit> {
        let slot = *self.slot_of_object.get(object as usize)?;
        let moving = self.moving.get(slot as usize)?;
        let primitive = &primitives[object as usize];
        let Placement::Moved(world_from_frame) = moving.at(time) else {
            return Some(primitive.surface_hit_with(ray, candidate, object, uv));
        };
        let (frame_ray, shift) = world_from_frame.inverse_ray_past_error(ray);
        let here = Candidate { t: candidate.t - shift, ..*candidate };
        let hit = primitive.surface_hit_with(&frame_ray, &here, object, uv);
        let (point, point_error) = world_from_frame.point_with_error(hit.point, hit.point_error);
        Some(SurfaceHit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal: world_from_frame.normal(hit.geometric_normal).normalize(),
            shading_normal: world_from_frame.normal(hit.shading_normal).normalize(),
            ..hit
        })
    }
}

impl Scene {
    /// The moving objects' share of a shadow feeler's transmittance at `time`, multiplied
    /// into `through` (the still objects' share): the same rules as theirs.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub(super) fn moving_transmittance<C: TraversalCounter>(
        &self,
        motion: &SceneMotion,
        through: &mut Color,
        left_behind: Option<u32>,
        ray: &Ray,
        time: f32,
        t_max: f32,
        stats: &mut C,
    ) {
        let mut inner = C::default();
        let visit = |index: u32, primitive: &Primitive, moved: &Ray, shift: f32, _: &mut f32| {
            let t_max = t_max - shift;
            match self.shadow_role(ObjectId(index)) {
                _ if Some(index) == left_behind => ControlFlow::Continue(()),
                ShadowRole::Ignored => ControlFlow::Continue(()),
                ShadowRole::Opaque if primitive.occluded_counted(moved, t_max, &mut inner) => {
                    *through = Color::BLACK;
                    ControlFlow::Break(())
                }
                ShadowRole::Opaque => ControlFlow::Continue(()),
                ShadowRole::Transparent => primitive.for_each_hit_counted(moved, t_max, &mut inner, &mut |candidate| {
                    self.attenuate(through, ObjectId(index), moved, &candidate)
                }),
            }
        };
        let _ = motion.for_each_along(self.primitives(), ray, time, t_max, stats, visit);
        stats.merge_from(&inner);
    }

    /// Calls `visit(object, candidate)` for every crossing of a moving object at `time`
    /// with `0 < t < t_max` (`t` of the world ray), until it breaks.
    pub(super) fn for_each_moving_crossing<C: TraversalCounter, F>(
        &self,
        motion: &SceneMotion,
        ray: &Ray,
        time: f32,
        t_max: f32,
        stats: &mut C,
        mut visit: F,
    ) -> ControlFlow<()>
    where
        F: FnMut(u32, &Primitive, &Ray, f32, &mut C) -> ControlFlow<()>,
    {
        let mut inner = C::default();
        let flow =
            motion.for_each_along(self.primitives(), ray, time, t_max, stats, |index, primitive, moved, shift, _| {
                visit(index, primitive, moved, shift, &mut inner)
            });
        stats.merge_from(&inner);
        flow
    }
}
