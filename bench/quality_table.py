#!/usr/bin/env python3
"""Prints the markdown tables of a bench/quality.sh results folder (default /tmp/quality):

1. every step of each pair's ladders: renderer, series, setting, wall time (median of the
   accepted runs), POV-Ray's own Trace Time, and the image's PSNR against glint's converged
   reference and against its own renderer's converged reference;
2. time to equal quality: for target PSNRs both renderers reach, the time each needs (the
   fastest of its series), read off its ladder, and the ratio POV-Ray / glint.

A ladder is read by interpolating between the two steps around the target, linearly in PSNR
and in the logarithm of the time (a doubling of samples costs a doubling of time and buys
about 3 dB). A target below a series' first step takes that step's time, marked "<=": the
renderer reaches it at least that fast. A target above its last step is not reached ("-").

The targets: against glint's reference, the PSNR of POV-Ray's own converged image bounds what
POV-Ray can reach (the two shading models' difference), so the targets lie below it; against
each renderer's own reference, both ladders converge, and the targets are where both ladders
overlap.

Usage: python3 bench/quality_table.py [DIR] [--glint PATH]
The records are bench/idle_gate.py's (bench/povray/summarize.py reads them)."""
import argparse
import math
import re
import statistics
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "povray"))
from summarize import runs, trace_time  # noqa: E402

RENDERERS = ("glint", "povray")


def psnr(glint, a, b):
    """PSNR in dB of image a against image b, from `glint diff` (inf for identical images)."""
    if not a.exists() or not b.exists():
        return None
    text = subprocess.run([glint, "diff", str(a), str(b)], capture_output=True, text=True).stdout
    found = re.search(r"psnr ([\d.]+|inf) dB", text)
    return float(found.group(1)) if found else None


def read_steps(folder, glint):
    steps = []
    for line in (folder / "steps.tsv").read_text().splitlines():
        name, pair, renderer, series, setting = line.split("\t")
        record = folder / "raw" / f"{name}.jsonl"
        accepted = runs(record) if record.exists() else []
        steps.append({
            "name": name, "pair": pair, "renderer": renderer, "series": series, "setting": setting,
            "wall": statistics.median([r[0] for r in accepted]) if accepted else None,
            "trace": median_or_none([trace_time(r[2]) for r in accepted]),
            "image": folder / "images" / f"{name}.png",
        })
    for pair in {step["pair"] for step in steps}:
        of_pair = [step for step in steps if step["pair"] == pair]
        references = {step["renderer"]: step["image"] for step in of_pair if step["series"] == "reference"}
        for step in of_pair:
            step["psnr_glint"] = psnr(glint, step["image"], references.get("glint", Path("-")))
            step["psnr_own"] = psnr(glint, step["image"], references.get(step["renderer"], Path("-")))
    return steps


def median_or_none(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def time_to(series, key, target):
    """(time, marker) at which a ladder, its steps in time order, first reaches `target` dB."""
    points = sorted((s["wall"], s[key]) for s in series if s["wall"] and s[key] is not None)
    previous = None
    for time, quality in points:
        if quality >= target:
            if previous is None:
                return time, "<="
            t0, q0 = previous
            if quality == q0:
                return time, ""
            share = (target - q0) / (quality - q0)
            return math.exp(math.log(t0) + share * (math.log(time) - math.log(t0))), ""
        if previous is None or quality > previous[1]:
            previous = (time, quality)
    return None, "-"


def fastest(steps, renderer, key, target):
    """The fastest of a renderer's series to reach `target`: (time, marker, series)."""
    best = (None, "-", "")
    for series in sorted({s["series"] for s in steps if s["renderer"] == renderer and s["series"] != "reference"}):
        time, marker = time_to([s for s in steps if s["renderer"] == renderer and s["series"] == series], key, target)
        if time is not None and (best[0] is None or time < best[0]):
            best = (time, marker, series)
    return best


def targets(steps, key, ceiling):
    """Three targets where both renderers' ladders overlap, below `ceiling`: rounded to 0.5 dB."""
    spans = []
    for renderer in RENDERERS:
        values = [s[key] for s in steps if s["renderer"] == renderer and s["series"] != "reference" and s[key]]
        if not values:
            return []
        spans.append((min(values), max(values)))
    low, high = max(span[0] for span in spans), min(span[1] for span in spans)
    if ceiling is not None:
        high = min(high, ceiling - 1.0)
    if high < low:
        return [math.floor(high * 2) / 2]
    return sorted({math.floor((low + (high - low) * share) * 2) / 2 for share in (0.0, 0.5, 1.0)})


def number(value, digits=2):
    return "n/a" if value is None else ("inf" if value == math.inf else f"{value:.{digits}f}")


def pair_tables(pair, steps):
    print(f"### {pair}\n")
    print("| renderer | series | setting | wall s | POV-Ray Trace Time s | PSNR vs glint's reference dB | PSNR vs its own reference dB |")
    print("|---|---|---|---|---|---|---|")
    for s in steps:
        print(f"| {s['renderer']} | {s['series']} | {s['setting']} | {number(s['wall'])} | {number(s['trace'])} | "
              f"{number(s['psnr_glint'])} | {number(s['psnr_own'])} |")
    pov_reference = next((s for s in steps if s["renderer"] == "povray" and s["series"] == "reference"), None)
    ceiling = pov_reference["psnr_glint"] if pov_reference else None
    print(f"\nPOV-Ray's converged image against glint's: {number(ceiling)} dB (the models' difference).\n")
    print("| measured against | target PSNR dB | glint s (series) | POV-Ray s (series) | POV-Ray / glint |")
    print("|---|---|---|---|---|")
    for key, label, bound in (("psnr_glint", "glint's reference", ceiling), ("psnr_own", "its own reference", None)):
        for target in targets(steps, key, bound):
            g = fastest(steps, "glint", key, target)
            p = fastest(steps, "povray", key, target)
            ratio = f"{p[0] / g[0]:.1f}x" if g[0] and p[0] else "n/a"
            if g[1] == "<=" and p[0]:
                ratio = ">= " + ratio  # glint could be faster still: its first step already got there
            elif p[1] == "<=" and g[0]:
                ratio = "<= " + ratio
            print(f"| {label} | {target:.1f} | {g[1]}{number(g[0])} ({g[2]}) | {p[1]}{number(p[0])} ({p[2]}) | {ratio} |")
    print()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder", nargs="?", default="/tmp/quality")
    parser.add_argument("--glint", default="target/release/glint")
    args = parser.parse_args()
    folder = Path(args.folder)
    meta = folder / "meta.txt"
    if meta.exists():
        print("```\n" + meta.read_text().strip() + "\n```\n")
    steps = read_steps(folder, args.glint)
    for pair in dict.fromkeys(s["pair"] for s in steps):
        pair_tables(pair, [s for s in steps if s["pair"] == pair])


if __name__ == "__main__":
    main()
