"""glint.dask: renders on a Dask cluster, a laptop's or a thousand machines'.

A still is cut into tiles (or its samples into runs), an animation into frames; each piece is
a Dask task that renders it with ``Scene.render`` on a worker, and the pieces come back and
are put together here. A pixel depends only on its coordinates and a pixel's mean is made by
halves, so the result is bit for bit the image one machine renders. The scene travels as its
text and the bytes of its files (meshes): workers need no shared file system, only glint.

    from dask.distributed import Client
    import glint, glint.dask
    client = Client("tcp://scheduler:8786")        # or Client() for a LocalCluster
    image, info = glint.dask.render(glint.load("scene.toml"), client, width=1920, height=1080)

``python -m glint.dask SCENE --address ADDRESS -o OUT`` is the same from a shell (and what
``glint render --dask ADDRESS`` runs); docs/distributed.md has the set-ups.
"""

import argparse
import os
import re
import sys
import time

import numpy as np

import glint

from ._samples import assemble_samples, sample_runs

#: The edge of a still's tiles, in pixels: 1920 x 1080 makes 135 tasks.
DEFAULT_TILE = 128
#: How often Dask tries a task again after its worker died or it raised.
DEFAULT_RETRIES = 3


def _distributed():
    try:
        import distributed
    except ImportError as error:
        raise ImportError(
            "glint.dask needs Dask's distributed scheduler: pip install 'dask[distributed]'"
        ) from error
    return distributed


def _keep(scene):
    """A task that returns the scene: the scheduler keeps its text and files, so a worker
    that joins later (or replaces a dead one) can have them too."""
    return scene


def _render_piece(scene, frame, options, region, sample_range, threads):
    """Renders one piece on a worker: (image, ray count)."""
    image, stats = scene.render(frame=frame, region=region, sample_range=sample_range, threads=threads, **options)
    return image, stats["rays"]["total"]


def _scene_future(client, scene, retries):
    return client.submit(_keep, scene, key=f"glint-scene-{scene.digest()[:16]}", retries=retries)


def _options(width, height, samples, max_depth, min_weight):
    keys = {"width": width, "height": height, "samples": samples, "max_depth": max_depth, "min_weight": min_weight}
    return {key: value for key, value in keys.items() if value is not None}


def tiles(width, height, tile=DEFAULT_TILE):
    """The regions (x0, y0, x1, y1) of a ``width`` x ``height`` image cut into ``tile`` x
    ``tile`` pieces, row by row."""
    return [
        (x0, y0, min(x0 + tile, width), min(y0 + tile, height))
        for y0 in range(0, height, tile)
        for x0 in range(0, width, tile)
    ]


def render(
    scene,
    client=None,
    *,
    width=None,
    height=None,
    samples=None,
    max_depth=None,
    min_weight=None,
    frame=None,
    split="tiles",
    tile=DEFAULT_TILE,
    parts=None,
    threads=1,
    retries=DEFAULT_RETRIES,
):
    """Renders ``scene`` on the cluster of ``client`` (default: the current one); returns
    ``(image, info)``, the image as ``Scene.render`` gives it and ``info`` with the task
    count, the rays traced and the seconds taken.

    ``split="tiles"`` cuts the image into ``tile`` x ``tile`` regions; ``split="samples"``
    cuts each pixel's samples into ``parts`` runs (for few pixels with many samples). Each
    task renders with ``threads`` threads (default 1: Dask's threads per worker are the
    parallelism). A task whose worker dies is run again elsewhere; ``retries`` more tries are
    given to one that raises."""
    distributed = _distributed()
    client = client or distributed.get_client()
    start = time.perf_counter()
    options = _options(width, height, samples, max_depth, min_weight)
    scene_width, scene_height, scene_samples = scene.size
    width, height = options.get("width", scene_width), options.get("height", scene_height)
    per_pixel = options.get("samples", scene_samples) ** 2
    if split == "tiles":
        pieces = [(region, None) for region in tiles(width, height, tile)]
    elif split == "samples":
        pieces = [(None, run) for run in sample_runs(per_pixel, parts or 4)]
    else:
        raise ValueError(f'split must be "tiles" or "samples", not {split!r}')
    shared = _scene_future(client, scene, retries)
    futures = {
        client.submit(
            _render_piece, shared, frame, options, region, run, threads, retries=retries, pure=False
        ): (region, run)
        for region, run in pieces
    }
    image = np.zeros((height, width, 3), dtype=np.float32)
    runs = {}
    rays = 0
    for future, (piece, piece_rays) in distributed.as_completed(futures, with_results=True):
        region, run = futures[future]
        rays += piece_rays
        if region is not None:
            x0, y0, x1, y1 = region
            image[y0:y1, x0:x1] = piece
        else:
            runs[run] = piece
    if runs:
        image = assemble_samples(runs, per_pixel)
    info = {"tasks": len(futures), "rays": rays, "seconds": time.perf_counter() - start}
    return image, info


def frame_path(pattern, frame):
    """``out/frame-####.png`` with the frame number for the #s, zero-padded to their count."""
    match = re.search(r"#+", os.fspath(pattern))
    if match is None:
        raise ValueError(f"the output `{pattern}` has no #### for the frame number")
    digits = len(match.group(0))
    return pattern[: match.start()] + str(frame).zfill(digits) + pattern[match.end() :]


