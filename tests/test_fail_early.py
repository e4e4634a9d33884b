"""Every check that can be made before rendering is made before the first frame; a failed
frame leaves the frames before it and no partial file."""

import math

import pytest

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.batch import cli
from charcoal.charcoal_addon.batch.render_job import RenderJob, render_sequence

pytestmark = pytest.mark.blender


def one_line_error(capsys, argv) -> str:
    code = cli.main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    return err


@pytest.mark.parametrize("output, says", [("/proc/x.png", "/proc"), ("/proc/self/nope/x.png", "cannot create")])
def test_unwritable_output_fails_before_blender_works(bpy_module, capsys, output, says):
    err = one_line_error(capsys, ["render", "-o", output, "--resolution", "16x16", "--samples", "1"])
    assert says in err and "internal error" not in err
    assert "Charcoal" not in bpy_module.data.materials  # nothing was built


def test_output_under_a_file_and_wrong_format_fail(bpy_module, capsys, tmp_path):
    (tmp_path / "file").write_text("x")
    assert "cannot create" in one_line_error(capsys, ["render", "-o", str(tmp_path / "file" / "x.png")])
    assert ".png" in one_line_error(capsys, ["render", "-o", str(tmp_path / "x.jpg")])
    assert "frames" in one_line_error(capsys, ["render", "-o", str(tmp_path / "x.png"), "--frames", "9-2"])


def test_output_folder_is_created(bpy_module, tmp_path):
    path = api.check_output(tmp_path / "new" / "deeper" / "x.png")
    assert path.parent.is_dir() and list(path.parent.iterdir()) == []  # the probe is gone


def cube_scene(bpy):
    scene = bpy.context.scene
    scene.render.resolution_x = scene.render.resolution_y = 16
    cube = bpy.data.objects["Cube"]
    api.apply([cube])
    return scene, cube


def test_nan_vertex_is_named_with_its_count(bpy_module, tmp_path):
    bpy = bpy_module
    scene, cube = cube_scene(bpy)
    cube.data.vertices[0].co = (math.nan, 0.0, 0.0)
    cube.data.vertices[3].co = (0.0, math.nan, 0.0)  # (RNA clamps infinity to FLT_MAX)
    with pytest.raises(api.CharcoalError, match=r"'Cube' has 2 vertices with non-finite") as caught:
        api.render(tmp_path / "x.png", samples=1)
    assert "\n" not in str(caught.value)
    assert list(tmp_path.iterdir()) == []
    cube.hide_render = True  # hidden from renders: not drawn, not checked
    api.check_geometry(scene)


def test_a_failed_render_leaves_no_file(bpy_module, tmp_path, monkeypatch):
    cube_scene(bpy_module)

    def half_written(scene, path):
        path.write_bytes(b"\x89PNG half")
        raise RuntimeError("Error: cannot save")

    monkeypatch.setattr(api, "_render_still", half_written)
    with pytest.raises(RuntimeError):
        api.render(tmp_path / "x.png", samples=1)
    assert list(tmp_path.iterdir()) == []


def test_a_batch_failing_at_frame_3_keeps_frames_1_and_2(bpy_module, tmp_path):
    bpy = bpy_module
    scene, cube = cube_scene(bpy)

    def break_at_3(scene, *_):
        if scene.frame_current == 3:
            cube.data.vertices[0].co = (math.nan, 0.0, 0.0)

    job = RenderJob(mesh=None, output=tmp_path / "f.png", frames=(1, 3), samples=1, resolution=(16, 16), paper=None)
    bpy.app.handlers.frame_change_post.append(break_at_3)
    try:
        with pytest.raises(api.CharcoalError, match=r"frame 3 \(3 of 3\) failed: .*'Cube' has 1 vertices.*frames 1-2"):
            render_sequence(job, scene)
    finally:
        bpy.app.handlers.frame_change_post.remove(break_at_3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f_0001.png", "f_0002.png"]


def test_a_bad_wall_fails_before_blender_works(bpy_module, capsys, tmp_path):
    out = str(tmp_path / "x.png")
    for argv, says in ((["--wall", "1.5"], "wall must be"), (["--wall", "nan"], "wall must be"),
                       (["--wall", "x"], "expected a number"), (["--wall", "0.5", "--no-ground"], "--ground")):
        assert says in one_line_error(capsys, ["render", "-o", out, "--resolution", "16x16", *argv])
    assert "Charcoal" not in bpy_module.data.materials  # nothing was built
    assert list(tmp_path.iterdir()) == []
