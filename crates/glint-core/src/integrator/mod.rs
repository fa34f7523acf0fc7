//! TraceRay: the seed's recursive ray tracer.
//!
//! [`Tracer::trace`] follows the seed's pseudo code step by step, one function a step (the
//! local colour in `local.rs`, the reflected and refracted rays in `secondary.rs`); each
//! step is marked with the seed's words. A ray carries its depth in the ray tree (camera
//! rays are depth 0), the stack of media it is inside, and its sample stream
//! ([`SampleStream`]), from which every number drawn at its hit comes.

mod area;
mod book;
mod counters;
mod glossy;
mod local;
pub mod media;
mod optics;
mod recorder;
mod secondary;
mod stream;

pub use area::ADAPTIVE_AGREEMENT;
pub use book::BOOK_EPSILON;
pub use counters::{MAX_DEPTH_LIMIT, RayCounters};
pub use media::{MEDIA_STACK_CAPACITY, MediaStack, Transition};
pub use optics::{Spectrum, dielectric_reflectance_by};
pub use recorder::{
    CountTraversal, FeelerOutcome, HitRecord, Interface, LightContribution, NoRecorder, RayKind, TraceRecorder,
};
pub use stream::{SamplePurpose, SampleStream, Sampler};

use crate::bvh::Uncounted;
use crate::geometry::SurfaceHit;
use crate::material::Material;
use crate::math::{Color, Ray, spawn_ray};
use crate::scene::{MaterialId, ObjectId, Scene};
use local::ShadingPoint;

/// What happens to the transmitted share of light under total internal reflection.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TirMode {
    /// It is reflected, as physically it is: the transparency weight joins the reflected ray.
    #[default]
    Reflect,
    /// It is lost: the seed's literal "do not spawn a refractive ray".
    Drop,
}

/// Whose shading rules the tracer follows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShadingModel {
    /// glint's own: the seed's TraceRay with attenuated shadows, a global ambient term,
    /// emission, and the media stack (see docs/scene-format.md).
    #[default]
    Glint,
    /// The Ray Tracer Challenge's, exactly as the book specifies them, for its YAML scenes
    /// (see docs/rtc-compat.md and `book.rs`).
    RayTracerChallenge,
}

/// Choices that change what the tracer computes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracerOptions {
    pub model: ShadingModel,
    /// The seed's maxRecursion: a hit at this depth spawns no reflected or refracted rays.
    pub max_depth: u32,
    pub tir: TirMode,
    /// Add local colour at hits reached from inside a transparent object (the seed says
    /// normally not to).
    pub shade_inside: bool,
    /// A reflected or refracted ray whose weight (the product of the coefficients on its
    /// way from the camera, largest channel) is below this is not traced: adaptive tree
    /// depth (Hall and Greenberg 1983; POV-Ray's `adc_bailout`). Zero traces every branch
    /// to `max_depth`, as the seed does.
    pub min_weight: f32,
}

/// The default [`TracerOptions::min_weight`]: a quarter of one 8-bit output step.
pub const DEFAULT_MIN_WEIGHT: f32 = 0.001;

impl Default for TracerOptions {
    fn default() -> Self {
        Self {
            model: ShadingModel::Glint,
            max_depth: 8,
            tir: TirMode::Reflect,
            shade_inside: false,
            min_weight: DEFAULT_MIN_WEIGHT,
        }
    }
}

/// What a ray carries down the ray tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayState {
    pub kind: RayKind,
    /// Depth in the tree: camera rays are 0, their children 1, and so on.
    pub depth: u32,
    /// What the parent multiplies this ray's colour by (reflective or transparency).
    pub coefficient: Color,
    /// The product of the coefficients on the way here: how much of what this ray finds
    /// reaches the pixel.
    pub weight: Color,
    /// The media the ray is inside.
    pub media: MediaStack,
    /// The object the ray starts on and cannot meet again ([`Scene::left_behind`]).
    pub left_behind: Option<ObjectId>,
    /// Where the numbers drawn at the ray's hit come from: its sample's stream, at its path.
    pub stream: SampleStream,
    /// All wavelengths, or the one a dispersive refraction gave it.
    pub spectrum: Spectrum,
    /// When in the shutter interval the ray's sample is taken, in frames from the frame
    /// rendered (0 without a shutter): the camera ray's, inherited by every ray and feeler
    /// below it, which see the moving objects where they are then.
    pub time: f32,
}

