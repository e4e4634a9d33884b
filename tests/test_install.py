"""The extension zip, installed the way users install it, enabled, used and cycled."""

import os
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

from scenes import ROOT, run_cli
pytestmark = pytest.mark.blender

INSIDE_BLENDER = textwrap.dedent('''
    import importlib, sys
    import addon_utils, bpy

    zip_path, out, tests = sys.argv[1], sys.argv[2], sys.argv[3]
    module = "bl_ext.user_default.charcoal"
    sys.path.insert(0, tests)
    import scenes

    def ours():
        return scenes.ours(bpy)

    assert ours() == ([], [], False), ours()
    bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
    assert addon_utils.check(module)[1], "not enabled"
    classes, handlers, prop = ours()
    assert "CHARCOAL_PT_view3d" in classes and "CHARCOAL_OT_apply_material" in classes and prop and handlers
    api = importlib.import_module(module + ".charcoal_addon.api")
    cache = importlib.import_module(module + ".charcoal_addon.engine.texture_cache")
    folder = cache.ensure_bank().folder
    assert str(folder).startswith(bpy.utils.extension_path_user(module)), folder  # the extension's user folder
    cube = bpy.data.objects["Cube"]
    mat = api.apply([cube], preset="smudged")
    assert bpy.ops.charcoal.apply_material.poll()
    api.render(out, resolution=(48, 48), samples=1)
    for cycle in range(20):
        addon_utils.disable(module, default_set=True)
        assert ours() == ([], [], False), (cycle, ours())
        addon_utils.enable(module, default_set=True)
        assert ours()[0] == classes, cycle
    addon_utils.disable(module, default_set=True)
    assert ours() == ([], [], False), ours()
    print("INSTALL-OK", len(classes))
''')


def test_zip_leaves_out_tests_ci_and_caches(tmp_path):
    zip_path = build(tmp_path)
    names = zipfile.ZipFile(zip_path).namelist()
    assert "blender_manifest.toml" in names and "__init__.py" in names and "textures/cet.py" in names
    assert not [n for n in names if n.startswith(("tests/", ".ci/", "docs/", ".venv")) or "__pycache__" in n
                or n.endswith((".pyc", ".zip")) or "cache" in n.split("/")[0]]


def build(tmp_path) -> Path:
    result = run_cli(["build", "--out", tmp_path / "dist"], tmp_path, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    return next((tmp_path / "dist").glob("charcoal-*.zip"))


def test_installed_extension_applies_renders_and_cycles_cleanly(tmp_path):
    zip_path = build(tmp_path)
    script = tmp_path / "inside.py"
    script.write_text("import bpy\n" + INSIDE_BLENDER)
    env = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "user"))
    out = tmp_path / "installed.png"
    result = subprocess.run([sys.executable, str(script), str(zip_path), str(out), str(ROOT / "tests")], capture_output=True, text=True,
                            timeout=600, env=env, cwd=tmp_path)
    assert result.returncode == 0 and "INSTALL-OK" in result.stdout, (result.stdout[-1500:], result.stderr[-2500:])
    assert out.is_file()
