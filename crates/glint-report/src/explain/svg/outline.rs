//! Objects' outlines in a view: spheres (ellipsoids, once transformed) exactly as ellipses,
//! boxes as the convex hull of their corners, planes as the line where they cross the drawn
//! slice, everything else as the hull of its bounding box.

use super::view::View;
use glint_core::geometry::{Primitive, Shape};
use glint_core::math::{Vec2, Vec3A};

/// An object's shape in the view plane.
#[derive(Clone, Debug, PartialEq)]
pub enum Outline {
    /// `center` with semi-axes `radii`; the first axis is turned `angle` radians
    /// counter-clockwise from the view's right-hand axis.
    Ellipse { center: Vec2, radii: Vec2, angle: f32 },
    /// A convex polygon, counter-clockwise. `exact` is false when it is only the bounding
    /// box of a shape that is not drawn exactly.
    Polygon { points: Vec<Vec2>, exact: bool },
    /// A plane seen edge-on or obliquely: the line `point + s * along` where it crosses the
    /// slice of the view at the tree's depth, with the plane's normal in the view.
    Line { point: Vec2, along: Vec2, normal: Vec2 },
    /// A plane parallel to the view: it covers everything.
    FaceOn,
}

impl Outline {
    /// The outline of `primitive` seen in `view`, cut at `slice_depth` along the view axis
    /// where the shape is unbounded. `None` for a shape with no finite extent in the view.
    pub fn of(primitive: &Primitive, view: View, slice_depth: f32) -> Option<Outline> {
        let world_from_object = primitive.world_from_object();
        match &primitive.shape {
            Shape::Sphere(sphere) => {
                let center = view.project(world_from_object.point(sphere.center));
                // The columns of the linear part, times the radius, projected: the sphere is
                // `center + B x` for |x| <= 1, so its shadow is the ellipse of B B^T.
                let columns = [Vec3A::X, Vec3A::Y, Vec3A::Z]
                    .map(|axis| view.project(world_from_object.vector(axis * sphere.radius)));
                Some(ellipse_of(center, columns))
            }
            Shape::Box(axis_box) => {
                let corners = glint_core::math::Bounds3::new(axis_box.min, axis_box.max).corners();
                let points = corners.map(|corner| view.project(world_from_object.point(corner)));
                Some(Outline::Polygon { points: convex_hull(&points), exact: true })
            }
            Shape::Plane(_) => {
                let normal = world_from_object.normal(Vec3A::Y).normalize_or_zero();
                let point = world_from_object.point(Vec3A::ZERO);
                plane_line(view, normal, point, slice_depth)
            }
            _ => {
                let bounds = primitive.world_bounds();
                bounds.is_finite().then(|| {
                    let points = bounds.corners().map(|corner| view.project(corner));
                    Outline::Polygon { points: convex_hull(&points), exact: false }
                })
            }
        }
    }

    /// The outline's extent in the view plane; `None` for one without bounds.
    pub fn bounds(&self) -> Option<(Vec2, Vec2)> {
        match self {
            Outline::Ellipse { center, radii, angle } => {
                // The extent of a turned ellipse: half-widths sqrt((a cos)^2 + (b sin)^2) and
                // sqrt((a sin)^2 + (b cos)^2).
                let (sin, cos) = angle.sin_cos();
                let half = Vec2::new((radii.x * cos).hypot(radii.y * sin), (radii.x * sin).hypot(radii.y * cos));
                Some((*center - half, *center + half))
            }
            Outline::Polygon { points, .. } => {
                let min = points.iter().fold(Vec2::INFINITY, |low, point| low.min(*point));
                let max = points.iter().fold(Vec2::NEG_INFINITY, |high, point| high.max(*point));
                (!points.is_empty()).then_some((min, max))
            }
            Outline::Line { .. } | Outline::FaceOn => None,
        }
    }
}

/// The ellipse `{center + sum_i c_i x_i : |x| <= 1}` of three projected columns: its shape
/// matrix is `A = sum_i c_i c_i^T`, its semi-axes the square roots of A's eigenvalues and
/// its major axis A's first eigenvector (closed form for a symmetric 2 x 2 matrix).
fn ellipse_of(center: Vec2, columns: [Vec2; 3]) -> Outline {
    let (a, b, d) = columns.iter().fold((0.0, 0.0, 0.0), |(a, b, d), column| {
        (a + column.x * column.x, b + column.x * column.y, d + column.y * column.y)
    });
    let mean = (a + d) * 0.5;
    let spread = ((a - d) * 0.5).hypot(b);
    let radii = Vec2::new((mean + spread).max(0.0).sqrt(), (mean - spread).max(0.0).sqrt());
    let angle = 0.5 * (2.0 * b).atan2(a - d);
    Outline::Ellipse { center, radii, angle }
}

/// The trace of the plane `normal . (p - point) = 0` in the view's slice at `slice_depth`.
fn plane_line(view: View, normal: Vec3A, point: Vec3A, slice_depth: f32) -> Option<Outline> {
    let in_view = view.project(normal);
    if in_view.length() < 1.0e-4 {
        return (normal.length() > 0.0).then_some(Outline::FaceOn);
    }
    // Points q of the slice with normal . q = normal . point, with q's dropped coordinate
    // at the slice: in the plane, in_view . u = normal . point - n_depth * slice_depth.
    let offset = normal.dot(point) - view.depth(normal) * slice_depth;
    let unit = in_view.normalize();
    let on_line = unit * (offset / in_view.length());
    Some(Outline::Line { point: on_line, along: unit.perp(), normal: unit })
}