impl RayState {
    /// The camera ray of the sample whose stream is `stream`, starting inside `media`.
    pub fn camera(media: MediaStack, stream: SampleStream) -> Self {
        Self {
            kind: RayKind::Camera,
            depth: 0,
            coefficient: Color::WHITE,
            weight: Color::WHITE,
            media,
            left_behind: None,
            stream,
            spectrum: Spectrum::White,
            time: 0.0,
        }
    }

    /// This state at time `time` of the shutter interval.
    pub fn at_time(self, time: f32) -> Self {
        Self { time, ..self }
    }
}

/// How many false hits one ray may pass before it is given up as lost.
const MAX_FALSE_HITS: u32 = 64;

/// Traces rays through one scene.
#[derive(Clone, Copy, Debug)]
pub struct Tracer<'scene> {
    scene: &'scene Scene,
    options: TracerOptions,
    /// Whether a dispersive split jitters its wavelengths within their bands (from the
    /// stream's [`SamplePurpose::Wavelength`]): where a pixel has several samples. With one
    /// each band's centre is traced, as the pixel's centre is.
    jitter_wavelengths: bool,
    /// Which optics the scene uses: the checks on every ray read them here.
    optics: optics::OpticsInUse,
}

/// The nearest real hit of a ray, after stepping through any false hits.
struct Found {
    hit: SurfaceHit,
    /// The media at the hit, on the arriving side.
    media: MediaStack,
    /// What the surface separates, when it bounds a transparent medium.
    transition: Option<Transition>,
    /// False hits passed on the way.
    false_hits: u32,
}

/// The end of a ray of the book's model at maxRecursion: it returns its local colour.
#[inline]
fn at_depth_limit<R: TraceRecorder>(color: Color, recorder: &mut R) -> Color {
    recorder.depth_limit();
    recorder.done(color);
    color
}

/// What the transparent part of a material does at a hit.
enum Transmission {
    None,
    Refracted {
        ray: Ray,
        media: MediaStack,
    },
    TotalInternalReflection,
    /// White light meets a dispersive interface: one refracted ray a wavelength band
    /// ([`Tracer::dispersed`]).
    Dispersed {
        transition: Transition,
    },
}

impl<'scene> Tracer<'scene> {
    pub fn new(scene: &'scene Scene, options: TracerOptions) -> Self {
        Self {
            scene,
            options: TracerOptions { max_depth: options.max_depth.min(MAX_DEPTH_LIMIT), ..options },
            jitter_wavelengths: false,
            optics: optics::OpticsInUse::of(scene),
        }
    }

    /// This tracer, with dispersive splits jittered within their bands or not (see
    /// the field `jitter_wavelengths`): a renderer turns it on where pixels have several
    /// samples.
    pub fn with_wavelength_jitter(self, jitter_wavelengths: bool) -> Self {
        Self { jitter_wavelengths, ..self }
    }

