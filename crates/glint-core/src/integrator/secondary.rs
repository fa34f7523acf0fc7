//! The seed's two secondary rays of a hit: "if (material is reflective)" the reflected ray,
//! "if (material is transparent) if (not total internal reflection)" the refracted one, each
//! traced by [`Tracer::trace`] and weighted by its coefficient. Each is its own step: a rough
//! surface's ray is spread over a lobe there (`glossy.rs`) rather than in [`Tracer::trace`].

use super::counters::RayCounters;
use super::glossy::Gloss;
use super::local::ShadingPoint;
use super::media::MediaStack;
use super::media::Transition;
use super::optics::{Spectrum, dielectric_reflectance_by};
use super::recorder::{Interface, RayKind, TraceRecorder};
use super::stream::SamplePurpose;
use super::{Found, RayState, Tracer, Transmission};
use crate::material::Material;
use crate::math::optics::{reflect, refract};
use crate::math::spectrum::SpectralBand;
use crate::math::{Color, Ray, spawn_ray};

impl Tracer<'_> {
    /// "if (material is reflective): reflectedRay = build reflected ray;
    /// color += material reflective coefficient * TraceRay(reflectedRay)": the reflected
    /// ray's share of the colour, or `None` where none is traced (the weight is zero or
    /// below the cutoff). `weight` is the material's reflective coefficient, with the
    /// transparency added under total internal reflection ([`super::TirMode::Reflect`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn reflected<R: TraceRecorder>(
        &self,
        ray: &Ray,
        state: &RayState,
        at: &ShadingPoint,
        media: MediaStack,
        weight: Color,
        material: &Material,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Option<Color> {
        if material.reflect_roughness > 0.0 {
            let axis = reflect(ray.direction, at.shading_normal);
            let gloss = Gloss { roughness: material.reflect_roughness, glossy_samples: material.glossy_samples };
            return self.glossy(RayKind::Reflected, axis, gloss, state, at, media, weight, counters, recorder);
        }
        let mut child = self.child(state, RayKind::Reflected, weight, media, counters, recorder)?;
        let direction = reflect(ray.direction, at.shading_normal).normalize();
        let reflected = spawn_ray(at.point, at.point_error, at.geometric_normal, direction);
        child.left_behind = self.scene.left_behind(at.object, at.outward_normal, direction);
        counters.reflected += 1;
        Some(weight * self.trace(&reflected, &child, counters, recorder))
    }

    /// "if (material is transparent) if (not total internal reflection): refractedRay =
    /// build refracted ray; color += material transparency coefficient *
    /// TraceRay(refractedRay)": the refracted ray's share of the colour (`refracted`, into
    /// `media`, from [`Tracer::transmission`]), or `None` where none is traced.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn refracted<R: TraceRecorder>(
        &self,
        refracted: &Ray,
        media: MediaStack,
        state: &RayState,
        at: &ShadingPoint,
        transparency: Color,
        material: &Material,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Option<Color> {
        if material.transmit_roughness > 0.0 {
            let gloss = Gloss { roughness: material.transmit_roughness, glossy_samples: material.glossy_samples };
            return self.glossy(
                RayKind::Refracted,
                refracted.direction,
                gloss,
                state,
                at,
                media,
                transparency,
                counters,
                recorder,
            );
        }
        let mut child = self.child(state, RayKind::Refracted, transparency, media, counters, recorder)?;
        child.left_behind = self.scene.left_behind(at.object, at.outward_normal, refracted.direction);
        counters.refracted += 1;
        Some(transparency * self.trace(refracted, &child, counters, recorder))
    }

    /// The state of a child ray of `kind` weighted by `coefficient`, or `None` when it could
    /// add nothing visible: the coefficient is zero, or the weight has fallen below the cutoff.
    #[inline(always)]
    pub(super) fn child<R: TraceRecorder>(
        &self,
        parent: &RayState,
        kind: RayKind,
        coefficient: Color,
        media: MediaStack,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Option<RayState> {
        if coefficient.is_black() {
            return None;
        }
        let weight = parent.weight * coefficient;
        if weight.max_channel() < self.options.min_weight {
            counters.pruned += 1;
            recorder.pruned(kind, weight);
            return None;
        }
        Some(RayState {
            kind,
            depth: parent.depth + 1,
            coefficient,
            weight,
            media,
            left_behind: None,
            stream: parent.stream.child(kind),
            spectrum: parent.spectrum,
            time: parent.time,
        })
    }

    /// The refracted ray by the seed's formula, or total internal reflection. An open
    /// surface (a triangle) bounds no medium: light passes it unbent, as through a film.
    /// White light meeting a dispersive medium is split instead ([`Transmission::Dispersed`]);
    /// a ray of one wavelength refracts by the indices at its wavelength.
    #[inline(always)]
    pub(super) fn transmission<R: TraceRecorder>(
        &self,
        ray: &Ray,
        found: &Found,
        at: &ShadingPoint,
        is_transparent: bool,
        spectrum: Spectrum,
        recorder: &mut R,
    ) -> Transmission {
        if !is_transparent {
            return Transmission::None;
        }
        let (direction, media) = match &found.transition {
            Some(transition) if spectrum == Spectrum::White && self.is_dispersive(&found.media, transition) => {
                recorder.interface(Interface::Refraction { mu1: transition.mu1, mu2: transition.mu2 });
                return Transmission::Dispersed { transition: *transition };
            }
            Some(transition) => {
                // At the ray's wavelength already (`Tracer::nearest_hit`).
                let (mu1, mu2) = (transition.mu1, transition.mu2);
                match refract(ray.direction, at.shading_normal, mu1 / mu2) {
                    Some(direction) => {
                        recorder.interface(Interface::Refraction { mu1, mu2 });
                        (direction.normalize(), transition.after)
                    }
                    None => {
                        recorder.interface(Interface::TotalInternalReflection { mu1, mu2 });
                        return Transmission::TotalInternalReflection;
                    }
                }
            }
            None => {
                recorder.interface(Interface::ThinSheet);
                (ray.direction, found.media)
            }
        };
        let refracted = spawn_ray(at.point, at.point_error, at.geometric_normal, direction);
        Transmission::Refracted { ray: refracted, media }
    }

    /// White light refracted into or out of a dispersive medium (`transition`, from the stack
    /// `before`): one refracted
    /// ray a wavelength band of the material's (`dispersion_samples` bands, whose colours sum
    /// to white), each bent by the indices at its wavelength (Cauchy's fit) and weighted by
    /// its band's colour, the transparency and, with Fresnel on, its own `1 - F`; a band under
    /// total internal reflection adds nothing. Each child stays at its wavelength.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn dispersed<R: TraceRecorder>(
        &self,
        ray: &Ray,
        before: &MediaStack,
        transition: &Transition,
        state: &RayState,
        at: &ShadingPoint,
        material: &Material,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let bands: &[SpectralBand] = self.spectral_bands(before, transition);
        let offset = if self.jitter_wavelengths { state.stream.get_1d(SamplePurpose::Wavelength) } else { 0.5 };
        let cos_incident = (-ray.direction.dot(at.shading_normal) / ray.direction.length()).clamp(0.0, 1.0);
        let mut color = Color::BLACK;
        for band in bands {
            let wavelength = band.wavelength_at(offset);
            let spectrum = Spectrum::Wavelength(wavelength);
            let (mu1, mu2) = self.indices_at(before, transition, spectrum);
            let Some(direction) = refract(ray.direction, at.shading_normal, mu1 / mu2) else { continue };
            let direction = direction.normalize();
            let reflectance = dielectric_reflectance_by(material.fresnel, cos_incident, mu1, mu2);
            let weight = material.transparency * band.weight * (1.0 - reflectance);
            let refracted = spawn_ray(at.point, at.point_error, at.geometric_normal, direction);
            let at_wavelength = RayState { spectrum, ..*state };
            if let Some(share) =
                self.refracted(&refracted, transition.after, &at_wavelength, at, weight, material, counters, recorder)
            {
                color += share;
            }
        }
        color
    }
}
