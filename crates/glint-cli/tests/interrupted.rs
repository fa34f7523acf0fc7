//! Long renders never lose work (issue 7): SIGINT and SIGTERM write the finished tiles and
//! exit with the signal's status, a checkpoint resumes to the uninterrupted image bit for
//! bit, and a full disk fails cleanly without leaving a file behind.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

fn whitted() -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/whitted.toml");
    path.canonicalize().unwrap().to_string_lossy().into_owned()
}

/// `glint render whitted.toml ARGUMENTS`, started in `directory` with its output captured.
fn start_render(directory: &Path, arguments: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_glint"))
        .arg("render")
        .arg(whitted())
        .args(arguments)
        .current_dir(directory)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn send(child: &Child, signal: &str) {
    let status = Command::new("kill").arg(format!("-{signal}")).arg(child.id().to_string()).status().unwrap();
    assert!(status.success(), "kill -{signal}");
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Waits until `path` exists: the render has started and saved its first checkpoint.
fn wait_for(path: &Path) {
    let start = Instant::now();
    while !path.exists() {
        assert!(start.elapsed() < Duration::from_secs(60), "no checkpoint {} appeared", path.display());
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// 1920x1080 with 3 x 3 samples: seconds of a debug build, so a signal after a moment always
/// arrives mid-render. 120 x 68 tiles of 16 pixels.
const FULL_HD: [&str; 4] = ["-W", "1920", "-H", "1080"];

#[test]
fn sigint_writes_the_finished_tiles_hatches_the_rest_and_exits_130() {
    let dir = tempfile::tempdir().unwrap();
    let child = start_render(dir.path(), &[&FULL_HD[..], &["-o", "partial.png"]].concat());
    std::thread::sleep(Duration::from_millis(300));
    send(&child, "INT");
    let output = child.wait_with_output().unwrap();
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(130), "{message}");
    assert!(message.contains("SIGINT") && message.contains("partial image"), "{message}");
    assert!(message.contains("of 8160 tiles finished") && message.contains("hatched"), "{message}");
    let image = glint_io::read_png(&dir.path().join("partial.png")).unwrap();
    assert_eq!((image.width, image.height), (1920, 1080));
    // The last tile is rendered last; its stripes run where (x + y) % 8 < 2, in sRGB code 63.
    let pixel = |x: u32, y: u32| image.pixels[(y * image.width + x) as usize];
    assert_eq!(pixel(1912, 1072), [63, 63, 63]);
    assert_eq!(pixel(1915, 1072), [0, 0, 0]);
    // The first tile is finished: the scene's sky, not black or stripes.
    assert_ne!(pixel(0, 0), [0, 0, 0]);
    assert_ne!(pixel(0, 0), [63, 63, 63]);
}

#[test]
fn sigterm_writes_a_partial_exr_with_black_tiles_and_exits_143() {
    let dir = tempfile::tempdir().unwrap();
    let child = start_render(dir.path(), &[&FULL_HD[..], &["-o", "partial.exr"]].concat());
    std::thread::sleep(Duration::from_millis(300));
    send(&child, "TERM");
    let output = child.wait_with_output().unwrap();
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(143), "{message}");
    assert!(message.contains("SIGTERM") && message.contains("partial image"), "{message}");
    assert!(message.contains("left black"), "{message}");
    let image = exr::prelude::read_all_flat_layers_from_file(dir.path().join("partial.exr")).unwrap();
    assert_eq!(image.layer_data[0].size.width(), 1920);
    assert!(!files(dir.path()).iter().any(|name| name.ends_with(".tmp")), "{:?}", files(dir.path()));
}

#[test]
fn a_killed_render_resumed_from_its_checkpoint_matches_an_uninterrupted_one_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let size = ["-W", "480", "-H", "360"];
    let checkpoint = dir.path().join("whitted.checkpoint");
    let child = start_render(
        dir.path(),
        &[&size[..], &["-o", "resumed.exr", "--checkpoint", "whitted.checkpoint", "--checkpoint-every", "0.05"]]
            .concat(),
    );
    wait_for(&checkpoint);
    send(&child, "INT");
    let output = child.wait_with_output().unwrap();
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(130), "the render ended before the signal: {message}");
    assert!(message.contains("--resume whitted.checkpoint"), "{message}");

    // Another size is another render: refused, naming what differs, and nothing is lost.
    let refused =
        start_render(dir.path(), &["-W", "481", "-H", "360", "-o", "resumed.exr", "--resume", "whitted.checkpoint"])
            .wait_with_output()
            .unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert!(stderr(&refused).contains("width: was 480, is 481"), "{}", stderr(&refused));
    assert!(checkpoint.exists());

    let resumed =
        start_render(dir.path(), &[&size[..], &["-o", "resumed.exr", "--resume", "whitted.checkpoint"]].concat())
            .wait_with_output()
            .unwrap();
    assert!(resumed.status.success(), "{}", stderr(&resumed));
    assert!(stderr(&resumed).contains("came from the checkpoint"), "{}", stderr(&resumed));
    assert!(!checkpoint.exists(), "a finished render removes its checkpoint");

    let whole = start_render(dir.path(), &[&size[..], &["-o", "whole.exr"]].concat()).wait_with_output().unwrap();
    assert!(whole.status.success(), "{}", stderr(&whole));
    let resumed_bytes = std::fs::read(dir.path().join("resumed.exr")).unwrap();
    let whole_bytes = std::fs::read(dir.path().join("whole.exr")).unwrap();
    assert!(resumed_bytes == whole_bytes, "the resumed EXR differs from the uninterrupted one");
}

