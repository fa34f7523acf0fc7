//! `glint render --stats` and the Python module's render statistics: what the render did,
//! as a table for people or JSON for scripts.

use crate::spawn_bound::SpawnBound;
use glint_core::bvh::TraversalStats;
use glint_core::render::{PixelSampling, RenderStats};
use glint_scene::SceneFormat;
use std::fmt::Write;
use std::time::Duration;

/// When a command reached its first moments, as times since its process started (the
/// command measures them; a caller without a process start, as the Python module, passes
/// the default and the report leaves them out).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StartupTimes {
    pub scene_loaded: Option<Duration>,
    /// `None` when no tile was rendered (every tile came from a checkpoint).
    pub first_tile: Option<Duration>,
}

/// What a course asks of a render, worked out from the counters.
struct Derived {
    /// Mean and largest number of tree rays (camera, R, T) per pixel.
    mean_tree: f64,
    largest_tree: u64,
    /// Shares of the shadow feelers.
    free: f64,
    attenuated: f64,
    blocked: f64,
    /// Rays spawned per hit (feelers, R and T, glossy ones included), against the seed's
    /// n + 2 with n counting feelers.
    spawned_per_hit: f64,
    bound_per_hit: usize,
}

impl Derived {
    fn of(stats: &RenderStats, bound: &SpawnBound) -> Self {
        let rays = &stats.rays;
        let share = |count: u64| if rays.shadow > 0 { count as f64 / rays.shadow as f64 } else { 0.0 };
        Self {
            mean_tree: if rays.pixels > 0 { rays.tree_rays() as f64 / rays.pixels as f64 } else { 0.0 },
            largest_tree: rays.most_tree_rays_per_pixel,
            free: share(rays.shadow_free),
            attenuated: share(rays.shadow_attenuated),
            blocked: share(rays.shadow_blocked),
            spawned_per_hit: if rays.hits > 0 {
                (rays.shadow + rays.reflected + rays.refracted) as f64 / rays.hits as f64
            } else {
                0.0
            },
            bound_per_hit: bound.per_hit(),
        }
    }
}

/// Per ray of a kind: BVH nodes visited and items (objects, triangles) tested.
fn per_ray(traversal: &TraversalStats, rays: u64) -> (f64, f64) {
    if rays == 0 {
        return (0.0, 0.0);
    }
    (traversal.nodes as f64 / rays as f64, traversal.items as f64 / rays as f64)
}

