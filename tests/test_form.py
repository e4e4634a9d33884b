"""The Charcoal Form modifier: flat faces marked for the hatching, simplify's blurred normal on
dense meshes, and nothing of it left on an object Charcoal is taken off."""

import numpy as np
import pytest

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.engine import form

pytestmark = pytest.mark.blender


def _evaluated(bpy, obj, name: str):
    """The named attribute of `obj`'s evaluated mesh: (domain, values), or None without it."""
    mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    attribute = mesh.attributes.get(name)
    if attribute is None:
        return None
    width = 3 if attribute.data_type == "FLOAT_VECTOR" else 1
    values = np.empty(len(attribute.data) * width)
    attribute.data.foreach_get("vector" if width == 3 else "value", values)
    return attribute.domain, values.reshape(-1, width) if width == 3 else values


def _add(bpy, kind: str, **options):
    getattr(bpy.ops.mesh, f"primitive_{kind}_add")(**options)
    obj = bpy.context.active_object
    if kind != "cube":
        for face in obj.data.polygons:
            face.use_smooth = True
    return obj


def test_flat_faces_are_marked_and_curved_ones_are_not(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    cube.scale = (1.4, 0.9, 0.2)  # a book: its faces are still planes
    ball = _add(bpy, "uv_sphere", location=(3, 0, 0), segments=32, ring_count=16)
    can = _add(bpy, "cylinder", location=(-3, 0, 0), vertices=32)
    sheet = _add(bpy, "grid", location=(0, 3, 0), x_subdivisions=8, y_subdivisions=8)  # coplanar edges
    api.apply([cube, ball, can, sheet])
    for obj, flat in ((cube, 1.0), (ball, 0.0), (sheet, 1.0)):
        domain, values = _evaluated(bpy, obj, "charcoal_flat")
        assert domain == "FACE"
        assert np.allclose(values, flat), (obj.name, values.min(), values.max())
    _, values = _evaluated(bpy, can, "charcoal_flat")
    sides = np.array([len(face.vertices) == 4 for face in can.data.polygons])
    assert np.allclose(values[sides], 0.0) and np.allclose(values[~sides], 1.0)  # the caps are planes


def test_simplify_blurs_the_normal_of_dense_meshes_only(bpy_module):
    bpy = bpy_module
    scan = _add(bpy, "uv_sphere", segments=256, ring_count=128)  # over 20000 vertices: a scan for `auto`
    model = bpy.data.objects["Cube"]
    material = api.apply([scan, model])
    assert _evaluated(bpy, scan, "charcoal_normal")[0] == "POINT"
    assert _evaluated(bpy, model, "charcoal_normal") is None
    assert _evaluated(bpy, model, "charcoal_flat") is not None  # the flat faces all the same
    api.configure(material, simplify="off")
    assert _evaluated(bpy, scan, "charcoal_normal") is None
    api.configure(material, simplify="on")
    assert _evaluated(bpy, model, "charcoal_normal") is not None


def test_removing_charcoal_takes_the_modifier_off_and_keeps_the_users_own(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    cube.modifiers.new("Bevel", "BEVEL")
    api.apply([cube])
    assert [m.name for m in cube.modifiers] == ["Bevel", form.MODIFIER]
    api.apply([cube], preset="toon")  # again: still one
    assert [m.name for m in cube.modifiers] == ["Bevel", form.MODIFIER]
    api.remove([cube])
    assert [m.name for m in cube.modifiers] == ["Bevel"]
    assert not [g for g in bpy.data.node_groups if g.name.startswith(form.MODIFIER)]  # purged


def test_a_files_simplify_modifier_from_before_is_replaced(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    cube.modifiers.new("Charcoal Simplify", "NODES")  # what an earlier version left on a dense mesh
    api.apply([cube])
    assert [m.name for m in cube.modifiers] == [form.MODIFIER]
