"""The one place where texture images enter Blender.

CETs and papers are 16-bit PNGs in the texture cache (see texture_cache.py); Blender loads
them as data (Non-Color), so no view transform or colour space touches the tones. Images made
per frame (4.2's frame-sized paper, the construction lines) are generated here too.
"""

from __future__ import annotations

import os

import bpy

from ...textures import ensure_texture
from . import texture_cache


def load_texture(spec):
    """The bpy image of a texture spec (CETSpec or PaperSpec), loading or generating it."""
    image = bpy.data.images.get(spec.name)
    if image is not None and image.library is None and (image.packed_file or image.has_data or file_ok(image)):
        return image
    bank = texture_cache.ensure_bank()
    path = bank.path(spec.name) if spec.name in bank.entries else ensure_texture(bank.folder, spec)
    if image is None:
        image = bpy.data.images.load(str(path), check_existing=False)
        image.name = spec.name
    else:  # the datablock survived but lost its file: point it at the regenerated one
        image.filepath = str(path)
        image.reload()
    image.colorspace_settings.name = "Non-Color"
    if getattr(spec, "channels", 1) == 4:
        image.alpha_mode = "CHANNEL_PACKED"  # four independent fields: alpha must not scale colour
    image["charcoal_texture"] = spec.name
    image.pack()  # the PNG's own bytes: a saved .blend carries its textures (render farms)
    return image


def file_ok(image) -> bool:
    try:
        return bool(image.filepath) and os.path.isfile(bpy.path.abspath(image.filepath))
    except (OSError, ValueError):
        return False


def frame_sized(tile_image, width: int, height: int, name: str):
    """`tile_image` repeated over a width x height image, tiles centred on the frame centre as
    the compositor centres an image. For Blender versions whose Translate node cannot wrap an
    image past its own bounds (4.2)."""
    import numpy as np

    image = bpy.data.images.get(name)
    if (image is not None and tuple(image.size) == (width, height) and image.get("charcoal_tile") == tile_image.name
            and image.packed_file):
        return image  # already this paper at this size
    tw, th = tile_image.size
    tile = np.empty(tw * th * 4, dtype=np.float32)
    tile_image.pixels.foreach_get(tile)
    tile = tile.reshape(th, tw, 4)
    rows = (np.arange(height) - height // 2 + th // 2) % th
    cols = (np.arange(width) - width // 2 + tw // 2) % tw
    pixels = tile[rows[:, None], cols[None, :]]
    if image is None or tuple(image.size) != (width, height):
        if image is not None:
            bpy.data.images.remove(image)
        # 8 bits are plenty for a relief, and pack as PNG (a float image packs as raw EXR).
        image = bpy.data.images.new(name, width, height, alpha=True, float_buffer=False)
        # Before the pixels: on a generated image a later change regenerates it, losing them.
        image.colorspace_settings.name = "Non-Color"
    image.pixels.foreach_set(pixels.ravel())
    image.update()
    image.pack()  # generated pixels are not saved otherwise: a worker without the add-on needs them
    image["charcoal_tile"] = tile_image.name
    return image


def tagged(tag: str):
    """The local image carrying the custom property `tag` (Charcoal's generated images are found
    by their tag, not their name, so a user's image of that name is left alone), or None."""
    return next((i for i in bpy.data.images if i.get(tag) and i.library is None), None)


def blank(name: str, width: int, height: int, tag: str):
    """The image tagged `tag`, `width` x `height`, 8-bit Non-Color data: reused at that size,
    made anew (called `name`) at another. Its pixels are the caller's to set."""
    image = tagged(tag)
    if image is not None and tuple(image.size) != (width, height):
        bpy.data.images.remove(image)
        image = None
    if image is None:
        image = bpy.data.images.new(name, width, height, alpha=False, float_buffer=False)
        # Before the pixels: on a generated image a later change regenerates it, losing them.
        image.colorspace_settings.name = "Non-Color"
        image[tag] = True
    return image
