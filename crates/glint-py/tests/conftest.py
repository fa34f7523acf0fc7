"""Shared fixtures: the repository, the `glint` command the Python module is held against,
and small scenes."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def glint_bin():
    """The `glint` command of this checkout (run.sh sets GLINT_BIN)."""
    path = pathlib.Path(os.environ.get("GLINT_BIN", ROOT / "target" / "debug" / "glint"))
    if not path.exists():
        pytest.fail(f"the glint command is not built at {path}: run `cargo build` or set GLINT_BIN")
    return path


@pytest.fixture(scope="session")
def run_glint(glint_bin):
    """Runs the `glint` command in the repository root; returns the finished process."""

    def run(*args, check=True, **kwargs):
        result = subprocess.run([str(glint_bin), *map(str, args)], cwd=ROOT, capture_output=True, text=True, **kwargs)
        if check and result.returncode != 0:
            raise AssertionError(f"glint {' '.join(map(str, args))} failed ({result.returncode}):\n{result.stderr}")
        return result

    return run


#: A small scene with reflection, refraction and shadows in every tile.
SMALL = """
[render]
width = 37
height = 23
samples = 3

[camera]
position = [0, 1.2, -5]
look_at = [0, 0.8, 0]

[[light]]
type = "point"
position = [-4, 6, -5]

[[object]]
type = "plane"
material = { color = { pattern = "checker", colors = [[0.9, 0.9, 0.9], [0.2, 0.2, 0.2]] } }

[[object]]
type = "sphere"
name = "glass ball"
center = [-0.6, 0.8, 0]
radius = 0.8
material = "glass"

[[object]]
type = "sphere"
name = "mirror ball"
center = [1.2, 0.6, 1]
radius = 0.6
material = "mirror"
"""


@pytest.fixture
def small_scene_path(tmp_path):
    path = tmp_path / "small.toml"
    path.write_text(SMALL)
    return path
