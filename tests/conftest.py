"""Shared fixtures. Blender tests get a fresh factory scene and a private user folder."""

import os
import tempfile

# Before anything imports bpy: keep Blender's config, caches and extensions out of $HOME.
os.environ.setdefault("BLENDER_USER_RESOURCES", tempfile.mkdtemp(prefix="charcoal-blender-user-"))

import pytest


@pytest.fixture
def bpy_module():
    """bpy, reset to the factory start-up scene before the test."""
    import bpy

    bpy.ops.wm.read_homefile(app_template="")
    yield bpy
    # Handlers left behind crash or hang some versions at exit (BLENDER_API.md).
    from charcoal.charcoal_addon.engine import paper

    paper.remove_handler()
