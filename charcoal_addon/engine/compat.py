"""Blender version differences, kept as data in one place (4.2 LTS ... 5.3).

Each entry: (first version it applies to, value). `pick(table)` returns the value for the
running Blender. Features that exist or not are probed where probing is cheaper and safer than
a version number (the EEVEE engine id).
"""

from __future__ import annotations

import warnings

import bpy

VERSION = bpy.app.version[:2]

# `Material.use_nodes` is required on 4.x (node_tree is None before it) and deprecated on 5.x,
# where new materials already have a node tree.
MATERIAL_NEEDS_USE_NODES = ((4, 0), True), ((5, 0), False)


# The bpy *module* of 4.2 crashes (segfault) as the interpreter exits once any property with
# get/set functions has been registered (Material.charcoal's fields), even after unregistering;
# Blender itself and 5.x do not. Measured with bpy 4.2.23 and 5.3.0.
EXIT_CRASHES_AFTER_PROPERTY_CALLBACKS = ((4, 0), True), ((5, 0), False)


def pick(table):
    """The value of `table` ((min_version, value), ...) for the running Blender."""
    chosen = None
    for first, value in table:
        if VERSION >= first:
            chosen = value
    return chosen


def eevee_engine() -> str:
    """'BLENDER_EEVEE_NEXT' on 4.2-4.5, 'BLENDER_EEVEE' on 5.x: whichever the enum offers."""
    items = bpy.types.RenderSettings.bl_rna.properties["engine"].enum_items.keys()
    for engine in ("BLENDER_EEVEE_NEXT", "BLENDER_EEVEE"):
        if engine in items:
            return engine
    raise RuntimeError("this Blender has no EEVEE render engine")


def ensure_material_nodes(material) -> None:
    if material.node_tree is None or pick(MATERIAL_NEEDS_USE_NODES):
        material.use_nodes = True


def ensure_world_nodes(world) -> None:
    if world.node_tree is None or pick(MATERIAL_NEEDS_USE_NODES):
        world.use_nodes = True


# Compositor trees before 5.0 have their own Math and Mix nodes (5.0 moved the compositor to the
# shared ShaderNodeMath / ShaderNodeMix). Specs are written with the shared ones; here is how each
# maps on older versions: node type, socket identifiers, properties (None drops one).
COMPOSITOR_NODES_BEFORE_5 = {
    "ShaderNodeMath": {"type": "CompositorNodeMath", "sockets": {}, "props": {}},
    "ShaderNodeMix": {
        "type": "CompositorNodeMixRGB",
        "sockets": {"Factor_Float": "Fac", "A_Color": "Image", "B_Color": "Image_001", "Result_Color": "Image"},
        "props": {"data_type": None, "clamp_factor": None, "clamp_result": "use_clamp"},
    },
}
USES_SHARED_COMPOSITOR_NODES = ((4, 0), False), ((5, 0), True)

# Options a spec names by meaning, set per version: (first version, how).
# Translate wrap: a property on 4.x (and it only tiles past the image's own bounds from 4.5),
# menu sockets on 5.x.
NODE_OPTIONS = {
    "charcoal_wrap": (((4, 0), ("prop", "wrap_axis", "BOTH")),
                      ((5, 0), ("inputs", {"Extension X": "Repeat", "Extension Y": "Repeat"}))),
    "charcoal_nearest": (((4, 0), ("prop", "interpolation", "Nearest")),
                         ((4, 5), ("prop", "interpolation", "NEAREST")),
                         ((5, 0), ("inputs", {"Interpolation": "Nearest"}))),
    # The sheet's contour (node_groups/sheet_compositor.py): a Sobel filter.
    "charcoal_sobel": (((4, 0), ("prop", "filter_type", "SOBEL")), ((5, 0), ("inputs", {"Type": "Sobel"}))),
}
WRAP_TILES_PAST_IMAGE = ((4, 0), False), ((4, 5), True)


def translate_node(tree_type: str, node_type: str) -> dict | None:
    """How a spec node type is built in this Blender (None: as it is)."""
    if tree_type == "CompositorNodeTree" and not pick(USES_SHARED_COMPOSITOR_NODES):
        return COMPOSITOR_NODES_BEFORE_5.get(node_type)
    return None


def set_option(node, option: str, enabled: bool) -> None:
    if not enabled:
        return
    how = pick(NODE_OPTIONS[option])
    if how[0] == "prop":
        setattr(node, how[1], how[2])
    elif how[0] == "props":
        for prop, value in how[1].items():
            setattr(node, prop, value)
    else:
        for socket, value in how[1].items():
            node.inputs[socket].default_value = value


def compositor_tree(scene, create: bool = True):
    """The scene's compositing node tree (4.x: scene.node_tree; 5.x: compositing_node_group).

    5.3 deprecates compositing_node_group in favour of the compositor effect stack; it still
    works until 6.0, and it is what 5.0-5.2 have, so it is used on every 5.x (warning muted).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return _compositor_tree(scene, create)


def _compositor_tree(scene, create: bool):
    if "compositing_node_group" in scene.bl_rna.properties:
        tree = scene.compositing_node_group
        if tree is None and create:
            tree = bpy.data.node_groups.new(f"{scene.name} Compositing", "CompositorNodeTree")
            tree.interface.new_socket(name="Image", in_out="OUTPUT", socket_type="NodeSocketColor")
            layers = tree.nodes.new("CompositorNodeRLayers")
            out = tree.nodes.new("NodeGroupOutput")
            out.location = (400, 0)
            tree.links.new(layers.outputs["Image"], out.inputs["Image"])
            scene.compositing_node_group = tree
        return tree
    if not scene.use_nodes and create:
        scene.use_nodes = True  # 4.x: creates Render Layers -> Composite
    return scene.node_tree if scene.use_nodes else None


def compositor_output(tree):
    """The node whose Image input is the final frame: Composite (4.x) or Group Output (5.x)."""
    for kind in ("CompositorNodeComposite", "NodeGroupOutput"):
        for node in tree.nodes:
            if node.bl_idname == kind and "Image" in node.inputs and getattr(node, "is_active_output", True):
                return node
    return None


def action_fcurves(action) -> list:
    """Every F-curve of an action: 4.x holds them on the action, 5.x's layered actions in
    their channelbags."""
    curves = getattr(action, "fcurves", None)
    if curves is not None:
        return list(curves)
    return [c for layer in action.layers for strip in layer.strips for bag in strip.channelbags for c in bag.fcurves]


def has_viewport_compositor(shading) -> bool:
    """Whether a 3D view's shading has the viewport compositor switch (its name varies)."""
    return hasattr(shading, "use_compositor")
