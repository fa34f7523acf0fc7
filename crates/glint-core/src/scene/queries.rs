//! The three ray queries (DESIGN.md principle 4).

use super::{Interior, ObjectId, Scene, SceneMotion, ShadowRole};
use crate::accel::FeelerCells;
use crate::bvh::TraversalCounter;
use crate::geometry::{Candidate, Primitive, Reentry, SurfaceHit};
use crate::integrator::MediaStack;
use crate::math::{Color, Ray, Vec3A};
use std::ops::ControlFlow;

impl Scene {
    /// The nearest hit with `0 < t < t_max`: for camera, reflected and refracted rays.
    /// Each query adds its traversal work to `stats`. The record's `uv` is zero unless a
    /// material of the object hit reads surface coordinates. A ray from the camera's
    /// position (every camera ray) takes the camera's vista buffer where the scene has one
    /// ([`crate::accel::LightBuffer`]) instead of the hierarchy; the hit is the same.
    /// Moving objects are where they are at the frame (time 0).
    #[inline]
    pub fn closest_hit<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Option<SurfaceHit> {
        self.closest_hit_past(ray, 0.0, t_max, None, stats)
    }

    /// [`Scene::closest_hit`] at `time` of the shutter interval (where the moving objects
    /// are then), for a ray that starts on object `left_behind` and cannot meet it again
    /// ([`Scene::left_behind`]): that object is not tested. Always inlined, as it was
    /// before the motion branch made it larger: every ray of the tracer calls it.
    #[inline(always)]
    pub fn closest_hit_past<C: TraversalCounter>(
        &self,
        ray: &Ray,
        time: f32,
        t_max: f32,
        left_behind: Option<ObjectId>,
        stats: &mut C,
    ) -> Option<SurfaceHit> {
        let found = match &self.vista_buffer {
            Some(buffer) if left_behind.is_none() && ray.origin == self.camera.position() => {
                self.aggregate.nearest_seen_from(buffer, ray, t_max, stats)
            }
            _ => self.aggregate.nearest(ray, t_max, left_behind.map(|object| object.0), stats),
        };
        if let Some(motion) = &self.motion {
            return self.closest_hit_moving(motion, ray, time, left_behind, found, stats);
        }
        let (index, candidate) = found?;
        let uv = self.uv_needs[index as usize];
        Some(self.primitives()[index as usize].surface_hit_with(ray, &candidate, index, uv))
    }

    /// [`Scene::closest_hit_past`]'s end in a scene with moving objects: they are tested
    /// after the still ones, and a hit on one is made where it is at `time`.
    #[inline(never)]
    fn closest_hit_moving<C: TraversalCounter>(
        &self,
        motion: &SceneMotion,
        ray: &Ray,
        time: f32,
        left_behind: Option<ObjectId>,
        found: Option<(u32, Candidate)>,
        stats: &mut C,
    ) -> Option<SurfaceHit> {
        let primitives = self.primitives();
        let (index, candidate) =
            motion.nearest(primitives, ray, time, left_behind.map(|object| object.0), found, stats)?;
        let uv = self.uv_needs[index as usize];
        motion
            .surface_hit(primitives, ray, time, index, &candidate, uv)
            .or_else(|| Some(primitives[index as usize].surface_hit_with(ray, &candidate, index, uv)))
    }

    /// The nearest hit's object and parameter `t` with `0 < t < t_max`, without building the
    /// surface record (for benchmarks against ray tracing libraries' intersection queries).
    #[inline]
    pub fn nearest<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Option<(ObjectId, f32)> {
        let found = self.aggregate.nearest(ray, t_max, None, stats);
        let found = match &self.motion {
            Some(motion) => motion.nearest(self.primitives(), ray, 0.0, None, found, stats),
            None => found,
        };
        found.map(|(index, candidate)| (ObjectId(index), candidate.t))
    }

