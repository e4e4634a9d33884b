"""The artist's side: panels, operators, keyframes, presets, self-contained files."""

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from scenes import image_array, ours

pytestmark = pytest.mark.blender


class MockLayout:
    """Records what a panel draws (draw() never runs headless: no area)."""

    def __init__(self, calls=None):
        self.calls = [] if calls is None else calls
        self.use_property_split = self.use_property_decorate = False

    def _record(self, kind, *args, **kwargs):
        self.calls.append((kind, args, kwargs))
        return MockLayout(self.calls)

    def row(self, **kw):
        return self._record("row")

    def box(self):
        return self._record("box")

    def column(self, **kw):
        return self._record("column")

    def prop(self, data, name, **kw):
        getattr(data, name) if not name.startswith("[") else data[name[2:-2]]  # must exist
        return self._record("prop", name)

    def prop_search(self, *args, **kw):
        return self._record("prop_search", args[1])

    def operator(self, idname, **kw):
        self._record("operator", idname)
        return type("Props", (), {})()

    def menu(self, idname, **kw):
        import bpy

        assert hasattr(bpy.types, idname), idname  # a registered menu
        return self._record("menu", idname)

    def operator_menu_enum(self, idname, prop, **kw):
        return self._record("operator_menu_enum", idname, prop)

    def label(self, **kw):
        return self._record("label", kw.get("text"))

    def template_curve_mapping(self, node, prop, **kw):
        assert getattr(node, prop) is not None
        return self._record("curve", node.name)


@pytest.fixture
def addon(bpy_module):
    from charcoal.charcoal_addon import addon as charcoal_addon

    charcoal_addon.register()
    yield bpy_module
    charcoal_addon.unregister()


def draw(panel_cls, context):
    layout = MockLayout()
    panel_cls.draw(type("Panel", (), {"layout": layout})(), context)
    return layout.calls


def test_panels_poll_and_draw(addon):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.ui import panels

    bpy = addon
    context = bpy.context
    for panel in panels.classes:
        assert panel.poll(context)  # the cube is active
        calls = draw(panel, context)
        assert ("operator", ("charcoal.apply_material",), {}) in calls
        assert any(c[0] == "label" and "apply Charcoal" in (c[1][0] or "") for c in calls)
    mat = api.apply([bpy.data.objects["Cube"]], operator="curve")
    for panel in panels.classes:
        calls = draw(panel, context)
        names = [c[1][0] for c in calls if c[0] in ("prop", "curve")]
        assert "Operator Curve" in names  # the group's curve widget for the curve operator
        for wanted in ("stroke_density", '["charcoal_paper_light"]', '["charcoal_smudge"]', '["charcoal_grain_scale"]', "grain_space", "light", "stage",
                       "enabled"):
            assert wanted in names, wanted
    api.configure(mat, operator="gamma")
    assert '["charcoal_gamma"]' in [c[1][0] for c in draw(panels.CHARCOAL_PT_view3d, context) if c[0] == "prop"]
    # The levels show for the step operator and for a banded smooth one; banding for a smooth one.
    for changes, levels, banding in (({"banding": 0.0}, False, True), ({"banding": 0.5}, True, True),
                                     ({"operator": "step"}, True, False)):
        api.configure(mat, **changes)
        shown = [c[1][0] for c in draw(panels.CHARCOAL_PT_view3d, context) if c[0] == "prop"]
        assert ('["charcoal_levels"]' in shown, '["charcoal_banding"]' in shown) == (levels, banding), changes
    bpy.context.view_layer.objects.active = None
    assert not panels.CHARCOAL_PT_view3d.poll(bpy.context)


def test_apply_operator_needs_meshes(addon):
    bpy = addon
    for obj in bpy.data.objects:
        obj.select_set(False)
    assert not bpy.ops.charcoal.apply_material.poll()
    bpy.data.objects["Camera"].select_set(True)
    assert not bpy.ops.charcoal.apply_material.poll()  # non-mesh only
    bpy.data.objects["Cube"].select_set(True)
    assert bpy.ops.charcoal.apply_material.poll()


def test_apply_operator_twice_changes_nothing(addon):
    bpy = addon
    bpy.data.objects["Cube"].select_set(True)
    assert bpy.ops.charcoal.apply_material(preset="smudged") == {"FINISHED"}
    counts = {k: len(getattr(bpy.data, k)) for k in ("materials", "images", "node_groups")}
    mat = bpy.data.objects["Cube"].active_material
    links = len(mat.node_tree.links)
    assert bpy.ops.charcoal.apply_material(preset="smudged") == {"FINISHED"}
    assert {k: len(getattr(bpy.data, k)) for k in counts} == counts
    assert bpy.data.objects["Cube"].active_material == mat and len(mat.node_tree.links) == links


