"""Nothing lost: what a scene had before Charcoal, kept in the file until Charcoal comes off.

At the first apply each mesh records its material list, each object its slots' links and its
own (object-linked) materials, and the scene its view settings and its world. The records are ID properties:
one that points at a material counts as a user of it, so Blender keeps the user's materials
when the file is saved (an unused material is dropped on save), and the records survive save,
reopen and undo, with or without the add-on. Applying again, or another style, keeps the first
record: remove() always returns to the state before the first apply.
"""

from __future__ import annotations

import warnings

import bpy

from . import backdrop, compat
from .node_builder import VERSION_KEY

RECORD_KEY = "charcoal_originals"  # on meshes and objects
VIEW_KEY = "charcoal_view"  # on scenes
WORLD_KEY = "charcoal_world"  # on scenes: the world from before the paper world ({} for none)
MADE_COMPOSITOR_KEY = "charcoal_made_compositor"  # on scenes: the paper brought the compositor
VIEW_FIELDS = ("view_transform", "look", "exposure", "gamma")
# Made by Charcoal: materials with this key, groups with VERSION_KEY, images with these keys.
MATERIAL_KEY = "charcoal_settings"
IMAGE_KEYS = ("charcoal_texture", "charcoal_tile", "charcoal_construction")


def _is_charcoal(material) -> bool:
    return material is not None and MATERIAL_KEY in material.keys()


def _by_index(materials) -> dict:
    """{"0": material, ...} without charcoal materials or empty entries (IDs only: no None)."""
    return {str(i): m for i, m in enumerate(materials) if m is not None and not _is_charcoal(m)}


def record(obj) -> None:
    """Remember the slots of `obj` (and of its mesh) unless a first apply already did."""
    mesh = obj.data
    if RECORD_KEY not in mesh.keys():
        mesh[RECORD_KEY] = {"count": len(mesh.materials), "materials": _by_index(mesh.materials)}
    if RECORD_KEY not in obj.keys():
        slots = obj.material_slots
        own = [s.material if s.link == "OBJECT" else None for s in slots]
        obj[RECORD_KEY] = {"links": ",".join(s.link for s in slots), "materials": _by_index(own)}


def record_view(scene) -> None:
    """Remember the scene's view transform, look, exposure, gamma and display device."""
    if VIEW_KEY in scene.keys():
        return
    view = scene.view_settings
    scene[VIEW_KEY] = {**{name: getattr(view, name) for name in VIEW_FIELDS},
                       "display_device": scene.display_settings.display_device}


def record_world(scene) -> bool:
    """Remember the scene's world (or that it had none) unless a first apply already did; True
    when it is recorded now, so the caller puts the paper world in its place only once (a world
    the user picks while Charcoal is on stays)."""
    if WORLD_KEY in scene.keys():
        return False
    scene[WORLD_KEY] = {"world": scene.world} if scene.world is not None else {}
    return True


def restore_world(scene) -> bool:
    """Put back the world recorded at the first apply, unless the user chose another since;
    False if none was recorded."""
    if WORLD_KEY not in scene.keys():
        return False
    before = scene[WORLD_KEY].get("world")
    if scene.world is None or backdrop.is_paper_world(scene.world):
        scene.world = before
    del scene[WORLD_KEY]
    return True


def record_compositor(scene) -> None:
    """Before the paper goes on: note whether the scene had a compositor of its own."""
    if compat.compositor_tree(scene, create=False) is None:
        scene[MADE_COMPOSITOR_KEY] = True


def restore_compositor(scene) -> bool:
    """After the paper came off: take away the compositor it brought (5.x: its node group;
    4.x: Use Nodes off again). True if there was one."""
    if not scene.pop(MADE_COMPOSITOR_KEY, False):
        return False
    with warnings.catch_warnings():  # 5.3 deprecates compositing_node_group (still used until 6.0)
        warnings.simplefilter("ignore", DeprecationWarning)
        if "compositing_node_group" in scene.bl_rna.properties:
            tree, scene.compositing_node_group = scene.compositing_node_group, None
            if tree is not None and tree.users == 0:
                bpy.data.node_groups.remove(tree)
        else:
            scene.use_nodes = False
    return True


