"""Operators: apply Charcoal, presets, the paper, previews. Each has a poll with a reason,
supports undo, and reports what it did; all are found by F3 search (their bl_label)."""

from __future__ import annotations

import functools

import bpy

from ...node_groups import PRESETS
from .. import api
from ..engine.ground import TABLE_LINE, WALL
from . import styles

PRESET_ITEMS = [("NONE", "Current Settings", "Keep the active material's settings (or the defaults)")] + [
    (name, name.replace("_", " ").title(), f"The {name.replace('_', ' ')} style") for name in PRESETS
]


def reports_errors(execute):
    """An operator's execute() that turns a CharcoalError into an ERROR report and CANCELLED
    (Blender shows the message; nothing was modified: the API checks before it changes)."""

    @functools.wraps(execute)
    def wrapped(self, context):
        try:
            return execute(self, context)
        except api.CharcoalError as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}

    return wrapped


class _Polled:
    """poll() from one question, `unavailable(context)`: the reason the operator cannot run
    now ("" when it can), shown as the greyed-out button's tooltip."""

    @classmethod
    def poll(cls, context):
        reason = cls.unavailable(context)
        if reason:
            cls.poll_message_set(reason)
        return not reason


def _selected_meshes(context):
    return [o for o in context.selected_objects if o.type == "MESH"]


def active_charcoal_material(context):
    obj = context.active_object
    mat = obj.active_material if obj is not None else None
    return mat if api.is_charcoal(mat) else None


class CHARCOAL_OT_apply_material(_Polled, bpy.types.Operator):
    """Give the selected meshes a Charcoal material"""

    bl_idname = "charcoal.apply_material"
    bl_label = "Apply Charcoal"
    bl_options = {"REGISTER", "UNDO"}

    preset: bpy.props.EnumProperty(name="Style", items=PRESET_ITEMS, default="NONE")
    shared: bpy.props.BoolProperty(name="One Shared Material", default=True,
                                   description="One material for all (off: one each, for different styles)")

    @classmethod
    def unavailable(cls, context):
        return "" if _selected_meshes(context) else "Select one or more mesh objects"

    @reports_errors
    def execute(self, context):
        meshes = _selected_meshes(context)
        current = active_charcoal_material(context)
        kwargs = {"preset": self.preset} if self.preset != "NONE" else (
            {"settings": api.settings_of(current)} if current else {})
        if self.shared:
            name = current.name if current and self.preset == "NONE" else api.usable_name()
            materials = [api.apply(meshes, name=name, **kwargs)]
        else:
            materials = api.apply_each(meshes, **kwargs)
        self.report({"INFO"}, f"Charcoal on {len(meshes)} object(s), {len(materials)} material(s)")
        return {"FINISHED"}


class CHARCOAL_OT_remove_material(_Polled, bpy.types.Operator):
    """Take Charcoal off the selected objects: their own materials and the scene's view come back"""

    bl_idname = "charcoal.remove_material"
    bl_label = "Remove Charcoal"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def unavailable(cls, context):
        return "" if any(api.has_charcoal(o) for o in context.selected_objects) else "No selected object has Charcoal"

    @reports_errors
    def execute(self, context):
        count = api.remove([o for o in context.selected_objects if api.has_charcoal(o)], scene=context.scene)
        self.report({"INFO"}, f"Charcoal removed from {count} object(s); their materials are back")
        return {"FINISHED"}


class _NeedsCharcoalMaterial(_Polled):
    @classmethod
    def unavailable(cls, context):
        return "" if active_charcoal_material(context) is not None else "The active object has no Charcoal material"


class CHARCOAL_OT_apply_preset(_NeedsCharcoalMaterial, bpy.types.Operator):
    """Set the active Charcoal material to a built-in style"""

    bl_idname = "charcoal.apply_preset"
    bl_label = "Charcoal Style"
    bl_options = {"REGISTER", "UNDO"}

    preset: bpy.props.EnumProperty(name="Style", items=PRESET_ITEMS[1:])

    @reports_errors
    def execute(self, context):
        return _apply_style(self, context, self.preset)


def _apply_style(operator, context, name):
    material = active_charcoal_material(context)
    styles.apply(material, name)
    operator.report({"INFO"}, f"{material.name}: style {name.replace('_', ' ')}")
    return {"FINISHED"}


class CHARCOAL_OT_style_load(_NeedsCharcoalMaterial, bpy.types.Operator):
    """Set the active Charcoal material to one of your saved styles"""

    bl_idname = "charcoal.style_load"
    bl_label = "Load Charcoal Style"
    bl_options = {"REGISTER", "UNDO"}

    name: bpy.props.StringProperty(name="Style")

    @reports_errors
    def execute(self, context):
        return _apply_style(self, context, self.name)


class CHARCOAL_OT_style_save(_NeedsCharcoalMaterial, bpy.types.Operator):
    """Save the active Charcoal material's look as a style of your own"""

    bl_idname = "charcoal.style_save"
    bl_label = "Save Charcoal Style"

    name: bpy.props.StringProperty(name="Name", default="My Style")

    def invoke(self, context, event):
        return context.window_manager.invoke_props_dialog(self)

    @reports_errors
    def execute(self, context):
        path = styles.save(self.name.strip(), api.settings_of(active_charcoal_material(context)))
        self.report({"INFO"}, f"Style {self.name!r} saved to {path}")
        return {"FINISHED"}


