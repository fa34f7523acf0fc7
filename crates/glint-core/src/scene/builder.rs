use super::{Environment, Interior, MaterialId, ObjectId, Scene, SceneMotion, SceneObject, ShadowRole};
use crate::accel::{Aggregate, FeelerCells};
use crate::camera::Camera;
use crate::camera::CameraMotion;
use crate::geometry::{Primitive, Shape, UvNeed};
use crate::light::{Light, PointLight, SpotLight};
use crate::material::Material;
use crate::math::Transform;
use crate::math::motion::{ObjectMotion, Shutter};
use rayon::prelude::*;

/// A mistake in building a scene through the library API. Scene files are validated before
/// they get here, so a user sees these only from code.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SceneError {
    #[error("object `{object}` uses material #{material}, but the scene has {count} materials")]
    UnknownMaterial { object: String, material: u32, count: usize },
    #[error("object `{object}` has no material")]
    NoMaterial { object: String },
    #[error("the scene has more than {} objects", u32::MAX)]
    TooManyObjects,
}

/// Collects the parts of a scene, then freezes them into a [`Scene`].
#[derive(Debug)]
pub struct SceneBuilder {
    camera: Camera,
    environment: Environment,
    materials: Vec<Material>,
    material_names: Vec<String>,
    primitives: Vec<Primitive>,
    objects: Vec<SceneObject>,
    lights: Vec<Light>,
    shutter: Option<Shutter>,
    camera_motion: Option<CameraMotion>,
    object_motions: Vec<(u32, ObjectMotion)>,
}

impl SceneBuilder {
    pub fn new(camera: Camera) -> Self {
        Self {
            camera,
            environment: Environment::default(),
            materials: Vec::new(),
            material_names: Vec::new(),
            primitives: Vec::new(),
            objects: Vec::new(),
            lights: Vec::new(),
            shutter: None,
            camera_motion: None,
            object_motions: Vec::new(),
        }
    }

    /// Opens the shutter over `shutter` (motion blur): each sample is taken at a time of
    /// it, where the camera and the objects given motions are then. Without a shutter, or
    /// with one over which nothing moves, the scene is a still and draws no times.
    pub fn shutter(&mut self, shutter: Shutter) -> &mut Self {
        self.shutter = Some(shutter);
        self
    }

    /// Moves the camera during the exposure. Its poses' camera at time 0, if it has one,
    /// should be the builder's camera (the frame's).
    pub fn camera_motion(&mut self, motion: CameraMotion) -> &mut Self {
        self.camera_motion = Some(motion);
        self
    }

    /// Moves `object` during the exposure: at time `t` it is where it was added, moved by
    /// `motion.at(t)` after `motion.at(0)` is undone (so it was added at `motion.at(0)`,
    /// as a frame places it).
    pub fn object_motion(&mut self, object: ObjectId, motion: ObjectMotion) -> &mut Self {
        self.object_motions.push((object.0, motion));
        self
    }

    pub fn environment(&mut self, environment: Environment) -> &mut Self {
        self.environment = environment;
        self
    }

    pub fn add_material(&mut self, material: Material) -> MaterialId {
        let name = format!("material {}", self.materials.len());
        self.add_named_material(name, material)
    }

    /// Adds a material with the name explanations will show for it.
    pub fn add_named_material(&mut self, name: impl Into<String>, material: Material) -> MaterialId {
        self.materials.push(material);
        self.material_names.push(name.into());
        MaterialId((self.materials.len() - 1) as u32)
    }

    pub fn add_light(&mut self, light: Light) -> &mut Self {
        self.lights.push(light);
        self
    }

    /// Adds a shape placed by `world_from_object`, made of `material`.
    pub fn add_object(
        &mut self,
        name: impl Into<String>,
        shape: Shape,
        world_from_object: Transform,
        material: MaterialId,
        casts_shadow: bool,
    ) -> Result<ObjectId, SceneError> {
        self.add_object_with_slots(name, shape, world_from_object, &[material], casts_shadow)
    }

