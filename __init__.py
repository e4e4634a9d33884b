"""Charcoal: real-time charcoal drawing for Blender (Majumder & Gopi, NPAR 2002).

The repository root is the extension root. Importing this package must not need bpy, so
that `charcoal.textures` works in plain Python; Blender calls register()/unregister().
"""


def register():
    from .charcoal_addon import register as _register

    _register()


def unregister():
    from .charcoal_addon import unregister as _unregister

    _unregister()
