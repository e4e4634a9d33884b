"""Simplify as an artist does: the "Charcoal Simplify" modifier on dense meshes.

The modifier (a Geometry Nodes group, node_groups/smooth_normals.py) stores a blurred shading
normal that the material reads instead of the surface normal. `auto` puts it on meshes dense
enough to be scans (their fine bumps would break every stroke) and leaves modelled meshes alone.
"""

from __future__ import annotations

from ...node_groups.smooth_normals import simplify_spec
from .node_builder import ensure_group

MODIFIER = "Charcoal Simplify"
DENSE_VERTICES = 20000  # above this a mesh is treated as a scan by `simplify = auto`


def wants_simplify(obj, mode: str) -> bool:
    """Whether `obj` gets the modifier for the setting `mode` (auto | on | off)."""
    if mode == "auto":
        return len(obj.data.vertices) > DENSE_VERTICES
    return mode == "on"


def update(obj, mode: str, iterations: int) -> bool:
    """Add, update or remove the modifier on `obj`; True if it has one afterwards."""
    modifier = obj.modifiers.get(MODIFIER)
    if not wants_simplify(obj, mode):
        if modifier is not None:
            obj.modifiers.remove(modifier)
        return False
    group, _ = ensure_group(simplify_spec(iterations))
    if hasattr(group, "is_modifier"):
        group.is_modifier = True
    if modifier is None:
        modifier = obj.modifiers.new(MODIFIER, "NODES")
    if modifier.node_group != group:
        modifier.node_group = group
    return True
