//! The Ray Tracer Challenge's YAML scenes: detection, every kind of item, defines, the order
//! of transforms, shapes, patterns, cones through their apex, OBJ files, and the exact
//! message of each kind of error. Re-bless the messages after an intended change with
//! `INSTA_UPDATE=always cargo test -p glint-scene --test rtc_yaml` and review the diff.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use approx::assert_relative_eq;
use glint_core::camera::FieldOfView;
use glint_core::geometry::{Cone, Cylinder, Primitive, Shape};
use glint_core::integrator::ShadingModel;
use glint_core::light::{Falloff, Light, PointLight};
use glint_core::math::{Affine3A, Bounds3, Color, Ray, Vec3A};
use glint_core::scene::{ObjectId, Scene};
use glint_core::texture::TextureContext;
use glint_scene::{LoadError, LoadedScene, SceneFormat, SourceFile, load_file, load_str};
use std::path::{Path, PathBuf};

const CAMERA: &str = "- add: camera\n  width: 40\n  height: 20\n  field-of-view: 1.0\n  from: [0, 1.5, -5]\n  to: [0, 1, 0]\n  up: [0, 1, 0]\n";

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/rtc")
}

fn load(text: &str) -> LoadedScene {
    match load_str(SourceFile::new("scene.yml", text).in_directory(data()), SceneFormat::RtcYaml) {
        Ok(loaded) => loaded,
        Err(error) => panic!("{error}"),
    }
}

/// A scene of the camera and `items`.
fn scene(items: &str) -> Scene {
    load(&format!("{CAMERA}{items}")).built.scene
}

/// The report for a file that must fail to load.
fn report(name: &str, text: &str) -> String {
    match load_str(SourceFile::new(format!("{name}.yml"), text), SceneFormat::RtcYaml) {
        Ok(_) => panic!("{name} loaded, but it has an error"),
        Err(LoadError::Invalid(report)) => report.to_string(),
        Err(other) => panic!("{name}: {other}"),
    }
}

fn names(scene: &Scene) -> Vec<&str> {
    scene.objects().iter().map(|object| object.name.as_str()).collect()
}

fn material_name(scene: &Scene, index: usize) -> &str {
    scene.material_name(scene.objects()[index].material)
}

/// The colour of object `index`'s material at a world point, looked up as the tracer does.
fn color_at(scene: &Scene, index: usize, world: Vec3A) -> Color {
    let object_point = scene.primitives()[index].world_from_object().inverse_point(world);
    scene.material_of(ObjectId(index as u32)).color.evaluate(&TextureContext::at_object_point(object_point))
}

fn assert_point(actual: Vec3A, expected: Vec3A) {
    assert!((actual - expected).abs().max_element() < 1e-5, "{actual} is not {expected}");
}

fn assert_bounds(primitive: &Primitive, min: Vec3A, max: Vec3A) {
    assert_eq!(primitive.world_bounds(), Bounds3::new(min, max), "{:?}", primitive.shape);
}

#[test]
fn yaml_files_are_the_book_s_format_by_extension_or_by_a_leading_list() {
    assert_eq!(SceneFormat::RtcYaml.name(), "Ray Tracer Challenge YAML");
    assert_eq!(SceneFormat::detect(Path::new("cover.yml"), ""), SceneFormat::RtcYaml);
    assert_eq!(SceneFormat::detect(Path::new("COVER.YAML"), "[camera]\n"), SceneFormat::RtcYaml);
    let book = "# The cover\n\n  # of the book\n- add: camera\n";
    assert_eq!(SceneFormat::detect(Path::new("cover"), book), SceneFormat::RtcYaml);
    assert_eq!(SceneFormat::detect(Path::new("cover.scene"), "---\n- add: camera\n"), SceneFormat::RtcYaml);
    assert_eq!(SceneFormat::detect(Path::new("cover.toml"), book), SceneFormat::Toml);
    assert_eq!(SceneFormat::detect(Path::new("scene"), "# a comment\n[camera]\n"), SceneFormat::Toml);
    assert_eq!(SceneFormat::detect(Path::new("scene"), "-1 = 2\n"), SceneFormat::Toml);
    assert_eq!(SceneFormat::detect(Path::new("scene"), "{ \"camera\": {} }"), SceneFormat::Json);
}

