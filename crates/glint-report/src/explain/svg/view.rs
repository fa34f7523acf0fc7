//! The plane the rays are drawn on, and the map from world coordinates to SVG pixels.

use glint_core::math::{Vec2, Vec3A};

/// Which orthographic view of the scene the rays are drawn in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// From above: x to the right, z up the page (away from a camera that looks along +z).
    Top,
    /// From the side: z to the right, y up.
    Side,
    /// From the front, as a camera looking along +z sees it: x to the right, y up.
    Front,
}

impl View {
    /// Every view, in the order the command lists them.
    pub const ALL: [View; 3] = [View::Top, View::Side, View::Front];

    /// The view called `name` (`top`, `side` or `front`, as [`View::name`] gives them).
    pub fn from_name(name: &str) -> Option<View> {
        View::ALL.into_iter().find(|view| view.name() == name)
    }

    /// The world axes drawn to the right and up the page, then the one looked along.
    fn axes(self) -> [usize; 3] {
        match self {
            View::Top => [0, 2, 1],
            View::Side => [2, 1, 0],
            View::Front => [0, 1, 2],
        }
    }

    /// Orthographic projection onto the view's plane.
    pub fn project(self, point: Vec3A) -> Vec2 {
        let [right, up, _] = self.axes();
        Vec2::new(point[right], point[up])
    }

    /// The coordinate the projection drops.
    pub fn depth(self, point: Vec3A) -> f32 {
        point[self.axes()[2]]
    }

    pub fn name(self) -> &'static str {
        match self {
            View::Top => "top",
            View::Side => "side",
            View::Front => "front",
        }
    }

    /// The names of the world axes drawn to the right, up, and along the view.
    pub fn axis_names(self) -> [&'static str; 3] {
        self.axes().map(|axis| ["x", "y", "z"][axis])
    }
}

/// A rectangle of the view plane mapped onto a rectangle of SVG pixels, keeping the aspect.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub min: Vec2,
    pub max: Vec2,
    /// Pixels per world unit.
    pub scale: f32,
    /// The SVG position of `(min.x, max.y)`, the frame's top-left corner.
    pub top_left: Vec2,
}

impl Frame {
    /// The frame around `min..max`, padded by `padding` of its larger span on every side,
    /// scaled to fit `fit` pixels at `top_left`. A span of zero (every point on one line)
    /// is widened to the other span, or to one unit.
    pub fn fitting(min: Vec2, max: Vec2, padding: f32, fit: Vec2, top_left: Vec2) -> Frame {
        let span = (max - min).max(Vec2::ZERO);
        let largest = span.max_element().max(1.0e-6);
        let floor = if span.max_element() > 0.0 { largest * 0.25 } else { 1.0 };
        let widened = span.max(Vec2::splat(floor));
        let center = (min + max) * 0.5;
        let half = widened * 0.5 + Vec2::splat(largest.max(floor) * padding);
        let (min, max) = (center - half, center + half);
        let scale = (fit.x / (max.x - min.x)).min(fit.y / (max.y - min.y));
        Frame { min, max, scale, top_left }
    }

    /// The frame's size in pixels.
    pub fn pixel_size(&self) -> Vec2 {
        (self.max - self.min) * self.scale
    }

    /// SVG pixel coordinates of a view-plane point (SVG's y grows down the page).
    pub fn pixel(&self, point: Vec2) -> Vec2 {
        self.top_left + Vec2::new(point.x - self.min.x, self.max.y - point.y) * self.scale
    }

    pub fn contains(&self, point: Vec2) -> bool {
        point.cmpge(self.min).all() && point.cmple(self.max).all()
    }

    /// Whether the box `min..max` overlaps the frame.
    pub fn overlaps(&self, min: Vec2, max: Vec2) -> bool {
        min.cmple(self.max).all() && max.cmpge(self.min).all()
    }

