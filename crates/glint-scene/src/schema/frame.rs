//! One frame of an animated scene: the camera and the objects' placements at that frame,
//! from the keyframes of `[animation]` (schema/animation.rs), and the checks that need the
//! whole scene: every animated name is an object's, and the camera is valid at every frame.

use crate::diagnostic::Diagnostics;
use crate::schema::camera_of;
use crate::schema::{CameraDto, CameraKey, MotionKey, ObjectTrack, SceneDto};
use crate::suggest;
use glint_core::camera::{CameraMotion, CameraPose};
use glint_core::math::Vec3A;
use glint_core::math::motion::{Lerp, ObjectMotion, Shutter, Track};

/// Reports animated names that are no object's, objects moved by two tracks, and the first
/// frame at which the camera cannot be made.
pub fn check(dto: &SceneDto, diagnostics: &mut Diagnostics) {
    let Some(animation) = &dto.animation else { return };
    let names: Vec<&str> = dto.objects.iter().map(|object| object.name.as_str()).collect();
    let mut moved_by: Vec<Option<&str>> = vec![None; names.len()];
    for track in &animation.objects {
        let mut found = false;
        for (index, name) in names.iter().enumerate() {
            if !moves(&track.name, name) {
                continue;
            }
            found = true;
            if let Some(first) = moved_by[index] {
                diagnostics
                    .error(track.name_span.clone(), format!("`{name}` is animated twice"))
                    .set_label(format!("already moved by the keyframes of `{first}`"));
            } else {
                moved_by[index] = Some(&track.name);
            }
        }
        if !found {
            let mut candidates: Vec<&str> =
                names.iter().map(|name| group_of(name)).chain(names.iter().copied()).collect();
            candidates.dedup();
            let help = suggest::closest(&track.name, candidates.iter().copied()).map_or_else(
                || "name an [[object]] by its `name` (or a group's)".to_string(),
                |best| format!("did you mean `{best}`?"),
            );
            diagnostics.error(track.name_span.clone(), format!("no object is named `{}`", track.name)).set_help(help);
        }
    }
    if let (Some(camera), false) = (&dto.camera, animation.camera.is_empty()) {
        for frame in 1..=animation.frames {
            let at = CameraTracks::new(&animation.camera, frame).at(camera, 0.0);
            if let Err((span, message)) = camera_of(&at) {
                // A lens's focus point is the file's; the rest of the camera is the keyframes'.
                let span = if span == camera.anchor {
                    animation.camera_span.clone().unwrap_or_else(|| camera.anchor.clone())
                } else {
                    span
                };
                let message = match message.strip_prefix("invalid camera: ") {
                    Some(error) => format!("at frame {frame} the camera is invalid: {error}"),
                    None => format!("at frame {frame} {message}"),
                };
                diagnostics.error(span, message);
                break;
            }
        }
    }
}

/// Moves the camera and the animated objects of `dto` to `frame` (from 1). With an open
/// shutter (`[camera] shutter`), an object whose keyframes move it during the exposure
/// keeps its motion, and the scene its camera's poses over the interval, for motion blur.
pub fn apply(dto: &mut SceneDto, frame: u32, diagnostics: &mut Diagnostics) -> FrameMotion {
    let mut motion = FrameMotion::default();
    let Some(animation) = dto.animation.take() else { return motion };
    let shutter = dto.camera.as_ref().and_then(|camera| camera.shutter.as_ref());
    motion.shutter = shutter.and_then(|shutter| Shutter::new(shutter.open, shutter.close));
    let camera_tracks = CameraTracks::new(&animation.camera, frame);
    if let Some(camera) = &mut dto.camera {
        if let Some(shutter) = motion.shutter {
            motion.camera = camera_motion(camera, &camera_tracks, shutter);
        }
        *camera = camera_tracks.at(camera, 0.0);
    }
    for object in &mut dto.objects {
        let Some(track) = animation.objects.iter().find(|track| moves(&track.name, &object.name)) else { continue };
        let Some((_, placement)) = &mut object.geometry else { continue };
        let object_motion = motion_of(track, frame);
        match object_motion.at(0.0) {
            Some(at_frame) => *placement = placement.then(&at_frame),
            // The schema refuses scale factors of 0 and scales that change sign.
            None => {
                diagnostics.error_without_span(format!("at frame {frame} the scale of `{}` is 0", track.name));
            }
        }
        if let Some(shutter) = motion.shutter
            && !object_motion.is_still_over(shutter.open, shutter.close)
        {
            object.motion = Some(object_motion);
        }
    }
    dto.animation = Some(animation);
    motion
}

/// What moves during a frame's exposure, besides the objects (which carry their motion).
#[derive(Clone, Debug, Default)]
pub struct FrameMotion {
    /// `None` without a shutter, or with an empty one (`open == close`): a still.
    pub shutter: Option<Shutter>,
    /// The camera's poses over the shutter interval, where its keyframes move it then.
    pub camera: Option<CameraMotion>,
}

