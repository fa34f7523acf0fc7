#!/usr/bin/env python3
"""Prints the glint-versus-Embree table from the files compare.sh leaves in its output folder.

usage: compare_table.py DIR [--json]
DIR holds glint.out and embree-N.out (written by bench/idle_gate.py: one metadata line, then the program's JSON)
and their .attempts files (every gated attempt, accepted or not)."""
import glob
import json
import os
import sys


def payload(path):
    """The program's JSON in an idle_gate.py --out file (the last accepted run in it)."""
    lines = [line for line in open(path) if line.strip()]
    return json.loads(lines[-1])


def attempts(path):
    if not os.path.exists(path):
        return []
    return [json.loads(line)["idle_gate"] for line in open(path) if line.strip()]


def main():
    folder = sys.argv[1]
    as_json = "--json" in sys.argv[2:]
    glint = payload(os.path.join(folder, "glint.out"))
    embree = {}
    for path in sorted(glob.glob(os.path.join(folder, "embree-*.out"))):
        result = payload(path)
        embree[result["threads"]] = result
    glint_runs = {run["threads"]: run for run in glint["runs"]}
    counts = [t for t in sorted(glint_runs) if t in embree]

    def ratio(a, b):
        return None if a is None or b in (None, 0) else a / b

    rows = [
        # label, glint value, Embree value, format
        ("BVH build (s): Embree construction + commit",
         lambda t: glint_runs[t]["bvh_build_seconds"], lambda t: embree[t]["bvh_build_seconds"], "{:.3f}"),
        ("BVH build (s): Embree rtcCommitScene alone",
         lambda t: glint_runs[t]["bvh_build_seconds"], lambda t: embree[t]["commit_seconds"], "{:.3f}"),
        ("memory per triangle (bytes)",
         lambda t: glint["memory_bytes_per_triangle"], lambda t: embree[t]["memory_bytes_per_triangle"], "{:.1f}"),
        ("primary rays (Mrays/s)",
         lambda t: glint_runs[t]["primary_mrays_per_second"],
         lambda t: embree[t]["primary_mrays_per_second"], "{:.2f}"),
        # embreex traces one ray at a time (rtcIntersect1): it has no packet query to set beside
        # glint's packets, whose target is the Embree figure for packets of 16.
        ("primary rays, glint in 8x8 packets (Mrays/s)",
         lambda t: glint_runs[t].get("primary_packets_mrays_per_second"), lambda t: None, "{:.2f}"),
        ("incoherent closest hit (Mrays/s)",
         lambda t: glint_runs[t]["incoherent_closest_mrays_per_second"],
         lambda t: embree[t]["incoherent_closest_mrays_per_second"], "{:.2f}"),
        ("incoherent occlusion (Mrays/s)",
         lambda t: glint_runs[t]["incoherent_occlusion_mrays_per_second"],
         lambda t: embree[t]["incoherent_occlusion_mrays_per_second"], "{:.2f}"),
    ]
    table = []
    for label, g, e, fmt in rows:
        cells = []
        for t in counts:
            gv, ev = g(t), e(t)
            cells.append((gv, ev, ratio(gv, ev)))
        table.append((label, fmt, cells))

    gated = {}
    for path in sorted(glob.glob(os.path.join(folder, "*.out.attempts"))):
        gated[os.path.basename(path)[:-len(".out.attempts")]] = attempts(path)

    if as_json:
        print(json.dumps({
            "threads": counts,
            "rows": [{"figure": label, "values": [dict(threads=t, glint=c[0], embree=c[1], ratio=c[2])
                                                  for t, c in zip(counts, cells)]} for label, _, cells in table],
            "hits": {str(t): {"embree": embree[t]["hits"], "glint": glint["hits"],
                              "difference": embree[t]["hit_difference"]} for t in counts},
            "idle_gate": gated,
        }))
        return

    def show(value, fmt):
        return "n/a" if value is None else fmt.format(value)

    first = embree[counts[0]]
    print(f"glint vs Embree {first['embree']} (embreex {first['embreex']}) on {glint['mesh']}: "
          f"glint {glint['triangles']} triangles, Embree {first['triangles']}; "
          f"{first['rays']['primary']} primary rays, {first['rays']['random']} incoherent rays, best of 3")
    head = f"{'figure':<45}"
    for t in counts:
        name = f"{t} thread{'s' if t > 1 else ''}"
        head += f"{'glint ' + name:>17}{'Embree ' + name:>18}{'glint/Embree':>14}"
    print(head)
    for label, fmt, cells in table:
        line = f"{label:<45}"
        for gv, ev, r in cells:
            line += f"{show(gv, fmt):>17}{show(ev, fmt):>18}{show(r, '{:.2f}'):>14}"
        print(line)
    print("ratio glint/Embree: for build times below 1 means glint is faster; for Mrays/s below 1 means glint is slower.")
    print(f"Embree memory: not available (embreex exposes no memory statistics); the process's RSS grew by "
          f"{first['rss_growth_bytes_per_triangle']:.1f} bytes/triangle over Embree's first construction + commit.")
    for t in counts:
        e = embree[t]
        print(f"hits, {t} thread{'s' if t > 1 else ''}: " + ", ".join(
            f"{k} Embree {e['hits'][k]} glint {e['glint_hits'][k]} ({e['hit_difference'][k]:+d})" for k in e["hits"]))
        cpu = e["cpu_seconds_per_wall_second"]
        print(f"  Embree CPU seconds per wall second while tracing: " +
              ", ".join(f"{k} {v:.2f}" for k, v in cpu.items()))
    for name, tries in gated.items():
        rejected = [a for a in tries if not a["accepted"]]
        accepted = [a for a in tries if a["accepted"]]
        verdict = f"accepted on attempt {accepted[-1]['attempt']}" if accepted else "no attempt accepted"
        detail = "; ".join(f"attempt {a['attempt']} rejected (other load {a['other_cpus']:.2f} CPUs, rc {a['rc']})"
                           for a in rejected) or "nothing rejected"
        print(f"idle_gate {name}: {verdict}; {detail}")


if __name__ == "__main__":
    main()
