"""Fuzzed API keyword arguments (Hypothesis, in Blender): apply, configure and add_paper either
work or raise a one-line CharcoalError, and on error the materials, the scene and the files
are unchanged (node trees, links, socket values and custom properties compared)."""

import hashlib
import os
from dataclasses import fields
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from charcoal.charcoal_addon import api
from charcoal.node_groups import CharcoalSettings
from charcoal.node_groups.paper_compositor import PaperSettings
from test_fuzz_settings import values

pytestmark = pytest.mark.blender
FUZZ = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                      HealthCheck.too_slow])


def _value(v):
    try:
        return repr(tuple(v)) if not isinstance(v, (str, bytes)) else repr(v)
    except TypeError:
        return repr(v)


def _props(block) -> dict:
    return {k: _value(block[k].to_dict() if hasattr(block[k], "to_dict") else block[k]) for k in block.keys()}


def _tree(tree) -> tuple:
    if tree is None:
        return None
    nodes = tuple(sorted((n.name, n.bl_idname, tuple((s.identifier, _value(getattr(s, "default_value", None)))
                                                  for s in n.inputs)) for n in tree.nodes))
    links = tuple(sorted((l.from_node.name, l.from_socket.identifier, l.to_node.name, l.to_socket.identifier)
                         for l in tree.links))
    return nodes, links


def _files() -> dict:
    root = Path(os.environ["BLENDER_USER_RESOURCES"])
    return {str(p): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(root.rglob("*")) if p.is_file()}


def snapshot(bpy) -> dict:
    scene = bpy.context.scene
    view = scene.view_settings
    return {
        "materials": {m.name: (_tree(m.node_tree), _props(m)) for m in bpy.data.materials},
        "groups": {g.name: (_tree(g), _props(g)) for g in bpy.data.node_groups},
        "images": sorted(i.name for i in bpy.data.images),
        "objects": {o.name: (_props(o), [s.material.name if s.material else None for s in o.material_slots])
                    for o in bpy.data.objects},
        "scene": (_props(scene), view.view_transform, view.look, view.exposure, view.gamma),
        "files": _files(),
    }


def names_of(cls):
    return st.sampled_from([f.name for f in fields(cls)]) | st.text(max_size=8)


def checked_call(bpy, call, kwargs):
    before = snapshot(bpy)
    try:
        call(**kwargs)
    except api.CharcoalError as error:
        assert str(error) and "\n" not in str(error), repr(str(error))
        assert snapshot(bpy) == before, f"changed by a refused call {kwargs!r}"
        return False
    return True


@FUZZ
@given(st.dictionaries(names_of(CharcoalSettings) | st.sampled_from(["preset", "name"]), values, max_size=4))
def test_apply_keywords(bpy_module, kwargs):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    checked_call(bpy, lambda **k: api.apply([cube], **k), kwargs)


@FUZZ
@given(st.dictionaries(names_of(CharcoalSettings), values, max_size=4))
def test_configure_keywords(bpy_module, kwargs):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    material = cube.active_material if api.is_charcoal(cube.active_material) else api.apply([cube])
    checked_call(bpy, lambda **k: api.configure(material, **k), kwargs)


@FUZZ
@given(st.dictionaries(names_of(PaperSettings), values, max_size=4))
def test_add_paper_keywords(bpy_module, kwargs):
    checked_call(bpy_module, api.add_paper, kwargs)
