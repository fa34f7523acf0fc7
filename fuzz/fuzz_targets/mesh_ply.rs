//! Any bytes as a PLY file (ascii or binary) must load or fail with an error, never crash.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    // What the scene builder does next: validate the indices and build the mesh's BVH
    // (small inputs, so this stays fast).
    if let Ok(loaded) = glint_io::mesh::parse_ply(bytes) {
        let _ = glint_core::geometry::TriangleMesh::new(loaded.data, true);
    }
});
