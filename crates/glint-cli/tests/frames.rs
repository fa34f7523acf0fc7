//! `glint render --frames`: an animation's frames written one by one, frames on disk
//! skipped, and the mistakes it refuses before rendering anything. (`--dask` hands the work
//! to Python; crates/glint-py/tests/test_dask.py tests it with Python and Dask.)

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::Path;
use std::process::{Command, Output};

const ANIMATED: &str = r#"
[render]
width = 12
height = 8

[camera]
position = [0, 1, -5]
look_at = [0, 1, 0]

[[light]]
type = "point"
position = [-3, 5, -4]

[[object]]
type = "sphere"
name = "ball"
center = [0, 1, 0]

[animation]
frames = 4

[[animation.object]]
name = "ball"
keys = [{ frame = 1, translate = [-1, 0, 0] }, { frame = 4, translate = [1, 0, 0] }]
"#;

fn glint(directory: &Path, arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint")).args(arguments).current_dir(directory).output().unwrap()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn scene_in(directory: &Path) {
    std::fs::write(directory.join("anim.toml"), ANIMATED).unwrap();
}

#[test]
fn frames_are_written_with_their_numbers_and_a_rerun_skips_those_on_disk() {
    let dir = tempfile::tempdir().unwrap();
    scene_in(dir.path());
    std::fs::create_dir(dir.path().join("out")).unwrap();
    let output = glint(dir.path(), &["render", "anim.toml", "--frames", "2-4", "-o", "out/frame-####.png"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stderr(&output).contains("wrote out/frame-0002.png (frame 2 of 2-4"), "{}", stderr(&output));
    let names = |dir: &Path| {
        let mut names: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        names.sort();
        names
    };
    assert_eq!(names(&dir.path().join("out")), ["frame-0002.png", "frame-0003.png", "frame-0004.png"]);
    let third = std::fs::read(dir.path().join("out/frame-0003.png")).unwrap();
    assert_ne!(third, std::fs::read(dir.path().join("out/frame-0004.png")).unwrap(), "the ball moves");

    std::fs::remove_file(dir.path().join("out/frame-0003.png")).unwrap();
    std::fs::write(dir.path().join("out/frame-0004.png"), b"kept").unwrap();
    let again = glint(dir.path(), &["render", "anim.toml", "--frames", "2-4", "-o", "out/frame-####.png"]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert!(stderr(&again).contains("2 frames were on disk already and were skipped"), "{}", stderr(&again));
    assert_eq!(std::fs::read(dir.path().join("out/frame-0003.png")).unwrap(), third, "the same frame again");
    assert_eq!(std::fs::read(dir.path().join("out/frame-0004.png")).unwrap(), b"kept");
}

#[test]
fn a_frame_is_the_scene_at_that_frame() {
    let dir = tempfile::tempdir().unwrap();
    scene_in(dir.path());
    let framed = glint(dir.path(), &["render", "anim.toml", "--frames", "1", "-o", "f#.exr", "-q"]);
    assert!(framed.status.success(), "{}", stderr(&framed));
    let still = glint(dir.path(), &["render", "anim.toml", "-o", "still.exr", "-q"]);
    assert!(still.status.success(), "{}", stderr(&still));
    assert_eq!(std::fs::read(dir.path().join("f1.exr")).unwrap(), std::fs::read(dir.path().join("still.exr")).unwrap());
    // On a pool of its own (`-t`), which renders and writes every frame, the same bytes.
    let pooled = glint(dir.path(), &["render", "anim.toml", "--frames", "1", "-t", "3", "-o", "t#.exr", "-q"]);
    assert!(pooled.status.success(), "{}", stderr(&pooled));
    assert_eq!(std::fs::read(dir.path().join("t1.exr")).unwrap(), std::fs::read(dir.path().join("f1.exr")).unwrap());
}

#[test]
fn mistakes_are_refused_before_any_frame_is_rendered() {
    let dir = tempfile::tempdir().unwrap();
    scene_in(dir.path());
    std::fs::write(dir.path().join("still.toml"), "[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n").unwrap();
    let cases: [(&[&str], &str); 7] = [
        (&["render", "anim.toml", "--frames", "1-3", "-o", "out.png"], "put #### where the frame number goes"),
        (&["render", "anim.toml", "--frames", "3-9", "-o", "f-#.png"], "--frames 3-9: the scene has frames 1 to 4"),
        (&["render", "still.toml", "--frames", "1-2"], "`still.toml` has no [animation]"),
        (&["render", "anim.toml", "--frames", "1-2", "-o", "no/f-#.png"], "the folder `no` does not exist"),
        (&["render", "anim.toml", "--frames", "4-2"], "the first frame comes before the last"),
        (&["render", "anim.toml", "--frames", "1-2", "--layers"], "--frames cannot be used with"),
        (&["render", "anim.toml", "--frames", "1-2", "-t", "0"], "--threads must be at least 1"),
    ];
    for (arguments, message) in cases {
        let output = glint(dir.path(), arguments);
        assert_eq!(output.status.code(), Some(2), "{arguments:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(message), "{arguments:?}: {}", stderr(&output));
    }
    let files: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(files.len(), 2, "nothing was written: {files:?}");
}

#[test]
fn dask_without_python_says_what_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    scene_in(dir.path());
    let output = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["render", "anim.toml", "--dask", "local"])
        .env("GLINT_PYTHON", dir.path().join("no-such-python"))
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("--dask runs Python's glint module, but"), "{}", stderr(&output));
}
