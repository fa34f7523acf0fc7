//! Triangle meshes from files: Wavefront OBJ (with its MTL materials) and PLY (ascii and
//! binary). A loader returns core types, [`MeshData`] and [`Material`]s; it knows nothing
//! of glint's scene format.

mod mtl;
mod obj;
mod ply;

use glint_core::geometry::MeshData;
use glint_core::material::Material;
use std::path::{Path, PathBuf};

/// A mesh as loaded, with the materials of its face slots (OBJ's `usemtl`), if any.
#[derive(Clone, Debug)]
pub struct LoadedMesh {
    pub data: MeshData,
    /// `materials[slot]` for each material slot of `data.face_slots`, with the file's name
    /// for it; empty when the file names no materials.
    pub materials: Vec<(String, Material)>,
}

/// Why a mesh file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum MeshLoadError {
    #[error("cannot read `{}`: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("`{}` is not a mesh glint reads: use .obj or .ply", path.display())]
    UnknownFormat { path: PathBuf },
    #[error("`{}`{}: {message}", path.display(), place.as_ref().map(|p| format!(", {p}")).unwrap_or_default())]
    Parse { path: PathBuf, place: Option<String>, message: String },
}

/// The largest mesh file read: 4 GiB, beyond which a file is surely not a mesh for this
/// renderer (the dragon's 871,414 triangles take 15 MB as binary PLY).
pub const MAX_MESH_FILE_BYTES: u64 = 4 << 30;

/// Loads an OBJ or PLY file, chosen by extension.
pub fn load_mesh(path: &Path) -> Result<LoadedMesh, MeshLoadError> {
    let io_error = |source| MeshLoadError::Io { path: path.to_path_buf(), source };
    let metadata = std::fs::metadata(path).map_err(io_error)?;
    if metadata.is_dir() {
        return Err(io_error(std::io::Error::new(std::io::ErrorKind::IsADirectory, "it is a directory")));
    }
    if metadata.len() > MAX_MESH_FILE_BYTES {
        let message = format!("it is {} bytes; mesh files are at most {MAX_MESH_FILE_BYTES}", metadata.len());
        return Err(io_error(std::io::Error::new(std::io::ErrorKind::InvalidData, message)));
    }
    let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let bytes = std::fs::read(path).map_err(io_error)?;
    match extension.as_deref() {
        Some("ply") => ply::parse(&bytes).map(|data| LoadedMesh { data, materials: Vec::new() }),
        Some("obj") => obj::parse(&bytes, path.parent().unwrap_or(Path::new("."))),
        _ => return Err(MeshLoadError::UnknownFormat { path: path.to_path_buf() }),
    }
    .map_err(|failure| MeshLoadError::Parse {
        path: path.to_path_buf(),
        place: failure.place,
        message: failure.message,
    })
}

/// A parse failure before it is tied to its file.
#[derive(Debug)]
struct Failure {
    /// "line 12", "element `face` 3".
    place: Option<String>,
    message: String,
}

impl Failure {
    fn new(place: Option<String>, message: impl Into<String>) -> Self {
        Self { place, message: message.into() }
    }
}

/// Splits polygons into triangles as a fan around their first corner; polygons with fewer
/// than three corners are dropped (a broken face is an error only if its indices are).
fn fan(corners: &[u32], triangles: &mut Vec<[u32; 3]>) {
    for pair in corners.windows(2).skip(1) {
        triangles.push([corners[0], pair[0], pair[1]]);
    }
}
