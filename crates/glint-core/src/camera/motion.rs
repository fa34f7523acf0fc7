//! A camera that moves during the exposure: its pose (position, target, up, field of view,
//! focus distance) at the ends of the shutter interval and at every camera keyframe inside
//! it, and between two of them the pose interpolated linearly and the camera built from it.
//! The scene format's camera tracks are linear between keyframes, so this is their exact
//! value (up to rounding) at any time; at one of the times given the camera given is used
//! as it is, so the frame's own camera is its still's bit for bit.

use super::{Camera, ThinLens};
use crate::math::Vec3A;
use crate::math::motion::Lerp;

/// Where a camera is at one time, and the camera built from it there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraPose {
    pub time: f32,
    pub position: Vec3A,
    pub look_at: Vec3A,
    pub up: Vec3A,
    pub vertical_fov_degrees: f32,
    /// The camera as the scene built it from this pose (its lens included).
    pub camera: Camera,
}

/// The camera's poses over the shutter interval, in time order.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraMotion {
    poses: Vec<CameraPose>,
}

impl CameraMotion {
    /// The motion through `poses`, in increasing time order; `None` for no poses.
    pub fn new(poses: Vec<CameraPose>) -> Option<Self> {
        debug_assert!(poses.windows(2).all(|pair| pair[0].time < pair[1].time));
        (!poses.is_empty()).then_some(Self { poses })
    }

    pub fn poses(&self) -> &[CameraPose] {
        &self.poses
    }

    /// The camera at `time`: a pose's own camera at its time (and held outside the
    /// poses), else the camera of the pose interpolated between the two around `time`.
    /// A camera that cannot be built there (it would look at its own position) is the
    /// earlier pose's.
    pub fn at(&self, time: f32) -> Camera {
        let first = &self.poses[0];
        if time <= first.time {
            return first.camera;
        }
        for pair in self.poses.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            if time == b.time {
                return b.camera;
            }
            if time < b.time {
                return between(a, b, (time - a.time) / (b.time - a.time)).unwrap_or(a.camera);
            }
        }
        self.poses[self.poses.len() - 1].camera
    }
}

fn between(a: &CameraPose, b: &CameraPose, t: f32) -> Option<Camera> {
    let camera = Camera::look_at(
        Vec3A::lerp(a.position, b.position, t),
        Vec3A::lerp(a.look_at, b.look_at, t),
        Vec3A::lerp(a.up, b.up, t),
        f32::lerp(a.vertical_fov_degrees, b.vertical_fov_degrees, t),
    )
    .ok()?;
    match (a.camera.lens(), b.camera.lens()) {
        (Some(lens), Some(other)) => {
            let focus_distance = f32::lerp(lens.focus_distance, other.focus_distance, t);
            camera.with_thin_lens(ThinLens { focus_distance, ..lens }).ok()
        }
        (Some(lens), None) | (None, Some(lens)) => camera.with_thin_lens(lens).ok(),
        (None, None) => Some(camera),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(time: f32, x: f32) -> CameraPose {
        let position = Vec3A::new(x, 0.0, -5.0);
        let camera = Camera::look_at(position, Vec3A::new(x, 0.0, 0.0), Vec3A::Y, 40.0).unwrap();
        CameraPose {
            time,
            position,
            look_at: Vec3A::new(x, 0.0, 0.0),
            up: Vec3A::Y,
            vertical_fov_degrees: 40.0,
            camera,
        }
    }

    #[test]
    fn the_camera_is_a_pose_s_own_at_its_time_and_interpolated_between() {
        let motion = CameraMotion::new(vec![pose(0.0, 0.0), pose(0.5, 1.0), pose(1.0, 3.0)]).unwrap();
        assert_eq!(motion.at(0.0), pose(0.0, 0.0).camera);
        assert_eq!(motion.at(-1.0), pose(0.0, 0.0).camera);
        assert_eq!(motion.at(0.5), pose(0.5, 1.0).camera);
        assert_eq!(motion.at(2.0), pose(1.0, 3.0).camera);
        assert_eq!(motion.at(0.25).position(), Vec3A::new(0.5, 0.0, -5.0));
        assert_eq!(motion.at(0.75).position(), Vec3A::new(2.0, 0.0, -5.0));
    }
}
