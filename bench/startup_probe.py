#!/usr/bin/env python3
"""Runs one command and prints, as one JSON object, its wall time (to the microsecond) and
every chunk of its output (standard output and standard error together) with the time it
arrived, counted from just before the process was started.

bench/peers.sh uses it for the start-up figures: POV-Ray reports each finished block on its
console ("Rendered 1024 of 4096 pixels"), so the arrival of the first such line bounds from
above when its first block finished; glint reports the moment itself (`--stats=json`,
startup.first_tile_seconds) and the probe gives its wall time. bench/idle_gate.py, which gates
the run, times the probe's whole process, this interpreter's start included: too coarse for a
64x64 render, and for the thread scaling's short renders, whose wall times peers.sh takes from
this probe too.

Usage: startup_probe.py CMD [ARG...]
"""
import json
import os
import subprocess
import sys
import time


def main():
    cmd = sys.argv[1:]
    if not cmd:
        sys.exit(__doc__)
    start = time.perf_counter()
    process = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    chunks = []
    while True:
        data = os.read(process.stdout.fileno(), 65536)
        if not data:
            break
        chunks.append([round(time.perf_counter() - start, 6), data.decode(errors="replace")])
    status = process.wait()
    wall = time.perf_counter() - start
    print(json.dumps({"startup_probe": {"cmd": " ".join(cmd), "rc": status, "wall_s": round(wall, 6),
                                        "chunks": chunks}}))
    sys.exit(status)


if __name__ == "__main__":
    main()
