"""glint.dask on a LocalCluster: tiles, runs of samples and frames rendered as tasks come
back as the single-machine render, bit for bit, also when a worker is killed mid-render."""

import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

import glint  # noqa: E402
import glint.dask  # noqa: E402

from test_render import ANIMATED  # noqa: E402


def local_cluster():
    return distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40
    )


@pytest.fixture(scope="module")
def client():
    with local_cluster() as cluster, distributed.Client(cluster) as client:
        yield client


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def test_tiles_rendered_as_tasks_are_the_single_machine_render(client, root, tmp_path):
    # The scene and its meshes are removed before the render: the workers get them from the
    # scene itself, not from a shared file system.
    copy = tmp_path / "copy"
    shutil.copytree(root / "examples" / "meshes", copy / "meshes")
    shutil.copy(root / "examples" / "shapes.toml", copy / "shapes.toml")
    scene = glint.load(copy / "shapes.toml")
    shutil.rmtree(copy)
    alone, _ = scene.render(width=70, height=40)
    farmed, info = glint.dask.render(scene, client, width=70, height=40, tile=16)
    assert info["tasks"] == 5 * 3
    assert same_bits(farmed, alone)


OPTICS = """
[render]
width = 40
height = 30
samples = 2
background = [0.2, 0.3, 0.5]

[camera]
position = [0, 1.5, -6]
look_at = [0, 0.6, 0]

[materials.tinted]
preset = "glass"
attenuation_color = [0.4, 0.8, 0.6]
attenuation_distance = 0.7

[materials.fiery]
preset = "glass"
fresnel = "schlick"
dispersion = 1.2
dispersion_samples = 5

[[light]]
type = "point"
position = [-3, 6, -4]

[[object]]
type = "plane"

[[object]]
type = "sphere"
center = [-1.8, 0.8, 0]
radius = 0.8
material = "tinted"

[[object]]
type = "sphere"
center = [0, 0.8, 0]
radius = 0.8
material = "fiery"

[[object]]
type = "sphere"
center = [1.8, 0.8, 0]
radius = 0.8
material = "gold"
"""


def test_fresnel_absorption_dispersion_and_metals_farmed_as_tasks_are_the_single_machine_render(client):
    scene = glint.loads(OPTICS)
    alone, _ = scene.render()
    tiles, _ = glint.dask.render(scene, client, tile=16)
    samples, _ = glint.dask.render(scene, client, split="samples", parts=2)
    assert same_bits(tiles, alone) and same_bits(samples, alone)


def test_runs_of_samples_rendered_as_tasks_are_the_single_machine_render(client, small_scene_path):
    scene = glint.load(small_scene_path)
    alone, _ = scene.render()
    farmed, info = glint.dask.render(scene, client, split="samples", parts=4)
    assert info["tasks"] == 4
    assert same_bits(farmed, alone)


def test_frames_are_written_as_they_arrive_and_a_rerun_skips_them(client, tmp_path):
    scene_path = tmp_path / "anim.toml"
    scene_path.write_text(ANIMATED)
    scene = glint.load(scene_path)
    pattern = str(tmp_path / "frame-####.exr")
    arrived = []
    written = glint.dask.render_frames(scene, pattern, client, on_frame=lambda frame, path: arrived.append(frame))
    assert sorted(arrived) == [1, 2, 3] and len(written) == 3
    for frame in (1, 2, 3):
        alone, _ = scene.render(frame=frame)
        glint.write(tmp_path / "alone.exr", alone)
        assert (tmp_path / f"frame-000{frame}.exr").read_bytes() == (tmp_path / "alone.exr").read_bytes()
    os.remove(tmp_path / "frame-0002.exr")
    again = glint.dask.render_frames(scene, pattern, client)
    assert again == [str(tmp_path / "frame-0002.exr")]


def test_a_worker_killed_mid_render_loses_only_its_tasks(small_scene_path):
    scene = glint.load(small_scene_path)
    options = {"width": 160, "height": 96, "samples": 2}
    alone, _ = scene.render(**options)
    with local_cluster() as cluster, distributed.Client(cluster) as client:
        pids = client.run(os.getpid)
        victim = sorted(pids.values())[0]
        started = {}

        def kill_when_busy():
            # Once tasks are running on the victim, kill its process (its nanny starts a new one).
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:
                processing = client.processing()
                busy = [address for address, keys in processing.items() if keys and pids.get(address) == victim]
                if busy:
                    started["at"] = time.monotonic()
                    os.kill(victim, signal.SIGKILL)
                    return
                time.sleep(0.01)

        killer = threading.Thread(target=kill_when_busy)
        killer.start()
        farmed, info = glint.dask.render(scene, client, tile=16, retries=3, **options)
        killer.join()
        assert "at" in started, "the worker was never seen busy"
        assert same_bits(farmed, alone)
        assert info["tasks"] == 10 * 6


def test_the_command_hands_dask_renders_to_python(tmp_path, run_glint, small_scene_path):
    env = dict(os.environ, GLINT_PYTHON=sys.executable)
    run_glint("render", small_scene_path, "-o", tmp_path / "alone.exr", "-q")
    run_glint("render", small_scene_path, "--dask", "local:2", "-o", tmp_path / "farmed.exr", "-q", env=env)
    assert (tmp_path / "farmed.exr").read_bytes() == (tmp_path / "alone.exr").read_bytes()


def test_the_command_says_what_is_missing_without_python_s_glint(tmp_path, run_glint, small_scene_path):
    env = dict(os.environ, GLINT_PYTHON=str(tmp_path / "no-python"))
    result = run_glint("render", small_scene_path, "--dask", "local", check=False, env=env)
    assert result.returncode == 2
    assert "--dask runs Python's glint module" in result.stderr
    fake = tmp_path / "python-without-glint"
    fake.write_text(f"#!/bin/sh\nexec {sys.executable} -I -S \"$@\"\n")
    fake.chmod(0o755)
    env = dict(os.environ, GLINT_PYTHON=str(fake))
    result = run_glint("render", small_scene_path, "--dask", "local", check=False, env=env)
    assert result.returncode == 2
    assert "--dask needs glint and Dask" in result.stderr
    assert "No module named" in result.stderr


def test_python_m_glint_dask_renders_frames(tmp_path):
    scene_path = tmp_path / "anim.toml"
    scene_path.write_text(ANIMATED)
    command = [sys.executable, "-m", "glint.dask", str(scene_path), "--address", "local:1", "--frames", "2-3"]
    command += ["-o", str(tmp_path / "f-##.exr"), "-q"]
    subprocess.run(command, check=True, timeout=120)
    assert sorted(p.name for p in tmp_path.glob("f-*.exr")) == ["f-02.exr", "f-03.exr"]
