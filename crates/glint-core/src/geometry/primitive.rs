use super::{Candidate, Intersect, Shape};
use crate::math::{Bounds3, Ray, Transform, Vec2, Vec3A};
use std::ops::ControlFlow;

/// A shape placed in the world by an affine transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub shape: Shape,
    world_from_object: Transform,
    object_from_world: Transform,
    world_bounds: Bounds3,
}

/// The surface at a hit, in world space: what shading and ray spawning need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceHit {
    pub t: f32,
    /// The hit point and a bound on its absolute error per axis, for [`crate::math::spawn_ray`].
    pub point: Vec3A,
    pub point_error: Vec3A,
    /// Unit geometric normal, pointing out of closed shapes. Not yet flipped towards the ray.
    pub geometric_normal: Vec3A,
    /// Unit shading normal, on the same side as the geometric normal.
    pub shading_normal: Vec3A,
    pub uv: Vec2,
    /// The hit point in object space, where solid patterns are evaluated.
    pub object_point: Vec3A,
    /// Index of the primitive in its scene.
    pub primitive: u32,
}

impl SurfaceHit {
    /// Whether the ray arrived on the side the geometric normal points to: for a closed
    /// shape, whether it is entering.
    #[inline]
    pub fn is_front_face(&self, ray_direction: Vec3A) -> bool {
        ray_direction.dot(self.geometric_normal) < 0.0
    }
}

impl Primitive {
    pub fn new(shape: Shape, world_from_object: Transform) -> Self {
        let object_bounds = shape.bounds();
        let world_bounds = if object_bounds.is_finite() {
            object_bounds
                .corners()
                .into_iter()
                .fold(Bounds3::EMPTY, |bounds, corner| bounds.include(world_from_object.point(corner)))
        } else {
            Bounds3::INFINITE
        };
        Self { shape, world_from_object, object_from_world: world_from_object.inverse(), world_bounds }
    }

    pub fn world_from_object(&self) -> &Transform {
        &self.world_from_object
    }

    pub fn world_bounds(&self) -> Bounds3 {
        self.world_bounds
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        self.shape.intersect(&self.object_from_world.ray(ray), t_max)
    }

    #[inline]
    pub fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.shape.for_each_hit(&self.object_from_world.ray(ray), t_max, visit)
    }

    /// Whether a world-space point is inside the volume this primitive encloses.
    pub fn contains(&self, point: Vec3A) -> bool {
        self.shape.contains(self.object_from_world.point(point))
    }

    pub fn is_closed(&self) -> bool {
        self.shape.is_closed()
    }

    /// The world-space surface record of a candidate returned for `ray`.
    pub fn surface_hit(&self, ray: &Ray, candidate: &Candidate, primitive: u32) -> SurfaceHit {
        let local = self.shape.surface(&self.object_from_world.ray(ray), candidate);
        let (point, point_error) = self.world_from_object.point_with_error(local.point, local.point_error);
        let geometric_normal = self.world_from_object.normal(local.normal).normalize();
        let shading_normal = self.world_from_object.normal(local.shading_normal).normalize();
        SurfaceHit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal,
            shading_normal,
            uv: local.uv,
            object_point: local.point,
            primitive,
        }
    }
}
