//! The one scene description every reader lowers into, and that one builder
//! (`build/`) turns into a core [`glint_core::scene::Scene`].
//!
//! In the spirit of pbrt-v4's `BasicSceneBuilder` entities and Mitsuba 3's scene nodes: the
//! readers keep their own syntax and their own attribute stacks (a group's placement and
//! material, a define's keys), and hand over flat, resolved items: each object with its
//! world placement, its geometry, the material it uses and the place it came from. What the
//! description holds means the same whatever the format; what differs between formats (the
//! book's shading rules, its pattern spaces) is a value of the description, not a second
//! build loop.
//!
//! Adding a format is a module that produces a [`SceneDescription`]; adding a kind of item
//! all formats may have is a field here and its step in the builder.

mod geometry;

pub use geometry::{Geometry, MeshNormals};

use crate::assets::Assets;
use crate::source::Place;
use glint_core::camera::{Camera, CameraMotion};
use glint_core::light::Light;
use glint_core::material::Material;
use glint_core::math::Transform;
use glint_core::math::motion::{ObjectMotion, Shutter};
use glint_core::render::RenderSettings;
use glint_core::scene::Environment;

/// A scene, read and resolved, before it is built.
#[derive(Clone, Debug)]
pub struct SceneDescription {
    /// `None` when the scene has none or it was invalid (the reader said why): the builder
    /// goes on with a stand-in to find the remaining errors, and builds nothing.
    pub camera: Option<Camera>,
    pub environment: Environment,
    /// The render the scene asks for: size, samples, the shading model and its limits.
    pub settings: RenderSettings,
    /// Every material an object may use, by index ([`ObjectMaterial::Listed`]).
    pub materials: Vec<NamedMaterial>,
    /// What an object that names no material is made of, when its geometry brings none.
    pub default_material: NamedMaterial,
    pub lights: Vec<LightDescription>,
    pub objects: Vec<ObjectDescription>,
    /// The files the objects name (meshes), by [`crate::assets::AssetId`].
    pub assets: Assets,
    /// The frame count of an animated scene; `None` for a still.
    pub frames: Option<u32>,
    /// The shutter interval of motion blur, in frames from the frame described; `None` for
    /// none (or an empty one).
    pub shutter: Option<Shutter>,
    /// The camera's poses over the shutter interval, where it moves then.
    pub camera_motion: Option<CameraMotion>,
    /// What the reader tells about every scene of its format (`glint check` prints it after
    /// the builder's notes).
    pub notes: Vec<String>,
}

/// A material with the name explanations and statistics show for it.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedMaterial {
    pub name: String,
    pub material: Material,
    /// Where it was defined; `None` for a ready material or a default.
    pub place: Option<Place>,
}

impl NamedMaterial {
    pub fn new(name: impl Into<String>, material: Material, place: Option<Place>) -> Self {
        Self { name: name.into(), material, place }
    }
}

/// A light, and the place that defined it.
#[derive(Clone, Debug, PartialEq)]
pub struct LightDescription {
    pub light: Light,
    pub place: Option<Place>,
}

/// One object: what it is, where it is, what it is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectDescription {
    /// The name explanations show ("glass ball", "group/member", "sphere (line 12)").
    pub name: String,
    pub geometry: Geometry,
    /// The geometry's own space placed in the world.
    pub world_from_object: Transform,
    pub material: ObjectMaterial,
    /// The space the material's patterns are evaluated in, where it is not the geometry's
    /// own: The Ray Tracer Challenge evaluates them in the object's space as the book
    /// places it, which is not glint's shape space for a cone segment or for a mesh moved
    /// into the world.
    pub pattern_world_from_object: Option<Transform>,
    pub casts_shadow: bool,
    /// How the object moves while the shutter is open: at time `t` it is at
    /// `world_from_object` moved by `motion.at(t)` after `motion.at(0)` (motion blur).
    pub motion: Option<ObjectMotion>,
    /// Where the object was written.
    pub place: Option<Place>,
}

/// Which material an object uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObjectMaterial {
    /// `SceneDescription::materials[index]`.
    Listed(usize),
    /// None named: its mesh file's own materials when it has some, else the description's
    /// default material.
    FromGeometryOrDefault,
}
