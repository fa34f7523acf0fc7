//! The exact message of every kind of scene-file error (DESIGN.md: "every diagnostic has a
//! snapshot test"). Re-bless after an intended change with
//! `INSTA_UPDATE=always cargo test -p glint-scene --test diagnostics` and review the diff.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_scene::{LoadError, SceneFormat, SourceFile, load_str};

const CAMERA: &str = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n";

/// The report for a file that must fail to load.
fn report(name: &str, format: SceneFormat, text: &str) -> String {
    match load_str(SourceFile::new(name, text), format) {
        Ok(_) => panic!("{name} loaded, but it has an error"),
        Err(LoadError::Invalid(report)) => report.to_string(),
        Err(other) => panic!("{name}: {other}"),
    }
}

fn toml(name: &str, text: &str) -> String {
    report(&format!("{name}.toml"), SceneFormat::Toml, text)
}

/// A TOML case with a valid camera added at the end.
fn with_camera(name: &str, text: &str) -> String {
    toml(name, &format!("{text}\n{CAMERA}"))
}

macro_rules! case {
    ($name:ident, $report:expr) => {
        #[test]
        fn $name() {
            insta::assert_snapshot!(stringify!($name), $report);
        }
    };
}

case!(toml_syntax, toml("toml_syntax", "[camera\nposition = [0, 1, -5]\n"));
case!(unknown_section, with_camera("unknown_section", "[[lights]]\nposition = [0, 5, 0]\n"));
case!(unknown_key_with_suggestion, toml("unknown_key", "[camera]\npositon = [0, 1, -5]\nlook_at = [0, 1, 0]\n"));
case!(wrong_type, with_camera("wrong_type", "[render]\nwidth = \"800\"\n"));
case!(zero_size_image, with_camera("zero_size_image", "[render]\nwidth = 0\n"));
case!(huge_image, with_camera("huge_image", "[render]\nwidth = 100000\nheight = 100000\n"));
case!(huge_depth, with_camera("huge_depth", "[render]\nmax_depth = 1000000\n"));
case!(too_many_samples, with_camera("too_many_samples", "[render]\nsamples = 500\n"));
case!(unknown_tir_mode, with_camera("unknown_tir_mode", "[render]\ntir = \"reflct\"\n"));
case!(unknown_sampler, with_camera("unknown_sampler", "[render]\nsampler = \"sobl\"\n"));
case!(sampler_not_a_string, with_camera("sampler_not_a_string", "[render]\nsampler = 2\n"));
case!(
    json_unknown_sampler,
    report(
        "json_unknown_sampler.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0] },\n  \"render\": { \"sampler\": \"independant\" }\n}\n"
    )
);
case!(negative_radius, with_camera("negative_radius", "[[object]]\ntype = \"sphere\"\nradius = -1\n"));
case!(not_a_number, with_camera("not_a_number", "[[object]]\ntype = \"sphere\"\nradius = nan\n"));
case!(ior_below_one, with_camera("ior_below_one", "[materials.odd]\nior = 0.5\n"));
case!(unknown_medium, with_camera("unknown_medium", "[materials.gem]\nior = \"diamnod\"\n"));
case!(unknown_fresnel_mode, with_camera("unknown_fresnel_mode", "[materials.clear]\nfresnel = \"exakt\"\n"));
case!(
    two_absorption_curves,
    with_camera(
        "two_absorption_curves",
        "[materials.tinted]\npreset = \"glass\"\nattenuation_color = [0.5, 0.8, 0.9]\nfade_distance = 2\n"
    )
);
case!(
    fade_without_distance,
    with_camera("fade_without_distance", "[materials.tinted]\nfade_color = [0.2, 0.4, 0.9]\n")
);
case!(
    absorption_colour_above_one,
    with_camera("absorption_colour_above_one", "[materials.tinted]\nattenuation_color = [1.5, 0.8, 0.9]\n")
);
case!(dispersion_and_abbe, with_camera("dispersion_and_abbe", "[materials.fiery]\ndispersion = 0.4\nabbe = 55\n"));
case!(
    too_many_dispersion_samples,
    with_camera("too_many_dispersion_samples", "[materials.fiery]\ndispersion = 0.4\ndispersion_samples = 500\n")
);
case!(roughness_above_one, with_camera("roughness_above_one", "[materials.satin]\nreflective = 1\nroughness = 1.5\n"));
case!(
    negative_transmit_roughness,
    with_camera("negative_transmit_roughness", "[materials.frosted]\npreset = \"glass\"\ntransmit_roughness = -0.1\n")
);
case!(
    too_many_glossy_samples,
    with_camera("too_many_glossy_samples", "[materials.satin]\nreflect_roughness = 0.2\nglossy_samples = 5000\n")
);
case!(
    zero_glossy_samples,
    with_camera("zero_glossy_samples", "[materials.satin]\nroughness = 0.2\nglossy_samples = 0\n")
);
case!(
    misspelt_reflect_roughness,
    with_camera("misspelt_reflect_roughness", "[materials.satin]\nreflective = 1\nreflect_rougness = 0.2\n")
);
case!(
    json_roughness_not_a_number,
    report(
        "json_roughness_not_a_number.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0] },\n  \"materials\": { \"satin\": { \"roughness\": \"high\" } }\n}\n"
    )
);
case!(unknown_metal, with_camera("unknown_metal", "[materials.ring]\nmetal = \"gld\"\n"));
case!(
    metal_index_not_positive,
    with_camera("metal_index_not_positive", "[materials.odd]\nmetal = { n = [0.2, 0.5, 1.3], k = [3.4, 0, 1.9] }\n")
);
case!(unknown_material, with_camera("unknown_material", "[[object]]\ntype = \"sphere\"\nmaterial = \"glas\"\n"));
case!(unknown_preset, with_camera("unknown_preset", "[materials.clear]\npreset = \"glas\"\n"));
case!(
    extends_cycle,
    with_camera("extends_cycle", "[materials.a]\nextends = \"b\"\n\n[materials.b]\nextends = \"a\"\n")
);
case!(extends_unknown, with_camera("extends_unknown", "[materials.a]\nextends = \"glass\"\n"));
case!(
    preset_and_extends,
    with_camera("preset_and_extends", "[materials.a]\npreset = \"glass\"\nextends = \"b\"\n\n[materials.b]\n")
);
case!(missing_camera, toml("missing_camera", "[render]\nwidth = 64\n"));
case!(missing_required_key, toml("missing_required_key", "[camera]\nposition = [0, 1, -5]\n"));
case!(camera_looks_at_itself, toml("camera_looks_at_itself", "[camera]\nposition = [1, 1, 1]\nlook_at = [1, 1, 1]\n"));
case!(camera_is_a_number, toml("camera_is_a_number", "camera = 5\n"));

