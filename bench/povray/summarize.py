#!/usr/bin/env python3
"""Summarizes the records bench.sh left in RESULTS_DIR (default /tmp/povbench): median and range
of the accepted wall times, POV-Ray's own Trace Time, the POV/glint ratio and the image diff.
Usage: python3 bench/povray/summarize.py [RESULTS_DIR]"""
import json
import re
import statistics
import sys
from pathlib import Path

d = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/povbench")


def runs(path):
    """(wall_s, cpu_s, stdout) of each accepted run in a quiet_run.py --out file."""
    out, cur = [], None
    for line in path.read_text().splitlines():
        if line.startswith('{"quiet_run"'):
            q = json.loads(line)["quiet_run"]
            cur = [q["wall_s"], q["my_cpu_s"], ""]
            out.append(cur)
        elif cur is not None:
            cur[2] += line + "\n"
    return out


def fmt(xs):
    return f"{statistics.median(xs):.2f} [{min(xs):.2f}-{max(xs):.2f}]"


print("| scene | glint wall s, median [min-max] | POV-Ray wall s, median [min-max] | POV-Ray Trace Time s, "
      "median [min-max] | POV/glint (wall) | POV/glint (POV trace time vs glint wall) | PSNR dB | pixels > 2/255 |")
print("|---|---|---|---|---|---|---|---|")
for scene in ("whitted", "many-spheres"):
    g, p = runs(d / f"glint-{scene}.jsonl"), runs(d / f"pov-{scene}.jsonl")
    gw, pw = [r[0] for r in g], [r[0] for r in p]
    trace = [float(m.group(1)) for r in p for m in [re.search(r"Trace Time:.*\(([\d.]+) seconds\)", r[2])] if m]
    diff = (d / f"diff-{scene}.txt").read_text()
    psnr = re.search(r"psnr ([\d.]+) dB", diff).group(1)
    share = re.search(r"([\d.]+)% of pixels", diff).group(1)
    gm = statistics.median(gw)
    print(f"| {scene} | {fmt(gw)} (n={len(gw)}) | {fmt(pw)} (n={len(pw)}) | {fmt(trace)} | "
          f"{statistics.median(pw) / gm:.1f}x | {statistics.median(trace) / gm:.1f}x | {psnr} | {share}% |")
    print(f"<!-- {scene}: glint CPU s {fmt([r[1] for r in g])}, POV-Ray CPU s {fmt([r[1] for r in p])} -->")
