"""Building the Charcoal material: idempotent, no relinking on parameter changes, clear errors."""

import subprocess
import sys

import pytest

pytestmark = pytest.mark.blender


def tree_state(tree):
    """Nodes (by pointer, so a rebuilt node counts as a change) and links of a node tree."""
    nodes = sorted((n.name, n.bl_idname, n.as_pointer()) for n in tree.nodes)
    links = sorted((l.from_node.name, l.from_socket.identifier, l.to_node.name, l.to_socket.identifier)
                   for l in tree.links)
    return nodes, links


def datablock_counts(bpy):
    return {kind: len(getattr(bpy.data, kind)) for kind in ("materials", "node_groups", "images", "objects")}


@pytest.fixture
def cube(bpy_module):
    bpy = bpy_module
    return next(o for o in bpy.data.objects if o.type == "MESH")


def test_apply_twice_changes_nothing(bpy_module, cube):
    from charcoal.charcoal_addon import api

    bpy = bpy_module
    mat = api.apply([cube], gamma=3.0)
    state, counts = tree_state(mat.node_tree), datablock_counts(bpy)
    groups = {g.name: tree_state(g) for g in bpy.data.node_groups}
    again = api.apply([cube], gamma=3.0)
    assert again == mat
    assert tree_state(mat.node_tree) == state
    assert datablock_counts(bpy) == counts
    assert {g.name: tree_state(g) for g in bpy.data.node_groups} == groups


def test_parameter_changes_never_relink(bpy_module, cube):
    from charcoal.charcoal_addon import api

    mat = api.apply([cube], grain_mode="paper")
    state = tree_state(mat.node_tree)
    image = mat.node_tree.nodes["Grain Texture"].image
    for changes in ({"gamma": 3.7}, {"density": 2.0}, {"smudge": 0.6}, {"grain_scale": 3.0}, {"stroke_angle": 10.0},
                    {"curve": ((0.0, 0.0), (0.5, 0.1), (1.0, 1.0))}, {"operator": "curve"}, {"operator": "step"},
                    {"levels": 4}, {"stage": "enhanced"}, {"grain_jitter": 0.0}, {"stroke_length": 3.0}):
        api.configure(mat, **changes)
        assert tree_state(mat.node_tree) == state, changes
    nodes = mat.node_tree.nodes
    assert nodes["Charcoal Enhance"].inputs["Gamma"].default_value == pytest.approx(3.7)
    assert nodes["Charcoal Smudge"].inputs["Smudge"].default_value == pytest.approx(0.6)
    assert nodes["Grain Texture"].image != image  # density 2 swapped in another CET
    curve = nodes["Operator Curve"].mapping
    assert [c for p in curve.curves[0].points for c in p.location] == pytest.approx([0, 0, 0.5, 0.1, 1, 1])
    assert curve.evaluate(curve.curves[0], 0.25) == pytest.approx(0.05, abs=1e-3)  # straight segments


def test_stroke_parameter_changes_never_relink(bpy_module, cube):
    """The strokes mode too: its settings are socket values or an image swap, no recompile."""
    from charcoal.charcoal_addon import api

    mat = api.apply([cube])
    state = tree_state(mat.node_tree)
    image = mat.node_tree.nodes["Strokes Near"].image
    for changes in ({"gamma": 3.7}, {"paper_light": 0.5}, {"darkest": 0.25}, {"hatching": 0.1},
                    {"softness": 0.1}, {"smudge_depth": 0.6}, {"reflected_light": 0.5}, {"smudge": 0.6},
                    {"grain_scale": 3.0}, {"stroke_angle": 10.0}, {"stage": "enhanced"}, {"stroke_density": 3.0}):
        api.configure(mat, **changes)
        assert tree_state(mat.node_tree) == state, changes
    nodes = mat.node_tree.nodes
    assert nodes["Charcoal Strokes"].inputs["Paper Light"].default_value == pytest.approx(0.5)
    assert nodes["Reflected Light"].inputs[1].default_value == pytest.approx(-0.5)
    assert nodes["Strokes Near"].image != image and nodes["Strokes Far"].image == nodes["Strokes Near"].image


def test_light_and_grain_space_rebuild_the_tree(bpy_module, cube):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.batch import scene_setup

    mat = api.apply([cube])
    sun = scene_setup.add_sun(bpy_module.context.scene)
    api.configure(mat, light="sun", sun=sun.name)
    assert "Sun Direction" in mat.node_tree.nodes
    api.configure(mat, grain_space="screen")
    assert mat.node_tree.nodes["Texture Coordinate"].outputs["Window"].is_linked


def test_outdated_group_is_rebuilt(bpy_module, cube):
    from charcoal.charcoal_addon import api

    bpy = bpy_module
    api.apply([cube])
    group = bpy.data.node_groups["Charcoal Enhance"]
    group["charcoal_version"] = 0  # as saved by an older release
    group.nodes.remove(group.nodes["Gamma Operator"])
    api.apply([cube])
    assert "Gamma Operator" in group.nodes and group["charcoal_version"] >= 1
    assert len([g for g in bpy.data.node_groups if g.name.startswith("Charcoal Enhance")]) == 1


