//! Constructive solid geometry: union, intersection and difference of closed shapes, nested
//! to any depth (Roth, "Ray Casting for Modeling Solids", Computer Graphics and Image
//! Processing 18, 1982; POV-Ray's CSG).
//!
//! A ray's hits on each child are kept or dropped by testing the hit point against the other
//! children: a union keeps a child's surface outside all the others, an intersection keeps
//! it inside all of them, and a difference keeps the first child's surface outside the rest
//! and the rest's surfaces inside the first, with their normals turned, so the result is a
//! closed shape whose normals point out. The media stack sees it as one object: entering and
//! leaving follow the (turned) normals.

use super::csg_span::{intersection_span, spans_apply};
use super::{Candidate, Intersect, LocalHit, Primitive, UvNeed};
use crate::bvh::{TraversalCounter, Uncounted};
use crate::math::{Bounds3, Ray, Vec3A};
use std::ops::ControlFlow;

/// How the children combine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOperation {
    Union,
    Intersection,
    /// The first child minus all the others.
    Difference,
}

/// Why children cannot be combined.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CsgError {
    #[error("a CSG needs at least two children, not {0}")]
    TooFewChildren(usize),
    #[error("child {0} of the CSG is not a closed shape (a {1}); CSG needs an inside")]
    OpenChild(usize, &'static str),
}

/// A part bit marking a hit on a subtracted child, whose normal is turned.
const TURNED: u32 = 1 << 31;
/// A part bit marking a hit that carries its child's own candidate: the child's part in the
/// bits above the child's index, its `u` and `v` as they are. Its surface then needs no
/// second intersection of the child. A child part too large for the bits left (a nested
/// CSG's, whose own flag bits are set) is found again by intersecting the child.
const CARRIED: u32 = 1 << 30;

/// Children are placed in the CSG's own space by their transforms.
#[derive(Clone, Debug, PartialEq)]
pub struct Csg {
    operation: CsgOperation,
    children: Vec<Primitive>,
    bounds: Bounds3,
    /// Bits of a candidate's part that hold the child's index.
    index_bits: u32,
    /// An intersection of boxes, balls and half-spaces, found by its span along the ray
    /// ([`super::csg_span`]) instead of by containment tests.
    by_spans: bool,
}

impl Csg {
    pub fn new(operation: CsgOperation, children: Vec<Primitive>) -> Result<Self, CsgError> {
        if children.len() < 2 {
            return Err(CsgError::TooFewChildren(children.len()));
        }
        if let Some((index, child)) = children.iter().enumerate().find(|(_, child)| !child.is_closed()) {
            return Err(CsgError::OpenChild(index, child.shape.kind_name()));
        }
        let bounds = match operation {
            CsgOperation::Union => children.iter().fold(Bounds3::EMPTY, |b, c| b.union(c.world_bounds())),
            CsgOperation::Intersection => children.iter().skip(1).fold(children[0].world_bounds(), |b, c| {
                let other = c.world_bounds();
                Bounds3 { min: b.min.max(other.min), max: b.max.min(other.max) }
            }),
            CsgOperation::Difference => children[0].world_bounds(),
        };
        let index_bits = usize::BITS - (children.len() - 1).leading_zeros();
        let by_spans = operation == CsgOperation::Intersection && spans_apply(&children);
        Ok(Self { operation, children, bounds, index_bits, by_spans })
    }

    pub fn operation(&self) -> CsgOperation {
        self.operation
    }

    pub fn children(&self) -> &[Primitive] {
        &self.children
    }

    /// Whether a hit at `point` on child `index` is part of the combined surface, and
    /// whether its normal must be turned.
    fn keeps(&self, index: usize, point: Vec3A) -> Option<bool> {
        let others = || self.children.iter().enumerate().filter(move |(other, _)| *other != index);
        match self.operation {
            CsgOperation::Union => others().all(|(_, child)| !child.contains(point)).then_some(false),
            CsgOperation::Intersection => others().all(|(_, child)| child.contains(point)).then_some(false),
            CsgOperation::Difference if index == 0 => {
                others().all(|(_, child)| !child.contains(point)).then_some(false)
            }
            CsgOperation::Difference => (self.children[0].contains(point)
                && others().filter(|(other, _)| *other != 0).all(|(_, child)| !child.contains(point)))
            .then_some(true),
        }
    }

