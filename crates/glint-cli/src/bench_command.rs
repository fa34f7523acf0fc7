//! `glint bench`: how fast the hierarchy is built and traversed on a real mesh, the figures
//! the Embree comparison in `bench/embree/` sets beside its own.

use crate::Failure;
use crate::cli::BenchArgs;
use glint_core::bvh::TraversalStats;
use glint_core::camera::Camera;
use glint_core::geometry::{Shape, TriangleMesh};
use glint_core::material::Material;
use glint_core::math::{Ray, Transform, Vec3A};
use glint_core::scene::{Scene, SceneBuilder};
use rayon::prelude::*;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Rays per unit of parallel work.
const CHUNK: usize = 1024;

/// Camera rays in packets: tiles of this many pixels square, each one packet
/// ([`Scene::nearest_in_packet`]; 8 x 8 is [`glint_core::bvh::PACKET_RAYS`]).
const PACKET_EDGE: u32 = 8;

struct Figures {
    threads: usize,
    prepare: Duration,
    hierarchy: Duration,
    primary: f64,
    /// The same camera rays in packets of a tile each.
    primary_packets: f64,
    incoherent: f64,
    occlusion: f64,
}

pub fn run(args: &BenchArgs) -> Result<(), Failure> {
    let mesh_path = args.mesh.clone().unwrap_or_else(|| "bench/.cache/models/dragon.ply".into());
    if !mesh_path.exists() && args.mesh.is_none() {
        return Err(Failure::Input(format!(
            "glint: error: `{}` is missing: run `bash bench/fetch-models.sh` first, or name a mesh with --mesh",
            mesh_path.display()
        )));
    }
    let load_started = Instant::now();
    let loaded =
        glint_io::mesh::load_mesh(&mesh_path).map_err(|error| Failure::Input(format!("glint: error: {error}")))?;
    let load_time = load_started.elapsed();
    let available = rayon::current_num_threads();
    let mut thread_counts = vec![1, available];
    thread_counts.dedup();

    let mut results = Vec::new();
    let mut scene_and_rays = None;
    for &threads in &thread_counts {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|error| Failure::Runtime(error.to_string()))?;
        let figures = pool.install(|| -> Result<Figures, Failure> {
            let mut best: Option<(glint_core::geometry::MeshBuildTimes, TriangleMesh)> = None;
            for _ in 0..args.repeat.max(1) {
                let mesh = TriangleMesh::new(loaded.data.clone(), true)
                    .map_err(|error| Failure::Input(format!("glint: error: {}: {error}", mesh_path.display())))?;
                let times = mesh.build_times();
                best = Some(match best {
                    None => (times, mesh),
                    Some((old, old_mesh)) if old.hierarchy <= times.hierarchy => (old, old_mesh),
                    Some(_) => (times, mesh),
                });
            }
            let (times, mesh) = best.ok_or_else(|| Failure::Runtime("no build ran".into()))?;
            let (scene, primary, packets, random) = match scene_and_rays.take() {
                Some(ready) => ready,
                None => prepare(mesh, args)?,
            };
            let figures = Figures {
                threads,
                prepare: times.prepare,
                hierarchy: times.hierarchy,
                primary: measure(&scene, &primary, Query::Closest, args.repeat),
                primary_packets: measure_packets(&scene, &packets, args.repeat),
                incoherent: measure(&scene, &random, Query::Closest, args.repeat),
                occlusion: measure(&scene, &random, Query::Occluded, args.repeat),
            };
            scene_and_rays = Some((scene, primary, packets, random));
            Ok(figures)
        })?;
        results.push(figures);
    }
    let Some((scene, primary, packets, random)) = scene_and_rays else {
        return Err(Failure::Runtime("nothing measured".into()));
    };
    let mesh = match &scene.primitives()[0].shape {
        Shape::Mesh(mesh) => mesh.clone(),
        _ => return Err(Failure::Runtime("the bench scene has no mesh".into())),
    };
    let checks = Checks::of(&scene, &primary, &packets, &random);
    if let Some(directory) = &args.export_rays {
        export(directory, &mesh_path, &primary, &random, &checks, args)?;
    }
    if checks.packet_differences > 0 || checks.packet_hits != checks.primary_hits {
        return Err(Failure::Runtime(format!(
            "{} camera rays found another object or distance in packets than one at a time \
             (packets hit {} times, one at a time {})",
            checks.packet_differences, checks.packet_hits, checks.primary_hits
        )));
    }
    if args.json {
        println!("{}", json(&mesh_path, &mesh, load_time, &results, &checks));
    } else {
        print!("{}", table(&mesh_path, &mesh, load_time, &results, &checks));
    }
    Ok(())
}

