//! The optics a material may ask for beyond the seed's fixed weights (issue 30): the
//! Fresnel split of a hit's reflected and refracted weights, what a medium absorbs along a
//! ray, and the index a dispersed ray sees at its wavelength. Every function here is reached
//! only by materials or scenes that ask for it, so a scene that asks for none of it is traced
//! by the seed's rules alone.

use super::media::{MediaStack, Transition};
use super::recorder::TraceRecorder;
use super::{Found, RayState, Tracer};
use crate::material::{FresnelMode, Material};
use crate::math::fresnel::{conductor_reflectance_rgb, dielectric_reflectance, schlick_reflectance};
use crate::math::spectrum::SpectralBand;
use crate::math::{Color, Vec3A};
use crate::scene::{Interior, ObjectId, Scene};

/// The light a ray carries: all of it, or one wavelength of it after a dispersive
/// refraction split it (the tracer's dispersed refraction).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Spectrum {
    /// Every wavelength: the ray's colour is RGB.
    #[default]
    White,
    /// One wavelength, in nanometres: indices of dispersive media are taken there.
    Wavelength(f32),
}

impl Spectrum {
    pub fn wavelength(self) -> Option<f32> {
        match self {
            Spectrum::White => None,
            Spectrum::Wavelength(nanometres) => Some(nanometres),
        }
    }
}

/// Reflectance `F` of a dielectric interface from `mu1` into `mu2` at `cos_incident`, by
/// the material's [`FresnelMode`] (0 where it is off).
#[inline]
pub fn dielectric_reflectance_by(mode: FresnelMode, cos_incident: f32, mu1: f32, mu2: f32) -> f32 {
    match mode {
        FresnelMode::None => 0.0,
        FresnelMode::Schlick => schlick_reflectance(cos_incident, mu1, mu2),
        FresnelMode::Exact => dielectric_reflectance(cos_incident, mu1, mu2),
    }
}

/// Which of the optics the tracer's scene uses, copied from it when the tracer is made, so
/// that the checks on every ray read the tracer, not the scene.
#[derive(Clone, Copy, Debug)]
pub(super) struct OpticsInUse {
    pub absorption: bool,
    pub dispersion: bool,
    pub ordered_feelers: bool,
}

impl OpticsInUse {
    pub fn of(scene: &Scene) -> Self {
        Self {
            absorption: scene.has_absorption(),
            dispersion: scene.has_dispersion(),
            ordered_feelers: scene.has_ordered_feelers(),
        }
    }
}

/// What one hit of a Fresnel or metal material gives its secondary rays.
pub(super) struct AngularWeights {
    /// `F` (per channel for a metal): what the recorder reports.
    pub reflectance: Color,
    pub reflected: Color,
    pub transmitted: Color,
}