    /// The candidate of a kept hit on child `index`, carrying the child's own where it fits.
    #[inline]
    fn kept_candidate(&self, index: usize, turned: bool, child: &Candidate) -> Candidate {
        let turned = if turned { TURNED } else { 0 };
        // The bits above the index and below the flags; none are left for a CSG of 2^30
        // children, which no memory holds.
        if child.part >> 30u32.saturating_sub(self.index_bits) == 0 {
            let part = CARRIED | turned | child.part << self.index_bits | index as u32;
            Candidate { t: child.t, part, u: child.u, v: child.v }
        } else {
            Candidate { t: child.t, part: turned | index as u32, u: 0.0, v: 0.0 }
        }
    }

    /// Visits the kept hits, in no particular order; with `nearer_only`, only those nearer
    /// than every hit visited before (so the last one visited is the nearest).
    ///
    /// Deciding whether a hit is kept costs a containment test against every other child,
    /// so a nearest-hit search skips that test for hits no nearer than the best so far and
    /// asks later children only for hits before it. The result is the same as keeping every
    /// hit and taking the nearest: of equal distances the first found wins either way.
    ///
    /// A difference and an intersection lie inside their first child, so where the ray
    /// neither starts inside it nor meets it before `t_max`, the other children are not asked.
    ///
    /// The visitor is a trait object, not a generic: a CSG's children may be CSGs, and a
    /// generic visitor wrapping itself at each level would have no finite type.
    fn visit_kept<C: TraversalCounter>(
        &self,
        ray: &Ray,
        t_max: f32,
        nearer_only: bool,
        stats: &mut C,
        visit: &mut dyn FnMut(Candidate) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let mut limit = t_max;
        let mut first_met = false;
        for (index, child) in self.children.iter().enumerate() {
            if index == 1
                && !first_met
                && self.operation != CsgOperation::Union
                && !self.children[0].contains(ray.origin)
            {
                break;
            }
            child.for_each_hit_counted(ray, limit, stats, &mut |candidate| {
                first_met = true;
                if candidate.t >= limit {
                    return ControlFlow::Continue(());
                }
                match self.keeps(index, ray.at(candidate.t)) {
                    Some(turned) => {
                        if nearer_only {
                            limit = candidate.t;
                        }
                        visit(self.kept_candidate(index, turned, &candidate))
                    }
                    None => ControlFlow::Continue(()),
                }
            })?;
        }
        ControlFlow::Continue(())
    }

    /// [`Csg::visit_kept`] for an intersection of convex children: the entry and the exit of
    /// its span, where each lies within `0 < t < t_max` of its child; with `nearer_only`,
    /// the exit only where the entry is not visited.
    #[inline(never)]
    fn visit_span(
        &self,
        ray: &Ray,
        t_max: f32,
        nearer_only: bool,
        visit: &mut dyn FnMut(Candidate) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let Some((enter, exit)) = intersection_span(&self.children, ray) else { return ControlFlow::Continue(()) };
        let mut visited = false;
        for end in [enter, exit].into_iter().flatten() {
            if end.is_within(t_max) && !(nearer_only && visited) {
                visited = true;
                visit(self.kept_candidate(end.index, false, &end.on_csg_ray()))?;
            }
        }
        ControlFlow::Continue(())
    }
}

impl Csg {
    /// The kept hits by spans where the children allow it, else by containment.
    #[inline(always)]
    fn visit_kept_or_span<C: TraversalCounter>(
        &self,
        ray: &Ray,
        t_max: f32,
        nearer_only: bool,
        stats: &mut C,
        visit: &mut dyn FnMut(Candidate) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        if self.by_spans {
            return self.visit_span(ray, t_max, nearer_only, visit);
        }
        self.visit_kept(ray, t_max, nearer_only, stats, visit)
    }

