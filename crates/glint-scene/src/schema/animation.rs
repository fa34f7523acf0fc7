//! `[animation]`: a scene as frames 1 to `frames`, the camera and objects moved between
//! keyframes. Each key of a keyframe (`position`, `translate`, `rotate_y`...) is a track of
//! its own, linear between the keyframes that set it and held before the first and after
//! the last, as in a dope sheet.

use crate::decode::Fields;
use crate::decode::values::{Bound, integer_in, number, number_in, string, vec3};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::{Node, Value};
use glint_core::math::Vec3A;

/// The most frames an animation may have: ten hours at 25 frames a second.
pub const MAX_FRAMES: u32 = 900_000;

/// `[animation]`, decoded.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationDto {
    pub frames: u32,
    /// The camera's keyframes, in frame order.
    pub camera: Vec<CameraKey>,
    /// Where the camera keys are, for an error in the camera they make.
    pub camera_span: Option<Span>,
    pub objects: Vec<ObjectTrack>,
}

/// One keyframe of the camera: what it sets at `frame`.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraKey {
    pub frame: u32,
    pub position: Option<Vec3A>,
    pub look_at: Option<Vec3A>,
    pub up: Option<Vec3A>,
    pub fov: Option<f32>,
}

/// `[[animation.object]]`: the keyframes of the objects named `name` (or of a group's
/// members).
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectTrack {
    pub name: String,
    pub name_span: Span,
    /// In frame order.
    pub keys: Vec<MotionKey>,
}

/// One keyframe of an object's motion, applied after its own `transform`: `scale`, then the
/// rotations about x, y and z (degrees), then `translate`.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionKey {
    pub frame: u32,
    pub scale: Option<Vec3A>,
    pub rotate_x: Option<f32>,
    pub rotate_y: Option<f32>,
    pub rotate_z: Option<f32>,
    pub translate: Option<Vec3A>,
}

const CAMERA_KEYS: [&str; 4] = ["position", "look_at", "up", "fov"];
const MOTION_KEYS: [&str; 5] = ["translate", "scale", "rotate_x", "rotate_y", "rotate_z"];

pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> Option<AnimationDto> {
    let mut fields = Fields::of(node, "[animation]", diagnostics)?;
    let frames = fields
        .required("frames", diagnostics)
        .and_then(|n| integer_in(n, 1, i64::from(MAX_FRAMES), diagnostics))
        .map(|frames| frames as u32);
    let camera_node = fields.optional("camera");
    let object_node = fields.optional("object");
    fields.finish(diagnostics);
    // Keyframes are checked against the frame count; without one, against the largest.
    let last = frames.unwrap_or(MAX_FRAMES);
    let camera = camera_node.map_or_else(Vec::new, |node| {
        let keys = tables(node, "`camera` in [animation]", diagnostics);
        let keys = keys.iter().filter_map(|key| camera_key(key, last, diagnostics));
        in_frame_order(keys.collect(), |key| key.frame, diagnostics).into_iter().map(|keyed| keyed.key).collect()
    });
    let objects = object_node.map_or_else(Vec::new, |node| {
        tables(node, "`object` in [animation]", diagnostics)
            .iter()
            .enumerate()
            .filter_map(|(index, track)| object_track(track, index, last, diagnostics))
            .collect()
    });
    Some(AnimationDto { frames: frames?, camera, camera_span: camera_node.map(|node| node.span.clone()), objects })
}

/// The tables of a list (a single table counts as one).
fn tables<'doc>(node: &'doc Node, what: &str, diagnostics: &mut Diagnostics) -> Vec<&'doc Node> {
    match &node.value {
        Value::Array(items) => items.iter().collect(),
        Value::Table(_) => vec![node],
        other => {
            diagnostics
                .error(node.span.clone(), format!("{what} must be a list of keyframe tables, not {}", other.kind()));
            Vec::new()
        }
    }
}