/// The one-mesh scene and its rays: the camera rays row by row, the same in tiles (the
/// packets), and the random rays.
type Prepared = (Scene, Vec<Ray>, Vec<Vec<Ray>>, Vec<Ray>);

/// [`Prepared`] for `mesh`.
fn prepare(mesh: TriangleMesh, args: &BenchArgs) -> Result<Prepared, Failure> {
    let bounds = glint_core::geometry::Intersect::bounds(&mesh);
    let center = (bounds.min + bounds.max) * 0.5;
    let half_diagonal = (bounds.max - bounds.min).length() * 0.5;
    // Frame the bounding sphere in a 40 degree vertical field of view, from the front.
    let fov = 40.0f32;
    let distance = 1.05 * half_diagonal / (fov.to_radians() * 0.5).sin();
    let position = center + Vec3A::new(0.0, 0.0, -distance);
    let camera =
        Camera::look_at(position, center, Vec3A::Y, fov).map_err(|error| Failure::Runtime(error.to_string()))?;
    let mut builder = SceneBuilder::new(camera);
    let material = builder.add_material(Material::default());
    builder
        .add_object("mesh", Shape::Mesh(Arc::new(mesh)), Transform::IDENTITY, material, true)
        .map_err(|error| Failure::Runtime(error.to_string()))?;
    let scene = builder.build();
    let film = camera.film_rays(args.width, args.height);
    let primary: Vec<Ray> = (0..args.height)
        .flat_map(|y| (0..args.width).map(move |x| (x, y)))
        .map(|(x, y)| film.ray(x as f32 + 0.5, y as f32 + 0.5))
        .collect();
    let mut random = Random(0x05EE_D0F6_11A7);
    let extent = bounds.max - bounds.min;
    let incoherent = (0..args.rays)
        .map(|_| {
            let origin = bounds.min + extent * Vec3A::new(random.unit(), random.unit(), random.unit());
            // Uniform on the sphere: z uniform in [-1, 1], angle uniform.
            let z = 2.0 * random.unit() - 1.0;
            let angle = std::f32::consts::TAU * random.unit();
            let ring = (1.0 - z * z).max(0.0).sqrt();
            Ray::new(origin, Vec3A::new(ring * angle.cos(), ring * angle.sin(), z))
        })
        .collect();
    let packets = in_tiles(&primary, args.width, args.height);
    Ok((scene, primary, packets, incoherent))
}

/// PCG-XSH-RR (O'Neill 2014), for reproducible random rays.
struct Random(u64);

