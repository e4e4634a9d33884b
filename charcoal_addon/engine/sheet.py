"""The sheet's render passes: the material's AOVs on the view layer, wired into the paper group.

The material writes float AOVs (charcoal_shade, charcoal_enhanced, charcoal_grain, charcoal_tone,
charcoal_chalk); a view layer only renders the ones it lists, and the Render Layers node only
offers a socket for a listed one. Adding the paper lists them (once) and links charcoal_chalk
into the group's Chalk input. The Render Layers node must be in the same tree as the group
(on 4.x it can only live in the scene's own compositor tree).
"""

from __future__ import annotations

from ...node_groups.charcoal_material import AOVS

AOV_NAMES = AOVS  # the material writes them (node_groups/charcoal_material.py)
CHALK_AOV = "charcoal_chalk"


def ensure_aovs(view_layer) -> list:
    """List the charcoal AOVs on `view_layer` as VALUE passes; returns the names it added."""
    added = []
    for name in AOV_NAMES:
        aov = next((a for a in view_layer.aovs if a.name == name), None)
        if aov is None:
            aov = view_layer.aovs.add()  # add() then name: 4.2 to 5.3 alike
            aov.name = name
            added.append(name)
        if aov.type != "VALUE":
            aov.type = "VALUE"
    return added


def render_layers(tree, scene):
    """The Render Layers node of `scene` in `tree` (the first one), or None."""
    layers = [n for n in tree.nodes if n.bl_idname == "CompositorNodeRLayers"]
    return next((n for n in layers if n.scene in (None, scene)), layers[0] if layers else None)


def _link(tree, output, target) -> None:
    if not (target.is_linked and target.links[0].from_socket == output):
        tree.links.new(output, target)


def wire_passes(scene, tree, node, edges: bool = False) -> bool:
    """Register the AOVs on the Render Layers node's view layer and feed charcoal_chalk into the
    group's Chalk input; with `edges`, turn on the Normal and Z passes and feed them in too
    (the passes stay on when edges go off: the user may use them). False (chalk stays 0) where the
    tree has no Render Layers node."""
    layers = render_layers(tree, scene)
    if layers is None:
        return False
    view_layer = scene.view_layers.get(layers.layer) or scene.view_layers[0]
    ensure_aovs(view_layer)
    if edges:  # the group has these inputs only with edges (see paper_spec)
        view_layer.use_pass_normal = view_layer.use_pass_z = True
        _link(tree, layers.outputs["Normal"], node.inputs["Normal"])
        _link(tree, layers.outputs["Depth"], node.inputs["Depth Pass"])
    output = layers.outputs.get(CHALK_AOV)
    if output is None or not output.enabled:
        return False
    _link(tree, output, node.inputs["Chalk"])
    return True