    /// Adds a shape whose parts use several materials: `materials[slot]` for a mesh face's
    /// material slot (the first also fills the inside). At least one material is needed.
    pub fn add_object_with_slots(
        &mut self,
        name: impl Into<String>,
        shape: Shape,
        world_from_object: Transform,
        materials: &[MaterialId],
        casts_shadow: bool,
    ) -> Result<ObjectId, SceneError> {
        let name = name.into();
        let Some((&material, more)) = materials.split_first() else {
            return Err(SceneError::NoMaterial { object: name });
        };
        if let Some(unknown) = materials.iter().find(|id| id.0 as usize >= self.materials.len()) {
            return Err(SceneError::UnknownMaterial { object: name, material: unknown.0, count: self.materials.len() });
        }
        let index = u32::try_from(self.objects.len()).map_err(|_| SceneError::TooManyObjects)?;
        self.primitives.push(Primitive::new(shape, world_from_object));
        self.objects.push(SceneObject { name, material, more_materials: more.to_vec(), casts_shadow });
        Ok(ObjectId(index))
    }

    pub fn build(self) -> Scene {
        let interiors: Vec<Option<Interior>> = self
            .objects
            .iter()
            .zip(&self.primitives)
            .enumerate()
            .map(|(index, (object, primitive))| {
                let material = &self.materials[object.material.0 as usize];
                (primitive.is_closed() && material.is_transparent()).then_some(Interior {
                    object: ObjectId(index as u32),
                    ior: material.ior,
                    priority: material.priority,
                })
            })
            .collect();
        let mut prioritized_interiors: Vec<Interior> = interiors.iter().flatten().copied().collect();
        let first_priority = prioritized_interiors.first().map(|interior| interior.priority);
        if prioritized_interiors.iter().all(|interior| Some(interior.priority) == first_priority) {
            prioritized_interiors.clear();
        }
        prioritized_interiors.sort_by_key(|interior| std::cmp::Reverse(interior.priority));
        let shadow_roles = self
            .objects
            .iter()
            .map(|object| {
                if !object.casts_shadow {
                    ShadowRole::Ignored
                } else if object.materials().any(|id| self.materials[id.0 as usize].is_transparent()) {
                    ShadowRole::Transparent
                } else {
                    ShadowRole::Opaque
                }
            })
            .collect();
        let uv_needs = self
            .objects
            .iter()
            .map(|object| {
                if object.materials().any(|id| self.materials[id.0 as usize].color.reads_uv()) {
                    UvNeed::Needed
                } else {
                    UvNeed::Unneeded
                }
            })
            .collect();
        let reentries = self.primitives.iter().map(|primitive| primitive.shape.reentry()).collect();
        let motion = self.shutter.and_then(|shutter| {
            let camera = self
                .camera_motion
                .filter(|camera| camera.poses().windows(2).any(|pair| pair[0].camera != pair[1].camera));
            SceneMotion::new(shutter, camera, self.object_motions, &self.primitives).map(Box::new)
        });
        // Moving objects are left out of the hierarchy and the buffers: their own are
        // over the boxes they sweep (scene/motion.rs).
        let aggregate = match &motion {
            Some(motion) => Aggregate::with_still(self.primitives, |object| !motion.moves(object)),
            None => Aggregate::new(self.primitives),
        };
        // Each buffer is built on its own: on all cores, they are as they would be on one.
        // In a scene of many objects they are a large part of the loading, before any ray
        // (docs/performance.md).
        // A buffer lists what stands between one point (or one direction) and the scene, so
        // only a delta light gets one, and the camera's (the vista buffer) serves only rays
        // from its one position: a light sampled over an area gets `None` here and its
        // feelers walk the hierarchy, as the rays of a camera with a lens do
        // (`Scene::closest_hit_past` takes the buffer only for a ray from the position).
        // docs/performance.md measures what the buffers still win.
        let (light_buffers, vista_buffer) = rayon::join(
            || {
                self.lights
                    .par_iter()
                    .map(|light| match light {
                        Light::Point(PointLight { position, .. }) | Light::Spot(SpotLight { position, .. }) => {
                            aggregate.light_buffer(*position).map(FeelerCells::Point)
                        }
                        Light::Directional(light) => {
                            aggregate.parallel_buffer(-light.direction).map(FeelerCells::Direction)
                        }
                        Light::Rect(_) | Light::Disk(_) | Light::Sphere(_) => None,
                    })
                    .collect()
            },
            || aggregate.light_buffer(self.camera.position()),
        );
        let optics = super::optics::SceneOptics::of(&self.materials);
        Scene {
            aggregate,
            objects: self.objects,
            interiors,
            optics,
            materials: self.materials,
            material_names: self.material_names,
            lights: self.lights,
            camera: self.camera,
            environment: self.environment,
            prioritized_interiors,
            shadow_roles,
            uv_needs,
            light_buffers,
            vista_buffer,
            reentries,
            motion,
        }
    }
}