const EVERY_ITEM: &str = "\
# Every kind of item the book's scenes use.
- add: camera
  width: 64
  height: 32
  field-of-view: 0.785
  from: [0, 2, -6]
  to: [0, 1, 0]
  up: [0, 1, 0]

- add: light
  at: [-10, 10, -10]
  intensity: [1, 1, 1]

- add: light
  at: [5, 10, -10]
  intensity: [0.2, 0.2, 0.2]

- define: red
  value:
    color: [1, 0.2, 0.2]
    specular: 0.3

- add: plane
  material:
    pattern:
      type: checkers
      colors: [[1, 1, 1], [0, 0, 0]]
    reflective: 0.1

- add: sphere
  material: red
  transform:
    - [translate, 0, 1, 0]

- add: cube
  shadow: false
  transform:
    - [scale, 0.5, 0.5, 0.5]
    - [translate, 2, 0.5, 0]

- add: cylinder
  min: 0
  max: 2
  closed: true

- add: cone
  min: -1
  max: 1

- add: group
  material: red
  shadow: false
  transform:
    - [translate, 0, 0, 3]
  children:
    - add: sphere
    - add: group
      children:
        - add: cube
          material:
            color: [0, 0, 1]
          shadow: true

- add: obj
  file: triangle-flat.obj
";

#[test]
fn a_scene_with_every_kind_of_item() {
    let loaded = load(EVERY_ITEM);
    assert_eq!(loaded.format, SceneFormat::RtcYaml);
    let scene = &loaded.built.scene;
    assert_eq!(
        names(scene),
        [
            "plane (line 23)",
            "sphere (line 30)",
            "cube (line 35)",
            "cylinder (line 41)",
            "cone (line 46) (lower)",
            "cone (line 46) (upper)",
            "sphere (line 56)",
            "cube (line 59)",
            "obj (line 64)",
        ]
    );
    let materials: Vec<&str> = (0..scene.objects().len()).map(|index| material_name(scene, index)).collect();
    assert_eq!(
        materials,
        [
            "material (line 24)",
            "red",
            "default",
            "default",
            "default",
            "default",
            "red",
            "material (line 60)",
            "default"
        ]
    );
    let shadows: Vec<bool> = scene.objects().iter().map(|object| object.casts_shadow).collect();
    assert_eq!(shadows, [true, true, false, true, true, true, false, true, true]);

    // Group children: their own transform, then the group's.
    assert_point(scene.primitives()[6].world_from_object().point(Vec3A::ZERO), Vec3A::new(0.0, 0.0, 3.0));
    assert_point(scene.primitives()[7].world_from_object().point(Vec3A::ONE), Vec3A::new(1.0, 1.0, 4.0));
    assert!(matches!(scene.primitives()[8].shape, Shape::Mesh(_)));

    let red = scene.material_of(ObjectId(1));
    assert_eq!(red.color, glint_core::texture::Texture::Solid(Color::new(1.0, 0.2, 0.2)));
    assert_eq!(red.specular, Color::gray(0.3));
    assert_eq!((red.ambient, red.diffuse, red.shininess), (Color::gray(0.1), 0.9, 200.0));
    assert_eq!(scene.material_of(ObjectId(0)).reflective, Color::gray(0.1));

    assert_eq!(scene.camera().field_of_view(), FieldOfView::LongerSideRadians(0.785));
    assert_eq!(scene.camera().position(), Vec3A::new(0.0, 2.0, -6.0));
    assert_eq!(
        scene.lights()[0],
        Light::Point(PointLight {
            position: Vec3A::new(-10.0, 10.0, -10.0),
            color: Color::WHITE,
            intensity: 1.0,
            falloff: Falloff::None,
            ambient: Color::BLACK,
        })
    );
    assert_eq!(scene.lights().len(), 2);
    let environment = scene.environment();
    assert_eq!(
        (environment.background, environment.ambient, environment.outside_ior),
        (Color::BLACK, Color::BLACK, 1.0)
    );

    let settings = &loaded.built.settings;
    assert_eq!((settings.width, settings.height, settings.samples_per_axis), (64, 32, 1));
    assert_eq!(settings.tracer.model, ShadingModel::RayTracerChallenge);
    assert_eq!((settings.tracer.max_depth, settings.tracer.min_weight), (5, 0.0));
    assert!(loaded.built.notes.iter().any(|note| note.contains("The Ray Tracer Challenge's rules")));
    assert!(loaded.built.notes.iter().any(|note| note.starts_with("triangle-flat.obj: 1 triangles")));
}

