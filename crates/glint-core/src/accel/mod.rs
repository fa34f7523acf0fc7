//! Finding what a ray hits among all primitives of a scene.
//!
//! The three traversals DESIGN.md principle 4 asks for: the nearest hit (camera, reflected and
//! refracted rays), every hit (shadow feelers that multiply transparencies) and any hit (pure
//! occlusion). Today the primitives are searched in a flat list; a bounding volume hierarchy
//! replaces the list behind this same interface.

use crate::geometry::{Primitive, SurfaceHit};
use crate::math::Ray;
use std::ops::ControlFlow;

/// All primitives of a scene, searchable.
#[derive(Clone, Debug, Default)]
pub struct Aggregate {
    primitives: Vec<Primitive>,
}

impl Aggregate {
    pub fn new(primitives: Vec<Primitive>) -> Self {
        Self { primitives }
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The nearest hit with `0 < t < t_max`.
    pub fn closest_hit(&self, ray: &Ray, t_max: f32) -> Option<SurfaceHit> {
        let mut nearest = None;
        let mut t_nearest = t_max;
        for (index, primitive) in self.primitives.iter().enumerate() {
            if let Some(candidate) = primitive.intersect(ray, t_nearest) {
                t_nearest = candidate.t;
                nearest = Some((index, candidate));
            }
        }
        nearest.map(|(index, candidate)| self.primitives[index].surface_hit(ray, &candidate, index as u32))
    }

    /// Calls `visit(primitive, t)` for every hit with `0 < t < t_max`, in no particular
    /// order, until it breaks. Returns whether it broke.
    pub fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, mut visit: F) -> ControlFlow<()>
    where
        F: FnMut(u32, f32) -> ControlFlow<()>,
    {
        for (index, primitive) in self.primitives.iter().enumerate() {
            primitive.for_each_hit(ray, t_max, &mut |candidate| visit(index as u32, candidate.t))?;
        }
        ControlFlow::Continue(())
    }

    /// Whether any primitive that `counts` accepts is hit with `0 < t < t_max`; stops at
    /// the first one found.
    pub fn any_hit<F>(&self, ray: &Ray, t_max: f32, counts: F) -> bool
    where
        F: Fn(u32) -> bool,
    {
        self.primitives
            .iter()
            .enumerate()
            .any(|(index, primitive)| counts(index as u32) && primitive.intersect(ray, t_max).is_some())
    }
}
