//! The SVG is rasterised by resvg, a real renderer, and its pixels are checked where the
//! projection says the rays, the glass and the lights are.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use super::*;
use crate::explain::Explained;
use glint_core::explain::{PixelExplanation, explain_pixel};
use glint_core::render::RenderSettings;
use glint_scene::{LoadedScene, SceneFormat, SourceFile, load_file, load_str};
use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{Options, Tree};

/// `examples/whitted.toml` at 40 x 30; pixel (12, 18)'s camera ray enters the glass ball.
fn whitted() -> (LoadedScene, RenderSettings) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/whitted.toml");
    let loaded = load_file(&path).unwrap();
    let mut settings = loaded.built.settings.clone();
    settings.width = 40;
    settings.height = 30;
    (loaded, settings)
}

fn drawn(scene: &Scene, settings: &RenderSettings, explanation: &PixelExplanation, view: View) -> (String, Pixmap) {
    let explained =
        Explained { scene_name: "whitted.toml", scene, settings, explanation, sample: 0, all_samples: false };
    let document = svg(&explained, view);
    let tree = Tree::from_str(&document, &Options::default()).expect("resvg parses the SVG");
    let size = tree.size().to_int_size();
    let mut pixmap = Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, Transform::identity(), &mut pixmap.as_mut());
    (document, pixmap)
}

fn rgb_at(pixmap: &Pixmap, at: Vec2) -> [u8; 3] {
    let pixel = pixmap.pixel(at.x.round() as u32, at.y.round() as u32).unwrap().demultiply();
    [pixel.red(), pixel.green(), pixel.blue()]
}

fn hex(color: &str) -> [u8; 3] {
    let value = u32::from_str_radix(color.trim_start_matches('#'), 16).unwrap();
    [(value >> 16) as u8, (value >> 8) as u8, value as u8]
}

fn close(found: [u8; 3], wanted: [u8; 3], tolerance: u8) -> bool {
    found.iter().zip(wanted).all(|(found, wanted)| found.abs_diff(wanted) <= tolerance)
}

/// Distance from `point` to the segment `from..to`.
fn distance_to_segment(point: Vec2, from: Vec2, to: Vec2) -> f32 {
    let along = to - from;
    let t = ((point - from).dot(along) / along.length_squared().max(1e-12)).clamp(0.0, 1.0);
    (point - (from + along * t)).length()
}

#[test]
fn the_rays_the_glass_and_the_lights_are_where_the_projection_puts_them() {
    let (loaded, settings) = whitted();
    let scene = &loaded.built.scene;
    let explanation = explain_pixel(scene, &settings, 12, 18).unwrap();
    let tree = &explanation.trees[0];
    let view = View::Top;
    let (_, pixmap) = drawn(scene, &settings, &explanation, view);
    let outlines: Vec<Option<Outline>> =
        scene.primitives().iter().map(|primitive| Outline::of(primitive, view, slice_depth(tree, view))).collect();
    let frame = frame(scene, tree, view, &outlines);

    // The camera ray ends on the glass; the middle of its 4-pixel line is the camera colour.
    let glass = tree.hit().unwrap();
    assert_eq!(scene.object(glass.object).name, "glass ball");
    let camera_middle = frame.pixel((view.project(tree.origin) + view.project(glass.point)) * 0.5);
    assert!(close(rgb_at(&pixmap, camera_middle), hex(style::CAMERA_RAY), 12), "{:?}", rgb_at(&pixmap, camera_middle));

    // Every segment drawn, in pixels, to keep the probes below off them.
    let mut segments = Vec::new();
    for node in tree.walk() {
        let end = match &node.end {
            RayEnd::Hit(hit) => view.project(hit.point),
            RayEnd::Missed { .. } => view.project(node.origin + node.direction * 100.0),
        };
        if let Some((from, to)) = frame.clip(view.project(node.origin), end) {
            segments.push((frame.pixel(from), frame.pixel(to), node));
        }
    }

    // The transmitted ray that leaves the glass for the sky carries most of the sample: a
    // wide green line, away from the other rays.
    let (from, to, _) = segments
        .iter()
        .find(|(_, _, node)| node.kind == RayKind::Refracted && node.depth == 2 && node.hit().is_none())
        .expect("the T ray out of the ball");
    let probe = *from + (*to - *from) * 0.5;
    assert!(close(rgb_at(&pixmap, probe), hex(style::REFRACTED_RAY), 16), "{:?} at {probe}", rgb_at(&pixmap, probe));

    // Inside the ball's circle, away from every ray: the glass tint (blue-green over white).
    let Some(Outline::Ellipse { center, radii, .. }) = &outlines[glass.object.0 as usize] else {
        panic!("a sphere is an ellipse")
    };
    let inside = (0..16)
        .map(|step| {
            let (sin, cos) = (step as f32 * std::f32::consts::TAU / 16.0).sin_cos();
            frame.pixel(*center + Vec2::new(cos, sin) * radii.x * 0.7)
        })
        .find(|probe| segments.iter().all(|(from, to, _)| distance_to_segment(*probe, *from, *to) > 10.0))
        .expect("a spot of glass with no ray over it");
    let [red, green, blue] = rgb_at(&pixmap, inside);
    assert!(blue > red.saturating_add(20) && green > red.saturating_add(20), "{:?} at {inside}", [red, green, blue]);

    // Each light's marker: a yellow disc at its projected position.
    for position in scene.lights().iter().filter_map(light_position) {
        let at = frame.pixel(view.project(position));
        assert!(close(rgb_at(&pixmap, at), hex(style::LIGHT_FILL), 8), "{:?} at {at}", rgb_at(&pixmap, at));
    }

    // A corner of the plot with nothing on it stays near white.
    let corner = frame.top_left + Vec2::splat(4.0);
    assert!(rgb_at(&pixmap, corner).iter().all(|channel| *channel > 225), "{:?}", rgb_at(&pixmap, corner));
}

