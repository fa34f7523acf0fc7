"""`Scene.explain` is `glint explain`: its JSON as Python dicts, its text, DOT and SVG as the
command writes them."""

import json

import pytest

import glint


def test_explain_is_the_command_s_json(run_glint, root, monkeypatch):
    monkeypatch.chdir(root)
    command = run_glint("explain", "examples/whitted.toml", "--pixel", "250,370", "--format", "json", "-W", 500, "-H", 500)
    expected = json.loads(command.stdout)
    scene = glint.load("examples/whitted.toml")
    assert scene.explain(250, 370, width=500, height=500) == expected
    assert expected["schema"] == "glint-explain"


def test_explain_a_supersampled_pixel_s_sample(run_glint, small_scene_path):
    command = run_glint("explain", small_scene_path, "--pixel", "12,9", "--sample", 4, "--format", "json")
    scene = glint.load(small_scene_path)
    explained = scene.explain(12, 9, sample=4)
    assert explained == json.loads(command.stdout)
    image, _ = scene.render(region=(12, 9, 13, 10))
    assert explained["pixel"]["color"] == pytest.approx(image[0, 0].tolist(), rel=1e-6)


def test_explain_refuses_pixels_and_samples_that_do_not_exist(small_scene_path):
    scene = glint.load(small_scene_path)
    with pytest.raises(ValueError, match=r"pixel \(99, 0\) is outside the 37x23 image"):
        scene.explain(99, 0)
    with pytest.raises(ValueError, match="sample 9 does not exist"):
        scene.explain(0, 0, sample=9)


@pytest.mark.parametrize(
    "format, view",
    [("text", "top"), ("dot", "top"), ("svg", "top"), ("svg", "side"), ("svg", "front")],
)
def test_explain_s_documents_are_the_command_s_bytes(run_glint, root, monkeypatch, format, view):
    monkeypatch.chdir(root)
    arguments = ("--pixel", "250,370", "--format", format, "--view", view, "-W", 500, "-H", 500)
    command = run_glint("explain", "examples/whitted.toml", *arguments)
    scene = glint.load("examples/whitted.toml")
    document = scene.explain(250, 370, width=500, height=500, format=format, view=view)
    assert document == command.stdout


def test_explain_refuses_formats_and_views_it_does_not_have(small_scene_path):
    scene = glint.load(small_scene_path)
    with pytest.raises(ValueError, match="unknown format `png`: the formats are json, text, dot, svg"):
        scene.explain(0, 0, format="png")
    with pytest.raises(ValueError, match="unknown view `back`: the views are top, side, front"):
        scene.explain(0, 0, format="svg", view="back")


#: A block of dispersive, absorbing glass with exact Fresnel, seen face-on by the centre pixel of a
#: 3 x 3 image: every optics field of the schema's version 2 in one tree.
OPTICS = """
[render]
width = 3
height = 3
samples = 1
max_depth = 3
background = [1, 1, 1]

[camera]
position = [0, 0, -5]
look_at = [0, 0, 0]
fov = 20

[[light]]
type = "point"
position = [0, 10, -10]

[[object]]
name = "block"
type = "box"
min = [-1, -1, 0]
max = [1, 1, 2]

[object.material]
color = [1, 1, 1]
diffuse = 0
specular = 0
transparency = 1
ior = 1.5
fresnel = "exact"
attenuation_color = [0.5, 0.5, 0.5]
attenuation_distance = 1
dispersion = 0.5
dispersion_samples = 4
"""


def test_explain_s_json_carries_fresnel_absorption_and_wavelengths(run_glint, tmp_path):
    path = tmp_path / "optics.toml"
    path.write_text(OPTICS)
    explained = glint.load(path).explain(1, 1, format="json")
    assert explained == json.loads(run_glint("explain", path, "--pixel", "1,1", "--format", "json").stdout)
    assert explained["version"] == 3  # version 2's optics fields, unchanged in 3
    tree = explained["tree"]
    # Face-on: F = ((1.5 - 1) / (1.5 + 1))^2 (Hecht, Optics, 4.6.2), the same in every channel.
    assert tree["hit"]["fresnel"] == pytest.approx([0.04] * 3, abs=1e-6)
    assert "wavelength" not in tree and "absorption" not in tree
    bands = [child for child in tree["children"] if child["kind"] == "refracted"]
    assert len(bands) == 4
    wavelengths = [band["wavelength"] for band in bands]
    assert wavelengths == sorted(set(wavelengths)) and all(400 <= w < 700 for w in wavelengths)
    for band in bands:
        # Beer-Lambert over the block's thickness: 0.5 ^ (2 / 1).
        assert band["absorption"]["length"] == pytest.approx(2.0, abs=1e-4)
        assert band["absorption"]["kept"] == pytest.approx([0.25] * 3, abs=1e-5)
        # Leaving face-on by the band's own index (Cauchy's, at its wavelength).
        interface = band["hit"]["interface"]
        leaving = ((interface["mu1"] - interface["mu2"]) / (interface["mu1"] + interface["mu2"])) ** 2
        assert band["hit"]["fresnel"] == pytest.approx([leaving] * 3, abs=1e-6)
    assert bands[0]["hit"]["interface"]["mu1"] > bands[-1]["hit"]["interface"]["mu1"], "blue bends most"
    text = glint.load(path).explain(1, 1, format="text")
    assert "Fresnel F 0.040" in text and "absorbed over 2.000: keeps (0.250 0.250 0.250)" in text
    assert f"wavelength {wavelengths[0]:.1f} nm" in text


def test_explain_leaves_the_optics_fields_out_where_no_material_uses_them(small_scene_path):
    """The small scene's glass is the ready one (exact Fresnel): with its own plain glass, no
    node of the tree carries a field of version 2."""
    plain_glass = "material = { transparency = 0.9, reflective = 0.1, ior = 1.5 }"
    small_scene_path.write_text(small_scene_path.read_text().replace('material = "glass"', plain_glass))
    tree = glint.load(small_scene_path).explain(12, 9)["tree"]
    pending = [tree]
    while pending:
        node = pending.pop()
        assert "wavelength" not in node and "absorption" not in node, node
        assert node["end"] == "missed" or "fresnel" not in node["hit"], node
        pending.extend(node["children"])
