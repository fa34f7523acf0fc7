//! Motion blur (issue 31, item 4): a moving ball's streak against its closed form, stills
//! where nothing moves, the frame's own hits at time 0, no hit missed by the swept boxes,
//! and the same bits for any thread count, tile size or run of samples.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::film_bits;
use common::scenes::moving_balls;
use glint_core::bvh::Uncounted;
use glint_core::camera::Camera;
use glint_core::geometry::{AxisBox, Intersect, Shape, Sphere};
use glint_core::material::Material;
use glint_core::math::motion::{ObjectMotion, Shutter, Track};
use glint_core::math::{Color, Ray, Transform, Vec3A};
use glint_core::render::{RenderPart, RenderSettings, Unobserved, combine_means, render, render_part, sample_halves};
use glint_core::scene::{Environment, ObjectId, Scene, SceneBuilder};
use glint_core::texture::Texture;

const WIDTH: u32 = 96;
const HEIGHT: u32 = 9;
const RADIUS: f32 = 0.5;
/// The ball's centre goes from x = -1.5 to x = 1.5 over the shutter, 10 units from the eye.
const FROM_X: f64 = -1.5;
const TO_X: f64 = 1.5;
const DEPTH: f64 = 10.0;
const FOV_DEGREES: f32 = 2.6;

/// A white emitting ball crossing a black background while the shutter is open over
/// `[0, 1]` (or, without a shutter, still where it is at time 0).
fn streak_scene(shutter: bool) -> Scene {
    let camera = Camera::look_at(Vec3A::new(0.0, 0.0, -DEPTH as f32), Vec3A::ZERO, Vec3A::Y, FOV_DEGREES).unwrap();
    let mut builder = SceneBuilder::new(camera);
    builder.environment(Environment { background: Color::BLACK, ambient: Color::BLACK, outside_ior: 1.0 });
    let glow = builder.add_material(Material {
        color: Texture::Solid(Color::BLACK),
        diffuse: 0.0,
        ambient: Color::BLACK,
        emissive: Color::WHITE,
        ..Material::default()
    });
    let motion = ObjectMotion {
        translate: Track::new(vec![
            (0.0, Vec3A::new(FROM_X as f32, 0.0, 0.0)),
            (1.0, Vec3A::new(TO_X as f32, 0.0, 0.0)),
        ]),
        ..ObjectMotion::default()
    };
    let ball = builder
        .add_object("ball", Shape::Sphere(Sphere::new(Vec3A::ZERO, RADIUS)), motion.at(0.0).unwrap(), glow, true)
        .unwrap();
    if shutter {
        builder.object_motion(ball, motion).shutter(Shutter::new(0.0, 1.0).unwrap());
    }
    builder.build()
}

/// Half the film's width at distance 1.
fn half_width() -> f64 {
    (f64::from(FOV_DEGREES).to_radians() * 0.5).tan() * f64::from(WIDTH) / f64::from(HEIGHT)
}

/// The fraction of the shutter for which the ray through film point `(px, py)` meets the
/// ball: the centre `X` at which the ray's distance to it is the radius solves a quadratic
/// (`|w|^2 - (w.d)^2 / |d|^2 = r^2`, `w = (X, 0, depth)`, `d = (u, v, 1)`), and `X` moves
/// linearly over the shutter.
fn covered_fraction(px: f64, py: f64) -> f64 {
    let pixel = 2.0 * half_width() / f64::from(WIDTH);
    let u = -half_width() + px * pixel;
    let v = (f64::from(HEIGHT) * 0.5 - py) * pixel;
    let d = u * u + v * v + 1.0;
    let (a, b, c) =
        ((v * v + 1.0) / d, -2.0 * DEPTH * u / d, DEPTH * DEPTH * (1.0 - 1.0 / d) - f64::from(RADIUS).powi(2));
    let discriminant = b * b - 4.0 * a * c;
    if discriminant <= 0.0 {
        return 0.0;
    }
    let (low, high) = ((-b - discriminant.sqrt()) / (2.0 * a), (-b + discriminant.sqrt()) / (2.0 * a));
    (high.min(TO_X) - low.max(FROM_X)).max(0.0) / (TO_X - FROM_X)
}

