#!/usr/bin/env python3
"""Embree 4 (through embreex) on the mesh and rays of `glint bench`.

Measures, like `glint bench`, with 1 thread and with all threads:
  - BVH build: EmbreeScene + TriangleMesh (the geometry buffers) + rtcCommitScene, best of --repeat;
  - primary rays (Mrays/s): closest hit of DIR/primary.bin;
  - incoherent closest hit (Mrays/s): DIR/random.bin;
  - incoherent occlusion (Mrays/s): the same rays, any hit, t_max infinite.
Rays come from `glint bench --export-rays DIR` (per ray six little-endian f32: origin, direction), so both
renderers trace identical rays; Embree's hit counts are checked against DIR/rays.json.

How threads are set: embreex's EmbreeDevice always calls rtcNewDevice(NULL), so no "threads=N" config
string can be passed. Embree (pthread_getaffinity_np) and TBB (sched_getaffinity) size their thread pools
from the process's CPU affinity, so each thread count runs in its own worker process whose affinity is
set to that many CPUs before embreex is imported. EmbreeScene.run traces one ray at a time
(rtcIntersect1 / rtcOccluded1 in a loop) with the GIL released, so the N-thread ray figures use N Python
threads calling run on chunks of the rays, pulled from a shared counter; the build is Embree's own
(TBB-parallel) rtcCommitScene.

Usage:
  embree_bench.py --rays DIR [--mesh PLY] [--repeat 3] [--threads 1,2] [--json]
      runs one worker process per thread count and prints their results (a table, or one JSON list);
  embree_bench.py --worker --threads N --rays DIR [--mesh PLY] [--repeat 3]
      one thread count in this process (pinned to N CPUs); prints one JSON object.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

CHUNK = 16384  # rays per run() call when several threads share the work


# ----------------------------------------------------------------------------------------------- PLY
_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


def read_ply(path):
    """Vertices (V, 3) float32 and triangles (T, 3) int32 of a PLY file: binary (either byte order) or
    ascii. Polygons with more than three corners are split into fans."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError(f"{path}: not a PLY file")
    body_start = data.index(b"\n", end) + 1
    header = data[:end].decode("ascii", "replace").splitlines()
    fmt = None
    elements = []  # (name, count, [(name, type) or (name, ('list', count_type, item_type))])
    for line in header:
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            if words[1] == "list":
                elements[-1][2].append((words[4], ("list", _PLY_TYPES[words[2]], _PLY_TYPES[words[3]])))
            else:
                elements[-1][2].append((words[2], _PLY_TYPES[words[1]]))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise ValueError(f"{path}: unknown PLY format {fmt!r}")
    if fmt == "ascii":
        return _read_ply_ascii(path, data[body_start:], elements)
    order = "<" if fmt == "binary_little_endian" else ">"
    offset = body_start
    vertices = triangles = None
    for name, count, props in elements:
        if all(not isinstance(t, tuple) for _, t in props):
            dtype = np.dtype([(p, order + t) for p, t in props])
            table = np.frombuffer(data, dtype, count, offset)
            offset += dtype.itemsize * count
            if name == "vertex":
                vertices = np.stack([table["x"], table["y"], table["z"]], axis=1).astype(np.float32)
            continue
        if name != "face":
            raise ValueError(f"{path}: list properties are only supported on faces")
        triangles, offset = _read_faces_binary(data, offset, count, props, order, path)
    if vertices is None or triangles is None:
        raise ValueError(f"{path}: no vertex or face element")
    return vertices, triangles


