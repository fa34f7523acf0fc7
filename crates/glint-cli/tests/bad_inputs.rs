//! Bad input, table-driven: scene files (TOML, JSON, The Ray Tracer Challenge's YAML),
//! meshes (OBJ, PLY) and command lines that must each be refused with a non-zero exit, a
//! message naming the file and the place, no panic, and no file written.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::Path;
use std::process::Command;

/// One bad input: the files it writes, the command run on them, and what the error must say.
struct Case {
    name: &'static str,
    files: &'static [(&'static str, &'static [u8])],
    arguments: &'static [&'static str],
    /// Substrings the message must contain: the file and the place, and the reason.
    says: &'static [&'static str],
}

const CAMERA: &str = "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n";

/// A TOML scene: the camera on lines 1-3, then `rest` from line 4.
macro_rules! toml_scene {
    ($rest:expr) => {
        concat!("[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n", $rest).as_bytes()
    };
}

/// A TOML scene on lines 1-3 and a mesh object (lines 4-6) reading `file`.
macro_rules! mesh_scene {
    ($file:expr) => {
        concat!(
            "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n[[object]]\ntype = \"mesh\"\nfile = \"",
            $file,
            "\"\n"
        )
        .as_bytes()
    };
}

/// A book YAML scene: the camera item on lines 1-7, then `rest` from line 8.
macro_rules! yaml_scene {
    ($rest:expr) => {
        concat!(
            "- add: camera\n  width: 10\n  height: 10\n  field-of-view: 1\n  from: [0, 0, -5]\n  to: [0, 0, 0]\n  up: [0, 1, 0]\n",
            $rest
        )
        .as_bytes()
    };
}

const RENDER_TOML: &[&str] = &["render", "scene.toml", "-o", "out.png"];
const RENDER_JSON: &[&str] = &["render", "scene.json", "-o", "out.png"];
const RENDER_YAML: &[&str] = &["render", "scene.yml", "-o", "out.png"];

