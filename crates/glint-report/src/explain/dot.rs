//! `glint explain --format dot`: the tree for Graphviz, drawn as in the seed's figure: hit
//! points are nodes, R and T edges lead to the reflected and transmitted rays' hits, L edges to
//! the lights, and a ray that hits nothing ends in a background node.

use super::{
    Explained, absorption_description, fresnel_description, interface_description, rgb, sample_counts,
    wavelength_description,
};
use glint_core::explain::{GlossyGroup, LightGroup, RayEnd, RayNode};
use glint_core::integrator::{FeelerOutcome, RayKind};
use std::fmt::Write;

pub fn dot(explained: &Explained) -> String {
    let explanation = explained.explanation;
    let mut out = String::new();
    let _ = writeln!(out, "digraph ray_tree {{");
    let _ = writeln!(
        out,
        "  label=\"{}\";",
        escape(&format!(
            "{}: pixel ({}, {}), sample {}",
            explained.scene_name, explanation.x, explanation.y, explained.sample
        ))
    );
    let _ = writeln!(
        out,
        "  labelloc=t; rankdir=TB; node [fontname=\"Helvetica\" fontsize=10]; edge [fontname=\"Helvetica\" fontsize=10];"
    );
    let _ = writeln!(out, "  eye [shape=invtriangle label=\"eye\"];");
    if let Some(tree) = explanation.trees.get(explained.sample) {
        let mut next = 0;
        let root = node(&mut out, explained, tree, &mut next);
        let _ = writeln!(out, "  eye -> {root} [label=\"camera\"];");
    }
    let _ = writeln!(out, "}}");
    out
}

/// Writes `ray`'s end and its subtree; returns the end's node name.
fn node(out: &mut String, explained: &Explained, ray: &RayNode, next: &mut usize) -> String {
    let name = format!("n{next}");
    *next += 1;
    match &ray.end {
        RayEnd::Missed { background } => {
            let mut label = format!("background\n{}", rgb(*background));
            ray_lines(&mut label, ray);
            let _ = writeln!(out, "  {name} [shape=box style=rounded label=\"{}\"];", escape(&label));
        }
        RayEnd::Hit(hit) => {
            let scene = explained.scene;
            let mut label = format!(
                "{}\n{}{}\nt = {:.3}, weight {:.3}",
                scene.object(hit.object).name,
                scene.material_name(hit.material),
                if hit.inside { ", from inside" } else { "" },
                hit.distance,
                ray.weight.max_channel()
            );
            ray_lines(&mut label, ray);
            if let Some(interface) = &hit.interface {
                label.push('\n');
                label.push_str(&interface_description(interface));
            }
            if let Some(reflectance) = hit.fresnel {
                label.push('\n');
                label.push_str(&fresnel_description(reflectance));
            }
            if hit.at_depth_limit {
                label.push_str("\ndepth limit");
            }
            let _ = writeln!(out, "  {name} [shape=ellipse label=\"{}\"];", escape(&label));
            for group in hit.light_groups() {
                if group.is_sampled() && !explained.all_samples {
                    sample_group(out, &name, &group);
                    continue;
                }
                for light in group.samples {
                    let Some(outcome) = light.feeler else { continue };
                    let (state, style) = feeler_style(outcome);
                    let light_name = if group.is_sampled() {
                        format!("{name}_light{}_sample{}", light.light, light.sample)
                    } else {
                        format!("{name}_light{}", light.light)
                    };
                    let title = if group.is_sampled() {
                        format!("light {} sample {}", light.light, light.sample)
                    } else {
                        format!("light {}", light.light)
                    };
                    let _ = writeln!(
                        out,
                        "  {light_name} [shape=plaintext label=\"{}\\n{}\"];",
                        escape(&title),
                        escape(&state)
                    );
                    let _ = writeln!(out, "  {name} -> {light_name} [label=\"L\" style={style} arrowhead=none];");
                }
            }
        }
    }
    let groups = ray.hit().map_or(&[][..], |hit| hit.glossy.as_slice());
    for (index, child) in ray.children.iter().enumerate() {
        let group = groups.iter().find(|group| group.count > 1 && group.children().contains(&index));
        if let Some(group) = group.filter(|_| !explained.all_samples) {
            if group.first_child == index {
                glossy_group(out, &name, ray, group, next);
            }
            continue;
        }
        let child_name = node(out, explained, child, next);
        let letter = match child.kind {
            RayKind::Reflected => "R",
            RayKind::Refracted => "T",
            RayKind::Camera => "camera",
        };
        let _ = writeln!(out, "  {name} -> {child_name} [label=\"{letter}\"];");
    }
    name
}

/// A feeler's outcome in words, and the edge's style.
fn feeler_style(outcome: FeelerOutcome) -> (String, &'static str) {
    match outcome {
        FeelerOutcome::Free => ("visible".to_string(), "dashed"),
        FeelerOutcome::Attenuated(through) => (format!("{:.0}% through", 100.0 * through.max_channel()), "dashed"),
        FeelerOutcome::Blocked => ("blocked".to_string(), "dotted"),
    }
}

/// An area light's samples at the hit `hit_name` as one node and one L edge: "16 samples:
/// 9 visible / 3 attenuated / 4 blocked"; dotted when every feeler was blocked.
fn sample_group(out: &mut String, hit_name: &str, group: &LightGroup) {
    let tally = group.tally();
    if tally.sent() == 0 {
        return;
    }
    let light_name = format!("{hit_name}_light{}", group.light);
    let label = format!("light {}\n{}\nmean {:.2}", group.light, sample_counts(&tally), tally.mean());
    let _ = writeln!(out, "  {light_name} [shape=plaintext label=\"{}\"];", escape(&label));
    let style = if tally.blocked == tally.sent() { "dotted" } else { "dashed" };
    let _ = writeln!(out, "  {hit_name} -> {light_name} [label=\"L x{}\" style={style} arrowhead=none];", tally.sent());
}

/// A hit's glossy rays of one kind as one node: how many, the lobe, what they found.
fn glossy_group(out: &mut String, hit_name: &str, parent: &RayNode, group: &GlossyGroup, next: &mut usize) {
    let name = format!("n{next}");
    *next += 1;
    let tally = group.tally(parent);
    let label = format!(
        "{} glossy {} rays\nroughness {}\n{} hit, {} missed\nmean returned {}",
        group.count,
        group.kind.letter(),
        group.roughness,
        tally.hits,
        tally.misses,
        rgb(tally.mean_returned)
    );
    let _ = writeln!(out, "  {name} [shape=box style=dashed label=\"{}\"];", escape(&label));
    let _ = writeln!(out, "  {hit_name} -> {name} [label=\"{} x{}\"];", group.kind.letter(), group.count);
}

/// The lines of a ray's own that only some rays have: its wavelength and what the medium it
/// crossed absorbed.
fn ray_lines(label: &mut String, ray: &RayNode) {
    if let Some(wavelength) = ray.wavelength {
        label.push('\n');
        label.push_str(&wavelength_description(wavelength));
    }
    if let Some(absorbed) = &ray.absorption {
        label.push('\n');
        label.push_str(&absorption_description(absorbed));
    }
}

/// Escapes a label for a DOT string (newlines become `\n`).
fn escape(text: &str) -> String {
    text.replace('\\', "\\\\").replace('"', "\\\"").replace('\n', "\\n")
}
