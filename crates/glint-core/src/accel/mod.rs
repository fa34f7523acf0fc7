//! Finding what a ray hits among all primitives of a scene.
//!
//! The three traversals DESIGN.md principle 4 asks for: the nearest hit (camera, reflected and
//! refracted rays), every hit (shadow feelers that multiply transparencies) and any hit (pure
//! occlusion). Bounded primitives sit in a bounding volume hierarchy (binned SAH, see
//! [`build`]); unbounded ones (planes) are few and are tested on every ray.

mod build;
mod node;

pub use node::BvhNode;

use crate::geometry::{Candidate, Primitive, SurfaceHit};
use crate::math::Ray;
use build::BuildItem;
use node::RayBoxTest;
use std::ops::ControlFlow;

/// Room for the far children of one root-to-leaf path: more than the builder's depth bound
/// of `MEDIAN_DEPTH + 32`.
const STACK_DEPTH: usize = 64;
const _: () = assert!(build::MEDIAN_DEPTH + 32 < STACK_DEPTH);

/// All primitives of a scene, searchable.
#[derive(Clone, Debug, Default)]
pub struct Aggregate {
    primitives: Vec<Primitive>,
    nodes: Vec<BvhNode>,
    /// Primitive indices in the order the leaves refer to them.
    order: Vec<u32>,
    /// Primitives with infinite bounds, outside the hierarchy.
    unbounded: Vec<u32>,
}

impl Aggregate {
    pub fn new(primitives: Vec<Primitive>) -> Self {
        let mut items = Vec::with_capacity(primitives.len());
        let mut unbounded = Vec::new();
        for (index, primitive) in primitives.iter().enumerate() {
            let bounds = primitive.world_bounds();
            if bounds.is_finite() {
                items.push(BuildItem { bounds, centroid: (bounds.min + bounds.max) * 0.5, index: index as u32 });
            } else {
                unbounded.push(index as u32);
            }
        }
        let (nodes, order) = build::build(items);
        Self { primitives, nodes, order, unbounded }
    }

    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The hierarchy's nodes, depth first (for statistics and tests).
    pub fn nodes(&self) -> &[BvhNode] {
        &self.nodes
    }

    /// The nearest hit with `0 < t < t_max`.
    pub fn closest_hit(&self, ray: &Ray, t_max: f32) -> Option<SurfaceHit> {
        let mut nearest: Option<(u32, Candidate)> = None;
        let mut t_nearest = t_max;
        let mut test = |index: u32, t_limit: &mut f32| {
            if let Some(candidate) = self.primitives[index as usize].intersect(ray, *t_limit) {
                *t_limit = candidate.t;
                nearest = Some((index, candidate));
            }
            ControlFlow::Continue(())
        };
        for &index in &self.unbounded {
            let _ = test(index, &mut t_nearest);
        }
        let _ = self.traverse(ray, &mut t_nearest, true, &mut test);
        nearest.map(|(index, candidate)| self.primitives[index as usize].surface_hit(ray, &candidate, index))
    }

