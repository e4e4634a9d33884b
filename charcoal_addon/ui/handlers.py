"""The persistent load handler: repairs charcoal textures whose image lost its data."""

from __future__ import annotations

import bpy

from ...node_groups.charcoal_material import IMAGE_NODE, STROKE_IMAGE_NODES
from ..engine import images, material as charcoal_material


@bpy.app.handlers.persistent
def repair_images(*_):
    """After a file loads: give every charcoal material whose CET image is missing (not packed
    and its file gone) a regenerated one."""
    for mat in bpy.data.materials:
        if mat.library is not None or not charcoal_material.is_charcoal(mat) or mat.node_tree is None:
            continue
        settings = charcoal_material.read_settings(mat)
        for name in (IMAGE_NODE, *STROKE_IMAGE_NODES):
            node = mat.node_tree.nodes.get(name)
            if node is None:
                continue
            image = node.image
            if image is None or not (image.packed_file or image.has_data or images.file_ok(image)):
                node.image = images.load_texture(settings.texture_spec())


def register():
    if repair_images not in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.append(repair_images)


def unregister():
    while repair_images in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.remove(repair_images)