    /// The nearest kept hit, counting the parts' traversal work into `stats`.
    pub fn intersect_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Option<Candidate> {
        let mut nearest: Option<Candidate> = None;
        let _ = self.visit_kept_or_span(ray, t_max, true, stats, &mut |candidate| {
            nearest = Some(candidate);
            ControlFlow::Continue(())
        });
        nearest
    }

    /// Every kept hit, counting the parts' traversal work into `stats`.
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
        self.visit_kept_or_span(ray, t_max, false, stats, visit)
    }

    /// Whether any kept hit lies within `t_max`, counting the parts' traversal work into
    /// `stats`: the first one found ends the search.
    pub fn occluded_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> bool {
        self.visit_kept_or_span(ray, t_max, false, stats, &mut |_| ControlFlow::Break(())).is_break()
    }

    /// The child's own surface at the hit, its normals turned for a subtracted child.
    fn surface_with(&self, ray: &Ray, candidate: &Candidate, uv: UvNeed) -> LocalHit {
        let index = (candidate.part & ((1 << self.index_bits) - 1)) as usize;
        let sign = if candidate.part & TURNED != 0 { -1.0 } else { 1.0 };
        let child = &self.children[index];
        let hit = child.surface_hit_with(ray, &self.child_candidate(child, ray, candidate), 0, uv);
        LocalHit {
            point: hit.point,
            point_error: hit.point_error,
            normal: hit.geometric_normal * sign,
            shading_normal: hit.shading_normal * sign,
            uv: hit.uv,
            pattern_uv: hit.pattern_uv,
        }
    }

    /// The child's candidate (a mesh's triangle, a box's face) of a kept hit: the one it
    /// carries, or else the one found again by repeating the child's intersection, which
    /// reproduces `t` bit for bit.
    fn child_candidate(&self, child: &Primitive, ray: &Ray, candidate: &Candidate) -> Candidate {
        if candidate.part & CARRIED != 0 {
            let part = (candidate.part & !(TURNED | CARRIED)) >> self.index_bits;
            return Candidate { part, ..*candidate };
        }
        let mut own = Candidate::at(candidate.t);
        let _ = child.for_each_hit(ray, f32::INFINITY, &mut |found| {
            if found.t == candidate.t {
                own = found;
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        });
        own
    }
}

