//! The picture's colours and strokes, one place to change them. Ray colours follow the
//! seed's figure's letters: the camera ray, R (reflected), T (transmitted), L (to a light).

use glint_core::integrator::RayKind;

pub const CAMERA_RAY: &str = "#1f2937";
pub const REFLECTED_RAY: &str = "#2563eb";
pub const REFRACTED_RAY: &str = "#059669";
pub const FEELER_FREE: &str = "#d97706";
pub const FEELER_ATTENUATED: &str = "#db2777";
pub const FEELER_BLOCKED: &str = "#9ca3af";
pub const NORMAL: &str = "#7c3aed";
pub const LIGHT_FILL: &str = "#facc15";
pub const LIGHT_STROKE: &str = "#a16207";
pub const TRANSPARENT_FILL: &str = "#a5f3fc";
pub const TRANSPARENT_STROKE: &str = "#0891b2";
pub const REFLECTIVE_FILL: &str = "#e5e7eb";
pub const REFLECTIVE_STROKE: &str = "#4b5563";
pub const OPAQUE_FILL: &str = "#f5f5f4";
pub const OPAQUE_STROKE: &str = "#78716c";
pub const TEXT: &str = "#111827";
pub const QUIET_TEXT: &str = "#4b5563";

/// The arrowhead markers the document defines, by id suffix and colour.
pub const ARROW_COLORS: [(&str, &str); 3] =
    [("camera", CAMERA_RAY), ("reflected", REFLECTED_RAY), ("refracted", REFRACTED_RAY)];

pub fn ray_color(kind: RayKind) -> &'static str {
    match kind {
        RayKind::Camera => CAMERA_RAY,
        RayKind::Reflected => REFLECTED_RAY,
        RayKind::Refracted => REFRACTED_RAY,
    }
}

pub fn arrow_id(kind: RayKind) -> &'static str {
    match kind {
        RayKind::Camera => "arrow-camera",
        RayKind::Reflected => "arrow-reflected",
        RayKind::Refracted => "arrow-refracted",
    }
}

/// A ray's stroke width: 1.2 px for a ray that carries nothing up to 4 px for one that
/// carries all of the sample, so the branches that matter stand out.
pub fn ray_width(weight: f32) -> f32 {
    1.2 + 2.8 * weight.clamp(0.0, 1.0)
}
