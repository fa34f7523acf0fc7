//! `glint explain --format json` and the Python module's `Scene.explain`: the tree with
//! every number, for tools. The schema is documented in
//! docs/explain-schema.md; bump [`SCHEMA_VERSION`] with any change a reader would notice.

use super::Explained;
use glint_core::explain::{GlossyGroup, HitNode, LightGroup, RayEnd, RayNode};
use glint_core::integrator::{FeelerOutcome, Interface, LightContribution, RayKind};
use glint_core::light::{Light, LightTarget};
use glint_core::math::{Color, Vec3A};
use serde_json::{Value, json};

/// The version of docs/explain-schema.md this writes.
pub const SCHEMA_VERSION: u32 = 3;

pub fn json(explained: &Explained) -> Value {
    let explanation = explained.explanation;
    let settings = explained.settings;
    let scene = explained.scene;
    let lights: Vec<Value> = scene.lights().iter().enumerate().map(|(index, light)| light_json(index, light)).collect();
    json!({
        "schema": "glint-explain",
        "version": SCHEMA_VERSION,
        "scene": explained.scene_name,
        "image": {
            "width": settings.width,
            "height": settings.height,
            "samples_per_pixel": settings.samples_per_axis * settings.samples_per_axis,
            "max_depth": settings.tracer.max_depth,
            "min_weight": settings.tracer.min_weight,
        },
        "pixel": {
            "x": explanation.x,
            "y": explanation.y,
            "color": rgb(explanation.pixel_color),
        },
        "sample": {
            "index": explained.sample,
            "color": explanation.sample_color(explained.sample).map(rgb),
        },
        "lights": lights,
        "tree": explanation.trees.get(explained.sample).map(|tree| node(explained, tree)),
    })
}

fn rgb(color: Color) -> Value {
    json!(color.to_array())
}

fn vector(vector: Vec3A) -> Value {
    json!(vector.to_array())
}

fn kind(kind: RayKind) -> &'static str {
    match kind {
        RayKind::Camera => "camera",
        RayKind::Reflected => "reflected",
        RayKind::Refracted => "refracted",
    }
}

fn light_json(index: usize, light: &Light) -> Value {
    match light {
        Light::Point(point) => json!({ "index": index, "kind": "point", "position": vector(point.position) }),
        Light::Spot(spot) => {
            json!({ "index": index, "kind": "spot", "position": vector(spot.position), "direction": vector(spot.direction) })
        }
        Light::Directional(directional) => {
            json!({ "index": index, "kind": "directional", "direction": vector(directional.direction) })
        }
        Light::Rect(rect) => json!({
            "index": index, "kind": "rect", "position": vector(rect.position),
            "u": vector(rect.u), "v": vector(rect.v), "samples": rect.sampling.samples_per_axis,
        }),
        Light::Disk(disk) => json!({
            "index": index, "kind": "disk", "position": vector(disk.position), "normal": vector(disk.normal),
            "radius": disk.radius, "samples": disk.sampling.samples_per_axis,
        }),
        Light::Sphere(sphere) => json!({
            "index": index, "kind": "sphere", "position": vector(sphere.position),
            "radius": sphere.radius, "samples": sphere.sampling.samples_per_axis,
        }),
    }
}

fn node(explained: &Explained, ray: &RayNode) -> Value {
    let mut value = json!({
        "kind": kind(ray.kind),
        "depth": ray.depth,
        "origin": vector(ray.origin),
        "direction": vector(ray.direction),
        "coefficient": rgb(ray.coefficient),
        "weight": rgb(ray.weight),
        "color": rgb(ray.color),
        "contribution": rgb(ray.own_contribution()),
        "pruned": ray.pruned.iter().map(|pruned| json!({ "kind": kind(pruned.kind), "weight": rgb(pruned.weight) })).collect::<Vec<_>>(),
        "children": ray.children.iter().map(|child| node(explained, child)).collect::<Vec<_>>(),
    });
    // Only rays that have them carry these keys, so a tree without the optics of issue 30
    // reads as it always did.
    if let Some(wavelength) = ray.wavelength {
        value["wavelength"] = json!(wavelength);
    }
    if let Some(absorbed) = ray.absorption {
        value["absorption"] = json!({ "length": absorbed.length, "kept": rgb(absorbed.kept) });
    }
    match &ray.end {
        RayEnd::Missed { background } => {
            value["end"] = json!("missed");
            value["background"] = rgb(*background);
        }
        RayEnd::Hit(hit) => {
            value["end"] = json!("hit");
            value["hit"] = hit_json(explained, hit);
            // Only a rough surface's hit has glossy groups.
            if !hit.glossy.is_empty() {
                value["hit"]["glossy"] = hit.glossy.iter().map(|group| glossy_json(ray, group)).collect();
            }
        }
    }
    value
}

