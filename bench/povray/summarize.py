#!/usr/bin/env python3
"""Summarizes the records bench.sh left in RESULTS_DIR (default /tmp/povbench): median and range
of the accepted wall times, POV-Ray's own Trace Time, the POV/glint ratio and the image diff.
Usage: python3 bench/povray/summarize.py [RESULTS_DIR]
bench/peers_table.py imports its readers (runs, fmt, trace_time, diff_figures)."""
import json
import re
import statistics
import sys
from pathlib import Path


def runs(path):
    """(wall_s, cpu_s, stdout) of each accepted run in a bench/idle_gate.py --out file."""
    out, cur = [], None
    for line in path.read_text().splitlines():
        if line.startswith('{"idle_gate"'):
            q = json.loads(line)["idle_gate"]
            cur = [q["wall_s"], q["cpu_s"], ""]
            out.append(cur)
        elif cur is not None:
            cur[2] += line + "\n"
    return out


def fmt(xs):
    return f"{statistics.median(xs):.2f} [{min(xs):.2f}-{max(xs):.2f}]"


def trace_time(output):
    """POV-Ray's own Trace Time in seconds, from its statistics, or None."""
    m = re.search(r"Trace Time:.*\(([\d.]+) seconds\)", output)
    return float(m.group(1)) if m else None


def diff_figures(text):
    """(PSNR in dB, share of pixels off by more than the threshold in %) from `glint diff`."""
    psnr = re.search(r"psnr ([\d.]+|inf) dB", text)
    share = re.search(r"([\d.]+)% of pixels", text)
    return (psnr.group(1) if psnr else None, share.group(1) if share else None)


def main():
    d = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/povbench")
    print("| scene | glint wall s, median [min-max] | POV-Ray wall s, median [min-max] | POV-Ray Trace Time s, "
          "median [min-max] | POV/glint (wall) | POV/glint (POV trace time vs glint wall) | PSNR dB | pixels > 2/255 |")
    print("|---|---|---|---|---|---|---|---|")
    for scene in ("whitted", "many-spheres"):
        g, p = runs(d / f"glint-{scene}.jsonl"), runs(d / f"pov-{scene}.jsonl")
        gw, pw = [r[0] for r in g], [r[0] for r in p]
        trace = [t for r in p for t in [trace_time(r[2])] if t is not None]
        psnr, share = diff_figures((d / f"diff-{scene}.txt").read_text())
        gm = statistics.median(gw)
        print(f"| {scene} | {fmt(gw)} (n={len(gw)}) | {fmt(pw)} (n={len(pw)}) | {fmt(trace)} | "
              f"{statistics.median(pw) / gm:.1f}x | {statistics.median(trace) / gm:.1f}x | {psnr} | {share}% |")
        print(f"<!-- {scene}: glint CPU s {fmt([r[1] for r in g])}, POV-Ray CPU s {fmt([r[1] for r in p])} -->")


if __name__ == "__main__":
    main()
