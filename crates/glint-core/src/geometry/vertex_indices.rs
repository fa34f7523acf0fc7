//! The vertex indices of a mesh's triangles, kept only to look up per-vertex normals and
//! texture coordinates at the one hit that gets shaded (the corners themselves are stored
//! with the hierarchy's leaves, see [`super::TriangleMesh`]).
//!
//! A mesh of fewer than 2^21 (2,097,152) vertices packs a triangle's three indices into one
//! 64-bit word, 21 bits each: 8 bytes a triangle instead of 12. That is what keeps the
//! Stanford dragon (871,306 triangles, 437,645 vertices, with normals) within 64 bytes a
//! triangle for mesh and hierarchy together (docs/performance.md). Larger meshes keep three
//! 32-bit indices.

/// Bits per index in the packed form.
const PACKED_BITS: u32 = 21;
const PACKED_MASK: u64 = (1 << PACKED_BITS) - 1;

/// Three vertex indices per triangle, in one of two widths.
///
/// Its tag is one explicit byte (`repr(u8)`), as [`crate::geometry::Shape`]'s is: a match loads it and jumps.
#[derive(Clone, Debug, PartialEq)]
#[repr(u8)]
pub enum VertexIndices {
    /// 21 bits an index, three to a word: meshes of fewer than 2^21 vertices.
    Packed(Vec<u64>),
    /// 32 bits an index.
    Wide(Vec<[u32; 3]>),
}

impl VertexIndices {
    /// The narrowest form that holds indices below `vertex_count`.
    pub fn new(triangles: Vec<[u32; 3]>, vertex_count: usize) -> Self {
        if vertex_count <= PACKED_MASK as usize + 1 {
            Self::Packed(
                triangles
                    .iter()
                    .map(|&[a, b, c]| {
                        u64::from(a) | (u64::from(b) << PACKED_BITS) | (u64::from(c) << (2 * PACKED_BITS))
                    })
                    .collect(),
            )
        } else {
            Self::Wide(triangles)
        }
    }

    /// No triangles: a mesh without per-vertex attributes needs none.
    pub fn none() -> Self {
        Self::Packed(Vec::new())
    }

    /// The indices of triangle `triangle`, if there is one.
    #[inline]
    pub fn get(&self, triangle: usize) -> Option<[u32; 3]> {
        match self {
            Self::Packed(words) => words
                .get(triangle)
                .map(|&word| [0, 1, 2].map(|corner| ((word >> (corner * PACKED_BITS)) & PACKED_MASK) as u32)),
            Self::Wide(triangles) => triangles.get(triangle).copied(),
        }
    }

    pub fn memory_bytes(&self) -> usize {
        match self {
            Self::Packed(words) => words.len() * std::mem::size_of::<u64>(),
            Self::Wide(triangles) => triangles.len() * std::mem::size_of::<[u32; 3]>(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_come_back_as_they_went_in() {
        let largest = (1u32 << 21) - 1;
        let triangles = vec![[0, 1, 2], [largest, 0, largest], [7, largest - 1, 123_456]];
        let packed = VertexIndices::new(triangles.clone(), largest as usize + 1);
        assert!(matches!(packed, VertexIndices::Packed(_)));
        assert_eq!(packed.memory_bytes(), 3 * 8);
        for (index, triangle) in triangles.iter().enumerate() {
            assert_eq!(packed.get(index), Some(*triangle));
        }
        assert_eq!(packed.get(3), None);
    }

    #[test]
    fn a_mesh_of_two_million_vertices_or_more_keeps_32_bits() {
        let beyond = 1u32 << 21;
        let wide = VertexIndices::new(vec![[beyond, 1, 2]], beyond as usize + 1);
        assert!(matches!(wide, VertexIndices::Wide(_)));
        assert_eq!(wide.get(0), Some([beyond, 1, 2]));
        assert_eq!(wide.memory_bytes(), 12);
        assert_eq!(VertexIndices::none().get(0), None);
    }
}
