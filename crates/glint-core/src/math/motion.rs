//! Motion over a shutter interval: keyframe tracks, linear between keyframes and held
//! outside them (the scene format's `[animation]`, as a dope sheet has them), an object's
//! motion built from its tracks at any time, and the box it sweeps over an interval.
//!
//! Times are in frames, relative to the frame being rendered: 0 is that frame, 0.5 half a
//! frame later. A motion is evaluated exactly at a ray's time: the tracks' values there,
//! then the matrix, in the order a still frame builds it, so at a keyframe or at the frame
//! itself it is that frame's transform bit for bit.

use super::{Bounds3, Transform, Vec3A};

/// The shutter interval: open at `open` and closed at `close`, in frames from the frame
/// rendered (`[0, 0.5]` opens at the frame, for half a frame), `open < close`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shutter {
    pub open: f32,
    pub close: f32,
}

impl Shutter {
    /// The interval `[open, close]`; `None` where it is empty (`open == close`: a still) or
    /// not a finite interval.
    pub fn new(open: f32, close: f32) -> Option<Self> {
        (open.is_finite() && close.is_finite() && open < close).then_some(Self { open, close })
    }

    /// The time a fraction `u` in `[0, 1)` of the way through the interval.
    #[inline]
    pub fn time_at(&self, u: f32) -> f32 {
        self.open + (self.close - self.open) * u
    }
}

/// Values a track interpolates.
pub trait Lerp: Copy + PartialEq {
    /// `(1 - t) a + t b`: `a` at `t = 0` and `b` at `t = 1` exactly, unlike `a + t (b - a)`.
    fn lerp(a: Self, b: Self, t: f32) -> Self;
}

impl Lerp for f32 {
    fn lerp(a: Self, b: Self, t: f32) -> Self {
        a * (1.0 - t) + b * t
    }
}

impl Lerp for Vec3A {
    fn lerp(a: Self, b: Self, t: f32) -> Self {
        a * (1.0 - t) + b * t
    }
}

/// One value's keyframes, `(time, value)` in time order: linear between two keyframes,
/// held before the first and after the last. Empty: the value is not animated.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Track<T> {
    keys: Vec<(f32, T)>,
}

impl<T: Lerp> Track<T> {
    /// A track of `keys`, in increasing time order (out of order, the value is that of the
    /// first keyframe whose successor lies ahead, as before it).
    pub fn new(keys: Vec<(f32, T)>) -> Self {
        Self { keys }
    }

    pub fn keys(&self) -> &[(f32, T)] {
        &self.keys
    }

    /// The value at `time`; `None` for a track without keyframes.
    pub fn at(&self, time: f32) -> Option<T> {
        let first = self.keys.first()?;
        if time <= first.0 {
            return Some(first.1);
        }
        for pair in self.keys.windows(2) {
            let ((from, a), (to, b)) = (pair[0], pair[1]);
            if time < to {
                return Some(T::lerp(a, b, (time - from) / (to - from)));
            }
        }
        self.keys.last().map(|last| last.1)
    }

    /// Whether the value is the same over `[open, close]`: at both ends and at every
    /// keyframe between, which is everywhere, the track being linear between them.
    pub fn is_still_over(&self, open: f32, close: f32) -> bool {
        let at_open = self.at(open);
        self.breaks_inside(open, close).chain([close]).all(|time| self.at(time) == at_open)
    }

    /// The keyframe times strictly inside `(open, close)`.
    fn breaks_inside(&self, open: f32, close: f32) -> impl Iterator<Item = f32> + '_ {
        self.keys.iter().map(|key| key.0).filter(move |&time| time > open && time < close)
    }
}

/// An object's motion: scale, then the rotations about x, y and z (degrees), then the
/// translation, each a track; applied after the object's own placement. A track without
/// keyframes is the identity's (scale 1, angle 0, no translation).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjectMotion {
    pub scale: Track<Vec3A>,
    pub rotate_x: Track<f32>,
    pub rotate_y: Track<f32>,
    pub rotate_z: Track<f32>,
    pub translate: Track<Vec3A>,
}

/// The most steps a segment's sweep is cut into: a rotation of more than about 50 turns a
/// frame is bounded more loosely (still conservatively).
const MAX_SWEEP_STEPS: usize = 1024;

/// The most rotation, in radians, one step of a sweep covers: the box grows by this times
/// the object's radius about the rotations' centre (about 3 %).
const SWEEP_STEP_RADIANS: f32 = 0.03;

