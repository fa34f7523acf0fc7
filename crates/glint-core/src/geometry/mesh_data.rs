//! A triangle mesh as a file gives it, and the checks and repairs it needs before it can be
//! rendered: indices in range, finite positions, degenerate triangles dropped, normals
//! computed where missing, and for closed meshes a consistent outward orientation.

use crate::math::{Transform, Vec3A};
use rayon::prelude::*;

/// Vertices and triangles as read from a file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    pub positions: Vec<[f32; 3]>,
    /// One per position, if the file has them.
    pub normals: Option<Vec<[f32; 3]>>,
    /// One per position, if the file has them.
    pub uvs: Option<Vec<[f32; 2]>>,
    pub triangles: Vec<[u32; 3]>,
    /// The material slot of each triangle (an OBJ's `usemtl` groups), if there are several.
    pub face_slots: Option<Vec<u16>>,
}

/// Why mesh data cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum MeshError {
    #[error("triangle {triangle} uses vertex {vertex}, but there are only {count} vertices")]
    IndexOutOfRange { triangle: usize, vertex: u32, count: usize },
    #[error("vertex {vertex} has a coordinate that is not a finite number")]
    NotFinite { vertex: usize },
    #[error("there are {got} {what} for {expected} vertices")]
    CountMismatch { what: &'static str, got: usize, expected: usize },
    #[error("there are {got} material slots for {expected} triangles")]
    SlotCountMismatch { got: usize, expected: usize },
    #[error("the mesh has no triangles with area")]
    Empty,
    #[error("the mesh has {0} triangles; the limit is {limit}", limit = u32::MAX)]
    TooLarge(usize),
}

/// What preparing a mesh found and changed, for `glint check` and statistics.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MeshReport {
    pub triangles: usize,
    pub vertices: usize,
    /// Triangles with repeated vertices or no area, removed.
    pub dropped_degenerate: usize,
    /// Every edge is shared by exactly two triangles, consistently oriented: the mesh
    /// bounds a volume (a medium when transparent).
    pub closed: bool,
    /// The closed mesh was oriented inwards, and its triangles were turned.
    pub flipped: bool,
    /// The mesh is closed and convex: no vertex lies in front of any triangle's plane by
    /// more than a millionth of its size (`CONVEX_TOLERANCE`). A ray that leaves it outwards
    /// cannot meet it again ([`super::Reentry::Inwards`]). Checked for meshes of up to 2,048
    /// triangles (`CONVEX_CHECK_MAX_TRIANGLES`: every vertex against every plane); larger
    /// ones count as not convex.
    pub convex: bool,
}

/// How far in front of a triangle's plane a vertex of a convex mesh may lie, as a share of
/// the mesh's size (the largest extent of its box): about ten times what the rounding of a
/// file's vertices gives a convex model (the examples' brilliant, 2 across, written with six
/// decimals: 1.1e-7 at most), and far below any fold a model is meant to have.
pub const CONVEX_TOLERANCE: f64 = 1.0e-6;

/// The largest mesh whose convexity is checked: the check tests every vertex against every
/// triangle's plane, 2,048 x 1,026 tests at most (a few milliseconds).
pub const CONVEX_CHECK_MAX_TRIANGLES: usize = 2048;

impl MeshData {
    fn vertex(&self, index: u32) -> Vec3A {
        Vec3A::from_array(self.positions[index as usize])
    }