/// Andrew's monotone chain: the convex hull of `points`, counter-clockwise, without
/// repeated or collinear points.
fn convex_hull(points: &[Vec2]) -> Vec<Vec2> {
    let mut sorted = points.to_vec();
    sorted.sort_by(|p, q| p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y)));
    sorted.dedup();
    if sorted.len() < 3 {
        return sorted;
    }
    let turn = |o: Vec2, a: Vec2, b: Vec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<Vec2> = Vec::with_capacity(sorted.len() * 2);
    for pass in [sorted.clone(), sorted.into_iter().rev().collect()] {
        let start = hull.len();
        for point in pass {
            while hull.len() >= start + 2 && turn(hull[hull.len() - 2], hull[hull.len() - 1], point) <= 0.0 {
                hull.pop();
            }
            hull.push(point);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use super::*;
    use glint_core::geometry::{AxisBox, Plane, Sphere};
    use glint_core::math::Transform;

    #[test]
    fn a_sphere_is_a_circle_and_a_stretched_one_an_ellipse() {
        let sphere = Primitive::new(Shape::Sphere(Sphere::new(Vec3A::new(1.0, 2.0, 3.0), 0.5)), Transform::default());
        let Some(Outline::Ellipse { center, radii, .. }) = Outline::of(&sphere, View::Top, 0.0) else { panic!() };
        assert_eq!(center, Vec2::new(1.0, 3.0));
        assert!(radii.abs_diff_eq(Vec2::splat(0.5), 1e-6));

        // Scaled 3 along x then turned 90 degrees about y: seen from the top, the long axis
        // (3 * 0.5) lies along z, which is up the page.
        let stretch = Transform::scale(Vec3A::new(3.0, 1.0, 1.0))
            .unwrap()
            .then(&Transform::rotation_y(std::f32::consts::FRAC_PI_2));
        let stretched = Primitive::new(Shape::Sphere(Sphere::new(Vec3A::ZERO, 0.5)), stretch);
        let Some(Outline::Ellipse { radii, angle, .. }) = Outline::of(&stretched, View::Top, 0.0) else { panic!() };
        assert!(radii.abs_diff_eq(Vec2::new(1.5, 0.5), 1e-5), "{radii}");
        assert!((angle.abs() - std::f32::consts::FRAC_PI_2).abs() < 1e-4, "{angle}");
        let (min, max) = Outline::of(&stretched, View::Top, 0.0).unwrap().bounds().unwrap();
        assert!(min.abs_diff_eq(Vec2::new(-0.5, -1.5), 1e-5) && max.abs_diff_eq(Vec2::new(0.5, 1.5), 1e-5));
    }

    #[test]
    fn a_turned_cube_from_above_is_a_diamond() {
        let cube = Primitive::new(
            Shape::Box(AxisBox { min: Vec3A::splat(-1.0), max: Vec3A::splat(1.0) }),
            Transform::rotation_y(std::f32::consts::FRAC_PI_4),
        );
        let Some(Outline::Polygon { points, exact: true }) = Outline::of(&cube, View::Top, 0.0) else { panic!() };
        assert_eq!(points.len(), 4, "{points:?}");
        let reach = std::f32::consts::SQRT_2;
        for point in points {
            assert!((point.x.abs() + point.y.abs() - reach).abs() < 1e-5, "{point}");
        }
    }

    #[test]
    fn a_floor_is_face_on_from_above_and_a_line_from_the_side() {
        let floor = Primitive::new(Shape::Plane(Plane), Transform::translation(Vec3A::new(0.0, -1.0, 0.0)));
        assert_eq!(Outline::of(&floor, View::Top, 5.0), Some(Outline::FaceOn));
        let Some(Outline::Line { point, along, normal }) = Outline::of(&floor, View::Side, 5.0) else { panic!() };
        assert!(point.abs_diff_eq(Vec2::new(0.0, -1.0), 1e-6), "{point}");
        assert!(along.x.abs() > 0.999 && normal.abs_diff_eq(Vec2::Y, 1e-6));
    }

    #[test]
    fn a_tilted_plane_crosses_the_slice_where_its_equation_says() {
        // The plane x + y = 2 (normal (1, 1, 0) / sqrt 2) seen from the top at the slice
        // y = 1: the line x = 1.
        let tilt = Transform::rotation_z(-std::f32::consts::FRAC_PI_4)
            .then(&Transform::translation(Vec3A::new(1.0, 1.0, 0.0)));
        let plane = Primitive::new(Shape::Plane(Plane), tilt);
        let Some(Outline::Line { point, along, .. }) = Outline::of(&plane, View::Top, 1.0) else { panic!() };
        assert!((point.x - 1.0).abs() < 1e-5 && along.x.abs() < 1e-5, "{point} {along}");
    }

    #[test]
    fn the_hull_drops_inner_and_collinear_points() {
        let points =
            [Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(2.0, 2.0), Vec2::new(0.0, 2.0), Vec2::ONE];
        assert_eq!(
            convex_hull(&points),
            vec![Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(2.0, 2.0), Vec2::new(0.0, 2.0)]
        );
    }
}
