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
