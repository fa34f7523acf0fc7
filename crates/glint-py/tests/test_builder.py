"""Scenes made in code: the same document a file holds, checked by the same reader, so they
render like the file and fail with the file's messages."""

import pickle

import numpy as np
import pytest

import glint


def build_small():
    scene = glint.Scene()
    scene.set_render(width=37, height=23, samples=3)
    scene.set_camera(position=(0, 1.2, -5), look_at=np.array([0, 0.8, 0]))
    scene.add_point_light(position=[-4, 6, -5])
    scene.add_plane(material={"color": {"pattern": "checker", "colors": [[0.9, 0.9, 0.9], [0.2, 0.2, 0.2]]}})
    scene.add_sphere(center=(-0.6, 0.8, 0), radius=0.8, material="glass", name="glass ball")
    scene.add_sphere(center=(1.2, 0.6, 1), radius=0.6, material="mirror", name="mirror ball")
    return scene


def test_a_built_scene_renders_as_the_same_file(small_scene_path):
    built, _ = build_small().render()
    loaded, _ = glint.load(small_scene_path).render()
    assert np.array_equal(built.view(np.uint32), loaded.view(np.uint32))


def test_materials_by_preset_and_named_materials():
    scene = glint.Scene().set_camera((0, 0, -4), (0, 0, 0)).add_point_light((0, 4, -4))
    scene.add_material("red glass", preset="glass", transparency=[0.9, 0.1, 0.1])
    scene.add_sphere(material="red glass").add_box(min=(-3, -2, 2), max=(3, 2, 3), material="chrome")
    image, stats = scene.render(width=16, height=16)
    assert stats["rays"]["refracted"] > 0 and image.max() > 0


def test_a_built_scene_s_mistakes_are_the_reader_s_messages():
    scene = glint.Scene().set_camera((0, 1, -5), (0, 1, 0))
    scene.add_sphere(radius=-1, material="glas")
    with pytest.raises(glint.SceneError) as caught:
        scene.render(width=8, height=8)
    text = str(caught.value)
    assert "--> <glint.Scene>:" in text and "did you mean `glass`?" in text
    lines = [scene.source.splitlines()[d["line"] - 1].strip() for d in caught.value.diagnostics]
    assert lines == ['"material": "glas",', '"radius": -1']


def test_a_scene_read_from_a_file_cannot_be_changed(small_scene_path):
    with pytest.raises(TypeError, match="only a Scene"):
        glint.load(small_scene_path).add_sphere()


def test_a_built_animation(tmp_path):
    scene = build_small().set_animation(4)
    scene.add_camera_key(1, fov=45).add_camera_key(4, fov=30)
    scene.add_object_key("glass ball", 1, translate=(0, 0, 0)).add_object_key("glass ball", 4, translate=(0, 1, 0))
    assert scene.frames == 4
    first, _ = scene.render(frame=1, width=12, height=8)
    last, _ = scene.render(frame=4, width=12, height=8)
    assert not np.array_equal(first, last)


def test_a_scene_pickles_with_its_mesh_files(root, tmp_path, monkeypatch):
    monkeypatch.chdir(root)
    scene = glint.load("examples/shapes.toml")
    assert any(path.endswith(".ply") or path.endswith(".obj") for path in scene.files)
    before, _ = scene.render(width=24, height=16)
    data = pickle.dumps(scene)
    monkeypatch.chdir(tmp_path)  # where the files are not
    copy = pickle.loads(data)
    after, _ = copy.render(width=24, height=16)
    assert np.array_equal(before.view(np.uint32), after.view(np.uint32))
    assert copy.digest() == scene.digest()


OPTICS_TOML = """
[render]
width = 40
height = 24
samples = 2
background = [0.5, 0.6, 0.8]

[camera]
position = [0, 1.2, -5]
look_at = [0, 0.7, 0]

[materials.teal]
preset = "glass"
fresnel = "exact"
attenuation_color = [0.3, 0.8, 0.7]
attenuation_distance = 0.5
dispersion = 1.0
dispersion_samples = 5

[materials.measured_gold]
metal = "gold"
specular = 1
diffuse = 0

[[light]]
type = "point"
position = [-4, 6, -5]

[[object]]
type = "plane"
point = [0, 0, 0]
normal = [0, 1, 0]
material = { color = { pattern = "checker", colors = [[0.9, 0.9, 0.9], [0.2, 0.2, 0.2]] } }

[[object]]
type = "sphere"
center = [-1.1, 0.7, 0]
radius = 0.7
material = "teal"

[[object]]
type = "sphere"
center = [1.1, 0.7, 0]
radius = 0.7
material = "measured_gold"

[[object]]
type = "sphere"
center = [0, 0.3, -1.5]
radius = 0.3
material = { metal = { n = [1.5, 1.5, 1.5], k = [3, 3, 3] }, diffuse = 0 }
"""


def build_optics():
    scene = glint.Scene()
    scene.set_render(width=40, height=24, samples=2, background=[0.5, 0.6, 0.8])
    scene.set_camera(position=(0, 1.2, -5), look_at=(0, 0.7, 0))
    scene.add_material(
        "teal", preset="glass", fresnel="exact", attenuation_color=[0.3, 0.8, 0.7], attenuation_distance=0.5,
        dispersion=1.0, dispersion_samples=5,
    )
    scene.add_material("measured_gold", metal="gold", specular=1, diffuse=0)
    scene.add_point_light(position=[-4, 6, -5])
    scene.add_plane(material={"color": {"pattern": "checker", "colors": [[0.9, 0.9, 0.9], [0.2, 0.2, 0.2]]}})
    scene.add_sphere(center=(-1.1, 0.7, 0), radius=0.7, material="teal")
    scene.add_sphere(center=(1.1, 0.7, 0), radius=0.7, material="measured_gold")
    scene.add_sphere(center=(0, 0.3, -1.5), radius=0.3,
                     material={"metal": {"n": [1.5, 1.5, 1.5], "k": [3, 3, 3]}, "diffuse": 0})
    return scene


