//! Vectors, colours, rays, transforms and the optics formulas of the seed.
//!
//! Everything here is plain arithmetic with no knowledge of scenes; every other module of
//! glint-core may use it.

pub mod absorption;
mod bounds;
mod color;
pub mod float;
pub mod fresnel;
pub mod lobe;
pub mod motion;
pub mod optics;
mod ray;
pub mod roots;
mod spawn;
pub mod spectrum;
pub mod srgb;
mod transform;

pub use bounds::Bounds3;
pub use color::Color;
pub use glam::{Affine3A, Mat3A, Mat4, Vec2, Vec3, Vec3A};
pub use ray::Ray;
pub use spawn::{offset_ray_origin, spawn_ray, spawn_ray_to};
pub use transform::{Transform, TransformError};
