"""The paper on the frame: insert, change and remove the "Charcoal Paper" compositor group.

Adding inserts the group between whatever fed the final output (Composite on 4.x, the group
output on 5.x) and that output, keeping every other node of the user's compositor graph.
Removing reconnects the two ends as they were. Adding twice is adding once. The paper's
handlers keep what the group shows in step with the scene: 4.2's frame-sized paper, and the
construction lines (construction.py), redrawn before each render, on frame changes and when
the camera or a figure moves.
"""

from __future__ import annotations

import atexit
import json
import zlib
from pathlib import Path

import bpy

from ...node_groups.paper_compositor import PAPER_IMAGE_NODE, PAPER_NODE, PaperSettings, paper_spec
from . import compat, construction, images
from .camera import frame_size
from .messages import CharcoalError
from .node_builder import ensure_group
from .sheet import remove_made_aovs, wire_passes

SETTINGS_KEY = "charcoal_paper_settings"  # not "charcoal_paper": that is the PropertyGroup
FRAME_IMAGE = "Charcoal Paper Frame"


def _tree_and_output(scene, create=True):
    tree = compat.compositor_tree(scene, create=create)
    if tree is None:
        return None, None
    if tree.library is not None:
        raise CharcoalError(f"the compositor of {scene.name!r} is linked from a library: make it local first")
    output = compat.compositor_output(tree)
    if output is None and create:
        raise CharcoalError(f"the compositor of {scene.name!r} has no output node (Composite or Group Output)")
    return tree, output


def own_seed() -> int:
    """The file's own sheet: a seed from the file's name, stable (the same file always draws on
    the same sheet) and different between drawings (viewers compared pictures and found one sheet
    under all of them). Per file, not per scene: the scenes of a file share the paper's group."""
    return zlib.crc32(Path(bpy.data.filepath).stem.encode("utf-8")) & 0x7FFFFFFF


def paper_node(scene):
    tree = compat.compositor_tree(scene, create=False)
    return tree.nodes.get(PAPER_NODE) if tree is not None else None


def read_settings(scene) -> PaperSettings | None:
    text = scene.get(SETTINGS_KEY)
    return PaperSettings(**json.loads(text)) if text and paper_node(scene) else None


def refresh_frame_image(scene) -> None:
    """On versions that cannot wrap past an image, give the group a frame-sized paper."""
    if compat.pick(compat.WRAP_TILES_PAST_IMAGE):
        return
    settings, node = read_settings(scene), paper_node(scene)
    if settings is None or node is None:
        return
    for image_node, spec in settings.image_specs().items():
        tile = images.load_texture(spec)
        name = FRAME_IMAGE if image_node == PAPER_IMAGE_NODE else f"Charcoal {image_node} Frame"
        frame = images.frame_sized(tile, *(max(1, int(side)) for side in frame_size(scene)), name=name)
        group_image = node.node_tree.nodes[image_node]
        if group_image.image != frame:
            group_image.image = frame


def draw_construction(scene, depsgraph=None) -> bool:
    """Redraw the scene's construction lines if its paper has them and something moved."""
    settings, node = read_settings(scene), paper_node(scene)
    return settings is not None and construction.draw(scene, settings, node, depsgraph)


_rendering = []  # the scenes being rendered: the viewport's redraws wait for them


@bpy.app.handlers.persistent
def _render_pre(scene, *_):
    if scene.name not in _rendering:
        _rendering.append(scene.name)
    if paper_node(scene) is not None:
        refresh_frame_image(scene)  # (4.2 only)
        draw_construction(scene)  # the frame's own lines, each frame of an animation


@bpy.app.handlers.persistent
def _render_done(scene, *_):
    while scene.name in _rendering:
        _rendering.remove(scene.name)


@bpy.app.handlers.persistent
def _frame_change(scene, depsgraph=None, *_):
    draw_construction(scene, depsgraph)


@bpy.app.handlers.persistent
def _after_update(scene, depsgraph):
    # Only a moved camera or object, or a changed mesh, can move the lines; draw() checks the rest.
    # Not while a render is on: the viewport's scene would overwrite the rendered scene's lines
    # (one image for the file) before they are composited. Not in edit or sculpt mode: each
    # stroke would sample the mesh's hull again (about a second for a million vertices); the
    # lines follow when the artist is back in object mode.
    if _rendering or getattr(bpy.context, "mode", "OBJECT") != "OBJECT":
        return
    if any(u.is_updated_transform or u.is_updated_geometry for u in depsgraph.updates):
        draw_construction(scene, depsgraph)


@bpy.app.handlers.persistent
def _before_save(*_):
    construction.pack()


HANDLERS = (("render_pre", _render_pre), ("render_post", _render_done), ("render_cancel", _render_done),
            ("frame_change_post", _frame_change), ("depsgraph_update_post", _after_update), ("save_pre", _before_save))