fn hit_json(explained: &Explained, hit: &HitNode) -> Value {
    let scene = explained.scene;
    let mut value = json!({
        "object": { "index": hit.object.0, "name": scene.object(hit.object).name },
        "material": { "index": hit.material.0, "name": scene.material_name(hit.material) },
        "distance": hit.distance,
        "point": vector(hit.point),
        "normal": vector(hit.normal),
        "inside": hit.inside,
        "false_hits": hit.false_hits,
        "local": hit.local.map(|local| json!({
            "surface_color": rgb(local.surface_color),
            "emissive_and_ambient": rgb(local.emissive_and_ambient),
        })),
        "lights": hit.light_groups().map(|group| light_group(&group, explained.all_samples)).collect::<Vec<_>>(),
        "interface": hit.interface.map(|interface| match interface {
            Interface::Refraction { mu1, mu2 } => json!({ "kind": "refraction", "mu1": mu1, "mu2": mu2 }),
            Interface::TotalInternalReflection { mu1, mu2 } => {
                json!({ "kind": "total_internal_reflection", "mu1": mu1, "mu2": mu2 })
            }
            Interface::ThinSheet => json!({ "kind": "thin_sheet" }),
        }),
        "at_depth_limit": hit.at_depth_limit,
    });
    if let Some(reflectance) = hit.fresnel {
        value["fresnel"] = rgb(reflectance);
    }
    value
}

/// One light's entry at a hit: a delta light's one record as it always was, or an area
/// light's samples as one group, listed one by one with `all_samples`.
fn light_group(group: &LightGroup, all_samples: bool) -> Value {
    if !group.is_sampled() {
        return group.samples.first().map_or(Value::Null, light_contribution);
    }
    let tally = group.tally();
    let mut value = json!({
        "light": group.light,
        "samples": group.samples.len(),
        "visible": tally.visible,
        "attenuated": tally.attenuated,
        "blocked": tally.blocked,
        "not_sent": tally.not_sent,
        "blended": tally.blended,
        "mean": tally.mean(),
        "transmittance": rgb(tally.mean_transmittance()),
        "ambient": rgb(tally.ambient),
        "diffuse": rgb(tally.diffuse),
        "specular": rgb(tally.specular),
        "total": rgb(tally.total()),
    });
    if all_samples {
        value["sample_list"] = group.samples.iter().map(listed_sample).collect();
    }
    value
}

/// One sample of an area light in a group's `sample_list`: its record and where it went.
fn listed_sample(sample: &LightContribution) -> Value {
    let mut value = light_contribution(sample);
    match sample.target {
        LightTarget::Point(position) => value["point"] = vector(position),
        LightTarget::Direction(direction) => value["direction"] = vector(direction),
    }
    value
}

/// A hit's glossy rays of one kind: how many, the lobe, and which of the children they are.
fn glossy_json(parent: &RayNode, group: &GlossyGroup) -> Value {
    let tally = group.tally(parent);
    let weight = group.rays(parent).first().map_or(Color::BLACK, |ray| ray.weight);
    json!({
        "kind": kind(group.kind),
        "count": group.count,
        "roughness": group.roughness,
        "weight": rgb(weight),
        "hits": tally.hits,
        "missed": tally.misses,
        "mean_returned": rgb(tally.mean_returned),
        "contribution": rgb(tally.contribution),
        "rays": group.children().collect::<Vec<_>>(),
    })
}

fn light_contribution(light: &LightContribution) -> Value {
    let (feeler, through) = match light.feeler {
        None => (Value::Null, Value::Null),
        Some(FeelerOutcome::Free) => (json!("free"), rgb(Color::WHITE)),
        Some(FeelerOutcome::Attenuated(through)) => (json!("attenuated"), rgb(through)),
        Some(FeelerOutcome::Blocked) => (json!("blocked"), rgb(Color::BLACK)),
    };
    let mut value = json!({
        "light": light.light,
        "feeler": feeler,
        "transmittance": through,
        "ambient": rgb(light.ambient),
        "diffuse": rgb(light.diffuse),
        "specular": rgb(light.specular),
    });
    // A light sampled by several feelers names each one's sample; a light of one feeler
    // (every point, spot and directional light) keeps the record as it always was.
    if light.samples > 1
        && let Value::Object(fields) = &mut value
    {
        fields.insert("sample".to_owned(), json!(light.sample));
        fields.insert("samples".to_owned(), json!(light.samples));
        // An adaptive area light's stratum that took its corners' blend: no feeler was cast.
        if light.blended {
            fields.insert("blended".to_owned(), json!(true));
        }
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contribution(sample: u32, samples: u32) -> LightContribution {
        LightContribution {
            light: 2,
            sample,
            samples,
            target: LightTarget::Point(Vec3A::new(1.0, 2.0, 3.0)),
            feeler: Some(FeelerOutcome::Free),
            blended: false,
            ambient: Color::BLACK,
            diffuse: Color::WHITE,
            specular: Color::BLACK,
        }
    }

    #[test]
    fn a_light_of_one_feeler_keeps_its_record_and_a_sampled_one_names_each_sample() {
        let one = light_contribution(&contribution(0, 1));
        let keys: Vec<&str> =
            one.as_object().into_iter().flat_map(|fields| fields.keys()).map(String::as_str).collect();
        assert_eq!(keys, ["ambient", "diffuse", "feeler", "light", "specular", "transmittance"]);
        let third_of_four = light_contribution(&contribution(2, 4));
        assert_eq!(third_of_four["sample"], json!(2));
        assert_eq!(third_of_four["samples"], json!(4));
        assert_eq!(third_of_four["light"], json!(2));
    }
}