impl Random {
    fn unit(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        let state = self.0;
        let value = (((state >> 18) ^ state) >> 27) as u32;
        let rotation = (state >> 59) as u32;
        (value.rotate_right(rotation) >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
    }
}

#[derive(Clone, Copy)]
enum Query {
    Closest,
    Occluded,
}

/// Millions of rays per second, best of `repeat` runs, on the current thread pool.
fn measure(scene: &Scene, rays: &[Ray], query: Query, repeat: usize) -> f64 {
    let mut best = Duration::MAX;
    for _ in 0..repeat.max(1) {
        let started = Instant::now();
        let hits: usize = rays
            .par_chunks(CHUNK)
            .map(|chunk| match query {
                // The intersection query (object and t), as rtcIntersect1 returns it; the
                // renderer's closest_hit adds the surface record on top.
                Query::Closest => {
                    let mut stats = TraversalStats::default();
                    chunk.iter().filter(|ray| scene.nearest(ray, f32::INFINITY, &mut stats).is_some()).count()
                }
                Query::Occluded => {
                    let mut stats = TraversalStats::default();
                    chunk.iter().filter(|ray| scene.occluded(ray, f32::INFINITY, &mut stats)).count()
                }
            })
            .sum();
        std::hint::black_box(hits);
        best = best.min(started.elapsed());
    }
    rays.len() as f64 / best.as_secs_f64() / 1e6
}

/// The camera rays (row by row) regrouped into tiles of [`PACKET_EDGE`] pixels square, each
/// tile's rays row by row: the packets of [`measure_packets`].
fn in_tiles(primary: &[Ray], width: u32, height: u32) -> Vec<Vec<Ray>> {
    let (width, height) = (width as usize, height as usize);
    let edge = PACKET_EDGE as usize;
    let mut tiles = Vec::with_capacity(width.div_ceil(edge) * height.div_ceil(edge));
    for y0 in (0..height).step_by(edge) {
        for x0 in (0..width).step_by(edge) {
            let rows = y0..(y0 + edge).min(height);
            let columns = x0..(x0 + edge).min(width);
            tiles.push(
                rows.flat_map(|y| primary[y * width + columns.start..y * width + columns.end].to_vec()).collect(),
            );
        }
    }
    tiles
}

/// Millions of rays per second through [`Scene::nearest_in_packet`], a packet at a time, best
/// of `repeat` runs, on the current thread pool.
fn measure_packets(scene: &Scene, packets: &[Vec<Ray>], repeat: usize) -> f64 {
    let rays: usize = packets.iter().map(Vec::len).sum();
    let mut best = Duration::MAX;
    for _ in 0..repeat.max(1) {
        let started = Instant::now();
        let hits: usize = packets
            .par_chunks(CHUNK / glint_core::bvh::PACKET_RAYS)
            .map(|chunk| chunk.iter().map(|packet| packet_hits(scene, packet)).sum::<usize>())
            .sum();
        std::hint::black_box(hits);
        best = best.min(started.elapsed());
    }
    rays as f64 / best.as_secs_f64() / 1e6
}

/// How many rays of one packet hit.
fn packet_hits(scene: &Scene, packet: &[Ray]) -> usize {
    let mut nearest = [None; glint_core::bvh::PACKET_RAYS];
    scene.nearest_in_packet(packet, f32::INFINITY, &mut nearest);
    nearest.iter().flatten().count()
}

/// How many rays of one packet hit, and how many find another object or distance than their
/// own query.
fn packet_outcome(scene: &Scene, packet: &[Ray]) -> (usize, usize) {
    let mut nearest = [None; glint_core::bvh::PACKET_RAYS];
    scene.nearest_in_packet(packet, f32::INFINITY, &mut nearest[..packet.len()]);
    let alone = |ray: &Ray| scene.nearest(ray, f32::INFINITY, &mut TraversalStats::default());
    let differences = packet.iter().zip(&nearest).filter(|(ray, found)| **found != alone(ray)).count();
    (nearest.iter().flatten().count(), differences)
}

/// What the rays hit, so another renderer's results can be checked against them.
struct Checks {
    primary_hits: usize,
    /// The camera rays' hits in packets: the same as one at a time.
    packet_hits: usize,
    /// Camera rays whose packet found another object or distance than the ray alone: none.
    packet_differences: usize,
    random_hits: usize,
    occluded: usize,
}

impl Checks {
    fn of(scene: &Scene, primary: &[Ray], packets: &[Vec<Ray>], random: &[Ray]) -> Self {
        let count = |rays: &[Ray], hit: &(dyn Fn(&Ray) -> bool + Sync)| rays.par_iter().filter(|ray| hit(ray)).count();
        let (packet_hits, packet_differences) = packets
            .par_iter()
            .map(|packet| packet_outcome(scene, packet))
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        Self {
            primary_hits: count(primary, &|ray| {
                scene.closest_hit(ray, f32::INFINITY, &mut TraversalStats::default()).is_some()
            }),
            packet_hits,
            packet_differences,
            random_hits: count(random, &|ray| {
                scene.closest_hit(ray, f32::INFINITY, &mut TraversalStats::default()).is_some()
            }),
            occluded: count(random, &|ray| scene.occluded(ray, f32::INFINITY, &mut TraversalStats::default())),
        }
    }
}

/// Writes `primary.bin` and `random.bin` (per ray six little-endian f32: origin, direction)
/// and `rays.json` describing them, for bench/embree/.
fn export(
    directory: &Path,
    mesh: &Path,
    primary: &[Ray],
    random: &[Ray],
    checks: &Checks,
    args: &BenchArgs,
) -> Result<(), Failure> {
    let io =
        |error: std::io::Error| Failure::Runtime(format!("cannot write rays to `{}`: {error}", directory.display()));
    std::fs::create_dir_all(directory).map_err(io)?;
    for (name, rays) in [("primary.bin", primary), ("random.bin", random)] {
        let mut bytes = Vec::with_capacity(rays.len() * 24);
        for ray in rays {
            for value in ray.origin.to_array().into_iter().chain(ray.direction.to_array()) {
                bytes.extend(value.to_le_bytes());
            }
        }
        glint_io::atomic::write_atomically(&directory.join(name), &bytes).map_err(io)?;
    }
    let description = serde_json::json!({
        "mesh": mesh.display().to_string(),
        "primary": { "file": "primary.bin", "width": args.width, "height": args.height, "hits": checks.primary_hits },
        "random": { "file": "random.bin", "count": random.len(), "hits": checks.random_hits, "occluded": checks.occluded },
    });
    let mut file = std::fs::File::create(directory.join("rays.json")).map_err(io)?;
    writeln!(file, "{description}").map_err(io)
}

fn table(path: &Path, mesh: &TriangleMesh, load: Duration, results: &[Figures], checks: &Checks) -> String {
    let mut out = format!(
        "glint bench: {} ({} triangles, {}), loaded in {:.3} s\n",
        path.display(),
        mesh.triangle_count(),
        if mesh.report().closed { "closed" } else { "open" },
        load.as_secs_f64()
    );
    out += &format!("{:<34}", "");
    for figures in results {
        out += &format!("{:>14}", format!("{} thread{}", figures.threads, if figures.threads == 1 { "" } else { "s" }));
    }
    out += "\n";
    type Row<'a> = (&'a str, Box<dyn Fn(&Figures) -> String>);
    let packets = format!("primary rays, {PACKET_EDGE}x{PACKET_EDGE} packets");
    let rows: [Row; 6] = [
        ("BVH build (s)", Box::new(|f: &Figures| format!("{:.3}", f.hierarchy.as_secs_f64()))),
        ("mesh preparation (s)", Box::new(|f: &Figures| format!("{:.3}", f.prepare.as_secs_f64()))),
        ("primary rays (Mrays/s)", Box::new(|f: &Figures| format!("{:.2}", f.primary))),
        (&packets, Box::new(|f: &Figures| format!("{:.2}", f.primary_packets))),
        ("incoherent closest hit (Mrays/s)", Box::new(|f: &Figures| format!("{:.2}", f.incoherent))),
        ("incoherent occlusion (Mrays/s)", Box::new(|f: &Figures| format!("{:.2}", f.occlusion))),
    ];
    for (label, value) in rows {
        out += &format!("{label:<34}");
        for figures in results {
            out += &format!("{:>14}", value(figures));
        }
        out += "\n";
    }
    let shape = HierarchyShape::of(mesh);
    out += &format!(
        "hierarchy: {} {}-wide nodes ({:.2} children each), {} leaves ({:.2} triangles each)\n",
        shape.nodes,
        glint_core::bvh::WIDTH,
        shape.children_per_node,
        shape.leaves,
        shape.triangles_per_leaf
    );
    out += &format!(
        "memory per triangle (bytes)       {:>14.1}\nhits: primary {}, incoherent {}, occluded {}\n",
        mesh.memory_bytes() as f64 / mesh.triangle_count() as f64,
        checks.primary_hits,
        checks.random_hits,
        checks.occluded
    );
    out
}

