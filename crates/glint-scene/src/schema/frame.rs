//! One frame of an animated scene: the camera and the objects' placements at that frame,
//! from the keyframes of `[animation]` (schema/animation.rs), and the checks that need the
//! whole scene: every animated name is an object's, and the camera is valid at every frame.

use crate::diagnostic::Diagnostics;
use crate::schema::camera_of;
use crate::schema::{CameraDto, CameraKey, MotionKey, ObjectTrack, SceneDto};
use crate::suggest;
use glint_core::math::{Transform, Vec3A};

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
            let at = camera_at(camera, &animation.camera, frame);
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

/// Moves the camera and the animated objects of `dto` to `frame` (from 1).
pub fn apply(dto: &mut SceneDto, frame: u32, diagnostics: &mut Diagnostics) {
    let Some(animation) = dto.animation.take() else { return };
    if let Some(camera) = &mut dto.camera {
        *camera = camera_at(camera, &animation.camera, frame);
    }
    for object in &mut dto.objects {
        let Some(track) = animation.objects.iter().find(|track| moves(&track.name, &object.name)) else { continue };
        let Some((_, placement)) = &mut object.geometry else { continue };
        match motion_at(track, frame) {
            Some(motion) => *placement = placement.then(&motion),
            // The schema refuses scale factors of 0 and scales that change sign.
            None => {
                diagnostics.error_without_span(format!("at frame {frame} the scale of `{}` is 0", track.name));
            }
        }
    }
    dto.animation = Some(animation);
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

fn camera_at(camera: &CameraDto, keys: &[CameraKey], frame: u32) -> CameraDto {
    let frame_of = |key: &CameraKey| key.frame;
    CameraDto {
        position: track(keys, frame_of, |key| key.position, frame).unwrap_or(camera.position),
        look_at: track(keys, frame_of, |key| key.look_at, frame).unwrap_or(camera.look_at),
        up: track(keys, frame_of, |key| key.up, frame).unwrap_or(camera.up),
        fov: track(keys, frame_of, |key| key.fov, frame).unwrap_or(camera.fov),
        ..camera.clone()
    }
}

/// The motion of an object at `frame`: scale, rotations about x, y, z, translation.
fn motion_at(object: &ObjectTrack, frame: u32) -> Option<Transform> {
    let keys = &object.keys;
    let frame_of = |key: &MotionKey| key.frame;
    let scale = track(keys, frame_of, |key| key.scale, frame).unwrap_or(Vec3A::ONE);
    let degrees = |value: fn(&MotionKey) -> Option<f32>| track(keys, frame_of, value, frame).unwrap_or(0.0);
    let translate = track(keys, frame_of, |key| key.translate, frame).unwrap_or(Vec3A::ZERO);
    let motion = Transform::scale(scale)
        .ok()?
        .then(&Transform::rotation_x(degrees(|key| key.rotate_x).to_radians()))
        .then(&Transform::rotation_y(degrees(|key| key.rotate_y).to_radians()))
        .then(&Transform::rotation_z(degrees(|key| key.rotate_z).to_radians()))
        .then(&Transform::translation(translate));
    Some(motion)
}

/// A value linear in the frame between the two keyframes around it that set it, held
/// before the first and after the last; `None` where no keyframe sets it. `keys` are in
/// frame order.
fn track<K, T: Lerp>(
    keys: &[K],
    frame_of: impl Fn(&K) -> u32,
    value: impl Fn(&K) -> Option<T>,
    frame: u32,
) -> Option<T> {
    let set: Vec<(u32, T)> = keys.iter().filter_map(|key| value(key).map(|v| (frame_of(key), v))).collect();
    let first = set.first()?;
    if frame <= first.0 {
        return Some(first.1);
    }
    for pair in set.windows(2) {
        let ((from, a), (to, b)) = (pair[0], pair[1]);
        if frame < to {
            // (1 - t) a + t b is a at t = 0 and b at t = 1 exactly, unlike a + t (b - a).
            let t = (frame - from) as f32 / (to - from) as f32;
            return Some(T::lerp(a, b, t));
        }
    }
    set.last().map(|last| last.1)
}

/// Values a keyframe track interpolates.
trait Lerp: Copy {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn key(frame: u32, value: f32) -> (u32, Option<f32>) {
        (frame, Some(value))
    }

    #[test]
    fn a_track_is_linear_between_keyframes_and_held_outside_them() {
        let keys = [key(10, 1.0), (15, None), key(20, 3.0)];
        let at = |frame| track(&keys, |k| k.0, |k| k.1, frame);
        assert_eq!(at(1), Some(1.0));
        assert_eq!(at(10), Some(1.0));
        assert_eq!(at(15), Some(2.0));
        assert_eq!(at(20), Some(3.0));
        assert_eq!(at(99), Some(3.0));
        let unset = [(1, None::<f32>)];
        assert_eq!(track(&unset, |k| k.0, |k| k.1, 1), None);
    }

    #[test]
    fn a_group_name_moves_its_members_and_no_one_else() {
        assert!(moves("ball", "ball"));
        assert!(moves("table", "table/leg"));
        assert!(!moves("table", "tablecloth"));
        assert!(!moves("table/leg", "table"));
    }
}
