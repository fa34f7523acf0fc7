//! What an object is made of, before meshes are loaded: a shape as it is, a mesh asset, or
//! closed parts combined (CSG).

use crate::assets::AssetId;
use crate::source::Place;
use glint_core::geometry::{CsgOperation, Shape};
use glint_core::math::Transform;

/// How a mesh file's triangles are shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshNormals {
    /// Smooth: the file's vertex normals, computed where it has none (`smooth = true`).
    Smooth,
    /// Flat: each triangle's own normal (`smooth = false`).
    Flat,
    /// Smooth where the file gives normals, flat where it does not, as The Ray Tracer
    /// Challenge's OBJ reader does (chapter 15, "Smooth Triangles").
    FromFile,
}

/// An object's geometry.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    Shape(Shape),
    /// A mesh file of the description's assets; `place` is where the scene names it.
    Mesh {
        asset: AssetId,
        normals: MeshNormals,
        place: Place,
    },
    /// Closed parts, each with its placement in the CSG's space.
    Csg {
        operation: CsgOperation,
        parts: Vec<(Geometry, Transform)>,
        place: Place,
    },
}
