"""The extension as Blender sees it: a valid manifest, and a bank built at registration."""

import pytest

from scenes import ROOT

pytestmark = pytest.mark.blender


def test_manifest_passes_blenders_validator(bpy_module):
    import bl_pkg

    assert bl_pkg.cli_extension(["validate", str(ROOT)]) == 0


def test_register_builds_the_bank_in_a_user_folder(bpy_module, tmp_path):
    from charcoal.charcoal_addon import addon
    from charcoal.charcoal_addon.engine import texture_cache

    texture_cache.forget_bank()
    addon.register()
    try:
        bank = texture_cache.ensure_bank()
        wanted = {spec.name for spec in texture_cache.installed_specs()}
        # the paper's bank (15), the strokes, and the sheet's tiles: relief, tooth, wobble, the hand's marks
        assert len(wanted) == 15 + 5 and wanted <= set(bank.entries)
        assert all(bank.path(name).is_file() for name in bank.entries)
        # Not inside the add-on's own folder: that is wiped on upgrade and may be read-only.
        assert ROOT not in bank.folder.parents
    finally:
        addon.unregister()