#[test]
fn defines_extend_materials_and_name_transform_lists() {
    // The book's cover scene (its bonus chapter) defines these.
    let scene = scene(
        "\
- define: white-material
  value:
    color: [1, 1, 1]
    diffuse: 0.7
    ambient: 0.1
    specular: 0.0
    reflective: 0.1
- define: blue-material
  extend: white-material
  value:
    color: [0.537, 0.831, 0.914]
- define: standard-transform
  value:
    - [translate, 1, -1, 1]
    - [scale, 0.5, 0.5, 0.5]
- define: large-object
  value:
    - standard-transform
    - [scale, 3.5, 3.5, 3.5]
- add: cube
  material: blue-material
  transform:
    - large-object
    - [translate, 8.5, 1.5, -0.5]
",
    );
    assert_eq!(material_name(&scene, 0), "blue-material");
    let blue = scene.material_of(ObjectId(0));
    assert_eq!(blue.color, glint_core::texture::Texture::Solid(Color::new(0.537, 0.831, 0.914)));
    assert_eq!((blue.diffuse, blue.ambient, blue.specular), (0.7, Color::gray(0.1), Color::gray(0.0)));
    assert_eq!((blue.reflective, blue.shininess, blue.ior), (Color::gray(0.1), 200.0, 1.0));
    // ((p + (1, -1, 1)) * 0.5) * 3.5 + (8.5, 1.5, -0.5)
    let expected = Affine3A::from_cols_array(&[1.75, 0.0, 0.0, 0.0, 1.75, 0.0, 0.0, 0.0, 1.75, 10.25, -0.25, 1.25]);
    assert!(scene.primitives()[0].world_from_object().matrix().abs_diff_eq(expected, 1e-5));
}

#[test]
fn the_first_transform_in_the_list_is_applied_first() {
    let scene = scene(
        "\
- add: sphere
  transform:
    - [translate, 1, 0, 0]
    - [scale, 2, 2, 2]
- add: sphere
  transform:
    - [scale, 2, 2, 2]
    - [translate, 1, 0, 0]
- add: sphere
  transform:
    - [rotate-z, 1.5707963267948966]
    - [translate, 1, 0, 0]
- add: sphere
  transform:
    - [shear, 1, 0, 0, 0, 0, 0]
",
    );
    let matrix = |index: usize| scene.primitives()[index].world_from_object().matrix();
    // scale(2) * translate(1, 0, 0): the origin goes to (2, 0, 0)...
    let translate_then_scale = Affine3A::from_cols_array(&[2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0, 2.0, 0.0, 0.0]);
    assert_eq!(matrix(0), translate_then_scale);
    // ...translate(1, 0, 0) * scale(2): to (1, 0, 0).
    let scale_then_translate = Affine3A::from_cols_array(&[2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0]);
    assert_eq!(matrix(1), scale_then_translate);
    assert_point(matrix(2).transform_point3a(Vec3A::X), Vec3A::new(1.0, 1.0, 0.0));
    // The book's shearing(1, 0, 0, 0, 0, 0) moves x in proportion to y (chapter 4).
    assert_point(matrix(3).transform_point3a(Vec3A::new(2.0, 3.0, 4.0)), Vec3A::new(5.0, 3.0, 4.0));
}

