//! One sample's ray tree, in every form glint gives it: every number as JSON for tools
//! (docs/explain-schema.md), indented text in the seed's words, Graphviz DOT as in the seed's
//! figure, or the rays drawn into an SVG view of the scene. The `glint explain` command, the
//! Python module and a web page show these same documents, so they cannot disagree.

mod dot;
mod json;
mod svg;
mod text;

pub use dot::dot;
pub use json::{SCHEMA_VERSION, json};
pub use svg::{View, svg};
pub use text::text;

use glint_core::explain::{Absorbed, PixelExplanation};
use glint_core::integrator::{Interface, RayKind};
use glint_core::light::Light;
use glint_core::math::Color;
use glint_core::render::RenderSettings;
use glint_core::scene::Scene;

/// What every description of one sample needs (the JSON, the text, the DOT and the SVG).
#[derive(Clone, Copy, Debug)]
pub struct Explained<'a> {
    /// The scene file, as the user named it.
    pub scene_name: &'a str,
    pub scene: &'a Scene,
    pub settings: &'a RenderSettings,
    pub explanation: &'a PixelExplanation,
    /// Which sample's tree is shown.
    pub sample: usize,
    /// `--all-samples`: list each shadow sample of an area light and each glossy ray, where
    /// without it their group is one summary (a line, a JSON object, a badge).
    pub all_samples: bool,
}

/// `16 samples: 9 visible / 3 attenuated / 4 blocked`: an area light's samples at a hit, in
/// the SVG's badge and the DOT's light node.
pub(crate) fn sample_counts(tally: &glint_core::explain::SampleTally) -> String {
    let mut counts = format!(
        "{} samples: {} visible / {} attenuated / {} blocked",
        tally.sent() + tally.not_sent,
        tally.visible,
        tally.attenuated,
        tally.blocked
    );
    if tally.not_sent > 0 {
        counts.push_str(&format!(" / {} not sent", tally.not_sent));
    }
    counts
}

/// `(1.500 2.000 -3.000)`: a point or direction to three places.
pub(crate) fn coordinates(vector: glint_core::math::Vec3A) -> String {
    format!("({:.3} {:.3} {:.3})", vector.x, vector.y, vector.z)
}

/// `(0.123 0.456 0.789)`.
pub(crate) fn rgb(color: Color) -> String {
    let [red, green, blue] = color.to_array();
    format!("({red:.3} {green:.3} {blue:.3})")
}

/// The seed's name for a ray kind: camera, R (reflected), T (transmitted).
pub(crate) fn kind_label(kind: RayKind) -> &'static str {
    kind.letter()
}

/// How a light is placed, in words: `point at (1, 2, 3)`.
pub(crate) fn light_description(light: &Light) -> String {
    let at = |position: glint_core::math::Vec3A| format!("({} {} {})", position.x, position.y, position.z);
    match light {
        Light::Point(point) => format!("point light at {}", at(point.position)),
        Light::Spot(spot) => format!("spot light at {}", at(spot.position)),
        Light::Directional(directional) => format!("directional light along {}", at(directional.direction)),
        Light::Rect(rect) => format!("rect light at {}", at(rect.position)),
        Light::Disk(disk) => format!("disk light at {} of radius {}", at(disk.position), disk.radius),
        Light::Sphere(sphere) => format!("sphere light at {} of radius {}", at(sphere.position), sphere.radius),
    }
}

/// `refraction 1.00 -> 1.50`, `total internal reflection (1.50 -> 1.00)`, `thin sheet`.
pub(crate) fn interface_description(interface: &Interface) -> String {
    match interface {
        Interface::Refraction { mu1, mu2 } => format!("refraction {mu1:.2} -> {mu2:.2}"),
        Interface::TotalInternalReflection { mu1, mu2 } => {
            format!("total internal reflection ({mu1:.2} -> {mu2:.2}: past the critical angle)")
        }
        Interface::ThinSheet => "passes the open surface unbent (thin sheet)".to_string(),
    }
}

/// `0.041` for a grey, `(0.950 0.640 0.330)` for a colour.
pub(crate) fn grey_or_rgb(color: Color) -> String {
    let [red, green, blue] = color.to_array();
    if red == green && green == blue { format!("{red:.3}") } else { rgb(color) }
}

/// `Fresnel F 0.041`: the reflectance the hit's R ray was weighted by (F x reflective) and its
/// T ray by (1 - F) x transparency; one number for a dielectric, one a channel for a metal.
pub(crate) fn fresnel_description(reflectance: Color) -> String {
    format!("Fresnel F {}", grey_or_rgb(reflectance))
}

/// `wavelength 612.9 nm`: the one wavelength a ray carries after a dispersive refraction.
pub(crate) fn wavelength_description(wavelength_nm: f32) -> String {
    format!("wavelength {wavelength_nm:.1} nm")
}

/// `absorbed over 2.000: keeps (0.250 0.250 0.250)`: the length a ray travelled inside an
/// absorbing medium and the share of its light left (already in its weight).
pub(crate) fn absorption_description(absorbed: &Absorbed) -> String {
    if absorbed.length.is_finite() {
        format!("absorbed over {:.3}: keeps {}", absorbed.length, rgb(absorbed.kept))
    } else {
        format!("absorbed over an endless path (it hit nothing): keeps {}", rgb(absorbed.kept))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_optics_lines_name_grey_as_one_number_and_an_endless_path_in_words() {
        assert_eq!(fresnel_description(Color::gray(0.04)), "Fresnel F 0.040");
        assert_eq!(fresnel_description(Color::new(0.937, 0.713, 0.432)), "Fresnel F (0.937 0.713 0.432)");
        assert_eq!(wavelength_description(612.94), "wavelength 612.9 nm");
        let block = Absorbed { length: 2.0, kept: Color::gray(0.25) };
        assert_eq!(absorption_description(&block), "absorbed over 2.000: keeps (0.250 0.250 0.250)");
        // A ray that hit nothing inside a medium: 0.5 ^ infinity keeps nothing.
        let lost = Absorbed { length: f32::INFINITY, kept: Color::BLACK };
        assert_eq!(
            absorption_description(&lost),
            "absorbed over an endless path (it hit nothing): keeps (0.000 0.000 0.000)"
        );
    }
}