    /// Calls `visit(primitive, t)` for every hit with `0 < t < t_max`, in no particular
    /// order, until it breaks.
    pub fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, mut visit: F) -> ControlFlow<()>
    where
        F: FnMut(u32, f32) -> ControlFlow<()>,
    {
        let mut test = |index: u32, t_limit: &mut f32| {
            self.primitives[index as usize].for_each_hit(ray, *t_limit, &mut |candidate| visit(index, candidate.t))
        };
        let mut limit = t_max;
        for &index in &self.unbounded {
            test(index, &mut limit)?;
        }
        self.traverse(ray, &mut limit, false, &mut test)
    }

    /// Whether any primitive that `counts` accepts is hit with `0 < t < t_max`; stops at
    /// the first one found.
    pub fn any_hit<F>(&self, ray: &Ray, t_max: f32, counts: F) -> bool
    where
        F: Fn(u32) -> bool,
    {
        let mut test = |index: u32, t_limit: &mut f32| {
            if counts(index) && self.primitives[index as usize].intersect(ray, *t_limit).is_some() {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        };
        let mut limit = t_max;
        for &index in &self.unbounded {
            if test(index, &mut limit).is_break() {
                return true;
            }
        }
        self.traverse(ray, &mut limit, false, &mut test).is_break()
    }

    /// Visits the primitives of every leaf whose box the ray enters before `t_max`, which
    /// `visit` may lower as it finds hits. `near_first` orders children by the ray's
    /// direction, which lets the closest-hit search cull more.
    #[inline]
    fn traverse<F>(&self, ray: &Ray, t_max: &mut f32, near_first: bool, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(u32, &mut f32) -> ControlFlow<()>,
    {
        if self.nodes.is_empty() {
            return ControlFlow::Continue(());
        }
        let test = RayBoxTest::new(ray);
        let mut stack = [0u32; STACK_DEPTH];
        let mut depth = 0usize;
        let mut current = 0u32;
        loop {
            let node = &self.nodes[current as usize];
            if node.hit_by(&test, *t_max) {
                if node.is_leaf() {
                    let first = node.offset() as usize;
                    for &index in &self.order[first..first + node.count() as usize] {
                        visit(index, t_max)?;
                    }
                } else {
                    let (first, second) = (current + 1, node.offset());
                    let (near, far) =
                        if near_first && test.negative[node.axis()] { (second, first) } else { (first, second) };
                    // Always true: the builder bounds the tree's depth below STACK_DEPTH.
                    if depth < STACK_DEPTH {
                        stack[depth] = far;
                        depth += 1;
                    }
                    current = near;
                    continue;
                }
            }
            if depth == 0 {
                return ControlFlow::Continue(());
            }
            depth -= 1;
            current = stack[depth];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Plane, Shape, Sphere};
    use crate::math::{Transform, Vec3A};

    /// A grid of small spheres and a floor.
    fn scene() -> Aggregate {
        let mut primitives = vec![Primitive::new(Shape::Plane(Plane), Transform::translation(-Vec3A::Y))];
        for index in 0..400 {
            let center = Vec3A::new((index % 20) as f32, ((index * 7) % 5) as f32 * 0.3, (index / 20) as f32);
            primitives.push(Primitive::new(Shape::Sphere(Sphere::new(center, 0.35)), Transform::IDENTITY));
        }
        Aggregate::new(primitives)
    }

    fn brute_force_closest(aggregate: &Aggregate, ray: &Ray) -> Option<(u32, f32)> {
        aggregate
            .primitives()
            .iter()
            .enumerate()
            .filter_map(|(index, primitive)| primitive.intersect(ray, f32::INFINITY).map(|c| (index as u32, c.t)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    #[test]
    fn the_hierarchy_finds_what_brute_force_finds() {
        let aggregate = scene();
        assert!(aggregate.nodes().len() > 50);
        for step in 0..2000 {
            let angle = step as f32 * 0.0137;
            let origin = Vec3A::new(10.0 + 14.0 * angle.cos(), 3.0 + (step % 7) as f32, 10.0 + 14.0 * angle.sin());
            let target = Vec3A::new((step % 23) as f32, 0.0, ((step * 3) % 21) as f32);
            let ray = Ray::new(origin, (target - origin).normalize());
            let expected = brute_force_closest(&aggregate, &ray);
            let found = aggregate.closest_hit(&ray, f32::INFINITY).map(|hit| (hit.primitive, hit.t));
            assert_eq!(found, expected, "ray {step}");
            let mut all = 0;
            let _ = aggregate.for_each_hit(&ray, f32::INFINITY, |_, _| {
                all += 1;
                ControlFlow::Continue(())
            });
            assert_eq!(all > 0, expected.is_some());
            assert_eq!(aggregate.any_hit(&ray, f32::INFINITY, |_| true), expected.is_some());
        }
    }
}