#[test]
fn every_shape_has_the_book_s_size() {
    let scene = scene(
        "\
- add: sphere
- add: plane
- add: cube
- add: cylinder
  min: -1
  max: 2
- add: cylinder
- add: cone
  min: -1
  max: 0
- add: obj
  file: triangle-smooth.obj
",
    );
    let primitives = scene.primitives();
    assert_bounds(&primitives[0], -Vec3A::ONE, Vec3A::ONE);
    assert_eq!(primitives[1].world_bounds(), Bounds3::INFINITE);
    assert_bounds(&primitives[2], -Vec3A::ONE, Vec3A::ONE);
    assert_eq!(primitives[3].shape, Shape::Cylinder(Cylinder { radius: 1.0, bottom: -1.0, top: 2.0, capped: false }));
    assert_bounds(&primitives[3], Vec3A::new(-1.0, -1.0, -1.0), Vec3A::new(1.0, 2.0, 1.0));
    let infinite = Cylinder { radius: 1.0, bottom: f32::NEG_INFINITY, top: f32::INFINITY, capped: false };
    assert_eq!(primitives[4].shape, Shape::Cylinder(infinite));
    assert_eq!(primitives[4].world_bounds().min.y, f32::NEG_INFINITY);
    assert_eq!(primitives[4].world_bounds().max.x, 1.0);
    // Below the apex alone: one cone, radius 1 at y = -1 to a point at the apex.
    assert_eq!(names(&scene)[5], "cone (line 15)");
    assert_bounds(&primitives[5], Vec3A::new(-1.0, -1.0, -1.0), Vec3A::new(1.0, 0.0, 1.0));
    assert_bounds(&primitives[6], Vec3A::new(-1.0, -1.0, 0.0), Vec3A::new(1.0, 1.0, 0.0));
}

#[test]
fn a_cone_through_its_apex_is_two_cones_and_its_pattern_stays_in_the_book_s_space() {
    let scene = scene(
        "\
- add: cone
  min: -1
  max: 2
  closed: true
  material:
    pattern:
      type: checkers
      colors: [[1, 1, 1], [0, 0, 0]]
- add: cone
  min: 0.5
  max: 2
",
    );
    assert_eq!(names(&scene), ["cone (line 8) (lower)", "cone (line 8) (upper)", "cone (line 16)"]);
    let primitives = scene.primitives();
    let lower = Cone { bottom_radius: 1.0, top_radius: 0.0, height: 1.0, capped: true };
    assert_eq!(primitives[0].shape, Shape::Cone(lower));
    assert_point(primitives[0].world_from_object().point(Vec3A::ZERO), Vec3A::new(0.0, -1.0, 0.0));
    assert_bounds(&primitives[0], Vec3A::new(-1.0, -1.0, -1.0), Vec3A::new(1.0, 0.0, 1.0));
    assert_eq!(
        primitives[1].shape,
        Shape::Cone(Cone { bottom_radius: 0.0, top_radius: 2.0, height: 2.0, capped: true })
    );
    assert_bounds(&primitives[1], Vec3A::new(-2.0, 0.0, -2.0), Vec3A::new(2.0, 2.0, 2.0));
    let upper_only = Cone { bottom_radius: 0.5, top_radius: 2.0, height: 1.5, capped: false };
    assert_eq!(primitives[2].shape, Shape::Cone(upper_only));
    assert_bounds(&primitives[2], Vec3A::new(-2.0, 0.5, -2.0), Vec3A::new(2.0, 2.0, 2.0));
    // floor(0.1) + floor(-0.5) + floor(0.1) is odd in the book's cone space: black, though
    // the lower cone's own space has y = 0.5 there.
    assert_eq!(color_at(&scene, 0, Vec3A::new(0.1, -0.5, 0.1)), Color::BLACK);
    assert_eq!(color_at(&scene, 0, Vec3A::new(0.1, -1.5, 0.1)), Color::WHITE);
    assert_eq!(color_at(&scene, 1, Vec3A::new(0.1, 0.5, 0.1)), Color::WHITE);
    assert_eq!(material_name(&scene, 0), material_name(&scene, 1));
}

