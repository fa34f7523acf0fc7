#!/usr/bin/env python3
"""Prints the markdown tables of a bench/peers.sh results folder (default /tmp/peers):

1. each scene pair and setting: glint and POV-Ray wall time, median (min-max) of the accepted
   runs, the ratio POV/glint, POV-Ray's own Trace Time, the camera rays per pixel each traced,
   and the image difference (PSNR, share of pixels off by more than 2/255);
2. glint's thread scaling: 1 thread, all threads, speedup;
3. start-up on whitted at 64x64: glint's first finished tile, POV-Ray's first block report;
4. glint against Embree 4, from bench/embree/compare.sh's records.

Usage: python3 bench/peers_table.py [DIR]
The records are bench/idle_gate.py's (bench/povray/summarize.py reads them)."""
import json
import re
import statistics
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "povray"))
from summarize import diff_figures, runs, trace_time  # noqa: E402

SCENES = ("whitted", "glass-stack", "many-spheres", "optics")
SETTINGS = (("1spp", "1 sample"), ("3x3", "3x3"))


def accepted(folder, name):
    path = folder / "raw" / f"{name}.jsonl"
    return runs(path) if path.exists() else []


def spread(values, digits=2):
    if not values:
        return "n/a"
    m = statistics.median(values)
    if len(values) == 1:
        return f"{m:.{digits}f}"
    return f"{m:.{digits}f} ({min(values):.{digits}f}-{max(values):.{digits}f})"


def median(values):
    return statistics.median(values) if values else None


def ratio(a, b, digits=1):
    return f"{a / b:.{digits}f}x" if a is not None and b else "n/a"


def pov_rays_per_pixel(output):
    """Camera rays per image pixel from POV-Ray's statistics: Pixels (one ray each, the rows and
    columns around each block included) plus Samples (the supersampling rays)."""
    size = re.search(r"Image Resolution (\d+) x (\d+)", output)
    counts = re.search(r"Pixels:\s+(\d+)\s+Samples:\s+(\d+)", output)
    if not size or not counts:
        return None
    return (int(counts.group(1)) + int(counts.group(2))) / (int(size.group(1)) * int(size.group(2)))


