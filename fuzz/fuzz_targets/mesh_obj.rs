//! Any bytes as an OBJ file, with an MTL file beside it, must load or fail with an error,
//! never crash. The input is the OBJ, then a line `#mtl`, then the MTL every `mtllib` gets.
#![no_main]

use libfuzzer_sys::fuzz_target;

const SEPARATOR: &[u8] = b"\n#mtl\n";

fuzz_target!(|bytes: &[u8]| {
    let split = bytes.windows(SEPARATOR.len()).position(|window| window == SEPARATOR);
    let (obj, mtl) = match split {
        Some(at) => (&bytes[..at], &bytes[at + SEPARATOR.len()..]),
        None => (bytes, &[][..]),
    };
    // What the scene builder does next: validate the indices and build the mesh's BVH
    // (small inputs, so this stays fast).
    if let Ok(loaded) = glint_io::mesh::parse_obj(obj, |_| Some(mtl.to_vec())) {
        let _ = glint_core::geometry::TriangleMesh::new(loaded.data, true);
    }
});
