//! The L edges of a hit: a dashed line to each light a feeler was sent to, styled by what it
//! found. An area light's samples are one edge to its centre with a badge that counts them
//! ("16 samples: 9 visible / 3 attenuated / 4 blocked"), or with `--all-samples` an edge to
//! each sample's own point on the light.

use super::markup::Markup;
use super::view::{Frame, View};
use super::{SMALL_FONT, light_position, style};
use crate::explain::sample_counts;
use glint_core::explain::{HitNode, LightGroup};
use glint_core::integrator::FeelerOutcome;
use glint_core::light::{Light, LightTarget};
use glint_core::math::{Color, Vec2, Vec3A};
use glint_core::scene::Scene;

pub(super) fn feelers(markup: &mut Markup, scene: &Scene, frame: &Frame, view: View, hit: &HitNode, all_samples: bool) {
    for group in hit.light_groups() {
        let Some(light) = scene.lights().get(group.light) else { continue };
        if group.is_sampled() && !all_samples {
            sample_badge(markup, frame, view, hit, light, &group);
            continue;
        }
        for contribution in group.samples {
            let Some(outcome) = contribution.feeler else { continue };
            // A delta light's feeler goes where the light is; an area light's sample to its
            // own point on the light.
            let target = match (group.is_sampled(), contribution.target) {
                (true, LightTarget::Point(position)) => position,
                (true, LightTarget::Direction(direction)) => far_along(frame, hit.point, direction),
                (false, _) => light_target(frame, hit, light),
            };
            let (color, dashes, label) = match outcome {
                FeelerOutcome::Free => (style::FEELER_FREE, "7 4", None),
                FeelerOutcome::Attenuated(through) => {
                    (style::FEELER_ATTENUATED, "3 3", Some(format!("x{}", amount(through))))
                }
                FeelerOutcome::Blocked => (style::FEELER_BLOCKED, "2 4", Some("blocked".to_string())),
            };
            // Sixteen labels on one light's edges would cover each other: only a delta
            // light's edge is labelled.
            let label = label.filter(|_| !group.is_sampled());
            edge(markup, frame, view, hit.point, target, (color, dashes), label.as_deref());
        }
    }
}

/// A point far along `direction` from `from`: past the frame's edge.
fn far_along(frame: &Frame, from: Vec3A, direction: Vec3A) -> Vec3A {
    from + direction.normalize_or_zero() * (frame.diagonal() * 2.0 + 1.0)
}

/// Where a feeler to a light is drawn to: the light, or for a directional light far towards it.
fn light_target(frame: &Frame, hit: &HitNode, light: &Light) -> Vec3A {
    match light {
        Light::Directional(directional) => far_along(frame, hit.point, -directional.direction),
        other => light_position(other).unwrap_or(hit.point),
    }
}

/// One line from `from` to `to` (clipped to the frame) in `(colour, dashes)`, with `label`
/// beside its middle.
fn edge(
    markup: &mut Markup,
    frame: &Frame,
    view: View,
    from: Vec3A,
    to: Vec3A,
    (color, dashes): (&str, &str),
    label: Option<&str>,
) {
    let Some((from, to)) = frame.clip(view.project(from), view.project(to)) else { return };
    let (from, to) = (frame.pixel(from), frame.pixel(to));
    markup.line(from, to, &format!(r#"stroke="{color}" stroke-width="1.4" stroke-dasharray="{dashes}""#));
    if let Some(label) = label {
        let middle = (from + to) * 0.5 + Vec2::new(4.0, -4.0);
        markup.text(middle, label, &format!(r#"{SMALL_FONT} fill="{color}""#));
    }
}

/// An area light's samples at a hit: one edge to its centre, styled as visible where any
/// sample saw it, attenuated where some light got through, blocked otherwise, and a badge
/// with the counts.
fn sample_badge(markup: &mut Markup, frame: &Frame, view: View, hit: &HitNode, light: &Light, group: &LightGroup) {
    let tally = group.tally();
    if tally.sent() == 0 {
        return;
    }
    let style = if tally.visible > 0 {
        (style::FEELER_FREE, "7 4")
    } else if tally.attenuated > 0 {
        (style::FEELER_ATTENUATED, "3 3")
    } else {
        (style::FEELER_BLOCKED, "2 4")
    };
    let badge = sample_counts(&tally);
    edge(markup, frame, view, hit.point, light_target(frame, hit, light), style, Some(&badge));
}

/// `0.50` for a grey, `(0.50 0.40 0.30)` for a colour.
fn amount(color: Color) -> String {
    let [red, green, blue] = color.to_array();
    if red == green && green == blue { format!("{red:.2}") } else { crate::explain::rgb(color) }
}
