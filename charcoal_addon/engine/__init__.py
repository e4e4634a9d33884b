"""The engine: builds and changes materials, the paper, textures in Blender. Imports only
itself, `node_groups` and `textures` (never `api`, `ui` or `batch`).
"""