#[test]
fn patterns_give_the_book_s_values() {
    let scene = scene(
        "\
- add: sphere
  material:
    pattern: { type: stripes, colors: [[1, 1, 1], [0, 0, 0]] }
- add: sphere
  transform: [[scale, 2, 2, 2]]
  material:
    pattern: { type: stripes, colors: [[1, 1, 1], [0, 0, 0]] }
- add: sphere
  material:
    pattern: { type: stripes, colors: [[1, 1, 1], [0, 0, 0]], transform: [[scale, 2, 2, 2]] }
- add: sphere
  transform: [[scale, 2, 2, 2]]
  material:
    pattern: { type: stripes, colors: [[1, 1, 1], [0, 0, 0]], transform: [[translate, 0.5, 0, 0]] }
- add: sphere
  material:
    pattern: { type: gradient, colors: [[1, 1, 1], [0, 0, 0]] }
- add: sphere
  material:
    pattern: { type: rings, colors: [[1, 1, 1], [0, 0, 0]] }
- add: sphere
  material:
    pattern: { type: checkers, colors: [[1, 1, 1], [0, 0, 0]] }
",
    );
    let (white, black) = (Color::WHITE, Color::BLACK);
    let at = |index, x, y, z| color_at(&scene, index, Vec3A::new(x, y, z));
    // Chapter 10: "A stripe pattern alternates in x", constant in y and z.
    for (x, expected) in [(0.0, white), (0.9, white), (1.0, black), (-0.1, black), (-1.0, black), (-1.1, white)] {
        assert_eq!(at(0, x, 0.0, 0.0), expected, "stripes at x = {x}");
    }
    assert_eq!((at(0, 0.0, 1.0, 0.0), at(0, 0.0, 0.0, 2.0)), (white, white));
    // "Stripes with an object transformation", "... a pattern transformation", "... both".
    assert_eq!(at(1, 1.5, 0.0, 0.0), white);
    assert_eq!(at(2, 1.5, 0.0, 0.0), white);
    assert_eq!(at(3, 2.5, 3.0, 3.5), white);
    // "A gradient linearly interpolates between colors".
    assert_eq!(at(4, 0.25, 0.0, 0.0), Color::gray(0.75));
    assert_eq!(at(4, 0.5, 0.0, 0.0), Color::gray(0.5));
    assert_eq!(at(4, 0.75, 0.0, 0.0), Color::gray(0.25));
    // "A ring should extend in both x and z".
    assert_eq!((at(5, 0.0, 0.0, 0.0), at(5, 1.0, 0.0, 0.0)), (white, black));
    assert_eq!((at(5, 0.0, 0.0, 1.0), at(5, 0.708, 0.0, 0.708)), (black, black));
    // "Checkers should repeat in x", "in y", "in z".
    for axis in [Vec3A::X, Vec3A::Y, Vec3A::Z] {
        assert_eq!(color_at(&scene, 6, Vec3A::ZERO), white);
        assert_eq!(color_at(&scene, 6, axis * 0.99), white);
        assert_eq!(color_at(&scene, 6, axis * 1.01), black);
    }
}