/// The film column (in pixels from the left) of a tangent from the eye to the ball with its
/// centre at `x`, on the left side (`side` -1) or the right (+1), in the centre row.
fn tangent(x: f64, side: f64) -> f64 {
    let pixel = 2.0 * half_width() / f64::from(WIDTH);
    let u = ((x / DEPTH).atan() + side * (f64::from(RADIUS) / (x * x + DEPTH * DEPTH).sqrt()).asin()).tan();
    (u + half_width()) / pixel
}

/// The box filter of [`covered_fraction`] over pixel `(x, y)`: a 100 x 100 midpoint rule.
fn exposure(x: u32, y: u32) -> f64 {
    let steps = 100;
    let mut sum = 0.0;
    for i in 0..steps {
        for j in 0..steps {
            let (dx, dy) = ((f64::from(i) + 0.5) / f64::from(steps), (f64::from(j) + 0.5) / f64::from(steps));
            sum += covered_fraction(f64::from(x) + dx, f64::from(y) + dy);
        }
    }
    sum / f64::from(steps * steps)
}

#[test]
fn a_moving_ball_streaks_as_far_and_as_bright_as_its_exposure() {
    let samples_per_axis = 16;
    let settings = RenderSettings { width: WIDTH, height: HEIGHT, samples_per_axis, ..RenderSettings::default() };
    let film = render(&streak_scene(true), &settings, &Unobserved).unwrap().film;
    let row = HEIGHT / 2;
    let measured: Vec<f64> = (0..WIDTH).map(|x| f64::from(film.pixel(x, row).to_array()[0])).collect();
    // The streak's ends: the tangents from the eye to the ball at its first and last place.
    let (left, right) = (tangent(FROM_X, -1.0), tangent(TO_X, 1.0));
    let lit: Vec<u32> = (0..WIDTH).filter(|&x| measured[x as usize] > 0.0).collect();
    let (first, last) = (*lit.first().unwrap(), *lit.last().unwrap());
    let measured_length = f64::from(last + 1 - first);
    assert!((f64::from(first) - left).abs() <= 1.0, "streak starts at {first}, the closed form at {left:.2}");
    assert!((f64::from(last + 1) - right).abs() <= 1.0, "streak ends at {}, the closed form at {right:.2}", last + 1);
    assert!((measured_length - (right - left)).abs() <= 1.0, "{measured_length} pixels against {:.2}", right - left);
    assert!((right - left) > 50.0, "the motion is {:.1} pixels", right - left);
    // The brightness: each pixel's mean of N = 256 samples estimates its exposure p with a
    // standard error of at most sqrt(p (1 - p) / N) (independent samples; stratified in
    // the pixel and the shutter it is smaller). Every pixel within 4 of them, and the mean
    // error over the row within 4 of the mean's.
    let count = f64::from(samples_per_axis * samples_per_axis);
    let (mut error_sum, mut variance_sum) = (0.0, 0.0);
    for x in 0..WIDTH {
        let expected = exposure(x, row);
        let variance = expected * (1.0 - expected) / count;
        let error = measured[x as usize] - expected;
        assert!(
            error.abs() <= 4.0 * variance.sqrt() + 1e-4,
            "pixel {x}: {} against {expected:.4}",
            measured[x as usize]
        );
        error_sum += error;
        variance_sum += variance;
    }
    let mean_bound = 4.0 * variance_sum.sqrt() / f64::from(WIDTH);
    assert!(
        (error_sum / f64::from(WIDTH)).abs() <= mean_bound,
        "mean error {} > {mean_bound}",
        error_sum / f64::from(WIDTH)
    );
    // Mid-streak, where the ball's chord is covered for 2 r / 3 of the shutter.
    let middle = exposure(WIDTH / 2, row);
    assert!((middle - 1.0 / 3.0).abs() < 0.01, "the middle's exposure {middle}");
}