/// How full the wide tree is: what its memory per triangle comes from.
struct HierarchyShape {
    nodes: usize,
    leaves: usize,
    children_per_node: f64,
    triangles_per_leaf: f64,
}

impl HierarchyShape {
    fn of(mesh: &TriangleMesh) -> Self {
        let tree = mesh.bvh().tree();
        let (leaves, items) = tree.leaf_statistics();
        let nodes = tree.len();
        // Every node but the root is some node's child, as is every leaf.
        let children = (nodes + leaves).saturating_sub(1);
        Self {
            nodes,
            leaves,
            children_per_node: children as f64 / nodes.max(1) as f64,
            triangles_per_leaf: items as f64 / leaves.max(1) as f64,
        }
    }
}

fn json(path: &Path, mesh: &TriangleMesh, load: Duration, results: &[Figures], checks: &Checks) -> String {
    let runs: Vec<serde_json::Value> = results
        .iter()
        .map(|f| {
            serde_json::json!({
                "threads": f.threads,
                "bvh_build_seconds": f.hierarchy.as_secs_f64(),
                "mesh_preparation_seconds": f.prepare.as_secs_f64(),
                "primary_mrays_per_second": f.primary,
                "primary_packets_mrays_per_second": f.primary_packets,
                "incoherent_closest_mrays_per_second": f.incoherent,
                "incoherent_occlusion_mrays_per_second": f.occlusion,
            })
        })
        .collect();
    serde_json::json!({
        "mesh": path.display().to_string(),
        "triangles": mesh.triangle_count(),
        "closed": mesh.report().closed,
        "load_seconds": load.as_secs_f64(),
        "memory_bytes_per_triangle": mesh.memory_bytes() as f64 / mesh.triangle_count() as f64,
        "hierarchy": {
            "nodes": HierarchyShape::of(mesh).nodes,
            "leaves": HierarchyShape::of(mesh).leaves,
            "children_per_node": HierarchyShape::of(mesh).children_per_node,
            "triangles_per_leaf": HierarchyShape::of(mesh).triangles_per_leaf,
        },
        "runs": runs,
        "packet_edge": PACKET_EDGE,
        "hits": { "primary": checks.primary_hits, "primary_in_packets": checks.packet_hits, "incoherent": checks.random_hits, "occluded": checks.occluded },
    })
    .to_string()
}
