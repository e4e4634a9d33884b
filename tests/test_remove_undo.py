"""The originals' records live in the file's data, so undo and redo carry them with the slots."""

import pytest

from charcoal.charcoal_addon import api
from test_remove import charcoal_leftovers, meshes, snapshot, user_scene

pytestmark = pytest.mark.blender


def test_undo_and_redo_keep_the_originals(bpy_module):
    bpy = bpy_module
    user_scene(bpy)
    before = snapshot(bpy)
    bpy.ops.ed.undo_push(message="user scene")
    api.apply(meshes(bpy), preset="smudged")
    bpy.ops.ed.undo_push(message="apply")
    bpy.ops.ed.undo()
    assert snapshot(bpy) == before  # undo: no charcoal, no record
    bpy.ops.ed.redo()
    hero = bpy.data.objects["Hero"]  # undo reloads the data: look objects up again
    assert api.is_charcoal(hero.material_slots[0].material) and api.has_charcoal(hero)
    api.remove(meshes(bpy))
    assert snapshot(bpy) == before and charcoal_leftovers(bpy) == []