    /// The part of the segment `from..to` inside the frame (Liang and Barsky, "A New
    /// Concept and Method for Line Clipping", ACM TOG 3(1), 1984), or `None` if it misses.
    pub fn clip(&self, from: Vec2, to: Vec2) -> Option<(Vec2, Vec2)> {
        let delta = to - from;
        let (mut enter, mut leave) = (0.0_f32, 1.0_f32);
        for axis in 0..2 {
            for (p, q) in [(-delta[axis], from[axis] - self.min[axis]), (delta[axis], self.max[axis] - from[axis])] {
                if p == 0.0 {
                    if q < 0.0 {
                        return None;
                    }
                } else {
                    let t = q / p;
                    if p < 0.0 {
                        enter = enter.max(t);
                    } else {
                        leave = leave.min(t);
                    }
                }
            }
        }
        (enter <= leave).then(|| (from + delta * enter, from + delta * leave))
    }

    /// The frame's corners, counter-clockwise from the bottom left, in the view plane.
    pub fn corners(&self) -> [Vec2; 4] {
        [self.min, Vec2::new(self.max.x, self.min.y), self.max, Vec2::new(self.min.x, self.max.y)]
    }

    /// How long a half-line needs to be to cross the whole frame from inside it.
    pub fn diagonal(&self) -> f32 {
        (self.max - self.min).length()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn each_view_keeps_its_two_axes() {
        let point = Vec3A::new(1.0, 2.0, 3.0);
        assert_eq!(View::Top.project(point), Vec2::new(1.0, 3.0));
        assert_eq!(View::Side.project(point), Vec2::new(3.0, 2.0));
        assert_eq!(View::Front.project(point), Vec2::new(1.0, 2.0));
        assert_eq!([View::Top, View::Side, View::Front].map(|view| view.depth(point)), [2.0, 1.0, 3.0]);
        assert_eq!(View::Top.axis_names(), ["x", "z", "y"]);
    }

    #[test]
    fn each_view_is_found_by_its_name() {
        for view in View::ALL {
            assert_eq!(View::from_name(view.name()), Some(view));
        }
        assert_eq!(View::from_name("Top"), None);
    }

    #[test]
    fn the_frame_keeps_the_aspect_and_flips_y() {
        // A 4 x 2 box padded by 10% of 4 on each side is 4.8 x 2.8; 480 px wide fits first.
        let frame = Frame::fitting(Vec2::new(0.0, 0.0), Vec2::new(4.0, 2.0), 0.1, Vec2::new(480.0, 480.0), Vec2::ZERO);
        assert!((frame.scale - 100.0).abs() < 1e-4);
        let top_left = frame.pixel(Vec2::new(-0.4, 2.4));
        assert!(top_left.abs_diff_eq(Vec2::ZERO, 1e-3), "{top_left}");
        let origin = frame.pixel(Vec2::ZERO);
        assert!(origin.abs_diff_eq(Vec2::new(40.0, 240.0), 1e-3), "{origin}");
    }

    #[test]
    fn segments_are_clipped_to_the_frame() {
        let frame = Frame::fitting(Vec2::splat(-1.0), Vec2::splat(1.0), 0.0, Vec2::splat(100.0), Vec2::ZERO);
        assert_eq!(frame.clip(Vec2::ZERO, Vec2::new(4.0, 0.0)), Some((Vec2::ZERO, Vec2::new(1.0, 0.0))));
        assert_eq!(frame.clip(Vec2::new(-3.0, -3.0), Vec2::new(3.0, 3.0)), Some((Vec2::splat(-1.0), Vec2::splat(1.0))));
        assert_eq!(frame.clip(Vec2::new(-3.0, 2.0), Vec2::new(3.0, 2.0)), None);
        // Past the corner: the line x + y = 2.5 misses the square.
        assert_eq!(frame.clip(Vec2::new(2.5, 0.0), Vec2::new(0.0, 2.5)), None);
        let inside = (Vec2::new(0.2, 0.1), Vec2::new(-0.3, 0.4));
        assert_eq!(frame.clip(inside.0, inside.1), Some(inside));
    }

    #[test]
    fn a_single_point_gets_a_unit_frame() {
        let frame = Frame::fitting(Vec2::splat(3.0), Vec2::splat(3.0), 0.0, Vec2::splat(100.0), Vec2::ZERO);
        assert_eq!((frame.min, frame.max), (Vec2::splat(2.5), Vec2::splat(3.5)));
    }
}