impl Intersect for Csg {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        self.intersect_counted(ray, t_max, &mut Uncounted)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.visit_kept_or_span(ray, t_max, false, &mut Uncounted, visit)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.occluded_counted(ray, t_max, &mut Uncounted)
    }

    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        self.surface_with(ray, candidate, UvNeed::Needed)
    }

    /// The child's record without its surface coordinates: a cylinder's side then skips
    /// its `atan2`, as it does outside a CSG.
    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        self.surface_with(ray, candidate, UvNeed::Unneeded)
    }

    fn bounds(&self) -> Bounds3 {
        self.bounds
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn contains(&self, point: Vec3A) -> bool {
        let mut children = self.children.iter();
        match self.operation {
            CsgOperation::Union => children.any(|child| child.contains(point)),
            CsgOperation::Intersection => children.all(|child| child.contains(point)),
            CsgOperation::Difference => {
                children.next().is_some_and(|first| first.contains(point))
                    && children.all(|child| !child.contains(point))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{AxisBox, Cylinder, Shape, Sphere};
    use crate::math::Transform;

    fn ball(x: f32, radius: f32) -> Primitive {
        Primitive::new(Shape::Sphere(Sphere::new(Vec3A::new(x, 0.0, 0.0), radius)), Transform::IDENTITY)
    }

    /// The cube from -1 to 1 minus a ball at `(x, 0, 0)`.
    fn carved_cube(x: f32, radius: f32) -> Csg {
        let cube = Primitive::new(Shape::Box(AxisBox::new(Vec3A::splat(-1.0), Vec3A::splat(1.0))), Transform::IDENTITY);
        Csg::new(CsgOperation::Difference, vec![cube, ball(x, radius)]).unwrap()
    }

    /// `csg` united with a ball of radius 0.3 at the origin: a CSG nested in a CSG.
    fn with_small_ball(csg: Csg) -> Csg {
        Csg::new(CsgOperation::Union, vec![Primitive::new(Shape::Csg(csg), Transform::IDENTITY), ball(0.0, 0.3)])
            .unwrap()
    }

    /// Ray `step` of a fan from a ring of radius 3 at points scattered near the origin.
    fn fan_ray(step: usize) -> Ray {
        let angle = step as f32 * 0.173;
        let origin = Vec3A::new(3.0 * angle.cos(), (step % 7) as f32 * 0.3 - 0.9, 3.0 * angle.sin());
        let target = Vec3A::new((step % 5) as f32 * 0.3 - 0.6, 0.1, (step % 3) as f32 * 0.4 - 0.4);
        Ray::new(origin, (target - origin).normalize())
    }

    fn assert_close(found: &[f32], expected: &[f32]) {
        assert_eq!(found.len(), expected.len(), "{found:?}");
        for (t, e) in found.iter().zip(expected) {
            assert!((t - e).abs() < 1e-5, "{found:?} against {expected:?}");
        }
    }

    fn ts(csg: &Csg, ray: &Ray) -> Vec<f32> {
        let mut found = Vec::new();
        let _ = csg.for_each_hit(ray, f32::INFINITY, &mut |c| {
            found.push(c.t);
            ControlFlow::Continue(())
        });
        found.sort_by(f32::total_cmp);
        found
    }

    #[test]
    fn a_lens_is_the_intersection_of_two_balls() {
        // Balls of radius 2 at x = -1.5 and x = 1.5 overlap in a lens from x = -0.5 to 0.5.
        let lens = Csg::new(CsgOperation::Intersection, vec![ball(-1.5, 2.0), ball(1.5, 2.0)]).unwrap();
        let ray = Ray::new(Vec3A::new(-5.0, 0.0, 0.0), Vec3A::X);
        assert_close(&ts(&lens, &ray), &[4.5, 5.5]);
        let entry = lens.intersect(&ray, f32::INFINITY).unwrap();
        // The entry face is the right ball's surface, its normal facing the ray.
        assert!(lens.surface(&ray, &entry).normal.x < -0.99);
        assert!(lens.contains(Vec3A::ZERO) && !lens.contains(Vec3A::new(1.0, 0.0, 0.0)));
    }

    #[test]
    fn a_union_hides_the_inner_surfaces() {
        let pair = Csg::new(CsgOperation::Union, vec![ball(-1.0, 1.5), ball(1.0, 1.5)]).unwrap();
        let ray = Ray::new(Vec3A::new(-5.0, 0.0, 0.0), Vec3A::X);
        assert_close(&ts(&pair, &ray), &[2.5, 7.5]);
    }

    #[test]
    fn a_hollow_tube_turns_the_inner_normals_outward_of_the_material() {
        // A cup: a capped cylinder (r 1, height 2) minus a narrower one from y = 0.2 up past the rim.
        let outer = Primitive::new(
            Shape::Cylinder(Cylinder { radius: 1.0, bottom: 0.0, top: 2.0, capped: true }),
            Transform::IDENTITY,
        );
        let inner = Primitive::new(
            Shape::Cylinder(Cylinder { radius: 0.8, bottom: 0.0, top: 3.0, capped: true }),
            Transform::translation(Vec3A::new(0.0, 0.2, 0.0)),
        );
        let cup = Csg::new(CsgOperation::Difference, vec![outer, inner]).unwrap();
        let ray = Ray::new(Vec3A::new(-5.0, 1.0, 0.0), Vec3A::X);
        // Wall, cavity, wall: 4 crossings at x = -1, -0.8, 0.8, 1.
        assert_close(&ts(&cup, &ray), &[4.0, 4.2, 5.8, 6.0]);
        // At x = -0.8 the ray leaves the glass: the turned normal points along +x, away
        // from the wall's material, so the hit is a back face, as leaving a medium should be.
        let mut inner_wall = None;
        let _ = cup.for_each_hit(&ray, f32::INFINITY, &mut |c| {
            if (c.t - 4.2).abs() < 1e-5 {
                inner_wall = Some(c);
            }
            ControlFlow::Continue(())
        });
        let normal = cup.surface(&ray, &inner_wall.unwrap()).normal;
        assert!(normal.x > 0.99, "{normal:?}");
        assert!(cup.contains(Vec3A::new(0.9, 1.0, 0.0)) && !cup.contains(Vec3A::new(0.0, 1.0, 0.0)));
        // Down through the cavity: the bottom's top face at y = 0.2, then the bottom at y = 0.
        let down = Ray::new(Vec3A::new(0.0, 5.0, 0.0), -Vec3A::Y);
        assert_close(&ts(&cup, &down), &[4.8, 5.0]);
    }

    #[test]
    fn the_nearest_and_any_hit_agree_with_the_list_of_kept_hits() {
        // A box minus a ball, so that many rays meet hits that are not kept.
        let carved = carved_cube(0.3, 0.9);
        let mut hit = 0;
        for step in 0..500 {
            let ray = fan_ray(step);
            for t_max in [f32::INFINITY, 3.0] {
                let all: Vec<f32> = ts(&carved, &ray).into_iter().filter(|t| *t < t_max).collect();
                let nearest = carved.intersect(&ray, t_max).map(|c| c.t);
                assert_eq!(nearest, all.first().copied(), "ray {step}, t_max {t_max}");
                assert_eq!(carved.occluded(&ray, t_max), !all.is_empty(), "ray {step}, t_max {t_max}");
                hit += usize::from(nearest.is_some());
            }
        }
        assert!(hit > 400, "{hit} of 1000 found a kept hit");
    }

    /// Every kept hit, the nearest and the any-hit answer of `csg` for the rays of a fan
    /// from inside and outside, found by spans and by the general containment search.
    fn assert_spans_agree_with_containment(csg: Csg) -> usize {
        assert!(csg.by_spans);
        let by_containment = Csg { by_spans: false, ..csg.clone() };
        let mut hit = 0;
        for step in 0..600 {
            let outside = fan_ray(step);
            // Every third ray starts inside the shape, near its middle.
            let ray = if step % 3 == 0 { Ray::new(Vec3A::new(0.05, 0.1, 0.02), outside.direction) } else { outside };
            for t_max in [f32::INFINITY, 3.2] {
                let surfaces = |csg: &Csg| {
                    let mut found = Vec::new();
                    let _ = csg.for_each_hit(&ray, t_max, &mut |c| {
                        found.push((c.t, csg.surface(&ray, &c).normal));
                        ControlFlow::Continue(())
                    });
                    found.sort_by(|a, b| a.0.total_cmp(&b.0));
                    found
                };
                assert_eq!(surfaces(&csg), surfaces(&by_containment), "ray {step}, t_max {t_max}");
                let nearest = csg.intersect(&ray, t_max);
                assert_eq!(nearest, by_containment.intersect(&ray, t_max), "ray {step}, t_max {t_max}");
                assert_eq!(csg.occluded(&ray, t_max), by_containment.occluded(&ray, t_max));
                hit += usize::from(nearest.is_some());
            }
        }
        hit
    }

    #[test]
    fn an_intersection_of_boxes_balls_and_half_spaces_is_found_by_spans_as_by_containment() {
        // The optics pair's prism: a box cut by two tilted half-spaces, turned and moved.
        let tilted = |angle: f32, z: f32| {
            Primitive::new(
                Shape::Plane(crate::geometry::Plane),
                Transform::rotation_x(angle.to_radians()).then(&Transform::translation(Vec3A::new(0.0, 0.0, z))),
            )
        };
        let bar = Primitive::new(
            Shape::Box(AxisBox::new(Vec3A::new(-1.0, -0.5, -0.6), Vec3A::new(1.0, 0.54, 0.6))),
            Transform::rotation_y(0.3),
        );
        let prism = Csg::new(CsgOperation::Intersection, vec![bar, tilted(-60.0, -0.6), tilted(60.0, 0.6)]).unwrap();
        let hit = assert_spans_agree_with_containment(prism);
        assert!(hit > 300, "{hit} of 1200 met the prism");
        // A lens of two balls, cut flat by a half-space.
        let lens = Csg::new(
            CsgOperation::Intersection,
            vec![
                ball(-1.5, 2.0),
                ball(1.5, 2.0),
                Primitive::new(Shape::Plane(crate::geometry::Plane), Transform::translation(Vec3A::new(0.0, 0.8, 0.0))),
            ],
        )
        .unwrap();
        let hit = assert_spans_agree_with_containment(lens);
        assert!(hit > 300, "{hit} of 1200 met the lens");
    }

    #[test]
    fn a_carried_child_candidate_gives_the_surface_that_intersecting_the_child_again_finds() {
        // A box minus a ball (the box's hits have face parts), and that CSG united with a
        // ball: the nested CSG's parts carry flag bits of their own, too many to be carried.
        let carved = carved_cube(0.3, 0.9);
        let nested = with_small_ball(carved.clone());
        let (mut carried, mut found_again) = (0, 0);
        for csg in [&carved, &nested] {
            for step in 0..300 {
                let ray = fan_ray(step);
                let _ = csg.for_each_hit(&ray, f32::INFINITY, &mut |candidate| {
                    let uncarried =
                        Candidate { part: candidate.part & !CARRIED & (TURNED | 1), u: 0.0, v: 0.0, ..candidate };
                    if candidate.part & CARRIED != 0 {
                        carried += 1;
                        assert_eq!(csg.surface(&ray, &candidate), csg.surface(&ray, &uncarried), "ray {step}");
                    } else {
                        found_again += 1;
                        assert_eq!(candidate, uncarried, "ray {step}");
                    }
                    ControlFlow::Continue(())
                });
            }
        }
        assert!(carried > 300 && found_again > 50, "{carried} carried, {found_again} found again");
    }

    #[test]
    fn a_ray_from_inside_the_first_child_finds_the_hole_before_leaving_it() {
        // Inside the cube, 0.3 from the hole's ball; the cube's own exit lies beyond t_max,
        // so the first child meets nothing and the hit comes from the second alone.
        let carved = carved_cube(0.0, 0.5);
        let ray = Ray::new(Vec3A::new(0.8, 0.0, 0.0), -Vec3A::X);
        let nearest =
            |ray: &Ray, t_max: f32| carved.intersect(ray, t_max).map(|hit| hit.t).into_iter().collect::<Vec<_>>();
        assert_close(&nearest(&ray, 0.5), &[0.3]);
        assert!(carved.occluded(&ray, 0.5));
        // From outside, with the cube beyond t_max, nothing is in reach.
        let outside = Ray::new(Vec3A::new(1.5, 0.0, 0.0), -Vec3A::X);
        assert_close(&nearest(&outside, 0.4), &[]);
        assert_close(&nearest(&outside, 1.0), &[0.5]);
    }

    #[test]
    fn csgs_nest() {
        // (a box minus a ball) united with a small ball inside the hole.
        let carved = carved_cube(0.0, 0.9);
        let nested = with_small_ball(carved);
        let ray = Ray::new(Vec3A::new(-5.0, 0.0, 0.0), Vec3A::X);
        assert_close(&ts(&nested, &ray), &[4.0, 4.1, 4.7, 5.3, 5.9, 6.0]);
        assert!(nested.contains(Vec3A::ZERO) && !nested.contains(Vec3A::new(0.5, 0.0, 0.0)));
        assert!(Csg::new(CsgOperation::Union, vec![ball(0.0, 1.0)]).is_err());
    }
}