/// A keyframe's `frame`, and the node it was written in.
fn frame_of(fields: &mut Fields, last: u32, diagnostics: &mut Diagnostics) -> Option<(u32, Span)> {
    let node = fields.required("frame", diagnostics)?;
    let frame = integer_in(node, 1, i64::from(last), diagnostics)?;
    Some((frame as u32, node.span.clone()))
}

fn camera_key(node: &Node, last: u32, diagnostics: &mut Diagnostics) -> Option<Keyed<CameraKey>> {
    let mut fields = Fields::of(node, "a camera keyframe", diagnostics)?;
    let frame = frame_of(&mut fields, last, diagnostics);
    let mut ok = true;
    let position = read_optional(&mut fields, "position", &mut ok, diagnostics, vec3);
    let look_at = read_optional(&mut fields, "look_at", &mut ok, diagnostics, vec3);
    let up = read_optional(&mut fields, "up", &mut ok, diagnostics, vec3);
    let fov = read_optional(&mut fields, "fov", &mut ok, diagnostics, |node, diagnostics| {
        number_in(node, Bound::Exclusive(0.0), Bound::Exclusive(180.0), diagnostics)
    });
    let anchor = fields.anchor();
    let errors = diagnostics.len();
    fields.finish(diagnostics);
    // A misspelt key is reported as unknown, not also as a keyframe that sets nothing.
    ok &= diagnostics.len() == errors;
    let (frame, frame_span) = frame?;
    let key = CameraKey { frame, position, look_at, up, fov };
    if ok && [key.position, key.look_at, key.up].iter().all(Option::is_none) && key.fov.is_none() {
        nothing_set(anchor, frame, &CAMERA_KEYS, diagnostics);
    }
    ok.then_some(Keyed { key, frame_span, scale_span: None })
}

/// The value of an optional key, clearing `ok` when it is there but wrong.
fn read_optional<T>(
    fields: &mut Fields,
    key: &'static str,
    ok: &mut bool,
    diagnostics: &mut Diagnostics,
    read: impl FnOnce(&Node, &mut Diagnostics) -> Option<T>,
) -> Option<T> {
    let node = fields.optional(key)?;
    let value = read(node, diagnostics);
    *ok &= value.is_some();
    value
}

fn object_track(node: &Node, index: usize, last: u32, diagnostics: &mut Diagnostics) -> Option<ObjectTrack> {
    let mut fields = Fields::of(node, format!("animated object {}", index + 1), diagnostics)?;
    let name_node = fields.required("name", diagnostics);
    let name = name_node.and_then(|n| string(n, diagnostics)).map(str::to_string);
    let keys_node = fields.required("keys", diagnostics);
    fields.finish(diagnostics);
    let keys = keys_node.map(|node| {
        let keys = tables(node, "`keys`", diagnostics);
        if keys.is_empty() && matches!(node.value, Value::Array(_)) {
            diagnostics.error(node.span.clone(), "an animated object needs at least one keyframe");
        }
        let keys: Vec<Keyed<MotionKey>> = keys.iter().filter_map(|key| motion_key(key, last, diagnostics)).collect();
        in_frame_order(keys, |key| key.frame, diagnostics)
    });
    let keys = keys?;
    check_scales_keep_their_sign(&keys, diagnostics);
    Some(ObjectTrack {
        name: name?,
        name_span: name_node?.span.clone(),
        keys: keys.into_iter().map(|k| k.key).collect(),
    })
}

