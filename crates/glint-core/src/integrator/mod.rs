//! TraceRay: the seed's recursive ray tracer.
//!
//! [`Tracer::trace`] follows the seed's pseudo code step by step; each step is marked with
//! the seed's words. A ray carries its depth in the ray tree (camera rays are depth 0) and
//! the stack of media it is inside.

mod book;
mod counters;
mod local;
pub mod media;
mod recorder;

pub use book::BOOK_EPSILON;
pub use counters::{MAX_DEPTH_LIMIT, RayCounters};
pub use media::{MEDIA_STACK_CAPACITY, MediaStack, Transition};
pub use recorder::{
    CountTraversal, FeelerOutcome, HitRecord, Interface, LightContribution, NoRecorder, RayKind, TraceRecorder,
};

use crate::bvh::Uncounted;
use crate::geometry::SurfaceHit;
use crate::math::optics::{reflect, refract};
use crate::math::{Color, Ray, spawn_ray};
use crate::scene::{ObjectId, Scene};
use crate::texture::TextureContext;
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
}

impl RayState {
    /// A camera ray starting inside `media`.
    pub fn camera(media: MediaStack) -> Self {
        Self {
            kind: RayKind::Camera,
            depth: 0,
            coefficient: Color::WHITE,
            weight: Color::WHITE,
            media,
            left_behind: None,
        }
    }
}

/// How many false hits one ray may pass before it is given up as lost.
const MAX_FALSE_HITS: u32 = 64;

/// Traces rays through one scene.
#[derive(Clone, Copy, Debug)]
pub struct Tracer<'scene> {
    scene: &'scene Scene,
    options: TracerOptions,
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

/// What the transparent part of a material does at a hit.
enum Transmission {
    None,
    Refracted { ray: Ray, media: MediaStack },
    TotalInternalReflection,
}

impl<'scene> Tracer<'scene> {
    pub fn new(scene: &'scene Scene, options: TracerOptions) -> Self {
        Self { scene, options: TracerOptions { max_depth: options.max_depth.min(MAX_DEPTH_LIMIT), ..options } }
    }

    /// The media a camera ray starts in: those containing the camera.
    pub fn camera_media(&self) -> MediaStack {
        MediaStack::from_interiors(&self.scene.interiors_containing(self.scene.camera().position()))
    }

    /// The colour seen along `ray`, reporting the ray tree to `recorder`.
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
        let depth = state.depth;
        counters.tree_ray(state.kind, depth);
        recorder.ray(state.kind, depth, ray, state.coefficient);
        let environment = self.scene.environment();

        // "Get the nearest positive intersection - populate hitInfo."
        // "Halt ... when the ray intersects no objects in the scene": the background.
        let Some(found) = self.nearest_hit::<R>(ray, state, counters) else {
            recorder.missed(environment.background);
            recorder.done(environment.background);
            return environment.background;
        };
        let hit = &found.hit;
        counters.hits += 1;

