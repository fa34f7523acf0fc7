//! The intersection of convex children by their spans along the ray: a CSG intersection of
//! boxes, balls and half-spaces (a prism, a cut gem, a lens) is itself convex, so a line is
//! inside it over one span, from the latest entry into any child to the earliest exit from
//! any (Roth 1982, section 4: a solid's "ray classification" as intervals, combined by the
//! set operation; for an intersection of convex solids each interval list is one interval).
//!
//! That finds the same two candidates the general search of [`super::Csg`] keeps, without
//! testing each child's hits for containment in all the others: a ray costs one span per
//! child, and no point is taken into any child's space. Each bound keeps its child's own
//! candidate and the child's parameter shift, so the `t` it reports and the tests of
//! `0 < t < t_max` on it are the child's own, bit for bit.

use super::{Candidate, Primitive, Shape};
use crate::math::Ray;

/// Where a line is inside a convex child, in the child's shape space: `None` for an end
/// that is infinitely far (a half-space's open side).
struct ShapeSpan {
    enter: Option<Candidate>,
    exit: Option<Candidate>,
}

/// One end of the span, on child `index`: its candidate in the child's space, and the shift
/// that takes its `t` to the CSG's ray.
#[derive(Clone, Copy)]
pub(super) struct SpanEnd {
    pub index: usize,
    pub candidate: Candidate,
    shift: f32,
    /// `candidate.t + shift`: where the end lies along the CSG's ray.
    t: f32,
}

impl SpanEnd {
    /// The candidate with its `t` on the CSG's ray, as the child's own hit search gives it.
    pub fn on_csg_ray(&self) -> Candidate {
        Candidate { t: self.t, ..self.candidate }
    }

    /// Whether the child's own hit search would visit it within `t_max`: `0 < t < t_max` in
    /// the child's space.
    pub fn is_within(&self, t_max: f32) -> bool {
        self.candidate.t > 0.0 && self.candidate.t < t_max - self.shift
    }
}

/// Whether a CSG intersection of `children` can be found by spans: every child a box, a
/// ball or a half-space (the convex closed shapes whose span is closed-form).
pub(super) fn spans_apply(children: &[Primitive]) -> bool {
    children.iter().all(|child| matches!(child.shape, Shape::Box(_) | Shape::Sphere(_) | Shape::Plane(_)))
}

/// The span of `shape` along `ray` (in its space), or `None` where the line misses it.
#[inline]
fn shape_span(shape: &Shape, ray: &Ray) -> Option<ShapeSpan> {
    match shape {
        Shape::Box(cuboid) => {
            let (near, far) = cuboid.slabs(ray)?;
            Some(ShapeSpan { enter: Some(near), exit: Some(far) })
        }
        Shape::Sphere(ball) => {
            let (near, far) = ball.roots(ray)?;
            Some(ShapeSpan { enter: Some(Candidate::at(near)), exit: Some(Candidate::at(far)) })
        }
        // The half-space y < 0 (plane.rs): entered going down, left going up; a line
        // parallel to it is inside throughout or never.
        Shape::Plane(_) => {
            if ray.direction.y == 0.0 {
                return (ray.origin.y < 0.0).then_some(ShapeSpan { enter: None, exit: None });
            }
            let crossing = Some(Candidate::at(-ray.origin.y / ray.direction.y));
            Some(if ray.direction.y < 0.0 {
                ShapeSpan { enter: crossing, exit: None }
            } else {
                ShapeSpan { enter: None, exit: crossing }
            })
        }
        _ => unreachable!("spans_apply admits boxes, balls and half-spaces only"),
    }
}

/// The span of the intersection of `children` along `ray`: its entry (the latest child
/// entry) and exit (the earliest child exit), `None` for an infinitely far end; or `None`
/// where the line is inside no point of all of them. Of equal entries (or exits) the
/// lowest child's is kept.
#[inline]
pub(super) fn intersection_span(children: &[Primitive], ray: &Ray) -> Option<(Option<SpanEnd>, Option<SpanEnd>)> {
    let mut enter: Option<SpanEnd> = None;
    let mut exit: Option<SpanEnd> = None;
    for (index, child) in children.iter().enumerate() {
        let (shape_ray, shift) = child.shape_ray(ray);
        let span = shape_span(&child.shape, &shape_ray)?;
        let end = |candidate: Candidate| SpanEnd { index, candidate, shift, t: candidate.t + shift };
        if let Some(candidate) = span.enter.map(end)
            && enter.is_none_or(|latest| candidate.t > latest.t)
        {
            enter = Some(candidate);
        }
        if let Some(candidate) = span.exit.map(end)
            && exit.is_none_or(|earliest| candidate.t < earliest.t)
        {
            exit = Some(candidate);
        }
        if let (Some(latest), Some(earliest)) = (enter, exit)
            && latest.t >= earliest.t
        {
            return None;
        }
    }
    Some((enter, exit))
}