class CHARCOAL_OT_style_remove(bpy.types.Operator):
    """Delete one of your saved styles"""

    bl_idname = "charcoal.style_remove"
    bl_label = "Remove Charcoal Style"

    name: bpy.props.StringProperty(name="Style")

    @reports_errors
    def execute(self, context):
        if styles.remove(self.name):
            self.report({"INFO"}, f"Style {self.name!r} removed")
            return {"FINISHED"}
        self.report({"WARNING"}, f"No saved style {self.name!r}")
        return {"CANCELLED"}


class CHARCOAL_MT_styles(bpy.types.Menu):
    bl_label = "Charcoal Styles"

    def draw(self, context):
        layout = self.layout
        for name in PRESETS:
            layout.operator("charcoal.apply_preset", text=name.replace("_", " ").title()).preset = name
        saved = styles.user_styles()
        if saved:
            layout.separator()
            for name in saved:
                layout.operator("charcoal.style_load", text=name).name = name
            layout.separator()
            for name in saved:
                layout.operator("charcoal.style_remove", text=f"Remove {name}", icon="X").name = name


def menu_entry(self, context):
    """In Object > Charcoal, so F3 search finds the operators (it searches menus)."""
    self.layout.separator()
    self.layout.operator("charcoal.apply_material", icon="MATERIAL")
    self.layout.operator("charcoal.remove_material", icon="X")
    self.layout.operator("charcoal.paper", text="Add Charcoal Paper").action = "ADD"


class _SceneAddOrRemove(_Polled):
    """An operator that adds a scene-wide thing or takes it away: `add` and `remove` return
    the message to report."""

    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def unavailable(cls, context):
        return "" if context.scene is not None else "No scene"

    @reports_errors
    def execute(self, context):
        message = self.add(context) if self.action == "ADD" else self.remove(context)
        self.report({"INFO"}, message)
        return {"FINISHED"}


class CHARCOAL_OT_paper(_SceneAddOrRemove, bpy.types.Operator):
    """Put the paper on the frame, or take it off (compositor)"""

    bl_idname = "charcoal.paper"
    bl_label = "Charcoal Paper"

    action: bpy.props.EnumProperty(items=[("ADD", "Add", "Emboss the paper on the frame"),
                                          ("REMOVE", "Remove", "Take the paper off")])

    def add(self, context):
        return f"Paper on the frame (strength {api.add_paper(context.scene).strength:g})"

    def remove(self, context):
        return "Paper removed; compositor links restored" if api.remove_paper(context.scene) else "This scene has no paper"


class CHARCOAL_OT_ground(_SceneAddOrRemove, bpy.types.Operator):
    """Put a ground under the charcoal figures that shows only their cast and contact shadows, or take it away"""

    bl_idname = "charcoal.ground"
    bl_label = "Charcoal Ground"

    action: bpy.props.EnumProperty(items=[("ADD", "Add", "A ground under the figures: only their shadows are drawn"),
                                          ("REMOVE", "Remove", "Take the ground away")])
    contact: bpy.props.FloatProperty(name="Contact Shadow", default=1.0, min=0.0, max=1.0,
                                     description="Darkness of the contact shadow under the figures (0: none)")
    table_line: bpy.props.FloatProperty(name="Table Line", default=TABLE_LINE, min=0.0, max=1.0,
                                        description="Darkness of the table's back edge drawn behind the figures "
                                        "(0: none; none when the camera looks straight down)")

    wall: bpy.props.FloatProperty(name="Wall", default=WALL, min=0.0, max=1.0,
                                  description="Darkness of the wall hatched behind the table's back edge "
                                  "(0: bare paper; none when the camera looks straight down)")

    def add(self, context):
        api.add_ground(scene=context.scene, contact=self.contact, table_line=self.table_line, wall=self.wall)
        return "Ground under the figures: their shadows are drawn on it"

    def remove(self, context):
        return "Ground removed" if api.remove_ground(context.scene) else "This scene has no Charcoal ground"


class _ViewportRender(_Polled):
    @classmethod
    def unavailable(cls, context):
        if context.area is None or context.area.type != "VIEW_3D":
            return "Run it from a 3D viewport"
        return "" if context.scene.camera is not None else "The scene needs a camera"


class CHARCOAL_OT_preview(_ViewportRender, bpy.types.Operator):
    """Render the viewport (fast, what EEVEE shows) as a preview of the drawing"""

    bl_idname = "charcoal.preview"
    bl_label = "Charcoal Preview Render"

    def execute(self, context):
        bpy.ops.render.opengl("INVOKE_DEFAULT", view_context=True)
        self.report({"INFO"}, "Viewport preview rendered")
        return {"FINISHED"}


class CHARCOAL_OT_playblast(_ViewportRender, bpy.types.Operator):
    """Render the frame range from the viewport (a playblast) to the output path"""

    bl_idname = "charcoal.playblast"
    bl_label = "Charcoal Playblast"

    def execute(self, context):
        bpy.ops.render.opengl("INVOKE_DEFAULT", animation=True, view_context=True)
        scene = context.scene
        self.report({"INFO"}, f"Playblast of frames {scene.frame_start}-{scene.frame_end} to {scene.render.filepath}")
        return {"FINISHED"}


classes = (CHARCOAL_OT_apply_material, CHARCOAL_OT_remove_material, CHARCOAL_OT_apply_preset, CHARCOAL_OT_style_load, CHARCOAL_OT_style_save,
           CHARCOAL_OT_style_remove, CHARCOAL_MT_styles, CHARCOAL_OT_paper, CHARCOAL_OT_ground, CHARCOAL_OT_preview,
           CHARCOAL_OT_playblast)
