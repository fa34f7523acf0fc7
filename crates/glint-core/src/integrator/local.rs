//! The local illumination of one hit: the seed's emissive, ambient, and for each light not
//! in shadow, the light's own ambient, Lambert diffuse and a specular highlight.

use super::Tracer;
use super::counters::RayCounters;
use super::media::MediaStack;
use super::recorder::{FeelerOutcome, LightContribution, TraceRecorder};
use super::stream::{SamplePurpose, SampleStream};
use crate::bvh::Uncounted;
use crate::geometry::SurfaceHit;
use crate::light::{AreaSampling, DELTA_SAMPLE, LightSample, LightTarget};
use crate::material::{Material, SpecularModel};
use crate::math::fresnel::conductor_reflectance_rgb;
use crate::math::optics::reflect;
use crate::math::{Color, Ray, Vec3A, spawn_ray, spawn_ray_to};
use crate::scene::ObjectId;
use crate::texture::TextureContext;

/// A hit as shading sees it: normals already facing the incoming ray.
#[derive(Clone, Copy, Debug)]
pub(super) struct ShadingPoint {
    pub point: Vec3A,
    pub point_error: Vec3A,
    pub geometric_normal: Vec3A,
    pub shading_normal: Vec3A,
    /// Unit vector towards the viewer, `-I`.
    pub to_viewer: Vec3A,
    /// The object hit, and its outward geometric normal (before any flip), for
    /// [`crate::scene::Scene::left_behind`].
    pub object: ObjectId,
    pub outward_normal: Vec3A,
    /// The ray's time in the shutter interval, which its feelers keep.
    pub time: f32,
}

