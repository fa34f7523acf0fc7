//! glint-core: a recursive (Whitted-style) ray tracer.
//!
//! The specification is the seed, lecture notes on recursive ray tracing: TraceRay with a
//! maximum depth, emissive and ambient terms, one shadow feeler per light, reflection and
//! refraction by the seed's formulas, total internal reflection, and media tracked through
//! interpenetrating transparent objects. [`integrator::Tracer::trace`] is that pseudo code.
//!
//! Modules are ordered `math -> bvh -> geometry -> accel -> texture -> material -> {light,
//! camera} -> scene -> integrator -> film -> render -> explain`; each uses only modules to its
//! left. This crate reads no files and writes to no terminal: scenes come in as values,
//! images go out as a [`film::Film`].

pub mod accel;
pub mod bvh;
pub mod camera;
pub mod explain;
pub mod film;
pub mod geometry;
pub mod integrator;
pub mod light;
pub mod material;
pub mod math;
pub mod render;
pub mod scene;
pub mod texture;