def test_the_builder_takes_the_optics_keys_as_the_file_does(tmp_path):
    # Fresnel, absorption, dispersion and metals pass through to the document, so the built
    # scene renders bit for bit as the same scene written as TOML.
    built, stats = build_optics().render()
    path = tmp_path / "optics.toml"
    path.write_text(OPTICS_TOML)
    loaded, _ = glint.load(str(path)).render()
    assert np.isfinite(built).all()
    assert stats["rays"]["refracted"] > 0
    assert np.array_equal(built.view(np.uint32), loaded.view(np.uint32))
    # Gold's measured index reflects more red than blue: its ball is warm.
    gold = built[10:15, 24:29].reshape(-1, 3).mean(axis=0)
    assert gold[0] > 1.2 * gold[2], gold
    # Without its optics keys the teal glass is the ready glass: the image differs.
    plain = glint.loads(
        OPTICS_TOML.replace('fresnel = "exact"\nattenuation_color = [0.3, 0.8, 0.7]\n', "")
        .replace("attenuation_distance = 0.5\ndispersion = 1.0\ndispersion_samples = 5\n", "")
    )
    assert not np.array_equal(plain.render()[0], built)


def test_a_built_thin_lens_is_the_file_s_and_aperture_zero_is_the_pinhole(tmp_path):
    def lens_scene(**lens):
        scene = glint.Scene().set_render(width=24, height=16, samples=2)
        scene.set_camera((0, 1.2, -5), (0, 0.8, 0), **lens).add_point_light((-4, 6, -5))
        return scene.add_plane().add_sphere(center=(0, 0.8, 2), radius=0.8, material="mirror")

    pinhole, _ = lens_scene().render()
    zero, _ = lens_scene(aperture=0, focus_distance=3).render()
    assert np.array_equal(pinhole.view(np.uint32), zero.view(np.uint32))
    lensed, _ = lens_scene(aperture=0.2, focus_on=(0, 0.8, 2), aperture_blades=6).render()
    assert not np.array_equal(pinhole, lensed)
    path = tmp_path / "lens.toml"
    path.write_text(
        "[render]\nwidth = 24\nheight = 16\nsamples = 2\n\n"
        "[camera]\nposition = [0, 1.2, -5]\nlook_at = [0, 0.8, 0]\naperture = 0.2\n"
        "focus_on = [0, 0.8, 2]\naperture_blades = 6\n\n"
        "[[light]]\ntype = \"point\"\nposition = [-4, 6, -5]\n\n[[object]]\ntype = \"plane\"\n\n"
        "[[object]]\ntype = \"sphere\"\ncenter = [0, 0.8, 2]\nradius = 0.8\nmaterial = \"mirror\"\n"
    )
    from_file, _ = glint.load(path).render()
    assert np.array_equal(lensed.view(np.uint32), from_file.view(np.uint32))
    with pytest.raises(glint.SceneError, match="not in front of the camera"):
        lens_scene(aperture=0.2, focus_distance=-1).render()


def test_a_built_shutter_blurs_the_animated_ball_as_the_file_does(tmp_path):
    def rolling(**camera):
        scene = glint.Scene().set_render(width=24, height=16, samples=2)
        scene.set_camera((0, 1.2, -5), (0, 0.8, 0), **camera).add_point_light((-4, 6, -5))
        scene.add_plane().add_sphere(radius=0.6, name="ball").set_animation(2)
        scene.add_object_key("ball", 1, translate=(-1, 0.6, 0)).add_object_key("ball", 2, translate=(1, 0.6, 0))
        return scene

    still, _ = rolling().render()
    empty, _ = rolling(shutter=(0.5, 0.5)).render()
    assert np.array_equal(still.view(np.uint32), empty.view(np.uint32))
    blurred, _ = rolling(shutter=(0, 1)).render()
    assert not np.array_equal(still, blurred)
    path = tmp_path / "rolling.json"
    path.write_text(rolling(shutter=(0, 1)).source)
    from_file, _ = glint.load(path).render()
    assert np.array_equal(blurred.view(np.uint32), from_file.view(np.uint32))
    with pytest.raises(glint.SceneError, match="closes .* before it opens"):
        rolling(shutter=(1, 0)).render()


def test_a_rect_light_sends_its_strata_of_feelers():
    # 3 x 3 strata: up to nine feelers from every point (none to the strata behind it), a
    # soft shadow that grades between the blocked and the free.
    scene = glint.Scene().set_camera((0, 3, -5), (0, 0, 0))
    scene.add_rect_light(position=(0, 4, 0), u=(2, 0, 0), v=(0, 0, 2), samples=3)
    scene.add_plane(material={"color": [0.8, 0.8, 0.8]})
    scene.add_sphere(center=(0, 1, 0), radius=0.7, material={"color": [0.8, 0.3, 0.2]})
    image, stats = scene.render(width=24, height=16, samples=1)
    feelers = stats["shadow_feelers"]
    assert 6 * stats["hits"] < stats["rays"]["shadow"] <= 9 * stats["hits"]
    assert feelers["free"] > 0 and feelers["blocked"] > 0 and image.max() > 0
