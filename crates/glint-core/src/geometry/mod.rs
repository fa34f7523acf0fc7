//! Shapes in their own object space, and the contract every shape keeps.
//!
//! A shape answers three questions about a ray in object space: the nearest hit
//! ([`Intersect::intersect`]), every hit ([`Intersect::for_each_hit`], for shadow feelers
//! that multiply the transparency of each surface they cross) and, for the nearest one, the
//! full surface record ([`Intersect::surface`]). Splitting "where" from "what is there" keeps
//! the closest-hit search from building records for hits it then discards.
//!
//! Adding a shape: a file with a struct implementing [`Intersect`], a variant in [`Shape`],
//! and one line in the `dispatch!` macro below.

mod axis_box;
mod capsule;
mod cone;
mod csg;
mod csg_span;
mod cylinder;
mod disk;
mod mesh;
mod mesh_data;
mod plane;
mod primitive;
mod quad;
mod sphere;
mod torus;
mod triangle;
mod triangle_blocks;
mod vertex_indices;
mod watertight;

pub use axis_box::AxisBox;
pub use capsule::Capsule;
pub use cone::Cone;
pub use csg::{Csg, CsgError, CsgOperation};
pub use cylinder::Cylinder;
pub use disk::Disk;
pub use mesh::{MeshBuildTimes, TriangleMesh};
pub use mesh_data::{MeshData, MeshError, MeshReport};
pub use plane::Plane;
pub use primitive::{Primitive, SurfaceHit, UvNeed};
pub use quad::Quad;
pub use sphere::Sphere;
pub use torus::Torus;
pub use triangle::Triangle;
pub use watertight::WatertightRay;

use crate::math::{Bounds3, Ray, Vec2, Vec3A};
use std::f32::consts::TAU;
use std::ops::ControlFlow;
use std::sync::Arc;

/// Where a ray meets a shape, before the surface record is built. `part` and `(u, v)` carry
/// what the shape needs to finish the record (a box face, barycentric coordinates).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    pub t: f32,
    pub part: u32,
    pub u: f32,
    pub v: f32,
}

impl Candidate {
    #[inline]
    pub fn at(t: f32) -> Self {
        Self { t, part: 0, u: 0.0, v: 0.0 }
    }

    /// Whether this hit comes before `other` along the ray: nearer, or at exactly the same
    /// distance and of a lower part. Where a ray passes through an edge two triangles share,
    /// both are hit at one distance; this order names the same one whichever a traversal
    /// reaches first, so a nearest hit does not depend on the hierarchy's width, its visit
    /// order or a ray packet.
    #[inline]
    pub fn precedes(&self, other: &Candidate) -> bool {
        self.t < other.t || (self.t == other.t && self.part < other.part)
    }

    /// The `t_max` for the hits that may still come before this one ([`Candidate::precedes`]):
    /// a little beyond its distance, `t (1 + 2^-21)`, at least two steps of `f32` up (for
    /// any `t` of at least `f32::MIN_POSITIVE`), so that a hit at exactly its distance is
    /// still reported. Two steps, not one: a triangle test's early rejection compares a
    /// scaled distance whose rounding differs from the distance it returns
    /// (`WatertightRay::intersect_axes`) by less than a step. Hits found in the margin are
    /// then dropped by [`Candidate::precedes`]; one product costs less than `next_up`.
    #[inline]
    pub fn reach(&self) -> f32 {
        self.t * (1.0 + 4.0 * f32::EPSILON)
    }
}

