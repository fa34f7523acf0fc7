"""A scene's mistakes arrive as `glint.SceneError`, with the `glint` command's own report:
file:line:column, the line, a caret and a hint, every mistake at once."""

import pytest

import glint

BROKEN = """[camera]
position = [0, 1, -5]
look_at = [0, 1, 0]

[[object]]
type = "sphere"
radius = -1
material = "glas"
"""


def test_a_file_s_mistakes_are_the_command_s_report(tmp_path, run_glint):
    path = tmp_path / "broken.toml"
    path.write_text(BROKEN)
    with pytest.raises(glint.SceneError) as caught:
        glint.load(path)
    error = caught.value
    command = run_glint("check", path, check=False)
    assert command.returncode == 2
    assert str(error) in command.stderr
    assert f"--> {path}:7:10" in str(error)
    assert "did you mean `glass`?" in str(error)
    assert isinstance(error, ValueError)
    places = [(d["line"], d["column"]) for d in error.diagnostics]
    assert places == [(7, 10), (8, 12)]
    assert error.diagnostics[1]["help"] == "did you mean `glass`?"
    assert error.diagnostics[0]["file"] == str(path)


def test_text_is_reported_under_its_name():
    with pytest.raises(glint.SceneError) as caught:
        glint.loads('{ "camera": { "position": [0, 1, -5], "look_at": [0, 1, 0] }, "objekt": [] }', "json", name="s.json")
    assert "--> s.json:1:63" in str(caught.value)
    assert "unknown key `objekt` in the scene" in str(caught.value)


def test_a_mistake_without_a_place_has_none():
    with pytest.raises(glint.SceneError) as caught:
        glint.loads("[render]\nwidth = 10\n")
    assert caught.value.diagnostics[0]["message"] == "the scene has no camera"
    assert caught.value.diagnostics[0]["line"] is None


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="cannot read"):
        glint.load(tmp_path / "nowhere.toml")


def test_an_unknown_format_is_a_value_error():
    with pytest.raises(ValueError, match="unknown scene format `yaml2`"):
        glint.loads("", "yaml2")


def test_a_mesh_that_is_missing_is_reported_at_its_file_key(tmp_path):
    path = tmp_path / "mesh.toml"
    path.write_text('[camera]\nposition = [0, 1, -5]\nlook_at = [0, 1, 0]\n\n[[object]]\ntype = "mesh"\nfile = "gone.ply"\n')
    with pytest.raises(glint.SceneError, match=r"mesh.toml:7:8"):
        glint.load(path)
