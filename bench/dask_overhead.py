#!/usr/bin/env python3
"""The cost of rendering through Dask (docs/distributed.md): many-spheres at 1920 x 1080,
`glint render -t 2` against a LocalCluster of two single-threaded workers.

    python bench/dask_overhead.py cli  --glint target/release/glint --runs 3
    python bench/dask_overhead.py dask --runs 3        # needs glint (release) and dask

`cli` times the whole command (load, render, write the PNG). `dask` starts the cluster once
(timed apart), then times what a user waits for per render: loading the scene, sending it,
rendering the 135 tiles on the workers, assembling and writing the PNG. Each prints one JSON
line with every run's seconds and their median. Use a release build of both; the machine
should be otherwise idle (run each under the project's gate:
`python3 bench/idle_gate.py --out runs.jsonl -- python3 bench/dask_overhead.py cli ...`).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "examples", "many-spheres.toml")
WIDTH, HEIGHT = 1920, 1080


def cli(glint, runs, output):
    seconds = []
    for _ in range(runs):
        start = time.perf_counter()
        command = [glint, "render", SCENE, "-W", str(WIDTH), "-H", str(HEIGHT), "-t", "2", "-q", "-o", output]
        subprocess.run(command, check=True)
        seconds.append(time.perf_counter() - start)
    return {"mode": "cli -t 2", "seconds": seconds, "median": statistics.median(seconds)}


def dask(runs, output):
    import glint
    import glint.dask
    from distributed import Client, LocalCluster

    start = time.perf_counter()
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    client = Client(cluster)
    startup = time.perf_counter() - start
    seconds = []
    try:
        for _ in range(runs):
            start = time.perf_counter()
            scene = glint.load(SCENE)
            image, info = glint.dask.render(scene, client, width=WIDTH, height=HEIGHT)
            glint.write(output, image)
            seconds.append(time.perf_counter() - start)
    finally:
        client.close()
        cluster.close()
    return {
        "mode": "dask LocalCluster 2 x 1 thread",
        "tasks": info["tasks"],
        "cluster_start": startup,
        "seconds": seconds,
        "median": statistics.median(seconds),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", choices=["cli", "dask"])
    parser.add_argument("--glint", default=os.path.join(ROOT, "target", "release", "glint"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--output", default=os.path.join(tempfile.gettempdir(), "glint-dask-overhead.png"))
    args = parser.parse_args()
    result = cli(args.glint, args.runs, args.output) if args.mode == "cli" else dask(args.runs, args.output)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
