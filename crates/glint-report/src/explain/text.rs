//! `glint explain`'s default (`--format text`): the tree as indented text, one paragraph per
//! ray, in the seed's vocabulary.

use super::{
    Explained, absorption_description, coordinates, fresnel_description, interface_description, kind_label,
    light_description, rgb, wavelength_description,
};
use crate::spawn_bound::SpawnBound;
use glint_core::explain::{GlossyGroup, HitNode, LightGroup, RayEnd, RayNode};
use glint_core::integrator::{FeelerOutcome, LightContribution};
use glint_core::light::LightTarget;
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
    node(&mut out, explained, tree, "", "", false);
    let _ = writeln!(out);
    summary(&mut out, explained, tree);
    out
}

/// One ray and its subtree. `lead` starts the ray's own line, `indent` every line under it;
/// a `glossy` ray (one of a group, listed by --all-samples) names its direction too.
fn node(out: &mut String, explained: &Explained, ray: &RayNode, lead: &str, indent: &str, glossy: bool) {
    let weight = ray.weight.max_channel();
    let mut head = format!("{lead}{} depth {} weight {weight:.3}", kind_label(ray.kind), ray.depth);
    if glossy {
        head.push_str(&format!(", direction {}", coordinates(ray.direction)));
    }
    if let Some(wavelength) = ray.wavelength {
        head.push_str(", ");
        head.push_str(&wavelength_description(wavelength));
    }
    if let Some(time) = ray.time {
        let _ = write!(head, ", time {time:.4} (frames after the frame, in the shutter)");
    }
    let groups = ray.hit().map_or(&[][..], |hit| hit.glossy.as_slice());
    let grouped = |index: usize| groups.iter().find(|group| group.count > 1 && group.children().contains(&index));
    let drawn: Vec<usize> =
        (0..ray.children.len()).filter(|index| explained.all_samples || grouped(*index).is_none()).collect();
    let children = !drawn.is_empty();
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
    // Without --all-samples a glossy group is its summary line, in the ray's body, and only
    // the other children are drawn.
    if !explained.all_samples {
        for group in groups.iter().filter(|group| group.count > 1) {
            glossy_group_line(out, ray, group, &body, false);
        }
    }
    for (position, &index) in drawn.iter().enumerate() {
        if explained.all_samples
            && let Some(group) = grouped(index).filter(|group| group.first_child == index)
        {
            glossy_group_line(out, ray, group, &body, true);
        }
        let last = position + 1 == drawn.len();
        let (branch, under) = if last { ("└─ ", "   ") } else { ("├─ ", "│  ") };
        let glossy = groups.iter().any(|group| group.children().contains(&index));
        node(out, explained, &ray.children[index], &format!("{indent}{branch}"), &format!("{indent}{under}"), glossy);
    }
}

/// `L light 0 (rect light at (0 5 0)): 16 samples, 9 visible, 3 attenuated, 4 blocked, mean
/// 0.61; ambient ... diffuse ... specular ...`: the mean is of what got through (the largest
/// channel) over the samples that sent a feeler, and the terms are the samples' sums, the
/// light's whole share. With `all_samples`, a line for each sample follows.
fn area_light_line(out: &mut String, explained: &Explained, group: &LightGroup, body: &str) {
    let what = explained.scene.lights().get(group.light).map_or_else(|| "light".to_string(), light_description);
    let tally = group.tally();
    let sent = tally.sent();
    let _ = write!(
        out,
        "{body}L light {} ({what}): {} samples, {} visible, {} attenuated, {} blocked",
        group.light,
        group.samples.len(),
        tally.visible,
        tally.attenuated,
        tally.blocked
    );
    if tally.not_sent > 0 {
        let _ = write!(out, ", {} not sent (facing away)", tally.not_sent);
    }
    if tally.blended > 0 {
        let _ = write!(out, " ({} of them blended from agreeing corners, no feeler)", tally.blended);
    }
    if sent > 0 {
        let _ = write!(out, ", mean {:.2}", tally.mean());
    }
    if tally.visible + tally.attenuated > 0 {
        let _ = write!(
            out,
            "; ambient {} diffuse {} specular {}",
            rgb(tally.ambient),
            rgb(tally.diffuse),
            rgb(tally.specular)
        );
    }
    let _ = writeln!(out);
    if explained.all_samples {
        for sample in group.samples {
            let at = match sample.target {
                LightTarget::Point(position) => format!("at {}", coordinates(position)),
                LightTarget::Direction(direction) => format!("along {}", coordinates(direction)),
            };
            let blended = if sample.blended { " (blended from agreeing corners, no feeler)" } else { "" };
            let _ = write!(out, "{body}    sample {} {at}: {}{blended}", sample.sample, outcome(sample));
            terms(out, sample);
            let _ = writeln!(out);
        }
    }
}

