use crate::decode::Fields;
use crate::decode::values::{Bound, number_in, vec3};
use crate::diagnostic::{Diagnostics, Span};
use crate::document::Node;
use glint_core::math::Vec3A;

/// `[camera]`: a pinhole camera.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraDto {
    pub position: Vec3A,
    pub look_at: Vec3A,
    pub up: Vec3A,
    /// Vertical field of view in degrees.
    pub fov: f32,
    /// Where to point at if the camera as a whole is invalid.
    pub anchor: Span,
}

pub fn decode(node: &Node, diagnostics: &mut Diagnostics) -> Option<CameraDto> {
    let mut fields = Fields::of(node, "[camera]", diagnostics)?;
    let position = fields.required("position", diagnostics).and_then(|n| vec3(n, diagnostics));
    let look_at = fields.required("look_at", diagnostics).and_then(|n| vec3(n, diagnostics));
    let up = fields.optional("up").map_or(Some(Vec3A::Y), |n| vec3(n, diagnostics));
    let fov = fields
        .optional("fov")
        .map_or(Some(45.0), |n| number_in(n, Bound::Exclusive(0.0), Bound::Exclusive(180.0), diagnostics));
    let anchor = fields.anchor();
    fields.finish(diagnostics);
    Some(CameraDto { position: position?, look_at: look_at?, up: up?, fov: fov?, anchor })
}
