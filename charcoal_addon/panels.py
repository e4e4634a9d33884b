"""The Charcoal panels: the 3D viewport's sidebar tab and the material properties."""

from __future__ import annotations

import bpy

from ..node_groups.charcoal_material import CURVE_NODE
from . import properties
from .operators import active_charcoal_material


def _driven(layout, material, name, **options) -> None:
    """An animatable setting: the material's custom property (its decorator keys it)."""
    layout.prop(material, f'["{properties.key(name)}"]', text=name.replace("_", " ").title(), **options)


def draw_settings(layout, context) -> None:
    """One draw function for both panels (they show the same settings)."""
    layout.use_property_split = True
    layout.use_property_decorate = True  # the keyframe dots: these settings animate
    row = layout.row(align=True)
    row.operator("charcoal.apply_material", icon="MATERIAL").shared = True
    row.operator("charcoal.apply_material", text="One Each").shared = False
    material = active_charcoal_material(context)
    if material is None:
        layout.label(text="Select meshes and apply Charcoal", icon="INFO")
        return
    props = material.charcoal
    row = layout.row(align=True)
    row.menu("CHARCOAL_MT_styles", text="Style", icon="PRESET")
    row.operator("charcoal.style_save", text="", icon="ADD")

    box = layout.box()
    box.label(text="Contrast Enhancement")
    box.prop(props, "operator")
    if props.operator == "gamma":
        _driven(box, material, "gamma")
    elif props.operator == "step":
        _driven(box, material, "levels")
    else:
        box.template_curve_mapping(material.node_tree.nodes[CURVE_NODE], "mapping")

    box = layout.box()
    box.label(text="Grain")
    for name in ("density", "grain_size", "blur", "grain_space"):
        box.prop(props, name)
    if props.grain_space == "uv":
        box.prop_search(props, "uv_map", context.active_object.data, "uv_layers")
    for name in ("grain_scale", "stroke_angle", "stroke_length", "grain_jitter"):
        _driven(box, material, name)

    box = layout.box()
    box.label(text="Smudge and Light")
    _driven(box, material, "smudge", slider=True)
    box.prop(props, "light")
    box.prop(props, "sun")  # always: picking the Sun first makes the switch to it work
    box.prop(props, "stage")

    box = layout.box()
    paper = context.scene.charcoal_paper
    box.prop(paper, "enabled", text="Paper on the Frame")
    if paper.enabled:
        for name in ("strength", "coarseness", "depth"):
            box.prop(paper, name)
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