/// The surface at a hit, in object space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    /// The hit point, and a bound on its absolute error per axis (pbrt-v4, section 6.8).
    pub point: Vec3A,
    pub point_error: Vec3A,
    /// Geometric normal, pointing out of closed shapes; not necessarily unit length.
    pub normal: Vec3A,
    /// Normal for shading (interpolated on smooth triangles); on the same side as `normal`.
    pub shading_normal: Vec3A,
    /// The surface coordinates `(u, v)`, in the one convention every shape keeps, so that
    /// an image map (a glTF mesh's `TEXCOORD_0`, a POV-Ray `uv_mapping`) can rely on them:
    ///
    /// - **Range.** A bounded shape gives `(u, v)` in `[0, 1]^2` (as pbrt-v4 parametrises
    ///   its shapes, chapter 6); an unbounded extent cannot be normalised and is given in
    ///   object units (the plane, an infinite cylinder's `v`).
    /// - **Orientation.** Seen from outside (the side the normal points to), `u` grows to
    ///   the right and `v` upwards in glint's left-handed view, so an image laid on by
    ///   `(u, v)` reads unmirrored: `dp/du x dp/dv` points against the normal. Every shape
    ///   around the y axis turns `u` the same way (`around_y`): from -x (0) through -z
    ///   (1/4), +x (1/2) and +z (3/4) back to -x (1).
    /// - **Given coordinates.** A quad's and a triangle's are their author's (the edges, the
    ///   file's texture coordinates), as given.
    ///
    /// Shape by shape:
    ///
    /// | shape | u | v |
    /// |---|---|---|
    /// | sphere | around y | south pole (0) to north pole (1) |
    /// | plane (unbounded) | x, object units | z, object units |
    /// | box face | `(p - min) / (max - min)` along z on the x faces, x on the others; reversed (`1 - u`) on the -x, -y and +z faces | along y on the x and z faces, z on the y faces |
    /// | disk, cylinder's or cone's top cap | `(x + r) / 2r` across the bounding square | `(z + r) / 2r` |
    /// | cylinder's or cone's bottom cap | `(r - x) / 2r` | `(z + r) / 2r` |
    /// | cylinder's side | around y | bottom (0) to top (1); `y` itself if an end is infinite |
    /// | cone's side | around y | `y / height` |
    /// | capsule | around y | bottom pole (0) to top pole (1) |
    /// | torus | around y | around the tube from the inner equator (0) through the bottom (1/4), the outer equator (1/2) and the top (3/4) |
    /// | quad | `a`, along `edge_u` from `corner` | `b`, along `edge_v` |
    /// | triangle, mesh | the file's texture coordinates (an OBJ's `vt`, a PLY's `u`/`s`), interpolated and as given; without them barycentric `b1`, towards the second vertex | likewise; `b2`, towards the third |
    /// | CSG | its hit child's | its hit child's |
    ///
    /// A bounded shape's flat faces clamp into `[0, 1]`, which a hit point's rounding could
    /// leave by a step.
    pub uv: Vec2,
    /// Where surface patterns ([`crate::texture::PatternSpace::Surface`], the scene
    /// format's `checker`) lay their cells: the coordinates they have always read, kept so
    /// that no pattern moves. On the flat faces that lie in an axis plane of object space
    /// and have no edges of their own to measure by (a box's faces, a disk, a cylinder's or
    /// cone's caps, the plane): the point's two coordinates across the face, in object
    /// units and alike on both faces of a slab, so that a cell keeps its size whatever the
    /// shape's size. On a sphere: `u` turned its own way, from -z (0) through -x (1/4), +z
    /// (1/2) and +x (3/4), and `v` as `uv`'s. On every other surface: `uv`.
    pub pattern_uv: Vec2,
}

impl LocalHit {
    /// A hit whose surface coordinates are not computed (zero): what a shape's
    /// `surface_without_uv` gives when the material reads none. The shading normal is the
    /// geometric one.
    #[inline]
    pub fn without_uv(point: Vec3A, point_error: Vec3A, normal: Vec3A) -> Self {
        Self { point, point_error, normal, shading_normal: normal, uv: Vec2::ZERO, pattern_uv: Vec2::ZERO }
    }
}

/// The fraction of a turn around the y axis at `(x, z)`, the `u` of every shape around
/// that axis: from -x (0) through -z (1/4), +x (1/2) and +z (3/4) back to -x (1), which in
/// glint's left-handed view is to the right as one looks at the axis from outside.
#[inline]
pub(super) fn around_y(x: f32, z: f32) -> f32 {
    z.atan2(x) / TAU + 0.5
}

