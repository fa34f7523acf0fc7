//! The ray tree of one sample, as the seed draws it: nodes are rays, each ending at a hit
//! point or in the background; R and T edges lead to the reflected and refracted child
//! rays, and L edges (the [`LightContribution`]s of a hit) to the lights.

use super::groups::GlossyGroup;
use crate::integrator::{HitRecord, Interface, LightContribution, RayKind, Spectrum, TraceRecorder};
use crate::math::{Color, Ray, Vec3A};
use crate::scene::{MaterialId, ObjectId};

/// One ray of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct RayNode {
    pub kind: RayKind,
    /// Camera rays are depth 0.
    pub depth: u32,
    pub origin: Vec3A,
    /// Unit direction.
    pub direction: Vec3A,
    /// What the parent multiplies this ray's colour by (white for a camera ray).
    pub coefficient: Color,
    /// The product of the coefficients from the camera to here: the share of this ray's
    /// colour that reaches the sample.
    pub weight: Color,
    pub end: RayEnd,
    /// The reflected and refracted rays it spawned, in the order they were traced.
    pub children: Vec<RayNode>,
    /// Children it did not trace because their weight fell below the cutoff.
    pub pruned: Vec<PrunedRay>,
    /// The colour the ray returned to its parent.
    pub color: Color,
    /// The one wavelength the ray carries, in nanometres, after a dispersive refraction.
    pub wavelength: Option<f32>,
    /// What the absorbing medium the ray travelled in kept of its light, and over what
    /// length; [`RayNode::weight`] includes it.
    pub absorption: Option<Absorbed>,
    /// A camera ray's time in the shutter interval, in frames from the frame (motion blur
    /// only); the rays below it share it.
    pub time: Option<f32>,
}

/// A ray's travel through an absorbing medium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Absorbed {
    /// The length travelled inside (infinite for a ray that hit nothing).
    pub length: f32,
    /// The share of its light that is left, per channel.
    pub kept: Color,
}

/// Where a ray ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RayEnd {
    /// Nothing was hit: the ray returns the background.
    Missed {
        background: Color,
    },
    Hit(Box<HitNode>),
}

/// A hit point of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct HitNode {
    pub object: ObjectId,
    pub material: MaterialId,
    /// The ray parameter of the hit: its distance from the origin, as directions are unit.
    pub distance: f32,
    pub point: Vec3A,
    /// The shading normal, turned to face the ray (flipped when it arrived from inside).
    pub normal: Vec3A,
    /// The ray arrived from inside the object.
    pub inside: bool,
    /// Surfaces the ray passed through as false hits (inside a higher-priority medium).
    pub false_hits: u32,
    /// The local colour, or `None` where the seed adds none (inside a transparent object).
    pub local: Option<LocalColor>,
    /// One entry per feeler of each light, in the order of the lights: the L edges (an area
    /// light's samples follow each other; [`HitNode::light_groups`] groups them).
    pub lights: Vec<LightContribution>,
    /// The rough surface's glossy rays among the children, a group a kind.
    pub glossy: Vec<GlossyGroup>,
    /// What the surface did to the transmitted light, if the material is transparent.
    pub interface: Option<Interface>,
    /// The Fresnel reflectance `F` the secondary rays were weighted by, for a material with
    /// Fresnel on or a metal (per channel for a metal).
    pub fresnel: Option<Color>,
    /// The hit was at the depth limit, so it spawned no children.
    pub at_depth_limit: bool,
}

/// The local colour's parts that do not depend on a light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalColor {
    /// The material's colour (texture) at the hit.
    pub surface_color: Color,
    /// The seed's "emissive and ambient component".
    pub emissive_and_ambient: Color,
}

impl HitNode {
    /// The local colour in full: emissive and ambient plus every light's terms, summed in the
    /// tracer's order.
    pub fn local_total(&self) -> Color {
        let mut total = self.local.map_or(Color::BLACK, |local| local.emissive_and_ambient);
        for light in &self.lights {
            total += light.ambient;
            total += light.diffuse;
            total += light.specular;
        }
        total
    }
}

/// A child the tracer chose not to trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrunedRay {
    pub kind: RayKind,
    pub weight: Color,
}

impl RayNode {
    /// What this node itself adds to the sample: its weight times its local colour (or the
    /// background it found). Over all nodes of a tree these sum to the sample's colour.
    pub fn own_contribution(&self) -> Color {
        let own = match &self.end {
            RayEnd::Missed { background } => *background,
            RayEnd::Hit(hit) => hit.local_total(),
        };
        self.weight * own
    }

    /// This ray and every ray below it, depth first.
    pub fn walk(&self) -> impl Iterator<Item = &RayNode> {
        let mut pending = vec![self];
        std::iter::from_fn(move || {
            let node = pending.pop()?;
            pending.extend(node.children.iter().rev());
            Some(node)
        })
    }

