"""The sheet's render passes: the material's AOVs on the view layer, wired into the paper group.

The material writes float AOVs (charcoal_shade, charcoal_enhanced, charcoal_grain, charcoal_tone,
charcoal_chalk) and a colour one (charcoal_contour); a view layer only renders the ones it
lists, and the Render Layers node only offers a socket for a listed one. Each listed pass costs
render time, so adding the paper lists only what the sheet reads (charcoal_chalk on toned paper;
charcoal_contour and charcoal_shade with edges), or every one with the `passes` setting, and
links them into the group. The Render Layers node must be in the same tree as the group (on
4.x it can only live in the scene's own compositor tree).
"""

from __future__ import annotations

import json

from ...node_groups.charcoal_material import AOVS, CONTOUR_AOV

AOV_TYPES = {**{name: "VALUE" for name in AOVS}, CONTOUR_AOV: "COLOR"}  # the material writes them
CHALK_AOV = "charcoal_chalk"
SHADE_AOV = "charcoal_shade"


def needed_aovs(settings) -> list:
    """The AOVs these paper settings read (or, with `passes`, every one)."""
    if settings.passes:
        return list(AOV_TYPES)
    names = [CHALK_AOV] if settings.chalk_amount > 0 else []
    return names + ([CONTOUR_AOV, SHADE_AOV] if settings.edges else [])


MADE_AOVS_KEY = "charcoal_made_aovs"  # on scenes: the AOVs the paper listed (JSON [[layer, name], ...])


def record_made_aovs(scene, view_layer, added) -> None:
    """Note the AOVs the paper added to `view_layer`, so taking the paper off takes them away."""
    made = json.loads(scene.get(MADE_AOVS_KEY, "[]"))
    made += [[view_layer.name, name] for name in added if [view_layer.name, name] not in made]
    if made:
        scene[MADE_AOVS_KEY] = json.dumps(made)


def remove_made_aovs(scene) -> int:
    """Take the AOVs the paper added off the scene's view layers; returns how many went."""
    gone = 0
    for layer_name, name in json.loads(scene.pop(MADE_AOVS_KEY, "[]")):
        view_layer = scene.view_layers.get(layer_name)
        aov = next((a for a in view_layer.aovs if a.name == name), None) if view_layer is not None else None
        if aov is not None:
            view_layer.aovs.remove(aov)
            gone += 1
    return gone


def ensure_aovs(view_layer, names) -> list:
    """List the AOVs `names` on `view_layer` with their types; returns the names it added."""
    added = []
    for name in names:
        aov = next((a for a in view_layer.aovs if a.name == name), None)
        if aov is None:
            aov = view_layer.aovs.add()  # add() then name: 4.2 to 5.3 alike
            aov.name = name
            added.append(name)
        if aov.type != AOV_TYPES[name]:
            aov.type = AOV_TYPES[name]
    return added


def render_layers(tree, scene):
    """The Render Layers node of `scene` in `tree` (the first one), or None."""
    layers = [n for n in tree.nodes if n.bl_idname == "CompositorNodeRLayers"]
    return next((n for n in layers if n.scene in (None, scene)), layers[0] if layers else None)


def _link(tree, output, target) -> None:
    if not (target.is_linked and target.links[0].from_socket == output):
        tree.links.new(output, target)


def wire_passes(scene, tree, node, settings) -> bool:
    """Register the AOVs the settings need on the Render Layers node's view layer and link them
    into the group (charcoal_chalk into Chalk; with edges, the contour's two). False (chalk
    stays 0, no contour) where the tree has no Render Layers node."""
    layers = render_layers(tree, scene)
    if layers is None:
        return False
    view_layer = scene.view_layers.get(layers.layer) or scene.view_layers[0]
    record_made_aovs(scene, view_layer, ensure_aovs(view_layer, needed_aovs(settings)))
    inputs = {CHALK_AOV: "Chalk", **({CONTOUR_AOV: "Contour Geometry", SHADE_AOV: "Shade"} if settings.edges else {})}
    linked = False
    for name, socket in inputs.items():
        output = layers.outputs.get(name)
        if output is not None and output.enabled:
            _link(tree, output, node.inputs[socket])
            linked = True
    return linked
