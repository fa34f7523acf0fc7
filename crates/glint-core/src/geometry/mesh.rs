//! A triangle mesh with its own hierarchy: the bottom level of the two-level BVH. Many
//! objects may share one mesh (instancing): each is a [`super::Primitive`] with its own
//! transform over the same `Arc<TriangleMesh>`.

use super::mesh_data::{MeshData, MeshError, MeshReport};
use super::triangle::barycentric_surface;
use super::triangle_blocks::{LANES, TriangleBlocks};
use super::vertex_indices::VertexIndices;
use super::watertight::WatertightRay;
use super::{Candidate, Intersect, LocalHit};
use crate::bvh::{BuildItem, BuildOptions, Bvh, PADDING, TraversalCounter, Uncounted};
use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::ops::ControlFlow;
use std::time::{Duration, Instant};

#[cfg(feature = "packets")]
mod packet;

/// Leaves are whole blocks of four triangles, tested at once, so the area heuristic counts
/// blocks: a leaf of four triangles costs one test, of five two. A leaf of up to three blocks
/// costs less than the nodes that would split it further: with the four-wide traversal, node
/// visits (cache misses) are what incoherent rays pay for. Measured on the dragon
/// (docs/performance.md): 8 or 16 triangles at most did worse on random rays or camera rays.
const MESH_BUILD: BuildOptions = BuildOptions { traversal_cost: 2.0, max_leaf_size: 12, group: LANES as usize };

/// The direction of the parity ray for [`TriangleMesh::contains`]: irrational-looking so it
/// is parallel to no face or edge of a modelled mesh.
const PARITY_DIRECTION: Vec3A = Vec3A::new(0.534_5, 0.618_3, 0.576_1);

/// How long building a mesh took, for `glint bench`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MeshBuildTimes {
    /// Validation, degenerate triangles, closedness, orientation and normals.
    pub prepare: Duration,
    /// The hierarchy alone (what a ray tracing library's build is compared with).
    pub hierarchy: Duration,
}

/// A mesh ready to render: triangles stored in the order of its hierarchy's leaves.
///
/// Each triangle's three corners are stored with it, four triangles to a block
/// (`TriangleBlocks`), so a leaf's triangles are one contiguous run of memory: an incoherent
/// ray pays one or two cache misses per leaf, not three scattered vertex fetches per
/// triangle, and a block's four triangles are tested at once. The index triangles remain for
/// looking up per-vertex normals and texture coordinates at the one hit that gets shaded, 21
/// bits an index where the vertices allow (`VertexIndices`).
#[derive(Debug)]
pub struct TriangleMesh {
    corners: TriangleBlocks,
    /// How many vertices the index triangles refer to.
    vertices: usize,
    normals: Option<Vec<[f32; 3]>>,
    uvs: Option<Vec<[f32; 2]>>,
    triangles: VertexIndices,
    face_slots: Option<Vec<u16>>,
    bvh: Bvh,
    report: MeshReport,
    times: MeshBuildTimes,
}