impl Tracer<'_> {
    /// The seed's local colour at a hit: emissive and ambient, then each light's share, or
    /// nothing at a hit from inside a transparent object ("normally do not add any local
    /// color contribution"), unless the options ask for it.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn local_color<R: TraceRecorder>(
        &self,
        at: &ShadingPoint,
        hit: &SurfaceHit,
        material: &Material,
        inside: bool,
        media: &MediaStack,
        stream: &SampleStream,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let shaded = !(inside && material.is_transparent() && !self.options.shade_inside);
        if !shaded {
            recorder.local(false, Color::BLACK, Color::BLACK);
            return Color::BLACK;
        }
        let surface_color = material.color.evaluate(&TextureContext::at(hit));
        // "Add emissive and ambient component to color."
        let emissive_and_ambient = self.emissive_and_ambient(material, surface_color);
        recorder.local(true, surface_color, emissive_and_ambient);
        let mut color = Color::BLACK;
        color += emissive_and_ambient;
        // "For each light source ... add ambient (due to light source), reflected and
        // specular local illumination to color."
        // A metal's highlight is tinted by its own Fresnel reflectance towards the viewer.
        let specular = match material.conductor {
            Some(conductor) => {
                let cos_view = at.shading_normal.dot(at.to_viewer).clamp(0.0, 1.0);
                material.specular
                    * conductor_reflectance_rgb(cos_view, conductor.n, conductor.k, self.medium_ior(media))
            }
            None => material.specular,
        };
        color += self.direct_light(at, material, surface_color, specular, media, stream, counters, recorder);
        color
    }

    /// Emissive plus ambient: "add emissive and ambient component to color".
    #[inline]
    pub(super) fn emissive_and_ambient(&self, material: &Material, surface_color: Color) -> Color {
        material.emissive + self.scene.environment().ambient * material.ambient * surface_color
    }

    /// "For each light source: if not in shadow (generate shadow ray to determine if in
    /// shadow), add ambient (due to light source), reflected and specular local illumination."
    /// Each light is asked for [`crate::light::Light::feelers`] samples
    /// ([`crate::light::Light::sample_incident`]), each a shadow feeler of its own, and adds
    /// the mean of their estimates, `radiance / pdf`: a delta light's one certain sample is
    /// exactly the seed's one feeler, and an area light's strata are `area.rs`'s, with their
    /// numbers from `stream`. `specular` is the material's highlight colour (a metal's tinted
    /// by its Fresnel reflectance), and `media` those the hit is in, where the feelers start.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn direct_light<R: TraceRecorder>(
        &self,
        at: &ShadingPoint,
        material: &Material,
        surface_color: Color,
        specular: Color,
        media: &MediaStack,
        stream: &SampleStream,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let surface = SurfaceTerms { material, surface_color, specular };
        let mut color = Color::BLACK;
        for (index, light) in self.scene.lights().iter().enumerate() {
            match light.area_sampling() {
                // A delta light's one sample is certain: no number is drawn for it.
                None => {
                    let Some(sample) = light.sample_incident(at.point, DELTA_SAMPLE) else { continue };
                    let light_ambient = light.ambient() * material.ambient * surface_color;
                    let share = SampleShare { light: index, sample: 0, samples: 1 };
                    color += self.light_sample(
                        &share,
                        &sample,
                        sample.radiance,
                        light_ambient,
                        Shadow::Feel,
                        at,
                        &surface,
                        media,
                        counters,
                        recorder,
                    );
                }
                Some(sampling) => {
                    color += self.area_light(index, light, sampling, at, &surface, media, stream, counters, recorder);
                }
            }
        }
        color
    }

    /// One sample of a light at a hit: its ambient, diffuse and highlight where its feeler
    /// (cast here, or `shadow`'s known transmittance) lets light through, recorded. `radiance`
    /// and `light_ambient` are the sample's share of the light's.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn light_sample<R: TraceRecorder>(
        &self,
        share: &SampleShare,
        sample: &LightSample,
        radiance: Color,
        light_ambient: Color,
        shadow: Shadow,
        at: &ShadingPoint,
        surface: &SurfaceTerms,
        media: &MediaStack,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let n_dot_l = at.shading_normal.dot(sample.to_light);
        let lights_surface = n_dot_l > 0.0 && !radiance.is_black();
        let mut contribution = LightContribution {
            light: share.light,
            sample: share.sample,
            samples: share.samples,
            target: sample.target,
            feeler: None,
            blended: matches!(shadow, Shadow::Blended(_)),
            ambient: Color::BLACK,
            diffuse: Color::BLACK,
            specular: Color::BLACK,
        };
        if !lights_surface && light_ambient.is_black() {
            // Nothing this light could add: save the feeler.
            recorder.light(&contribution);
            return Color::BLACK;
        }
        let (through, outcome) = match shadow {
            Shadow::Feel => {
                let through = self.shadow_feeler::<R>(share.light, at, sample.target, media, counters);
                (through, count_outcome(through, counters))
            }
            Shadow::Cast(through) | Shadow::Blended(through) => (through, outcome_of(through)),
        };
        contribution.feeler = Some(outcome);
        let mut color = Color::BLACK;
        // In shadow only the ambient terms remain: the global one, added before.
        if outcome != FeelerOutcome::Blocked {
            contribution.ambient = through * light_ambient;
            if lights_surface {
                let arriving = through * radiance;
                let material = surface.material;
                contribution.diffuse = arriving * (surface.surface_color * (material.diffuse * n_dot_l));
                contribution.specular = arriving * (surface.specular * highlight(material, at, sample.to_light));
            }
            color += contribution.ambient;
            color += contribution.diffuse;
            color += contribution.specular;
        }
        recorder.light(&contribution);
        color
    }

    /// One shadow feeler to a light, starting in `media`: what fraction of its light arrives.
    #[inline(always)]
    pub(super) fn shadow_feeler<R: TraceRecorder>(
        &self,
        light: usize,
        at: &ShadingPoint,
        target: LightTarget,
        media: &MediaStack,
        counters: &mut RayCounters,
    ) -> Color {
        counters.shadow += 1;
        let (feeler, t_max): (Ray, f32) = match target {
            LightTarget::Point(position) => {
                (spawn_ray_to(at.point, at.point_error, at.geometric_normal, position), 1.0)
            }
            LightTarget::Direction(to_light) => {
                (spawn_ray(at.point, at.point_error, at.geometric_normal, to_light), f32::INFINITY)
            }
        };
        let left_behind = self.scene.left_behind(at.object, at.outward_normal, feeler.direction);
        if self.optics.ordered_feelers {
            return if R::COUNT_TRAVERSAL {
                let stats = &mut counters.shadow_traversal;
                self.scene.ordered_transmittance_to_light(light, &feeler, at.time, t_max, left_behind, media, stats)
            } else {
                let time = at.time;
                self.scene.ordered_transmittance_to_light(
                    light,
                    &feeler,
                    time,
                    t_max,
                    left_behind,
                    media,
                    &mut Uncounted,
                )
            };
        }
        if R::COUNT_TRAVERSAL {
            self.scene.transmittance_to_light(
                light,
                &feeler,
                at.time,
                t_max,
                left_behind,
                &mut counters.shadow_traversal,
            )
        } else {
            self.scene.transmittance_to_light(light, &feeler, at.time, t_max, left_behind, &mut Uncounted)
        }
    }
}

