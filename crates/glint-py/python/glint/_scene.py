"""``glint.Scene``: a scene from a file, from text, or made in code, and what it renders.

A scene made in code is a document of the scene format (docs/scene-format.md) that the
builder methods fill in, key for key as a TOML file would have them. Rendering hands that
document, as JSON text, to the same reader the ``glint`` command uses, so a builder scene is
checked by the same rules and a mistake gets the same message, pointing at the line of the
document (``scene.source`` shows it).

A scene keeps the text it was read from and the bytes of every file it read (meshes, MTL
files), so it pickles whole and renders on a machine that has none of them (``glint.dask``).
"""

import hashlib
import json
import threading

import numpy as np

from . import _glint

#: What a builder scene is called in messages.
BUILDER_NAME = "<glint.Scene>"
#: Frames kept built: a worker rendering an animation builds each frame once and moves on.
KEPT_FRAMES = 2


class Scene:
    """A scene. ``Scene()`` starts an empty one to fill in with ``set_camera``,
    ``add_sphere``, ``add_light``... ; ``glint.load`` and ``glint.loads`` read one."""

    def __init__(self):
        self._document = {}
        self._source = None  # (text, format, name, directory) of a scene read from text
        self._init_cache()

    def _init_cache(self):
        self._files = None  # path -> bytes of every file the scene read, once it has been read
        self._compiled = {}  # frame -> _glint.CompiledScene
        self._lock = threading.Lock()

    # -- reading -------------------------------------------------------------------------

    @classmethod
    def _from_path(cls, path):
        compiled, text, format, directory, files = _glint.load_path(path, 1)
        return cls._read(compiled, (text, format, path, directory), files)

    @classmethod
    def _from_text(cls, text, format, name, directory):
        compiled, files = _glint.load_text(text, format, name, directory, None, 1)
        return cls._read(compiled, (text, compiled.format, name, directory), files)

    @classmethod
    def _read(cls, compiled, source, files):
        scene = cls()
        scene._source = source
        scene._files = dict(files)
        scene._compiled[1] = compiled
        return scene

    def _text(self):
        """(text, format, name, directory) of what the reader reads."""
        if self._source is not None:
            return self._source
        return (_document_json(self._document), "json", BUILDER_NAME, ".")

    def compiled(self, frame=1):
        """The scene built for ``frame`` (from 1), by glint's reader; raises ``SceneError``."""
        frame = 1 if frame is None else int(frame)
        with self._lock:
            compiled = self._compiled.get(frame)
            if compiled is None:
                text, format, name, directory = self._text()
                compiled, files = _glint.load_text(text, format, name, directory, self._files, frame)
                if self._files is None:
                    self._files = dict(files)
                self._compiled[frame] = compiled
                while len(self._compiled) > KEPT_FRAMES:
                    del self._compiled[next(iter(self._compiled))]
            return compiled

    def check(self):
        """Reads the scene as a render would, raising ``SceneError`` for its mistakes;
        returns what loading found worth telling (mesh sizes, dropped triangles)."""
        return list(self.compiled(1).notes)

    @property
    def source(self):
        """The text the reader reads: the file's, or a builder scene's document as JSON."""
        return self._text()[0]

    @property
    def format(self):
        """"toml", "json" or "rtc-yaml"."""
        return self._text()[1]

    @property
    def name(self):
        """The scene's name in messages: the path as given, ``<string>``, ``<glint.Scene>``."""
        return self._text()[2]

    @property
    def frames(self):
        """The frame count of an animated scene (``[animation] frames``); ``None`` for a
        still."""
        return self.compiled(1).frames

    @property
    def size(self):
        """The scene's own (width, height, samples per axis)."""
        return tuple(self.compiled(1).size)

    @property
    def files(self):
        """The files the scene read, path to bytes."""
        self.compiled(1)
        return dict(self._files or {})

    def digest(self):
        """A SHA-256 of everything the scene is made of (text, name, files): equal digests,
        equal renders."""
        hash = hashlib.sha256()
        for part in self._text():
            hash.update(str(part).encode() + b"\0")
        for path, data in sorted(self.files.items()):
            hash.update(path.encode() + b"\0" + data)
        return hash.hexdigest()

    # -- rendering -----------------------------------------------------------------------

    def render(
        self,
        width=None,
        height=None,
        samples=None,
        *,
        threads=None,
        region=None,
        sample_range=None,
        frame=None,
        max_depth=None,
        min_weight=None,
        count_traversal=False,
    ):
        """Renders; returns ``(image, stats)``: a float32 array (height, width, 3) of linear
        RGB and the statistics as ``glint render --stats=json`` prints them.

        ``width``, ``height``, ``samples`` (per axis: 3 is 3 x 3 per pixel), ``max_depth`` and
        ``min_weight`` override the scene's ``[render]``, as the command's options do.
        ``threads`` defaults to one per core. ``region=(x0, y0, x1, y1)`` renders only those
        pixels (x0 <= x < x1); ``sample_range=(first, count)`` only those of each pixel's
        samples (their mean). Pieces assemble to the whole render bit for bit: regions by
        placing them, sample runs with ``glint.assemble_samples``. Ctrl-C stops the render
        between tiles with ``KeyboardInterrupt``; other Python threads run meanwhile."""
        compiled = self.compiled(frame)
        data, out_width, out_height, stats = compiled.render(
            width,
            height,
            samples,
            max_depth,
            min_weight,
            threads,
            None if region is None else tuple(int(v) for v in region),
            None if sample_range is None else tuple(int(v) for v in sample_range),
            count_traversal,
        )
        image = np.frombuffer(data, dtype=np.float32).reshape(out_height, out_width, 3)
        return image, json.loads(stats)

    def explain(
        self, x, y, sample=0, *, width=None, height=None, samples=None, frame=None, max_depth=None, min_weight=None,
        format="json", view="top",
    ):
        """The ray tree of one sample of pixel (x, y), as ``glint explain --format FORMAT
        --view VIEW`` writes it: for "json" a dict of docs/explain-schema.md; for "text",
        "dot" (Graphviz) and "svg" (the rays drawn in the "top", "side" or "front" view)
        the document as a str."""
        compiled = self.compiled(frame)
        document = compiled.explain(x, y, sample, width, height, samples, max_depth, min_weight, format, view)
        return json.loads(document) if format == "json" else document

    # -- building ------------------------------------------------------------------------

    def _edit(self):
        if self._source is not None:
            raise TypeError(f"{self._source[2]} was read from text; only a Scene() made in code can be changed")
        self._init_cache()
        return self._document

    def set_render(self, **keys):
        """Sets ``[render]`` keys: width, height, samples, max_depth, min_weight,
        sampler, background, ambient, tir, shade_inside, outside_ior, and one of ``adaptive=``
        (adaptive anti-aliasing's threshold) or ``noise_target=`` (sample each pixel until
        its noise is this low; docs/scene-format.md)."""
        self._edit().setdefault("render", {}).update(_plain(keys))
        return self

    def set_camera(self, position, look_at, **keys):
        """Sets ``[camera]``: position, look_at, and up, fov; and for depth of field a thin
        lens: ``aperture=`` (its radius in scene units) or ``f_number=`` with
        ``focal_length=``, ``focus_distance=`` or ``focus_on=`` (a point), and
        ``aperture_blades=``, ``aperture_rotation=`` for a polygonal aperture; for motion
        blur over the animation's keyframes ``shutter=(open, close)`` in frames from the
        frame rendered (``(0, 0.5)``: open at the frame for half a frame), as the scene
        format has them (docs/scene-format.md)."""
        self._edit()["camera"] = _plain({"position": position, "look_at": look_at, **keys})
        return self

    def add_material(self, name, preset=None, **keys):
        """Adds ``[materials.NAME]``: from a ready material (``preset="glass"``), or
        ``extends=`` another, and its keys (color, diffuse, reflective, transparency, ior...).

        The optics keys pass through as the scene format has them (docs/scene-format.md):
        ``fresnel="none" | "schlick" | "exact"``; the absorption of the material's medium,
        ``attenuation_color=[r, g, b]`` and ``attenuation_distance=d`` (glTF's Beer-Lambert
        law) or POV-Ray's ``fade_distance``, ``fade_power`` and ``fade_color``;
        ``dispersion=`` (glTF's 20 / V_d) or ``abbe=`` (V_d), with ``dispersion_samples=N``;
        and ``metal="gold"`` (a measured metal, as ``glint presets`` lists them) or
        ``metal={"n": [r, g, b], "k": [r, g, b]}``. Glossy surfaces: ``roughness=`` (both
        sides) or ``reflect_roughness=`` and ``transmit_roughness=`` (0 to 1), with
        ``glossy_samples=N``."""
        self._edit().setdefault("materials", {})[name] = _plain({"preset": preset, **keys})
        return self

    def add_light(self, type="point", **keys):
        """Adds a ``[[light]]``: ``type`` "point" (position), "directional" (direction),
        "spot" (position, look_at or direction, inner_angle, outer_angle), or an area light,
        "rect" (position, u, v), "disk" (position, radius, normal or look_at) or "sphere"
        (position, radius), with samples, jitter and adaptive; and color, intensity,
        ambient, falloff."""
        self._edit().setdefault("light", []).append(_plain({"type": type, **keys}))
        return self

    def add_point_light(self, position, **keys):
        return self.add_light("point", position=position, **keys)

    def add_rect_light(self, position, u, v, samples=4, **keys):
        """Adds a rectangle light centred on ``position`` with edge vectors ``u`` and ``v``,
        sampled in ``samples`` x ``samples`` strata (docs/scene-format.md, Area lights)."""
        return self.add_light("rect", position=position, u=u, v=v, samples=samples, **keys)

    def add_object(self, type, material=None, **keys):
        """Adds an ``[[object]]`` of any ``type`` with its keys. ``material`` is a name of
        ``add_material``, a ready material ("glass", "mirror", ... as ``glint presets``
        lists), or a dict of material keys."""
        self._edit().setdefault("object", []).append(_plain({"type": type, "material": material, **keys}))
        return self

    def add_sphere(self, center=(0, 0, 0), radius=1, material=None, **keys):
        return self.add_object("sphere", material, center=center, radius=radius, **keys)

    def add_plane(self, point=(0, 0, 0), normal=(0, 1, 0), material=None, **keys):
        return self.add_object("plane", material, point=point, normal=normal, **keys)

    def add_box(self, min=(-1, -1, -1), max=(1, 1, 1), material=None, **keys):
        return self.add_object("box", material, min=min, max=max, **keys)

    def add_mesh(self, file, material=None, **keys):
        """Adds a mesh from an OBJ or PLY file, relative to the current directory."""
        return self.add_object("mesh", material, file=str(file), **keys)

    def set_animation(self, frames):
        """Makes the scene frames 1 to ``frames``, moved by ``add_camera_key`` and
        ``add_object_key``."""
        self._edit().setdefault("animation", {})["frames"] = frames
        return self

    def add_camera_key(self, frame, **keys):
        """A keyframe of the camera: position, look_at, up or fov at ``frame``."""
        animation = self._edit().setdefault("animation", {})
        animation.setdefault("camera", []).append(_plain({"frame": frame, **keys}))
        return self

    def add_object_key(self, name, frame, **keys):
        """A keyframe of the object (or group) ``name``: translate, scale, rotate_x,
        rotate_y or rotate_z at ``frame``."""
        tracks = self._edit().setdefault("animation", {}).setdefault("object", [])
        track = next((track for track in tracks if track["name"] == name), None)
        if track is None:
            track = {"name": name, "keys": []}
            tracks.append(track)
        track["keys"].append(_plain({"frame": frame, **keys}))
        return self

    # -- pickling ------------------------------------------------------------------------

    def __getstate__(self):
        self.compiled(1)  # so the files travel with it
        return {"document": self._document, "source": self._source, "files": self._files}

    def __setstate__(self, state):
        self._document = state["document"]
        self._source = state["source"]
        self._init_cache()
        self._files = state["files"]

    def __repr__(self):
        return f"<glint.Scene {self.name}>"


def _plain(value):
    """``value`` as JSON's types: tuples and arrays as lists, numpy numbers as numbers; keys
    whose value is ``None`` left out, so they keep their defaults."""
    if isinstance(value, dict):
        return {str(key): _plain(item) for key, item in value.items() if item is not None}
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def _document_json(value, indent=""):
    """JSON with one key per line and short lists of numbers on one line, so a message's
    line and caret point at the key that is wrong."""
    inner = indent + "  "
    if isinstance(value, dict) and value:
        items = [f"{inner}{json.dumps(key)}: {_document_json(item, inner)}" for key, item in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list) and any(isinstance(item, dict) for item in value):
        items = [inner + _document_json(item, inner) for item in value]
        return "[\n" + ",\n".join(items) + "\n" + indent + "]"
    return json.dumps(value)