    /// What fraction of light gets through along a shadow feeler, `0 < t < t_max`.
    ///
    /// Seed: the feeler never spawns rays and never needs the closest hit. An opaque
    /// occluder blocks the light (the answer is black, and the search stops at the first
    /// one found); each crossing of a partially transparent surface multiplies the
    /// transparency of its material, so a solid glass ball counts twice, entering and
    /// leaving. Multiplication does not care about order, so no sorting is needed.
    ///
    /// Where transparent objects overlap, the surface of the lower-priority one inside the
    /// higher-priority one is no interface at all (Schmidt and Budge 2002) and is not
    /// counted; it is recognised by testing the point against the higher-priority volumes.
    pub fn transmittance<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Color {
        self.transmittance_through(None, None, ray, 0.0, t_max, stats)
    }

    /// [`Scene::transmittance`] for a feeler to light `light`, as the integrator spawns them
    /// (to a point light ending at it at `t = 1`, to a directional light along its direction),
    /// that starts on object `left_behind`, which it cannot meet again ([`Scene::left_behind`])
    /// and does not test. Where the light has a buffer, its cells name the objects to test
    /// instead of the hierarchy; any other ray takes the hierarchy. The answer is the same.
    /// A scene whose transparent materials have Fresnel on or absorb takes
    /// [`Scene::ordered_transmittance_to_light`] instead (`optics.rs`).
    #[inline]
    pub fn transmittance_to_light<C: TraversalCounter>(
        &self,
        light: usize,
        ray: &Ray,
        time: f32,
        t_max: f32,
        left_behind: Option<ObjectId>,
        stats: &mut C,
    ) -> Color {
        let cells = self.light_buffers.get(light).and_then(Option::as_ref);
        self.transmittance_through(cells, left_behind, ray, time, t_max, stats)
    }