impl TriangleMesh {
    /// Prepares `data` (see [`MeshData::prepare`]) and builds its hierarchy.
    pub fn new(mut data: MeshData, smooth: bool) -> Result<Self, MeshError> {
        let started = Instant::now();
        let report = data.prepare(smooth)?;
        let prepared = Instant::now();
        let items: Vec<BuildItem> = data
            .triangles
            .iter()
            .enumerate()
            .map(|(index, &[a, b, c])| {
                let vertex = |i: u32| Vec3A::from_array(data.positions[i as usize]);
                let bounds = Bounds3::new(vertex(a), vertex(b)).include(vertex(c));
                BuildItem::new(bounds, index as u32)
            })
            .collect();
        let mut bvh = Bvh::build(items, MESH_BUILD);
        let times = MeshBuildTimes { prepare: prepared - started, hierarchy: prepared.elapsed() };
        // Store the triangles in leaf order, so a leaf's triangles are contiguous and the
        // hierarchy needs no index list. A padding slot (before a leaf that starts a block)
        // holds a triangle of three times vertex 0, which no leaf's lanes include.
        let triangles: Vec<[u32; 3]> = bvh
            .order()
            .iter()
            .map(|&index| if index == PADDING { [0; 3] } else { data.triangles[index as usize] })
            .collect();
        let corners =
            TriangleBlocks::new(triangles.iter().map(|triangle| triangle.map(|i| data.positions[i as usize])));
        // Without per-vertex attributes the index triangles have nothing left to look up.
        let triangles = if data.normals.is_some() || data.uvs.is_some() {
            VertexIndices::new(triangles, data.positions.len())
        } else {
            VertexIndices::none()
        };
        let face_slots = data.face_slots.as_ref().map(|slots| {
            bvh.order().iter().map(|&index| if index == PADDING { 0 } else { slots[index as usize] }).collect()
        });
        bvh.adopt_leaf_order();
        Ok(Self {
            corners,
            vertices: data.positions.len(),
            normals: data.normals,
            uvs: data.uvs,
            triangles,
            face_slots,
            bvh,
            report,
            times,
        })
    }

    pub fn report(&self) -> MeshReport {
        self.report
    }

    pub fn build_times(&self) -> MeshBuildTimes {
        self.times
    }

    /// Triangles after preparation (without the padding slots of the block layout).
    pub fn triangle_count(&self) -> usize {
        self.report.triangles
    }

    /// The number of material slots its faces use (1 without per-face materials).
    pub fn slot_count(&self) -> usize {
        self.face_slots.as_ref().and_then(|slots| slots.iter().max()).map_or(1, |max| usize::from(*max) + 1)
    }

    /// The material slot of triangle `part`.
    #[inline]
    pub fn slot(&self, part: u32) -> u16 {
        self.face_slots.as_ref().map_or(0, |slots| slots[part as usize])
    }

    pub fn bvh(&self) -> &Bvh {
        &self.bvh
    }

    /// Bytes of vertex, triangle and hierarchy data.
    pub fn memory_bytes(&self) -> usize {
        use std::mem::size_of;
        self.corners.memory_bytes()
            + self.normals.as_ref().map_or(0, |n| n.len() * size_of::<[f32; 3]>())
            + self.uvs.as_ref().map_or(0, |u| u.len() * size_of::<[f32; 2]>())
            + self.triangles.memory_bytes()
            + self.face_slots.as_ref().map_or(0, |s| s.len() * size_of::<u16>())
            + self.bvh.memory_bytes()
    }

    #[inline]
    fn corners(&self, triangle: u32) -> [Vec3A; 3] {
        self.corners.corners(triangle)
    }

    pub fn vertex_count(&self) -> usize {
        self.vertices
    }
}

impl PartialEq for TriangleMesh {
    /// Meshes are compared by identity: two loads of one file are different meshes.
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

impl TriangleMesh {
    /// The nearest hit, counting the traversal's work into `stats`; of hits at one distance,
    /// the lowest slot ([`Candidate::precedes`]).
    pub fn intersect_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> Option<Candidate> {
        let mut nearest: Option<Candidate> = None;
        let _ = self.hits_along(ray, t_max, true, stats, &mut |candidate: Candidate, limit: &mut f32| {
            if nearest.is_none_or(|best| candidate.precedes(&best)) {
                *limit = limit.min(candidate.reach());
                nearest = Some(candidate);
            }
            ControlFlow::Continue(())
        });
        nearest
    }

    /// Every hit, counting the traversal's work into `stats`.
    pub fn for_each_hit_counted<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: f32,
        stats: &mut C,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.hits_along(ray, t_max, false, stats, &mut |candidate, _: &mut f32| visit(candidate))
    }

    /// Any hit, counting the traversal's work into `stats`.
    pub fn occluded_counted<C: TraversalCounter>(&self, ray: &Ray, t_max: f32, stats: &mut C) -> bool {
        self.hits_along(ray, t_max, false, stats, &mut |_, _: &mut f32| ControlFlow::Break(())).is_break()
    }