/// A `[camera]` with `lens` (its keys, one a line) after a valid position and look_at.
fn lens_camera(name: &str, lens: &str) -> String {
    toml(name, &format!("{CAMERA}{lens}"))
}

case!(negative_aperture, lens_camera("negative_aperture", "aperture = -0.1\n"));
case!(focus_distance_zero, lens_camera("focus_distance_zero", "aperture = 0.1\nfocus_distance = 0\n"));
case!(two_aperture_blades, lens_camera("two_aperture_blades", "aperture = 0.1\naperture_blades = 2\n"));
case!(too_many_aperture_blades, lens_camera("too_many_aperture_blades", "aperture = 0.1\naperture_blades = 40\n"));
case!(
    aperture_and_f_number,
    lens_camera("aperture_and_f_number", "aperture = 0.1\nf_number = 2.8\nfocal_length = 0.05\n")
);
case!(f_number_without_focal_length, lens_camera("f_number_without_focal_length", "f_number = 2.8\n"));
case!(
    focus_distance_and_focus_on,
    lens_camera("focus_distance_and_focus_on", "aperture = 0.1\nfocus_distance = 5\nfocus_on = [0, 1, 2]\n")
);
case!(focus_on_behind_the_camera, lens_camera("focus_on_behind_the_camera", "aperture = 0.1\nfocus_on = [0, 1, -8]\n"));
case!(
    aperture_rotation_without_blades,
    lens_camera("aperture_rotation_without_blades", "aperture = 0.1\naperture_rotation = 15\n")
);
case!(misspelt_aperture, lens_camera("misspelt_aperture", "apertrue = 0.1\n"));
case!(shutter_closes_before_it_opens, lens_camera("shutter_closes_before_it_opens", "shutter = [0.5, 0.25]\n"));
case!(shutter_not_finite, lens_camera("shutter_not_finite", "shutter = [0, inf]\n"));
case!(shutter_of_one_number, lens_camera("shutter_of_one_number", "shutter = 0.5\n"));
case!(shutter_of_three_numbers, lens_camera("shutter_of_three_numbers", "shutter = [0, 0.5, 1]\n"));
case!(shutter_too_far_from_its_frame, lens_camera("shutter_too_far_from_its_frame", "shutter = [0, 5000]\n"));
case!(
    json_negative_focus_distance,
    report(
        "json_negative_focus_distance.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0],\n    \"aperture\": 0.05, \"focus_distance\": -2 }\n}\n"
    )
);
case!(
    animation_focus_behind_the_camera,
    toml(
        "animation_focus_behind_the_camera",
        "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\naperture = 0.1\nfocus_on = [0, 1, -2]\n\n[animation]\nframes = 3\ncamera = [{ frame = 3, position = [0, 1, -1] }]\n"
    )
);
case!(bad_hex_colour, with_camera("bad_hex_colour", "[render]\nbackground = \"#12345\"\n"));
case!(negative_colour, with_camera("negative_colour", "[render]\nbackground = [0.5, -0.1, 0]\n"));
case!(vector_of_two, with_camera("vector_of_two", "[[light]]\nposition = [0, 5]\n"));
case!(unknown_shape, with_camera("unknown_shape", "[[object]]\ntype = \"cylnder\"\n"));
case!(key_of_another_shape, with_camera("key_of_another_shape", "[[object]]\ntype = \"plane\"\nradius = 2\n"));
case!(box_inside_out, with_camera("box_inside_out", "[[object]]\ntype = \"box\"\nmin = [0, 0, 0]\nmax = [1, -1, 1]\n"));
case!(
    degenerate_triangle,
    with_camera(
        "degenerate_triangle",
        "[[object]]\ntype = \"triangle\"\nvertices = [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\n"
    )
);
case!(
    transform_step_with_two_keys,
    with_camera("two_keys", "[[object]]\ntype = \"sphere\"\ntransform = [{ scale = 2, translate = [0, 1, 0] }]\n")
);
case!(
    unknown_transform_step,
    with_camera("unknown_step", "[[object]]\ntype = \"sphere\"\ntransform = [{ rotate_q = 3 }]\n")
);
case!(zero_scale, with_camera("zero_scale", "[[object]]\ntype = \"sphere\"\ntransform = [{ scale = [1, 0, 1] }]\n"));
case!(
    projective_matrix,
    with_camera(
        "projective_matrix",
        "[[object]]\ntype = \"sphere\"\ntransform = [{ matrix = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]] }]\n"
    )
);
case!(
    spot_cone_inside_out,
    with_camera(
        "spot_cone",
        "[[light]]\ntype = \"spot\"\nposition = [0, 5, 0]\nlook_at = [0, 0, 0]\ninner_angle = 40\nouter_angle = 20\n"
    )
);
case!(
    key_after_table_header,
    with_camera("key_after_table_header", "[[light]]\nposition = [0, 5, 0]\nobject = [{ type = \"sphere\" }]\n")
);
case!(
    every_error_in_the_file,
    toml(
        "every_error",
        "[render]\nwidth = -3\nsamples = 0\n\n[camera]\nposition = [0, 1]\nlook_at = [0, 0, 0]\nfov = 200\n\n\
         [[object]]\ntype = \"sphere\"\nradius = 0\nmaterial = \"mirorr\"\n\n[[light]]\ntype = \"spot\"\n"
    )
);
case!(json_syntax, report("json_syntax.json", SceneFormat::Json, "{\n  \"camera\": { \"position\": [0, 1, -5] \n}\n"));
case!(
    json_unknown_key,
    report(
        "json_unknown_key.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0], \"fvo\": 40 }\n}\n"
    )
);
case!(
    json_duplicate_material,
    report(
        "json_duplicate_material.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0] },\n  \"materials\": { \"a\": {}, \"a\": {} }\n}\n"
    )
);

