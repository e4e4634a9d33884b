"""Remove Charcoal gives the file back: slots, the user's materials and the view settings as
they were before the first apply, through save and reopen, re-applies and shared meshes."""

import warnings

import numpy as np
import pytest

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.engine import backdrop, originals

from scenes import image_array

pytestmark = pytest.mark.blender


def user_scene(bpy):
    """A shared material, a multi-slot object with an object-linked slot, a linked duplicate,
    an object with no material; AgX with a look, exposure and gamma that Charcoal changes."""
    scene = bpy.context.scene
    shared = bpy.data.materials.new("Shared")
    skin = bpy.data.materials.new("MyHeroSkin")
    cloth = bpy.data.materials.new("Cloth")
    own = bpy.data.materials.new("ObjectOwn")
    bpy.ops.mesh.primitive_monkey_add(location=(0, 0, 0))
    hero = bpy.context.active_object
    hero.name = "Hero"
    for m in (skin, cloth, shared):
        hero.data.materials.append(m)
    hero.material_slots[1].link = "OBJECT"
    hero.material_slots[1].material = own  # the mesh keeps Cloth under it
    bpy.ops.mesh.primitive_cube_add(location=(3, 0, 0))
    box = bpy.context.active_object
    box.name = "Box"
    box.data.materials.append(shared)
    twin = box.copy()  # a linked duplicate: the same mesh
    twin.name = "Twin"
    scene.collection.objects.link(twin)
    bpy.ops.mesh.primitive_plane_add(location=(-3, 0, 0))
    bpy.context.active_object.name = "Bare"
    bpy.data.objects["Cube"].data.materials.clear()
    view = scene.view_settings
    view.view_transform = "AgX"
    view.look = "AgX - Punchy"  # a look of AgX on 4.2 and 5.3
    view.exposure, view.gamma = 0.5, 1.2
    return scene


def snapshot(bpy) -> dict:
    """Every object's slots (link, object material, mesh material) and the view, field by field."""
    slots = {}
    for obj in bpy.data.objects:
        if obj.type == "MESH":
            slots[obj.name] = [(s.link, s.material.name if s.material else None,
                                obj.data.materials[i].name if obj.data.materials[i] else None)
                               for i, s in enumerate(obj.material_slots)]
    scene = bpy.context.scene
    view = scene.view_settings
    with warnings.catch_warnings():  # 5.3 deprecates compositing_node_group
        warnings.simplefilter("ignore", DeprecationWarning)
        compositor = (getattr(scene, "compositing_node_group", None), scene.use_nodes, scene.render.use_compositing)
    slots["<compositor>"] = [str(c) for c in compositor]
    # Materials in use: Blender itself drops unused ones (the start-up file's) on save.
    return {"slots": slots, "materials": sorted(m.name for m in bpy.data.materials if m.users),
            "view": (view.view_transform, view.look, round(view.exposure, 6), round(view.gamma, 6),
                     scene.display_settings.display_device),
            "world": scene.world.name if scene.world else None}


def charcoal_leftovers(bpy) -> list:
    return ([m.name for m in bpy.data.materials if api.is_charcoal(m)]
            + [g.name for g in bpy.data.node_groups if "charcoal_version" in g.keys()]
            + [i.name for i in bpy.data.images if any(k in i.keys() for k in originals.IMAGE_KEYS)]
            + [w.name for w in bpy.data.worlds if backdrop.is_paper_world(w)]
            + [k for o in bpy.data.objects for k in o.keys() if k.startswith("charcoal")]
            + [k for k in bpy.context.scene.keys() if k.startswith("charcoal")])


def meshes(bpy):
    return [o for o in bpy.data.objects if o.type == "MESH"]


