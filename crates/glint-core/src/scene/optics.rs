//! What a scene's optics (issue 30) need prepared: whether any medium absorbs, the wavelength
//! bands of each dispersive material, and shadow feelers that cross media in order.
//!
//! A feeler through a scene with no Fresnel or absorbing transparent material takes
//! [`Scene::transmittance_to_light`]'s unordered walk, the seed's product of transparencies.
//! Where a transparent material has Fresnel on or its medium absorbs, the crossings are
//! sorted along the feeler and walked with the media stack, as a refracted ray would cross
//! them: each real interface keeps `transparency * (1 - F)` with `F` for the feeler's angle
//! and the indices either side (taken from the rarer side, so that a straight feeler never
//! meets total internal reflection), each stretch inside a medium keeps what the medium lets
//! through over its length, and a surface inside a higher-priority medium is a false hit
//! (Schmidt and Budge 2002), as it is for every other ray. Feelers still go straight.

use super::{ObjectId, Scene, SceneMotion, ShadowRole};
use crate::accel::FeelerCells;
use crate::bvh::TraversalCounter;
use crate::geometry::{Candidate, Primitive, SurfaceHit, UvNeed};
use crate::integrator::MediaStack;
use crate::material::{Absorption, Material};
use crate::math::spectrum::{Cauchy, SpectralBand, spectral_bands};
use crate::math::{Color, Ray};
use arrayvec::ArrayVec;
use std::ops::ControlFlow;

/// The optics a scene's materials ask for, prepared when it is built.
#[derive(Clone, Debug, Default)]
pub(super) struct SceneOptics {
    /// Some medium absorbs: rays look up the medium they travel in.
    pub has_absorption: bool,
    /// Some transparent material has Fresnel on or absorbs: feelers cross media in order.
    pub ordered_feelers: bool,
    /// Some material disperses.
    pub has_dispersion: bool,
    /// Each material's wavelength bands; empty for a material without dispersion.
    pub spectral_bands: Vec<Vec<SpectralBand>>,
    /// Each dispersive material's index as a function of wavelength, fitted once.
    pub cauchy: Vec<Option<Cauchy>>,
}

impl SceneOptics {
    pub fn of(materials: &[Material]) -> Self {
        Self {
            has_absorption: materials
                .iter()
                .any(|material| material.is_transparent() && !material.absorption.is_none()),
            ordered_feelers: materials.iter().any(|material| {
                material.is_transparent() && (material.fresnel.is_on() || !material.absorption.is_none())
            }),
            has_dispersion: materials.iter().any(|material| material.dispersion.is_some()),
            cauchy: materials
                .iter()
                .map(|material| material.dispersion.map(|dispersion| dispersion.cauchy(material.ior)))
                .collect(),
            spectral_bands: materials
                .iter()
                .map(|material| {
                    material.dispersion.map_or_else(Vec::new, |dispersion| spectral_bands(dispersion.samples))
                })
                .collect(),
        }
    }
}

/// One crossing of a feeler through a surface that may let light through.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    object: ObjectId,
    candidate: Candidate,
}

/// Crossings kept on the stack before a feeler's list goes to the heap.
const CROSSINGS_ON_STACK: usize = 32;

impl Scene {
    /// Whether some medium of the scene absorbs light.
    #[inline]
    pub fn has_absorption(&self) -> bool {
        self.optics.has_absorption
    }

    /// Whether some material of the scene disperses.
    #[inline]
    pub fn has_dispersion(&self) -> bool {
        self.optics.has_dispersion
    }

    /// Whether feelers cross media in order (see this module's notes): what the integrator asks
    /// before it sends one.
    #[inline]
    pub fn has_ordered_feelers(&self) -> bool {
        self.optics.ordered_feelers
    }

    /// Cauchy's fit of the index of the medium of `object`'s interior, where it disperses.
    #[inline]
    pub fn cauchy_of(&self, object: ObjectId) -> Option<Cauchy> {
        self.optics.cauchy[self.object(object).material.0 as usize]
    }

    /// The wavelength bands of the medium of `object`'s interior; none where it is clear
    /// or `None` (the space between objects).
    pub fn spectral_bands_of(&self, object: Option<ObjectId>) -> &[SpectralBand] {
        object.map_or(&[][..], |object| self.optics.spectral_bands[self.object(object).material.0 as usize].as_slice())
    }

