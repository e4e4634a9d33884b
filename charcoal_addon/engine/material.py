"""A Charcoal material: build its tree from settings, and change settings in place.

Settings changes that are socket values (gamma, smudge, scale, angle, curve points, operator,
stage) or an image swap (density, texture operator) keep every node and link, so EEVEE does
not recompile the shader; only a new light source or grain space rebuilds the tree.
"""

from __future__ import annotations

import json

import bpy

from ...node_groups import CharcoalSettings, enhance_spec, material_spec, smudge_spec
from ...node_groups.charcoal_material import (CAMERA_FOCAL_NODE, CAMERA_TYPE_NODE, CURVE_NODE, IMAGE_NODE,
                                            MAPPING_NODE, STROKE_IMAGE_NODES, SUN_ENERGY_NODE, SUN_NODE,
                                            CONTACT_LIGHT)
from ...node_groups.charcoal_strokes import strokes_spec
from ...node_groups.settings_table import MATERIAL, animated, row
from . import compat, drivers, images
from .messages import CharcoalError
from .node_builder import ensure_group, ensure_tree

SETTINGS_KEY = "charcoal_settings"


def ensure_groups() -> bool:
    """Build the shared groups; True if one had to be (re)built."""
    return any([ensure_group(spec())[1] for spec in (enhance_spec, smudge_spec, strokes_spec)])


def is_charcoal(material) -> bool:
    return material is not None and SETTINGS_KEY in material.keys()


def stored(material) -> dict:
    """The material's stored record: every setting that does not animate (one home each)."""
    data = json.loads(material[SETTINGS_KEY])
    if "grain_mode" not in data:
        # A record from before the strokes mode (v0.1): keep the look it was made with, the
        # paper's CET lookup with N.L clamped (no reflected light).
        data.update(grain_mode="paper", reflected_light=0.0)
    return data


def needs_upgrade(material) -> bool:
    """True for a material saved by v0.1: its record also holds the animatable settings and the
    curve, which now live only in their own homes."""
    data = stored(material)
    return "curve" in data or any(r.name in data for r in animated(MATERIAL))


def upgrade(material, scene) -> bool:
    """Rewrite a v0.1 material into one home per setting (and its groups into this version's);
    True if it was one. Its settings read back unchanged."""
    if material.library is not None or not is_charcoal(material) or not needs_upgrade(material):
        return False
    set_settings(material, read_settings(material), scene)
    return True


def _live(material, row, stored_values):
    """An animatable setting from its home, the custom property (keys, drivers and the panel
    change it there); a file of v0.1, whose record held every setting, falls back to that."""
    if row.key in material.keys():
        return material[row.key]
    return stored_values.get(row.name, row.default)


def read_settings(material) -> CharcoalSettings:
    """The material's settings: the stored record, the animatable ones from their custom
    properties as they stand now, and the curve as its node holds it (the curve widget edits
    the node, so the node is the curve's home)."""
    if not is_charcoal(material):
        raise CharcoalError(f"material {material.name!r} is not a Charcoal material")
    data = stored(material)
    values = {row.name: _live(material, row, data) for row in animated(MATERIAL)}
    curve = material.node_tree.nodes.get(CURVE_NODE) if material.node_tree else None
    if curve is not None:
        values["curve"] = [tuple(round(c, 6) for c in p.location) for p in curve.mapping.curves[0].points]
    # Each live value that is invalid on its own (a curve dragged out of order, a keyed value
    # beyond its range) is reported and replaced by the record's (or the default).
    for name, value in values.items():
        row_ = row(MATERIAL, name)
        try:
            data[name] = row_.check(value)
        except ValueError:
            print(f"charcoal: {material.name}: ignoring an invalid {name} ({value!r})")
            data.setdefault(name, row_.default)
    return CharcoalSettings.from_dict(data)


def _sun_object(settings: CharcoalSettings):
    if settings.light not in ("sun", "shadow"):
        return None
    if not settings.sun:
        raise CharcoalError(f"light {settings.light!r} needs a Sun object: set sun to its name")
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


def set_settings(material, settings: CharcoalSettings, scene) -> bool:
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
                set_settings(other, read_settings(other), scene)
    compat.ensure_material_nodes(material)
    tree = material.node_tree
    rebuilt = ensure_tree(tree, spec)
    nodes = tree.nodes
    # Every socket once. An animatable setting's socket gets the value its driver computes
    # from the custom property (the same expression), so it is right before the depsgraph
    # next evaluates the driver, which then keeps it in step with keys.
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
    if SUN_ENERGY_NODE in nodes:
        drivers.drive_light_energies(nodes[SUN_ENERGY_NODE], sun, bpy.data.objects.get(CONTACT_LIGHT))
    if settings.grain_space == "screen":
        drivers.drive_frame_size(nodes[MAPPING_NODE], scene)
    _store(material, settings)
    drivers.drive_from_properties(material, animated(MATERIAL))
    return rebuilt


def _store(material, settings: CharcoalSettings) -> None:
    """Each setting into its one home: animatable ones into the custom properties (ranges from
    the table), the curve into its node (done above), the rest into the stored record."""
    data = settings.to_dict()
    for row_ in animated(MATERIAL):
        value = data.pop(row_.name)
        if material.get(row_.key) != value:
            material[row_.key] = value
            low, high = row_.hard
            soft_low, soft_high = row_.slider
            material.id_properties_ui(row_.key).update(min=low, max=high, soft_min=soft_low, soft_max=soft_high,
                                                        description=f"Charcoal: {row_.help}")
    data.pop("curve")
    material[SETTINGS_KEY] = json.dumps(data, sort_keys=True)
