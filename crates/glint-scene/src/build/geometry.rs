//! Geometry from its description: analytic shapes as they are, meshes loaded from files
//! (each file once), CSG parts combined.
//!
//! A mesh file used by one object is moved into world space when it is built, which keeps
//! its intersections as precise as possible; a file used by several objects is built once
//! and shared, each object placing it with its own transform (instancing: stored once).

use crate::assets::{AssetId, Assets, DigestingReader};
use crate::description::{Geometry, MeshNormals, ObjectDescription};
use crate::diagnostic::Diagnostics;
use crate::source::Place;
use glint_core::geometry::{Csg, Primitive, Shape, TriangleMesh};
use glint_core::material::Material;
use glint_core::math::Transform;
use glint_io::mesh::{LoadedMesh, load_mesh_with};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// One mesh file with one smoothing choice.
type MeshKey = (AssetId, MeshNormals);

#[derive(Default)]
struct MeshEntry {
    uses: usize,
    loaded: Option<Result<LoadedMesh, String>>,
    shared: Option<Arc<TriangleMesh>>,
    reported: bool,
}

/// Builds geometry, loading each mesh asset once.
pub struct GeometryBuilder<'a> {
    assets: &'a Assets,
    reader: &'a DigestingReader<'a>,
    meshes: HashMap<MeshKey, MeshEntry>,
    /// What loading found, for `glint check`: "bunny.ply: 3,674 triangles, closed".
    pub notes: Vec<String>,
}

/// Built geometry, and the materials of a mesh file's faces when it has several.
pub struct Built {
    pub shape: Shape,
    pub world_from_object: Transform,
    pub file_materials: Vec<(String, Material)>,
}

impl<'a> GeometryBuilder<'a> {
    /// Prepares for `objects`, counting how many of them use each mesh asset.
    pub fn new(assets: &'a Assets, reader: &'a DigestingReader<'a>, objects: &[ObjectDescription]) -> Self {
        let mut builder = Self { assets, reader, meshes: HashMap::new(), notes: Vec::new() };
        for object in objects {
            builder.count(&object.geometry);
        }
        builder
    }

    fn count(&mut self, geometry: &Geometry) {
        match geometry {
            Geometry::Shape(_) => {}
            Geometry::Mesh { asset, normals, .. } => {
                self.meshes.entry((*asset, *normals)).or_default().uses += 1;
            }
            Geometry::Csg { parts, .. } => {
                for (part, _) in parts {
                    self.count(part);
                }
            }
        }
    }

    pub fn build(&mut self, geometry: &Geometry, placement: Transform, diagnostics: &mut Diagnostics) -> Option<Built> {
        match geometry {
            Geometry::Shape(shape) => {
                Some(Built { shape: shape.clone(), world_from_object: placement, file_materials: Vec::new() })
            }
            Geometry::Mesh { asset, normals, place } => self.mesh(*asset, place, *normals, placement, diagnostics),
            Geometry::Csg { operation, parts, place } => {
                let mut primitives = Vec::with_capacity(parts.len());
                for (part, part_placement) in parts {
                    let built = self.build(part, *part_placement, diagnostics)?;
                    primitives.push(Primitive::new(built.shape, built.world_from_object));
                }
                match Csg::new(*operation, primitives) {
                    Ok(csg) => {
                        Some(Built { shape: Shape::Csg(csg), world_from_object: placement, file_materials: Vec::new() })
                    }
                    Err(error) => {
                        diagnostics.error_at(place.clone(), format!("cannot build this CSG: {error}"));
                        None
                    }
                }
            }
        }
    }

