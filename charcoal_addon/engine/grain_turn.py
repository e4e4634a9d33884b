"""Each object's turn into its shared material's grain plane.

Object grain goes through one plane per material: the view plane carried into the space of one
object (the first of the apply that set it). Every other object of the material stores, as a
custom property the material reads (node_groups/charcoal_material.py, `_grain_turn`), the turn
from its own axes to that object's, taken when Charcoal is applied. Without it an object turned
unlike the first one was hatched through a plane seen from aside: its straight strokes curved
round it in rings.
"""

from __future__ import annotations

import bpy
from mathutils import Quaternion

from ...node_groups.charcoal_material import GRAIN_TURN_ATTRIBUTE


def _rotation(obj) -> Quaternion:
    return obj.matrix_world.to_quaternion()


def _users(material) -> list:
    return [o for o in bpy.data.objects if o.type == "MESH" and o.library is None
            and any(slot.material == material for slot in o.material_slots)]


def update(material, reference) -> None:
    """Each local mesh object that shows `material` gets its turn into the axes of `reference`,
    the object the material's plane was just laid from (every apply lays it anew)."""
    into = _rotation(reference).inverted()
    for obj in _users(material):
        turn = tuple((into @ _rotation(obj)).to_euler("XYZ"))
        if tuple(obj.get(GRAIN_TURN_ATTRIBUTE, ())) != turn:
            obj[GRAIN_TURN_ATTRIBUTE] = turn


def remove(obj) -> None:
    """Take the turn off `obj` (Charcoal taken off it)."""
    if GRAIN_TURN_ATTRIBUTE in obj.keys():
        del obj[GRAIN_TURN_ATTRIBUTE]
