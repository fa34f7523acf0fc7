//! A scene ready to render: primitives with their materials, lights, camera and the
//! environment, and the three ray queries of DESIGN.md principle 4.

mod builder;
mod motion;
mod optics;
#[cfg(feature = "packets")]
mod packet;
mod queries;

pub use builder::{SceneBuilder, SceneError};
pub use motion::SceneMotion;

use crate::accel::{Aggregate, FeelerCells, LightBuffer};
use crate::camera::Camera;
use crate::geometry::{Primitive, Reentry, UvNeed};
use crate::light::Light;
use crate::material::Material;
use crate::math::Color;
use crate::math::motion::Shutter;

/// Index of a material in its scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MaterialId(pub u32);

/// Index of an object (and of its primitive) in its scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ObjectId(pub u32);

/// What an object is besides its geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneObject {
    pub name: String,
    /// The object's material; for a mesh with per-face materials, that of slot 0.
    pub material: MaterialId,
    /// The materials of slots 1, 2, ... of a mesh with per-face materials.
    pub more_materials: Vec<MaterialId>,
    /// Whether shadow feelers see it; camera and secondary rays always do.
    pub casts_shadow: bool,
}

impl SceneObject {
    /// Every material the object wears: that of slot 0, then those of slots 1, 2, ...
    pub fn materials(&self) -> impl Iterator<Item = MaterialId> + '_ {
        std::iter::once(self.material).chain(self.more_materials.iter().copied())
    }
}

/// What a shadow feeler does at an object, decided once per object when the scene is built
/// so that a feeler's test of an object needs no material lookups.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadowRole {
    /// `casts_shadow = false`: the feeler passes it.
    Ignored,
    /// Every material of it is opaque: any hit blocks the light, so an any-hit test suffices.
    Opaque,
    /// Some material of it lets light through: every crossing is looked at.
    Transparent,
}

/// What surrounds everything.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Environment {
    /// What a ray that hits nothing returns.
    pub background: Color,
    /// The global ambient light (the seed's ambient term), times each material's ambient.
    pub ambient: Color,
    /// Refractive index of the space between objects.
    pub outside_ior: f32,
}

impl Default for Environment {
    fn default() -> Self {
        Self { background: Color::BLACK, ambient: Color::WHITE, outside_ior: 1.0 }
    }
}

/// The inside of a closed transparent object: a medium a ray can be in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interior {
    pub object: ObjectId,
    pub ior: f32,
    pub priority: i32,
}

/// An immutable scene. Built by [`SceneBuilder`].
#[derive(Clone, Debug)]
pub struct Scene {
    aggregate: Aggregate,
    objects: Vec<SceneObject>,
    interiors: Vec<Option<Interior>>,
    materials: Vec<Material>,
    /// What the scene file calls each material, for explanations.
    material_names: Vec<String>,
    lights: Vec<Light>,
    camera: Camera,
    environment: Environment,
    /// Interiors, highest priority first, when their priorities differ; empty otherwise, so a
    /// scene without priorities pays nothing for them.
    prioritized_interiors: Vec<Interior>,
    /// What shadow feelers do at each object.
    shadow_roles: Vec<ShadowRole>,
    /// Whether each object's hits need surface coordinates: whether any of its materials
    /// reads them.
    uv_needs: Vec<UvNeed>,
    /// One for each light: the primitives in the way of its feelers, by their direction
    /// (`None` where the scene is too small for them to pay).
    light_buffers: Vec<Option<FeelerCells>>,
    /// The same seen from the camera, for camera rays: POV-Ray's vista buffer.
    vista_buffer: Option<LightBuffer>,
    /// Whether a ray leaving each object can meet it again.
    reentries: Vec<Reentry>,
    /// What the materials' optics need prepared.
    optics: optics::SceneOptics,
    /// The shutter and what moves during it; `None` for a still (no shutter, an empty one,
    /// or nothing that moves), which draws no times.
    motion: Option<Box<SceneMotion>>,
}

impl Scene {
    /// The camera at the frame rendered (time 0 of the shutter interval).
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The shutter and what moves during it, for a scene with motion blur.
    pub fn motion(&self) -> Option<&SceneMotion> {
        self.motion.as_deref()
    }

    /// The shutter interval, where anything moves during it.
    pub fn shutter(&self) -> Option<Shutter> {
        self.motion.as_ref().map(|motion| motion.shutter)
    }

    /// The camera at `time` of the shutter interval.
    pub fn camera_at(&self, time: f32) -> Camera {
        match self.motion.as_ref().and_then(|motion| motion.camera.as_ref()) {
            Some(camera) => camera.at(time),
            None => self.camera,
        }
    }

    pub fn environment(&self) -> &Environment {
        &self.environment
    }

    pub fn lights(&self) -> &[Light] {
        &self.lights
    }

    pub fn objects(&self) -> &[SceneObject] {
        &self.objects
    }

    pub fn primitives(&self) -> &[Primitive] {
        self.aggregate.primitives()
    }

    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// What shadow feelers do at an object.
    #[inline]
    pub fn shadow_role(&self, object: ObjectId) -> ShadowRole {
        self.shadow_roles[object.0 as usize]
    }

    /// The object of a hit's primitive index.
    #[inline]
    pub fn object(&self, object: ObjectId) -> &SceneObject {
        &self.objects[object.0 as usize]
    }

    /// The object's (slot 0) material: the one that fills its inside.
    #[inline]
    pub fn material_of(&self, object: ObjectId) -> &Material {
        &self.materials[self.object(object).material.0 as usize]
    }

    /// The material at a part of an object (a mesh face's own material).
    #[inline]
    pub fn material_at(&self, object: ObjectId, part: u32) -> &Material {
        &self.materials[self.material_id_at(object, part).0 as usize]
    }

    /// Which material is at a part of an object.
    #[inline]
    pub fn material_id_at(&self, object: ObjectId, part: u32) -> MaterialId {
        let entry = self.object(object);
        match self.primitives()[object.0 as usize].material_slot(part) {
            0 => entry.material,
            slot => entry.more_materials.get(usize::from(slot) - 1).copied().unwrap_or(entry.material),
        }
    }

    /// The material's name in the scene file (`material N` for one added without a name).
    pub fn material_name(&self, material: MaterialId) -> &str {
        self.material_names.get(material.0 as usize).map_or("", String::as_str)
    }

    /// The medium inside an object, if it is closed and transparent.
    #[inline]
    pub fn interior_of(&self, object: ObjectId) -> Option<Interior> {
        self.interiors[object.0 as usize]
    }

    /// The media that contain `point`, lowest priority first and in object order among
    /// equals: the stack a ray starting there is in (a camera under water).
    pub fn interiors_containing(&self, point: crate::math::Vec3A) -> Vec<Interior> {
        let mut containing: Vec<Interior> = self
            .interiors
            .iter()
            .flatten()
            .filter(|interior| self.primitives()[interior.object.0 as usize].contains(point))
            .copied()
            .collect();
        containing.sort_by_key(|interior| (interior.priority, interior.object.0));
        containing
    }
}
