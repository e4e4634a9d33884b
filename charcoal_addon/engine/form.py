"""The "Charcoal Form" modifier: flat faces, and simplify as an artist does.

The modifier (a Geometry Nodes group, node_groups/surface_form.py) marks the mesh's flat faces,
where the hatching keeps the drawing's angle, and, where simplify wants it, stores a blurred
shading normal that the material reads instead of the surface normal. `simplify = auto` blurs
meshes dense enough to be scans (their fine bumps would break every stroke) and leaves modelled
meshes' normals alone.
"""

from __future__ import annotations

from ...node_groups.surface_form import form_spec
from .node_builder import ensure_group

MODIFIER = "Charcoal Form"
OLD_MODIFIERS = ("Charcoal Simplify",)  # its name before it marked flat faces (dense meshes only)
DENSE_VERTICES = 20000  # above this a mesh is treated as a scan by `simplify = auto`


def wants_simplify(obj, mode: str) -> bool:
    """Whether `obj`'s normal is blurred for the setting `mode` (auto | on | off)."""
    if mode == "auto":
        return len(obj.data.vertices) > DENSE_VERTICES
    return mode == "on"


def update(obj, mode: str, iterations: int) -> None:
    """Give `obj` the modifier for these simplify settings (a file's older one replaced)."""
    _remove_named(obj, OLD_MODIFIERS)
    group, _ = ensure_group(form_spec(iterations if wants_simplify(obj, mode) else 0))
    if hasattr(group, "is_modifier"):
        group.is_modifier = True
    modifier = obj.modifiers.get(MODIFIER)
    if modifier is None:
        modifier = obj.modifiers.new(MODIFIER, "NODES")
    if modifier.node_group != group:
        modifier.node_group = group


def remove(obj) -> None:
    """Take the modifier (and a file's older one) off `obj`."""
    _remove_named(obj, (MODIFIER, *OLD_MODIFIERS))


def _remove_named(obj, names) -> None:
    for name in names:
        if name in obj.modifiers:
            obj.modifiers.remove(obj.modifiers[name])