const ANIMATED: &str = "[[object]]\ntype = \"sphere\"\nname = \"ball\"\n\n";
case!(
    animation_unknown_object,
    with_camera(
        "animation_unknown_object",
        &format!(
            "{ANIMATED}[animation]\nframes = 10\n\n[[animation.object]]\nname = \"bal\"\nkeys = [{{ frame = 1, translate = [0, 1, 0] }}]\n"
        )
    )
);
case!(
    animation_keys_out_of_order,
    with_camera(
        "animation_keys_out_of_order",
        &format!(
            "{ANIMATED}[animation]\nframes = 10\ncamera = [\n  {{ frame = 5, fov = 30 }},\n  {{ frame = 2, fov = 40 }},\n  {{ frame = 2, fov = 50 }},\n]\n"
        )
    )
);
case!(
    animation_frame_past_the_end,
    with_camera(
        "animation_frame_past_the_end",
        &format!(
            "{ANIMATED}[animation]\nframes = 10\n\n[[animation.object]]\nname = \"ball\"\nkeys = [{{ frame = 12, rotate_y = 90 }}]\n"
        )
    )
);
case!(
    animation_key_sets_nothing_and_unknown_key,
    with_camera(
        "animation_key_sets_nothing",
        &format!(
            "{ANIMATED}[animation]\nframes = 10\n\n[[animation.object]]\nname = \"ball\"\nkeys = [{{ frame = 1 }}, {{ frame = 2, rotate = 90 }}]\n"
        )
    )
);
case!(
    animation_scale_changes_sign,
    with_camera(
        "animation_scale_changes_sign",
        &format!(
            "{ANIMATED}[animation]\nframes = 10\n\n[[animation.object]]\nname = \"ball\"\nkeys = [{{ frame = 1, scale = 1 }}, {{ frame = 10, scale = [1, -1, 1] }}]\n"
        )
    )
);
case!(
    animation_camera_invalid_at_a_frame,
    with_camera(
        "animation_camera_invalid",
        "[animation]\nframes = 9\ncamera = [{ frame = 1, position = [0, 1, -5] }, { frame = 9, position = [0, 1, 5] }]\n"
    )
);
case!(animation_without_frames, with_camera("animation_without_frames", "[animation]\nframe = 10\n"));
case!(adaptive_threshold_out_of_range, with_camera("adaptive_threshold", "[render]\nsamples = 3\nadaptive = 4\n"));
case!(adaptive_threshold_not_a_number, with_camera("adaptive_kind", "[render]\nadaptive = \"yes\"\n"));
case!(noise_target_out_of_range, with_camera("noise_target_range", "[render]\nsamples = 8\nnoise_target = 0\n"));
case!(
    noise_target_with_adaptive,
    with_camera("noise_target_adaptive", "[render]\nadaptive = 0.1\nnoise_target = 0.01\n")
);
case!(
    rect_light_parallel_edges,
    with_camera("rect_parallel", "[[light]]\ntype = \"rect\"\nposition = [0, 5, 0]\nu = [2, 0, 0]\nv = [1, 0, 0]\n")
);
case!(
    unknown_light_type_suggests_rect,
    with_camera("rectangle", "[[light]]\ntype = \"rectangle\"\nposition = [0, 5, 0]\n")
);
case!(
    area_light_samples_out_of_range,
    with_camera(
        "area_samples",
        "[[light]]\ntype = \"sphere\"\nposition = [0, 5, 0]\nradius = 1\nsamples = 0\nadaptive = 9\n"
    )
);
case!(
    area_light_misspelled_key,
    with_camera(
        "area_misspelled",
        "[[light]]\ntype = \"rect\"\nposition = [0, 5, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\nsampels = 4\n"
    )
);
case!(
    disk_light_without_facing,
    with_camera("disk_facing", "[[light]]\ntype = \"disk\"\nposition = [0, 5, 0]\nradius = -1\njitter = 1\n")
);
case!(
    json_area_light_adaptive_not_a_level,
    report(
        "json_area.json",
        SceneFormat::Json,
        "{\n  \"camera\": { \"position\": [0, 1, -5], \"look_at\": [0, 1, 0] },\n  \"light\": [\n    { \"type\": \"disk\", \"position\": [0, 5, 0], \"radius\": 1,\n      \"normal\": [0, -1, 0], \"adaptive\": \"yes\" }\n  ]\n}\n"
    )
);
