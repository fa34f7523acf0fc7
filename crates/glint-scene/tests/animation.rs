//! `[animation]`: frames built from linear keyframes of the camera and of objects' motion,
//! and frames that do not exist.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::math::Vec3A;
use glint_scene::{LoadError, LoadOptions, LoadedScene, SceneFormat, SourceFile, load_str_with};

const SCENE: &str = r#"
[camera]
position = [0, 1, -5]
look_at = [0, 1, 0]

[[object]]
type = "sphere"
name = "ball"
radius = 0.5

[[object]]
type = "group"
name = "pair"
objects = [{ type = "sphere", center = [-2, 0, 0] }, { type = "sphere", center = [2, 0, 0] }]

[animation]
frames = 5
camera = [
  { frame = 1, position = [0, 1, -5] },
  { frame = 5, position = [4, 1, -5] },
]

[[animation.object]]
name = "ball"
keys = [
  { frame = 1, translate = [0, 0, 0] },
  { frame = 3, translate = [0, 2, 0] },
]

[[animation.object]]
name = "pair"
keys = [{ frame = 1, translate = [0, 0, 0] }, { frame = 5, translate = [0, 0, 8], scale = 1 }]
"#;

fn frame(frame: u32) -> Result<LoadedScene, LoadError> {
    let source = SourceFile::new("anim.toml", SCENE);
    load_str_with(source, SceneFormat::Toml, &LoadOptions { frame, ..LoadOptions::default() })
}

/// The centre of object `index`'s bounds.
fn centre(scene: &LoadedScene, index: usize) -> Vec3A {
    let bounds = scene.built.scene.primitives()[index].world_bounds();
    (bounds.min + bounds.max) * 0.5
}

fn assert_near(actual: Vec3A, expected: [f32; 3]) {
    for (a, e) in actual.to_array().into_iter().zip(expected) {
        assert_relative_eq!(a, e, epsilon = 1e-5);
    }
}

#[test]
fn frames_interpolate_the_keyframes_linearly_and_hold_past_the_last() {
    let first = frame(1).unwrap();
    assert_eq!(first.frames, Some(5));
    assert_near(first.built.scene.camera().position(), [0.0, 1.0, -5.0]);
    assert_near(centre(&first, 0), [0.0, 0.0, 0.0]);
    let second = frame(2).unwrap();
    assert_near(second.built.scene.camera().position(), [1.0, 1.0, -5.0]);
    assert_near(centre(&second, 0), [0.0, 1.0, 0.0]);
    let last = frame(5).unwrap();
    assert_near(last.built.scene.camera().position(), [4.0, 1.0, -5.0]);
    assert_near(centre(&last, 0), [0.0, 2.0, 0.0]);
}

#[test]
fn a_group_name_moves_every_member() {
    let scene = frame(5).unwrap();
    let names: Vec<&str> = scene.built.scene.objects().iter().map(|object| object.name.as_str()).collect();
    assert_eq!(names, ["ball", "pair/sphere 1", "pair/sphere 2"]);
    assert_near(centre(&scene, 1), [-2.0, 0.0, 8.0]);
    assert_near(centre(&scene, 2), [2.0, 0.0, 8.0]);
}

#[test]
fn a_frame_outside_the_animation_is_an_error() {
    let error = frame(6).unwrap_err();
    assert_eq!(error.to_string(), "frame 6 does not exist: the scene has 5 frames (1 to 5)");
    assert!(matches!(frame(0), Err(LoadError::NoSuchFrame { frame: 0, frames: Some(5) })));
    let still = SourceFile::new("still.toml", "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n");
    let error = load_str_with(still, SceneFormat::Toml, &LoadOptions { frame: 2, ..LoadOptions::default() });
    assert_eq!(
        error.unwrap_err().to_string(),
        "frame 2 does not exist: the scene has no [animation], so it is frame 1 only"
    );
}

#[test]
fn json_has_the_same_animation() {
    let json = r#"{
      "camera": { "position": [0, 1, -5], "look_at": [0, 1, 0] },
      "object": [{ "type": "sphere", "name": "ball" }],
      "animation": { "frames": 3, "object": [{ "name": "ball", "keys": [
        { "frame": 1, "rotate_y": 0, "translate": [0, 0, 0] },
        { "frame": 3, "rotate_y": 90, "translate": [2, 0, 0] }
      ] }] }
    }"#;
    let options = LoadOptions { frame: 2, ..LoadOptions::default() };
    let scene = load_str_with(SourceFile::new("anim.json", json), SceneFormat::Json, &options).unwrap();
    assert_near(centre(&scene, 0), [1.0, 0.0, 0.0]);
}