#[test]
fn without_the_shutter_the_ball_is_where_the_frame_has_it() {
    let settings = RenderSettings { width: WIDTH, height: HEIGHT, ..RenderSettings::default() };
    let film = render(&streak_scene(false), &settings, &Unobserved).unwrap().film;
    let lit: Vec<u32> = (0..WIDTH).filter(|&x| film.pixel(x, HEIGHT / 2).to_array()[0] > 0.0).collect();
    // The ball at x = -1.5 alone, between its tangents from the eye.
    let (left, right) = (tangent(FROM_X, -1.0), tangent(FROM_X, 1.0));
    let (first, last) = (f64::from(lit[0]), f64::from(lit[lit.len() - 1] + 1));
    assert!((first - left).abs() <= 1.0 && (last - right).abs() <= 1.0, "{lit:?} against {left:.2}..{right:.2}");
    assert!(right < f64::from(WIDTH / 2));
}

#[test]
fn at_the_frame_a_moving_object_is_hit_as_the_still_one() {
    let (moving, still) = (streak_scene(true), streak_scene(false));
    assert!(moving.motion().is_some() && still.motion().is_none());
    for step in 0..200 {
        let target = Vec3A::new(-1.5 + 0.004 * step as f32, 0.3 - 0.003 * step as f32, 0.0);
        let origin = Vec3A::new(0.0, 0.0, -10.0);
        let ray = Ray::new(origin, (target - origin).normalize());
        let at_frame = moving.closest_hit_past(&ray, 0.0, f32::INFINITY, None, &mut Uncounted);
        assert_eq!(at_frame, still.closest_hit(&ray, f32::INFINITY, &mut Uncounted), "ray {step}");
    }
}

/// A box that turns about all three axes, grows and travels over the shutter.
fn tumbling_box_motion() -> ObjectMotion {
    ObjectMotion {
        scale: Track::new(vec![(0.0, Vec3A::ONE), (1.0, Vec3A::new(1.5, 0.5, 1.0))]),
        rotate_x: Track::new(vec![(0.0, 0.0), (0.5, 200.0)]),
        rotate_y: Track::new(vec![(-1.0, 10.0), (1.0, 400.0)]),
        rotate_z: Track::new(vec![(0.0, 30.0), (1.0, -60.0)]),
        translate: Track::new(vec![
            (0.0, Vec3A::new(1.0, 2.0, 3.0)),
            (0.25, Vec3A::new(2.0, 1.0, 3.0)),
            (1.0, Vec3A::ZERO),
        ]),
    }
}

#[test]
fn the_swept_boxes_miss_no_hit() {
    let placement = Transform::translation(Vec3A::new(0.5, -0.2, 0.1));
    let motion = tumbling_box_motion();
    let camera = Camera::look_at(Vec3A::new(0.0, 0.0, -20.0), Vec3A::ZERO, Vec3A::Y, 40.0).unwrap();
    let mut builder = SceneBuilder::new(camera);
    let material = builder.add_material(Material::default());
    let shape = Shape::Box(AxisBox::new(Vec3A::new(-1.0, -0.5, -0.25), Vec3A::new(1.0, 0.5, 0.25)));
    let world_from_object = placement.then(&motion.at(0.0).unwrap());
    let tumbling = builder.add_object("box", shape.clone(), world_from_object, material, true).unwrap();
    // Still balls all around, so the moving box is one of a hierarchy's many objects.
    for index in 0..30 {
        let center = Vec3A::new((index % 6) as f32 * 3.0 - 7.5, (index / 6) as f32 * 3.0 - 6.0, 9.0);
        builder
            .add_object("ball", Shape::Sphere(Sphere::new(center, 0.5)), Transform::IDENTITY, material, true)
            .unwrap();
    }
    builder.object_motion(tumbling, motion.clone()).shutter(Shutter::new(-0.2, 1.0).unwrap());
    let scene = builder.build();
    for step in 0..4000 {
        let time = -0.2 + 1.2 * (step as f32 + 0.5) / 4000.0;
        // A point just inside the box near a corner, an edge or a face at that time, aimed
        // at from a point far out: the ray must meet the box.
        let corner = Vec3A::new(if step % 2 == 0 { 0.999 } else { -0.999 }, 0.499 * ((step % 3) as f32 - 1.0), -0.249);
        let world = placement.then(&motion.at(time).unwrap());
        let target = world.point(corner);
        let angle = step as f32 * 0.61;
        let origin = target + 30.0 * Vec3A::new(angle.cos(), 0.3 * (angle * 1.3).sin(), angle.sin() - 1.5).normalize();
        let ray = Ray::new(origin, (target - origin).normalize());
        let exact = Shape::Box(AxisBox::new(Vec3A::new(-1.0, -0.5, -0.25), Vec3A::new(1.0, 0.5, 0.25)));
        let (object_ray, _) = world.inverse_ray_past_error(&ray);
        let expected = exact.intersect(&object_ray, f32::INFINITY).map(|candidate| candidate.t);
        let found = scene.closest_hit_past(&ray, time, f32::INFINITY, None, &mut Uncounted);
        let found_box = found.filter(|hit| hit.primitive == tumbling.0).map(|hit| hit.t);
        match (expected, found) {
            (Some(t), Some(_)) if found_box.is_some() => {
                let found_t = found_box.unwrap();
                assert!((found_t - t).abs() < 1e-3 * t, "step {step}: t {found_t} against {t}");
            }
            // A ball in front of the box is a hit the box's own test does not see.
            (Some(t), Some(hit)) => assert!(hit.t < t, "step {step}: the box was missed"),
            (Some(_), None) => panic!("step {step} at time {time}: the box was missed"),
            (None, _) => {}
        }
    }
}

