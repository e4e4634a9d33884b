"""The panels' view of the settings: Blender properties that read and write each setting's one
home, never a copy of it.

- Animatable settings (gamma, smudge, grain scale, stroke angle ...) are the material's custom
  properties (`material["charcoal_gamma"]`) that drive the group sockets: the panel shows those
  properties themselves (keyframe dots and all), and a render farm worker without the add-on
  plays them back. They are not here.
- The rest (density, grain space, light, ...) live in the material's stored record. The
  PropertyGroup `Material.charcoal` has a field per such row of the settings table whose get
  reads the record and whose set reconfigures the material through the API. No mirror, so
  nothing to keep in sync. Likewise `Scene.charcoal_paper` for the scene's paper.
"""

from __future__ import annotations

import bpy

from ...node_groups.settings_table import MATERIAL, PAPER
from .. import api

# The material rows with a panel field here: shown, not animated, a plain value (the curve has
# its own widget).
PANEL_KINDS = ("choice", "float", "int", "name")
MATERIAL_FIELDS = tuple(r for r in MATERIAL if r.section and not r.animates and r.kind in PANEL_KINDS)
PAPER_FIELDS = tuple(r for r in PAPER if r.section)


def _first_sun(scene) -> str:
    return next((o.name for o in scene.objects if o.type == "LIGHT" and o.data.type == "SUN"), "")


def _quietly(call, *args, **kwargs) -> None:
    """An API call from a set function, which cannot report: a CharcoalError is printed, and
    the setting stays as it was (the API checks before it changes anything)."""
    try:
        call(*args, **kwargs)
    except api.CharcoalError as error:
        print(f"charcoal: {error}")


def _configure(material, changes: dict) -> None:
    if changes.get("light") == "sun" and not api.settings_of(material).sun:
        # The first Sun of the scene, so the switch to a sun works from the panel.
        changes["sun"] = _first_sun(bpy.context.scene)
    _quietly(api.configure, material, **changes)


def _material_accessors(row):
    def get(self):
        material = self.id_data
        value = getattr(api.settings_of(material), row.name) if api.is_charcoal(material) else row.default
        return row.choices.index(value) if row.kind == "choice" else value

    def set(self, value):
        _configure(self.id_data, {row.name: row.choices[value] if row.kind == "choice" else value})

    return get, set


def _paper_accessors(row):
    def get(self):
        settings = api.paper_settings(self.id_data) or api.PaperSettings()
        value = settings.resolved(row.name)
        return row.choices.index(value) if row.kind == "choice" else value

    def set(self, value):
        scene = self.id_data
        if api.paper_settings(scene) is None:
            print("charcoal: this scene has no paper: turn it on first")
            return
        _quietly(api.add_paper, scene, **{row.name: row.choices[value] if row.kind == "choice" else value})

    return get, set


def _items(row):
    return [(n, n.replace("_", " ").title(), "") for n in row.choices]


def _property(row, accessors):
    """The bpy property of a row: its label, help, range and kind from the table."""
    get, set = accessors(row)
    common = {"name": row.label, "description": row.help[:1].upper() + row.help[1:], "get": get, "set": set}
    if row.kind == "choice":
        return bpy.props.EnumProperty(items=_items(row), **common)
    if row.kind == "name":
        return bpy.props.StringProperty(**common)
    if row.kind == "bool":
        return bpy.props.BoolProperty(**common)
    (low, high), (soft_low, soft_high) = row.hard, row.slider
    if row.kind == "int":
        return bpy.props.IntProperty(min=low, max=high, soft_min=soft_low, soft_max=soft_high, **common)
    return bpy.props.FloatProperty(min=low, max=high, soft_min=soft_low, soft_max=soft_high, **common)


def _paper_enabled_get(self):
    return api.paper_settings(self.id_data) is not None


def _paper_enabled_set(self, value):
    _quietly(api.add_paper if value else api.remove_paper, self.id_data)


def _group(name, rows, accessors, **extra):
    annotations = {row.name: _property(row, accessors) for row in rows}
    annotations.update(extra)
    return type(name, (bpy.types.PropertyGroup,), {"__annotations__": annotations})


CHARCOAL_PG_material = _group("CHARCOAL_PG_material", MATERIAL_FIELDS, _material_accessors)
CHARCOAL_PG_paper = _group("CHARCOAL_PG_paper", PAPER_FIELDS, _paper_accessors, enabled=bpy.props.BoolProperty(
    name="Paper", description="Emboss the paper on the whole frame (compositor)", get=_paper_enabled_get,
    set=_paper_enabled_set))

classes = (CHARCOAL_PG_material, CHARCOAL_PG_paper)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Material.charcoal = bpy.props.PointerProperty(type=CHARCOAL_PG_material)
    bpy.types.Scene.charcoal_paper = bpy.props.PointerProperty(type=CHARCOAL_PG_paper)


def unregister():
    if hasattr(bpy.types.Scene, "charcoal_paper"):
        del bpy.types.Scene.charcoal_paper
    if hasattr(bpy.types.Material, "charcoal"):
        del bpy.types.Material.charcoal
    for cls in reversed(classes):
        if cls.is_registered:
            bpy.utils.unregister_class(cls)
