//! Inputs the fuzzers (fuzz/, docs/reliability.md "Fuzzing") found or were aimed at, each
//! minimised and kept here: every one must fail with a clear error that has a place, fast
//! and without a large allocation.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

use glint_io::mesh::{MeshLoadError, load_mesh, parse_obj, parse_ply};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz").join(name)
}

/// The file's load error, which must be a parse error with a place; returns its message.
fn parse_error(name: &str) -> String {
    match load_mesh(&data(name)) {
        Ok(_) => panic!("{name} loaded, but it is broken"),
        Err(MeshLoadError::Parse { place: Some(place), message, .. }) => format!("{place}: {message}"),
        Err(other) => panic!("{name}: expected a parse error with a place, got {other}"),
    }
}

#[test]
fn a_ply_header_count_larger_than_the_file_is_refused_before_reading() {
    // `element vertex 2147483648` in a 128-byte file: reading it would allocate and loop
    // two billion times.
    let message = parse_error("ply-huge-vertex-count.ply");
    assert!(message.starts_with("header: element `vertex` declares 2147483648 entries"), "{message}");
    let message = parse_error("ply-ascii-huge-face-count.ply");
    assert!(message.contains("element `face` declares 1000000000000 entries"), "{message}");
}

#[test]
fn a_ply_element_without_properties_cannot_claim_billions_of_records() {
    // Its records take no bytes in binary, so the file's size alone does not bound them.
    let message = parse_error("ply-empty-records.ply");
    assert!(message.contains("element `nothing` declares 4000000000 entries"), "{message}");
}

#[test]
fn parse_ply_reports_the_same_error_in_memory() {
    let bytes = std::fs::read(data("ply-huge-vertex-count.ply")).unwrap();
    let error = parse_ply(&bytes).unwrap_err();
    assert_eq!(error.place.as_deref(), Some("header"));
}

/// A fuzzer input for `mesh_obj`: the OBJ, a line `#mtl`, then the MTL (fuzz/fuzz_targets/mesh_obj.rs).
fn split_obj_input(bytes: &[u8]) -> (&[u8], Vec<u8>) {
    const SEPARATOR: &[u8] = b"\n#mtl\n";
    match bytes.windows(SEPARATOR.len()).position(|window| window == SEPARATOR) {
        Some(at) => (&bytes[..at], bytes[at + SEPARATOR.len()..].to_vec()),
        None => (bytes, Vec::new()),
    }
}

#[test]
fn an_mtl_colour_with_fewer_than_three_values_is_a_broken_mtl_not_a_panic() {
    // tobj 4.0.5 panicked on `Kd` alone. A broken MTL leaves the mesh usable with default
    // materials (as a missing one does), so the mesh loads, without the file's materials.
    let loaded = load_mesh(&data("obj-short-kd.obj")).unwrap();
    assert_eq!(loaded.data.triangles.len(), 1);
    assert!(loaded.materials.is_empty());
    // The fuzzer's input minimised by `cargo fuzz tmin` (104 bytes to 14: `mtllib`, then an
    // MTL of `Ka` alone), through the in-memory entry point: no mesh, no materials, no panic.
    let bytes = std::fs::read(data("obj-short-colour-fuzzer.bin")).unwrap();
    let (obj, mtl) = split_obj_input(&bytes);
    let loaded = parse_obj(obj, |_| Some(mtl.clone())).unwrap();
    assert!(loaded.data.triangles.is_empty() && loaded.materials.is_empty());
}

#[test]
fn a_face_index_far_out_of_range_is_an_error_with_its_line_not_an_overflow() {
    // tobj 4.0.5 computes `vt * 2 + 1` on the texture index before checking it, which
    // overflows for `3/-42` with two texture coordinates (found by the `mesh_obj` fuzzer's
    // second run); glint checks every face corner first.
    let bytes = std::fs::read(data("obj-index-overflow-fuzzer.bin")).unwrap();
    let (obj, mtl) = split_obj_input(&bytes);
    let error = parse_obj(obj, |_| Some(mtl.clone())).unwrap_err();
    assert!(error.message.contains("face corner `3/-42`"), "{error:?}");
    assert!(error.place.as_deref().is_some_and(|place| place.starts_with("line ")), "{error:?}");
}