def test_apply_operator_leaves_a_linked_material_alone(addon, tmp_path):
    from scenes import link_material

    from charcoal.charcoal_addon import api

    bpy = addon
    linked = link_material(bpy, tmp_path, "Charcoal")
    bpy.data.objects["Cube"].select_set(True)
    # The panel draws under a name of its own: the library's material is not Charcoal's to change.
    assert bpy.ops.charcoal.apply_material(preset="smudged") == {"FINISHED"}
    assert bpy.data.objects["Cube"].material_slots[0].material.name == "Charcoal 2"
    assert not api.is_charcoal(linked) and linked.library is not None
    with pytest.raises(api.CharcoalError, match="linked"):  # the API, asked for that name, refuses
        api.apply([bpy.data.objects["Cube"]], name="Charcoal")


def test_style_operator_needs_a_charcoal_material(addon):
    bpy = addon
    assert not bpy.ops.charcoal.apply_preset.poll()
    from charcoal.charcoal_addon import api

    mat = api.apply([bpy.data.objects["Cube"]])
    assert bpy.ops.charcoal.apply_preset(preset="light_sketch") == {"FINISHED"}
    light_sketch = api.PRESETS["light_sketch"]
    assert api.settings_of(mat).paper_light == light_sketch.paper_light and api.settings_of(mat).gamma == light_sketch.gamma


def test_viewport_operators_need_a_3d_view(addon):
    bpy = addon
    assert not bpy.ops.charcoal.preview.poll()  # headless: no area (their wiring is all they can show)
    assert not bpy.ops.charcoal.playblast.poll()


@pytest.mark.parametrize("preset", ["light_sketch", "lightly_shaded", "smudged", "toon", "chalk"])
def test_presets_reproduce_their_settings(addon, preset):
    from charcoal.charcoal_addon import api
    from charcoal.node_groups import PRESETS

    mat = api.apply([addon.data.objects["Cube"]], preset=preset)
    got = api.settings_of(mat).to_dict()
    want = PRESETS[preset].with_pinned_texture().to_dict()  # the CET's operator is fixed when applied
    for placed in ("object_plane", "object_scale", "zoom_reference"):  # filled in from the camera when applied
        got.pop(placed), want.pop(placed)
    assert got == want


def test_keyframes_animate_the_drawing(addon):
    from charcoal.charcoal_addon import api

    bpy = addon
    mat = api.apply([bpy.data.objects["Cube"]], smudge=0.0)
    mat.keyframe_insert('["charcoal_smudge"]', frame=1)
    mat["charcoal_smudge"] = 1.0
    mat.keyframe_insert('["charcoal_smudge"]', frame=11)
    socket = mat.node_tree.nodes["Charcoal Smudge"].inputs["Smudge"]
    values = []
    for frame in (1, 6, 11):
        bpy.context.scene.frame_set(frame)
        values.append(socket.default_value)
    assert values[0] == pytest.approx(0.0) and 0.2 < values[1] < 0.8 and values[2] == pytest.approx(1.0)


RENDER_WITHOUT_ADDON = textwrap.dedent('''
    import sys
    import bpy
    bpy.ops.wm.open_mainfile(filepath=sys.argv[1])
    assert not [m for m in sys.modules if m.split(".")[0] == "charcoal" or ".charcoal" in m], "add-on loaded"
    scene = bpy.context.scene
    scene.render.filepath = sys.argv[2]
    bpy.ops.render.render(write_still=True)
''')


def test_saved_file_renders_identically_without_the_addon(addon, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import texture_cache

    bpy = addon
    mat = api.apply([bpy.data.objects["Cube"]], preset="smudged")
    mat["charcoal_smudge"] = 0.6  # a value the drivers push into the group
    api.add_paper(bpy.context.scene)
    scene = bpy.context.scene
    scene.render.resolution_x = scene.render.resolution_y = 64
    scene.eevee.taa_render_samples = 1
    scene.render.dither_intensity = 0.0
    blend = tmp_path / "farm.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    here = image_array(api.render(tmp_path / "here.png", scene=scene, samples=1))
    # The worker has no add-on and no texture cache: everything must be inside the file.
    folder = texture_cache.ensure_bank().folder
    hidden = folder.with_name(folder.name + "-hidden")
    folder.rename(hidden)
    try:
        script = tmp_path / "worker.py"
        script.write_text(RENDER_WITHOUT_ADDON)
        env = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "worker-user"))
        result = subprocess.run([sys.executable, str(script), str(blend), str(tmp_path / "farm.png")],
                                capture_output=True, text=True, timeout=600, env=env, cwd=tmp_path)
    finally:
        hidden.rename(folder)
    assert result.returncode == 0, result.stderr[-2000:]
    farm = image_array(tmp_path / "farm.png")
    assert np.array_equal(here, farm)
    assert here.max() - here.min() > 0.2  # a drawing, not an empty frame


