"""The paper behind the drawing: a world the camera sees as white and that lights nothing.

Without it a drawing sits on whatever the scene's world is: Blender's start-up grey made the
sheet a dark grey noise (the paper multiplies what is behind the figures). The world is
Charcoal's own, one per file; the user's world is recorded by `originals` and put back when the
scene's last charcoal object comes off.
"""

from __future__ import annotations

import bpy

from . import compat

WORLD_NAME = "Charcoal Paper"
WORLD_KEY = "charcoal_paper_world"  # on the world Charcoal made


def is_paper_world(world) -> bool:
    return world is not None and WORLD_KEY in world.keys()


def paper_world():
    """The file's paper world (made the first time): the camera sees white (display value 1),
    every other ray black, so with the 'scene' light only the scene's lights shade the model, as
    the paper's light at infinity."""
    for world in bpy.data.worlds:
        if is_paper_world(world) and world.library is None:
            return world
    world = bpy.data.worlds.new(WORLD_NAME)
    world[WORLD_KEY] = 1
    compat.ensure_world_nodes(world)
    nodes, links = world.node_tree.nodes, world.node_tree.links
    nodes.clear()
    white = nodes.new("ShaderNodeBackground")
    white.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    dark = nodes.new("ShaderNodeBackground")
    dark.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    path = nodes.new("ShaderNodeLightPath")
    mix = nodes.new("ShaderNodeMixShader")
    out = nodes.new("ShaderNodeOutputWorld")
    links.new(path.outputs["Is Camera Ray"], mix.inputs[0])
    links.new(dark.outputs[0], mix.inputs[1])
    links.new(white.outputs[0], mix.inputs[2])
    links.new(mix.outputs[0], out.inputs["Surface"])
    for i, node in enumerate((path, white, dark, mix, out)):
        node.location = (200 * i, 0)
    world.color = (1.0, 1.0, 1.0)  # the viewport's solid and world colour agree with the paper
    return world


def use_paper_world(scene) -> None:
    """Put the drawing on white paper: the scene's world becomes the paper world."""
    if not is_paper_world(scene.world):
        scene.world = paper_world()