impl ObjectMotion {
    /// The motion's transform at `time`: `scale`, then the rotations about x, y, z, then
    /// `translate`, as a still frame builds it. `None` where the scale is 0, which the
    /// scene format refuses.
    pub fn at(&self, time: f32) -> Option<Transform> {
        let scale = self.scale.at(time).unwrap_or(Vec3A::ONE);
        let degrees = |track: &Track<f32>| track.at(time).unwrap_or(0.0);
        let translate = self.translate.at(time).unwrap_or(Vec3A::ZERO);
        let motion = Transform::scale(scale)
            .ok()?
            .then(&Transform::rotation_x(degrees(&self.rotate_x).to_radians()))
            .then(&Transform::rotation_y(degrees(&self.rotate_y).to_radians()))
            .then(&Transform::rotation_z(degrees(&self.rotate_z).to_radians()))
            .then(&Transform::translation(translate));
        Some(motion)
    }

    /// Whether nothing moves over `[open, close]`.
    pub fn is_still_over(&self, open: f32, close: f32) -> bool {
        self.scale.is_still_over(open, close)
            && self.rotate_x.is_still_over(open, close)
            && self.rotate_y.is_still_over(open, close)
            && self.rotate_z.is_still_over(open, close)
            && self.translate.is_still_over(open, close)
    }

    /// The times at which some track has a keyframe inside `(open, close)`, with `open`
    /// and `close`, in order: between two of them every track is linear.
    pub fn breaks_over(&self, open: f32, close: f32) -> Vec<f32> {
        let mut times = vec![open, close];
        times.extend(self.scale.breaks_inside(open, close));
        times.extend(self.translate.breaks_inside(open, close));
        for track in [&self.rotate_x, &self.rotate_y, &self.rotate_z] {
            times.extend(track.breaks_inside(open, close));
        }
        times.sort_by(f32::total_cmp);
        times.dedup();
        times
    }

    /// A box holding everything `moved` holds, moved by this motion at any time of
    /// `[open, close]`: `moved` is a box in the space the motion moves (the object placed
    /// by its own transform).
    ///
    /// Between two breaks every track is linear. Where no angle changes, a point's position
    /// is linear in the time for a fixed point and linear in the point for a fixed time, so
    /// its extremes over the box and the segment are at corners and ends: the ends' boxes
    /// bound it exactly. Where angles change, the segment is cut into steps of at most
    /// `SWEEP_STEP_RADIANS` of rotation, and over a step from `t0` to `t1` a point `q`
    /// moves from `R0 S0 q + T0` by at most `|(S1 - S0) q| + |dR| |S0 q|` plus the
    /// translation's own sweep, where `|dR| <= |d rx| + |d ry| + |d rz|` (a rotation by
    /// `a` moves a vector of length `l` by `2 l sin(a / 2) <= a l`, and the three add by the
    /// triangle inequality); both norms are largest at a corner, being convex in `q`.
    pub fn swept_bounds(&self, moved: Bounds3, open: f32, close: f32) -> Bounds3 {
        let breaks = self.breaks_over(open, close);
        let corners = moved.corners();
        let mut swept = Bounds3::EMPTY;
        for segment in breaks.windows(2).map(|pair| (pair[0], pair[1])).chain([(open, open)]) {
            let (from, to) = segment;
            let turn = self.turn_between(from, to);
            let steps =
                if turn == 0.0 { 1 } else { ((turn / SWEEP_STEP_RADIANS).ceil() as usize).clamp(1, MAX_SWEEP_STEPS) };
            for step in 0..steps {
                let t0 = from + (to - from) * (step as f32 / steps as f32);
                let t1 = if step + 1 == steps { to } else { from + (to - from) * ((step + 1) as f32 / steps as f32) };
                swept = swept.union(self.step_bounds(&corners, t0, t1));
            }
        }
        pad_for_rounding(swept)
    }

    /// The rotation, in radians, between `from` and `to` (the angles are linear there).
    fn turn_between(&self, from: f32, to: f32) -> f32 {
        [&self.rotate_x, &self.rotate_y, &self.rotate_z]
            .iter()
            .map(|track| (track.at(to).unwrap_or(0.0) - track.at(from).unwrap_or(0.0)).to_radians().abs())
            .sum()
    }

    /// A box holding the corners' hull moved by this motion at any time of `[t0, t1]`,
    /// where every track is linear.
    fn step_bounds(&self, corners: &[Vec3A; 8], t0: f32, t1: f32) -> Bounds3 {
        let (Some(start), Some(end)) = (self.at(t0), self.at(t1)) else { return Bounds3::EMPTY };
        let box_at = |motion: &Transform| {
            corners.iter().fold(Bounds3::EMPTY, |bounds, &corner| bounds.include(motion.point(corner)))
        };
        let (at_start, at_end) = (box_at(&start), box_at(&end));
        let turn = self.turn_between(t0, t1);
        if turn == 0.0 {
            return at_start.union(at_end);
        }
        let scale_of = |time: f32| self.scale.at(time).unwrap_or(Vec3A::ONE);
        let (s0, s1) = (scale_of(t0), scale_of(t1));
        let reach = corners.iter().map(|&q| ((s1 - s0) * q).length() + turn * (s0 * q).length()).fold(0.0, f32::max);
        let translate_of = |time: f32| self.translate.at(time).unwrap_or(Vec3A::ZERO);
        let drift = translate_of(t1) - translate_of(t0);
        let min = at_start.min + drift.min(Vec3A::ZERO) - Vec3A::splat(reach);
        let max = at_start.max + drift.max(Vec3A::ZERO) + Vec3A::splat(reach);
        Bounds3 { min, max }.union(at_end)
    }
}

