"""Blender version differences, kept as data in one place (4.2 LTS ... 5.3).

Each entry: (first version it applies to, value). `pick(table)` returns the value for the
running Blender. Features that exist or not are probed where probing is cheaper and safer than
a version number (the EEVEE engine id).
"""

from __future__ import annotations

import bpy

VERSION = bpy.app.version[:2]

# `Material.use_nodes` is required on 4.x (node_tree is None before it) and deprecated on 5.x,
# where new materials already have a node tree.
MATERIAL_NEEDS_USE_NODES = ((4, 0), True), ((5, 0), False)


def pick(table):
    """The value of `table` ((min_version, value), ...) for the running Blender."""
    chosen = None
    for first, value in table:
        if VERSION >= first:
            chosen = value
    return chosen


def eevee_engine() -> str:
    """'BLENDER_EEVEE_NEXT' on 4.2-4.5, 'BLENDER_EEVEE' on 5.x: whichever the enum offers."""
    items = bpy.types.RenderSettings.bl_rna.properties["engine"].enum_items.keys()
    for engine in ("BLENDER_EEVEE_NEXT", "BLENDER_EEVEE"):
        if engine in items:
            return engine
    raise RuntimeError("this Blender has no EEVEE render engine")


def ensure_material_nodes(material) -> None:
    if material.node_tree is None or pick(MATERIAL_NEEDS_USE_NODES):
        material.use_nodes = True


def ensure_world_nodes(world) -> None:
    if world.node_tree is None or pick(MATERIAL_NEEDS_USE_NODES):
        world.use_nodes = True
