"""The persistent load handler: upgrades materials of older versions, repairs charcoal
textures whose image lost its data, and lets a saved paper's construction lines follow the
camera again."""

from __future__ import annotations

import bpy

from ...node_groups.charcoal_material import IMAGE_NODE, STROKE_IMAGE_NODES
from ..engine import images, material as charcoal_material, paper as charcoal_paper


@bpy.app.handlers.persistent
def after_load(*_):
    """After a file loads: upgrade every charcoal material saved by an older version, and give
    every one whose CET image is missing (not packed and its file gone) a regenerated one."""
    for mat in bpy.data.materials:
        if mat.library is not None or not charcoal_material.is_charcoal(mat) or mat.node_tree is None:
            continue
        if charcoal_material.upgrade(mat, bpy.context.scene):
            continue  # rebuilt: its texture is loaded (or regenerated) already
        settings = charcoal_material.read_settings(mat)
        for name in (IMAGE_NODE, *STROKE_IMAGE_NODES):
            node = mat.node_tree.nodes.get(name)
            if node is None:
                continue
            image = node.image
            if image is None or not (image.packed_file or image.has_data or images.file_ok(image)):
                node.image = images.load_texture(settings.texture_spec())
    # A file with the paper: its construction lines follow the camera again from now on.
    if any(charcoal_paper.read_settings(scene) for scene in bpy.data.scenes):
        charcoal_paper.ensure_handler()


def register():
    if after_load not in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.append(after_load)


def unregister():
    while after_load in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.remove(after_load)