#[test]
fn the_side_view_shows_the_floor_as_a_line_under_the_rays() {
    let (loaded, settings) = whitted();
    let scene = &loaded.built.scene;
    let explanation = explain_pixel(scene, &settings, 12, 18).unwrap();
    let tree = &explanation.trees[0];
    let view = View::Side;
    let (document, pixmap) = drawn(scene, &settings, &explanation, view);
    let outlines: Vec<Option<Outline>> =
        scene.primitives().iter().map(|primitive| Outline::of(primitive, view, slice_depth(tree, view))).collect();
    let frame = frame(scene, tree, view, &outlines);
    assert!(!document.contains("face-on"), "the floor is edge-on from the side");
    // y = 0 is the floor's line; just below it is the floor's shaded half-space, just above
    // it the white of the air.
    let on_floor = frame.pixel(Vec2::new((frame.min.x + frame.max.x) * 0.5, 0.0));
    let below = rgb_at(&pixmap, on_floor + Vec2::new(0.0, 6.0));
    let above = rgb_at(&pixmap, on_floor - Vec2::new(0.0, 6.0));
    assert!(below.iter().all(|channel| *channel < 245) && above == [255, 255, 255], "below {below:?}, above {above:?}");
    // The refraction into the glass is tagged with both indices, as the text output says.
    let Some(Interface::Refraction { mu1, mu2 }) = tree.hit().unwrap().interface else {
        panic!("the camera ray refracts")
    };
    assert!(document.contains(&format!("\u{3bc} {mu1:.2}\u{2192}{mu2:.2}")), "{mu1} -> {mu2}");
}

#[test]
fn names_are_escaped_so_any_object_name_gives_valid_xml() {
    let text = r#"
[camera]
position = [0.0, 0.0, -5.0]
look_at = [0.0, 0.0, 0.0]

[[light]]
type = "point"
position = [0.0, 5.0, -5.0]

[[object]]
name = "<ball> & \"friends\""
type = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
"#;
    let loaded = load_str(SourceFile::new("odd.toml", text), SceneFormat::Toml).unwrap();
    let mut settings = loaded.built.settings.clone();
    settings.width = 9;
    settings.height = 9;
    settings.samples_per_axis = 1;
    let explanation = explain_pixel(&loaded.built.scene, &settings, 4, 4).unwrap();
    let (document, _) = drawn(&loaded.built.scene, &settings, &explanation, View::Front);
    assert!(document.contains("&lt;ball&gt; &amp; &quot;friends&quot;"), "{document}");
}

#[test]
fn a_ray_into_the_sky_runs_to_the_edge_with_an_arrowhead() {
    let (loaded, settings) = whitted();
    let scene = &loaded.built.scene;
    // The top row looks at the sky over the balls.
    let explanation = explain_pixel(scene, &settings, 20, 0).unwrap();
    assert!(explanation.trees[0].hit().is_none(), "pixel (20, 0) sees the sky");
    let (document, _) = drawn(scene, &settings, &explanation, View::Side);
    assert_eq!(document.matches(r#"marker-end="url(#arrow-camera)""#).count(), 1, "{document}");
}
