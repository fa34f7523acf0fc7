//! How often rays that start together stay together: the measurement behind the packet
//! tracer's design in docs/performance.md ("what the next 2x would take").
//!
//! Every pixel of a render is explained ([`glint_core::explain::explain_pixel`], the render's
//! own code, so the trees are the rendered ones), and the samples of each block of
//! `BLOCK x BLOCK` pixels form a group, as a tracer that carries a group's rays in lockstep
//! would hold them. A ray's path is the list of what each ray on its way from the camera
//! met: its kind (camera, reflected, refracted), the object hit or a miss, and whether it
//! arrived from inside. Rays of one group with the same path would make one packet that meets
//! the same object at every step; a shadow feeler's packet is its hit's path and its light.
//!
//! Usage: `cargo run --release -p glint-scene --example sample_coherence -- SCENE WIDTH HEIGHT
//! SAMPLES_PER_AXIS BLOCK`, for example `examples/whitted.toml 1920 1080 3 1` for each pixel's
//! 3 x 3 samples at the size of the POV-Ray comparison, or `examples/glass-stack.toml 1920
//! 1080 1 2` for 2 x 2 pixels at one sample each.

use glint_core::explain::{RayEnd, RayNode, explain_pixel};
use glint_core::integrator::RayKind;
use glint_core::render::RenderSettings;
use std::collections::HashMap;
use std::error::Error;
use std::path::PathBuf;

/// What a ray met: its kind, the object it hit (`None` for a miss), and whether from inside.
type Step = (RayKind, Option<u32>, bool);

/// How many rays of the scene's groups took each path, for the rays of the trees and for
/// the feelers (whose key adds the light).
#[derive(Debug, Default)]
struct GroupPaths {
    tree_rays: HashMap<Vec<Step>, u32>,
    feelers: HashMap<(Vec<Step>, usize), u32>,
}

impl GroupPaths {
    /// Counts `node` and its descendants, `path` being the steps before it.
    fn add_tree(&mut self, node: &RayNode, path: &mut Vec<Step>) {
        let step = match &node.end {
            RayEnd::Missed { .. } => (node.kind, None, false),
            RayEnd::Hit(hit) => (node.kind, Some(hit.object.0), hit.inside),
        };
        path.push(step);
        *self.tree_rays.entry(path.clone()).or_default() += 1;
        if let RayEnd::Hit(hit) = &node.end {
            for light in hit.lights.iter().filter(|light| light.feeler.is_some()) {
                *self.feelers.entry((path.clone(), light.light)).or_default() += 1;
            }
        }
        for child in &node.children {
            self.add_tree(child, path);
        }
        path.pop();
    }
}

/// Rays counted in packets: how many, in how many packets, and how many in full ones.
#[derive(Debug, Default)]
struct Packing {
    rays: u64,
    packets: u64,
    in_full_packets: u64,
}

impl Packing {
    fn add(&mut self, sizes: impl Iterator<Item = u32>, full: u64) {
        for size in sizes {
            self.rays += u64::from(size);
            self.packets += 1;
            if u64::from(size) == full {
                self.in_full_packets += u64::from(size);
            }
        }
    }

    fn report(&self, name: &str, full: u64) {
        let share = 100.0 * self.in_full_packets as f64 / self.rays.max(1) as f64;
        println!(
            "{name}: {} rays in {} packets, {:.2} rays a packet; {share:.1} % of the rays in packets of all {full}",
            self.rays,
            self.packets,
            self.rays as f64 / self.packets.max(1) as f64,
        );
    }
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("sample_coherence: {error}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn Error>> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let [scene, width, height, samples_per_axis, block] = arguments.as_slice() else {
        return Err("usage: sample_coherence SCENE WIDTH HEIGHT SAMPLES_PER_AXIS BLOCK".into());
    };
    let loaded = glint_scene::load_file(&PathBuf::from(scene))?;
    let (width, height, samples_per_axis, block): (u32, u32, u32, u32) =
        (width.parse()?, height.parse()?, samples_per_axis.parse()?, block.parse()?);
    let settings = RenderSettings { width, height, samples_per_axis, ..loaded.built.settings.clone() };
    settings.validate()?;
    if block == 0 {
        return Err("BLOCK must be at least 1".into());
    }
    let full = u64::from(samples_per_axis).pow(2).saturating_mul(u64::from(block).pow(2));
    let (mut tree_rays, mut feelers) = (Packing::default(), Packing::default());
    for top in (0..settings.height).step_by(block as usize) {
        for left in (0..settings.width).step_by(block as usize) {
            let mut group = GroupPaths::default();
            for y in top..top.saturating_add(block).min(settings.height) {
                for x in left..left.saturating_add(block).min(settings.width) {
                    for tree in explain_pixel(&loaded.built.scene, &settings, x, y)?.trees {
                        group.add_tree(&tree, &mut Vec::new());
                    }
                }
            }
            tree_rays.add(group.tree_rays.into_values(), full);
            feelers.add(group.feelers.into_values(), full);
        }
    }
    println!(
        "{scene}, {width}x{}, {samples_per_axis} x {samples_per_axis} samples, groups of {block} x {block} pixels",
        settings.height
    );
    tree_rays.report("camera, reflected and refracted rays", full);
    feelers.report("shadow feelers", full);
    Ok(())
}