/// What a feeler's transmittance `through` means, counted.
#[inline(always)]
pub(super) fn count_outcome(through: Color, counters: &mut RayCounters) -> FeelerOutcome {
    if through.is_black() {
        counters.shadow_blocked += 1;
        FeelerOutcome::Blocked
    } else if through == Color::WHITE {
        counters.shadow_free += 1;
        FeelerOutcome::Free
    } else {
        counters.shadow_attenuated += 1;
        FeelerOutcome::Attenuated(through)
    }
}

/// What a transmittance known without a feeler of its own means (not counted).
#[inline]
pub(super) fn outcome_of(through: Color) -> FeelerOutcome {
    if through.is_black() {
        FeelerOutcome::Blocked
    } else if through == Color::WHITE {
        FeelerOutcome::Free
    } else {
        FeelerOutcome::Attenuated(through)
    }
}

/// How one sample's shadow is found.
#[derive(Clone, Copy)]
pub(super) enum Shadow {
    /// By a feeler of its own, cast and counted.
    Feel,
    /// A feeler's, cast (and counted) before: an adaptive light's corner.
    Cast(Color),
    /// An adaptive light's blend of agreeing corners: no feeler of its own.
    Blended(Color),
}

/// Which sample of which light a contribution is: sample `sample` of `samples`.
pub(super) struct SampleShare {
    pub light: usize,
    pub sample: u32,
    pub samples: u32,
}

/// The material's terms at a hit that each light's share is made of.
#[derive(Clone, Copy)]
pub(super) struct SurfaceTerms<'a> {
    pub material: &'a Material,
    pub surface_color: Color,
    /// The highlight colour (a metal's tinted by its Fresnel reflectance).
    pub specular: Color,
}

/// The point of the unit square that feeler `feeler` to area light `light` samples: its
/// stratum, jittered by the stream's numbers for it ([`AreaSampling::stratum`]).
#[inline]
pub(super) fn area_sample(sampling: &AreaSampling, light: usize, feeler: u32, stream: &SampleStream) -> [f32; 2] {
    let numbers = if sampling.jitter {
        stream.get_2d(SamplePurpose::Light { light: light as u32, feeler })
    } else {
        DELTA_SAMPLE
    };
    sampling.stratum(feeler, numbers)
}

/// The specular factor for a light at unit direction `to_light`.
#[inline]
pub(super) fn highlight(material: &Material, at: &ShadingPoint, to_light: Vec3A) -> f32 {
    if material.specular.is_black() {
        return 0.0;
    }
    let alignment = match material.specular_model {
        // Phong: the light vector mirrored about the normal, R = 2 (N . L) N - L, against V.
        SpecularModel::Phong => reflect(-to_light, at.shading_normal).dot(at.to_viewer),
        // Blinn: the normal against the half vector H = (L + V) / |L + V|.
        SpecularModel::BlinnPhong => match (to_light + at.to_viewer).try_normalize() {
            Some(half) => at.shading_normal.dot(half),
            None => 0.0,
        },
    };
    if alignment > 0.0 { alignment.powf(material.shininess) } else { 0.0 }
}
