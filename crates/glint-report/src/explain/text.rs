//! `glint explain`'s default (`--format text`): the tree as indented text, one paragraph per
//! ray, in the seed's vocabulary.

use super::{
    Explained, absorption_description, fresnel_description, interface_description, kind_label, light_description, rgb,
    wavelength_description,
};
use glint_core::explain::{HitNode, RayEnd, RayNode};
use glint_core::integrator::{FeelerOutcome, LightContribution};
use glint_core::math::Color;
use std::fmt::Write;

pub fn text(explained: &Explained) -> String {
    let explanation = explained.explanation;
    let settings = explained.settings;
    let samples = explanation.trees.len();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: pixel ({}, {}) of {}x{}, sample {} of {}, max depth {}",
        explained.scene_name,
        explanation.x,
        explanation.y,
        settings.width,
        settings.height,
        explained.sample,
        samples,
        settings.tracer.max_depth,
    );
    let Some(tree) = explanation.trees.get(explained.sample) else { return out };
    let sample_color = explanation.sample_color(explained.sample).unwrap_or(tree.color);
    let _ = writeln!(
        out,
        "sample colour {}   pixel colour {} (linear RGB)",
        rgb(sample_color),
        rgb(explanation.pixel_color)
    );
    let _ = writeln!(out);
    node(&mut out, explained, tree, "", "");
    let _ = writeln!(out);
    summary(&mut out, explained, tree);
    out
}

/// One ray and its subtree. `lead` starts the ray's own line, `indent` every line under it.
fn node(out: &mut String, explained: &Explained, ray: &RayNode, lead: &str, indent: &str) {
    let weight = ray.weight.max_channel();
    let mut head = format!("{lead}{} depth {} weight {weight:.3}", kind_label(ray.kind), ray.depth);
    if let Some(wavelength) = ray.wavelength {
        head.push_str(", ");
        head.push_str(&wavelength_description(wavelength));
    }
    if let Some(time) = ray.time {
        let _ = write!(head, ", time {time:.4} (frames after the frame, in the shutter)");
    }
    let children = !ray.children.is_empty();
    // Lines under this ray carry a bar while children follow.
    let body = format!("{indent}{}   ", if children { "│" } else { " " });
    let absorbed = ray.absorption.map(|absorbed| format!("{body}{}", absorption_description(&absorbed)));
    match &ray.end {
        RayEnd::Missed { background } => {
            let _ = writeln!(out, "{head}: hits nothing, background {}", rgb(*background));
            if let Some(absorbed) = absorbed {
                let _ = writeln!(out, "{absorbed}");
            }
        }
        RayEnd::Hit(hit) => {
            let scene = explained.scene;
            let object = &scene.object(hit.object).name;
            let material = scene.material_name(hit.material);
            let side = if hit.inside { " from inside" } else { "" };
            let _ = writeln!(out, "{head}: hits \"{object}\" ({material}){side} at distance {:.4}", hit.distance);
            if let Some(absorbed) = absorbed {
                let _ = writeln!(out, "{absorbed}");
            }
            hit_lines(out, explained, hit, &body);
        }
    }
    let _ = writeln!(out, "{body}adds {} to the sample; returns {}", rgb(ray.own_contribution()), rgb(ray.color));
    for pruned in &ray.pruned {
        let _ = writeln!(
            out,
            "{body}{} not traced: weight {:.5} is below the minimum",
            kind_label(pruned.kind),
            pruned.weight.max_channel()
        );
    }
    for (index, child) in ray.children.iter().enumerate() {
        if let Some(group) = glossy_group_at(&ray.children, index) {
            glossy_group_line(out, group, &body);
        }
        let last = index + 1 == ray.children.len();
        let (branch, under) = if last { ("└─ ", "   ") } else { ("├─ ", "│  ") };
        node(out, explained, child, &format!("{indent}{branch}"), &format!("{indent}{under}"));
    }
}

/// `L light 0 (rect light at (0 5 0)): 16 samples, 9 visible, 3 attenuated, 4 blocked, mean
/// 0.61; ambient ... diffuse ... specular ...`: the mean is of what got through (the largest
/// channel) over the samples that sent a feeler, and the terms are the samples' sums, the
/// light's whole share.
fn area_light_line(out: &mut String, explained: &Explained, samples: &[LightContribution], body: &str) {
    let first = &samples[0];
    let what = explained.scene.lights().get(first.light).map_or_else(|| "light".to_string(), light_description);
    let (mut visible, mut attenuated, mut blocked, mut through_sum) = (0u32, 0u32, 0u32, 0.0f32);
    let blended = samples.iter().filter(|sample| sample.blended && sample.feeler.is_some()).count();
    let (mut ambient, mut diffuse, mut specular) = (Color::BLACK, Color::BLACK, Color::BLACK);
    for sample in samples {
        match sample.feeler {
            None => {}
            Some(FeelerOutcome::Free) => {
                visible += 1;
                through_sum += 1.0;
            }
            Some(FeelerOutcome::Attenuated(through)) => {
                attenuated += 1;
                through_sum += through.max_channel();
            }
            Some(FeelerOutcome::Blocked) => blocked += 1,
        }
        ambient += sample.ambient;
        diffuse += sample.diffuse;
        specular += sample.specular;
    }
    let sent = visible + attenuated + blocked;
    let _ = write!(
        out,
        "{body}L light {} ({what}): {} samples, {visible} visible, {attenuated} attenuated, {blocked} blocked",
        first.light,
        samples.len()
    );
    if sent < samples.len() as u32 {
        let _ = write!(out, ", {} not sent (facing away)", samples.len() as u32 - sent);
    }
    if blended > 0 {
        let _ = write!(out, " ({blended} of them blended from agreeing corners, no feeler)");
    }
    if sent > 0 {
        let _ = write!(out, ", mean {:.2}", through_sum / sent as f32);
    }
    if visible + attenuated > 0 {
        let _ = write!(out, "; ambient {} diffuse {} specular {}", rgb(ambient), rgb(diffuse), rgb(specular));
    }
    let _ = writeln!(out);
}

