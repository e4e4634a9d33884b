"""Long sessions: many configure calls and apply/remove cycles leave bpy.data holding only what
is in use (materials, images, node groups) and no extra handlers."""

import itertools

import pytest

from charcoal.charcoal_addon import api

pytestmark = pytest.mark.blender


def counts(bpy) -> dict:
    handlers = {name: len(getattr(bpy.app.handlers, name)) for name in dir(bpy.app.handlers)
                if not name.startswith("_") and isinstance(getattr(bpy.app.handlers, name), list)}
    return {"materials": len(bpy.data.materials), "images": len(bpy.data.images),
            "node_groups": len(bpy.data.node_groups), "handlers": handlers}


def unused(bpy) -> list:
    return [b.name for b in itertools.chain(bpy.data.materials, bpy.data.images, bpy.data.node_groups)
            if b.users == 0 and any(k.startswith("charcoal") for k in b.keys())]


def test_200_configure_calls_keep_only_what_is_used(bpy_module):
    bpy = bpy_module
    mat = api.apply([bpy.data.objects["Cube"]], preset="smudged")
    api.add_paper()
    changes = itertools.cycle([{"gamma": 3.0}, {"density": 0.5}, {"smudge": 0.4}, {"grain_mode": "paper"},
                               {"density": 2.0}, {"operator": "step"}, {"grain_mode": "strokes"},
                               {"mark_length": 30.0}, {"operator": "gamma"}, {"density": 1.0}])
    for i, change in zip(range(200), changes):
        api.configure(mat, **change)
        if i == 9:
            settled = counts(bpy)  # every variant seen once
    assert counts(bpy) == settled
    assert unused(bpy) == []


def test_50_apply_remove_cycles_leave_the_file_as_it_was(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    before = counts(bpy)
    for i in range(50):
        api.apply([cube], preset=("smudged", "toon", "light_sketch")[i % 3])
        if i % 5 == 0:
            api.add_paper()
        api.remove([cube])
        assert counts(bpy) == before, i
    assert cube.material_slots[0].material.name == "Material"
