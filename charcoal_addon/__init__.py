"""The Blender side of Charcoal: the only package here that imports bpy.

Kept import-light (bpy is imported by the submodules), so the `charcoal` command can load its
pure parts without starting Blender.
"""


def register():
    from . import addon

    addon.register()


def unregister():
    from . import addon

    addon.unregister()
