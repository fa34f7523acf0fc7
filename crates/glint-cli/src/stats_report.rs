//! `--stats`: what the render did, as a table for people or JSON for scripts.

use glint_core::render::RenderStats;
use glint_scene::SceneFormat;
use std::fmt::Write;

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

/// Depths that have rays, for the by-depth table.
fn depth_rows(stats: &RenderStats) -> impl Iterator<Item = (usize, u64)> + '_ {
    stats.rays.by_depth.iter().copied().enumerate().take(stats.rays.deepest as usize + 1)
}

pub fn table(stats: &RenderStats, format: SceneFormat) -> String {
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
    let _ = writeln!(out, "camera, R and T rays by depth");
    let widest = depth_rows(stats).map(|(_, count)| count).max().unwrap_or(1).max(1);
    for (depth, count) in depth_rows(stats) {
        let bar = "#".repeat(((count as f64 / widest as f64) * 30.0).round() as usize);
        let _ = writeln!(out, "  {depth:>2}  {:>14}  {bar}", group(count));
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
    out
}

pub fn json(stats: &RenderStats, format: SceneFormat) -> String {
    let rays = &stats.rays;
    let by_depth: Vec<u64> = depth_rows(stats).map(|(_, count)| count).collect();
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
            "shadow": rays.shadow,
            "continued": rays.continued,
            "total": rays.total(),
        },
        "rays_by_depth": by_depth,
        "pruned": rays.pruned,
        "total_internal_reflections": rays.total_internal_reflections,
        "deepest_level": rays.deepest,
        "media_stack_overflows": rays.media_overflows,
        "non_finite_samples": rays.non_finite_samples,
        "seconds": stats.elapsed.as_secs_f64(),
        "mrays_per_second": stats.mrays_per_second(),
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