@pytest.mark.parametrize("mode, image_node", [("paper", "Grain Texture"), ("strokes", "Strokes Near")])
def test_load_handler_repairs_a_lost_texture(addon, tmp_path, mode, image_node):
    from charcoal.charcoal_addon import api

    bpy = addon
    mat = api.apply([bpy.data.objects["Cube"]], grain_mode=mode)
    name = mat.name
    image = mat.node_tree.nodes[image_node].image
    image.unpack(method="REMOVE")  # as if saved unpacked and the cache was cleared
    image.filepath = str(tmp_path / "gone.png")
    blend = tmp_path / "lost.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    bpy.ops.wm.open_mainfile(filepath=str(blend))
    node = bpy.data.materials[name].node_tree.nodes[image_node]
    assert node.image is not None and (node.image.packed_file or node.image.has_data)


def test_unregister_removes_everything(bpy_module):
    from charcoal.charcoal_addon import addon

    bpy = bpy_module

    assert ours(bpy) == ([], [], False)
    addon.register()
    classes, handlers, prop = ours(bpy)
    assert classes and handlers and prop
    addon.unregister()
    assert ours(bpy) == ([], [], False)


def test_user_style_round_trips_through_the_extension_folder(addon, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.ui import styles

    bpy = addon
    mat = api.apply([bpy.data.objects["Cube"]], gamma=3.2, density=0.5, smudge=0.3, stroke_angle=-20.0,
                    operator="curve", curve=((0, 0), (0.4, 0.1), (1, 1)))
    assert bpy.ops.charcoal.style_save(name="Soft Vine") == {"FINISHED"}
    assert "Soft Vine" in styles.user_styles()
    saved = api.settings_of(mat)
    api.configure(mat, gamma=1.2, density=2.0, smudge=1.0, operator="gamma")
    assert bpy.ops.charcoal.style_load(name="Soft Vine") == {"FINISHED"}
    assert styles.look(api.settings_of(mat)) == styles.look(saved)
    with pytest.raises(RuntimeError, match="style name"):
        bpy.ops.charcoal.style_save(name="../escape")
    with pytest.raises(RuntimeError, match="style name"):
        bpy.ops.charcoal.style_remove(name="../textures/bank")
    assert bpy.ops.charcoal.style_remove(name="Soft Vine") == {"FINISHED"}
    assert "Soft Vine" not in styles.user_styles()


def test_paper_properties_drive_the_compositor(addon):
    from charcoal.charcoal_addon import api

    bpy = addon
    scene = bpy.context.scene
    scene.charcoal_paper.enabled = True
    assert api.paper_settings(scene) is not None
    scene.charcoal_paper.strength = 0.4
    assert api.paper_settings(scene).strength == pytest.approx(0.4)
    scene.charcoal_paper.enabled = False
    assert api.paper_settings(scene) is None


def test_operators_are_in_a_menu_for_f3_search(addon):
    bpy = addon
    from charcoal.charcoal_addon.ui import operators

    assert operators.menu_entry in bpy.types.VIEW3D_MT_object._dyn_ui_initialize()


def test_ground_operator_adds_and_removes_with_undo_safe_errors(addon):
    bpy = addon
    from charcoal.charcoal_addon.engine import ground

    before = set(bpy.data.objects.keys())
    # No figures yet: an error report (bpy.ops raises it in a script), nothing made.
    with pytest.raises(RuntimeError, match="needs figures"):
        bpy.ops.charcoal.ground(action="ADD")
    assert set(bpy.data.objects.keys()) == before
    bpy.data.objects["Cube"].select_set(True)
    assert bpy.ops.charcoal.apply_material() == {"FINISHED"}
    assert bpy.ops.charcoal.ground(action="ADD", contact=0.3) == {"FINISHED"}
    assert ground.GROUND_NAME in bpy.data.objects
    assert bpy.ops.charcoal.ground(action="REMOVE") == {"FINISHED"}
    assert not any(ground.is_ground(o) for o in bpy.data.objects)
    assert bpy.ops.charcoal.ground(action="REMOVE") == {"FINISHED"}  # says there is none