/// The kinds of ray with their traversal work: label, rays, work.
fn traversal_rows(stats: &RenderStats) -> [(&'static str, u64, TraversalStats); 4] {
    let rays = &stats.rays;
    [
        ("camera", rays.camera, rays.camera_traversal),
        ("reflected (R)", rays.reflected, rays.reflected_traversal),
        ("refracted (T)", rays.refracted, rays.refracted_traversal),
        ("shadow feelers (L)", rays.shadow, rays.shadow_traversal),
    ]
}

/// Rows of the ray table: label and count.
fn ray_rows(stats: &RenderStats) -> [(&'static str, u64); 5] {
    let rays = &stats.rays;
    [
        ("camera", rays.camera),
        ("reflected (R)", rays.reflected),
        ("refracted (T)", rays.refracted),
        ("shadow feelers (L)", rays.shadow),
        ("continued past false hits", rays.continued),
    ]
}

/// Depths that have rays, for the by-depth table: depth, all rays, refracted ones.
fn depth_rows(stats: &RenderStats) -> impl Iterator<Item = (usize, u64, u64)> + '_ {
    let rays = &stats.rays;
    (0..=rays.deepest as usize).map(|depth| (depth, rays.by_depth[depth], rays.refracted_by_depth[depth]))
}

/// The statistics as a table; `bound` is the scene's most rays a hit may spawn.
pub fn table(stats: &RenderStats, format: SceneFormat, bound: &SpawnBound, startup: &StartupTimes) -> String {
    let rays = &stats.rays;
    let total = rays.total().max(1) as f64;
    let mut out = String::new();
    let _ = writeln!(out, "scene format          {}", format.name());
    let _ = writeln!(
        out,
        "image                 {}x{}, {} samples per pixel",
        stats.width, stats.height, stats.samples_per_pixel
    );
    let _ = writeln!(out, "threads               {} ({} tiles)", stats.threads, stats.tiles);
    let _ = writeln!(out, "rays                  {:>14}   share", "count");
    for (label, count) in ray_rows(stats) {
        let _ = writeln!(out, "  {label:<26}{:>10}  {:>5.1}%", group(count), 100.0 * count as f64 / total);
    }
    let _ = writeln!(out, "  {:<26}{:>10}", "total", group(rays.total()));
    let _ = writeln!(out, "rays by depth   {:>14}  {:>12}  {:>12}", "all", "R", "T");
    let widest = depth_rows(stats).map(|(_, count, _)| count).max().unwrap_or(1).max(1);
    for (depth, count, refracted) in depth_rows(stats) {
        let bar = "#".repeat(((count as f64 / widest as f64) * 30.0).round() as usize);
        let (reflected, refracted) = if depth == 0 { (0, 0) } else { (count - refracted, refracted) };
        let _ = writeln!(
            out,
            "  {depth:>2}  {:>20}  {:>12}  {:>12}  {bar}",
            group(count),
            group(reflected),
            group(refracted)
        );
    }
    let derived = Derived::of(stats, bound);
    let _ = writeln!(
        out,
        "tree rays per pixel         {:.2} on average, {} at most",
        derived.mean_tree, derived.largest_tree
    );
    let _ = writeln!(
        out,
        "shadow feelers              {:.1}% free, {:.1}% attenuated, {:.1}% blocked",
        100.0 * derived.free,
        100.0 * derived.attenuated,
        100.0 * derived.blocked
    );
    if rays.shadow_interpolated > 0 {
        let _ = writeln!(
            out,
            "shadow samples blended      {} (adaptive area lights: between agreeing corners, no feeler)",
            group(rays.shadow_interpolated)
        );
    }
    let _ = writeln!(out, "rays spawned per hit        {:.3} ({})", derived.spawned_per_hit, bound.description());
    if stats.rays.camera_traversal.nodes > 0 || stats.rays.camera_traversal.items > 0 {
        let _ = writeln!(out, "BVH work per ray            {:>10}  {:>10}", "nodes", "tests");
        for (label, count, traversal) in traversal_rows(stats) {
            let (nodes, items) = per_ray(&traversal, count);
            let _ = writeln!(out, "  {label:<26}{nodes:>10.2}  {items:>10.2}");
        }
    }
    if let PixelSampling::Adaptive { threshold } = stats.sampling {
        let pixels = u64::from(stats.width) * u64::from(stats.height);
        let _ = writeln!(
            out,
            "adaptive sampling           threshold {threshold}: {} of {} pixels supersampled ({:.1}%), {:.2} camera rays per pixel",
            group(rays.supersampled_pixels),
            group(pixels),
            100.0 * rays.supersampled_pixels as f64 / pixels.max(1) as f64,
            rays.camera as f64 / pixels.max(1) as f64
        );
    }
    if let PixelSampling::NoiseTarget { target } = stats.sampling {
        let pixels = u64::from(stats.width) * u64::from(stats.height);
        let _ = writeln!(
            out,
            "noise target                {target}: {} of {} pixels settled before {} samples ({:.1}%), {:.2} camera rays per pixel",
            group(rays.settled_pixels),
            group(pixels),
            stats.samples_per_pixel,
            100.0 * rays.settled_pixels as f64 / pixels.max(1) as f64,
            rays.camera as f64 / pixels.max(1) as f64
        );
    }
    if rays.glossy > 0 {
        let _ = writeln!(
            out,
            "glossy rays (in R and T)    {} ({:.1}% of R and T)",
            group(rays.glossy),
            100.0 * rays.glossy as f64 / (rays.reflected + rays.refracted).max(1) as f64
        );
    }
    if rays.area_shadow > 0 {
        let _ = writeln!(
            out,
            "area-light feelers (in L)   {} ({:.1}% of L)",
            group(rays.area_shadow),
            100.0 * rays.area_shadow as f64 / rays.shadow.max(1) as f64
        );
    }
    let _ = writeln!(out, "rays pruned by min_weight   {}", group(rays.pruned));
    let _ = writeln!(out, "total internal reflections  {}", group(rays.total_internal_reflections));
    let _ = writeln!(out, "deepest level reached       {}", rays.deepest);
    if rays.media_overflows > 0 {
        let _ = writeln!(out, "media stack overflows       {}", group(rays.media_overflows));
    }
    if rays.non_finite_samples > 0 {
        let _ = writeln!(out, "non-finite samples (black)  {}", group(rays.non_finite_samples));
    }
    let _ = writeln!(out, "time                        {:.3} s", stats.elapsed.as_secs_f64());
    let _ = writeln!(out, "speed                       {:.2} Mrays/s", stats.mrays_per_second());
    for (label, moment) in [("scene loaded", startup.scene_loaded), ("first tile finished", startup.first_tile)] {
        if let Some(moment) = moment {
            let _ = writeln!(out, "{label:<28}{:.4} s after glint started", moment.as_secs_f64());
        }
    }
    out
}

/// The statistics as JSON (docs/ray-tree.md names the keys); `bound` as for [`table`].
pub fn json(stats: &RenderStats, format: SceneFormat, bound: &SpawnBound, startup: &StartupTimes) -> String {
    let rays = &stats.rays;
    let by_depth: Vec<u64> = depth_rows(stats).map(|(_, count, _)| count).collect();
    let refracted_by_depth: Vec<u64> = depth_rows(stats).map(|(_, _, refracted)| refracted).collect();
    let derived = Derived::of(stats, bound);
    let traversal: serde_json::Map<String, serde_json::Value> = traversal_rows(stats)
        .into_iter()
        .zip(["camera", "reflected", "refracted", "shadow"])
        .map(|((_, count, work), key)| {
            let (nodes, items) = per_ray(&work, count);
            (
                key.to_string(),
                serde_json::json!({
                    "nodes": work.nodes,
                    "tests": work.items,
                    "nodes_per_ray": nodes,
                    "tests_per_ray": items,
                }),
            )
        })
        .collect();
    let value = serde_json::json!({
        "scene_format": format.name(),
        "width": stats.width,
        "height": stats.height,
        "samples_per_pixel": stats.samples_per_pixel,
        "threads": stats.threads,
        "tiles": stats.tiles,
        "rays": {
            "camera": rays.camera,
            "reflected": rays.reflected,
            "refracted": rays.refracted,
            "glossy": rays.glossy,
            "shadow": rays.shadow,
            "area_shadow": rays.area_shadow,
            "continued": rays.continued,
            "total": rays.total(),
        },
        "rays_by_depth": by_depth,
        "refracted_by_depth": refracted_by_depth,
        "hits": rays.hits,
        "tree_rays_per_pixel": { "mean": derived.mean_tree, "max": derived.largest_tree },
        "shadow_feelers": {
            "free": rays.shadow_free,
            "attenuated": rays.shadow_attenuated,
            "blocked": rays.shadow_blocked,
            "interpolated": rays.shadow_interpolated,
        },
        "spawned_per_hit": {
            "measured": derived.spawned_per_hit,
            "bound": derived.bound_per_hit,
            "lights": bound.lights,
            "feelers": bound.feelers,
            "secondary": bound.secondary,
        },
        "traversal": if stats.rays.camera_traversal.nodes > 0 { serde_json::Value::Object(traversal) } else { serde_json::Value::Null },
        "pruned": rays.pruned,
        "total_internal_reflections": rays.total_internal_reflections,
        "deepest_level": rays.deepest,
        "media_stack_overflows": rays.media_overflows,
        "non_finite_samples": rays.non_finite_samples,
        "adaptive": match stats.sampling {
            PixelSampling::Adaptive { threshold } => serde_json::json!({
                "threshold": threshold,
                "supersampled_pixels": rays.supersampled_pixels,
                "camera_rays_per_pixel": rays.camera as f64 / (u64::from(stats.width) * u64::from(stats.height)).max(1) as f64,
            }),
            PixelSampling::NoiseTarget { target } => serde_json::json!({
                "noise_target": target,
                "settled_pixels": rays.settled_pixels,
                "camera_rays_per_pixel": rays.camera as f64 / (u64::from(stats.width) * u64::from(stats.height)).max(1) as f64,
            }),
            PixelSampling::Stratified => serde_json::Value::Null,
        },
        "seconds": stats.elapsed.as_secs_f64(),
        "mrays_per_second": stats.mrays_per_second(),
        "startup": {
            "scene_loaded_seconds": startup.scene_loaded.map(|moment| moment.as_secs_f64()),
            "first_tile_seconds": startup.first_tile.map(|moment| moment.as_secs_f64()),
        },
    });
    value.to_string()
}

/// 1234567 as "1,234,567".
fn group(value: u64) -> String {
    let digits = value.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (index, digit) in digits.chars().enumerate() {
        if index > 0 && (digits.len() - index).is_multiple_of(3) {
            out.push(',');
        }
        out.push(digit);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::group;

    #[test]
    fn thousands_are_grouped() {
        assert_eq!(group(0), "0");
        assert_eq!(group(999), "999");
        assert_eq!(group(1000), "1,000");
        assert_eq!(group(1_234_567), "1,234,567");
    }
}
