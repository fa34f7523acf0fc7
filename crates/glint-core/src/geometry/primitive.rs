use super::{Candidate, Intersect, Shape};
use crate::bvh::{TraversalCounter, Uncounted};
use crate::math::{Bounds3, Ray, Transform, Vec2, Vec3A};
use std::ops::ControlFlow;

#[cfg(feature = "packets")]
mod packet;

/// A shape placed in the world by an affine transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    pub shape: Shape,
    world_from_object: Transform,
    /// The shape's coordinates are already world coordinates (a triangle moved at build
    /// time); the transform only maps hit points back for solid patterns.
    shape_in_world: bool,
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
    /// Surface coordinates in the one convention ([`super::LocalHit::uv`]); zero where they
    /// were not asked for ([`UvNeed::Unneeded`]).
    pub uv: Vec2,
    /// Where surface patterns lay their cells ([`super::LocalHit::pattern_uv`]); zero where
    /// surface coordinates were not asked for.
    pub pattern_uv: Vec2,
    /// The hit point in object space, where solid patterns are evaluated.
    pub object_point: Vec3A,
    /// Index of the primitive in its scene.
    pub primitive: u32,
    /// Which part of the shape was hit (a mesh's triangle), for per-part materials.
    pub part: u32,
}

/// Whether a surface record is to carry its surface coordinates: only textures read them,
/// and on curved shapes they cost trigonometry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UvNeed {
    Needed,
    /// `uv` and `pattern_uv` may be left zero.
    Unneeded,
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
    /// Places `shape` by `world_from_object`. Triangles are moved into world space here,
    /// as pbrt-v4 stores meshes: intersecting in object space would add the rounding of the
    /// ray's map to object space, which near grazing incidence exceeds the spawn offset.
    pub fn new(shape: Shape, world_from_object: Transform) -> Self {
        let (shape, shape_in_world) = match shape {
            Shape::Triangle(triangle) if !world_from_object.is_identity() => {
                (Shape::Triangle(triangle.transformed(&world_from_object)), true)
            }
            other => (other, world_from_object.is_identity()),
        };
        let object_bounds = shape.bounds();
        let world_bounds = if shape_in_world || !object_bounds.is_finite() {
            object_bounds
        } else {
            object_bounds
                .corners()
                .into_iter()
                .fold(Bounds3::EMPTY, |bounds, corner| bounds.include(world_from_object.point(corner)))
        };
        Self { shape, world_from_object, shape_in_world, world_bounds }
    }

    pub fn world_from_object(&self) -> &Transform {
        &self.world_from_object
    }

    pub fn world_bounds(&self) -> Bounds3 {
        self.world_bounds
    }

    /// The ray in the shape's coordinates, and the parameter shift that took (see
    /// [`Transform::inverse_ray_past_error`]).
    #[inline]
    pub(super) fn shape_ray(&self, ray: &Ray) -> (Ray, f32) {
        if self.shape_in_world { (*ray, 0.0) } else { self.world_from_object.inverse_ray_past_error(ray) }
    }

    /// The nearest hit with `0 < t < t_max`; `t` is a parameter of the world ray.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        self.intersect_counted(ray, t_max, &mut Uncounted)
    }

    /// [`Primitive::intersect`], counting the work of meshes' and CSGs' traversals.
    #[inline]
    pub fn intersect_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Option<Candidate> {
        let (shape_ray, shift) = self.shape_ray(ray);
        let candidate = match &self.shape {
            Shape::Mesh(mesh) => mesh.intersect_counted(&shape_ray, t_max - shift, stats),
            Shape::Csg(csg) => csg.intersect_counted(&shape_ray, t_max - shift, stats),
            shape => shape.intersect(&shape_ray, t_max - shift),
        }?;
        Some(Candidate { t: candidate.t + shift, ..candidate })
    }

    /// Whether anything is hit with `0 < t < t_max`, counting traversal work.
    #[inline]
    pub fn occluded_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> bool {
        let (shape_ray, shift) = self.shape_ray(ray);
        match &self.shape {
            Shape::Mesh(mesh) => mesh.occluded_counted(&shape_ray, t_max - shift, stats),
            Shape::Csg(csg) => csg.occluded_counted(&shape_ray, t_max - shift, stats),
            shape => shape.occluded(&shape_ray, t_max - shift),
        }
    }

    #[inline]
    pub fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.for_each_hit_counted(ray, t_max, &mut Uncounted, visit)
    }

    /// [`Primitive::for_each_hit`], counting the work of meshes' and CSGs' traversals.
    #[inline]
    pub fn for_each_hit_counted<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        let (shape_ray, shift) = self.shape_ray(ray);
        let mut shifted = |candidate: Candidate| visit(Candidate { t: candidate.t + shift, ..candidate });
        match &self.shape {
            Shape::Mesh(mesh) => mesh.for_each_hit_counted(&shape_ray, t_max - shift, stats, &mut shifted),
            Shape::Csg(csg) => csg.for_each_hit_counted(&shape_ray, t_max - shift, stats, &mut shifted),
            shape => shape.for_each_hit(&shape_ray, t_max - shift, &mut shifted),
        }
    }

    /// Whether a world-space point is inside the volume this primitive encloses.
    pub fn contains(&self, point: Vec3A) -> bool {
        let point = if self.shape_in_world { point } else { self.world_from_object.inverse_point(point) };
        self.shape.contains(point)
    }

    pub fn is_closed(&self) -> bool {
        self.shape.is_closed()
    }

    /// The world-space surface record of a candidate returned for `ray`.
    pub fn surface_hit(&self, ray: &Ray, candidate: &Candidate, primitive: u32) -> SurfaceHit {
        self.surface_hit_with(ray, candidate, primitive, UvNeed::Needed)
    }

    /// [`Primitive::surface_hit`], with surface coordinates only where `uv` asks for them.
    #[inline]
    pub fn surface_hit_with(&self, ray: &Ray, candidate: &Candidate, primitive: u32, uv: UvNeed) -> SurfaceHit {
        let (shape_ray, shift) = self.shape_ray(ray);
        let candidate_here = Candidate { t: candidate.t - shift, ..*candidate };
        let local = match uv {
            UvNeed::Needed => self.shape.surface(&shape_ray, &candidate_here),
            UvNeed::Unneeded => self.shape.surface_without_uv(&shape_ray, &candidate_here),
        };
        if self.shape_in_world {
            return SurfaceHit {
                t: candidate.t,
                point: local.point,
                point_error: local.point_error,
                geometric_normal: local.normal.normalize(),
                shading_normal: local.shading_normal.normalize(),
                uv: local.uv,
                pattern_uv: local.pattern_uv,
                object_point: self.world_from_object.inverse_point(local.point),
                primitive,
                part: candidate.part,
            };
        }
        let (point, point_error) = self.world_from_object.point_with_error(local.point, local.point_error);
        SurfaceHit {
            t: candidate.t,
            point,
            point_error,
            geometric_normal: self.world_from_object.normal(local.normal).normalize(),
            shading_normal: self.world_from_object.normal(local.shading_normal).normalize(),
            uv: local.uv,
            pattern_uv: local.pattern_uv,
            object_point: local.point,
            primitive,
            part: candidate.part,
        }
    }

    /// The material slot of a hit's part: a mesh's per-face material, 0 for everything else.
    #[inline]
    pub fn material_slot(&self, part: u32) -> u16 {
        match &self.shape {
            Shape::Mesh(mesh) => mesh.slot(part),
            _ => 0,
        }
    }
}
