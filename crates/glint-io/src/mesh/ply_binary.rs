//! A fast path for binary little-endian PLY, the form the Stanford models and most scanners
//! write: the records are read in place from the file's bytes, with no allocation per face
//! (ply-rs-bw hands each face's index list over as a `Vec`, and calls a setter by property
//! name for every value). For the dragon, 871,414 faces, that general reading was a tenth of
//! the scene's loading on one core.
//!
//! It gives the mesh the general reader gives, value for value: the same properties set
//! (`ply::vertex_slot`, `ply::is_index_list`), in the same order, converted to `f32` the same
//! way, and assembled by the same `ply::assemble`. Anything it does not expect, and any
//! file that turns out short or holds a negative index, it leaves to the general reader,
//! which finds the error and says where it is.

use super::fan;
use super::ply::{PlyVertex, VertexSlot, assemble, is_index_list, scalar_bytes, vertex_slot};
use glint_core::geometry::MeshData;
use ply_rs_bw::ply::{ElementDef, Header, PropertyType, ScalarType};

/// Reads the payload after the header of a binary little-endian file; `None` where the
/// general reader must (a face element without an integer index list, a short file, a
/// negative index).
pub(super) fn read(header: &Header, payload: &[u8], has_normals: bool, has_uvs: bool) -> Option<MeshData> {
    let mut bytes = Bytes { rest: payload };
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for (name, definition) in &header.elements {
        match name.as_str() {
            "vertex" => vertices = read_vertices(definition, &mut bytes)?,
            "face" => triangles = read_faces(definition, &mut bytes)?,
            _ => skip(definition, &mut bytes)?,
        }
    }
    Some(assemble(&vertices, triangles, has_normals, has_uvs))
}

/// The bytes not yet read.
struct Bytes<'a> {
    rest: &'a [u8],
}

impl Bytes<'_> {
    #[inline]
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (first, rest) = self.rest.split_first_chunk::<N>()?;
        self.rest = rest;
        Some(*first)
    }

    /// One scalar, widened to `f64` (exact for every PLY type, so that narrowing it to `f32`
    /// rounds once, as the general reader's `as f32` does).
    #[inline]
    fn scalar(&mut self, scalar: &ScalarType) -> Option<f64> {
        Some(match scalar {
            ScalarType::Char => f64::from(i8::from_le_bytes(self.take()?)),
            ScalarType::UChar => f64::from(u8::from_le_bytes(self.take()?)),
            ScalarType::Short => f64::from(i16::from_le_bytes(self.take()?)),
            ScalarType::UShort => f64::from(u16::from_le_bytes(self.take()?)),
            ScalarType::Int => f64::from(i32::from_le_bytes(self.take()?)),
            ScalarType::UInt => f64::from(u32::from_le_bytes(self.take()?)),
            ScalarType::Float => f64::from(f32::from_le_bytes(self.take()?)),
            ScalarType::Double => f64::from_le_bytes(self.take()?),
        })
    }

    /// Passes `count` values of `scalar`'s size.
    #[inline]
    fn skip(&mut self, scalar: &ScalarType, count: usize) -> Option<()> {
        self.rest = self.rest.get(scalar_bytes(scalar).checked_mul(count)?..)?;
        Some(())
    }

    /// A list's length or an index: of an integer type, neither negative nor beyond `u32`
    /// (the general reader sets no corners from other types, and reports a negative index).
    #[inline]
    fn whole(&mut self, scalar: &ScalarType) -> Option<u32> {
        let value = match scalar {
            ScalarType::Float | ScalarType::Double => return None,
            other => self.scalar(other)?,
        };
        (value >= 0.0 && value <= f64::from(u32::MAX)).then_some(value as u32)
    }

    /// Passes one property glint does not read.
    #[inline]
    fn skip_property(&mut self, data_type: &PropertyType) -> Option<()> {
        match data_type {
            PropertyType::Scalar(scalar) => self.skip(scalar, 1),
            PropertyType::List(count, item) => {
                let count = self.whole(count)?;
                self.skip(item, count as usize)
            }
        }
    }
}

fn read_vertices(definition: &ElementDef, bytes: &mut Bytes) -> Option<Vec<PlyVertex>> {
    let properties: Vec<(VertexSlot, &PropertyType)> =
        definition.properties.iter().map(|(name, property)| (vertex_slot(name), &property.data_type)).collect();
    let mut vertices = Vec::with_capacity(definition.count);
    for _ in 0..definition.count {
        let mut vertex = PlyVertex::default();
        for (slot, data_type) in &properties {
            match data_type {
                PropertyType::Scalar(scalar) => {
                    vertex.set_slot(*slot, bytes.scalar(scalar)? as f32);
                }
                // A list on a vertex sets nothing in the general reader either.
                list => bytes.skip_property(list)?,
            }
        }
        vertices.push(vertex);
    }
    Some(vertices)
}

fn read_faces(definition: &ElementDef, bytes: &mut Bytes) -> Option<Vec<[u32; 3]>> {
    if !definition
        .properties
        .iter()
        .any(|(name, property)| is_index_list(name) && matches!(property.data_type, PropertyType::List(_, _)))
    {
        return None;
    }
    let mut triangles = Vec::with_capacity(definition.count);
    let mut corners: Vec<u32> = Vec::with_capacity(4);
    for _ in 0..definition.count {
        for (name, property) in &definition.properties {
            match &property.data_type {
                PropertyType::List(count, item) if is_index_list(name) => {
                    // The last index list of a face is its corners, as the general reader
                    // keeps the last one it is given.
                    corners.clear();
                    for _ in 0..bytes.whole(count)? {
                        corners.push(bytes.whole(item)?);
                    }
                }
                other => bytes.skip_property(other)?,
            }
        }
        fan(&corners, &mut triangles);
    }
    Some(triangles)
}

/// Reads past an element glint does not use.
fn skip(definition: &ElementDef, bytes: &mut Bytes) -> Option<()> {
    for _ in 0..definition.count {
        for property in definition.properties.values() {
            bytes.skip_property(&property.data_type)?;
        }
    }
    Some(())
}
