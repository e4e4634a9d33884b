"""The Charcoal panels: the 3D viewport's sidebar tab and the material properties."""

from __future__ import annotations

import bpy

from ...node_groups.charcoal_material import CURVE_NODE
from ...node_groups.settings_table import MATERIAL
from .. import api
from .operators import active_charcoal_material
from .properties import PAPER_FIELDS


def _when(name: str, value):
    return lambda settings: getattr(settings, name) == value


# A setting shown only where it matters: operator parameters for their operator (the levels for
# the step and for banding, which groups a smooth operator's tones into them; banding for a
# smooth operator only), the UV map for UV grain, each grain mode's settings in that mode.
_SHOWN_IF = {"gamma": _when("operator", "gamma"), "curve": _when("operator", "curve"),
             "levels": lambda s: s.operator == "step" or s.banding > 0.0, "banding": lambda s: s.operator != "step",
             "uv_map": _when("grain_space", "uv"),
             **{name: _when("grain_mode", "paper") for name in ("density", "grain_size", "blur", "stroke_length",
                                                                 "grain_jitter")},
             **{name: _when("grain_mode", "strokes") for name in ("stroke_density", "mark_length", "mark_width",
                                                                  "paper_light", "darkest", "hatching", "softness",
                                                                  "smudge_depth")}}


def _draw_row(layout, context, material, settings, row) -> None:
    if row.name in _SHOWN_IF and not _SHOWN_IF[row.name](settings):
        return
    if row.animates:  # the material's custom property itself: its decorator keys it
        layout.prop(material, f'["{row.key}"]', text=row.label, slider=row.hard == (0.0, 1.0))
    elif row.kind == "curve":
        layout.template_curve_mapping(material.node_tree.nodes[CURVE_NODE], "mapping")
    elif row.name == "uv_map":
        layout.prop_search(material.charcoal, "uv_map", context.active_object.data, "uv_layers")
    elif row.name == "sun":  # always: picking the Sun first makes the switch to it work
        layout.prop_search(material.charcoal, "sun", context.scene, "objects")
    else:
        layout.prop(material.charcoal, row.name)


def _sections(table) -> dict:
    sections = {}
    for row in table:
        if row.section:
            sections.setdefault(row.section, []).append(row)
    return sections


def draw_settings(layout, context) -> None:
    """One draw function for both panels (they show the same settings), laid out by the
    settings table's sections."""
    layout.use_property_split = True
    layout.use_property_decorate = True  # the keyframe dots: these settings animate
    row = layout.row(align=True)
    row.operator("charcoal.apply_material", icon="MATERIAL").shared = True
    row.operator("charcoal.apply_material", text="One Each").shared = False
    row.operator("charcoal.remove_material", text="", icon="X")
    material = active_charcoal_material(context)
    if material is None:
        layout.label(text="Select meshes and apply Charcoal", icon="INFO")
        return
    settings = api.settings_of(material)
    row = layout.row(align=True)
    row.menu("CHARCOAL_MT_styles", text="Style", icon="PRESET")
    row.operator("charcoal.style_save", text="", icon="ADD")
    for section, rows in _sections(MATERIAL).items():
        if section == "Strokes" and settings.grain_mode != "strokes":
            continue
        box = layout.box()
        box.label(text=section)
        for setting in rows:
            _draw_row(box, context, material, settings, setting)

    box = layout.box()
    paper = context.scene.charcoal_paper
    box.prop(paper, "enabled", text="Paper on the Frame")
    if paper.enabled:
        for setting in PAPER_FIELDS:
            box.prop(paper, setting.name)
    row = layout.row(align=True)
    row.operator("charcoal.ground", text="Ground", icon="MESH_PLANE").action = "ADD"
    row.operator("charcoal.ground", text="", icon="X").action = "REMOVE"
    row = layout.row(align=True)
    row.operator("charcoal.preview", icon="RENDER_STILL")
    row.operator("charcoal.playblast", icon="RENDER_ANIMATION")


class CharcoalPanel:
    """Shared panel settings: a panel shows whenever there is an object to draw."""

    bl_label = "Charcoal"

    @classmethod
    def poll(cls, context):
        return context.active_object is not None

    def draw(self, context):
        draw_settings(self.layout, context)


class CHARCOAL_PT_view3d(CharcoalPanel, bpy.types.Panel):
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Charcoal"


class CHARCOAL_PT_material(CharcoalPanel, bpy.types.Panel):
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"


classes = (CHARCOAL_PT_view3d, CHARCOAL_PT_material)
