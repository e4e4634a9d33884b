"""The file's own data is never taken over, and a wrong call is one line, not a traceback.

Found by using the API as an artist would on the start-up file: a user material that happens to
be called "Charcoal", objects in another scene, an object off-screen behind the camera, a name
too long for the second of two objects, a script passing names instead of objects."""

import json

import pytest

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.engine import paper, sheet

pytestmark = pytest.mark.blender


def test_a_material_of_the_users_called_charcoal_is_left_alone(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    bpy.ops.mesh.primitive_uv_sphere_add(location=(3, 0, 0))
    sphere = bpy.context.active_object
    mine = bpy.data.materials.new("Charcoal")  # a barbecue's, say
    sphere.data.materials.append(mine)
    nodes_before = len(mine.node_tree.nodes) if mine.node_tree else 0
    with pytest.raises(api.CharcoalError, match="the file's own"):
        api.apply([cube])
    assert not api.is_charcoal(mine) and (len(mine.node_tree.nodes) if mine.node_tree else 0) == nodes_before
    assert sphere.material_slots[0].material == mine and cube.data.materials[0].name == "Material"  # nothing changed
    assert api.usable_name() == "Charcoal 2"  # the panel's Apply draws under that name
    assert api.is_charcoal(api.apply([cube], name=api.usable_name()))
    assert api.usable_name() == "Charcoal 2"  # and finds it again
    with pytest.raises(api.CharcoalError, match="the file's own"):
        api.apply([cube], name="Material")  # the cube's own material, by name


def test_apply_each_checks_every_name_before_the_first_object_changes(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    bpy.ops.mesh.primitive_uv_sphere_add(location=(3, 0, 0))
    bpy.context.active_object.name = "S" * 56  # "Charcoal.SSS..." is over Blender's 63 bytes
    with pytest.raises(api.CharcoalError, match="63 bytes"):
        api.apply_each([cube, bpy.context.active_object])
    assert not any(api.is_charcoal(m) for m in bpy.data.materials)
    assert cube.data.materials[0].name == "Material"


def test_remove_finishes_the_scene_the_objects_are_in(bpy_module):
    bpy = bpy_module
    first = bpy.context.scene
    other = bpy.data.scenes.new("Other")
    cube = bpy.data.objects.new("Box", bpy.data.objects["Cube"].data.copy())
    other.collection.objects.link(cube)
    other.camera = bpy.data.objects["Camera"]
    other.world = first.world
    view_before = other.view_settings.view_transform
    api.apply([cube], scene=other)
    api.add_paper(other)
    assert other.world.name == "Charcoal Paper" and api.paper_settings(other) is not None
    api.remove([cube])  # called from the first scene: the other one is where it was drawn
    assert other.world == first.world and api.paper_settings(other) is None
    assert not [k for k in other.keys() if k.startswith("charcoal")]
    assert other.view_settings.view_transform == view_before


def test_an_object_behind_the_camera_gets_strokes_of_a_size_it_could_be_seen_at(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    camera = bpy.data.objects["Camera"]
    cube.location = camera.location + (camera.location - cube.location)  # as far behind
    bpy.context.view_layer.update()
    settings = api.settings_of(api.apply([cube]))
    assert 1.0 < settings.zoom_reference < 1e4  # not the pixels per unit at a depth of nearly 0


def test_an_object_scaled_to_zero_is_refused_before_anything_changes(bpy_module):
    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    material = api.apply([cube])
    before = api.settings_of(material)
    cube.scale = (0.0, 1.0, 1.0)  # hidden by scaling, as animators do
    with pytest.raises(api.CharcoalError, match="cannot be sized"):
        api.apply([cube], preset="toon")
    assert api.settings_of(material) == before


@pytest.mark.parametrize("call, says", [
    (lambda bpy: api.apply("Cube"), "Blender objects"),
    (lambda bpy: api.apply(5), "Blender objects"),
    (lambda bpy: api.remove(5), "Blender objects"),
    (lambda bpy: api.configure("Charcoal"), "not a Charcoal material"),
    (lambda bpy: api.configure(api.apply([bpy.data.objects["Cube"]]), scene="Scene"), "Blender scene"),
    (lambda bpy: api.settings_of(None), "not a Charcoal material"),
    (lambda bpy: api.paper_settings("x"), "Blender scene"),
    (lambda bpy: api.render("/tmp/x.png", scene="Scene"), "Blender scene"),
    (lambda bpy: api.remove([bpy.data.objects["Cube"]], scene="Scene"), "Blender scene"),
    (lambda bpy: api.add_paper(tile=3), "at least 10 pixels"),
])
def test_a_wrong_argument_is_one_line(bpy_module, call, says):
    with pytest.raises(api.CharcoalError, match=says) as error:
        call(bpy_module)
    assert len(str(error.value).splitlines()) == 1


def test_add_ground_with_the_users_material_is_refused(bpy_module):
    bpy = bpy_module
    api.apply([bpy.data.objects["Cube"]])
    with pytest.raises(api.CharcoalError, match="not a Charcoal material"):
        api.add_ground(material=bpy.data.materials["Material"])
    assert "Charcoal Ground" not in bpy.data.objects
    assert api.is_charcoal("x") is False


def test_render_keeps_the_scenes_output_path(bpy_module, tmp_path):
    bpy = bpy_module
    scene = bpy.context.scene
    scene.render.filepath = "//renders/shot_"
    api.apply([bpy.data.objects["Cube"]])
    api.render(tmp_path / "still.png", resolution=(32, 24), samples=1)
    assert scene.render.filepath == "//renders/shot_"


def test_the_paper_takes_away_the_passes_and_viewport_compositor_it_turned_on(bpy_module):
    bpy = bpy_module
    scene = bpy.context.scene
    layer = scene.view_layers[0]
    before = [a.name for a in layer.aovs]
    views = [sp.shading.use_compositor for sc in bpy.data.screens for ar in sc.areas for sp in ar.spaces
             if sp.type == "VIEW_3D" and hasattr(sp.shading, "use_compositor")]
    api.apply([bpy.data.objects["Cube"]])
    api.add_paper()  # edges: the contour's passes
    assert {"charcoal_contour", "charcoal_shade"} <= {a.name for a in layer.aovs}
    assert json.loads(scene[sheet.MADE_AOVS_KEY])
    api.remove([bpy.data.objects["Cube"]])
    assert [a.name for a in layer.aovs] == before and sheet.MADE_AOVS_KEY not in scene
    assert not any(paper.VIEWPORTS_KEY in s.keys() for s in bpy.data.screens)
    assert views == [sp.shading.use_compositor for sc in bpy.data.screens for ar in sc.areas for sp in ar.spaces
                     if sp.type == "VIEW_3D" and hasattr(sp.shading, "use_compositor")]


def test_a_pass_the_user_had_stays_when_the_paper_goes(bpy_module):
    bpy = bpy_module
    layer = bpy.context.scene.view_layers[0]
    aov = layer.aovs.add()
    aov.name = "charcoal_shade"  # listed before: the user's
    api.apply([bpy.data.objects["Cube"]])
    api.add_paper()
    api.remove([bpy.data.objects["Cube"]])
    assert [a.name for a in layer.aovs] == ["charcoal_shade"]