#[test]
fn obj_files_are_found_next_to_the_scene_and_smooth_where_they_have_normals() {
    let loaded = load_file(&data().join("obj.yml")).unwrap();
    assert_eq!(loaded.format, SceneFormat::RtcYaml);
    let scene = &loaded.built.scene;
    assert_eq!(names(scene), ["obj (line 10)", "obj (line 13)"]);
    let shading_normal = |index: usize, origin: Vec3A| {
        let primitive = &scene.primitives()[index];
        let ray = Ray::new(origin, Vec3A::Z);
        let candidate = primitive.intersect(&ray, f32::INFINITY).expect("the ray hits the triangle");
        primitive.surface_hit(&ray, &candidate, index as u32).shading_normal
    };
    // The file's vertex normal (0, 0.6, 0.8), and the flat triangle's own (0, 0, 1).
    let smooth = shading_normal(0, Vec3A::new(0.0, 0.0, -5.0));
    assert_relative_eq!(smooth.y.abs(), 0.6, epsilon = 1e-5);
    let flat = shading_normal(1, Vec3A::new(3.0, 0.0, -5.0));
    assert_relative_eq!(flat.y, 0.0, epsilon = 1e-6);
    assert_relative_eq!(flat.z.abs(), 1.0, epsilon = 1e-6);
}

macro_rules! case {
    ($name:ident, $report:expr) => {
        #[test]
        fn $name() {
            insta::assert_snapshot!(stringify!($name), $report);
        }
    };
}

/// A case with a valid camera first.
fn with_camera(name: &str, items: &str) -> String {
    report(name, &format!("{CAMERA}{items}"))
}

case!(yaml_syntax, report("yaml_syntax", "- add: camera\n  width: [64, 32\n"));
case!(
    unknown_key_with_suggestion,
    report(
        "unknown_key",
        "- add: camera\n  width: 40\n  height: 20\n  feild-of-view: 1.0\n  from: [0, 1.5, -5]\n  to: [0, 1, 0]\n  up: [0, 1, 0]\n"
    )
);
case!(
    unknown_define,
    with_camera(
        "unknown_define",
        "- define: blue-material\n  value:\n    color: [0, 0, 1]\n- add: sphere\n  material: blue-materal\n"
    )
);
case!(
    cyclic_extend,
    with_camera(
        "cyclic_extend",
        "- define: a\n  extend: b\n  value:\n    diffuse: 0.5\n- define: b\n  extend: a\n  value:\n    specular: 0.5\n"
    )
);
case!(extends_itself, with_camera("extends_itself", "- define: a\n  extend: a\n  value:\n    diffuse: 0.5\n"));
case!(
    used_before_defined,
    with_camera(
        "used_before_defined",
        "- add: sphere\n  material: red\n- define: red\n  value:\n    color: [1, 0, 0]\n"
    )
);
case!(missing_camera, report("missing_camera", "- add: sphere\n"));
case!(infinite_cone, with_camera("infinite_cone", "- add: cone\n  max: .inf\n"));
case!(
    unknown_transform_step,
    with_camera(
        "unknown_transform_step",
        "- add: sphere\n  transform:\n    - [translat, 1, 2, 3]\n    - [scale, 1, 2]\n"
    )
);
case!(key_of_another_shape, with_camera("key_of_another_shape", "- add: sphere\n  closed: true\n"));
case!(camera_in_a_group, with_camera("camera_in_a_group", "- add: group\n  children:\n    - add: camera\n"));
case!(
    unknown_pattern,
    with_camera(
        "unknown_pattern",
        "- add: plane\n  material:\n    pattern:\n      type: checker\n      colors: [[1, 1, 1], [0, 0, 0]]\n"
    )
);
case!(
    every_error_in_the_file,
    report(
        "every_error",
        "- add: sphre\n- add: cube\n  material:\n    colour: [1, 0, 0]\n- add: cylinder\n  min: 2\n  max: 1\n- add: light\n  at: [0, 1]\n  intensity: [1, 1, 1]\n"
    )
);