    /// A feeler's transmittance with its crossings taken in order from `media` (see the
    /// module's notes). The feelers of a scene without these optics never come here.
    #[inline]
    pub(super) fn ordered_transmittance<C: TraversalCounter>(
        &self,
        cells: Option<&FeelerCells>,
        left_behind: Option<ObjectId>,
        ray: &Ray,
        t_max: f32,
        media: &MediaStack,
        stats: &mut C,
    ) -> Color {
        let mut on_stack: ArrayVec<Crossing, CROSSINGS_ON_STACK> = ArrayVec::new();
        let mut on_heap: Vec<Crossing> = Vec::new();
        let mut blocked = false;
        let left_behind = left_behind.map(|object| object.0);
        let visit = |index: u32, primitive: &Primitive, inner: &mut C| match self.shadow_role(ObjectId(index)) {
            _ if Some(index) == left_behind => ControlFlow::Continue(()),
            ShadowRole::Ignored => ControlFlow::Continue(()),
            ShadowRole::Opaque if primitive.occluded_counted(ray, t_max, inner) => {
                blocked = true;
                ControlFlow::Break(())
            }
            ShadowRole::Opaque => ControlFlow::Continue(()),
            ShadowRole::Transparent => primitive.for_each_hit_counted(ray, t_max, inner, &mut |candidate| {
                if !self.material_at(ObjectId(index), candidate.part).is_transparent() {
                    blocked = true;
                    return ControlFlow::Break(());
                }
                let crossing = Crossing { object: ObjectId(index), candidate };
                if let Err(full) = on_stack.try_push(crossing) {
                    on_heap.push(full.element());
                }
                ControlFlow::Continue(())
            }),
        };
        let _ = match cells {
            Some(cells) => self.aggregate.for_each_primitive_seen_from(cells, ray, t_max, stats, visit),
            None => self.aggregate.for_each_primitive_along(ray, t_max, stats, visit),
        };
        if blocked {
            return Color::BLACK;
        }
        let crossings: &mut [Crossing] = if on_heap.is_empty() {
            on_stack.as_mut_slice()
        } else {
            on_heap.extend(on_stack.iter().copied());
            on_heap.as_mut_slice()
        };
        crossings.sort_unstable_by(|a, b| a.candidate.t.total_cmp(&b.candidate.t));
        self.walk_crossings(crossings, ray, t_max, *media, |crossing| {
            let index = crossing.object.0;
            self.primitives()[index as usize].surface_hit_with(ray, &crossing.candidate, index, UvNeed::Unneeded)
        })
    }

