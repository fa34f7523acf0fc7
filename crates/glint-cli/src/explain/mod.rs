//! `glint explain`'s outputs: one sample's ray tree as text, JSON, Graphviz DOT or an SVG
//! view of the scene.

pub mod dot;
pub mod svg;
pub mod text;

use glint_core::integrator::{Interface, RayKind};
use glint_core::light::Light;
use glint_core::math::Color;

pub use glint_report::explain::Explained;

/// `(0.123 0.456 0.789)`.
pub fn rgb(color: Color) -> String {
    let [red, green, blue] = color.to_array();
    format!("({red:.3} {green:.3} {blue:.3})")
}

/// The seed's name for a ray kind: camera, R (reflected), T (transmitted).
pub fn kind_label(kind: RayKind) -> &'static str {
    kind.letter()
}

/// How a light is placed, in words: `point at (1, 2, 3)`.
pub fn light_description(light: &Light) -> String {
    let at = |position: glint_core::math::Vec3A| format!("({} {} {})", position.x, position.y, position.z);
    match light {
        Light::Point(point) => format!("point light at {}", at(point.position)),
        Light::Spot(spot) => format!("spot light at {}", at(spot.position)),
        Light::Directional(directional) => format!("directional light along {}", at(directional.direction)),
    }
}

/// `refraction 1.00 -> 1.50`, `total internal reflection (1.50 -> 1.00)`, `thin sheet`.
pub fn interface_description(interface: &Interface) -> String {
    match interface {
        Interface::Refraction { mu1, mu2 } => format!("refraction {mu1:.2} -> {mu2:.2}"),
        Interface::TotalInternalReflection { mu1, mu2 } => {
            format!("total internal reflection ({mu1:.2} -> {mu2:.2}: past the critical angle)")
        }
        Interface::ThinSheet => "passes the open surface unbent (thin sheet)".to_string(),
    }
}
