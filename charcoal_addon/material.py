"""A Charcoal material: build its tree from settings, and change settings in place.

Settings changes that are socket values (gamma, smudge, scale, angle, curve points, operator,
stage) or an image swap (density, texture operator) keep every node and link, so EEVEE does
not recompile the shader; only a new light source or grain space rebuilds the tree.
"""

from __future__ import annotations

import json

import bpy

from ..node_groups import CharcoalSettings, enhance_spec, material_spec, smudge_spec
from ..node_groups.charcoal_material import (CAMERA_FOCAL_NODE, CAMERA_TYPE_NODE, CURVE_NODE, IMAGE_NODE,
                                            MAPPING_NODE, STROKE_IMAGE_NODES, SUN_NODE)
from ..node_groups.charcoal_strokes import strokes_spec
from . import compat, drivers, images, properties
from .messages import CharcoalError
from .node_builder import ensure_group, ensure_tree

SETTINGS_KEY = "charcoal_settings"


def ensure_groups() -> bool:
    """Build the shared groups; True if one had to be (re)built."""
    return any([ensure_group(spec())[1] for spec in (enhance_spec, smudge_spec, strokes_spec)])


def is_charcoal(material) -> bool:
    return material is not None and SETTINGS_KEY in material.keys()


def settings_of(material) -> CharcoalSettings:
    """The material's settings, with the animatable ones as they stand now (keys, drivers,
    panel edits change the custom properties) and the curve as its node holds it."""
    if not is_charcoal(material):
        raise CharcoalError(f"material {material.name!r} is not a Charcoal material")
    stored = json.loads(material[SETTINGS_KEY])
    live = {**stored, **properties.driven_values(material)}
    curve = material.node_tree.nodes.get(CURVE_NODE) if material.node_tree else None
    if curve is not None:
        live["curve"] = [tuple(round(c, 6) for c in p.location) for p in curve.mapping.curves[0].points]
    # Take each live value that is valid on its own (a curve dragged out of order, say, keeps
    # the stored curve but not the stored gamma).
    settings = CharcoalSettings.from_dict(stored)
    for name, value in live.items():
        if value != stored.get(name):
            try:
                settings = settings.updated(**CharcoalSettings.from_dict({**stored, name: value}).to_dict())
            except ValueError:
                print(f"charcoal: {material.name}: ignoring an invalid {name} ({value!r})")
    return settings


def _sun_object(settings: CharcoalSettings):
    if settings.light != "sun":
        return None
    if not settings.sun:
        raise CharcoalError("light 'sun' needs a Sun object: set sun to its name")
    obj = bpy.data.objects.get(settings.sun)
    if obj is None or obj.type != "LIGHT" or obj.data.type != "SUN":
        raise CharcoalError(f"sun {settings.sun!r} is not a Sun light object in this file")
    return obj


def check(settings: CharcoalSettings) -> None:
    """Raise CharcoalError if these settings cannot be built in this file."""
    _sun_object(settings)


def set_curve(node, points) -> None:
    """Make a Float Curve node's curve the piecewise-linear operator through `points`."""
    curve = node.mapping.curves[0]
    while len(curve.points) > len(points):
        curve.points.remove(curve.points[-1])
    while len(curve.points) < len(points):
        curve.points.new(1.0, 1.0)
    for point, (x, y) in zip(curve.points, points):
        point.location = (x, y)
        point.handle_type = "VECTOR"  # straight segments: piecewise linear
    node.mapping.use_clip = True
    node.mapping.update()


def _set_value(socket, value) -> None:
    current = socket.default_value
    same = (tuple(current) == tuple(value)) if isinstance(value, tuple) else current == value
    if not same:
        socket.default_value = value


def configure(material, settings: CharcoalSettings, scene) -> bool:
    """Give `material` these settings (build its tree if needed). True if the tree was rebuilt.

    Everything that can fail is checked before the material is touched.
    """
    if material.library is not None:
        raise CharcoalError(f"material {material.name!r} is linked from {material.library.filepath}: "
                            f"make it local to change it")
    sun = _sun_object(settings)
    spec = material_spec(settings)
    if ensure_groups():
        # A rebuilt group has a new interface: every other charcoal material relinks to it.
        for other in bpy.data.materials:
            if other != material and other.library is None and is_charcoal(other) and other.node_tree:
                configure(other, settings_of(other), scene)
    compat.ensure_material_nodes(material)
    tree = material.node_tree
    rebuilt = ensure_tree(tree, spec)
    nodes = tree.nodes
    for (node_name, socket_name), value in settings.socket_values().items():
        _set_value(nodes[node_name].inputs[socket_name], value)
    set_curve(nodes[CURVE_NODE], settings.curve)
    image = images.load_texture(settings.texture_spec())
    for name in (IMAGE_NODE, *STROKE_IMAGE_NODES):
        if name in nodes and nodes[name].image != image:
            nodes[name].image = image
    if CAMERA_FOCAL_NODE in nodes:
        drivers.drive_camera_focal(nodes[CAMERA_FOCAL_NODE], nodes[CAMERA_TYPE_NODE], scene)
    if "Grain UV" in nodes and nodes["Grain UV"].uv_map != settings.uv_map:
        nodes["Grain UV"].uv_map = settings.uv_map
    if SUN_NODE in nodes:
        drivers.drive_sun_direction(nodes[SUN_NODE], sun)
    if settings.grain_space == "screen":
        drivers.drive_frame_size(nodes[MAPPING_NODE], scene)
    material[SETTINGS_KEY] = json.dumps(settings.to_dict(), sort_keys=True)
    properties.write_settings(material, settings)  # custom properties + drivers: always
    drivers.drive_from_properties(material, properties.DRIVEN)
    return rebuilt
