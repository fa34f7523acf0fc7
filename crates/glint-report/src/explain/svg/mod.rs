//! `glint explain --format svg`: one sample's rays drawn into an orthographic view of the scene
//! (top, side or front), over the outlines of the objects, so a student sees the path the light
//! takes: camera, R and T rays coloured by kind and as wide as the share of the sample they
//! carry, hit points with their normals, mu1 -> mu2 at each refraction, "TIR" where the light
//! was trapped, and the L edges to the lights styled free, attenuated or blocked.

mod feelers;
mod markup;
mod outline;
mod style;
mod view;

pub use view::View;

use super::Explained;
use glint_core::explain::{HitNode, RayEnd, RayNode};
use glint_core::integrator::{Interface, RayKind};
use glint_core::light::Light;
use glint_core::math::{Vec2, Vec3A};
use glint_core::scene::{ObjectId, Scene};
use markup::Markup;
use outline::Outline;
use view::Frame;

/// Space around the plot, and above it for the title.
const MARGIN: f32 = 20.0;
const TITLE_HEIGHT: f32 = 56.0;
const LEGEND_HEIGHT: f32 = 72.0;
/// The strip under the plot that holds the scale bar.
const SCALE_BAR_HEIGHT: f32 = 22.0;
/// The largest plot, in pixels.
const PLOT_FIT: Vec2 = Vec2::new(760.0, 540.0);
/// The plot's padding, as a share of the drawn extent.
const PADDING: f32 = 0.1;
/// How long a unit normal is drawn.
const NORMAL_PIXELS: f32 = 22.0;
const FONT: &str = r#"font-size="12""#;
const SMALL_FONT: &str = r#"font-size="10.5""#;

