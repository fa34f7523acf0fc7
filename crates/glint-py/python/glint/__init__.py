"""glint: a recursive (Whitted-style) ray tracer.

    import glint
    scene = glint.load("examples/whitted.toml")
    image, stats = scene.render(width=320, height=240)   # float32 (240, 320, 3), linear RGB
    glint.write("whitted.png", image)

Scenes come from files (``load``), from text (``loads``) or from code (``Scene()`` and its
``add_...`` methods); all three are read and checked by the same code as the ``glint``
command, and a mistake raises ``SceneError`` with the same file:line:column report.
``glint.dask`` renders on a Dask cluster. The scene format is docs/scene-format.md.
"""

import os

import numpy as np

from . import _glint
from ._errors import SceneError
from ._samples import assemble_samples, sample_runs
from ._scene import Scene

__all__ = ["Scene", "SceneError", "load", "loads", "write", "sample_runs", "assemble_samples"]
__version__ = _glint.VERSION


def load(path):
    """The scene file at ``path`` (TOML, JSON or The Ray Tracer Challenge's YAML, by its
    extension), with the mesh files it names read and kept, so the scene can be sent to
    machines that do not have them."""
    return Scene._from_path(os.fspath(path))


def loads(text, format="toml", *, name=None, directory="."):
    """A scene from ``text`` in ``format`` ("toml", "json" or "rtc-yaml"). Mesh files are
    found relative to ``directory``; messages name the scene ``name`` (default
    ``<string>``)."""
    return Scene._from_text(text, format, name or "<string>", os.fspath(directory))


def write(path, image, encoding="srgb"):
    """Writes ``image`` (height, width, 3), linear RGB, to ``path``: PNG (8-bit sRGB), OpenEXR
    (32-bit float, the pixels exactly) or PPM, by the extension. ``encoding="rtc"`` writes
    the 8-bit formats as The Ray Tracer Challenge does (linear codes, ASCII PPM), as the
    ``glint`` command does for that book's scenes."""
    if encoding not in ("srgb", "rtc"):
        raise ValueError(f'encoding is "srgb" or "rtc", not {encoding!r}')
    pixels = np.ascontiguousarray(image, dtype=np.float32)
    if pixels.ndim != 3 or pixels.shape[2] != 3:
        raise ValueError(f"an image is an array of shape (height, width, 3), not {pixels.shape}")
    height, width, _ = pixels.shape
    _glint.write_image(os.fspath(path), pixels.tobytes(), width, height, encoding == "rtc")
