"""Shared fixtures. Blender tests get a fresh factory scene and a private user folder."""

import os
import tempfile

# Before anything imports bpy: keep Blender's config, caches and extensions out of $HOME.
os.environ.setdefault("BLENDER_USER_RESOURCES", tempfile.mkdtemp(prefix="charcoal-blender-user-"))

import sys

import pytest

_exit_status = 0


@pytest.fixture
def bpy_module():
    """bpy, reset to the factory start-up scene before the test."""
    import bpy

    bpy.ops.wm.read_homefile(app_template="")
    yield bpy
    # Python handlers still registered when bpy shuts down crash or hang 4.2 at exit.
    from charcoal.charcoal_addon.engine import paper

    paper.remove_handler()


def pytest_sessionfinish(session, exitstatus):
    global _exit_status
    _exit_status = int(exitstatus)


def pytest_unconfigure(config):
    """bpy 4.2 as a module crashes at interpreter exit after the add-on registered its
    properties (compat.EXIT_CRASHES_AFTER_PROPERTY_CALLBACKS): once pytest has reported, leave
    with its own status before that teardown runs."""
    if "bpy" not in sys.modules:
        return
    from charcoal.charcoal_addon.engine import compat

    if compat.pick(compat.EXIT_CRASHES_AFTER_PROPERTY_CALLBACKS):
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(_exit_status)
