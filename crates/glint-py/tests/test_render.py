"""Rendering from Python gives the `glint` command's pixels, and pieces of a render (regions,
runs of samples, frames) put back together give the whole render bit for bit."""

import _thread
import math
import signal
import threading
import time

import numpy as np
import pytest

import glint


def test_python_and_the_command_write_identical_exr_files(tmp_path, run_glint, small_scene_path):
    from_command = tmp_path / "command.exr"
    run_glint("render", small_scene_path, "-o", from_command, "-q")
    image, stats = glint.load(small_scene_path).render()
    assert image.shape == (23, 37, 3) and image.dtype == np.float32
    from_python = tmp_path / "python.exr"
    glint.write(from_python, image)
    assert from_python.read_bytes() == from_command.read_bytes()
    assert stats["width"] == 37 and stats["samples_per_pixel"] == 9
    assert stats["rays"]["camera"] == 37 * 23 * 9


def test_an_example_with_a_mesh_matches_the_command(tmp_path, run_glint, root):
    from_command = tmp_path / "command.exr"
    run_glint("render", "examples/shapes.toml", "-W", 48, "-H", 32, "-o", from_command, "-q")
    scene = glint.load(root / "examples" / "shapes.toml")
    image, _ = scene.render(width=48, height=32)
    glint.write(tmp_path / "python.exr", image)
    assert (tmp_path / "python.exr").read_bytes() == from_command.read_bytes()


def test_regions_assemble_to_the_whole_render_bit_for_bit(small_scene_path):
    scene = glint.load(small_scene_path)
    whole, _ = scene.render()
    assembled = np.zeros_like(whole)
    for x0, y0, x1, y1 in [(0, 0, 11, 23), (11, 0, 37, 7), (11, 7, 37, 23)]:
        part, stats = scene.render(region=(x0, y0, x1, y1))
        assert part.shape == (y1 - y0, x1 - x0, 3)
        assembled[y0:y1, x0:x1] = part
    assert np.array_equal(assembled.view(np.uint32), whole.view(np.uint32))


@pytest.mark.parametrize("parts", [2, 3, 9])
def test_sample_runs_assemble_to_the_whole_render_bit_for_bit(small_scene_path, parts):
    scene = glint.load(small_scene_path)
    whole, _ = scene.render()
    runs = glint.sample_runs(9, parts)
    assert sum(count for _, count in runs) == 9 and len(runs) == parts
    pieces = {run: scene.render(sample_range=run)[0] for run in runs}
    assembled = glint.assemble_samples(pieces, 9)
    assert np.array_equal(assembled.view(np.uint32), whole.view(np.uint32))


def test_runs_off_the_halving_tree_are_refused(small_scene_path):
    scene = glint.load(small_scene_path)
    pieces = {run: scene.render(width=4, height=4, sample_range=run)[0] for run in [(0, 3), (3, 6)]}
    with pytest.raises(ValueError, match="halving"):
        glint.assemble_samples(pieces, 9)


def test_thread_count_changes_no_bit(small_scene_path):
    scene = glint.load(small_scene_path)
    one, _ = scene.render(threads=1)
    two, stats = scene.render(threads=2)
    assert stats["threads"] == 2
    assert np.array_equal(one.view(np.uint32), two.view(np.uint32))


def test_bad_settings_are_value_errors(small_scene_path):
    scene = glint.load(small_scene_path)
    with pytest.raises(ValueError, match="has no pixels"):
        scene.render(width=0)
    with pytest.raises(ValueError, match="not a rectangle of pixels inside the 37x23 image"):
        scene.render(region=(30, 0, 40, 5))
    with pytest.raises(ValueError, match="samples 8 to 9 are not among the pixel's 9 samples"):
        scene.render(sample_range=(8, 2))
    with pytest.raises(ValueError, match="threads must be at least 1"):
        scene.render(threads=0)


def test_ctrl_c_stops_a_render_with_keyboard_interrupt(small_scene_path):
    scene = glint.load(small_scene_path)

    def seconds(width, height):
        best = math.inf
        for _ in range(3):
            start = time.perf_counter()
            scene.render(width=width, height=height, samples=2, threads=1)
            best = min(best, time.perf_counter() - start)
        return best

    # The cost of 64 x 48 pixels without what every render call pays once (preparing the scene,
    # starting the pool): a render sized from one small render's whole time can finish before
    # the interrupt arrives. Best of three each, against moments of other load.
    small = (seconds(128, 96) - seconds(64, 48)) / 3
    # k x k times that work takes some 4 s, well past the interrupt at 0.3 s.
    k = min(200, math.ceil(math.sqrt(4.0 / max(small, 1e-4))))
    # A process started in the background by a non-interactive shell (`cmd &`, as some CI
    # runners do) inherits SIGINT ignored, and `interrupt_main` then does nothing: Ctrl-C's
    # Python handler is installed for the test and the inherited one put back after.
    inherited = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    try:
        with pytest.raises(KeyboardInterrupt):
            scene.render(width=64 * k, height=48 * k, samples=2, threads=1)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, inherited)
    stopped_after = time.perf_counter() - start
    assert stopped_after < 0.3 + 1.5, (stopped_after, small * k * k)


def test_other_python_threads_run_while_glint_renders(small_scene_path):
    scene = glint.load(small_scene_path)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.005)

    ticker = threading.Thread(target=tick)
    ticker.start()
    start = time.perf_counter()
    scene.render(width=160, height=120, samples=2, threads=1)
    elapsed = time.perf_counter() - start
    stop.set()
    ticker.join()
    assert len(ticks) >= min(5, elapsed / 0.005 / 4), (len(ticks), elapsed)


def test_write_checks_the_shape_and_the_format(tmp_path):
    with pytest.raises(ValueError, match=r"shape \(height, width, 3\)"):
        glint.write(tmp_path / "x.png", np.zeros((4, 4)))
    with pytest.raises(ValueError, match="cannot tell the image format"):
        glint.write(tmp_path / "x.bmp", np.zeros((4, 4, 3)))
    glint.write(tmp_path / "x.png", np.full((2, 3, 3), 0.5))
    assert (tmp_path / "x.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_frames_of_an_animation_render_as_the_command_renders_them(tmp_path, run_glint, root):
    scene_path = tmp_path / "anim.toml"
    scene_path.write_text(ANIMATED)
    run_glint("render", scene_path, "--frames", "1-3", "-o", tmp_path / "cmd-##.exr", "-q")
    scene = glint.load(scene_path)
    assert scene.frames == 3
    for frame in (1, 2, 3):
        image, _ = scene.render(frame=frame)
        glint.write(tmp_path / f"py-{frame}.exr", image)
        assert (tmp_path / f"py-{frame}.exr").read_bytes() == (tmp_path / f"cmd-0{frame}.exr").read_bytes()
    first, _ = scene.render(frame=1)
    last, _ = scene.render(frame=3)
    assert not np.array_equal(first, last)
    with pytest.raises(ValueError, match="frame 4 does not exist"):
        scene.render(frame=4)


ANIMATED = """
[render]
width = 24
height = 16

[camera]
position = [0, 1, -5]
look_at = [0, 1, 0]

[[light]]
type = "point"
position = [-3, 5, -4]

[[object]]
type = "plane"

[[object]]
type = "sphere"
name = "ball"
center = [0, 1, 0]
material = "chrome"

[animation]
frames = 3
camera = [{ frame = 1, fov = 45 }, { frame = 3, fov = 35 }]

[[animation.object]]
name = "ball"
keys = [{ frame = 1, translate = [-1, 0, 0] }, { frame = 3, translate = [1, 0.5, 0] }]
"""
