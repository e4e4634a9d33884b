"""Registration of everything the add-on adds to Blender, and its removal (in reverse)."""

from __future__ import annotations

import bpy

from .engine import paper, texture_cache
from .ui import handlers, operators, panels, properties

CLASSES = operators.classes + panels.classes


def register():
    properties.register()
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    handlers.register()
    bpy.types.VIEW3D_MT_object.append(operators.menu_entry)
    # Generate the texture bank now, so the first material needs no wait (about 0.3 s cold,
    # a few ms when the cached bank is valid).
    texture_cache.ensure_bank()


def unregister():
    paper.remove_handler()
    bpy.types.VIEW3D_MT_object.remove(operators.menu_entry)
    handlers.unregister()
    for cls in reversed(CLASSES):
        if cls.is_registered:
            bpy.utils.unregister_class(cls)
    properties.unregister()
    texture_cache.forget_bank()