    /// [`Scene::transmittance_to_light`] with the crossings taken in order through the media
    /// from `media` on, the feeler of a scene whose transparent materials have Fresnel on or
    /// absorb ([`Scene::has_ordered_feelers`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub fn ordered_transmittance_to_light<C: TraversalCounter>(
        &self,
        light: usize,
        ray: &Ray,
        time: f32,
        t_max: f32,
        left_behind: Option<ObjectId>,
        media: &MediaStack,
        stats: &mut C,
    ) -> Color {
        let cells = self.light_buffers.get(light).and_then(Option::as_ref);
        match &self.motion {
            None => self.ordered_transmittance(cells, left_behind, ray, t_max, media, stats),
            Some(motion) => {
                self.ordered_transmittance_in_motion(motion, cells, left_behind, ray, time, t_max, media, stats)
            }
        }
    }

    #[inline]
    fn transmittance_through<C: TraversalCounter>(
        &self,
        cells: Option<&FeelerCells>,
        left_behind: Option<ObjectId>,
        ray: &Ray,
        time: f32,
        t_max: f32,
        stats: &mut C,
    ) -> Color {
        let mut through = Color::WHITE;
        let left_behind = left_behind.map(|object| object.0);
        let visit = |index: u32, primitive: &Primitive, inner: &mut C| match self.shadow_role(ObjectId(index)) {
            _ if Some(index) == left_behind => ControlFlow::Continue(()),
            ShadowRole::Ignored => ControlFlow::Continue(()),
            // An opaque object blocks the light wherever it is hit: one any-hit test.
            ShadowRole::Opaque if primitive.occluded_counted(ray, t_max, inner) => {
                through = Color::BLACK;
                ControlFlow::Break(())
            }
            ShadowRole::Opaque => ControlFlow::Continue(()),
            ShadowRole::Transparent => primitive.for_each_hit_counted(ray, t_max, inner, &mut |candidate| {
                self.attenuate(&mut through, ObjectId(index), ray, &candidate)
            }),
        };
        let _ = match cells {
            Some(cells) => self.aggregate.for_each_primitive_seen_from(cells, ray, t_max, stats, visit),
            None => self.aggregate.for_each_primitive_along(ray, t_max, stats, visit),
        };
        if let Some(motion) = &self.motion
            && !through.is_black()
        {
            self.moving_transmittance(motion, &mut through, left_behind, ray, time, t_max, stats);
        }
        through
    }

    /// One crossing of a shadow feeler through a surface that may let light through:
    /// multiplies its transparency into `through`, and breaks once nothing gets through.
    #[inline]
    pub(super) fn attenuate(
        &self,
        through: &mut Color,
        object: ObjectId,
        ray: &Ray,
        candidate: &Candidate,
    ) -> ControlFlow<()> {
        let material = self.material_at(object, candidate.part);
        if !material.is_transparent() {
            *through = Color::BLACK;
            return ControlFlow::Break(());
        }
        if let Some(interior) = self.interior_of(object)
            && self.is_inside_higher_priority(ray.at(candidate.t), &interior)
        {
            return ControlFlow::Continue(());
        }
        *through *= material.transparency;
        if through.is_black() { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
    }

    /// Whether anything that casts shadows is hit with `0 < t < t_max`, stopping at the
    /// first hit found (pure any-hit).
    /// Moving objects are where they are at the frame (time 0).
    pub fn occluded<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> bool {
        let casts_shadow = |primitive| self.object(ObjectId(primitive)).casts_shadow;
        self.aggregate.any_hit(ray, t_max, stats, casts_shadow)
            || self.motion.as_ref().is_some_and(|motion| {
                self.for_each_moving_crossing(
                    motion,
                    ray,
                    0.0,
                    t_max,
                    stats,
                    |index, primitive, moved, shift, inner| {
                        if casts_shadow(index) && primitive.occluded_counted(moved, t_max - shift, inner) {
                            ControlFlow::Break(())
                        } else {
                            ControlFlow::Continue(())
                        }
                    },
                )
                .is_break()
            })
    }

    /// Every surface crossing with `0 < t < t_max`, in no order, as the object, the part of
    /// it that was hit (a mesh's triangle) and `t`: for rules that need the whole list, as The
    /// Ray Tracer Challenge's refractive indices do. Moving objects are where they are at
    /// the frame (time 0).
    pub fn for_each_crossing<F>(&self, ray: &Ray, t_max: f32, mut visit: F)
    where
        F: FnMut(ObjectId, u32, f32),
    {
        let _ = self.aggregate.for_each_hit(ray, t_max, &mut crate::bvh::Uncounted, |primitive, candidate| {
            visit(ObjectId(primitive), candidate.part, candidate.t);
            ControlFlow::Continue(())
        });
        if let Some(motion) = &self.motion {
            let stats = &mut crate::bvh::Uncounted;
            let _ =
                self.for_each_moving_crossing(motion, ray, 0.0, t_max, stats, |index, primitive, moved, shift, _| {
                    primitive.for_each_hit(moved, t_max - shift, &mut |candidate| {
                        visit(ObjectId(index), candidate.part, candidate.t + shift);
                        ControlFlow::Continue(())
                    })
                });
        }
    }

    /// The object a ray cannot meet again when it starts on `object`'s surface, whose
    /// outward geometric normal there is `outward_normal`, and goes in `direction`: the
    /// object itself where its shape is flat, or convex and the ray leaves outwards
    /// ([`Reentry`]); `None` where the ray may cross it again. The queries skip it, which
    /// saves a test that could only miss.
    #[inline(always)]
    pub fn left_behind(&self, object: ObjectId, outward_normal: Vec3A, direction: Vec3A) -> Option<ObjectId> {
        match self.reentries[object.0 as usize] {
            Reentry::Never => Some(object),
            Reentry::Inwards if direction.dot(outward_normal) > 0.0 => Some(object),
            Reentry::Inwards | Reentry::Possible => None,
        }
    }

    fn is_inside_higher_priority(&self, point: Vec3A, interior: &Interior) -> bool {
        self.prioritized_interiors
            .iter()
            .take_while(|other| other.priority > interior.priority)
            .any(|other| self.primitives()[other.object.0 as usize].contains(point))
    }
}
