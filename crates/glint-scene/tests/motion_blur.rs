//! `[camera] shutter` over `[animation]`: motion blur from the scene format. A shutter that
//! is empty, or over which nothing moves, is the still bit for bit; the frame's objects
//! keep their motion and the camera its poses; the frame itself is where the still has it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_core::bvh::Uncounted;
use glint_core::math::{Ray, Vec3A};
use glint_core::render::{Unobserved, render};
use glint_scene::{LoadOptions, LoadedScene, SceneFormat, SourceFile, load_str_with};

fn scene(shutter: &str, animation: &str, frame: u32) -> LoadedScene {
    let text = format!(
        r#"
[render]
width = 40
height = 24
samples = 2

[camera]
position = [0, 1, -6]
look_at = [0, 1, 0]
{shutter}

[[light]]
position = [-3, 5, -4]

[[object]]
type = "sphere"
name = "ball"
center = [0, 1, 0]
radius = 0.7

[[object]]
type = "plane"
name = "floor"

{animation}
"#
    );
    let options = LoadOptions { frame, ..LoadOptions::default() };
    load_str_with(SourceFile::new("blur.toml", &text), SceneFormat::Toml, &options).unwrap()
}

const ROLLING: &str = r#"
[animation]
frames = 4
camera = [{ frame = 1, position = [0, 1, -6] }, { frame = 3, position = [1, 1, -6] }]

[[animation.object]]
name = "ball"
keys = [{ frame = 1, translate = [-1, 0, 0] }, { frame = 3, translate = [1, 0, 0], rotate_y = 90 }]
"#;

fn bits(loaded: &LoadedScene) -> Vec<[u32; 3]> {
    let film = render(&loaded.built.scene, &loaded.built.settings, &Unobserved).unwrap().film;
    film.pixels().iter().map(|pixel| pixel.to_array().map(f32::to_bits)).collect()
}

#[test]
fn an_empty_shutter_is_no_shutter_bit_for_bit() {
    let still = scene("", ROLLING, 2);
    let empty = scene("shutter = [0.25, 0.25]", ROLLING, 2);
    assert!(empty.built.scene.motion().is_none());
    assert_eq!(bits(&empty), bits(&still));
    let open = scene("shutter = [0, 0.5]", ROLLING, 2);
    assert!(open.built.scene.motion().is_some());
    assert_ne!(bits(&open), bits(&still));
}

#[test]
fn a_shutter_over_which_nothing_moves_is_the_still() {
    // No animation at all, and a frame after the last keyframe (everything held).
    assert!(scene("shutter = [0, 1]", "", 1).built.scene.motion().is_none());
    assert_eq!(bits(&scene("shutter = [0, 1]", "", 1)), bits(&scene("", "", 1)));
    let held = scene("shutter = [0, 1]", ROLLING, 4);
    assert!(held.built.scene.motion().is_none());
    assert_eq!(bits(&held), bits(&scene("", ROLLING, 4)));
}

#[test]
fn the_shutter_keeps_the_ball_s_motion_and_the_camera_s_poses() {
    let loaded = scene("shutter = [-0.5, 0.5]", ROLLING, 2);
    let motion = loaded.built.scene.motion().unwrap();
    let ball = glint_core::scene::ObjectId(0);
    assert_eq!(motion.moving_objects().collect::<Vec<_>>(), vec![ball]);
    // Frame 2 is half way: the ball at x = 0; at frame 1.5 at -0.5 and at 2.5 at 0.5.
    let scene = &loaded.built.scene;
    for (time, x) in [(0.0f32, 0.0f32), (-0.5, -0.5), (0.5, 0.5), (0.25, 0.25)] {
        let ray = Ray::new(Vec3A::new(x, 5.0, 0.0), -Vec3A::Y);
        let hit = scene.closest_hit_past(&ray, time, f32::INFINITY, None, &mut Uncounted).unwrap();
        assert_eq!(hit.primitive, 0);
        assert!((hit.point - Vec3A::new(x, 1.7, 0.0)).length() < 1e-5, "time {time}: {:?}", hit.point);
        // The camera travels from x = 0 at frame 1 to x = 1 at frame 3.
        let camera = scene.camera_at(time);
        assert!((camera.position() - Vec3A::new(0.5 + 0.5 * time, 1.0, -6.0)).length() < 1e-6);
    }
    // At the frame the camera and the ball are the still frame's, bit for bit.
    let still = scene_without_shutter();
    assert_eq!(*scene.camera(), *still.built.scene.camera());
    assert_eq!(scene.camera_at(0.0), *still.built.scene.camera());
    let ray = Ray::new(Vec3A::new(0.3, 5.0, 0.1), -Vec3A::Y);
    assert_eq!(
        scene.closest_hit_past(&ray, 0.0, f32::INFINITY, None, &mut Uncounted),
        still.built.scene.closest_hit(&ray, f32::INFINITY, &mut Uncounted)
    );
}

fn scene_without_shutter() -> LoadedScene {
    scene("", ROLLING, 2)
}

#[test]
fn threads_and_tiles_give_the_same_blur() {
    let loaded = scene("shutter = [0, 1]", ROLLING, 2);
    let settings = &loaded.built.settings;
    let one = glint_core::render::RenderSettings { threads: Some(1), tile_size: 16, ..settings.clone() };
    let two = glint_core::render::RenderSettings { threads: Some(2), tile_size: 7, ..settings.clone() };
    let film = |settings| render(&loaded.built.scene, settings, &Unobserved).unwrap().film;
    assert_eq!(film(&one).pixels(), film(&two).pixels());
}