    /// Nodes in the tree: camera, reflected and refracted rays.
    pub fn size(&self) -> usize {
        self.walk().count()
    }

    /// Shadow feelers sent from the tree's hits.
    pub fn feelers(&self) -> usize {
        self.walk()
            .filter_map(|node| match &node.end {
                RayEnd::Hit(hit) => {
                    Some(hit.lights.iter().filter(|light| light.feeler.is_some() && !light.blended).count())
                }
                RayEnd::Missed { .. } => None,
            })
            .sum()
    }

    pub fn hit(&self) -> Option<&HitNode> {
        match &self.end {
            RayEnd::Hit(hit) => Some(hit),
            RayEnd::Missed { .. } => None,
        }
    }
}

/// Builds the trees of the samples it watches, one per camera ray.
#[derive(Debug, Default)]
pub struct TreeRecorder {
    /// The rays being traced, the current one last.
    open: Vec<RayNode>,
    /// Finished trees, in sample order.
    pub trees: Vec<RayNode>,
    /// The time of the sample whose camera ray comes next.
    sample_time: Option<f32>,
}

impl TreeRecorder {
    fn current_hit(&mut self) -> Option<&mut HitNode> {
        match &mut self.open.last_mut()?.end {
            RayEnd::Hit(hit) => Some(hit),
            RayEnd::Missed { .. } => None,
        }
    }
}

impl TraceRecorder for TreeRecorder {
    fn ray(&mut self, kind: RayKind, depth: u32, ray: &Ray, coefficient: Color) {
        let parent_weight = self.open.last().map_or(Color::WHITE, |parent| parent.weight);
        self.open.push(RayNode {
            kind,
            depth,
            origin: ray.origin,
            direction: ray.direction,
            coefficient,
            weight: parent_weight * coefficient,
            // Replaced by the `missed` or `hit` event that always follows.
            end: RayEnd::Missed { background: Color::BLACK },
            children: Vec::new(),
            pruned: Vec::new(),
            color: Color::BLACK,
            wavelength: None,
            absorption: None,
            time: if self.open.is_empty() { self.sample_time.take() } else { None },
        });
    }

    fn sample_time(&mut self, time: f32) {
        self.sample_time = Some(time);
    }

    fn spectrum(&mut self, spectrum: Spectrum) {
        if let Some(node) = self.open.last_mut() {
            node.wavelength = spectrum.wavelength();
        }
    }

    fn absorbed(&mut self, length: f32, kept: Color) {
        if let Some(node) = self.open.last_mut() {
            node.weight *= kept;
            node.absorption = Some(Absorbed { length, kept });
        }
    }

    fn fresnel(&mut self, reflectance: Color) {
        if let Some(hit) = self.current_hit() {
            hit.fresnel = Some(reflectance);
        }
    }

    fn missed(&mut self, background: Color) {
        if let Some(node) = self.open.last_mut() {
            node.end = RayEnd::Missed { background };
        }
    }

    fn hit(&mut self, hit: &HitRecord) {
        if let Some(node) = self.open.last_mut() {
            node.end = RayEnd::Hit(Box::new(HitNode {
                object: hit.object,
                material: hit.material,
                distance: hit.surface.t,
                point: hit.surface.point,
                normal: hit.normal,
                inside: hit.inside,
                false_hits: hit.false_hits,
                local: None,
                lights: Vec::new(),
                glossy: Vec::new(),
                interface: None,
                fresnel: None,
                at_depth_limit: false,
            }));
        }
    }

    fn local(&mut self, shaded: bool, surface_color: Color, emissive_and_ambient: Color) {
        if let Some(hit) = self.current_hit() {
            hit.local = shaded.then_some(LocalColor { surface_color, emissive_and_ambient });
        }
    }

    fn light(&mut self, light: &LightContribution) {
        if let Some(hit) = self.current_hit() {
            hit.lights.push(*light);
        }
    }

    fn interface(&mut self, interface: Interface) {
        if let Some(hit) = self.current_hit() {
            hit.interface = Some(interface);
        }
    }

    fn glossy(&mut self, kind: RayKind, count: u32, roughness: f32) {
        let Some(node) = self.open.last_mut() else { return };
        let first_child = node.children.len();
        if let RayEnd::Hit(hit) = &mut node.end {
            hit.glossy.push(GlossyGroup { kind, count, roughness, first_child });
        }
    }

    fn pruned(&mut self, kind: RayKind, weight: Color) {
        if let Some(node) = self.open.last_mut() {
            node.pruned.push(PrunedRay { kind, weight });
        }
    }

    fn depth_limit(&mut self) {
        if let Some(hit) = self.current_hit() {
            hit.at_depth_limit = true;
        }
    }

    fn done(&mut self, color: Color) {
        let Some(mut node) = self.open.pop() else { return };
        node.color = color;
        match self.open.last_mut() {
            Some(parent) => parent.children.push(node),
            None => self.trees.push(node),
        }
    }
}