        // "Get the material definition for hit."
        let object = ObjectId(hit.primitive);
        let material_id = self.scene.material_id_at(object, hit.part);
        let material = &self.scene.materials()[material_id.0 as usize];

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
        };
        recorder.hit(&HitRecord {
            surface: hit,
            object,
            material: material_id,
            inside,
            normal: at.shading_normal,
            false_hits: found.false_hits,
        });

        // Seed: "normally do not add any local color contribution" at a hit from inside.
        let mut color = Color::BLACK;
        let shaded = !(inside && material.is_transparent() && !self.options.shade_inside);
        if shaded {
            let surface_color = material.color.evaluate(&TextureContext::at(hit));
            // "Add emissive and ambient component to color."
            let emissive_and_ambient = self.emissive_and_ambient(material, surface_color);
            recorder.local(true, surface_color, emissive_and_ambient);
            color += emissive_and_ambient;
            // "For each light source ... add ambient (due to light source), reflected and
            // specular local illumination to color."
            color += self.direct_light(&at, material, surface_color, counters, recorder);
        } else {
            recorder.local(false, Color::BLACK, Color::BLACK);
        }

        // "if (recursionLevel == maxRecursion) return color"
        if depth >= self.options.max_depth {
            recorder.depth_limit();
            recorder.done(color);
            return color;
        }

        let transmission = self.transmission(ray, &found, &at, material.is_transparent(), recorder);
        let mut reflected_weight = material.reflective;
        if let Transmission::TotalInternalReflection = transmission {
            counters.total_internal_reflections += 1;
            if self.options.tir == TirMode::Reflect {
                reflected_weight += material.transparency;
            }
        }

        // "if (material is reflective): reflectedRay = build reflected ray;
        //  color += material reflective coefficient * TraceRay(reflectedRay)"
        if let Some(mut child) =
            self.child(state, RayKind::Reflected, reflected_weight, found.media, counters, recorder)
        {
            let direction = reflect(ray.direction, at.shading_normal).normalize();
            let reflected = spawn_ray(at.point, at.point_error, at.geometric_normal, direction);
            child.left_behind = self.scene.left_behind(object, hit.geometric_normal, direction);
            counters.reflected += 1;
            color += reflected_weight * self.trace(&reflected, &child, counters, recorder);
        }

        // "if (material is transparent) if (not total internal reflection):
        //  refractedRay = build refracted ray;
        //  color += material transparency coefficient * TraceRay(refractedRay)"
        if let Transmission::Refracted { ray: refracted, media } = transmission
            && let Some(mut child) =
                self.child(state, RayKind::Refracted, material.transparency, media, counters, recorder)
        {
            child.left_behind = self.scene.left_behind(object, hit.geometric_normal, refracted.direction);
            counters.refracted += 1;
            color += material.transparency * self.trace(&refracted, &child, counters, recorder);
        }
        recorder.done(color);
        color
    }

    /// The state of a child ray of `kind` weighted by `coefficient`, or `None` when it could
    /// add nothing visible: the coefficient is zero, or the weight has fallen below the cutoff.
    #[inline]
    fn child<R: TraceRecorder>(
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
        Some(RayState { kind, depth: parent.depth + 1, coefficient, weight, media, left_behind: None })
    }

    /// The scene's closest hit along `ray`, its traversal counted for `kind` when the
    /// recorder asks for it (`--stats`) and not at all otherwise.
    #[inline]
    fn closest_hit<R: TraceRecorder>(
        &self,
        ray: &Ray,
        kind: RayKind,
        left_behind: Option<ObjectId>,
        counters: &mut RayCounters,
    ) -> Option<SurfaceHit> {
        if R::COUNT_TRAVERSAL {
            self.scene.closest_hit_past(ray, f32::INFINITY, left_behind, counters.traversal_of(kind))
        } else {
            self.scene.closest_hit_past(ray, f32::INFINITY, left_behind, &mut Uncounted)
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
            let hit = self.closest_hit::<R>(&ray, state.kind, left_behind, counters)?;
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
                return Some(Found { hit, media, transition: Some(transition), false_hits });
            }
            counters.continued += 1;
            media = transition.after;
            ray = spawn_ray(hit.point, hit.point_error, hit.geometric_normal, ray.direction);
            left_behind = self.scene.left_behind(ObjectId(hit.primitive), hit.geometric_normal, ray.direction);
        }
        None
    }

    /// The refracted ray by the seed's formula, or total internal reflection. An open
    /// surface (a triangle) bounds no medium: light passes it unbent, as through a film.
    #[inline]
    fn transmission<R: TraceRecorder>(
        &self,
        ray: &Ray,
        found: &Found,
        at: &ShadingPoint,
        is_transparent: bool,
        recorder: &mut R,
    ) -> Transmission {
        if !is_transparent {
            return Transmission::None;
        }
        let (direction, media) = match &found.transition {
            Some(transition) => {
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
}
