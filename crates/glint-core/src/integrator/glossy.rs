//! Glossy reflection and refraction (Cook, Porter and Carpenter 1984, "Distributed ray
//! tracing"): a rough surface's reflected (or refracted) ray spread into several over a Phong
//! lobe about the mirror (or refracted) direction ([`crate::math::lobe`] says which lobe and
//! why), each weighted `1 / N` of the coefficient, so that their mean stands for the one ray
//! of the seed. A smooth surface (roughness 0) never comes here: its ray is the seed's, bit
//! for bit.
//!
//! Each glossy ray draws its two numbers from the hit's stream,
//! [`SamplePurpose::Lobe`]` { sample }`, stratified over the `N` rays
//! ([`crate::math::lobe::stratified`]), and its subtree draws from a path of its own
//! ([`super::SampleStream::glossy_child`]). `N` shrinks with depth
//! ([`crate::material::glossy_rays_at_depth`]): the ray tree stays a tree, its size bounded.
//!
//! A direction of the lobe that falls on the wrong side of the surface (below it for a
//! reflection, back on the incident side for a refraction) is mirrored across the tangent
//! plane rather than dropped: dropping it would darken a rough surface at grazing angles,
//! so the coefficient would no longer be what the glossy rays add up to, and the mirrored
//! direction stays in the medium the ray was given.

use super::counters::RayCounters;
use super::local::ShadingPoint;
use super::media::MediaStack;
use super::recorder::{RayKind, TraceRecorder};
use super::stream::SamplePurpose;
use super::{RayState, Tracer};
use crate::material::glossy_rays_at_depth;
use crate::math::lobe::{PhongLobe, stratified};
use crate::math::{Color, Vec3A, spawn_ray};

/// What a rough surface spreads: the lobe's roughness and the rays a first hit sends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Gloss {
    pub roughness: f32,
    pub glossy_samples: u32,
}

impl Tracer<'_> {
    /// The share of the colour of the glossy rays of `kind` about `axis` (the mirror or
    /// refracted direction), into `media`, weighted together by `coefficient`; `None` where
    /// none is traced. The weight cutoff applies to them together, as to the one ray they
    /// stand for.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn glossy<R: TraceRecorder>(
        &self,
        kind: RayKind,
        axis: Vec3A,
        gloss: Gloss,
        state: &RayState,
        at: &ShadingPoint,
        media: MediaStack,
        coefficient: Color,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Option<Color> {
        let child = self.child(state, kind, coefficient, media, counters, recorder)?;
        let count = glossy_rays_at_depth(gloss.glossy_samples, state.depth);
        let lobe = PhongLobe::from_roughness(gloss.roughness);
        let axis = axis.normalize();
        let share = coefficient * (1.0 / count as f32);
        recorder.glossy(kind, count, gloss.roughness);
        let mut sum = Color::BLACK;
        for sample in 0..count {
            let numbers = stratified(sample, count, state.stream.get_2d(SamplePurpose::Lobe { sample }));
            let mut direction = lobe.sample(axis, numbers);
            let side = direction.dot(at.geometric_normal);
            let wrong_side = match kind {
                RayKind::Refracted => side > 0.0,
                RayKind::Reflected | RayKind::Camera => side < 0.0,
            };
            if wrong_side {
                direction -= 2.0 * side * at.geometric_normal;
            }
            let ray = spawn_ray(at.point, at.point_error, at.geometric_normal, direction);
            let glossy_state = RayState {
                coefficient: share,
                weight: state.weight * share,
                left_behind: self.scene.left_behind(at.object, at.outward_normal, direction),
                stream: state.stream.glossy_child(kind, sample),
                ..child
            };
            match kind {
                RayKind::Refracted => counters.refracted += 1,
                RayKind::Reflected | RayKind::Camera => counters.reflected += 1,
            }
            counters.glossy += 1;
            sum += self.trace(&ray, &glossy_state, counters, recorder);
        }
        Some(coefficient * (sum * (1.0 / count as f32)))
    }
}