    /// Calls `visit(hit, t_max)` for hits with `0 < t < t_max`, in leaf order (nearest leaf
    /// first with `near_first`), until it breaks; `visit` may lower `t_max` to skip what lies
    /// beyond. The watertight test's axes are chosen here, once a ray.
    #[inline]
    fn hits_along<C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        t_max: f32,
        near_first: bool,
        stats: &mut C,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(Candidate, &mut f32) -> ControlFlow<()>,
    {
        let prepared = WatertightRay::new(ray);
        match prepared.z_axis() {
            0 => self.hits_along_axes::<1, 2, 0, C, F>(ray, &prepared, t_max, near_first, stats, visit),
            1 => self.hits_along_axes::<2, 0, 1, C, F>(ray, &prepared, t_max, near_first, stats, visit),
            _ => self.hits_along_axes::<0, 1, 2, C, F>(ray, &prepared, t_max, near_first, stats, visit),
        }
    }

    /// Each leaf's blocks are screened four triangles at once; the few triangles left take
    /// the exact test, one at a time in slot order, with `t_max` as it stands then. The
    /// screen only rejects what the exact test rejects, so the hits, and their order, are
    /// those of testing every triangle alone.
    #[inline]
    fn hits_along_axes<const KX: usize, const KY: usize, const KZ: usize, C: TraversalCounter, F>(
        &self,
        ray: &Ray,
        prepared: &WatertightRay,
        t_max: f32,
        near_first: bool,
        stats: &mut C,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(Candidate, &mut f32) -> ControlFlow<()>,
    {
        let mut limit = t_max;
        let prefetch_leaf = |first, count| self.corners.prefetch_leaf(first, count);
        self.bvh.traverse_leaves(
            ray,
            &mut limit,
            near_first,
            stats,
            &prefetch_leaf,
            &mut |first, count, limit: &mut f32| self.leaf_hits::<KX, KY, KZ, F>(prepared, first, count, limit, visit),
        )
    }

    /// Calls `visit(hit, t_max)` for the hits with `0 < t < t_max` among the triangles in slots
    /// `first..first + count` (a leaf), in slot order; `visit` may lower `t_max`.
    #[inline]
    fn leaf_hits<const KX: usize, const KY: usize, const KZ: usize, F>(
        &self,
        prepared: &WatertightRay,
        first: u32,
        count: u32,
        limit: &mut f32,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        F: FnMut(Candidate, &mut f32) -> ControlFlow<()>,
    {
        for (block, lanes) in TriangleBlocks::blocks_of(first, count) {
            let mut candidates = prepared.candidates::<KX, KY, KZ>(self.corners.block(block), *limit) & lanes;
            while candidates != 0 {
                let slot = block * LANES + candidates.trailing_zeros();
                candidates &= candidates - 1;
                let [p0, p1, p2] = self.corners(slot);
                if let Some((t, u, v)) = prepared.intersect_axes::<KX, KY, KZ>(p0, p1, p2, *limit) {
                    visit(Candidate { t, part: slot, u, v }, limit)?;
                }
            }
        }
        ControlFlow::Continue(())
    }
}

impl Intersect for TriangleMesh {
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        self.intersect_counted(ray, t_max, &mut Uncounted)
    }

    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        self.for_each_hit_counted(ray, t_max, &mut Uncounted, visit)
    }

    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.occluded_counted(ray, t_max, &mut Uncounted)
    }

    fn surface(&self, _ray: &Ray, candidate: &Candidate) -> LocalHit {
        let indices = self.triangles.get(candidate.part as usize);
        let normals = self
            .normals
            .as_ref()
            .zip(indices)
            .map(|(normals, indices)| indices.map(|index| Vec3A::from_array(normals[index as usize])));
        let uvs = self
            .uvs
            .as_ref()
            .zip(indices)
            .map(|(uvs, indices)| indices.map(|index| Vec2::from_array(uvs[index as usize])));
        barycentric_surface(self.corners(candidate.part), normals, uvs, candidate.u, candidate.v)
    }

    fn bounds(&self) -> Bounds3 {
        self.bvh.bounds()
    }

    fn is_closed(&self) -> bool {
        self.report.closed
    }

    /// Inside a closed mesh: an odd number of crossings along a ray from the point.
    fn contains(&self, point: Vec3A) -> bool {
        if !self.report.closed {
            return false;
        }
        let mut crossings = 0u32;
        let _ = self.for_each_hit(&Ray::new(point, PARITY_DIRECTION), f32::INFINITY, &mut |_| {
            crossings += 1;
            ControlFlow::Continue(())
        });
        crossings % 2 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_mesh(subdivisions: u32) -> MeshData {
        // A UV sphere of radius 1: rings of latitude by sectors of longitude, poles shared.
        let (rings, sectors) = (subdivisions, 2 * subdivisions);
        let mut positions = vec![[0.0, 1.0, 0.0]];
        for ring in 1..rings {
            let theta = std::f32::consts::PI * ring as f32 / rings as f32;
            for sector in 0..sectors {
                let phi = std::f32::consts::TAU * sector as f32 / sectors as f32;
                positions.push([theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin()]);
            }
        }
        positions.push([0.0, -1.0, 0.0]);
        let south = (positions.len() - 1) as u32;
        let at = |ring: u32, sector: u32| 1 + (ring - 1) * sectors + sector % sectors;
        let mut triangles = Vec::new();
        for sector in 0..sectors {
            triangles.push([0, at(1, sector + 1), at(1, sector)]);
            triangles.push([south, at(rings - 1, sector), at(rings - 1, sector + 1)]);
        }
        for ring in 1..rings - 1 {
            for sector in 0..sectors {
                let (a, b, c, d) =
                    (at(ring, sector), at(ring, sector + 1), at(ring + 1, sector), at(ring + 1, sector + 1));
                triangles.push([a, b, d]);
                triangles.push([a, d, c]);
            }
        }
        MeshData { positions, triangles, ..MeshData::default() }
    }

    #[test]
    fn a_closed_sphere_mesh_is_hit_like_a_sphere_and_contains_its_centre() {
        let mesh = TriangleMesh::new(sphere_mesh(24), true).unwrap();
        assert!(mesh.report().closed, "{:?}", mesh.report());
        let ray = Ray::new(Vec3A::new(0.0, 0.0, -5.0), Vec3A::Z);
        let hit = mesh.intersect(&ray, f32::INFINITY).unwrap();
        assert!((hit.t - 4.0).abs() < 0.01, "{}", hit.t);
        let surface = mesh.surface(&ray, &hit);
        assert!(surface.shading_normal.normalize().z < -0.99);
        let mut hits = 0;
        let _ = mesh.for_each_hit(&ray, f32::INFINITY, &mut |_| {
            hits += 1;
            ControlFlow::Continue(())
        });
        assert_eq!(hits, 2);
        assert!(mesh.contains(Vec3A::ZERO) && !mesh.contains(Vec3A::splat(2.0)));
        assert!(mesh.occluded(&ray, f32::INFINITY) && !mesh.occluded(&ray, 3.9));
    }

    #[test]
    fn a_small_sphere_mesh_is_convex_and_a_large_one_is_not_checked() {
        // Every vertex on the sphere, every face a flat band of its hull.
        use super::super::mesh_data::CONVEX_CHECK_MAX_TRIANGLES;
        use super::super::{Reentry, Shape};
        let small = TriangleMesh::new(sphere_mesh(8), false).unwrap();
        assert!(small.report().convex, "{:?}", small.report());
        assert_eq!(Shape::Mesh(std::sync::Arc::new(small)).reentry(), Reentry::Inwards);
        let large = TriangleMesh::new(sphere_mesh(34), false).unwrap();
        assert!(large.triangle_count() > CONVEX_CHECK_MAX_TRIANGLES, "{}", large.triangle_count());
        assert!(large.report().closed && !large.report().convex, "{:?}", large.report());
        assert_eq!(Shape::Mesh(std::sync::Arc::new(large)).reentry(), Reentry::Possible);
    }
}