/// Where `value` lies between `low` and `high`, as a fraction in `[0, 1]` (clamped, since
/// a hit point's rounding can take it a little past an edge); 0 for an empty range.
#[inline]
pub(super) fn unit_fraction(value: f32, low: f32, high: f32) -> f32 {
    let extent = high - low;
    if extent > 0.0 { ((value - low) / extent).clamp(0.0, 1.0) } else { 0.0 }
}

/// The `(u, v)` of a round flat face of `radius` in a plane `y = const`, centred on the y
/// axis (a disk, a cylinder's or cone's cap): across the square that bounds it, `u` along x
/// and `v` along z, from `(0, 0)` at `(-radius, -radius)` to `(1, 1)` at `(radius, radius)`,
/// as the plane's `(x, z)` run.
#[inline]
pub(super) fn round_face_uv(point: Vec3A, radius: f32) -> Vec2 {
    Vec2::new(unit_fraction(point.x, -radius, radius), unit_fraction(point.z, -radius, radius))
}

/// The contract of a shape. All arguments and results are in the shape's object space;
/// `t` is a ray parameter, never a distance, so it survives affine maps unchanged.
pub trait Intersect {
    /// The nearest hit with `0 < t < t_max`.
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate>;

    /// Every hit with `0 < t < t_max`, in no particular order, until `visit` breaks.
    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>;

    /// Whether anything is hit with `0 < t < t_max` (any hit, not the nearest).
    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.intersect(ray, t_max).is_some()
    }

    /// The surface record of a candidate this shape returned for `ray`.
    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit;

    /// [`Intersect::surface`], except that `uv` and `pattern_uv` may be left zero: for hits
    /// whose material reads no surface coordinates. Shapes that find them by angles (a
    /// sphere's `atan2` and `acos`) or by dividing by an extent (a box's face) skip that work
    /// here; the rest of the record is the same to the bit.
    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        self.surface(ray, candidate)
    }

    /// Object-space bounds; [`Bounds3::INFINITE`] for unbounded shapes.
    fn bounds(&self) -> Bounds3;

    /// Whether the shape encloses a volume, so a ray crossing it enters or leaves a medium.
    fn is_closed(&self) -> bool;

    /// Whether `point` is strictly inside the enclosed volume (false for open shapes).
    fn contains(&self, point: Vec3A) -> bool;
}

/// Every shape glint knows (DESIGN.md principle 2: a closed set is an enum).
///
/// Its tag is one explicit byte (`repr(u8)`): every match on a shape, and there is one in
/// every test of a ray against an object, loads it and jumps, where the niche Rust would
/// otherwise find in a variant's pointers took ten instructions to decode
/// (docs/performance.md, "an explicit one-byte tag"; a primitive grows from 336 to 352
/// bytes).
#[derive(Clone, Debug, PartialEq)]
#[repr(u8)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
    Box(AxisBox),
    Triangle(Triangle),
    Mesh(Arc<TriangleMesh>),
    Cylinder(Cylinder),
    Cone(Cone),
    Disk(Disk),
    Quad(Quad),
    Capsule(Capsule),
    Torus(Torus),
    Csg(Csg),
}

/// Forwards a method to the variant: the one match that lists every shape.
macro_rules! dispatch {
    ($self:expr, $shape:ident => $call:expr) => {
        match $self {
            Shape::Sphere($shape) => $call,
            Shape::Plane($shape) => $call,
            Shape::Box($shape) => $call,
            Shape::Triangle($shape) => $call,
            Shape::Mesh($shape) => $call,
            Shape::Cylinder($shape) => $call,
            Shape::Cone($shape) => $call,
            Shape::Disk($shape) => $call,
            Shape::Quad($shape) => $call,
            Shape::Capsule($shape) => $call,
            Shape::Torus($shape) => $call,
            Shape::Csg($shape) => $call,
        }
    };
}