/// What one feeler found, in words.
fn outcome(light: &LightContribution) -> String {
    match light.feeler {
        None => "no feeler sent (faces away, nothing to add)".to_string(),
        Some(FeelerOutcome::Free) => "visible".to_string(),
        Some(FeelerOutcome::Blocked) => "blocked (in shadow)".to_string(),
        Some(FeelerOutcome::Attenuated(through)) => {
            format!("attenuated to {:.1}% {}", 100.0 * through.max_channel(), rgb(through))
        }
    }
}

/// `; ambient ... diffuse ... specular ...` where some light got through.
fn terms(out: &mut String, light: &LightContribution) {
    if matches!(light.feeler, Some(FeelerOutcome::Free | FeelerOutcome::Attenuated(_))) {
        let _ = write!(
            out,
            "; ambient {} diffuse {} specular {}",
            rgb(light.ambient),
            rgb(light.diffuse),
            rgb(light.specular)
        );
    }
}

/// One line for a hit's glossy rays together: how many, the lobe, how many hit, their mean
/// colour and what their subtrees add; without `all_samples`, it stands for the rays.
fn glossy_group_line(out: &mut String, parent: &RayNode, group: &GlossyGroup, body: &str, all_samples: bool) {
    let rays = group.rays(parent);
    let Some(first) = rays.first() else { return };
    let tally = group.tally(parent);
    let _ = write!(
        out,
        "{body}{} glossy {} rays (roughness {}), weight {:.4} each: {} hit, {} missed; mean returned {}",
        group.count,
        kind_label(group.kind),
        group.roughness,
        first.weight.max_channel(),
        tally.hits,
        tally.misses,
        rgb(tally.mean_returned)
    );
    if !all_samples {
        let _ = write!(out, "; their subtrees add {} (--all-samples lists them)", rgb(tally.contribution));
    }
    let _ = writeln!(out);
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
    for group in hit.light_groups() {
        // An area light's samples are one line: how many saw it, and the sums they added.
        if group.is_sampled() {
            area_light_line(out, explained, &group, body);
            continue;
        }
        for light in group.samples {
            let what = explained.scene.lights().get(light.light).map_or_else(|| "light".to_string(), light_description);
            let _ = write!(out, "{body}L light {} ({what}): {}", light.light, outcome(light));
            terms(out, light);
            let _ = writeln!(out);
        }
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
    // An area light sends a hit one feeler a stratum, a rough surface its glossy rays: the
    // bound counts them, not lights and 2.
    let bound = SpawnBound::of(explained.scene);
    let per_hit = bound.per_hit();
    if bound.is_the_seeds() {
        let _ = writeln!(
            out,
            "rays spawned at hits: {spawned}; the seed's bound is n + 2 = {per_hit} per hit with n = {lights} lights, {} in all",
            hits * per_hit
        );
    } else if bound.secondary == 2 {
        let _ = writeln!(
            out,
            "rays spawned at hits: {spawned}; the bound is n + 2 = {per_hit} per hit with n = {} feelers to {lights} lights, {} in all",
            bound.feelers,
            hits * per_hit
        );
    } else {
        let _ = writeln!(
            out,
            "rays spawned at hits: {spawned}; the bound is {} + {} = {per_hit} per hit ({} feelers to {lights} lights, {} R and T rays), {} in all",
            bound.feelers,
            bound.secondary,
            bound.feelers,
            bound.secondary,
            hits * per_hit
        );
    }
}