/// `bounds` grown by a few parts in a million of their size and distance from the origin:
/// more than the rounding of a motion's matrix and of the maps a moving object's test makes.
fn pad_for_rounding(bounds: Bounds3) -> Bounds3 {
    if !bounds.is_finite() {
        return bounds;
    }
    let size = bounds.min.abs().max(bounds.max.abs()).max_element();
    let pad = Vec3A::splat(size * 4e-6 + f32::MIN_POSITIVE);
    Bounds3 { min: bounds.min - pad, max: bounds.max + pad }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_track_is_linear_between_keyframes_and_held_outside_them() {
        let track = Track::new(vec![(-2.0, 1.0), (8.0, 3.0)]);
        assert_eq!(track.at(-5.0), Some(1.0));
        assert_eq!(track.at(-2.0), Some(1.0));
        assert_eq!(track.at(3.0), Some(2.0));
        assert_eq!(track.at(8.0), Some(3.0));
        assert_eq!(track.at(20.0), Some(3.0));
        assert_eq!(Track::<f32>::new(Vec::new()).at(0.0), None);
        assert!(track.is_still_over(-9.0, -2.0) && track.is_still_over(8.0, 9.0));
        assert!(!track.is_still_over(-2.5, -1.5));
    }

    #[test]
    fn a_motion_with_nothing_set_is_the_identity() {
        assert!(ObjectMotion::default().at(0.3).unwrap().is_identity());
        assert!(ObjectMotion::default().is_still_over(0.0, 1.0));
    }

    #[test]
    fn the_breaks_are_the_ends_and_the_keyframes_between() {
        let motion = ObjectMotion {
            translate: Track::new(vec![(0.0, Vec3A::ZERO), (0.5, Vec3A::X), (2.0, Vec3A::Y)]),
            rotate_y: Track::new(vec![(0.25, 0.0), (0.5, 90.0)]),
            ..ObjectMotion::default()
        };
        assert_eq!(motion.breaks_over(0.0, 1.0), vec![0.0, 0.25, 0.5, 1.0]);
    }

    #[test]
    fn the_swept_box_holds_a_tumbling_box_at_every_time() {
        let motion = ObjectMotion {
            scale: Track::new(vec![(0.0, Vec3A::ONE), (1.0, Vec3A::new(1.5, 0.5, 1.0))]),
            rotate_x: Track::new(vec![(0.0, 0.0), (0.5, 200.0)]),
            rotate_y: Track::new(vec![(-1.0, 10.0), (1.0, 400.0)]),
            rotate_z: Track::new(vec![(0.0, 30.0), (1.0, -60.0)]),
            translate: Track::new(vec![(0.0, Vec3A::new(1.0, 2.0, 3.0)), (0.25, Vec3A::new(2.0, 1.0, 3.0))]),
        };
        let moved = Bounds3::new(Vec3A::new(-0.5, -0.7, -0.15), Vec3A::new(1.5, 0.3, 0.35));
        let swept = motion.swept_bounds(moved, -0.2, 1.0);
        // The corners are the box's extreme points, so holding them at every time holds it.
        for step in 0..=20_000 {
            let time = -0.2 + 1.2 * step as f32 / 20_000.0;
            let at = motion.at(time).unwrap();
            for corner in moved.corners() {
                let point = at.point(corner);
                assert!(point.cmpge(swept.min).all() && point.cmple(swept.max).all(), "time {time}: {point:?}");
            }
        }
        // Conservative, not loose: within the bounding sphere's sweep.
        let radius =
            moved.corners().iter().map(|corner| (*corner * Vec3A::new(1.5, 1.0, 1.0)).length()).fold(0.0, f32::max);
        assert!((swept.max - swept.min).max_element() < 2.0 * radius + 1.5);
        // Without rotation the ends' boxes are the sweep, exactly.
        let sliding = ObjectMotion {
            translate: Track::new(vec![(0.0, Vec3A::ZERO), (1.0, Vec3A::X)]),
            ..ObjectMotion::default()
        };
        let slid = sliding.swept_bounds(moved, 0.0, 1.0);
        assert!(
            (slid.min - moved.min).abs().max_element() < 1e-4
                && (slid.max - (moved.max + Vec3A::X)).abs().max_element() < 1e-4
        );
    }
}