/// Whether a ray that starts on a shape's surface can meet that shape again: what lets a
/// shadow feeler, a reflected or a refracted ray skip the object it leaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reentry {
    /// A flat surface (a plane, a triangle, a disk, a quad): a ray that leaves it on either
    /// side never meets it again.
    Never,
    /// A convex solid (a sphere, a box, a capped cylinder or cone, a capsule, a convex mesh):
    /// a ray that leaves its surface outwards never meets it again; one that goes inwards
    /// crosses it.
    Inwards,
    /// Anything else (another mesh, a torus, a CSG, an open tube): a ray may meet it again.
    Possible,
}

impl Shape {
    /// The shape's kind as a user sees it in scene files and diagnostics.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Shape::Sphere(_) => "sphere",
            Shape::Plane(_) => "plane",
            Shape::Box(_) => "box",
            Shape::Triangle(_) => "triangle",
            Shape::Mesh(_) => "mesh",
            Shape::Cylinder(_) => "cylinder",
            Shape::Cone(_) => "cone",
            Shape::Disk(_) => "disk",
            Shape::Quad(_) => "quad",
            Shape::Capsule(_) => "capsule",
            Shape::Torus(_) => "torus",
            Shape::Csg(_) => "csg",
        }
    }

    /// Whether a ray leaving the shape's surface can meet it again. An affine placement
    /// keeps a flat shape flat and a convex one convex, so this holds in world space too.
    pub fn reentry(&self) -> Reentry {
        match self {
            Shape::Plane(_) | Shape::Triangle(_) | Shape::Disk(_) | Shape::Quad(_) => Reentry::Never,
            Shape::Sphere(_) | Shape::Box(_) | Shape::Capsule(_) => Reentry::Inwards,
            Shape::Cylinder(cylinder) if cylinder.capped => Reentry::Inwards,
            Shape::Cone(cone) if cone.capped => Reentry::Inwards,
            Shape::Mesh(mesh) if mesh.report().convex => Reentry::Inwards,
            Shape::Cylinder(_) | Shape::Cone(_) | Shape::Mesh(_) | Shape::Torus(_) | Shape::Csg(_) => Reentry::Possible,
        }
    }
}

impl Intersect for Shape {
    #[inline]
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Candidate> {
        dispatch!(self, shape => shape.intersect(ray, t_max))
    }

    #[inline]
    fn for_each_hit<F>(&self, ray: &Ray, t_max: f32, visit: &mut F) -> ControlFlow<()>
    where
        F: FnMut(Candidate) -> ControlFlow<()>,
    {
        dispatch!(self, shape => shape.for_each_hit(ray, t_max, visit))
    }

    #[inline]
    fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        dispatch!(self, shape => shape.occluded(ray, t_max))
    }

    #[inline]
    fn surface(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        dispatch!(self, shape => shape.surface(ray, candidate))
    }

    #[inline]
    fn surface_without_uv(&self, ray: &Ray, candidate: &Candidate) -> LocalHit {
        dispatch!(self, shape => shape.surface_without_uv(ray, candidate))
    }

    fn bounds(&self) -> Bounds3 {
        dispatch!(self, shape => shape.bounds())
    }

    fn is_closed(&self) -> bool {
        dispatch!(self, shape => shape.is_closed())
    }

    #[inline]
    fn contains(&self, point: Vec3A) -> bool {
        dispatch!(self, shape => shape.contains(point))
    }
}

/// Visits the one hit of a shape that has at most one (a flat shape).
#[inline]
fn visit_one<F>(hit: Option<Candidate>, visit: &mut F) -> ControlFlow<()>
where
    F: FnMut(Candidate) -> ControlFlow<()>,
{
    match hit {
        Some(candidate) => visit(candidate),
        None => ControlFlow::Continue(()),
    }
}

/// Visits the hits of a shape that has at most two, already ordered `near <= far`.
#[inline]
fn visit_pair<F>(near: Candidate, far: Candidate, t_max: f32, visit: &mut F) -> ControlFlow<()>
where
    F: FnMut(Candidate) -> ControlFlow<()>,
{
    for candidate in [near, far] {
        if candidate.t > 0.0 && candidate.t < t_max {
            visit(candidate)?;
        }
    }
    ControlFlow::Continue(())
}
