"""The tests' one set of helpers: small Blender scenes built from primitives, renders read back
as arrays, the `charcoal` command run as a user runs it, and what the add-on registered."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np


def image_array(path) -> np.ndarray:
    """A rendered PNG as float64 display values in [0, 1] (bytes / 255), row 0 at the top."""
    import bpy

    image = bpy.data.images.load(str(path), check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    # Blender's image rows start at the bottom; bytes come back as k/255 exactly.
    rgb = pixels.reshape(height, width, 4)[::-1, :, :3].astype(np.float64)
    return rgb.mean(axis=2)


def sphere_scene(size=96, ortho_scale=2.4, segments=256, rings=128):
    """A smooth unit sphere at the origin, an orthographic camera on +Z, white world."""
    import bpy

    from charcoal.charcoal_addon.batch import scene_setup
    from charcoal.charcoal_addon.engine import backdrop

    scene = scene_setup.empty_scene()
    bpy.ops.mesh.primitive_uv_sphere_add(segments=segments, ring_count=rings, radius=1.0)
    sphere = bpy.context.active_object
    for poly in sphere.data.polygons:
        poly.use_smooth = True
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    camera.location = (0.0, 0.0, 10.0)
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = ortho_scale
    scene.camera = camera
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.dither_intensity = 0.0
    scene.render.filter_size = 0.5  # keep each pixel's value local for exact comparisons
    backdrop.use_paper_world(scene)
    bpy.context.view_layer.update()
    return scene, sphere


def sphere_normal_dot_view(size, ortho_scale):
    """Per pixel: N.L of the unit sphere for light from the camera (+Z), and the rim radius."""
    centres = (np.arange(size) + 0.5 - size / 2) / size * ortho_scale
    x = centres[None, :]
    y = -centres[:, None]  # row 0 is the top of the frame
    r2 = x * x + y * y
    return np.sqrt(np.clip(1.0 - r2, 0.0, 1.0)), np.sqrt(r2)


def link_material(bpy, folder, name):
    """A material of `name` linked from a library .blend written in `folder` (read-only here)."""
    library = folder / "library.blend"
    local = bpy.data.materials.new(name)
    bpy.data.libraries.write(str(library), {local})
    bpy.data.materials.remove(local)
    with bpy.data.libraries.load(str(library), link=True) as (_, target):
        target.materials = [name]
    material = bpy.data.materials[name]
    assert material.library is not None
    return material


def render(tmp_path, name, scene=None, samples=1):
    from charcoal.charcoal_addon import api

    path = api.render(tmp_path / f"{name}.png", scene=scene, samples=samples)
    return image_array(path)


def sun_rotation_towards(direction):
    """Euler rotation for a Sun whose light comes from `direction` (its +Z axis)."""
    from mathutils import Vector

    return Vector(direction).normalized().to_track_quat("Z", "Y").to_euler()


def high_frequency_energy(image: np.ndarray) -> float:
    """Mean squared difference between neighbours: how much fine grain an image holds."""
    return float((np.diff(image, axis=0) ** 2).mean() + (np.diff(image, axis=1) ** 2).mean())


def rank_correlation(a: np.ndarray, b: np.ndarray) -> float:
    ra = np.argsort(np.argsort(a)).astype(float)
    rb = np.argsort(np.argsort(b)).astype(float)
    return float(np.corrcoef(ra, rb)[0, 1])


def half_lag(image: np.ndarray, dx: int, dy: int) -> float:
    """The distance (pixels, interpolated between whole steps) along (dx, dy) at which the
    autocorrelation of the charcoal mask falls to a half."""
    dark = (image < 0.6).astype(float)
    a = dark - dark.mean()
    var = (a * a).mean()
    before = 1.0
    for lag in range(1, 40):
        now = (a * np.roll(a, (lag * dy, lag * dx), axis=(0, 1))).mean() / var
        if now < 0.5:
            return math.hypot(dx, dy) * (lag - 1 + (before - 0.5) / (before - now))
        before = now
    return math.inf


def block_means(image: np.ndarray, block: int) -> np.ndarray:
    h, w = (s - s % block for s in image.shape)
    return image[:h, :w].reshape(h // block, block, w // block, block).mean(axis=(1, 3))


ROOT = Path(__file__).resolve().parent.parent
IN_BLENDER_SCRIPT = ROOT / "charcoal_addon" / "batch" / "run_in_blender.py"


def run_cli(args, tmp_path=None, script=False, timeout=600, cwd=None):
    """`charcoal ARGS` in a fresh interpreter (or through the in-Blender script), with a
    private Blender user folder under tmp_path; returns the CompletedProcess."""
    env = dict(os.environ)
    if tmp_path is not None:
        env["BLENDER_USER_RESOURCES"] = str(Path(tmp_path) / "blender-user")
    command = ([sys.executable, str(IN_BLENDER_SCRIPT), "--"] if script
               else [sys.executable, "-m", "charcoal.charcoal_addon.batch.cli"])
    return subprocess.run(command + [str(a) for a in args], capture_output=True, text=True, timeout=timeout,
                          env=env, cwd=cwd or tmp_path)


def ours(bpy):
    """What the add-on has registered: its classes, its handlers, its Material property."""
    classes = sorted(n for n in dir(bpy.types) if n.startswith("CHARCOAL_"))
    handlers = [h for name in ("load_post", "render_pre", "render_post", "render_cancel", "frame_change_post",
                               "depsgraph_update_post", "save_pre")
                for h in getattr(bpy.app.handlers, name)
                if "charcoal" in getattr(h, "__module__", "")]
    return classes, handlers, hasattr(bpy.types.Material, "charcoal")


__all__ = ["ROOT", "run_cli", "ours",
           "image_array", "link_material", "sphere_scene", "sphere_normal_dot_view", "render", "sun_rotation_towards",
           "high_frequency_energy", "rank_correlation", "block_means", "math"]