def has_record(obj) -> bool:
    return RECORD_KEY in obj.keys() or (obj.type == "MESH" and RECORD_KEY in obj.data.keys())


def _stored(id_block) -> dict:
    data = id_block[RECORD_KEY].to_dict() if RECORD_KEY in id_block.keys() else {}
    materials = data.get("materials", {})
    return {**data, "materials": {int(k): v for k, v in materials.items()}}


def _replaceable(material) -> bool:
    # Only Charcoal's own (or an empty slot) is put back: a material the user chose since stays.
    return material is None or _is_charcoal(material)


def restore(obj) -> bool:
    """Put back the slots of `obj` and its mesh as they were before the first apply; drop the
    records. True if anything was recorded."""
    if obj.type != "MESH":
        return False
    mesh, found = obj.data, False
    if RECORD_KEY in mesh.keys():
        found, data = True, _stored(mesh)
        count = int(data.get("count", len(mesh.materials)))
        for i in range(min(count, len(mesh.materials))):
            if _replaceable(mesh.materials[i]) and mesh.materials[i] != data["materials"].get(i):
                mesh.materials[i] = data["materials"].get(i)
        if len(mesh.materials) > count and all(_replaceable(m) for m in mesh.materials[count:]):
            # The slots apply added. pop() leaves the objects' slot counts behind (4.2-5.3):
            # clear() and re-append resizes them too.
            kept = list(mesh.materials[:count])
            mesh.materials.clear()
            for material in kept:
                mesh.materials.append(material)
        del mesh[RECORD_KEY]
    if RECORD_KEY in obj.keys():
        found, data = True, _stored(obj)
        links = [link for link in str(data.get("links", "")).split(",") if link]
        for i, (slot, link) in enumerate(zip(obj.material_slots, links)):
            if link == "OBJECT":
                if slot.link != "OBJECT":
                    slot.link = "OBJECT"
                if _replaceable(slot.material):
                    slot.material = data["materials"].get(i)
            elif slot.link != "DATA":
                slot.link = "DATA"
        del obj[RECORD_KEY]
    return found


def restore_view(scene) -> bool:
    """Put back the scene's view settings recorded at the first apply; False if none were."""
    if VIEW_KEY not in scene.keys():
        return False
    data = scene[VIEW_KEY].to_dict()
    try:
        scene.display_settings.display_device = data["display_device"]
    except (TypeError, KeyError):  # a colour config without that display keeps its own
        pass
    view = scene.view_settings
    for name in VIEW_FIELDS:
        try:
            setattr(view, name, data[name])
        except (TypeError, KeyError):  # a transform or look this config does not have
            pass
    del scene[VIEW_KEY]
    return True


def uses_charcoal(obj) -> bool:
    return obj.type == "MESH" and any(_is_charcoal(s.material) for s in obj.material_slots)


def purge(kinds=("materials", "node_groups", "images", "worlds")) -> dict:
    """Remove Charcoal's materials, node groups, images and paper world (of `kinds`) that nothing
    uses any more; returns how many of each went."""
    gone = {"materials": 0, "node_groups": 0, "images": 0, "worlds": 0}
    removed = True
    while removed:  # a group inside a group, an image in a group: free them in turn
        removed = False
        for kind, collection, made in (
                ("materials", bpy.data.materials, _is_charcoal),
                ("node_groups", bpy.data.node_groups, lambda g: VERSION_KEY in g.keys()),
                ("images", bpy.data.images, lambda i: any(k in i.keys() for k in IMAGE_KEYS)),
                ("worlds", bpy.data.worlds, backdrop.is_paper_world)):
            if kind not in kinds:
                continue
            for block in [b for b in collection if b.library is None and made(b) and b.users == 0]:
                collection.remove(block)
                gone[kind] += 1
                removed = True
    return gone