def test_bad_settings_raise_before_anything_changes(bpy_module, cube):
    from charcoal.charcoal_addon import api

    bpy = bpy_module
    counts = datablock_counts(bpy)
    slots = [s.material for s in cube.material_slots]
    for changes in ({"gamma": 0.0}, {"gamma": -2}, {"smudge": 3}, {"light": "moon"}, {"light": "sun", "sun": "Nope"},
                    {"preset_name": 1}):
        with pytest.raises(api.CharcoalError):
            api.apply([cube], **changes)
    with pytest.raises(api.CharcoalError, match="preset"):
        api.apply([cube], preset="watercolour")
    assert datablock_counts(bpy) == counts
    assert [s.material for s in cube.material_slots] == slots


def test_non_mesh_objects_are_skipped_with_a_message(bpy_module, cube, capsys):
    from charcoal.charcoal_addon import api

    bpy = bpy_module
    camera = bpy.data.objects["Camera"]
    mat = api.apply([cube, camera])
    assert cube.material_slots[0].material == mat
    assert "skipped 'Camera'" in capsys.readouterr().out
    with pytest.raises(api.CharcoalError, match="no mesh"):
        api.apply([camera])


def test_uv_space_falls_back_to_object_space_without_uvs(bpy_module, cube, capsys):
    from charcoal.charcoal_addon import api

    mesh = cube.data
    while mesh.uv_layers:
        mesh.uv_layers.remove(mesh.uv_layers[0])
    mat = api.apply([cube], grain_space="uv")
    assert api.settings_of(mat).grain_space == "object"
    assert "falls back" in capsys.readouterr().err


def test_uv_space_uses_the_uv_map(bpy_module, cube):
    from charcoal.charcoal_addon import api

    mat = api.apply([cube], grain_space="uv", uv_map="UVMap")
    assert mat.node_tree.nodes["Grain UV"].uv_map == "UVMap"


def test_linked_material_is_left_untouched(bpy_module, cube, tmp_path):
    from charcoal.charcoal_addon import api
    from scenes import link_material

    mat = link_material(bpy_module, tmp_path, "Shared Charcoal")
    with pytest.raises(api.CharcoalError, match="linked"):
        api.apply([cube], name="Shared Charcoal")
    assert mat.node_tree is None or "Charcoal Enhance" not in mat.node_tree.nodes


def test_apply_sets_the_view_transform_and_says_so(bpy_module, cube, capsys):
    from charcoal.charcoal_addon import api

    scene = bpy_module.context.scene
    scene.view_settings.view_transform = "AgX"
    api.apply([cube])
    assert scene.view_settings.view_transform == "Standard"
    assert "view transform set to 'Standard'" in capsys.readouterr().out


def test_apply_each_gives_every_object_its_own_style(bpy_module, cube):
    from charcoal.charcoal_addon import api
    from charcoal.node_groups import PRESETS

    bpy = bpy_module
    bpy.ops.mesh.primitive_uv_sphere_add(location=(3, 0, 0))
    ball = bpy.context.active_object
    first, second = api.apply_each([cube, ball], preset="smudged")
    api.configure(second, smudge=0.0)
    assert first != second
    assert api.settings_of(first).smudge == PRESETS["smudged"].smudge > 0.0 and api.settings_of(second).smudge == 0.0


def run_cli(*args, env_dir):
    import os

    env = dict(os.environ, BLENDER_USER_RESOURCES=str(env_dir))
    return subprocess.run([sys.executable, "-m", "charcoal.charcoal_addon.batch.cli", *args], capture_output=True,
                          text=True, timeout=600, env=env)


def test_cli_renders_the_default_scene(tmp_path):
    out = tmp_path / "drawing.png"
    result = run_cli("render", "-o", str(out), "--resolution", "96x72", "--samples", "1", "--light", "sun",
                     "--smudge", "0.5", env_dir=tmp_path)
    assert result.returncode == 0, result.stderr[-2000:]
    from PIL import Image

    image = Image.open(out).convert("L")
    assert image.size == (96, 72)
    import numpy as np

    values = np.asarray(image)
    assert values.min() < 80 and values.max() >= 240  # a dark drawing on (off-)white paper


@pytest.mark.parametrize(
    "args, words",
    [
        (["render", "missing.obj"], "not found"),
        (["render", "--gamma", "0"], "gamma"),
        (["render", "--light", "moon"], "invalid choice"),
        (["render", "--resolution", "big"], "resolution"),
        (["render", "EMPTY"], "no mesh"),
        (["render", "WRONG"], "unsupported mesh format"),
    ],
)
def test_cli_bad_input_is_one_line(tmp_path, args, words):
    (tmp_path / "empty.obj").write_text("o nothing\n")
    (tmp_path / "model.fbx").write_text("")
    args = [str(tmp_path / "empty.obj") if a == "EMPTY" else str(tmp_path / "model.fbx") if a == "WRONG" else a
            for a in args]
    result = run_cli(*args, "-o", str(tmp_path / "x.png"), env_dir=tmp_path)
    assert result.returncode == 2
    errors = [l for l in result.stderr.splitlines() if l.startswith("charcoal:")]
    assert len(errors) == 1 and words in errors[0], result.stderr[-1500:]
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "x.png").exists()


def test_configure_to_uv_space_falls_back_like_apply(bpy_module, cube, capsys):
    from charcoal.charcoal_addon import api

    mat = api.apply([cube])
    while cube.data.uv_layers:
        cube.data.uv_layers.remove(cube.data.uv_layers[0])
    assert api.configure(mat, grain_space="uv").grain_space == "object"
    assert "falls back" in capsys.readouterr().err