    /// Checks indices, counts and coordinates.
    pub fn validate(&self) -> Result<(), MeshError> {
        let count = self.positions.len();
        if let Some(normals) = &self.normals
            && normals.len() != count
        {
            return Err(MeshError::CountMismatch { what: "normals", got: normals.len(), expected: count });
        }
        if let Some(uvs) = &self.uvs
            && uvs.len() != count
        {
            return Err(MeshError::CountMismatch { what: "texture coordinates", got: uvs.len(), expected: count });
        }
        if let Some(slots) = &self.face_slots
            && slots.len() != self.triangles.len()
        {
            return Err(MeshError::SlotCountMismatch { got: slots.len(), expected: self.triangles.len() });
        }
        if u32::try_from(self.triangles.len()).is_err() {
            return Err(MeshError::TooLarge(self.triangles.len()));
        }
        if let Some(vertex) = self.positions.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(MeshError::NotFinite { vertex });
        }
        for (triangle, indices) in self.triangles.iter().enumerate() {
            if let Some(&vertex) = indices.iter().find(|&&index| index as usize >= count) {
                return Err(MeshError::IndexOutOfRange { triangle, vertex, count });
            }
        }
        Ok(())
    }

    /// Removes triangles that repeat a vertex or have no area; returns how many.
    pub fn drop_degenerate(&mut self) -> usize {
        let keep: Vec<bool> = self
            .triangles
            .iter()
            .map(|&[a, b, c]| {
                let area = (self.vertex(b) - self.vertex(a)).cross(self.vertex(c) - self.vertex(a)).length_squared();
                a != b && b != c && a != c && area > 0.0 && area.is_finite()
            })
            .collect();
        let dropped = keep.iter().filter(|kept| !**kept).count();
        if dropped > 0 {
            let mut flags = keep.iter();
            self.triangles.retain(|_| *flags.next().unwrap_or(&false));
            if let Some(slots) = &mut self.face_slots {
                let mut flags = keep.iter();
                slots.retain(|_| *flags.next().unwrap_or(&false));
            }
        }
        dropped
    }

    /// Per-vertex normals as the area-weighted mean of the faces around each vertex (the
    /// unnormalised cross product is twice the face's area times its normal).
    pub fn compute_normals(&mut self) {
        let mut sums = vec![Vec3A::ZERO; self.positions.len()];
        for &[a, b, c] in &self.triangles {
            let face = (self.vertex(b) - self.vertex(a)).cross(self.vertex(c) - self.vertex(a));
            for index in [a, b, c] {
                sums[index as usize] += face;
            }
        }
        self.normals = Some(sums.into_iter().map(|sum| sum.normalize_or_zero().to_array()).collect());
    }

    /// Whether every edge is shared by exactly two triangles that run it in opposite
    /// directions. Vertices at the same position count as one, so seams where a file
    /// repeats vertices for different normals or texture coordinates do not open the mesh.
    /// Sorts on all cores: for the dragon's 2.6 million edges this was a fifth of its loading.
    pub fn is_closed(&self) -> bool {
        let welded = self.welded();
        // Each directed edge, as (from, to); a closed, consistently oriented mesh has every
        // directed edge exactly once and its reverse exactly once.
        let mut edges: Vec<u64> = Vec::with_capacity(self.triangles.len() * 3);
        for &[a, b, c] in &self.triangles {
            let [a, b, c] = [welded[a as usize], welded[b as usize], welded[c as usize]];
            for (from, to) in [(a, b), (b, c), (c, a)] {
                edges.push((u64::from(from) << 32) | u64::from(to));
            }
        }
        edges.par_sort_unstable();
        if edges.windows(2).any(|pair| pair[0] == pair[1]) {
            return false;
        }
        // With no edge twice, every edge's reverse is there exactly when the reversed edges,
        // sorted, are the same list.
        let mut reversed: Vec<u64> = edges.par_iter().map(|edge| edge.rotate_right(32)).collect();
        reversed.par_sort_unstable();
        edges == reversed
    }

    /// Each vertex's index replaced by the lowest index of the vertices at exactly its
    /// position (the same bits), found by sorting the positions.
    fn welded(&self) -> Vec<u32> {
        let mut by_position: Vec<([u32; 3], u32)> = self
            .positions
            .par_iter()
            .enumerate()
            .map(|(index, position)| (position.map(f32::to_bits), index as u32))
            .collect();
        by_position.par_sort_unstable();
        let mut welded = vec![0; self.positions.len()];
        let mut first: Option<([u32; 3], u32)> = None;
        for &(bits, index) in &by_position {
            let lowest = match first {
                Some((first_bits, first_index)) if first_bits == bits => first_index,
                _ => {
                    first = Some((bits, index));
                    index
                }
            };
            welded[index as usize] = lowest;
        }
        welded
    }

    /// Six times the signed volume enclosed (positive for an outward-facing closed mesh).
    fn signed_volume_times_six(&self) -> f64 {
        self.triangles
            .iter()
            .map(|&[a, b, c]| {
                let (a, b, c) = (self.vertex(a).as_dvec3(), self.vertex(b).as_dvec3(), self.vertex(c).as_dvec3());
                a.dot(b.cross(c))
            })
            .sum()
    }

    /// Whether the (closed, outward) mesh is convex: every vertex on or behind every
    /// triangle's plane, within [`CONVEX_TOLERANCE`] of the mesh's size. In `f64`, so the
    /// test's own rounding is far below the tolerance.
    fn is_convex(&self) -> bool {
        if self.triangles.len() > CONVEX_CHECK_MAX_TRIANGLES {
            return false;
        }
        let vertices: Vec<_> = self.positions.iter().map(|&p| Vec3A::from_array(p).as_dvec3()).collect();
        let Some(&first) = vertices.first() else { return false };
        let (min, max) =
            vertices.iter().fold((first, first), |(min, max), vertex| (min.min(*vertex), max.max(*vertex)));
        let allowed = CONVEX_TOLERANCE * (max - min).max_element();
        self.triangles.iter().all(|&[a, b, c]| {
            let (a, b, c) = (vertices[a as usize], vertices[b as usize], vertices[c as usize]);
            let normal = (b - a).cross(c - a).normalize_or_zero();
            vertices.iter().all(|vertex| normal.dot(*vertex - a) <= allowed)
        })
    }

    /// Turns every triangle (so its normal points the other way).
    pub fn flip(&mut self) {
        for triangle in &mut self.triangles {
            triangle.swap(1, 2);
        }
    }

    /// The same mesh mapped by `transform`.
    pub fn transformed(mut self, transform: &Transform) -> Self {
        for position in &mut self.positions {
            *position = transform.point(Vec3A::from_array(*position)).to_array();
        }
        if let Some(normals) = &mut self.normals {
            for normal in normals {
                *normal = transform.normal(Vec3A::from_array(*normal)).normalize_or_zero().to_array();
            }
        }
        // A mirroring transform turns the winding inside out; turn it back.
        if transform.matrix().matrix3.determinant() < 0.0 {
            self.flip();
        }
        self
    }

    /// Validates, drops degenerate triangles, orients a closed mesh outwards, and (with
    /// `smooth`) computes normals the file does not give; without `smooth`, triangles are
    /// shaded flat. Returns what it found.
    pub fn prepare(&mut self, smooth: bool) -> Result<MeshReport, MeshError> {
        self.validate()?;
        let dropped_degenerate = self.drop_degenerate();
        if self.triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        let closed = self.is_closed();
        let flipped = closed && self.signed_volume_times_six() < 0.0;
        if flipped {
            self.flip();
        }
        let convex = closed && self.is_convex();
        if !smooth {
            self.normals = None;
        } else if self.normals.is_none() {
            self.compute_normals();
        }
        Ok(MeshReport {
            triangles: self.triangles.len(),
            vertices: self.positions.len(),
            dropped_degenerate,
            closed,
            flipped,
            convex,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube of 12 triangles, outward.
    pub(crate) fn cube() -> MeshData {
        let positions = (0..8).map(|i| [(i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32]).collect();
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let triangles = quads.iter().flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]]).collect();
        MeshData { positions, triangles, ..MeshData::default() }
    }

    #[test]
    fn a_cube_is_closed_and_outward() {
        let mut cube = cube();
        let report = cube.prepare(true).unwrap();
        assert!(report.closed && !report.flipped, "{report:?}");
        assert!(cube.signed_volume_times_six() > 5.99);
        // Corner normals point out along the diagonal.
        let normal = Vec3A::from_array(cube.normals.as_ref().unwrap()[7]);
        assert!((normal - Vec3A::ONE.normalize()).length() < 1e-5, "{normal:?}");
    }

    #[test]
    fn a_cube_is_convex_and_one_with_a_corner_pushed_in_is_not() {
        assert!(cube().prepare(false).unwrap().convex);
        // Corner (1, 1, 1) pushed towards the centre: the three faces around it fold inwards
        // along their diagonals, and their other corners stand in front of the folded halves.
        let mut dented = cube();
        dented.positions[7] = [0.6, 0.6, 0.6];
        let report = dented.prepare(false).unwrap();
        assert!(report.closed && !report.convex, "{report:?}");
        // Pulled out instead, each of the three faces folds outwards along its diagonal
        // through that corner: a roof, still convex.
        let mut peaked = cube();
        peaked.positions[7] = [1.2, 1.2, 1.2];
        assert!(peaked.prepare(false).unwrap().convex);
        let mut open = cube();
        open.triangles.truncate(10);
        assert!(!open.prepare(false).unwrap().convex, "an open mesh is not convex");
    }

    #[test]
    fn an_inward_cube_is_turned_and_an_open_one_is_not_closed() {
        let mut inward = cube();
        inward.flip();
        let report = inward.prepare(false).unwrap();
        assert!(report.closed && report.flipped);
        assert!(inward.normals.is_none());
        let mut open = cube();
        open.triangles.pop();
        assert!(!open.prepare(true).unwrap().closed);
        // One triangle turned against its neighbours: its edges run the way theirs do.
        let mut inconsistent = cube();
        inconsistent.triangles[5].swap(1, 2);
        assert!(!inconsistent.is_closed());
        // Two surfaces on the same edges (a doubled face) close nothing either.
        let mut doubled = cube();
        doubled.triangles.push(doubled.triangles[0]);
        assert!(!doubled.is_closed());
    }

    #[test]
    fn repeated_vertices_at_a_seam_do_not_open_the_mesh() {
        let mut cube = cube();
        // Split vertex 0 into a copy used by one face, as files do at texture seams.
        cube.positions.push(cube.positions[0]);
        let copy = (cube.positions.len() - 1) as u32;
        for index in cube.triangles[0].iter_mut() {
            if *index == 0 {
                *index = copy;
            }
        }
        assert!(cube.is_closed());
    }

    #[test]
    fn degenerate_triangles_are_dropped_and_counted_and_bad_indices_rejected() {
        let mut cube = cube();
        cube.triangles.push([0, 0, 1]);
        cube.positions.extend([[5.0, 5.0, 5.0], [6.0, 6.0, 6.0], [7.0, 7.0, 7.0]]);
        cube.triangles.push([8, 9, 10]);
        assert_eq!(cube.prepare(true).unwrap().dropped_degenerate, 2);
        let mut broken = super::tests::cube();
        broken.triangles.push([0, 1, 99]);
        assert_eq!(broken.prepare(true), Err(MeshError::IndexOutOfRange { triangle: 12, vertex: 99, count: 8 }));
        let mut not_finite = super::tests::cube();
        not_finite.positions[3][1] = f32::NAN;
        assert_eq!(not_finite.validate(), Err(MeshError::NotFinite { vertex: 3 }));
    }
}