    /// The scene traced.
    pub fn scene(&self) -> &'scene Scene {
        self.scene
    }

    /// The media a camera ray starts in: those containing the camera.
    pub fn camera_media(&self) -> MediaStack {
        MediaStack::from_interiors(&self.scene.interiors_containing(self.scene.camera().position()))
    }

    /// The colour seen along `ray`, reporting the ray tree to `recorder`: the seed's
    /// TraceRay, in its steps. After the prologue both models share (`Tracer::arrive`),
    /// the local colour (`Tracer::local_color`), then at depths below the seed's
    /// maxRecursion the reflected ray (`Tracer::reflected`) and the refracted one
    /// (`Tracer::refracted`); each step is a function that the distribution and optics
    /// work extends (a lobe drawn from the ray's [`SampleStream`], a wavelength).
    pub fn trace<R: TraceRecorder>(
        &self,
        ray: &Ray,
        state: &RayState,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        if self.options.model == ShadingModel::RayTracerChallenge {
            return self.trace_book(ray, state, counters, recorder);
        }
        // "Get the nearest positive intersection - populate hitInfo."
        // "Halt ... when the ray intersects no objects in the scene": the background.
        let background = self.scene.environment().background;
        let find = |counters: &mut RayCounters| self.nearest_hit::<R>(ray, state, counters);
        let found = match self.arrive(ray, state, background, counters, recorder, find) {
            Ok(found) => found,
            Err(miss) => return miss,
        };
        // Inside an absorbing medium the ray keeps a share of what it finds (Beer-Lambert),
        // and so do its children's weights.
        let absorbed = self.medium_transmittance(state, found.hit.t * ray.direction.length(), recorder);
        let through_medium;
        let state = match absorbed {
            Some(kept) => {
                through_medium = RayState { weight: state.weight * kept, ..*state };
                &through_medium
            }
            None => state,
        };
        let color = self.shade(ray, state, &found, counters, recorder);
        let color = match absorbed {
            Some(kept) => color * kept,
            None => color,
        };
        recorder.done(color);
        color
    }

    /// The seed's steps at a ray's hit `found`: the local colour, and below maxRecursion the
    /// reflected and refracted rays. Returns the colour before any absorption on the way.
    #[inline(always)]
    fn shade<R: TraceRecorder>(
        &self,
        ray: &Ray,
        state: &RayState,
        found: &Found,
        counters: &mut RayCounters,
        recorder: &mut R,
    ) -> Color {
        let (object, material_id, material) = self.material_of(&found.hit);
        let hit = &found.hit;

        // Seed: "when the ray is inside the object, reverse the sign of the normal".
        let inside = !hit.is_front_face(ray.direction);
        let flip = if inside { -1.0 } else { 1.0 };
        let at = ShadingPoint {
            point: hit.point,
            point_error: hit.point_error,
            geometric_normal: hit.geometric_normal * flip,
            shading_normal: hit.shading_normal * flip,
            to_viewer: -ray.direction,
            object,
            outward_normal: hit.geometric_normal,
            time: state.time,
        };
        recorder.hit(&HitRecord {
            surface: hit,
            object,
            material: material_id,
            inside,
            normal: at.shading_normal,
            false_hits: found.false_hits,
        });

        let mut color = self.local_color(&at, hit, material, inside, &found.media, &state.stream, counters, recorder);

        // "if (recursionLevel == maxRecursion) return color"
        if state.depth >= self.options.max_depth {
            recorder.depth_limit();
            return color;
        }

        let transmission = self.transmission(ray, found, &at, material.is_transparent(), state.spectrum, recorder);
        let total_internal_reflection = matches!(transmission, Transmission::TotalInternalReflection);
        if total_internal_reflection {
            counters.total_internal_reflections += 1;
        }
        let (reflected_weight, transmitted_weight) = if material.has_angular_weights() {
            let weights =
                self.angular_weights(ray.direction, at.shading_normal, found, material, total_internal_reflection);
            recorder.fresnel(weights.reflectance);
            (weights.reflected, weights.transmitted)
        } else if total_internal_reflection && self.options.tir == TirMode::Reflect {
            (material.reflective + material.transparency, material.transparency)
        } else {
            (material.reflective, material.transparency)
        };
        if let Some(reflected) =
            self.reflected(ray, state, &at, found.media, reflected_weight, material, counters, recorder)
        {
            color += reflected;
        }
        match transmission {
            Transmission::Refracted { ray: refracted, media } => {
                if let Some(refracted) =
                    self.refracted(&refracted, media, state, &at, transmitted_weight, material, counters, recorder)
                {
                    color += refracted;
                }
            }
            Transmission::Dispersed { transition } => {
                color += self.dispersed(ray, &found.media, &transition, state, &at, material, counters, recorder);
            }
            Transmission::None | Transmission::TotalInternalReflection => {}
        }
        color
    }

    /// The prologue of every ray of either model: the ray counted and reported, and its hit
    /// found by `find` and counted. A ray that hits nothing ends here, reported, with `miss`
    /// (the background, or the book's black) as what is left of it after the medium it is
    /// in, which the caller returns.
    #[inline(always)]
    fn arrive<R: TraceRecorder>(
        &self,
        ray: &Ray,
        state: &RayState,
        miss: Color,
        counters: &mut RayCounters,
        recorder: &mut R,
        find: impl FnOnce(&mut RayCounters) -> Option<Found>,
    ) -> Result<Found, Color> {
        counters.tree_ray(state.kind, state.depth);
        recorder.ray(state.kind, state.depth, ray, state.coefficient);
        recorder.spectrum(state.spectrum);
        let Some(found) = find(counters) else {
            recorder.missed(miss);
            // A ray lost inside an absorbing medium crosses it for ever.
            let miss = match self.medium_transmittance(state, f32::INFINITY, recorder) {
                Some(kept) => miss * kept,
                None => miss,
            };
            recorder.done(miss);
            return Err(miss);
        };
        counters.hits += 1;
        Ok(found)
    }

    /// "Get the material definition for hit": the object hit, and its material there.
    #[inline(always)]
    fn material_of(&self, hit: &SurfaceHit) -> (ObjectId, MaterialId, &'scene Material) {
        let object = ObjectId(hit.primitive);
        let material_id = self.scene.material_id_at(object, hit.part);
        (object, material_id, &self.scene.materials()[material_id.0 as usize])
    }

    /// The scene's closest hit along `ray`, its traversal counted for `kind` when the
    /// recorder asks for it (`--stats`) and not at all otherwise.
    #[inline(always)]
    fn closest_hit<R: TraceRecorder>(
        &self,
        ray: &Ray,
        kind: RayKind,
        time: f32,
        left_behind: Option<ObjectId>,
        counters: &mut RayCounters,
    ) -> Option<SurfaceHit> {
        if R::COUNT_TRAVERSAL {
            self.scene.closest_hit_past(ray, time, f32::INFINITY, left_behind, counters.traversal_of(kind))
        } else {
            self.scene.closest_hit_past(ray, time, f32::INFINITY, left_behind, &mut Uncounted)
        }
    }

    /// The nearest hit that is a real surface. Surfaces of a medium inside a higher-priority
    /// medium are false hits (Schmidt and Budge 2002): the ray goes on through them, keeping
    /// count of the media it enters and leaves.
    #[inline]
    fn nearest_hit<R: TraceRecorder>(&self, ray: &Ray, state: &RayState, counters: &mut RayCounters) -> Option<Found> {
        let outside_ior = self.scene.environment().outside_ior;
        let mut ray = *ray;
        let mut media = state.media;
        let mut left_behind = state.left_behind;
        for false_hits in 0..MAX_FALSE_HITS {
            let hit = self.closest_hit::<R>(&ray, state.kind, state.time, left_behind, counters)?;
            let Some(interior) = self.scene.interior_of(ObjectId(hit.primitive)) else {
                return Some(Found { hit, media, transition: None, false_hits });
            };
            let interior_of = |object| self.scene.interior_of(object);
            let transition = if hit.is_front_face(ray.direction) {
                media.enter(interior, outside_ior, interior_of)
            } else {
                media.leave(interior, outside_ior, interior_of)
            };
            if transition.overflowed {
                counters.media_overflows += 1;
            }
            if !transition.is_false_hit {
                // A ray of one wavelength sees the indices there, found once for the hit.
                let transition = match state.spectrum {
                    Spectrum::White => transition,
                    spectrum => {
                        let (mu1, mu2) = self.indices_at(&media, &transition, spectrum);
                        Transition { mu1, mu2, ..transition }
                    }
                };
                return Some(Found { hit, media, transition: Some(transition), false_hits });
            }
            counters.continued += 1;
            media = transition.after;
            ray = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, ray.direction);
            left_behind = self.scene.left_behind(ObjectId(hit.primitive), hit.geometric_normal, ray.direction);
        }
        None
    }
}
