"""Registration of everything the add-on adds to Blender, and its removal."""

from __future__ import annotations

from . import paper, texture_cache


def register():
    # Generate the texture bank now, so the first material needs no wait (about 0.4 s cold,
    # a few ms when the cached bank is valid).
    texture_cache.ensure_bank()


def unregister():
    paper.remove_handler()
    texture_cache.forget_bank()