pub fn svg(explained: &Explained, view: View) -> String {
    let scene = explained.scene;
    let Some(tree) = explained.explanation.trees.get(explained.sample) else {
        return Markup::default().finish(Vec2::new(2.0 * MARGIN, 2.0 * MARGIN), "no such sample");
    };
    let slice_depth = slice_depth(tree, view);
    let outlines: Vec<Option<Outline>> =
        scene.primitives().iter().map(|primitive| Outline::of(primitive, view, slice_depth)).collect();
    let frame = frame(scene, tree, view, &outlines);
    let plot = frame.pixel_size();
    let size = Vec2::new(
        (plot.x + 2.0 * MARGIN).max(800.0),
        TITLE_HEIGHT + plot.y + SCALE_BAR_HEIGHT + MARGIN + LEGEND_HEIGHT,
    );

    let mut markup = Markup::default();
    markup.rect(Vec2::ZERO, size, r#"fill="white""#);
    title(&mut markup, explained, tree, view);
    markup.raw(&format!(
        r#"<clipPath id="plot"><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}"/></clipPath>"#,
        frame.top_left.x, frame.top_left.y, plot.x, plot.y
    ));
    markup.rect(frame.top_left, plot, r##"fill="none" stroke="#d1d5db""##);
    markup.raw(r#"<g clip-path="url(#plot)">"#);
    let face_on = objects(&mut markup, scene, &frame, &outlines);
    for node in tree.walk() {
        if let RayEnd::Hit(hit) = &node.end {
            feelers::feelers(&mut markup, scene, &frame, view, hit, explained.all_samples);
        }
    }
    let mut tags = Tags::default();
    let mut shared_labels = Vec::new();
    for node in tree.walk() {
        shared_labels.extend(ray(&mut markup, &frame, view, node, &mut tags));
    }
    // Labels of rays that may run side by side (a dispersive split's bands) go last, each
    // in a free place clear of the hit tags and of each other.
    for (at, label, color) in shared_labels {
        let at = tags.place(at);
        markup.text(at, &label, &format!(r#"{SMALL_FONT} fill="{color}" text-anchor="middle""#));
    }
    lights(&mut markup, scene, &frame, view);
    camera(&mut markup, &frame, view, tree);
    markup.raw("</g>");
    scale_bar(&mut markup, &frame);
    if !face_on.is_empty() {
        let note = format!("{} seen face-on: it fills the view", face_on.join(", "));
        let at = Vec2::new(frame.top_left.x + 6.0, frame.top_left.y + plot.y - 8.0);
        markup.text(at, &note, &format!(r#"{SMALL_FONT} fill="{}""#, style::QUIET_TEXT));
    }
    legend(&mut markup, Vec2::new(MARGIN, TITLE_HEIGHT + plot.y + SCALE_BAR_HEIGHT + MARGIN));
    markup.finish(size, &title_text(explained, view))
}

fn title_text(explained: &Explained, view: View) -> String {
    let explanation = explained.explanation;
    format!(
        "{}: pixel ({}, {}), sample {} of {}, {} view",
        explained.scene_name,
        explanation.x,
        explanation.y,
        explained.sample,
        explanation.trees.len(),
        view.name()
    )
}

fn title(markup: &mut Markup, explained: &Explained, tree: &RayNode, view: View) {
    let [right, up, along] = view.axis_names();
    markup.text(
        Vec2::new(MARGIN, 22.0),
        &title_text(explained, view),
        &format!(r#"font-size="14" font-weight="bold" fill="{}""#, style::TEXT),
    );
    let summary = format!(
        "{right} to the right, {up} up, looking along {along}; {} rays, {} shadow feelers; this sample returns {}",
        tree.size(),
        tree.feelers(),
        super::rgb(tree.color)
    );
    markup.text(Vec2::new(MARGIN, 40.0), &summary, &format!(r#"{FONT} fill="{}""#, style::QUIET_TEXT));
}

/// Where planes are cut for drawing: the mean depth of the tree's hit points (of the camera
/// ray's origin if there are none), so a tilted plane crosses the picture where the rays do.
fn slice_depth(tree: &RayNode, view: View) -> f32 {
    let depths: Vec<f32> = tree.walk().filter_map(RayNode::hit).map(|hit| view.depth(hit.point)).collect();
    if depths.is_empty() { view.depth(tree.origin) } else { depths.iter().sum::<f32>() / depths.len() as f32 }
}

/// The frame: every ray's ends, the outlines of the objects the rays hit, and the lights
/// that are no farther than the rays' own extent from them (a far light's L edges run off
/// the edge instead of shrinking the picture to a dot).
fn frame(scene: &Scene, tree: &RayNode, view: View, outlines: &[Option<Outline>]) -> Frame {
    let mut extent = Extent::default();
    for node in tree.walk() {
        extent.include(view.project(node.origin));
        if let Some(hit) = node.hit() {
            extent.include(view.project(hit.point));
            if let Some((low, high)) =
                outlines.get(hit.object.0 as usize).and_then(|outline| outline.as_ref()?.bounds())
            {
                extent.include(low);
                extent.include(high);
            }
        }
    }
    let span = Vec2::splat((extent.max - extent.min).max_element().max(1.0));
    let (near_min, near_max) = (extent.min - span, extent.max + span);
    for position in scene.lights().iter().filter_map(light_position) {
        let point = view.project(position);
        if point.cmpge(near_min).all() && point.cmple(near_max).all() {
            extent.include(point);
        }
    }
    Frame::fitting(extent.min, extent.max, PADDING, PLOT_FIT, Vec2::new(MARGIN, TITLE_HEIGHT))
}

/// The smallest box around the points given so far.
struct Extent {
    min: Vec2,
    max: Vec2,
}

impl Default for Extent {
    fn default() -> Self {
        Self { min: Vec2::INFINITY, max: Vec2::NEG_INFINITY }
    }
}

impl Extent {
    fn include(&mut self, point: Vec2) {
        self.min = self.min.min(point);
        self.max = self.max.max(point);
    }
}

pub(super) fn light_position(light: &Light) -> Option<Vec3A> {
    match light {
        Light::Point(point) => Some(point.position),
        Light::Spot(spot) => Some(spot.position),
        // An area light's feelers go to points spread over it: drawn to its centre.
        Light::Rect(rect) => Some(rect.position),
        Light::Disk(disk) => Some(disk.position),
        Light::Sphere(sphere) => Some(sphere.position),
        Light::Directional(_) => None,
    }
}

/// Draws every object that shows in the frame; returns the names of planes seen face-on.
fn objects(markup: &mut Markup, scene: &Scene, frame: &Frame, outlines: &[Option<Outline>]) -> Vec<String> {
    let mut face_on = Vec::new();
    for (index, outline) in outlines.iter().enumerate() {
        let Some(outline) = outline else { continue };
        let object = ObjectId(index as u32);
        let name = &scene.object(object).name;
        let material = scene.material_of(object);
        let (fill, stroke, opacity) = if !material.transparency.is_black() {
            (style::TRANSPARENT_FILL, style::TRANSPARENT_STROKE, 0.45)
        } else if !material.reflective.is_black() {
            (style::REFLECTIVE_FILL, style::REFLECTIVE_STROKE, 0.8)
        } else {
            (style::OPAQUE_FILL, style::OPAQUE_STROKE, 0.8)
        };
        let paint = format!(r#"fill="{fill}" fill-opacity="{opacity}" stroke="{stroke}" stroke-width="1.2""#);
        let label_style = format!(r#"{SMALL_FONT} fill="{stroke}" text-anchor="middle""#);
        match outline {
            Outline::Ellipse { center, radii, angle } => {
                let (low, high) = (*center - radii.max_element(), *center + radii.max_element());
                if !frame.overlaps(low, high) {
                    continue;
                }
                // The view turns counter-clockwise; SVG's y points down, so it turns clockwise.
                markup.ellipse(frame.pixel(*center), *radii * frame.scale, -angle.to_degrees(), &paint);
                markup.text(label_place(frame, center.x, high.y), name, &label_style);
            }
            Outline::Polygon { points, exact } => {
                let Some((low, high)) = outline.bounds() else { continue };
                if !frame.overlaps(low, high) {
                    continue;
                }
                let pixels: Vec<Vec2> = points.iter().map(|point| frame.pixel(*point)).collect();
                let dashes = if *exact { "" } else { r#" stroke-dasharray="5 3""# };
                markup.polygon(&pixels, &format!("{paint}{dashes}"));
                let label = if *exact { name.clone() } else { format!("{name} (bounds)") };
                markup.text(label_place(frame, (low.x + high.x) * 0.5, high.y), &label, &label_style);
            }
            Outline::Line { point, along, normal } => {
                let reach = frame.diagonal() * 2.0 + (*point - frame.min).length();
                let Some((from, to)) = frame.clip(*point - *along * reach, *point + *along * reach) else { continue };
                // The plane bounds a half-space on the side away from its normal: shade it.
                let inside = half_plane(&frame.corners(), *point, *normal);
                if inside.len() >= 3 {
                    let pixels: Vec<Vec2> = inside.iter().map(|corner| frame.pixel(*corner)).collect();
                    markup.polygon(&pixels, &format!(r#"fill="{stroke}" fill-opacity="0.12" stroke="none""#));
                }
                markup.line(frame.pixel(from), frame.pixel(to), &format!(r#"stroke="{stroke}" stroke-width="1.5""#));
                let left = if frame.pixel(from).x < frame.pixel(to).x { from } else { to };
                let at = frame.pixel(left) + Vec2::new(6.0, -5.0);
                markup.text(at, name, &format!(r#"{SMALL_FONT} fill="{stroke}""#));
            }
            Outline::FaceOn => {
                markup.rect(
                    frame.top_left,
                    frame.pixel_size(),
                    &format!(r#"fill="{fill}" fill-opacity="{}""#, opacity * 0.4),
                );
                face_on.push(format!("\"{name}\""));
            }
        }
    }
    face_on
}

/// Where an outline's name goes: just above its top, or just inside the plot's top edge
/// when the top is cut off.
fn label_place(frame: &Frame, center_x: f32, top: f32) -> Vec2 {
    let above = frame.pixel(Vec2::new(center_x, top)) - Vec2::new(0.0, 4.0);
    Vec2::new(above.x, above.y.max(frame.top_left.y + 13.0))
}

/// The part of the convex polygon `polygon` where `(q - point) . normal <= 0`: one step of
/// Sutherland and Hodgman's clipper ("Reentrant Polygon Clipping", CACM 17(1), 1974).
fn half_plane(polygon: &[Vec2], point: Vec2, normal: Vec2) -> Vec<Vec2> {
    let side = |q: Vec2| (q - point).dot(normal);
    let mut kept = Vec::new();
    for (index, &current) in polygon.iter().enumerate() {
        let next = polygon[(index + 1) % polygon.len()];
        let (here, there) = (side(current), side(next));
        if here <= 0.0 {
            kept.push(current);
        }
        if (here < 0.0) != (there < 0.0) && here != there {
            kept.push(current + (next - current) * (here / (here - there)));
        }
    }
    kept
}

/// One ray: a line from its origin to its hit (a dot there, the normal, what the surface did
/// to the light) or, when it hit nothing, to the frame's edge with an arrowhead.
/// Returns, instead of drawing it, the label of a ray with a wavelength or an absorption:
/// where it would go, the text and its colour.
fn ray(
    markup: &mut Markup,
    frame: &Frame,
    view: View,
    node: &RayNode,
    tags: &mut Tags,
) -> Option<(Vec2, String, &'static str)> {
    let color = style::ray_color(node.kind);
    let width = style::ray_width(node.weight.max_channel());
    let start = view.project(node.origin);
    let end = match &node.end {
        RayEnd::Hit(hit) => view.project(hit.point),
        RayEnd::Missed { .. } => view.project(node.origin + node.direction * (frame.diagonal() * 2.0 + 1.0)),
    };
    let missed = matches!(node.end, RayEnd::Missed { .. });
    let mut shared_label = None;
    if let Some((from, to)) = frame.clip(start, end) {
        let (from, to) = (frame.pixel(from), frame.pixel(to));
        let arrow =
            if missed { format!(r#" marker-end="url(#{})""#, style::arrow_id(node.kind)) } else { String::new() };
        markup.line(from, to, &format!(r#"stroke="{color}" stroke-width="{width:.2}" stroke-linecap="round"{arrow}"#));
        let label = ray_label(node);
        if !label.is_empty() && (to - from).length() > 30.0 {
            let across = (to - from).normalize_or_zero().perp() * 9.0;
            let at = (from + to) * 0.5 + across;
            if node.wavelength.is_some() || node.absorption.is_some() {
                shared_label = Some((at, label, color));
            } else {
                markup.text(at, &label, &format!(r#"{SMALL_FONT} fill="{color}" text-anchor="middle""#));
            }
        }
    } else if start.abs_diff_eq(end, 1.0e-6) && frame.contains(start) {
        // Straight along the view axis: a ring around where it starts.
        markup.circle(frame.pixel(start), 6.0, &format!(r#"fill="none" stroke="{color}" stroke-width="1.5""#));
    }
    if let RayEnd::Hit(hit) = &node.end {
        hit_point(markup, frame, view, node, hit, tags);
    }
    shared_label
}

/// `T2` (kind and depth) for a reflected or refracted ray, the camera ray unnamed, then what
/// only some rays have: `T2, 612.9 nm, keeps 0.25`.
fn ray_label(node: &RayNode) -> String {
    let mut parts = Vec::new();
    if node.kind != RayKind::Camera {
        parts.push(format!("{}{}", node.kind.letter(), node.depth));
    }
    if let Some(wavelength) = node.wavelength {
        parts.push(format!("{wavelength:.1} nm"));
    }
    if let Some(absorbed) = node.absorption {
        parts.push(format!("keeps {}", super::grey_or_rgb(absorbed.kept)));
    }
    parts.join(", ")
}

fn hit_point(markup: &mut Markup, frame: &Frame, view: View, node: &RayNode, hit: &HitNode, tags: &mut Tags) {
    let point = view.project(hit.point);
    if !frame.contains(point) {
        return;
    }
    let at = frame.pixel(point);
    let tip = frame.pixel(point + view.project(hit.normal) * (NORMAL_PIXELS / frame.scale));
    markup.line(at, tip, &format!(r#"stroke="{}" stroke-width="1.3""#, style::NORMAL));
    let color = style::ray_color(node.kind);
    // A ray that arrived from inside (normal flipped, no local colour) gets a hollow dot.
    let fill = if hit.inside { "white" } else { color };
    markup.circle(at, 3.5, &format!(r#"fill="{fill}" stroke="{color}" stroke-width="1.5""#));
    let tag = match &hit.interface {
        Some(Interface::Refraction { mu1, mu2 }) => Some(format!("\u{3bc} {mu1:.2}\u{2192}{mu2:.2}")),
        Some(Interface::TotalInternalReflection { mu1, mu2 }) => Some(format!("TIR {mu1:.2}\u{2192}{mu2:.2}")),
        Some(Interface::ThinSheet) => Some("thin sheet".to_string()),
        None => None,
    };
    let tag = match (tag, hit.fresnel) {
        (Some(tag), Some(reflectance)) => Some(format!("{tag}, F {}", super::grey_or_rgb(reflectance))),
        (None, Some(reflectance)) => Some(format!("F {}", super::grey_or_rgb(reflectance))),
        (tag, None) => tag,
    };
    // A rough surface's glossy rays: how many of each kind, and the lobe's roughness.
    let glossy: Vec<String> = hit
        .glossy
        .iter()
        .filter(|group| group.count > 1)
        .map(|group| format!("{} glossy {} (roughness {})", group.count, group.kind.letter(), group.roughness))
        .collect();
    let tag = match (tag, glossy.is_empty()) {
        (Some(tag), false) => Some(format!("{tag}, {}", glossy.join(", "))),
        (None, false) => Some(glossy.join(", ")),
        (tag, true) => tag,
    };
    let tag = match (tag, hit.at_depth_limit) {
        (Some(tag), true) => Some(format!("{tag}, depth limit")),
        (None, true) => Some("depth limit".to_string()),
        (tag, false) => tag,
    };
    if let Some(tag) = tag {
        // Beside the point, on the side away from the normal's tip.
        let away = (at - tip).normalize_or_zero();
        let offset =
            if away.x >= 0.0 { Vec2::new(7.0, away.y * 10.0 + 4.0) } else { Vec2::new(-7.0, away.y * 10.0 + 4.0) };
        let anchor = if away.x >= 0.0 { "start" } else { "end" };
        let place = tags.place(at + offset);
        markup.text(place, &tag, &format!(r#"{SMALL_FONT} fill="{}" text-anchor="{anchor}""#, style::TEXT));
    }
}

/// Where the hit tags went, so that two hits at almost the same place (a ray leaving the
/// glass where another entered) do not print their tags on top of each other.
#[derive(Default)]
struct Tags {
    placed: Vec<Vec2>,
}

impl Tags {
    /// `wanted`, moved down a line at a time until no earlier tag is that close.
    fn place(&mut self, wanted: Vec2) -> Vec2 {
        let mut at = wanted;
        while self.placed.iter().any(|placed| (placed.y - at.y).abs() < 12.0 && (placed.x - at.x).abs() < 70.0) {
            at.y += 12.0;
        }
        self.placed.push(at);
        at
    }
}

fn lights(markup: &mut Markup, scene: &Scene, frame: &Frame, view: View) {
    for (index, light) in scene.lights().iter().enumerate() {
        let Some(position) = light_position(light) else { continue };
        let point = view.project(position);
        if !frame.contains(point) {
            continue;
        }
        let at = frame.pixel(point);
        for step in 0..8 {
            let (sin, cos) = (step as f32 * std::f32::consts::FRAC_PI_4).sin_cos();
            let spoke = Vec2::new(cos, sin);
            markup.line(
                at + spoke * 8.0,
                at + spoke * 12.0,
                &format!(r#"stroke="{}" stroke-width="1.2""#, style::LIGHT_STROKE),
            );
        }
        markup.circle(
            at,
            6.0,
            &format!(r#"fill="{}" stroke="{}" stroke-width="1.2""#, style::LIGHT_FILL, style::LIGHT_STROKE),
        );
        // Labels go on the side with room: left of a light near the plot's right edge.
        let on_right = point.x < frame.min.x + (frame.max.x - frame.min.x) * 0.8;
        let (offset, anchor) = if on_right { (Vec2::new(15.0, 4.0), "start") } else { (Vec2::new(-15.0, 4.0), "end") };
        let style = format!(r#"{FONT} fill="{}" text-anchor="{anchor}""#, style::LIGHT_STROKE);
        markup.text(at + offset, &format!("light {index}"), &style);
    }
}

fn camera(markup: &mut Markup, frame: &Frame, view: View, tree: &RayNode) {
    let point = view.project(tree.origin);
    if !frame.contains(point) {
        return;
    }
    let at = frame.pixel(point);
    markup.rect(at - Vec2::splat(5.0), Vec2::splat(10.0), &format!(r#"fill="{}""#, style::CAMERA_RAY));
    markup.text(at + Vec2::new(9.0, 14.0), "camera", &format!(r#"{FONT} fill="{}""#, style::CAMERA_RAY));
}

/// A bar of a round length (1, 2 or 5 times a power of ten) near 80 pixels.
fn scale_bar(markup: &mut Markup, frame: &Frame) {
    let wanted = 80.0 / frame.scale;
    let power = 10.0_f32.powf(wanted.log10().floor());
    let length = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|step| step * power)
        .find(|length| *length >= wanted * 0.7)
        .unwrap_or(power);
    // Under the plot's bottom-right corner, outside the drawing, so it never covers a ray.
    let right = frame.top_left + frame.pixel_size() + Vec2::new(0.0, 14.0);
    let left = right - Vec2::new(length * frame.scale, 0.0);
    let bar = format!(r#"stroke="{}" stroke-width="1.5""#, style::TEXT);
    markup.line(left, right, &bar);
    markup.line(left - Vec2::new(0.0, 4.0), left + Vec2::new(0.0, 4.0), &bar);
    markup.line(right - Vec2::new(0.0, 4.0), right + Vec2::new(0.0, 4.0), &bar);
    let label = format!("{} {}", trim_number(length), if length == 1.0 { "unit" } else { "units" });
    let label_style = format!(r#"{SMALL_FONT} fill="{}" text-anchor="end""#, style::TEXT);
    markup.text(left + Vec2::new(-8.0, 4.0), &label, &label_style);
}

/// `2`, `0.5`, `0.02`: a round length without trailing zeros.
fn trim_number(value: f32) -> String {
    let text = format!("{value:.6}");
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn legend(markup: &mut Markup, top_left: Vec2) {
    let entries: [(&str, String); 8] = [
        ("camera ray", format!(r#"stroke="{}" stroke-width="3""#, style::CAMERA_RAY)),
        ("R: reflected ray", format!(r#"stroke="{}" stroke-width="3""#, style::REFLECTED_RAY)),
        ("T: transmitted ray", format!(r#"stroke="{}" stroke-width="3""#, style::REFRACTED_RAY)),
        ("surface normal", format!(r#"stroke="{}" stroke-width="1.3""#, style::NORMAL)),
        ("L: light visible", format!(r#"stroke="{}" stroke-width="1.4" stroke-dasharray="7 4""#, style::FEELER_FREE)),
        (
            "L: attenuated",
            format!(r#"stroke="{}" stroke-width="1.4" stroke-dasharray="3 3""#, style::FEELER_ATTENUATED),
        ),
        ("L: blocked", format!(r#"stroke="{}" stroke-width="1.4" stroke-dasharray="2 4""#, style::FEELER_BLOCKED)),
        ("width: share of the sample", format!(r#"stroke="{}" stroke-width="1.2""#, style::QUIET_TEXT)),
    ];
    for (index, (label, stroke)) in entries.iter().enumerate() {
        let column = (index % 4) as f32;
        let row = (index / 4) as f32;
        let at = top_left + Vec2::new(column * 190.0, row * 24.0 + 12.0);
        markup.line(at, at + Vec2::new(28.0, 0.0), stroke);
        markup.text(at + Vec2::new(36.0, 4.0), label, &format!(r#"{FONT} fill="{}""#, style::TEXT));
    }
    let note = "filled dot: hit from outside; hollow dot: hit from inside (normal flipped, no local colour)";
    markup.text(top_left + Vec2::new(0.0, 60.0), note, &format!(r#"{SMALL_FONT} fill="{}""#, style::QUIET_TEXT));
}

#[cfg(test)]
mod tests;
