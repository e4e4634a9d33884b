"""The command line and batch rendering: `charcoal render/textures/...`, the in-Blender
script. `cli` is bpy-free at import, so `charcoal textures` runs without Blender.
"""