def _read_faces_binary(data, offset, count, props, order, path):
    lists = [i for i, (_, t) in enumerate(props) if isinstance(t, tuple)]
    names = [p for p, _ in props]
    index_prop = next((i for i in lists if names[i] in ("vertex_indices", "vertex_index")), lists[0])
    # Fast path: every face is a triangle, so each face record has one fixed size.
    fields = []
    for i, (p, t) in enumerate(props):
        if isinstance(t, tuple):
            fields.append((f"n{i}", order + t[1]))
            fields.append((f"v{i}", order + t[2], (3,)))
        else:
            fields.append((f"s{i}", order + t))
    dtype = np.dtype(fields)
    if offset + dtype.itemsize * count <= len(data):
        table = np.frombuffer(data, dtype, count, offset)
        if all((table[f"n{i}"] == 3).all() for i in lists):
            return table[f"v{index_prop}"].astype(np.int32), offset + dtype.itemsize * count
    # General path: faces of any size, split into fans.
    triangles = []
    for _ in range(count):
        polygon = None
        for i, (p, t) in enumerate(props):
            if isinstance(t, tuple):
                n_type, item = np.dtype(order + t[1]), np.dtype(order + t[2])
                n = int(np.frombuffer(data, n_type, 1, offset)[0])
                offset += n_type.itemsize
                items = np.frombuffer(data, item, n, offset)
                offset += item.itemsize * n
                if i == index_prop:
                    polygon = items
            else:
                offset += np.dtype(t).itemsize
        for k in range(1, len(polygon) - 1):
            triangles.append((polygon[0], polygon[k], polygon[k + 1]))
    return np.array(triangles, np.int32).reshape(-1, 3), offset


def _read_ply_ascii(path, body, elements):
    lines = iter(body.decode("ascii").splitlines())
    vertices = triangles = None
    for name, count, props in elements:
        rows = [next(lines).split() for _ in range(count)]
        if name == "vertex":
            names = [p for p, _ in props]
            columns = [names.index(c) for c in ("x", "y", "z")]
            vertices = np.array([[float(r[c]) for c in columns] for r in rows], np.float32).reshape(-1, 3)
        elif name == "face":
            if len(props) != 1:
                raise ValueError(f"{path}: ascii faces with more than the index list are not supported")
            tris = []
            for r in rows:
                polygon = [int(x) for x in r[1:1 + int(r[0])]]
                tris += [(polygon[0], polygon[k], polygon[k + 1]) for k in range(1, len(polygon) - 1)]
            triangles = np.array(tris, np.int32).reshape(-1, 3)
    if vertices is None or triangles is None:
        raise ValueError(f"{path}: no vertex or face element")
    return vertices, triangles


# ----------------------------------------------------------------------------------------------- rays
def read_rays(path, expected):
    raw = np.fromfile(path, dtype="<f4")
    if raw.size != expected * 6:
        raise ValueError(f"{path}: {raw.size // 6} rays, rays.json says {expected}")
    raw = raw.reshape(-1, 6)
    return np.ascontiguousarray(raw[:, :3]), np.ascontiguousarray(raw[:, 3:])


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


