"""The construction lines on the frame: each figure's envelope, drawn into the image that the
paper group's "Construction Lines" node lays on the tooth.

Each figure's mesh is sampled once (the extreme points of its convex hull, cached until its
geometry changes), carried to the frame through the scene's camera, and handed to
textures.construction.block_in. paper.py calls `draw` when the paper is added and from its
handlers (before every render, on frame changes, when the camera or a figure moves); only
if something that decides the lines changed is anything redrawn: a still scene costs a
comparison.
"""

from __future__ import annotations

import zlib

import bpy
import numpy as np

from ...node_groups.sheet_compositor import CONSTRUCTION_IMAGE_NODE
from ...textures.construction import block_in, hull_sample
from . import ground, images, originals
from .camera import frame_size

IMAGE_NAME = "Charcoal Construction Lines"
IMAGE_KEY = "charcoal_construction"  # on the image: what drew it (originals.purge removes it with the paper)
_hulls = {}  # object name -> (geometry key, object-space hull sample)
# What the image's lines were last drawn from (the scene's name first): one image for the file,
# as the paper's group is one, so a second scene's render must redraw what the first one left.
_drawn = {"state": None}


def _figures(scene) -> list:
    return sorted((o for o in scene.objects if originals.uses_charcoal(o) and not ground.is_ground(o)
                   and not o.hide_render), key=lambda o: o.name)


GEOMETRY_SAMPLE = 512  # vertices read to tell whether a mesh changed (all of them: 10 ms a million)


def _geometry_key(obj, depsgraph) -> tuple:
    """What tells a changed mesh (the evaluated one: modifiers count): its vertex count and the
    sum of a spread of its vertices. A change that moves none of them goes unseen until the next
    one that does."""
    vertices = obj.evaluated_get(depsgraph).data.vertices
    count = len(vertices)
    step = max(1, count // GEOMETRY_SAMPLE)
    return count, sum(sum(vertices[i].co) for i in range(0, count, step))


def _hull(obj, depsgraph, key) -> np.ndarray:
    """The object's hull sample in its own coordinates, sampled again when `key` changes."""
    cached = _hulls.get(obj.name)
    if cached is None or cached[0] != key:
        vertices = obj.evaluated_get(depsgraph).data.vertices
        points = np.empty(len(vertices) * 3, dtype=np.float64)
        vertices.foreach_get("co", points)
        cached = _hulls[obj.name] = (key, hull_sample(points.reshape(-1, 3)))
    return cached[1]


def _to_clip(scene, depsgraph, size):
    """The scene camera's world-to-clip matrix for a frame of `size` pixels."""
    camera = scene.camera
    projection = camera.calc_matrix_camera(depsgraph, x=int(size[0]), y=int(size[1]),
                                           scale_x=scene.render.pixel_aspect_x, scale_y=scene.render.pixel_aspect_y)
    return projection @ camera.matrix_world.inverted()


def _on_frame(to_clip, points, matrix_world, size) -> np.ndarray:
    """Object points (its hull sample) in frame pixels (x right, y down), through the camera's
    `to_clip` and the object's matrix; those behind the camera left out."""
    width, height = size
    clip = np.c_[points, np.ones(len(points))] @ np.array(to_clip @ matrix_world).T
    ahead = clip[:, 3] > 1e-6
    ndc = clip[ahead, :2] / clip[ahead, 3:4]
    return np.stack([(ndc[:, 0] + 1.0) * 0.5 * width, (1.0 - ndc[:, 1]) * 0.5 * height], axis=1)


def lines_image():
    """The image the lines are drawn into (found by its tag, not its name: an image of the
    user's that happens to be called so is never drawn over or removed), or None."""
    return images.tagged(IMAGE_KEY)


def _camera_state(camera) -> tuple:
    data = camera.data
    return (tuple(map(tuple, camera.matrix_world)), data.type, data.lens, data.ortho_scale, data.sensor_width,
            data.sensor_height, data.sensor_fit, data.shift_x, data.shift_y)


def draw(scene, settings, node, depsgraph=None, force: bool = False) -> bool:
    """Draw the scene's construction lines (its PaperSettings) into the image of the paper's
    group `node`; False where the group has no such image node, or nothing changed since the
    last time and not `force`."""
    if node is None or node.node_tree is None or CONSTRUCTION_IMAGE_NODE not in node.node_tree.nodes:
        return False
    width, height = (max(2, int(side)) for side in frame_size(scene))
    camera = scene.camera
    figures = _figures(scene) if settings.construction > 0.0 and camera is not None else []
    if depsgraph is None:
        depsgraph = bpy.context.evaluated_depsgraph_get()
    # What decides the lines: without a change there, redrawing would only cost time.
    geometry = [_geometry_key(o, depsgraph) for o in figures]
    state = (scene.name, width, height, scene.render.pixel_aspect_x, scene.render.pixel_aspect_y, settings.sheet_seed,
             _camera_state(camera) if figures else None,
             tuple((o.name, tuple(map(tuple, o.matrix_world)), key) for o, key in zip(figures, geometry)))
    if not force and _drawn["state"] == state and lines_image() is not None:
        return False
    to_clip = _to_clip(scene, depsgraph, (width, height)) if figures else None
    outlines = [_on_frame(to_clip, _hull(o, depsgraph, key), o.matrix_world, (width, height))
                for o, key in zip(figures, geometry)]
    keys = [zlib.crc32(o.name.encode("utf-8")) & 0x7FFFFFFF for o in figures]
    # Drawn at full weight: the group's Construction socket sets how dark they are.
    darkness = block_in(outlines, width, height, seed=settings.sheet_seed, weight=1.0, keys=keys)
    image = images.blank(IMAGE_NAME, width, height, IMAGE_KEY)
    pixels = np.empty((height, width, 4), dtype=np.float32)
    pixels[..., :3] = darkness[::-1, :, None]  # Blender's rows run bottom to top
    pixels[..., 3] = 1.0
    image.pixels.foreach_set(pixels.ravel())
    image.update()
    group_image = node.node_tree.nodes[CONSTRUCTION_IMAGE_NODE]
    if group_image.image != image:
        group_image.image = image
    _drawn["state"] = state
    return True


def forget(scene) -> None:
    """The paper taken off: the next paper draws its lines afresh. (The image goes with the
    group when originals.purge frees them.)"""
    if _drawn["state"] is not None and _drawn["state"][0] == scene.name:
        _drawn["state"] = None


def pack() -> None:
    """Keep the lines in a saved file (generated pixels are not saved unless packed): a render
    farm's worker may lack the add-on."""
    image = lines_image()
    if image is not None:
        image.pack()