    fn mesh(
        &mut self,
        id: AssetId,
        place: &Place,
        normals: MeshNormals,
        placement: Transform,
        diagnostics: &mut Diagnostics,
    ) -> Option<Built> {
        let asset = self.assets.get(id);
        let file = asset.name.as_str();
        let entry = self.meshes.entry((id, normals)).or_default();
        let reader = self.reader;
        let loaded = entry.loaded.get_or_insert_with(|| {
            let loaded = match &asset.bytes {
                // Bytes the reader holds: the file itself is not read, its MTL files would be.
                Some(bytes) => {
                    reader.record(&asset.path, bytes);
                    let read = |path: &Path| if path == asset.path { Ok(bytes.to_vec()) } else { reader.read(path) };
                    load_mesh_with(&asset.path, &read)
                }
                None => load_mesh_with(&asset.path, &|path| reader.read(path)),
            };
            loaded.map_err(|error| error.to_string())
        });
        let loaded = match loaded {
            Ok(loaded) => loaded,
            Err(message) => {
                if !entry.reported {
                    entry.reported = true;
                    diagnostics.error_at(place.clone(), message.clone());
                }
                return None;
            }
        };
        let file_materials = loaded.materials.clone();
        let smooth = match normals {
            MeshNormals::Smooth => true,
            MeshNormals::Flat => false,
            MeshNormals::FromFile => loaded.data.normals.is_some(),
        };
        let built = |data, diagnostics: &mut Diagnostics, notes: &mut Vec<String>| match TriangleMesh::new(data, smooth)
        {
            Ok(mesh) => {
                let report = mesh.report();
                notes.push(format!(
                    "{file}: {} triangles{}, {}",
                    report.triangles,
                    match report.dropped_degenerate {
                        0 => String::new(),
                        dropped => format!(" ({dropped} degenerate dropped)"),
                    },
                    match (report.closed, report.convex) {
                        (true, true) => "closed, convex",
                        (true, false) => "closed",
                        (false, _) => "open (transparent, it is a thin sheet)",
                    }
                ));
                Some(Arc::new(mesh))
            }
            Err(error) => {
                diagnostics.error_at(place.clone(), format!("`{file}`: {error}"));
                None
            }
        };
        if entry.shared.is_none()
            && let Some(message) = too_big_for_memory(file, loaded.data.triangles.len())
        {
            diagnostics.error_at(place.clone(), message);
            return None;
        }
        if entry.uses <= 1 {
            let data = loaded.data.clone().transformed(&placement);
            let mesh = built(data, diagnostics, &mut self.notes)?;
            return Some(Built { shape: Shape::Mesh(mesh), world_from_object: Transform::IDENTITY, file_materials });
        }
        if entry.shared.is_none() {
            let data = loaded.data.clone();
            entry.shared = Some(built(data, diagnostics, &mut self.notes)?);
        }
        let mesh = entry.shared.clone()?;
        Some(Built { shape: Shape::Mesh(mesh), world_from_object: placement, file_materials })
    }
}

/// What a mesh takes with its hierarchy, per triangle: as measured on the Stanford dragon
/// (docs/performance.md), rounded up.
const MESH_BYTES_PER_TRIANGLE: u64 = 66;

/// An error if building a mesh of `triangles` (one copy, whether it is used once or shared)
/// needs more memory than the machine has available now: checked before the hierarchy is
/// built, so a huge mesh is refused with a message, not by the allocator.
fn too_big_for_memory(file: &str, triangles: usize) -> Option<String> {
    let needed = (triangles as u64).saturating_mul(MESH_BYTES_PER_TRIANGLE);
    let available = glint_io::system_memory::available_bytes()?;
    (needed > available).then(|| {
        format!(
            "`{file}`: {triangles} triangles need about {} with their hierarchy, but {} is available",
            glint_io::system_memory::gibibytes(needed),
            glint_io::system_memory::gibibytes(available)
        )
    })
}

#[cfg(test)]
mod memory_tests {
    use super::*;

    #[test]
    fn a_mesh_beyond_the_machine_s_memory_is_refused_and_a_small_one_is_not() {
        if glint_io::system_memory::available_bytes().is_none() {
            return; // Not Linux: nothing to compare with.
        }
        let message = too_big_for_memory("huge.ply", 1 << 40).unwrap_or_default();
        assert!(message.starts_with("`huge.ply`: 1099511627776 triangles need about 67584.0 GiB"), "{message}");
        assert_eq!(too_big_for_memory("small.ply", 1_000), None);
    }
}
