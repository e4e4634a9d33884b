"""Per-material settings as Blender properties, for the panels and for keyframes.

Two kinds, by what a render farm worker without the add-on must still see:
- values an animator keys (gamma, smudge, grain scale, stroke angle ...) are plain custom
  properties of the material (`material["charcoal_gamma"]`) that drive the group sockets.
  Keyframes, drivers and values live in the .blend and need no add-on code to play back.
- the rest (density, grain space, light, ...) swap the image or rebuild the tree: they are
  a PropertyGroup (Material.charcoal) whose update callbacks reconfigure the material.
"""

from __future__ import annotations

import bpy

from ..node_groups.settings import GRAIN_SPACES, LIGHTS, OPERATORS, STAGES, CharcoalSettings
from .messages import CharcoalError

# Settings a keyframe may animate: (setting, group node, socket, expression), stored as the
# custom property "charcoal_<setting>".
DRIVEN = (
    ("gamma", "Charcoal Enhance", "Gamma", "v"),
    ("levels", "Charcoal Enhance", "Levels", "v"),
    ("grain_scale", "Charcoal Enhance", "Grain Scale", "v"),
    ("stroke_angle", "Charcoal Enhance", "Stroke Angle", "v * 0.017453292519943295"),  # degrees
    ("stroke_length", "Charcoal Enhance", "Stroke Length", "v"),
    ("grain_jitter", "Charcoal Enhance", "Grain Jitter", "v"),
    ("smudge", "Charcoal Smudge", "Smudge", "v"),
)
# The rest change the image or the tree: they apply through update callbacks.
PLAIN = ("operator", "density", "grain_size", "blur", "grain_space", "uv_map", "light", "stage")
LIMITS = {"gamma": (0.01, 20.0), "levels": (1, 255), "grain_scale": (0.05, 64.0), "stroke_angle": (-360.0, 360.0),
          "stroke_length": (0.1, 1024.0), "grain_jitter": (0.0, 128.0), "smudge": (0.0, 1.0)}


def key(setting: str) -> str:
    return f"charcoal_{setting}"


def driven_values(material) -> dict:
    """The animatable settings as the material's custom properties hold them now."""
    return {name: material[key(name)] for name, *_ in DRIVEN if key(name) in material.keys()}


_syncing = False  # set while settings are written into the properties (no update loops)


def _items(names, descriptions=None):
    return [(n, n.replace("_", " ").title(), (descriptions or {}).get(n, "")) for n in names]


def _on_change(self, context):
    global _syncing
    if _syncing:
        return
    from . import api

    material = self.id_data
    if self.light == "sun" and self.sun is None:  # the first Sun of the scene, so the switch works
        sun = next((o for o in context.scene.objects if _sun_poll(None, o)), None)
        if sun is not None:
            _syncing = True
            try:
                self.sun = sun
            finally:
                _syncing = False
    try:
        api.configure(material, **settings_changes(self, api.settings_of(material)))
    except CharcoalError as error:
        print(f"charcoal: {error}")
        write_settings(material, api.settings_of(material))  # show what the material still is


def settings_changes(props, settings: CharcoalSettings) -> dict:
    """The settings that differ between the properties and `settings`."""
    changes = {}
    for name in PLAIN:
        value = getattr(props, name)
        if getattr(settings, name) != value:
            changes[name] = value
    sun = props.sun.name if props.sun else ""
    if sun != settings.sun:
        changes["sun"] = sun
    return changes


def write_settings(material, settings: CharcoalSettings) -> None:
    """Mirror `settings` into material.charcoal, every value written (drivers read them)."""
    global _syncing
    for name, *_ in DRIVEN:
        value = getattr(settings, name)
        if material.get(key(name)) != value:
            material[key(name)] = value
            low, high = LIMITS[name]
            material.id_properties_ui(key(name)).update(min=low, max=high, description=f"Charcoal {name}")
    if not is_registered():  # scripts without the add-on: custom properties only
        return
    props = material.charcoal
    _syncing = True
    try:
        for name in PLAIN:
            setattr(props, name, getattr(settings, name))
        props.sun = bpy.data.objects.get(settings.sun) if settings.sun else None
        props.is_charcoal = True
    finally:
        _syncing = False


def _sun_poll(self, obj):
    return obj.type == "LIGHT" and obj.data.type == "SUN"


class CHARCOAL_PG_material(bpy.types.PropertyGroup):
    is_charcoal: bpy.props.BoolProperty(default=False, options={"HIDDEN"})
    operator: bpy.props.EnumProperty(name="Operator", items=_items(OPERATORS, {
        "gamma": "y = x^gamma", "curve": "Piecewise-linear curve", "step": "Toon steps"}), update=_on_change)
    density: bpy.props.FloatProperty(name="Density", default=1.0, min=0.0, max=16.0, soft_max=4.0, update=_on_change,
                                     description="Grains per texel: softer charcoal is denser")
    grain_size: bpy.props.FloatProperty(name="Grain Size", default=1.0, min=1.0, max=16.0, update=_on_change)
    blur: bpy.props.FloatProperty(name="Blur", default=0.8, min=0.0, max=8.0, update=_on_change)
    grain_space: bpy.props.EnumProperty(name="Grain Space", items=_items(GRAIN_SPACES), update=_on_change)
    uv_map: bpy.props.StringProperty(name="UV Map", update=_on_change)
    light: bpy.props.EnumProperty(name="Light", items=_items(LIGHTS), update=_on_change)
    sun: bpy.props.PointerProperty(name="Sun", type=bpy.types.Object, poll=_sun_poll, update=_on_change)
    stage: bpy.props.EnumProperty(name="Stage", items=_items(STAGES), update=_on_change)


def _on_paper_change(self, context):
    if _syncing:
        return
    from . import api

    scene = self.id_data
    try:
        if self.enabled:
            api.add_paper(scene, strength=self.strength, coarseness=self.coarseness, depth=self.depth)
        else:
            api.remove_paper(scene)
    except CharcoalError as error:
        print(f"charcoal: {error}")


def write_paper(scene, settings) -> None:
    """Mirror a scene's PaperSettings (or None: no paper) into scene.charcoal_paper."""
    global _syncing
    if not hasattr(bpy.types.Scene, "charcoal_paper"):
        return
    props = scene.charcoal_paper
    _syncing = True
    try:
        props.enabled = settings is not None
        if settings is not None:
            props.strength, props.coarseness, props.depth = settings.strength, settings.feature_size, settings.relief_depth
    finally:
        _syncing = False


class CHARCOAL_PG_paper(bpy.types.PropertyGroup):
    enabled: bpy.props.BoolProperty(name="Paper", default=False, update=_on_paper_change,
                                    description="Emboss the paper on the whole frame (compositor)")
    strength: bpy.props.FloatProperty(name="Strength", default=1.0, min=0.0, max=1.0, subtype="FACTOR",
                                      update=_on_paper_change)
    coarseness: bpy.props.FloatProperty(name="Coarseness", default=1.5, min=0.5, max=16.0, update=_on_paper_change,
                                        description="Size of the paper's tooth in pixels")
    depth: bpy.props.FloatProperty(name="Depth", default=0.2, min=0.0, max=1.0, update=_on_paper_change)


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


def is_registered() -> bool:
    return hasattr(bpy.types.Material, "charcoal")