def ensure_handler() -> None:
    """The paper's handlers: 4.2's frame-sized paper, and the construction lines."""
    for kind, handler in HANDLERS:
        if handler not in getattr(bpy.app.handlers, kind):
            getattr(bpy.app.handlers, kind).append(handler)
    # A Python handler still registered when the bpy module shuts down crashes 4.2 at exit
    # (scripts and the `charcoal` command); atexit runs first (last in, first out). Once,
    # however often the paper is added.
    atexit.unregister(remove_handler)
    atexit.register(remove_handler)


def remove_handler() -> None:
    for kind, handler in HANDLERS:
        while handler in getattr(bpy.app.handlers, kind):
            getattr(bpy.app.handlers, kind).remove(handler)


def add(scene, settings: PaperSettings):
    """Put the paper on `scene`'s frame (or update it); returns the group node."""
    tree, output = _tree_and_output(scene)
    node = tree.nodes.get(PAPER_NODE)
    ends = _ends(node) if node is not None else None
    group, built = ensure_group(paper_spec(settings.edges))  # rebuilt in place when edges toggle
    if built and ends is not None:  # a new interface drops the group node's links: restore them
        _reconnect(tree, node, *ends)
    if node is None:
        node = tree.nodes.new("CompositorNodeGroup")
        node.name = node.label = PAPER_NODE
        node.node_tree = group
        target = output.inputs["Image"]
        source = target.links[0].from_socket if target.is_linked else None
        if source is not None:
            tree.links.new(source, node.inputs["Image"])
        tree.links.new(node.outputs["Image"], target)
        node.location = (output.location.x - 60, output.location.y - 220)
    for name, value in settings.socket_values().items():
        node.inputs[name].default_value = value
    scene[SETTINGS_KEY] = json.dumps(settings.to_dict())
    wire_passes(scene, tree, node, settings)
    if compat.pick(compat.WRAP_TILES_PAST_IMAGE):
        for image_node, spec in settings.image_specs().items():
            image = images.load_texture(spec)
            if group.nodes[image_node].image != image:
                group.nodes[image_node].image = image
    else:
        refresh_frame_image(scene)
    construction.draw(scene, settings, node, force=True)
    ensure_handler()
    show_in_viewports()
    return node


def _ends(node) -> tuple:
    """What feeds the group node's Image input, and what its Image output feeds."""
    source = node.inputs["Image"].links[0].from_socket if node.inputs["Image"].is_linked else None
    return source, [link.to_socket for link in node.outputs["Image"].links]


def _reconnect(tree, node, source, targets) -> None:
    if source is not None and not node.inputs["Image"].is_linked:
        tree.links.new(source, node.inputs["Image"])
    for target in targets:
        if not target.is_linked:
            tree.links.new(node.outputs["Image"], target)


def remove(scene) -> bool:
    """Take the paper off `scene`, reconnecting what it sat between. False if it had none."""
    tree = compat.compositor_tree(scene, create=False)
    node = tree.nodes.get(PAPER_NODE) if tree is not None else None
    if node is None:
        return False
    source, targets = _ends(node)
    tree.nodes.remove(node)
    if source is not None:
        for target in targets:
            tree.links.new(source, target)
    if SETTINGS_KEY in scene:
        del scene[SETTINGS_KEY]
    remove_made_aovs(scene)
    construction.forget(scene)
    return True


VIEWPORTS_KEY = "charcoal_viewport_compositor"  # on screens: "area/space" indices the paper turned on


def _view_spaces(screen):
    for a, area in enumerate(screen.areas):
        for s, space in enumerate(area.spaces):
            if space.type == "VIEW_3D" and compat.has_viewport_compositor(space.shading):
                yield f"{a}/{s}", space


def show_in_viewports() -> int:
    """Turn on the viewport compositor (camera view) in every 3D view, noting on the screen the
    ones that were off; returns how many views show it."""
    count = 0
    for screen in bpy.data.screens:
        turned = set(json.loads(screen.get(VIEWPORTS_KEY, "[]")))
        for place, space in _view_spaces(screen):
            if space.shading.use_compositor == "DISABLED":
                space.shading.use_compositor = "CAMERA"
                turned.add(place)
            count += 1
        if turned:
            screen[VIEWPORTS_KEY] = json.dumps(sorted(turned))
    return count


def restore_viewports() -> int:
    """Turn the viewport compositor off again in the views the paper turned it on in (the last
    paper of the file gone); returns how many."""
    count = 0
    for screen in bpy.data.screens:
        turned = set(json.loads(screen.pop(VIEWPORTS_KEY, "[]")))
        for place, space in _view_spaces(screen):
            if place in turned and space.shading.use_compositor == "CAMERA":
                space.shading.use_compositor = "DISABLED"
                count += 1
    return count