    /// [`Scene::ordered_transmittance`] at `time` in a scene with moving objects: the still
    /// objects' crossings, then the moving objects' where they are then, in order. Out of
    /// line, and a function of its own, so the feelers of a still keep their code.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub(super) fn ordered_transmittance_in_motion<C: TraversalCounter>(
        &self,
        motion: &SceneMotion,
        cells: Option<&FeelerCells>,
        left_behind: Option<ObjectId>,
        ray: &Ray,
        time: f32,
        t_max: f32,
        media: &MediaStack,
        stats: &mut C,
    ) -> Color {
        let mut on_stack: ArrayVec<Crossing, CROSSINGS_ON_STACK> = ArrayVec::new();
        let mut on_heap: Vec<Crossing> = Vec::new();
        let mut blocked = false;
        let left_behind = left_behind.map(|object| object.0);
        // A crossing's `t` is of `ray`; a moving object's are found along the ray mapped to
        // where its primitive is, `shift` behind.
        let mut visit = |index: u32, primitive: &Primitive, ray: &Ray, shift: f32, inner: &mut C| {
            let t_max = t_max - shift;
            match self.shadow_role(ObjectId(index)) {
                _ if Some(index) == left_behind => ControlFlow::Continue(()),
                ShadowRole::Ignored => ControlFlow::Continue(()),
                ShadowRole::Opaque if primitive.occluded_counted(ray, t_max, inner) => {
                    blocked = true;
                    ControlFlow::Break(())
                }
                ShadowRole::Opaque => ControlFlow::Continue(()),
                ShadowRole::Transparent => primitive.for_each_hit_counted(ray, t_max, inner, &mut |candidate| {
                    if !self.material_at(ObjectId(index), candidate.part).is_transparent() {
                        blocked = true;
                        return ControlFlow::Break(());
                    }
                    let candidate = Candidate { t: candidate.t + shift, ..candidate };
                    let crossing = Crossing { object: ObjectId(index), candidate };
                    if let Err(full) = on_stack.try_push(crossing) {
                        on_heap.push(full.element());
                    }
                    ControlFlow::Continue(())
                }),
            }
        };
        let still = |index: u32, primitive: &Primitive, inner: &mut C| visit(index, primitive, ray, 0.0, inner);
        let flow = match cells {
            Some(cells) => self.aggregate.for_each_primitive_seen_from(cells, ray, t_max, stats, still),
            None => self.aggregate.for_each_primitive_along(ray, t_max, stats, still),
        };
        if flow.is_continue() {
            let _ = self.for_each_moving_crossing(motion, ray, time, t_max, stats, visit);
        }
        if blocked {
            return Color::BLACK;
        }
        let crossings: &mut [Crossing] = if on_heap.is_empty() {
            on_stack.as_mut_slice()
        } else {
            on_heap.extend(on_stack.iter().copied());
            on_heap.as_mut_slice()
        };
        crossings.sort_unstable_by(|a, b| a.candidate.t.total_cmp(&b.candidate.t));
        self.walk_crossings(crossings, ray, t_max, *media, |crossing| {
            let (index, candidate, uv) = (crossing.object.0, &crossing.candidate, UvNeed::Unneeded);
            let primitives = self.primitives();
            motion
                .surface_hit(primitives, ray, time, index, candidate, uv)
                .unwrap_or_else(|| primitives[index as usize].surface_hit_with(ray, candidate, index, uv))
        })
    }

    /// The product along the feeler, crossing by crossing in order.
    /// `surface` is where a crossing's surface is (a moving object's, at the feeler's time).
    fn walk_crossings(
        &self,
        crossings: &[Crossing],
        ray: &Ray,
        t_max: f32,
        mut media: MediaStack,
        surface: impl Fn(&Crossing) -> SurfaceHit,
    ) -> Color {
        let outside_ior = self.environment.outside_ior;
        let interior_of = |object| self.interior_of(object);
        let speed = ray.direction.length();
        let unit_direction = ray.direction / speed;
        let mut through = Color::WHITE;
        let mut t_before = 0.0;
        for crossing in crossings {
            through *= self.absorbed_between(&media, t_before, crossing.candidate.t, speed);
            t_before = crossing.candidate.t;
            let material = self.material_at(crossing.object, crossing.candidate.part);
            let hit = surface(crossing);
            let entering = hit.is_front_face(ray.direction);
            let normal = if entering { hit.shading_normal } else { -hit.shading_normal };
            let cos_incident = (-unit_direction.dot(normal)).clamp(0.0, 1.0);
            let (mu1, mu2) = match self.interior_of(crossing.object) {
                Some(interior) => {
                    let transition = if entering {
                        media.enter(interior, outside_ior, interior_of)
                    } else {
                        media.leave(interior, outside_ior, interior_of)
                    };
                    media = transition.after;
                    if transition.is_false_hit {
                        continue;
                    }
                    (transition.mu1, transition.mu2)
                }
                // An open surface bounds no medium: the indices are the medium's and its own.
                None => (media.ior(outside_ior, interior_of), material.ior),
            };
            // F from the rarer side: a straight feeler meets the far face of a glass at an
            // angle no refracted light would, and by Fresnel's reciprocity (the same F either
            // way along a real path, Hecht, Optics 4.6.3) the angle it makes is taken as the
            // one outside, so it never meets total internal reflection.
            let (rarer, denser) = if mu1 <= mu2 { (mu1, mu2) } else { (mu2, mu1) };
            let reflectance =
                crate::integrator::dielectric_reflectance_by(material.fresnel, cos_incident, rarer, denser);
            through *= material.transparency * (1.0 - reflectance);
            if through.is_black() {
                return Color::BLACK;
            }
        }
        through * self.absorbed_between(&media, t_before, t_max, speed)
    }

    /// What the medium `media` is in keeps over the feeler from `t_from` to `t_to`.
    #[inline]
    fn absorbed_between(&self, media: &MediaStack, t_from: f32, t_to: f32, speed: f32) -> Color {
        if !self.optics.has_absorption {
            return Color::WHITE;
        }
        self.medium_absorption(media)
            .map_or(Color::WHITE, |absorption| absorption.transmittance((t_to - t_from) * speed))
    }

    /// The absorption of the medium a ray inside `media` is in; `None` where it is clear.
    /// What rays and feelers alike ask for each stretch they travel.
    pub fn medium_absorption(&self, media: &MediaStack) -> Option<&Absorption> {
        let current = media.current(|object| self.interior_of(object))?;
        let absorption = &self.material_of(current.object).absorption;
        (!absorption.is_none()).then_some(absorption)
    }
}