impl Tracer<'_> {
    /// The objects whose media a ray crossing `transition` comes from and goes into
    /// (`None`: the space between objects), `before` being its stack on the arriving side.
    #[inline]
    fn sides(&self, before: &MediaStack, transition: &Transition) -> (Option<ObjectId>, Option<ObjectId>) {
        let interior_of = |object| self.scene.interior_of(object);
        let object = |interior: Interior| interior.object;
        (before.current(interior_of).map(object), transition.after.current(interior_of).map(object))
    }

    /// The indices a ray of `spectrum` sees on either side of `transition` (from `before`):
    /// the d-line indices for white light or clear media, Cauchy's fit at the wavelength
    /// otherwise.
    #[inline(always)]
    pub(super) fn indices_at(&self, before: &MediaStack, transition: &Transition, spectrum: Spectrum) -> (f32, f32) {
        let Some(wavelength) = spectrum.wavelength() else { return (transition.mu1, transition.mu2) };
        self.indices_at_wavelength(before, transition, wavelength)
    }

    #[inline(never)]
    fn indices_at_wavelength(&self, before: &MediaStack, transition: &Transition, wavelength: f32) -> (f32, f32) {
        let at = |medium: Option<ObjectId>, ior: f32| match medium.and_then(|object| self.scene.cauchy_of(object)) {
            Some(cauchy) => cauchy.index_at(wavelength),
            None => ior,
        };
        let (from, into) = self.sides(before, transition);
        (at(from, transition.mu1), at(into, transition.mu2))
    }

    /// Whether either side of `transition` (from `before`) is a dispersive medium.
    #[inline(always)]
    pub(super) fn is_dispersive(&self, before: &MediaStack, transition: &Transition) -> bool {
        self.optics.dispersion && self.has_dispersive_side(before, transition)
    }

    #[inline(never)]
    fn has_dispersive_side(&self, before: &MediaStack, transition: &Transition) -> bool {
        let dispersive =
            |medium: Option<ObjectId>| medium.is_some_and(|object| self.scene.material_of(object).dispersion.is_some());
        let (from, into) = self.sides(before, transition);
        dispersive(from) || dispersive(into)
    }

    /// The wavelength bands a white ray crossing `transition` (from `before`) splits into:
    /// those of the dispersive medium it enters, or else of the one it leaves.
    pub(super) fn spectral_bands(&self, before: &MediaStack, transition: &Transition) -> &[SpectralBand] {
        let (from, into) = self.sides(before, transition);
        let into = self.scene.spectral_bands_of(into);
        if into.is_empty() { self.scene.spectral_bands_of(from) } else { into }
    }

    /// The indices a hit's Fresnel term uses: those of the interface the hit crosses where
    /// it bounds a medium (at the ray's wavelength: `Tracer::nearest_hit`), else the medium
    /// the ray is in against the material's own index (an open surface or an opaque one).
    #[inline]
    fn interface_indices(&self, found: &Found, material: &Material) -> (f32, f32) {
        match &found.transition {
            Some(transition) => (transition.mu1, transition.mu2),
            None => (self.medium_ior(&found.media), material.ior),
        }
    }

    /// The index of the medium a ray inside `media` is in.
    #[inline]
    pub(super) fn medium_ior(&self, media: &MediaStack) -> f32 {
        media.ior(self.scene.environment().outside_ior, |object| self.scene.interior_of(object))
    }

    /// The reflected and refracted weights of a hit whose material has Fresnel on or is a
    /// metal: `F` times `reflective`, `(1 - F)` times `transparency`, with `F` the exact (or
    /// Schlick's) dielectric reflectance for the indices either side, or the conductor's per
    /// channel. Under total internal reflection `F = 1`: everything is reflected.
    #[inline]
    pub(super) fn angular_weights(
        &self,
        direction: Vec3A,
        shading_normal: Vec3A,
        found: &Found,
        material: &Material,
        total_internal_reflection: bool,
    ) -> AngularWeights {
        let cos_incident = (-direction.dot(shading_normal) / direction.length()).clamp(0.0, 1.0);
        let (mu1, mu2) = self.interface_indices(found, material);
        let reflectance = match material.conductor {
            Some(conductor) => conductor_reflectance_rgb(cos_incident, conductor.n, conductor.k, mu1),
            None if total_internal_reflection => Color::WHITE,
            None => Color::gray(dielectric_reflectance_by(material.fresnel, cos_incident, mu1, mu2)),
        };
        AngularWeights {
            reflectance,
            reflected: material.reflective * reflectance,
            transmitted: material.transparency * (Color::WHITE - reflectance),
        }
    }

    /// What the medium a ray travels in keeps of its light over `length`, reported to the
    /// recorder; `None` where the scene has no absorbing medium or the ray is in a clear one.
    #[inline(always)]
    pub(super) fn medium_transmittance<R: TraceRecorder>(
        &self,
        state: &RayState,
        length: f32,
        recorder: &mut R,
    ) -> Option<Color> {
        if !self.optics.absorption {
            return None;
        }
        self.absorbed_in_medium(state, length, recorder)
    }

    #[inline(never)]
    fn absorbed_in_medium<R: TraceRecorder>(&self, state: &RayState, length: f32, recorder: &mut R) -> Option<Color> {
        let kept = self.scene.medium_absorption(&state.media)?.transmittance(length);
        recorder.absorbed(length, kept);
        Some(kept)
    }
}
