"""Render farms: a saved file renders identically with Auto Run Python Scripts off (every driver
a simple expression), four processes render frames of one .blend at once from one shared user
folder, and a file whose charcoal properties were edited out of range still opens and renders."""

import hashlib
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.engine import texture_cache
from scenes import image_array

pytestmark = pytest.mark.blender

WORKER = textwrap.dedent('''
    import os, sys
    import bpy
    blend, frame, out, with_addon = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4] == "1"
    bpy.context.preferences.filepaths.use_scripts_auto_execute = False  # a farm worker's default
    if with_addon:  # half the workers have the add-on (and its load handler), half do not
        from charcoal.charcoal_addon import addon
        addon.register()
    bpy.ops.wm.open_mainfile(filepath=blend)
    scene = bpy.context.scene
    scene.frame_set(frame)
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    sys.stdout.flush()
    os._exit(0)  # bpy 4.2 crashes at exit after registering properties: leave at once
''')


def every_driver(bpy):
    for block in list(bpy.data.materials) + list(bpy.data.node_groups):
        tree = block.node_tree if hasattr(block, "node_tree") else block
        for holder in (block, tree):
            if holder is not None and holder.animation_data:
                yield from ((block.name, d) for d in holder.animation_data.drivers)


def test_every_charcoal_driver_is_a_simple_expression(bpy_module):
    bpy = bpy_module
    assert "is_simple_expression" in bpy.types.Driver.bl_rna.properties  # 4.2 and 5.3
    bpy.ops.object.light_add(type="SUN")
    sun = bpy.context.active_object.name
    cube = bpy.data.objects["Cube"]
    for i, (preset, changes) in enumerate([("smudged", {}), ("toon", {"grain_space": "screen"}),
                                           ("light_sketch", {"light": "sun", "sun": sun}),
                                           ("lightly_shaded", {"grain_space": "uv"})]):
        api.apply([cube], preset=preset, name=f"Farm {i}", **changes)
    drivers = list(every_driver(bpy))
    assert len(drivers) > 10
    assert [(name, d.data_path, d.driver.expression) for name, d in drivers if not d.driver.is_simple_expression] == []


def bank_state(folder: Path) -> dict:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir()) if p.is_file()}


def test_four_workers_render_one_blend_at_once(bpy_module, tmp_path):
    bpy = bpy_module
    scene = bpy.context.scene
    scene.render.resolution_x = scene.render.resolution_y = 32
    scene.eevee.taa_render_samples = 1
    scene.render.dither_intensity = 0
    mat = api.apply([bpy.data.objects["Cube"]], preset="smudged")
    cube = bpy.data.objects["Cube"]
    for frame, turn in ((1, 0.0), (4, 1.2)):  # keyed: every frame differs (and a keyed setting rides along)
        mat["charcoal_smudge"], cube.rotation_euler.z = turn / 2, turn
        mat.keyframe_insert('["charcoal_smudge"]', frame=frame)
        cube.keyframe_insert("rotation_euler", index=2, frame=frame)
    scene.frame_set(1)
    blend = tmp_path / "shot.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    digest = hashlib.sha256(blend.read_bytes()).hexdigest()
    bank = texture_cache.ensure_bank().folder
    manifest = json.loads((Path(bank) / "bank.json").read_text())
    files = bank_state(Path(bank))
    reference = tmp_path / "reference.png"
    api.render(reference)  # this process, scripts allowed, frame 1

    script = tmp_path / "worker.py"
    script.write_text(WORKER)
    env = dict(os.environ)  # the same package (PYTHONPATH) and the same shared BLENDER_USER_RESOURCES
    outs = [tmp_path / f"frame_{f}.png" for f in range(1, 5)]
    workers = [subprocess.Popen([sys.executable, str(script), str(blend), str(f), str(out), str(f % 2)],
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
               for f, out in zip(range(1, 5), outs)]
    logs = [w.communicate(timeout=300)[0] for w in workers]
    assert [w.returncode for w in workers] == [0] * 4, logs
    frames = [image_array(out) for out in outs]
    assert all(f.shape == (32, 32) for f in frames)
    assert np.array_equal(frames[0], image_array(reference))  # auto-run off: the same drawing
    assert len({f.tobytes() for f in frames}) == 4, [(f.min(), f.max()) for f in frames]  # the keyed gamma moved
    assert hashlib.sha256(blend.read_bytes()).hexdigest() == digest
    assert bank_state(Path(bank)) | {"bank.json": None} == files | {"bank.json": None}  # no texture rewritten
    after = json.loads((Path(bank) / "bank.json").read_text())
    for entry in after["entries"]:  # the manifest still describes its files exactly
        assert hashlib.sha256((Path(bank) / entry["file"]).read_bytes()).hexdigest() == entry["sha256"]
    assert {e["name"] for e in after["entries"]} <= {e["name"] for e in manifest["entries"]}


def test_enabling_the_add_on_keeps_the_bank_manifest(bpy_module, tmp_path):
    api.apply([bpy_module.data.objects["Cube"]])  # adds the strokes texture to the manifest
    manifest = (Path(texture_cache.ensure_bank().folder) / "bank.json").read_text()
    script = "from charcoal.charcoal_addon import addon; addon.register(); import os; os._exit(0)"
    subprocess.run([sys.executable, "-c", script], env=dict(os.environ), check=True, capture_output=True, timeout=120)
    assert (Path(texture_cache.ensure_bank().folder) / "bank.json").read_text() == manifest


def test_a_file_edited_out_of_range_opens_reports_and_renders(bpy_module, tmp_path, capsys):
    bpy = bpy_module
    scene = bpy.context.scene
    scene.render.resolution_x = scene.render.resolution_y = 16
    scene.eevee.taa_render_samples = 1
    mat = api.apply([bpy.data.objects["Cube"]], preset="smudged")
    mat["charcoal_gamma"] = 1e9  # past the property's range: as a script or hand edit leaves it
    mat["charcoal_smudge"] = -5.0
    mat["charcoal_settings"] = mat["charcoal_settings"].replace('"levels": 3', '"levels": 9999')
    path = tmp_path / "edited.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    bpy.ops.wm.open_mainfile(filepath=str(path))
    mat = bpy.data.materials["Charcoal"]
    capsys.readouterr()
    try:
        settings = api.settings_of(mat)
    except api.CharcoalError as error:  # a record out of range: reported, in one line
        assert "levels" in str(error) and "\n" not in str(error)
    else:
        assert 0.01 <= settings.gamma <= 20 and 0 <= settings.smudge <= 1
        assert "gamma" in capsys.readouterr().out
    out = api.render(tmp_path / "edited.png")
    assert image_array(out).shape == (16, 16)
