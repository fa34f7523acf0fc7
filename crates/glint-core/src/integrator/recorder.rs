//! What the tracer tells whoever watches it build a ray tree.
//!
//! [`super::Tracer::trace`] is generic over a [`TraceRecorder`]; rendering passes
//! [`NoRecorder`], whose empty methods compile away, and anything that explains a pixel passes
//! one that keeps the events. Both run the same code, so an explained pixel is the rendered one
//! bit for bit.

use super::Spectrum;
use crate::geometry::SurfaceHit;
use crate::light::LightTarget;
use crate::math::{Color, Ray, Vec3A};
use crate::scene::{MaterialId, ObjectId};

/// The kinds of ray in the seed's tree: the camera's, and R (reflected) and T (transmitted)
/// edges; shadow feelers (L) are the [`LightContribution`]s of a hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RayKind {
    Camera,
    Reflected,
    Refracted,
}

impl RayKind {
    pub fn letter(self) -> &'static str {
        match self {
            RayKind::Camera => "camera",
            RayKind::Reflected => "R",
            RayKind::Refracted => "T",
        }
    }
}

/// What a shadow feeler found on its way to a light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FeelerOutcome {
    /// Nothing in the way.
    Free,
    /// Only partially transparent surfaces: this much got through.
    Attenuated(Color),
    /// An opaque surface: only the ambient terms remain.
    Blocked,
}

/// What one shadow feeler to a light added at a hit: a hit records one for each feeler it
/// sends to each light, in the order of the lights and then of the feelers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightContribution {
    /// Index of the light in the scene.
    pub light: usize,
    /// Which of the light's feelers from this hit this is, of [`LightContribution::samples`]:
    /// each has its own sample of the light ([`crate::light::Light::sample_incident`]), and
    /// its terms are its share of the light's mean. A delta light's one feeler is sample 0
    /// of 1.
    pub sample: u32,
    /// How many feelers the hit sent to the light ([`crate::light::Light::feelers`]).
    pub samples: u32,
    /// The sample's point on the light (or, for a light in a direction, that direction):
    /// where its feeler went, or would have gone where none was sent.
    pub target: LightTarget,
    /// `None` when no feeler was sent (the light is behind the surface, or gives nothing).
    pub feeler: Option<FeelerOutcome>,
    /// The outcome is an adaptive area light's blend of agreeing corners, not a feeler of
    /// this sample's own (integrator/area.rs).
    pub blended: bool,
    /// The seed's "ambient due to light source", as added.
    pub ambient: Color,
    /// Lambert diffuse, as added.
    pub diffuse: Color,
    /// The highlight, as added.
    pub specular: Color,
}

/// A hit as the tracer sees it.
#[derive(Clone, Copy, Debug)]
pub struct HitRecord<'a> {
    pub surface: &'a SurfaceHit,
    pub object: ObjectId,
    pub material: MaterialId,
    /// The ray arrived from inside the object (the normal was flipped).
    pub inside: bool,
    /// The shading normal, facing the incoming ray.
    pub normal: Vec3A,
    /// Surfaces passed through as false hits on the way here.
    pub false_hits: u32,
}

/// What a transparent surface did to the transmitted share of light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interface {
    /// Refraction from index `mu1` into `mu2`.
    Refraction { mu1: f32, mu2: f32 },
    /// Total internal reflection going from `mu1` into `mu2`: no refracted ray.
    TotalInternalReflection { mu1: f32, mu2: f32 },
    /// An open surface: light passes unbent.
    ThinSheet,
}

/// Receives the events of one ray tree, depth first, in the order they happen: `ray`, then
/// `missed`, or `hit`, `local`, a `light` per light, then `depth_limit` or (`interface`,
/// `pruned` and the children's events), and `done` with what the ray returned. A rough
/// surface reports `glossy` before the glossy rays it spreads a child into. A ray of one
/// wavelength reports `spectrum` after `ray`; one through an absorbing medium reports
/// `absorbed` before `hit` or after `missed`; a Fresnel hit reports `fresnel` after
/// `interface`.
pub trait TraceRecorder {
    /// Whether the tracer counts BVH nodes and items per kind of ray into the
    /// [`super::RayCounters`]. A constant, so a recorder that does not want them pays nothing.
    const COUNT_TRAVERSAL: bool = false;
    /// Whether the recorder keeps any event: false for those that only count, so a renderer
    /// may hand them a colour it already has instead of tracing its tree again.
    const RECORDS: bool = true;

    /// A ray of `kind` starts at `depth`; its colour will be multiplied by `coefficient`.
    fn ray(&mut self, _kind: RayKind, _depth: u32, _ray: &Ray, _coefficient: Color) {}
    fn missed(&mut self, _background: Color) {}
    fn hit(&mut self, _hit: &HitRecord) {}
    /// The local colour at the hit: `shaded` is false where the seed says to add none
    /// (inside a transparent object).
    fn local(&mut self, _shaded: bool, _surface_color: Color, _emissive_and_ambient: Color) {}
    fn light(&mut self, _light: &LightContribution) {}
    fn interface(&mut self, _interface: Interface) {}
    /// The Fresnel reflectance `F` the hit's secondary rays were weighted by (after
    /// `interface`), for a material with Fresnel on or a metal.
    fn fresnel(&mut self, _reflectance: Color) {}
    /// The ray travelled `length` inside an absorbing medium and keeps `kept` of its light
    /// (before `hit`, or after `missed`): its colour, and its children's weights, are scaled
    /// by it.
    fn absorbed(&mut self, _length: f32, _kept: Color) {}
    /// The light the ray (just started) carries: after a dispersive refraction split its
    /// parent's light, one wavelength ([`Spectrum::Wavelength`]).
    fn spectrum(&mut self, _spectrum: Spectrum) {}
    /// The hit's next `count` children are the glossy rays of `kind` that a rough surface
    /// spread over a Phong lobe of `roughness` (integrator/glossy.rs), each weighted `1 /
    /// count` of the one ray they stand for.
    fn glossy(&mut self, _kind: RayKind, _count: u32, _roughness: f32) {}

    /// The time in the shutter interval of the sample whose camera ray comes next (motion
    /// blur only; a still's samples have none).
    fn sample_time(&mut self, _time: f32) {}
    /// A child ray of `kind` was not traced: its weight was below the cutoff.
    fn pruned(&mut self, _kind: RayKind, _weight: Color) {}
    /// The hit is at the seed's maxRecursion: it spawns no reflected or refracted ray.
    fn depth_limit(&mut self) {}
    fn done(&mut self, _color: Color) {}
}

/// Records nothing: what rendering uses.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoRecorder;

impl TraceRecorder for NoRecorder {
    const RECORDS: bool = false;
}

/// Records nothing but has the tracer count traversal work: what a render with statistics uses.
#[derive(Clone, Copy, Debug, Default)]
pub struct CountTraversal;

impl TraceRecorder for CountTraversal {
    const COUNT_TRAVERSAL: bool = true;
    const RECORDS: bool = false;
}