#[test]
fn a_moving_hit_is_on_the_surface_where_the_object_is_then() {
    let scene = moving_balls();
    // The matte ball's centre goes from (1, 0, 2) to (-1.5, 0, 2); radius 1.2.
    for (time, center_x) in [(0.0f32, 1.0f32), (0.5, -0.25), (1.0, -1.5), (0.8, -1.0)] {
        let ray = Ray::new(Vec3A::new(center_x, 5.0, 2.0), -Vec3A::Y);
        let hit = scene.closest_hit_past(&ray, time, f32::INFINITY, None, &mut Uncounted).unwrap();
        assert_eq!(hit.primitive, 1);
        assert!((hit.point - Vec3A::new(center_x, 1.2, 2.0)).length() < 1e-5, "time {time}: {:?}", hit.point);
        assert!((hit.geometric_normal - Vec3A::Y).length() < 1e-5);
        // A shadow feeler down the same line at the same time is blocked by it.
        let feeler = Ray::new(Vec3A::new(center_x, 5.0, 2.0), -6.0 * Vec3A::Y);
        let through = scene.transmittance_to_light(0, &feeler, time, 1.0, None, &mut Uncounted);
        assert_eq!(through, Color::BLACK, "time {time}");
        // And one down the line where the ball is at another time is free.
        let elsewhere = if time < 0.25 { -1.5 } else { 1.0 };
        let missed = Ray::new(Vec3A::new(elsewhere, 5.0, 2.0), -Vec3A::Y * 6.0);
        assert_eq!(scene.transmittance_to_light(0, &missed, time, 1.0, None, &mut Uncounted), Color::WHITE);
    }
    assert_eq!(scene.motion().unwrap().moving_objects().collect::<Vec<_>>(), vec![ObjectId(1)]);
}