def render_frames(
    scene,
    pattern,
    client=None,
    *,
    frames=None,
    skip_existing=True,
    on_frame=None,
    width=None,
    height=None,
    samples=None,
    max_depth=None,
    min_weight=None,
    threads=1,
    retries=DEFAULT_RETRIES,
):
    """Renders frames of an animated ``scene``, one task each, and writes each as it
    arrives to ``pattern`` (``out/frame-####.png``). ``frames`` (default: all) is an
    iterable of frame numbers; with ``skip_existing``, frames already on disk are not
    rendered again, so a rerun finishes an interrupted animation. ``on_frame(frame, path)``
    is called after each write. Returns the paths written."""
    distributed = _distributed()
    client = client or distributed.get_client()
    frames = list(frames if frames is not None else range(1, (scene.frames or 1) + 1))
    todo = [frame for frame in frames if not (skip_existing and os.path.exists(frame_path(pattern, frame)))]
    options = _options(width, height, samples, max_depth, min_weight)
    shared = _scene_future(client, scene, retries)
    futures = {
        client.submit(_render_piece, shared, frame, options, None, None, threads, retries=retries, pure=False): frame
        for frame in todo
    }
    written = []
    encoding = "rtc" if scene.format == "rtc-yaml" else "srgb"
    for future, (image, _) in distributed.as_completed(futures, with_results=True):
        frame = futures[future]
        path = frame_path(pattern, frame)
        glint.write(path, image, encoding=encoding)
        written.append(path)
        if on_frame is not None:
            on_frame(frame, path)
    return written


def parse_frames(text, last):
    """``"1-240"`` or ``"7"`` as a range of frames, checked against ``last``."""
    match = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", text)
    if match is None:
        raise ValueError(f"--frames takes FIRST-LAST or one frame (like 1-240), not `{text}`")
    first = int(match.group(1))
    end = int(match.group(2) or first)
    if not 1 <= first <= end <= last:
        raise ValueError(f"frames {text} are not among the scene's frames 1 to {last}")
    return range(first, end + 1)


def _client(address):
    """A client of the scheduler at ``address``, or of a new LocalCluster for ``local`` /
    ``local:N`` (N single-threaded workers; default one per core)."""
    distributed = _distributed()
    match = re.fullmatch(r"local(?::(\d+))?", address)
    if match is None:
        return distributed.Client(address)
    workers = int(match.group(1) or os.cpu_count() or 1)
    cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True)
    return distributed.Client(cluster)


def main(argv=None):
    """``python -m glint.dask SCENE --address ADDRESS -o OUT [--frames A-B] ...``."""
    parser = argparse.ArgumentParser(prog="python -m glint.dask", description="Render a glint scene on a Dask cluster.")
    parser.add_argument("scene")
    parser.add_argument("--address", required=True, help="the scheduler (tcp://host:8786), or local[:N] for a LocalCluster")
    parser.add_argument("-o", "--output", required=True, help="the image; with --frames, a name with #### for the frame")
    parser.add_argument("--frames", help="FIRST-LAST: render these frames of an animated scene")
    parser.add_argument("-W", "--width", type=int)
    parser.add_argument("-H", "--height", type=int)
    parser.add_argument("-s", "--samples", type=int)
    parser.add_argument("-d", "--max-depth", type=int)
    parser.add_argument("--min-weight", type=float)
    parser.add_argument("--tile", type=int, default=DEFAULT_TILE, help="tile edge in pixels for a still")
    parser.add_argument("--threads", type=int, default=1, help="threads per task")
    parser.add_argument("-q", "--quiet", action="store_true")
    args = parser.parse_args(argv)
    say = (lambda *_: None) if args.quiet else (lambda text: print(f"glint: {text}", file=sys.stderr))
    try:
        scene = glint.load(args.scene)
        options = _options(args.width, args.height, args.samples, args.max_depth, args.min_weight)
        if args.frames is not None and scene.frames is None:
            raise ValueError(f"{args.scene} has no [animation]; --frames renders an animated scene")
        if args.frames is not None:
            frame_path(args.output, 1)
            frames = parse_frames(args.frames, scene.frames)
    except (ValueError, OSError) as error:
        print(error if isinstance(error, glint.SceneError) else f"glint: error: {error}", file=sys.stderr)
        return 2
    with _client(args.address) as client:
        say(f"rendering on {args.address} ({len(client.scheduler_info()['workers'])} workers)")
        if args.frames is not None:
            done = render_frames(
                scene,
                args.output,
                client,
                frames=frames,
                on_frame=lambda frame, path: say(f"wrote {path} (frame {frame})"),
                threads=args.threads,
                **options,
            )
            say(f"{len(done)} frames written, {len(frames) - len(done)} already on disk")
        else:
            image, info = render(scene, client, tile=args.tile, threads=args.threads, **options)
            glint.write(args.output, image, encoding="rtc" if scene.format == "rtc-yaml" else "srgb")
            say(f"wrote {args.output} ({info['tasks']} tasks, {info['seconds']:.2f} s)")
    return 0


if __name__ == "__main__":
    # Run as `python -m glint.dask`, this file is `__main__`; the tasks must name functions
    # of the module `glint.dask`, which workers import, so its `main` runs them.
    from glint.dask import main as module_main

    sys.exit(module_main())