def test_apply_save_reopen_remove_gives_the_file_back(bpy_module, tmp_path):
    bpy = bpy_module
    user_scene(bpy)
    before = snapshot(bpy)
    api.apply(meshes(bpy), preset="smudged")
    api.add_paper()
    assert all(api.is_charcoal(s.material) for o in meshes(bpy) for s in o.material_slots)
    path = str(tmp_path / "drawn.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path)
    bpy.ops.wm.open_mainfile(filepath=path)
    assert "MyHeroSkin" in bpy.data.materials and "ObjectOwn" in bpy.data.materials  # kept by the records
    assert api.remove(meshes(bpy)) == 5
    assert snapshot(bpy) == before
    assert charcoal_leftovers(bpy) == []
    assert api.paper_settings() is None


def test_the_originals_are_those_from_before_the_first_apply(bpy_module):
    bpy = bpy_module
    user_scene(bpy)
    before = snapshot(bpy)
    api.apply(meshes(bpy), preset="smudged")
    api.apply(meshes(bpy), preset="toon", name="Other")  # another style on top
    api.apply_each(meshes(bpy), preset="light_sketch")
    bpy.context.scene.view_settings.exposure = 2.0  # changed while charcoal is on: not kept
    assert api.remove_all() == 5
    assert snapshot(bpy) == before
    assert charcoal_leftovers(bpy) == []


def test_one_of_two_objects_off_keeps_the_other_and_the_view(bpy_module):
    bpy = bpy_module
    user_scene(bpy)
    before = snapshot(bpy)
    hero, bare = bpy.data.objects["Hero"], bpy.data.objects["Bare"]
    mat = api.apply([hero, bare], preset="smudged")
    api.remove([hero])
    assert snapshot(bpy)["slots"]["Hero"] == before["slots"]["Hero"]
    assert bare.material_slots[0].material == mat and mat.name in bpy.data.materials
    assert bpy.context.scene.view_settings.view_transform == "Standard"  # a charcoal object is left
    api.remove([bare])
    assert snapshot(bpy) == before
    assert charcoal_leftovers(bpy) == []


def test_a_material_chosen_after_apply_stays(bpy_module):
    bpy = bpy_module
    user_scene(bpy)
    box = bpy.data.objects["Box"]
    api.apply([box])
    later = bpy.data.materials.new("Later")
    box.material_slots[0].material = later
    api.remove([box])
    assert box.material_slots[0].material == later


def test_remove_rejects_bad_input_and_objects_without_charcoal(bpy_module):
    bpy = bpy_module
    user_scene(bpy)
    before = snapshot(bpy)
    with pytest.raises(api.CharcoalError, match="Blender objects"):
        api.remove(["Hero"])
    assert api.remove(meshes(bpy)) == 5  # nothing was on: nothing changes
    assert snapshot(bpy) == before


def test_the_drawing_is_on_white_paper_whatever_the_world(bpy_module, tmp_path):
    # The start-up file's world is a dark grey: a drawing left on it came out on a grey sheet.
    bpy = bpy_module
    scene = bpy.context.scene
    users_world = scene.world
    assert users_world is not None and max(users_world.color) < 0.1
    api.apply([bpy.data.objects["Cube"]], preset="lightly_shaded")
    api.add_paper()
    assert backdrop.is_paper_world(scene.world)
    image = image_array(api.render(tmp_path / "cube.png", resolution=(96, 72), samples=1))
    border = np.concatenate([image[:4].ravel(), image[-4:].ravel(), image[:, :4].ravel(), image[:, -4:].ravel()])
    assert np.median(border) > 0.85  # the sheet: near white, its tooth and unevenness on it
    api.remove([bpy.data.objects["Cube"]])
    assert scene.world == users_world and charcoal_leftovers(bpy) == []


def test_a_scene_without_a_world_gets_none_back(bpy_module):
    bpy = bpy_module
    scene = bpy.context.scene
    scene.world = None
    api.apply([bpy.data.objects["Cube"]])
    assert backdrop.is_paper_world(scene.world)
    api.remove([bpy.data.objects["Cube"]])
    assert scene.world is None and charcoal_leftovers(bpy) == []


def test_a_world_chosen_while_charcoal_is_on_stays(bpy_module):
    bpy = bpy_module
    scene = bpy.context.scene
    cube = bpy.data.objects["Cube"]
    api.apply([cube])
    backdrop_of_mine = bpy.data.worlds.new("Studio")
    scene.world = backdrop_of_mine
    api.apply([cube], preset="toon")  # applying again does not take it away
    assert scene.world == backdrop_of_mine
    api.remove([cube])
    assert scene.world == backdrop_of_mine and charcoal_leftovers(bpy) == []


@pytest.fixture
def addon(bpy_module):
    from charcoal.charcoal_addon import addon as charcoal_addon

    charcoal_addon.register()
    yield bpy_module
    charcoal_addon.unregister()


def test_remove_operator_polls_and_gives_the_materials_back(addon):
    bpy = addon
    from charcoal.charcoal_addon.ui import operators

    user_scene(bpy)
    before = snapshot(bpy)
    for obj in bpy.data.objects:
        obj.select_set(obj.name == "Hero")
    assert not bpy.ops.charcoal.remove_material.poll()  # nothing on yet
    assert bpy.ops.charcoal.apply_material(preset="smudged") == {"FINISHED"}
    assert bpy.ops.charcoal.remove_material.poll()
    assert bpy.ops.charcoal.remove_material() == {"FINISHED"}
    assert snapshot(bpy) == before and charcoal_leftovers(bpy) == []
    assert operators.CHARCOAL_OT_remove_material in operators.classes