/// The camera's poses at the shutter's ends, at each camera keyframe inside it and at the
/// frame itself if it is inside: between two of them every camera track is linear, so the
/// core's interpolation between poses is the tracks' own value. `None` where the camera does
/// not move over the interval.
fn camera_motion(camera: &CameraDto, tracks: &CameraTracks, shutter: Shutter) -> Option<CameraMotion> {
    let mut times = vec![shutter.open, shutter.close];
    if shutter.open < 0.0 && shutter.close > 0.0 {
        times.push(0.0);
    }
    times.extend(tracks.times().filter(|&time| time > shutter.open && time < shutter.close));
    times.sort_by(f32::total_cmp);
    times.dedup();
    let poses: Vec<CameraPose> = times
        .into_iter()
        .filter_map(|time| {
            let at = tracks.at(camera, time);
            // The checks made sure the camera is valid at every frame; between frames a
            // camera that cannot be made is left out (the core holds the one before).
            let built = camera_of(&at).ok()?;
            Some(CameraPose {
                time,
                position: at.position,
                look_at: at.look_at,
                up: at.up,
                vertical_fov_degrees: at.fov,
                camera: built,
            })
        })
        .collect();
    let moves = poses.windows(2).any(|pair| pair[0].camera != pair[1].camera);
    if moves { CameraMotion::new(poses) } else { None }
}

/// The camera's keyframes as tracks, in frames from the frame rendered.
struct CameraTracks {
    position: Track<Vec3A>,
    look_at: Track<Vec3A>,
    up: Track<Vec3A>,
    fov: Track<f32>,
}

impl CameraTracks {
    fn new(keys: &[CameraKey], frame: u32) -> Self {
        Self {
            position: track(keys, |key| key.frame, |key| key.position, frame),
            look_at: track(keys, |key| key.frame, |key| key.look_at, frame),
            up: track(keys, |key| key.frame, |key| key.up, frame),
            fov: track(keys, |key| key.frame, |key| key.fov, frame),
        }
    }

    /// `camera` moved to `time`.
    fn at(&self, camera: &CameraDto, time: f32) -> CameraDto {
        CameraDto {
            position: self.position.at(time).unwrap_or(camera.position),
            look_at: self.look_at.at(time).unwrap_or(camera.look_at),
            up: self.up.at(time).unwrap_or(camera.up),
            fov: self.fov.at(time).unwrap_or(camera.fov),
            ..camera.clone()
        }
    }

    /// Every keyframe's time.
    fn times(&self) -> impl Iterator<Item = f32> + '_ {
        let times = |keys: &[(f32, Vec3A)]| keys.iter().map(|key| key.0).collect::<Vec<_>>();
        let mut all = times(self.position.keys());
        all.extend(times(self.look_at.keys()));
        all.extend(times(self.up.keys()));
        all.extend(self.fov.keys().iter().map(|key| key.0));
        all.into_iter()
    }
}

/// Whether the keyframes of `track_name` move the object `object_name`: its own, or its
/// group's (members are named `group/member`).
fn moves(track_name: &str, object_name: &str) -> bool {
    object_name.strip_prefix(track_name).is_some_and(|rest| rest.is_empty() || rest.starts_with('/'))
}

/// `group` of `group/member`.
fn group_of(name: &str) -> &str {
    name.split('/').next().unwrap_or(name)
}

/// The motion of the objects `track` moves, in frames from `frame`: scale, rotations about
/// x, y, z, translation, each linear between the keyframes that set it.
fn motion_of(object: &ObjectTrack, frame: u32) -> ObjectMotion {
    let keys = &object.keys;
    let frame_of = |key: &MotionKey| key.frame;
    ObjectMotion {
        scale: track(keys, frame_of, |key| key.scale, frame),
        rotate_x: track(keys, frame_of, |key| key.rotate_x, frame),
        rotate_y: track(keys, frame_of, |key| key.rotate_y, frame),
        rotate_z: track(keys, frame_of, |key| key.rotate_z, frame),
        translate: track(keys, frame_of, |key| key.translate, frame),
    }
}

/// The keyframes of `keys` that set `value`, as a track in frames from `frame` (exact:
/// frames are integers below 2^24). At the frame itself (time 0) the core's track is the
/// value linear between the two keyframes around it, `(frame - from) / (to - from)` of the
/// way, as the frame's scene has always been made.
fn track<K, T: Lerp>(
    keys: &[K],
    frame_of: impl Fn(&K) -> u32,
    value: impl Fn(&K) -> Option<T>,
    frame: u32,
) -> Track<T> {
    let relative = |key_frame: u32| (i64::from(key_frame) - i64::from(frame)) as f32;
    Track::new(keys.iter().filter_map(|key| value(key).map(|v| (relative(frame_of(key)), v))).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(frame: u32, value: f32) -> (u32, Option<f32>) {
        (frame, Some(value))
    }

    #[test]
    fn a_track_is_linear_between_keyframes_and_held_outside_them() {
        let keys = [key(10, 1.0), (15, None), key(20, 3.0)];
        let at = |frame| track(&keys, |k| k.0, |k| k.1, frame).at(0.0);
        assert_eq!(at(1), Some(1.0));
        assert_eq!(at(10), Some(1.0));
        assert_eq!(at(15), Some(2.0));
        assert_eq!(at(20), Some(3.0));
        assert_eq!(at(99), Some(3.0));
        // Half a frame after frame 12: 2.5 of the 10 frames from 10 to 20.
        assert_eq!(track(&keys, |k| k.0, |k| k.1, 12).at(0.5), Some(1.5));
        let unset = [(1, None::<f32>)];
        assert_eq!(track(&unset, |k| k.0, |k| k.1, 1).at(0.0), None);
    }

    #[test]
    fn a_group_name_moves_its_members_and_no_one_else() {
        assert!(moves("ball", "ball"));
        assert!(moves("table", "table/leg"));
        assert!(!moves("table", "tablecloth"));
        assert!(!moves("table/leg", "table"));
    }
}