#[test]
fn a_checkpoint_of_a_scene_whose_mesh_was_edited_is_refused_naming_the_mesh() {
    let dir = tempfile::tempdir().unwrap();
    let examples = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    std::fs::copy(examples.join("diamond.toml"), dir.path().join("diamond.toml")).unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    let mesh = dir.path().join("meshes/brilliant.obj");
    std::fs::copy(examples.join("meshes/brilliant.obj"), &mesh).unwrap();
    let render = |arguments: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_glint"))
            .args(["render", "diamond.toml", "-o", "diamond.exr"])
            .args(arguments)
            .current_dir(dir.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let child = render(&[&FULL_HD[..], &["--checkpoint", "diamond.checkpoint", "--checkpoint-every", "0.05"]].concat());
    wait_for(&dir.path().join("diamond.checkpoint"));
    send(&child, "INT");
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(130), "the render ended before the signal: {}", stderr(&output));

    // The same scene file, the same options; one comment more in the mesh.
    let mut text = std::fs::read_to_string(&mesh).unwrap();
    text.push_str("# edited\n");
    std::fs::write(&mesh, text).unwrap();
    let refused = render(&[&FULL_HD[..], &["--resume", "diamond.checkpoint"]].concat()).wait_with_output().unwrap();
    let message = stderr(&refused);
    assert_eq!(refused.status.code(), Some(2), "{message}");
    assert!(message.contains("the content of `./meshes/brilliant.obj`: was "), "{message}");
    assert!(!message.contains("the scene file's content"), "{message}");
    assert!(dir.path().join("diamond.checkpoint").exists(), "a refused checkpoint is kept");
}

#[test]
fn a_write_past_the_file_size_limit_fails_cleanly_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    // SIGXFSZ is ignored (an ignored signal stays ignored across exec), so the write returns
    // EFBIG instead of killing glint; `ulimit -f 1` allows 512 or 1024 bytes, less than the PNG.
    let output = Command::new("sh")
        .arg("-c")
        .arg("trap '' XFSZ; ulimit -f 1; exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_glint"))
        .args(["render", &whitted(), "-W", "160", "-H", "120", "-s", "1", "-o", "out.png"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{message}");
    assert!(message.contains("glint: error: cannot write `out.png`"), "{message}");
    assert!(message.contains("file-size limit") && message.contains("nothing was written"), "{message}");
    assert!(files(dir.path()).is_empty(), "left behind: {:?}", files(dir.path()));
}

fn files(directory: &Path) -> Vec<String> {
    std::fs::read_dir(directory)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}
