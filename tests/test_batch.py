"""Batch rendering: frame ranges, turntables, existing .blend files, the in-Blender script."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from scenes import IN_BLENDER_SCRIPT, run_cli

pytestmark = pytest.mark.blender


def read(path):
    from PIL import Image

    return np.asarray(Image.open(path).convert("L"), dtype=float)


def test_turntable_writes_a_sequence_with_progress_and_summary(tmp_path):
    result = run_cli(["render", "--turntable", "4", "-o", str(tmp_path / "turn.png"), "--resolution", "64x48",
                  "--samples", "1", "--no-paper"], tmp_path)
    assert result.returncode == 0, result.stderr[-2000:]
    frames = sorted(tmp_path.glob("turn_*.png"))
    assert [f.name for f in frames] == [f"turn_{i:04d}.png" for i in range(1, 5)]
    assert "frame 1 of 4" in result.stdout and "frame 4 of 4" in result.stdout and "s left" in result.stdout
    assert "rendered 4 frame(s) 1-4" in result.stdout.splitlines()[-2] + result.stdout.splitlines()[-1]
    images = [read(f) for f in frames]
    assert all(np.abs(images[i] - images[i + 1]).mean() > 0.005 for i in range(3))  # it turns


def test_blend_file_with_collection_and_frame_range(tmp_path, bpy_module):
    bpy = bpy_module
    bpy.ops.mesh.primitive_monkey_add(location=(3, 0, 0))
    hero = bpy.data.collections.new("Heroes")
    bpy.context.scene.collection.children.link(hero)
    bpy.ops.mesh.primitive_torus_add()
    torus = bpy.context.active_object
    for collection in list(torus.users_collection):
        collection.objects.unlink(torus)
    hero.objects.link(torus)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 80, 60
    blend = tmp_path / "shot.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    result = run_cli(["render", "--blend", str(blend), "--collection", "Heroes", "--frames", "2-3", "--samples", "1",
                  "--preset", "smudged", "-o", str(tmp_path / "shot_####.png")], tmp_path)
    assert result.returncode == 0, result.stderr[-2000:]
    assert sorted(p.name for p in tmp_path.glob("shot_*.png")) == ["shot_0002.png", "shot_0003.png"]
    assert read(tmp_path / "shot_0002.png").shape == (60, 80)  # the .blend's own resolution
    # In process, to look inside: the preset went on the collection's meshes only.
    from charcoal.charcoal_addon.batch.render_job import RenderJob, run_render_job

    run_render_job(RenderJob(mesh=None, blend=str(blend), collection="Heroes", preset="smudged", samples=1,
                             resolution=None, output=tmp_path / "inside.png", paper=None))
    from charcoal.charcoal_addon import api

    assert api.is_charcoal(bpy.data.objects["Torus"].active_material)
    assert not api.is_charcoal(bpy.data.objects["Suzanne"].active_material)
    assert not api.is_charcoal(bpy.data.objects["Cube"].active_material)


def test_script_draws_the_open_file(tmp_path, bpy_module):
    # As `blender -b shot.blend --python run_in_blender.py -- render ...`: the open file is drawn.
    script = tmp_path / "drive.py"
    script.write_text(
        "import bpy, runpy, sys\n"
        f"bpy.ops.wm.open_mainfile(filepath={str(tmp_path / 'cube.blend')!r})\n"
        f"sys.argv = ['blender', '--', 'render', '-o', {str(tmp_path / 'cube.png')!r}, '--samples', '1', '--no-paper']\n"
        f"runpy.run_path({str(IN_BLENDER_SCRIPT)!r}, run_name='__main__')\n"
    )
    bpy = bpy_module
    bpy.context.scene.render.resolution_x, bpy.context.scene.render.resolution_y = 64, 64
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp_path / "cube.blend"))
    env = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "blender-user"))
    result = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=600, env=env)
    assert result.returncode == 0, result.stderr[-2000:]
    image = read(tmp_path / "cube.png")
    assert image.shape == (64, 64) and image.min() < 200  # the default cube, drawn


@pytest.mark.parametrize(
    "args, words",
    [(["render", "--frames", "9-3"], "frames"), (["render", "--turntable", "1"], "turntable"),
     (["render", "--blend", "nope.blend"], "not found"), (["render", "--frames", "1-2", "--turntable", "4"], "not both"),
     (["render", "--collection", "X", "MESH"], "collection"), (["render", "--collection", "X"], "collection")],
)
def test_batch_options_are_validated(tmp_path, args, words):
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    args = [str(tmp_path / "m.obj") if a == "MESH" else a for a in args]
    result = run_cli(args + ["-o", str(tmp_path / "x.png")], tmp_path)
    assert result.returncode == 2
    lines = [l for l in result.stderr.splitlines() if l.startswith("charcoal:")]
    assert len(lines) == 1 and words in lines[0], result.stderr[-1000:]


def test_frame_paths():
    from charcoal.charcoal_addon.batch.render_job import frame_path

    assert frame_path(Path("/o/a.png"), 7).name == "a_0007.png"
    assert frame_path(Path("/o/a_###.png"), 7).name == "a_007.png"
    assert frame_path(Path("/o/s#x##.png"), 7).name == "s#x07.png"  # the last run of #