const CASES: &[Case] = &[
    // TOML scenes.
    Case { name: "toml truncated", files: &[("scene.toml", b"[camera\nposition = [0,")], arguments: RENDER_TOML, says: &["scene.toml:1:8", "expected `]`"] },
    Case { name: "toml empty", files: &[("scene.toml", b"")], arguments: RENDER_TOML, says: &["scene.toml", "no camera"] },
    Case { name: "toml binary", files: &[("scene.toml", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe")], arguments: RENDER_TOML, says: &["scene.toml", "not a text file"] },
    Case { name: "toml wrong type", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nradius = \"big\"\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:10", "expected a number, found a string"] },
    Case { name: "toml nan", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nradius = nan\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:10", "finite"] },
    Case { name: "toml infinity", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\ncenter = [inf, 0, 0]\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:11", "finite"] },
    Case { name: "toml negative radius", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nradius = -1\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:10", "-1 is out of range"] },
    Case { name: "toml zero radius", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nradius = 0\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:10", "0 is out of range"] },
    Case { name: "toml zero-area triangle", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"triangle\"\nvertices = [[0,0,0],[1,1,1],[2,2,2]]\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:12", "no area"] },
    Case { name: "toml huge image", files: &[("scene.toml", toml_scene!("[render]\nwidth = 100000\nheight = 100000\n"))], arguments: RENDER_TOML, says: &["scene.toml:5:9", "100000 is out of range"] },
    Case { name: "toml recursion depth", files: &[("scene.toml", toml_scene!("[render]\nmax_depth = 1000000\n"))], arguments: RENDER_TOML, says: &["scene.toml:5:13", "between 0 and 64"] },
    Case { name: "toml zero samples", files: &[("scene.toml", toml_scene!("[render]\nsamples = 0\n"))], arguments: RENDER_TOML, says: &["scene.toml:5:11", "0 is out of range"] },
    Case { name: "toml unknown preset", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nmaterial = \"glas\"\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:12", "unknown material `glas`", "glass"] },
    Case { name: "toml unknown key", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nradious = 1\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:1", "unknown key `radious`", "radius"] },
    Case { name: "toml unknown shape", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"spere\"\n"))], arguments: RENDER_TOML, says: &["scene.toml:5:8", "unknown value `spere`", "sphere"] },
    Case { name: "toml cyclic extends", files: &[("scene.toml", toml_scene!("[materials.a]\nextends = \"b\"\n[materials.b]\nextends = \"a\"\n"))], arguments: RENDER_TOML, says: &["scene.toml:5:11", "extends itself"] },
    Case { name: "toml duplicate key", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\ntype = \"box\"\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:1", "duplicate key"] },
    Case { name: "toml camera at its target", files: &[("scene.toml", b"[camera]\nposition = [0, 1, 0]\nlook_at = [0, 1, 0]\n")], arguments: RENDER_TOML, says: &["scene.toml:1:1", "looks at its own position"] },
    Case { name: "toml field of view", files: &[("scene.toml", toml_scene!("fov = 180\n"))], arguments: RENDER_TOML, says: &["scene.toml:4:7", "180 is out of range"] },
    Case { name: "toml singular transform", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\ntransform = [{ scale = [1, 0, 1] }]\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:24", "singular"] },
    Case { name: "toml zero ior", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"sphere\"\nmaterial = { ior = 0 }\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:20", "0 is out of range"] },
    Case { name: "toml three checker colours", files: &[("scene.toml", toml_scene!("[[object]]\ntype = \"plane\"\nmaterial = { color = { pattern = \"checker\", colors = [[1,1,1],[0,0,0],[1,0,0]] } }\n"))], arguments: RENDER_TOML, says: &["scene.toml:6:54", "exactly two colours"] },
    Case { name: "toml mesh does not exist", files: &[("scene.toml", mesh_scene!("nowhere.obj"))], arguments: RENDER_TOML, says: &["scene.toml:6:8", "nowhere.obj", "No such file"] },
    Case { name: "toml mesh is a directory", files: &[("scene.toml", mesh_scene!("meshes")), ("meshes/keep", b"")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "directory"] },
    Case { name: "toml mesh of unknown kind", files: &[("scene.toml", mesh_scene!("model.stl")), ("model.stl", b"solid x\nendsolid x\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "model.stl", "use .obj or .ply"] },
    // JSON scenes.
    Case { name: "json truncated", files: &[("scene.json", b"{\"camera\": {\"position\": [0, 1")], arguments: RENDER_JSON, says: &["scene.json:1:25", "unterminated array"] },
    Case { name: "json wrong type", files: &[("scene.json", b"{\"camera\": {\"position\": \"here\", \"look_at\": [0, 0, 0]}}")], arguments: RENDER_JSON, says: &["scene.json:1:25", "found a string"] },
    Case { name: "json overflowing number", files: &[("scene.json", b"{\"camera\": {\"position\": [1e999, 0, 0], \"look_at\": [0, 0, 0]}}")], arguments: RENDER_JSON, says: &["scene.json:1:26", "finite"] },
    Case { name: "json trailing garbage", files: &[("scene.json", b"{\"camera\": {\"position\": [0, 0, -5], \"look_at\": [0, 0, 0]}} }")], arguments: RENDER_JSON, says: &["scene.json:1:60", "more than one JSON value"] },
    Case { name: "json array at top", files: &[("scene.json", b"[1, 2, 3]")], arguments: RENDER_JSON, says: &["scene.json:1:1", "must be a table"] },
    // The Ray Tracer Challenge's YAML.
    Case { name: "yaml truncated", files: &[("scene.yml", b"- add: camera\n  width: [10,")], arguments: RENDER_YAML, says: &["scene.yml:2:10", "unclosed bracket"] },
    Case { name: "yaml wrong type", files: &[("scene.yml", b"- add: camera\n  width: ten\n  height: 10\n  field-of-view: 1\n  from: [0, 0, -5]\n  to: [0, 0, 0]\n  up: [0, 1, 0]\n")], arguments: RENDER_YAML, says: &["scene.yml:2:10", "expected an integer"] },
    Case { name: "yaml nan", files: &[("scene.yml", yaml_scene!("- add: light\n  at: [.nan, 10, -10]\n  intensity: [1, 1, 1]\n"))], arguments: RENDER_YAML, says: &["scene.yml:9:8", "finite"] },
    Case { name: "yaml huge image", files: &[("scene.yml", b"- add: camera\n  width: 100000\n  height: 100000\n  field-of-view: 1\n  from: [0, 0, -5]\n  to: [0, 0, 0]\n  up: [0, 1, 0]\n")], arguments: RENDER_YAML, says: &["scene.yml:2:10", "100000 is out of range"] },
    Case { name: "yaml singular scale", files: &[("scene.yml", yaml_scene!("- add: sphere\n  transform:\n    - [scale, 0, 1, 1]\n"))], arguments: RENDER_YAML, says: &["scene.yml:10:7", "singular"] },
    Case { name: "yaml unknown define", files: &[("scene.yml", yaml_scene!("- add: sphere\n  material: glasss\n"))], arguments: RENDER_YAML, says: &["scene.yml:9:13", "unknown define `glasss`"] },
    Case { name: "yaml cyclic extend", files: &[("scene.yml", yaml_scene!("- define: a\n  extend: b\n  value: {}\n- define: b\n  extend: a\n  value: {}\n"))], arguments: RENDER_YAML, says: &["scene.yml:12:11", "leads back"] },
    Case { name: "yaml obj missing", files: &[("scene.yml", yaml_scene!("- add: obj\n  file: teapot.obj\n"))], arguments: RENDER_YAML, says: &["scene.yml:9:9", "teapot.obj", "No such file"] },
    Case { name: "yaml tab indentation", files: &[("scene.yml", b"- add: camera\n\twidth: 10\n")], arguments: RENDER_YAML, says: &["scene.yml:2:1", "tab"] },
    Case { name: "yaml unknown item", files: &[("scene.yml", yaml_scene!("- add: teapot\n"))], arguments: RENDER_YAML, says: &["scene.yml:8:8", "unknown value `teapot`"] },
    Case { name: "yaml infinite cone", files: &[("scene.yml", yaml_scene!("- add: cone\n"))], arguments: RENDER_YAML, says: &["scene.yml:8:8", "give min and max"] },
    Case { name: "yaml no camera", files: &[("scene.yml", b"- add: sphere\n")], arguments: RENDER_YAML, says: &["scene.yml", "no camera"] },
    // OBJ meshes.
    Case { name: "obj index out of range", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 4", "vertex 9, but 3 are defined"] },
    Case { name: "obj index zero", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 4", "OBJ counts from 1"] },
    Case { name: "obj nan vertex", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 1", "needs 3 finite numbers"] },
    Case { name: "obj short vertex", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 1", "needs 3 numbers"] },
    Case { name: "obj only degenerate faces", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj", "no triangles with area"] },
    Case { name: "obj no faces", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0 0\nv 1 0 0\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj", "no triangles with area"] },
    Case { name: "obj binary", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"\x00\x01\x02\xff\xfe\xfd\x80\x81")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 1", "not valid UTF-8"] },
    Case { name: "obj bad number", files: &[("scene.toml", mesh_scene!("bad.obj")), ("bad.obj", b"v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.obj`, line 2", "needs 3 numbers"] },
    // PLY meshes.
    Case { name: "ply claims 2^31 vertices", files: &[("scene.toml", mesh_scene!("big.ply")), ("big.ply", b"ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "big.ply", "declares 2147483648 entries"] },
    Case { name: "ply face list claims 2^31 entries", files: &[("scene.toml", mesh_scene!("big.ply")), ("big.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\xff\xff\xff\x7f\x00\x00\x00\x00")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "big.ply`, line 13"] },
    Case { name: "ply truncated binary body", files: &[("scene.toml", mesh_scene!("cut.ply")), ("cut.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n\x00\x00\x00\x00\x00\x00")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "cut.ply`, line 8", "end of file"] },
    Case { name: "ply unknown format", files: &[("scene.toml", mesh_scene!("odd.ply")), ("odd.ply", b"ply\nformat binary_middle_endian 1.0\nelement vertex 0\nend_header\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "odd.ply`, line 2", "binary_middle_endian"] },
    Case { name: "ply index out of range", files: &[("scene.toml", mesh_scene!("bad.ply")), ("bad.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.ply", "vertex 7, but there are only 3"] },
    Case { name: "ply no end_header", files: &[("scene.toml", mesh_scene!("bad.ply")), ("bad.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.ply", "end_header"] },
    Case { name: "ply not a ply", files: &[("scene.toml", mesh_scene!("bad.ply")), ("bad.ply", b"solid cube\nfacet normal 0 0 1\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.ply`, line 1", "magic number"] },
    Case { name: "ply nan vertex", files: &[("scene.toml", mesh_scene!("bad.ply")), ("bad.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.ply`, line 10", "nan 0 0"] },
    Case { name: "ply negative index", files: &[("scene.toml", mesh_scene!("bad.ply")), ("bad.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -2\n")], arguments: RENDER_TOML, says: &["scene.toml:6:8", "bad.ply", "face 0", "negative", "[0, 1, -2]"] },
    // The command line.
    Case { name: "scene does not exist", files: &[], arguments: &["render", "missing.toml", "-o", "out.png"], says: &["missing.toml", "No such file"] },
    Case { name: "scene is a directory", files: &[("folder/keep", b"")], arguments: &["render", "folder", "-o", "out.png"], says: &["`folder`", "it is a directory"] },
    Case { name: "width zero", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-W", "0", "-o", "out.png"], says: &["0x600 has no pixels"] },
    Case { name: "width huge", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-W", "100000", "-H", "100000", "-o", "out.png"], says: &["100000x100000", "limit of 16384"] },
    Case { name: "samples zero", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-s", "0", "-o", "out.png"], says: &["samples per axis must be at least 1"] },
    Case { name: "depth a million", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-d", "1000000", "-o", "out.png"], says: &["max depth 1000000", "limit of 64"] },
    Case { name: "min weight two", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "--min-weight", "2", "-o", "out.png"], says: &["minimum ray weight", "not 2"] },
    Case { name: "threads zero", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "--threads", "0", "-o", "out.png"], says: &["--threads must be at least 1"] },
    Case { name: "unknown image format", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-o", "out.jpg"], says: &["out.jpg", "use a .png, .exr or .ppm name"] },
    Case { name: "output folder missing", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["render", "scene.toml", "-o", "no/such/folder/out.png"], says: &["no/such/folder/out.png", "the folder `no/such/folder` does not exist"] },
    Case { name: "explain pixel outside", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["explain", "scene.toml", "--pixel", "5000,1", "-o", "out.txt"], says: &["pixel (5000, 1) is outside the 800x600 image"] },
    Case { name: "explain bad pixel", files: &[("scene.toml", CAMERA.as_bytes())], arguments: &["explain", "scene.toml", "--pixel", "a,b", "-o", "out.txt"], says: &["--pixel <X,Y>", "`a` is not a pixel coordinate"] },
];

fn write_files(directory: &Path, files: &[(&str, &[u8])]) {
    for (name, bytes) in files {
        let path = directory.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
}

/// Every file under `directory`, relative, sorted.
fn listing(directory: &Path) -> Vec<String> {
    let mut found = Vec::new();
    let mut pending = vec![directory.to_path_buf()];
    while let Some(folder) = pending.pop() {
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else {
                found.push(path.strip_prefix(directory).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    found.sort();
    found
}

#[test]
fn every_bad_input_is_refused_with_its_place_and_writes_nothing() {
    assert!(CASES.len() >= 60, "the issue asks for at least 60 cases, there are {}", CASES.len());
    let mut failures = Vec::new();
    for case in CASES {
        let dir = tempfile::tempdir().unwrap();
        write_files(dir.path(), case.files);
        let before = listing(dir.path());
        let output =
            Command::new(env!("CARGO_BIN_EXE_glint")).args(case.arguments).current_dir(dir.path()).output().unwrap();
        let message = String::from_utf8_lossy(&output.stderr).into_owned();
        let mut problems = Vec::new();
        if output.status.success() || output.status.code().is_none() {
            problems.push(format!("exit status {:?}", output.status));
        }
        if message.contains("panicked") || message.contains("RUST_BACKTRACE") {
            problems.push("it panicked".to_string());
        }
        if message.contains("ParseError {") || message.contains("ExpectedSet") {
            problems.push("the message shows a parser's internal state".to_string());
        }
        for expected in case.says {
            if !message.contains(expected) {
                problems.push(format!("the message lacks `{expected}`"));
            }
        }
        let after = listing(dir.path());
        if after != before {
            problems.push(format!("files changed: {before:?} -> {after:?}"));
        }
        if !problems.is_empty() {
            failures.push(format!("{}: {}\n{}", case.name, problems.join("; "), message.trim_end()));
        }
    }
    assert!(failures.is_empty(), "{} of {} cases failed:\n\n{}", failures.len(), CASES.len(), failures.join("\n\n"));
}

/// The memory check refuses a render whose images exceed what the machine has: 16384 x 16384
/// with layers needs 88 GiB. Skipped on a machine with that much memory free.
#[test]
fn a_render_beyond_the_machine_s_memory_is_refused_before_it_starts() {
    let available_gib = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| text.lines().find(|line| line.starts_with("MemAvailable:")).map(str::to_string))
        .and_then(|line| line.split_whitespace().nth(1)?.parse::<u64>().ok())
        .map(|kibibytes| kibibytes >> 20);
    if available_gib.is_none_or(|gib| gib >= 80) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scene.toml"), CAMERA).unwrap();
    let arguments = ["render", "scene.toml", "-W", "16384", "-H", "16384", "--layers", "-o", "out.png"];
    let output = Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(dir.path()).output().unwrap();
    let message = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{message}");
    assert!(message.contains("16384x16384 render with layers needs 88.0 GiB"), "{message}");
    assert!(message.contains("GiB is available"), "the available memory is named: {message}");
    assert_eq!(listing(dir.path()), ["scene.toml"]);
}