# ----------------------------------------------------------------------------------------------- worker
def worker(args):
    threads = args.threads_n
    allowed = sorted(os.sched_getaffinity(0))
    if threads > len(allowed):
        raise SystemExit(f"embree_bench: {threads} threads asked, only {len(allowed)} CPUs allowed")
    cpus = allowed[:threads]
    # Before embreex (Embree and TBB) is loaded: they size their thread pools from this mask.
    os.sched_setaffinity(0, cpus)
    import concurrent.futures
    import itertools
    from importlib.metadata import version
    import embreex.rtcore as rtc
    import embreex.rtcore_scene as rtcs
    import embreex.mesh_construction as mc

    described = json.load(open(os.path.join(args.rays, "rays.json")))
    width, height = described["primary"]["width"], described["primary"]["height"]
    primary = read_rays(os.path.join(args.rays, described["primary"]["file"]), width * height)
    random = read_rays(os.path.join(args.rays, described["random"]["file"]), described["random"]["count"])
    mesh = args.mesh or described.get("mesh") or "bench/.cache/models/dragon.ply"
    vertices, triangles = read_ply(mesh)
    vertices = np.ascontiguousarray(vertices, np.float32)
    triangles = np.ascontiguousarray(triangles, np.int32)
    one_o, one_d = primary[0][:1].copy(), primary[1][:1].copy()

    device = rtc.EmbreeDevice()  # outside the timed build, like glint's thread pool

    # Build: best of `repeat` (each a new scene on the same device); the last scene is traced.
    builds, commits, rss_growth = [], [], None
    scene = None
    for attempt in range(max(1, args.repeat)):
        del scene
        scene = None
        rss0 = rss_bytes()
        t0 = time.perf_counter()
        candidate = rtcs.EmbreeScene(device)
        mc.TriangleMesh(candidate, vertices, triangles)
        t1 = time.perf_counter()
        candidate.run(one_o, one_d)  # embreex commits the scene (rtcCommitScene) on the first run
        t2 = time.perf_counter()
        if attempt == 0:
            rss_growth = rss_bytes() - rss0
        builds.append(t2 - t0)
        commits.append(t2 - t1)
        scene = candidate
    assert scene.is_committed

    pool = concurrent.futures.ThreadPoolExecutor(threads) if threads > 1 else None

    def prepare(rays):
        o, d = rays
        inf = np.full(len(o), np.inf, np.float32)
        chunks = [(o[i:i + CHUNK], d[i:i + CHUNK], inf[i:i + CHUNK]) for i in range(0, len(o), CHUNK)]
        return o, d, inf, chunks

    def trace(prepared, query):
        """One timed pass; returns (seconds, process CPU seconds, hit count)."""
        o, d, inf, chunks = prepared
        if pool is None:
            c0, t0 = time.process_time(), time.perf_counter()
            out = scene.run(o, d, dists=inf, query=query)
            t1, c1 = time.perf_counter(), time.process_time()
            return t1 - t0, c1 - c0, int(np.count_nonzero(out != -1))
        results = [None] * len(chunks)
        counter = itertools.count()

        def work():
            while True:
                i = next(counter)
                if i >= len(chunks):
                    return
                co, cd, ct = chunks[i]
                results[i] = scene.run(co, cd, dists=ct, query=query)

        c0, t0 = time.process_time(), time.perf_counter()
        for future in [pool.submit(work) for _ in range(threads)]:
            future.result()
        t1, c1 = time.perf_counter(), time.process_time()
        return t1 - t0, c1 - c0, int(sum(np.count_nonzero(r != -1) for r in results))

    if pool is not None:  # start the pool's threads outside the timings
        list(pool.map(lambda _: None, range(threads)))

    figures, hits, cpu_per_wall = {}, {}, {}
    for key, rays, query, hit_key in (
        ("primary", prepare(primary), "INTERSECT", "primary"),
        ("incoherent_closest", prepare(random), "INTERSECT", "incoherent"),
        ("incoherent_occlusion", prepare(random), "OCCLUDED", "occluded"),
    ):
        runs = [trace(rays, query) for _ in range(max(1, args.repeat))]
        best = min(runs, key=lambda r: r[0])
        n = len(rays[0])
        figures[key] = n / best[0] / 1e6
        cpu_per_wall[key] = best[1] / best[0]
        counts = {r[2] for r in runs}
        if len(counts) != 1:
            raise SystemExit(f"embree_bench: {key}: hit counts differ between runs: {sorted(counts)}")
        hits[hit_key] = counts.pop()
    if pool is not None:
        pool.shutdown()

    expected = {"primary": described["primary"]["hits"], "incoherent": described["random"]["hits"],
                "occluded": described["random"]["occluded"]}
    result = {
        "threads": threads,
        "cpus": cpus,
        "embreex": version("embreex"),
        "embree": embree_version(),
        "mesh": mesh,
        "triangles": int(len(triangles)),
        "vertices": int(len(vertices)),
        "bvh_build_seconds": min(builds),
        "build_runs_seconds": builds,
        "commit_seconds": min(commits),
        "primary_mrays_per_second": figures["primary"],
        "incoherent_closest_mrays_per_second": figures["incoherent_closest"],
        "incoherent_occlusion_mrays_per_second": figures["incoherent_occlusion"],
        "cpu_seconds_per_wall_second": cpu_per_wall,
        "memory_bytes_per_triangle": None,
        "rss_growth_bytes_per_triangle": rss_growth / len(triangles),
        "rays": {"primary": len(primary[0]), "random": len(random[0])},
        "hits": hits,
        "glint_hits": expected,
        "hit_difference": {k: hits[k] - expected[k] for k in hits},
    }
    print(json.dumps(result))