#[test]
fn a_still_object_keeps_its_pixels_where_the_moving_one_never_is() {
    let settings = RenderSettings { width: WIDTH, height: HEIGHT, samples_per_axis: 2, ..RenderSettings::default() };
    let with_still = |shutter: bool| {
        let camera = Camera::look_at(Vec3A::new(0.0, 0.0, -DEPTH as f32), Vec3A::ZERO, Vec3A::Y, FOV_DEGREES).unwrap();
        let mut builder = SceneBuilder::new(camera);
        let matte = builder.add_material(Material::default());
        let motion = ObjectMotion {
            translate: Track::new(vec![(0.0, Vec3A::new(-2.2, 0.0, 0.0)), (1.0, Vec3A::new(-0.8, 0.0, 0.0))]),
            ..ObjectMotion::default()
        };
        let ball = builder
            .add_object("moving", Shape::Sphere(Sphere::new(Vec3A::ZERO, RADIUS)), motion.at(0.0).unwrap(), matte, true)
            .unwrap();
        builder
            .add_object(
                "still",
                Shape::Sphere(Sphere::new(Vec3A::new(1.4, 0.0, 0.0), 0.6)),
                Transform::IDENTITY,
                matte,
                true,
            )
            .unwrap();
        builder.add_light(glint_core::light::Light::Point(glint_core::light::PointLight {
            position: Vec3A::new(5.0, 3.0, -6.0),
            color: Color::WHITE,
            intensity: 1.0,
            falloff: glint_core::light::Falloff::None,
            ambient: Color::BLACK,
        }));
        if shutter {
            builder.object_motion(ball, motion).shutter(Shutter::new(0.0, 1.0).unwrap());
        }
        builder.build()
    };
    let blurred = render(&with_still(true), &settings, &Unobserved).unwrap().film;
    let sharp = render(&with_still(false), &settings, &Unobserved).unwrap().film;
    // The moving ball stays left of x = -0.3 (its image left of the middle column); the
    // still one, and its light, are to the right.
    let mut compared = 0;
    for y in 0..HEIGHT {
        for x in WIDTH / 2..WIDTH {
            assert_eq!(
                blurred.pixel(x, y).to_array().map(f32::to_bits),
                sharp.pixel(x, y).to_array().map(f32::to_bits)
            );
            compared += u32::from(sharp.pixel(x, y).to_array()[0] > 0.0);
        }
    }
    assert!(compared > 50, "the still ball covers {compared} pixels");
    let differs = (0..WIDTH / 2).any(|x| blurred.pixel(x, HEIGHT / 2) != sharp.pixel(x, HEIGHT / 2));
    assert!(differs);
}

#[test]
fn threads_tiles_and_runs_of_samples_give_the_same_bits() {
    let scene = moving_balls();
    let settings =
        RenderSettings { width: 29, height: 21, samples_per_axis: 3, tile_size: 8, ..RenderSettings::default() };
    let one = render(&scene, &RenderSettings { threads: Some(1), ..settings.clone() }, &Unobserved).unwrap();
    let two =
        render(&scene, &RenderSettings { threads: Some(2), tile_size: 5, ..settings.clone() }, &Unobserved).unwrap();
    assert_eq!(film_bits(&one.film), film_bits(&two.film));
    // The two halves of each pixel's samples, combined by their counts as a split render does.
    let ((first_start, first_count), (rest_start, rest_count)) = sample_halves(0, 9).unwrap();
    let whole = RenderPart::whole(&settings);
    let run = |first_sample, sample_count| {
        render_part(&scene, &settings, &RenderPart { first_sample, sample_count, ..whole }, &Unobserved).unwrap().film
    };
    let (first, rest) = (run(first_start, first_count), run(rest_start, rest_count));
    for y in 0..settings.height {
        for x in 0..settings.width {
            let combined = combine_means(first.pixel(x, y), first_count, rest.pixel(x, y), rest_count);
            assert_eq!(combined.to_array().map(f32::to_bits), one.film.pixel(x, y).to_array().map(f32::to_bits));
        }
    }
}

#[test]
fn an_explained_pixel_is_the_rendered_one_and_shows_each_sample_s_time() {
    let scene = moving_balls();
    let settings = RenderSettings { width: 29, height: 21, samples_per_axis: 3, ..RenderSettings::default() };
    let film = render(&scene, &settings, &Unobserved).unwrap().film;
    let explained = glint_core::explain::explain_pixel(&scene, &settings, 20, 10).unwrap();
    assert_eq!(explained.pixel_color.to_array().map(f32::to_bits), film.pixel(20, 10).to_array().map(f32::to_bits));
    let mut times: Vec<f32> = explained.trees.iter().map(|tree| tree.time.unwrap()).collect();
    // One time in each ninth of the shutter [0, 1].
    times.sort_by(f32::total_cmp);
    for (stratum, time) in times.iter().enumerate() {
        assert!((stratum as f32 / 9.0..(stratum + 1) as f32 / 9.0).contains(time), "{times:?}");
    }
    assert!(explained.trees.iter().all(|tree| tree.children.iter().all(|child| child.time.is_none())));
    // A still's samples have no time.
    let still = common::scenes::glass_and_matte_balls();
    let explained = glint_core::explain::explain_pixel(&still, &settings, 20, 10).unwrap();
    assert!(explained.trees.iter().all(|tree| tree.time.is_none()));
}