fn motion_key(node: &Node, last: u32, diagnostics: &mut Diagnostics) -> Option<Keyed<MotionKey>> {
    let mut fields = Fields::of(node, "an object keyframe", diagnostics)?;
    let frame = frame_of(&mut fields, last, diagnostics);
    let mut ok = true;
    let degrees = |node: &Node, diagnostics: &mut Diagnostics| number(node, diagnostics).map(|value| value as f32);
    let translate = read_optional(&mut fields, "translate", &mut ok, diagnostics, vec3);
    let scale_span = fields.optional("scale").map(|node| node.span.clone());
    let scale = read_optional(&mut fields, "scale", &mut ok, diagnostics, scale);
    let rotate_x = read_optional(&mut fields, "rotate_x", &mut ok, diagnostics, degrees);
    let rotate_y = read_optional(&mut fields, "rotate_y", &mut ok, diagnostics, degrees);
    let rotate_z = read_optional(&mut fields, "rotate_z", &mut ok, diagnostics, degrees);
    let anchor = fields.anchor();
    let errors = diagnostics.len();
    fields.finish(diagnostics);
    ok &= diagnostics.len() == errors;
    let (frame, frame_span) = frame?;
    let key = MotionKey { frame, scale, rotate_x, rotate_y, rotate_z, translate };
    let sets_nothing = key.scale.is_none()
        && key.translate.is_none()
        && [key.rotate_x, key.rotate_y, key.rotate_z].iter().all(Option::is_none);
    if ok && sets_nothing {
        nothing_set(anchor, frame, &MOTION_KEYS, diagnostics);
    }
    ok.then_some(Keyed { key, frame_span, scale_span })
}

/// A scale factor: one number for every axis, or `[x, y, z]`; never zero.
fn scale(node: &Node, diagnostics: &mut Diagnostics) -> Option<Vec3A> {
    let factors = match node.value {
        Value::Integer(_) | Value::Float(_) => Vec3A::splat(number(node, diagnostics)? as f32),
        _ => vec3(node, diagnostics)?,
    };
    if factors.cmpeq(Vec3A::ZERO).any() {
        diagnostics.error(node.span.clone(), "a scale factor cannot be 0").set_label("it would flatten the object");
        return None;
    }
    Some(factors)
}

fn nothing_set(anchor: Span, frame: u32, keys: &[&str], diagnostics: &mut Diagnostics) {
    diagnostics
        .error(anchor, format!("the keyframe at frame {frame} sets nothing"))
        .set_help(format!("give it {}", crate::suggest::quoted_list(keys)));
}

/// A keyframe and where its `frame` (and `scale`) were written.
struct Keyed<K> {
    key: K,
    frame_span: Span,
    scale_span: Option<Span>,
}

/// The keyframes, reporting any out of frame order or twice on one frame.
fn in_frame_order<K>(keys: Vec<Keyed<K>>, frame: impl Fn(&K) -> u32, diagnostics: &mut Diagnostics) -> Vec<Keyed<K>> {
    for pair in keys.windows(2) {
        let (before, after) = (frame(&pair[0].key), frame(&pair[1].key));
        if after == before {
            diagnostics.error(pair[1].frame_span.clone(), format!("frame {after} has two keyframes"));
        } else if after < before {
            diagnostics
                .error(
                    pair[1].frame_span.clone(),
                    format!("keyframes must be in frame order: frame {after} comes after frame {before}"),
                )
                .set_help("list the keyframes from the first frame to the last");
        }
    }
    keys
}

/// A scale that changed sign between two keyframes would pass through zero on the way.
fn check_scales_keep_their_sign(keys: &[Keyed<MotionKey>], diagnostics: &mut Diagnostics) {
    let scales: Vec<(u32, Vec3A, &Option<Span>)> =
        keys.iter().filter_map(|k| k.key.scale.map(|scale| (k.key.frame, scale, &k.scale_span))).collect();
    for pair in scales.windows(2) {
        let ((from, a, _), (to, b, span)) = (pair[0], pair[1]);
        if let (true, Some(span)) = ((a * b).cmplt(Vec3A::ZERO).any(), span) {
            diagnostics
                .error(span.clone(), format!("the scale changes sign between frame {from} and frame {to}"))
                .set_label("between them it would pass through 0 and flatten the object")
                .set_help("mirror the object with its own `transform` and keep the animated scale's sign");
        }
    }
}