def comparison(folder):
    print("| scene | setting | glint wall s | POV-Ray wall s | POV/glint | POV-Ray Trace Time s "
          "| camera rays per pixel, glint / POV-Ray | PSNR dB | pixels > 2/255 | runs accepted, glint + POV-Ray |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key, label in SETTINGS:
        for scene in SCENES:
            g = accepted(folder, f"glint-{scene}-{key}")
            p = accepted(folder, f"pov-{scene}-{key}")
            if not g and not p:
                continue
            gw, pw = [r[0] for r in g], [r[0] for r in p]
            trace = [t for r in p for t in [trace_time(r[2])] if t is not None]
            rays = [x for r in p for x in [pov_rays_per_pixel(r[2])] if x is not None]
            diff = folder / f"diff-{scene}-{key}.txt"
            psnr, share = diff_figures(diff.read_text()) if diff.exists() else (None, None)
            glint_rays = 9 if key == "3x3" else 1
            print(f"| {scene} | {label} | {spread(gw)} | {spread(pw)} | {ratio(median(pw), median(gw))} "
                  f"| {spread(trace)} | {glint_rays} / {spread(rays)} | {psnr or 'n/a'} "
                  f"| {share + ' %' if share else 'n/a'} | {len(gw)} + {len(pw)} |")


def precise_walls(folder, name):
    """The wall time of each accepted run: startup_probe.py's, to the microsecond, where the run
    went through it, and the gate's, to 0.1 ms, where it did not."""
    walls = []
    for run in accepted(folder, name):
        probe = next((json.loads(line)["startup_probe"] for line in run[2].splitlines()
                      if line.startswith('{"startup_probe"')), None)
        walls.append(probe["wall_s"] if probe else run[0])
    return walls


def thread_scaling(folder):
    counts = sorted({int(p.stem.rsplit("-", 1)[1]) for p in (folder / "raw").glob("threads-*.jsonl")})
    if not counts:
        return
    many = counts[-1]
    print(f"| scene | glint 1 thread, wall s | glint {many} threads, wall s | speedup (target 1.9x) "
          f"| runs accepted, 1 + {many} threads |")
    print("|---|---|---|---|---|")
    for scene in SCENES:
        one = precise_walls(folder, f"threads-{scene}-1")
        all_ = precise_walls(folder, f"threads-{scene}-{many}")
        if not one and not all_:
            continue
        print(f"| {scene} | {spread(one, 3)} | {spread(all_, 3)} | {ratio(median(one), median(all_), 2)} "
              f"| {len(one)} + {len(all_)} |")


def probes(folder, name):
    """The startup_probe.py object of each accepted run."""
    found = []
    for run in accepted(folder, name):
        for line in run[2].splitlines():
            if line.startswith('{"startup_probe"'):
                found.append(json.loads(line)["startup_probe"])
    return found


def startup(folder):
    glint, pov = probes(folder, "startup-glint"), probes(folder, "startup-pov")
    if not glint and not pov:
        return
    print("| whitted, 64x64, 1 sample | glint | POV-Ray |")
    print("|---|---|---|")
    g_loaded, g_tile = [], []
    for probe in glint:
        text = "".join(chunk[1] for chunk in probe["chunks"])
        stats = next((json.loads(line) for line in text.splitlines() if line.startswith("{")), None)
        if stats and stats.get("startup", {}).get("first_tile_seconds") is not None:
            g_loaded.append(stats["startup"]["scene_loaded_seconds"] * 1e3)
            g_tile.append(stats["startup"]["first_tile_seconds"] * 1e3)
    p_parsed, p_block, p_parse, p_trace = [], [], [], []
    for probe in pov:
        text = "".join(chunk[1] for chunk in probe["chunks"])
        block = next((t for t, chunk in probe["chunks"] if re.search(r"Rendered \d+ of \d+ pixels", chunk)), None)
        parsed = next((t for t, chunk in probe["chunks"] if "Parser Statistics" in chunk), None)
        if block is not None:
            p_block.append(block * 1e3)
        if parsed is not None:
            p_parsed.append(parsed * 1e3)
        parse = re.search(r"Parse Time:.*\(([\d.]+) seconds\)", text)
        if parse:
            p_parse.append(float(parse.group(1)) * 1e3)
        t = trace_time(text)
        if t is not None:
            p_trace.append(t * 1e3)
    g_wall = [p["wall_s"] * 1e3 for p in glint]
    p_wall = [p["wall_s"] * 1e3 for p in pov]
    print(f"| process start to first finished tile / block, ms | {spread(g_tile, 1)} (measured by glint) "
          f"| {spread(p_block, 0)} (first \"Rendered\" line on its console: an upper bound) |")
    print(f"| process start to scene loaded / parsed, ms | {spread(g_loaded, 1)} "
          f"| {spread(p_parsed, 0)} (its parser statistics on the console) |")
    print(f"| the renderer's own parse time, ms | - | {spread(p_parse, 1)} |")
    print(f"| the renderer's own trace time, ms | - | {spread(p_trace, 1)} |")
    print(f"| wall time of the whole process, ms | {spread(g_wall, 1)} | {spread(p_wall, 0)} |")
    print(f"| runs | {len(glint)} | {len(pov)} |")


def embree(folder, records="embree"):
    out = folder / records
    if not (out / "glint.out").exists():
        return
    table = Path(__file__).resolve().parent / "embree" / "compare_table.py"
    result = subprocess.run([sys.executable, str(table), str(out), "--json"], capture_output=True, text=True)
    if result.returncode != 0:
        print(f"(compare_table.py failed: {result.stderr.strip()[-300:]})")
        return
    data = json.loads(result.stdout)
    threads = data["threads"]
    head = "| figure | " + " | ".join(f"glint {t}T | Embree {t}T | glint/Embree" for t in threads) + " |"
    print(head)
    print("|---|" + "---|---|---|" * len(threads))
    for row in data["rows"]:
        cells = []
        for value in row["values"]:
            for v in (value["glint"], value["embree"], value["ratio"]):
                cells.append("n/a" if v is None else f"{v:.3g}")
        print(f"| {row['figure']} | " + " | ".join(cells) + " |")
    for t, hits in data["hits"].items():
        print(f"\nhit differences, {t} thread(s): " + ", ".join(f"{k} {v:+d}" for k, v in hits["difference"].items()))
    rejected = {name: sum(1 for a in tries if not a["accepted"]) for name, tries in data["idle_gate"].items()}
    if any(rejected.values()):
        print("idle_gate rejected: " + ", ".join(f"{name} {n}" for name, n in rejected.items() if n))


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/peers")
    meta = folder / "meta.txt"
    if meta.exists():
        print("\n".join(f"- {line}" for line in meta.read_text().splitlines()))
    sections = [("POV-Ray 3.7 and glint, the same scenes", comparison),
                ("glint's thread scaling (1 sample per pixel)", thread_scaling),
                ("Start-up", startup),
                ("glint and Embree 4 (bench/embree/compare.sh)", embree),
                ("glint built for x86-64-v3 (eight-wide AVX hierarchy) and Embree 4",
                 lambda folder: embree(folder, "embree-x86-64-v3"))]
    for title, section in sections:
        print(f"\n### {title}\n")
        section(folder)


if __name__ == "__main__":
    main()
