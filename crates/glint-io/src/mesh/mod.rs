//! Triangle meshes from files: Wavefront OBJ (with its MTL materials) and PLY (ascii and
//! binary). A loader returns core types, [`MeshData`] and [`Material`]s; it knows nothing
//! of glint's scene format.

mod mtl;
mod obj;
mod ply;
mod ply_binary;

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

/// Loads an OBJ or PLY file, chosen by extension, from the disk.
pub fn load_mesh(path: &Path) -> Result<LoadedMesh, MeshLoadError> {
    load_mesh_with(path, &read_mesh_file)
}

/// Reads a mesh file (or an MTL file beside it) from the disk: refused if it is a directory
/// or larger than [`MAX_MESH_FILE_BYTES`].
pub fn read_mesh_file(path: &Path) -> std::io::Result<Vec<u8>> {
    let metadata = std::fs::metadata(path)?;
    if metadata.is_dir() {
        return Err(std::io::Error::new(std::io::ErrorKind::IsADirectory, "it is a directory"));
    }
    if metadata.len() > MAX_MESH_FILE_BYTES {
        let message = format!("it is {} bytes; mesh files are at most {MAX_MESH_FILE_BYTES}", metadata.len());
        return Err(std::io::Error::new(std::io::ErrorKind::InvalidData, message));
    }
    std::fs::read(path)
}

/// [`load_mesh`] with the file's bytes, and those of an OBJ's MTL files (by the OBJ's
/// directory joined with the name the OBJ gives), from `read`: the disk, or files held in
/// memory, as a scene sent to another machine carries them.
pub fn load_mesh_with(
    path: &Path,
    read: &dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
) -> Result<LoadedMesh, MeshLoadError> {
    let bytes = read(path).map_err(|source| MeshLoadError::Io { path: path.to_path_buf(), source })?;
    let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("ply") => parse_ply(&bytes),
        Some("obj") => {
            let directory = path.parent().unwrap_or(Path::new("."));
            // A missing or unreadable MTL file is not an error: the mesh keeps default materials.
            parse_obj(&bytes, |mtl_path| read(&directory.join(mtl_path)).ok())
        }
        _ => return Err(MeshLoadError::UnknownFormat { path: path.to_path_buf() }),
    }
    .map_err(|failure| MeshLoadError::Parse {
        path: path.to_path_buf(),
        place: failure.place,
        message: failure.message,
    })
}

/// Parses an OBJ file's bytes; `mtl_lookup` returns the bytes of an MTL file the OBJ names
/// (`mtllib`), by the path as written, or `None` when it cannot be read. [`load_mesh`] reads
/// them beside the OBJ; a fuzzer or a caller holding files in memory passes its own.
pub fn parse_obj(bytes: &[u8], mtl_lookup: impl Fn(&Path) -> Option<Vec<u8>>) -> Result<LoadedMesh, MeshParseError> {
    obj::parse(bytes, &mtl_lookup)
}

/// Parses a PLY file's bytes (ascii or binary); PLY carries no materials.
pub fn parse_ply(bytes: &[u8]) -> Result<LoadedMesh, MeshParseError> {
    ply::parse(bytes).map(|data| LoadedMesh { data, materials: Vec::new() })
}

/// A parse failure before it is tied to its file.
#[derive(Debug, thiserror::Error)]
#[error("{}{message}", place.as_ref().map(|p| format!("{p}: ")).unwrap_or_default())]
pub struct MeshParseError {
    /// "line 12", "element `face` 3".
    pub place: Option<String>,
    pub message: String,
}

/// The name the readers use for a parse failure.
type Failure = MeshParseError;

impl MeshParseError {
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
