//! `glint explain --format dot`: the tree for Graphviz, drawn as in the seed's figure: hit
//! points are nodes, R and T edges lead to the reflected and transmitted rays' hits, L edges to
//! the lights, and a ray that hits nothing ends in a background node.

use super::{
    Explained, absorption_description, fresnel_description, interface_description, rgb, wavelength_description,
};
use glint_core::explain::{RayEnd, RayNode};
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
            for light in &hit.lights {
                let Some(outcome) = light.feeler else { continue };
                let (state, style) = match outcome {
                    FeelerOutcome::Free => ("visible".to_string(), "dashed"),
                    FeelerOutcome::Attenuated(through) => {
                        (format!("{:.0}% through", 100.0 * through.max_channel()), "dashed")
                    }
                    FeelerOutcome::Blocked => ("blocked".to_string(), "dotted"),
                };
                let light_name = format!("{name}_light{}", light.light);
                let _ = writeln!(
                    out,
                    "  {light_name} [shape=plaintext label=\"light {}\\n{}\"];",
                    light.light,
                    escape(&state)
                );
                let _ = writeln!(out, "  {name} -> {light_name} [label=\"L\" style={style} arrowhead=none];");
            }
        }
    }
    for child in &ray.children {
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