/// The glossy rays of a hit that start at child `index`: a run of two or more children of one
/// kind and wavelength (a smooth surface sends one of each kind, a dispersive split one a
/// wavelength), or `None` where no run starts there.
fn glossy_group_at(children: &[RayNode], index: usize) -> Option<&[RayNode]> {
    let first = &children[index];
    let same = |other: &RayNode| other.kind == first.kind && other.wavelength == first.wavelength;
    if index > 0 && same(&children[index - 1]) {
        return None;
    }
    let length = children[index..].iter().take_while(|child| same(child)).count();
    (length > 1).then(|| &children[index..index + length])
}

/// One line for a hit's glossy rays together: how many, how many hit, and their mean colour.
fn glossy_group_line(out: &mut String, group: &[RayNode], body: &str) {
    let hits = group.iter().filter(|child| child.hit().is_some()).count();
    let mut mean = glint_core::math::Color::BLACK;
    for child in group {
        mean += child.color;
    }
    mean = mean * (1.0 / group.len() as f32);
    let _ = writeln!(
        out,
        "{body}{} glossy {} rays, weight {:.4} each: {hits} hit, {} missed; mean returned {}",
        group.len(),
        kind_label(group[0].kind),
        group[0].weight.max_channel(),
        group.len() - hits,
        rgb(mean)
    );
}

fn hit_lines(out: &mut String, explained: &Explained, hit: &HitNode, body: &str) {
    match hit.local {
        Some(local) => {
            let _ = writeln!(
                out,
                "{body}local colour: surface {}, emissive and ambient {}",
                rgb(local.surface_color),
                rgb(local.emissive_and_ambient)
            );
        }
        None => {
            let _ = writeln!(out, "{body}no local colour (seed: none inside a transparent object)");
        }
    }
    let mut lights = hit.lights.as_slice();
    while let Some(first) = lights.first() {
        // An area light's samples are one line: how many saw it, and the sums they added.
        if first.samples > 1 {
            let count = lights.iter().take_while(|light| light.light == first.light).count();
            let (samples, rest) = lights.split_at(count);
            area_light_line(out, explained, samples, body);
            lights = rest;
            continue;
        }
        lights = &lights[1..];
        let light = first;
        let what = explained.scene.lights().get(light.light).map_or_else(|| "light".to_string(), light_description);
        let seen = match light.feeler {
            None => "no feeler sent (faces away, nothing to add)".to_string(),
            Some(FeelerOutcome::Free) => "visible".to_string(),
            Some(FeelerOutcome::Blocked) => "blocked (in shadow)".to_string(),
            Some(FeelerOutcome::Attenuated(through)) => {
                format!("attenuated to {:.1}% {}", 100.0 * through.max_channel(), rgb(through))
            }
        };
        let _ = write!(out, "{body}L light {} ({what}): {seen}", light.light);
        if matches!(light.feeler, Some(FeelerOutcome::Free | FeelerOutcome::Attenuated(_))) {
            let _ = write!(
                out,
                "; ambient {} diffuse {} specular {}",
                rgb(light.ambient),
                rgb(light.diffuse),
                rgb(light.specular)
            );
        }
        let _ = writeln!(out);
    }
    if let Some(interface) = &hit.interface {
        let _ = writeln!(out, "{body}{}", interface_description(interface));
    }
    if let Some(reflectance) = hit.fresnel {
        let _ = writeln!(out, "{body}{}", fresnel_description(reflectance));
    }
    if hit.false_hits > 0 {
        let _ = writeln!(out, "{body}passed {} false hit(s) inside a higher-priority medium", hit.false_hits);
    }
    if hit.at_depth_limit {
        let _ = writeln!(out, "{body}at the depth limit: no reflected or refracted ray");
    }
}

/// The tree's size and the seed's cost of n + 2 rays per hit.
fn summary(out: &mut String, explained: &Explained, tree: &RayNode) {
    let count = |kind| tree.walk().filter(|node| node.kind == kind).count();
    let hits = tree.walk().filter(|node| node.hit().is_some()).count();
    let lights = explained.scene.lights().len();
    let spawned: usize = tree.walk().map(|node| node.children.len()).sum::<usize>() + tree.feelers();
    let _ = writeln!(
        out,
        "tree: {} rays (camera 1, R {}, T {}), {} hits, {} shadow feelers, deepest level {}",
        tree.size(),
        count(glint_core::integrator::RayKind::Reflected),
        count(glint_core::integrator::RayKind::Refracted),
        hits,
        tree.feelers(),
        tree.walk().map(|node| node.depth).max().unwrap_or(0),
    );
    // An area light sends a hit one feeler a stratum: n counts feelers, not lights.
    let feelers: usize = explained.scene.lights().iter().map(|light| light.feelers() as usize).sum();
    if feelers == lights {
        let _ = writeln!(
            out,
            "rays spawned at hits: {spawned}; the seed's bound is n + 2 = {} per hit with n = {lights} lights, {} in all",
            lights + 2,
            hits * (lights + 2)
        );
    } else {
        let _ = writeln!(
            out,
            "rays spawned at hits: {spawned}; the bound is n + 2 = {} per hit with n = {feelers} feelers to {lights} lights, {} in all",
            feelers + 2,
            hits * (feelers + 2)
        );
    }
}