def embree_version():
    """Embree's own version string (rtcGetDeviceProperty through ctypes; embreex does not expose it)."""
    try:
        import ctypes
        import glob
        import embreex
        libs = glob.glob(os.path.join(os.path.dirname(embreex.__file__), "..", "embreex.libs", "libembree4*"))
        lib = ctypes.CDLL(libs[0]) if libs else ctypes.CDLL("libembree4.so.4")
        lib.rtcNewDevice.restype = ctypes.c_void_p
        lib.rtcNewDevice.argtypes = [ctypes.c_char_p]
        lib.rtcGetDeviceProperty.restype = ctypes.c_ssize_t
        lib.rtcGetDeviceProperty.argtypes = [ctypes.c_void_p, ctypes.c_int]
        device = lib.rtcNewDevice(None)
        major, minor, patch = (lib.rtcGetDeviceProperty(device, p) for p in (1, 2, 3))
        return f"{major}.{minor}.{patch}"
    except Exception as error:  # informational only
        return f"unknown ({error})"


# ----------------------------------------------------------------------------------------------- main
def table(results):
    rows = [
        ("BVH build (s)", "bvh_build_seconds", "{:.3f}"),
        ("  of which rtcCommitScene (s)", "commit_seconds", "{:.3f}"),
        ("primary rays (Mrays/s)", "primary_mrays_per_second", "{:.2f}"),
        ("incoherent closest hit (Mrays/s)", "incoherent_closest_mrays_per_second", "{:.2f}"),
        ("incoherent occlusion (Mrays/s)", "incoherent_occlusion_mrays_per_second", "{:.2f}"),
    ]
    first = results[0]
    out = f"embree_bench: Embree {first['embree']} (embreex {first['embreex']}), {first['mesh']} " \
          f"({first['triangles']} triangles)\n"
    out += f"{'':<34}" + "".join(f"{str(r['threads']) + ' thread' + ('s' if r['threads'] > 1 else ''):>14}"
                                 for r in results) + "\n"
    for label, key, fmt in rows:
        out += f"{label:<34}" + "".join(f"{fmt.format(r[key]):>14}" for r in results) + "\n"
    out += f"{'memory per triangle (bytes)':<34}{'n/a':>14}   (embreex exposes no memory statistics; " \
           f"process RSS grew by {first['rss_growth_bytes_per_triangle']:.1f} B/triangle over the first build)\n"
    for r in results:
        out += f"hits, {r['threads']} thread(s): " + ", ".join(
            f"{k} {r['hits'][k]} (glint {r['glint_hits'][k]}, {r['hit_difference'][k]:+d})" for k in r["hits"]) + "\n"
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rays", default="bench/.cache/rays", help="directory written by glint bench --export-rays")
    ap.add_argument("--mesh", help="mesh (.ply); default: the one rays.json names")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each measurement; the best is reported")
    ap.add_argument("--threads", default=None, help="thread counts, comma separated (default: 1 and all CPUs)")
    ap.add_argument("--worker", action="store_true", help="measure one thread count in this process")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = ap.parse_args()
    if args.worker:
        args.threads_n = int(args.threads or 1)
        worker(args)
        return
    counts = [int(t) for t in args.threads.split(",")] if args.threads else sorted({1, len(os.sched_getaffinity(0))})
    results = []
    for n in counts:
        cmd = [sys.executable, os.path.abspath(__file__), "--worker", "--threads", str(n), "--rays", args.rays,
               "--repeat", str(args.repeat)] + (["--mesh", args.mesh] if args.mesh else [])
        results.append(json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout))
    print(json.dumps(results) if args.json else table(results), end="\n" if args.json else "")


if __name__ == "__main__":
    main()
