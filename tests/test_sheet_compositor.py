"""The sheet on the frame: charcoal caught by the tooth, toned paper, chalk, the AOVs."""

import numpy as np
import pytest

from scenes import render, sphere_scene, sun_rotation_towards

pytestmark = pytest.mark.blender

SIZE, ORTHO = 128, 3.0


def _lit_sphere(bpy, size=SIZE):
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(size, ORTHO, segments=64, rings=32)
    bpy.ops.object.light_add(type="SUN")
    sun = bpy.context.active_object
    sun.rotation_euler = sun_rotation_towards((-1.0, 1.0, 1.2))
    api.apply([sphere], preset="lightly_shaded", light="sun", sun=sun.name)
    return scene, sphere


def tooth_on_frame(settings, width, height):
    """The tooth tile where the compositor puts it: centred on the frame, row 0 at the top."""
    return tile_on_frame(settings.tooth_spec().generate(), width, height)


def tile_on_frame(tile, width, height):
    """A tile where the compositor puts it: centred on the frame, row 0 at the top."""
    th, tw = tile.shape[:2]
    rows = (np.arange(height) - height // 2 + th // 2) % th
    cols = (np.arange(width) - width // 2 + tw // 2) % tw
    return tile[rows[:, None], cols[None, :]][::-1]


def test_charcoal_is_caught_by_the_tooth_in_the_mid_tones(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    scene, sphere = _lit_sphere(bpy_module)
    # The tooth on the mid tones: without the deep press, which takes the core shadow below 0.3.
    api.configure(sphere.active_material, deep_press=0.0)
    plain = render(tmp_path, "plain", scene)
    settings = api.add_paper(scene)
    papered = render(tmp_path, "papered", scene)
    mid = (plain > 0.3) & (plain < 0.7)
    assert mid.sum() > 1000
    change = papered - plain
    assert change[mid].std() >= 0.06
    height = tooth_on_frame(settings, SIZE, SIZE)
    # Peaks of the tooth take the charcoal: the higher the tooth, the darker the change.
    assert np.corrcoef(change[mid], -height[mid])[0, 1] >= 0.3
    assert abs(change[mid].mean()) < 0.08  # the drawing's tones survive
    api.add_paper(scene, tooth=0.0)
    assert render(tmp_path, "plain_tooth", scene)[mid].std() < papered[mid].std()


def test_toned_paper_keeps_its_colour_where_nothing_is_drawn(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import UNEVEN_LIGHT
    from charcoal.textures import PAPER_COLOURS

    scene, sphere = sphere_scene(64, ORTHO)
    bpy_module.data.objects.remove(sphere)
    scene.view_settings.view_transform = "Standard"  # as api.apply sets it: display values
    api.add_paper(scene, colour="blue_grey", depth=0.0)
    path = api.render(tmp_path / "toned.png", scene=scene, samples=1)
    image = bpy_module.data.images.load(str(path))
    pixels = np.empty(64 * 64 * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    rgb = pixels.reshape(-1, 4)[:, :3]
    colour = np.array(PAPER_COLOURS["blue_grey"])
    # The sheet's colour where it is lightest, and no darker than its unevenness elsewhere.
    assert np.abs(np.percentile(rgb, 99.5, axis=0) - colour).max() <= 1.0 / 255
    assert (rgb >= colour * (1.0 - UNEVEN_LIGHT) - 1.0 / 255).all() and (rgb <= colour + 1.0 / 255).all()


def test_charcoal_on_toned_paper_is_black_not_the_papers_hue(bpy_module, tmp_path):
    # A dark grey figure on tan paper: the paper's hue fades under it (multiplied through, the
    # darks came out "brown sepia"), yet it is as dark as the paper's luminance times its tone.
    from charcoal.charcoal_addon import api
    from charcoal.textures import PAPER_COLOURS

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=64, rings=32)
    scene.view_settings.view_transform = "Standard"
    sphere.data.materials.append(_chalk_material(bpy_module, 0.0))  # grey Emission, no chalk
    api.add_paper(scene, colour="tan", depth=0.0, tooth=0.0, edges=False)
    path = api.render(tmp_path / "tan.png", scene=scene, samples=1)
    image = bpy_module.data.images.load(str(path))
    pixels = np.empty(SIZE * SIZE * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    rgb = pixels.reshape(SIZE, SIZE, 4)[::-1, :, :3]
    centre = np.hypot(*np.meshgrid(np.arange(SIZE) - SIZE / 2 + 0.5, np.arange(SIZE) - SIZE / 2 + 0.5)) < SIZE / 4
    corner = rgb[:6, :6].reshape(-1, 3).mean(axis=0)
    paper_hue = corner.max() - corner.min()
    assert np.abs(corner - np.array(PAPER_COLOURS["tan"])).max() <= 0.02
    dark = rgb[centre]
    # Its hue relative to its lightness: half the paper's under this half-dark grey (multiplied
    # through: more than the paper's).
    assert (dark.max(axis=1) - dark.min(axis=1)).mean() / dark.mean() < 0.65 * paper_hue / corner.mean()
    assert dark.mean() < 0.55 * corner.mean()  # as dark as the grey (0.48 display) times the sheet


def _chalk_material(bpy, value):
    """A tiny hand-made material: grey Emission, and the charcoal_chalk AOV at `value`."""
    from charcoal.charcoal_addon.engine import compat

    material = bpy.data.materials.new(f"chalk {value}")
    compat.ensure_material_nodes(material)
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (0.2, 0.2, 0.2, 1.0)
    links.new(emission.outputs[0], nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    aov = nodes.new("ShaderNodeOutputAOV")
    aov.aov_name = "charcoal_chalk"
    aov.inputs["Value"].default_value = value
    return material


def test_white_chalk_on_toned_paper_is_caught_by_the_peaks(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=64, rings=32)
    scene.view_settings.view_transform = "Standard"
    sphere.data.materials.append(_chalk_material(bpy_module, 0.0))
    settings = api.add_paper(scene, colour="grey")
    assert "charcoal_chalk" in [a.name for a in bpy_module.context.view_layer.aovs]
    without = render(tmp_path, "no_chalk", scene)
    sphere.data.materials[0] = _chalk_material(bpy_module, 0.4)
    chalked = render(tmp_path, "chalk", scene)
    inside = np.hypot(*np.meshgrid(np.arange(SIZE) - SIZE / 2 + 0.5, np.arange(SIZE) - SIZE / 2 + 0.5)) < SIZE / 4
    outside = np.hypot(*np.meshgrid(np.arange(SIZE) - SIZE / 2 + 0.5, np.arange(SIZE) - SIZE / 2 + 0.5)) > SIZE / 2.5
    lighter = chalked - without
    assert lighter[inside].mean() > 0.15
    assert np.corrcoef(lighter[inside], tooth_on_frame(settings, SIZE, SIZE)[inside])[0, 1] >= 0.3
    assert np.array_equal(chalked[outside], without[outside])  # no chalk on the background


def test_aovs_are_registered_once(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import sheet

    scene, _ = sphere_scene(32, ORTHO, segments=16, rings=8)
    aovs = bpy_module.context.view_layer.aovs

    def names():
        return sorted(a.name for a in aovs)

    # Each pass costs render time: only those the sheet reads, once each, with their types.
    api.add_paper(scene, edges=False)
    assert names() == []
    api.add_paper(scene, edges=True)
    api.add_paper(scene, paper_type="rough")
    assert names() == ["charcoal_contour", "charcoal_shade"]
    api.add_paper(scene, colour="grey")  # toned: chalk
    assert names() == ["charcoal_chalk", "charcoal_contour", "charcoal_shade"]
    api.add_paper(scene, passes=True)  # for a compositor: every stage
    assert names() == sorted(sheet.AOV_TYPES)
    assert {a.name: a.type for a in aovs} == sheet.AOV_TYPES
    assert sheet.AOV_TYPES["charcoal_contour"] == "COLOR"


@pytest.mark.parametrize("changes", [{"paper_type": "canvas"}, {"colour": "red"}, {"tooth": 1.5}, {"depth": "x"}])
def test_sheet_settings_are_validated(bpy_module, changes):
    from charcoal.charcoal_addon import api

    scene, _ = sphere_scene(32, ORTHO, segments=16, rings=8)
    with pytest.raises(api.CharcoalError) as error:
        api.add_paper(scene, **changes)
    assert "\n" not in str(error.value) and next(iter(changes)) in str(error.value)
    assert api.paper_settings(scene) is None


def test_lost_and_found_contour(bpy_module, tmp_path):
    """A sphere lit from -x: the contour is drawn on the dark side, faint and broken on the lit
    (at a weight of 0.75, heavier than the default, so the lit side's share is measurable)."""
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=64, rings=32)
    bpy_module.ops.object.light_add(type="SUN")
    sun = bpy_module.context.active_object
    sun.rotation_euler = sun_rotation_towards((-1.0, 0.0, 0.35))
    api.apply([sphere], preset="lightly_shaded", light="sun", sun=sun.name)
    api.add_paper(scene, edges=False)
    without = render(tmp_path, "no_edges", scene)
    api.add_paper(scene, edges=True, edge_weight=0.75)
    assert not scene.view_layers[0].use_pass_normal  # the material's contour pass is enough
    drawn = render(tmp_path, "edges", scene)
    line = without - drawn  # how much the contour darkened each pixel
    # Just outside the silhouette (r = 1 .. 1 + 3 px), where the plain drawing is bare paper.
    c = (np.arange(SIZE) + 0.5 - SIZE / 2) * ORTHO / SIZE
    x, y = np.meshgrid(c, -c)
    ring = (np.hypot(x, y) > 1.0 + 0.5 * ORTHO / SIZE) & (np.hypot(x, y) < 1.0 + 3 * ORTHO / SIZE)
    lit, dark = ring & (x < -0.7), ring & (x > 0.7)
    assert dark.sum() > 50 and lit.sum() > 50
    assert line[dark].mean() > 0.15  # found: drawn on the shadow side
    assert 0.0 < line[lit].mean() <= line[dark].mean() / 3  # lost: faint, not gone
    assert (line[lit] < 0.02).mean() > 0.2  # and broken
    # lit_line sets the lit side's weight as a share of the shadow side's: half of it, then none.
    api.add_paper(scene, edges=True, edge_weight=0.75, lit_line=0.25)
    fainter = without - render(tmp_path, "lit_quarter", scene)
    assert 0.3 < fainter[lit].mean() / line[lit].mean() < 0.7
    assert fainter[dark].mean() == pytest.approx(line[dark].mean(), rel=0.1)  # the shadow side's as it was
    api.add_paper(scene, edges=True, edge_weight=0.75, lit_line=0.0)
    assert (without - render(tmp_path, "lit_none", scene))[lit].mean() < 0.1 * line[lit].mean()
    api.add_paper(scene, edges=False)
    assert np.array_equal(render(tmp_path, "off_again", scene), without)


def test_edges_on_and_off_keep_the_users_graph(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import compat

    scene, _ = sphere_scene(32, ORTHO, segments=16, rings=8)
    tree = compat.compositor_tree(scene)
    output = compat.compositor_output(tree)
    api.add_paper(scene, edges=False)
    paper = tree.nodes["Charcoal Paper"]
    assert "Contour Geometry" not in paper.inputs  # no contour nodes, no cost, without edges
    for edges in (True, False, True):
        api.add_paper(scene, edges=edges)  # the group is rebuilt: its links must survive
        paper = tree.nodes["Charcoal Paper"]
        assert output.inputs["Image"].links[0].from_node == paper
        assert paper.inputs["Image"].links[0].from_node.bl_idname == "CompositorNodeRLayers"
        assert not paper.inputs["Chalk"].is_linked  # white paper: no chalk pass to read
        for name in ("Contour Geometry", "Shade"):
            assert (name in paper.inputs and paper.inputs[name].is_linked) == edges


def test_a_frame_larger_than_the_tile_is_not_cropped_or_repeated(bpy_module, tmp_path):
    """The tiles repeat over the frame; the frame itself must not be cut to a tile's size
    (5.x computes a node over its first input's domain)."""
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(64, ORTHO, segments=32, rings=16)
    scene.render.resolution_x = 192  # three tiles of 64 wide
    scene.camera.data.ortho_scale = ORTHO * 3
    sphere.location.x = 2.7  # in the right third of the frame (columns 134-176)
    bpy_module.context.view_layer.update()
    api.apply([sphere], preset="smudged", light="headlight")
    plain = render(tmp_path, "plain", scene)
    api.add_paper(scene, tile=64, coarseness=1.0)
    papered = render(tmp_path, "papered", scene)
    dark_plain, dark_papered = plain < 0.5, papered < 0.5
    assert dark_plain[:, 128:].sum() > 100 and dark_plain[:, :128].sum() == 0  # (headlight: a dark rim)
    assert dark_papered[:, 128:].sum() > 0.5 * dark_plain[:, 128:].sum()  # the figure is still there
    assert dark_papered[:, :120].sum() < 5  # and nowhere else: no repeated copy


def test_the_shadow_sides_contour_is_lost_in_stretches(bpy_module, tmp_path):
    """Not a closed outline of one weight: along the shadow side the line is drawn over most of
    its length and left out over stretches (viewers: "a perfect closed contour"). Nine balls,
    so the outline crosses many stretches of the slow noise."""
    from charcoal.charcoal_addon import api

    size, ortho, step = 384, 9.0, 3.0  # balls of radius 1, 3 units apart: ~43 px radius
    scene, sphere = sphere_scene(size, ortho, segments=64, rings=32)
    centres = [(dx * step, dy * step) for dy in (-1, 0, 1) for dx in (-1, 0, 1)]
    balls = [sphere]
    for _ in centres[1:]:
        ball = sphere.copy()
        scene.collection.objects.link(ball)
        balls.append(ball)
    for ball, (cx, cy) in zip(balls, centres):
        ball.location = (cx, cy, 0.0)
    bpy_module.ops.object.light_add(type="SUN")
    sun = bpy_module.context.active_object
    sun.rotation_euler = sun_rotation_towards((-1.0, 0.0, 0.35))
    bpy_module.context.view_layer.update()
    api.apply(balls, preset="lightly_shaded", light="sun", sun=sun.name)
    api.add_paper(scene, edges=False, construction=0.0)  # the contour alone: the lines darken the ring as well
    without = render(tmp_path, "no_edges", scene)
    api.add_paper(scene, edges=True, edge_weight=0.75)
    line = without - render(tmp_path, "edges", scene)
    c = (np.arange(size) + 0.5 - size / 2) * ortho / size
    x, y = np.meshgrid(c, -c)
    arcs = []
    for cx, cy in centres:
        r, angle = np.hypot(x - cx, y - cy), np.degrees(np.arctan2(y - cy, x - cx))
        ring = (r > 1.0 + 0.5 * ortho / size) & (r < 1.0 + 2.5 * ortho / size)
        # The shadow side (-60 .. 60 degrees about +x) in 6-degree arcs of the outline (~4 px).
        arcs += [line[ring & (angle >= a) & (angle < a + 6)].mean() for a in range(-60, 60, 6)]
    arcs = np.array(arcs)
    assert (arcs > 0.1).mean() >= 0.5, arcs.round(2)  # found over most of it
    assert (arcs < 0.04).mean() >= 0.1, arcs.round(2)  # and lost for stretches


def test_light_passages_are_touched_by_the_tooth_not_peppered(bpy_module, tmp_path):
    """A light passage keeps its tone on the tooth but is not broken into dark specks: the tooth
    takes less of a light passage (its deposit would put near-black dots on the highest peaks,
    the "salt-and-pepper noise" viewers named in every round), while the mid tones keep theirs."""
    from charcoal.charcoal_addon import api

    # Larger than the other tests' frames: the rub is laid in strokes, so few of a small
    # sphere's pixels are light grey (121 of 128 x 128 between 0.8 and 0.97).
    scene, _ = _lit_sphere(bpy_module, size=192)
    plain = render(tmp_path, "plain", scene)
    api.add_paper(scene, depth=0.0, edges=False)  # the tooth alone: no relief, no contour
    papered = render(tmp_path, "papered", scene)
    light = (plain > 0.8) & (plain < 0.97)
    assert light.sum() > 200
    change = plain - papered  # the darkening by the tooth
    # Darkened by more than 0.15: 10.5% of the light passage's pixels with the tooth's full share,
    # 2.8% touched lightly.
    assert (change[light] > 0.15).mean() <= 0.05
    assert abs(change[light].mean()) < 0.06  # the tone survives (the off-white sheet: about 0.04)


def test_a_line_over_the_heaviest_charcoal_stays_matte(bpy_module, tmp_path):
    """Matte darks: where the contour crosses the darkest shadow the sheet is compressed towards
    MATTE_FLOOR, not taken to black; its texture and the line beside lighter tones are kept."""
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import MATTE_KNEE

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=64, rings=32)
    bpy_module.ops.object.light_add(type="SUN")
    sun = bpy_module.context.active_object
    sun.rotation_euler = sun_rotation_towards((-1.0, 0.0, 0.35))
    api.apply([sphere], preset="smudged", light="sun", sun=sun.name, darkest=0.05)
    api.add_paper(scene, edges=False, construction=0.0)
    without = render(tmp_path, "no_edges", scene)
    api.add_paper(scene, edges=True, construction=0.0)
    drawn = render(tmp_path, "edges", scene)
    c = (np.arange(SIZE) + 0.5 - SIZE / 2) * ORTHO / SIZE
    x, y = np.meshgrid(c, -c)
    figure = np.hypot(x, y) < 1.0 + 3 * ORTHO / SIZE
    shadow_rim = figure & (np.hypot(x, y) > 1.0 - 4 * ORTHO / SIZE) & (x > 0.7)
    assert shadow_rim.sum() > 50
    # About 0.1 at the darkest (the floor, times the sheet's own light), never black (0.008 without it).
    assert drawn[figure].min() >= 0.09, drawn[figure].min()
    assert np.percentile(without[figure], 1) < MATTE_KNEE  # there is charcoal that dark to compress
    dark = drawn[shadow_rim] < MATTE_KNEE
    assert dark.mean() > 0.3
    assert drawn[shadow_rim][dark].std() > 0.01  # compressed, not clipped flat
    assert (without - drawn)[shadow_rim].mean() > 0.02  # the line still darkens the rim


def _shifted(image, dx, dy):
    """image moved dx pixels right and dy up (as the compositor's Translate), zero where it came in."""
    out = np.zeros_like(image)
    height, width = image.shape
    rows, cols = slice(max(0, -dy), min(height, height - dy)), slice(max(0, dx), min(width, width + dx))
    out[rows, cols] = image[max(0, dy):min(height, height + dy), max(0, -dx):min(width, width - dx)]
    return out


def _handled_lightness(darkness, marks, offsets):
    """What the sheet's `handled` does to a frame's darkness (its docstring), in numpy."""
    from charcoal.node_groups import sheet_compositor as sc

    swipe, dust, eraser = marks[..., 0], marks[..., 1], marks[..., 2]
    trail = darkness.copy()
    for n, (dx, dy) in enumerate(offsets):
        trail = trail + sc.DRAG_DECAY ** (2 ** n) * _shifted(trail, dx, dy)
    weights = (1 - sc.DRAG_DECAY ** (2 ** sc.DRAG_DOUBLINGS)) / (1 - sc.DRAG_DECAY)
    upstream = trail / weights
    carried = np.minimum(1.5 * swipe, 1.0) * np.maximum(upstream - darkness, 0.0)
    dirty = np.minimum(sc.SMEAR_GAIN * upstream, 1.0)
    smear = sc.SWIPE_SMEAR * swipe * (sc.SMEAR_BARE + (1.0 - sc.SMEAR_BARE) * dirty)
    smudge = sc.DUST * dust + smear + sc.SWIPE_CARRY * carried
    smudged = 1.0 - (1.0 - darkness) * (1.0 - smudge)
    return 1.0 - smudged * (1.0 - sc.ERASE * eraser * (1.0 - smudged ** 2)), sc.SWIPE_CARRY * carried


@pytest.mark.parametrize("seed, shows", [(58, "carried"), (106, "erased")])
def test_the_hands_marks_drag_the_darks_along_and_lift_them(bpy_module, tmp_path, seed, shows):
    """Handling marks (textures/handling.py): swipes carry the darks' charcoal along the drag
    (down and to the right), dust and swipes smear the sheet, the eraser lifts. The sheet's
    lightness with them, over its lightness without, is what `handled` says, with the drag the
    way it says and not the other way. Seeds whose tile puts a firm swipe across the sphere's
    dark side and out past its outline (58), and an eraser dab over the dark side (106). On a
    sheet with no tooth (the smear's film even), so that every other part of it is plain."""
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import HANDLING_IMAGE_NODE, MATTE_KNEE, drag_offsets

    scene, _ = _lit_sphere(bpy_module)  # lit from the upper left: the dark side is the lower right
    plain_sheet = dict(tooth=0.0, depth=0.0, edges=False, construction=0.0, seed=seed)
    api.add_paper(scene, strength=0.0, **plain_sheet)
    darkness = 1.0 - render(tmp_path, "frame", scene)  # the frame as it came (strength 0)
    api.add_paper(scene, strength=1.0, handling=0.0, **plain_sheet)
    clean = render(tmp_path, "clean", scene)
    settings = api.add_paper(scene, handling=1.0)
    handled = render(tmp_path, "handled", scene)

    marks = tile_on_frame(settings.image_specs()[HANDLING_IMAGE_NODE].generate(), SIZE, SIZE)
    lightness, carried = _handled_lightness(darkness, marks, drag_offsets())
    flipped, _ = _handled_lightness(darkness, marks, [(-dx, -dy) for dx, dy in drag_offsets()])
    # Above the matte knee every other part of the sheet multiplies both alike.
    kept = (clean > MATTE_KNEE + 0.05) & (lightness > MATTE_KNEE + 0.05)
    measured = handled[kept] / clean[kept]
    expected = lightness[kept] / (1.0 - darkness[kept])
    error = np.abs(measured - expected)
    assert np.mean(error) < 0.01 and np.percentile(error, 99) < 0.05, (np.mean(error), np.percentile(error, 99))
    if shows == "carried":
        dragged = kept & (carried > 0.05) & (darkness < 0.1)  # charcoal carried out onto bare paper
        assert dragged.sum() > 30
        assert (clean - handled)[dragged].mean() > 0.05
        wrong_way = np.abs(measured - flipped[kept] / (1.0 - darkness[kept]))
        assert wrong_way[dragged[kept]].mean() > 3 * error[dragged[kept]].mean()
    else:
        erased = (marks[..., 2] > 0.5) & (darkness > 0.2) & (darkness < 0.8)
        assert erased.sum() > 30
        assert (handled - clean)[erased].mean() > 0.04  # lifted towards the paper (about 0.07)


def test_a_smear_lies_on_the_tooths_peaks(bpy_module, tmp_path):
    """A finger's smear on bare paper is a film on the tooth's peaks (darker where the tooth is
    high), not an even grey; on a sheet with no tooth it is even. Seed 10: swipes over the
    background."""
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import HANDLING_IMAGE_NODE

    scene, _ = _lit_sphere(bpy_module)
    api.add_paper(scene, strength=0.0, depth=0.0, edges=False, construction=0.0, seed=10)
    bare = render(tmp_path, "frame", scene) > 0.98
    results = {}
    for tooth in (0.0, 0.6):
        settings = api.add_paper(scene, strength=1.0, tooth=tooth, depth=0.0, edges=False, construction=0.0, seed=10)
        results[tooth] = 1.0 - render(tmp_path, f"tooth_{tooth}", scene)
    marks = tile_on_frame(settings.image_specs()[HANDLING_IMAGE_NODE].generate(), SIZE, SIZE)
    height = tooth_on_frame(settings, SIZE, SIZE)
    smeared = bare & (marks[..., 0] > 0.3) & (marks[..., 2] < 0.05)
    assert smeared.sum() > 200
    even, on_peaks = results[0.0][smeared], results[0.6][smeared]
    assert even.mean() > 0.03  # the smear is there at all
    # Measured: correlations -0.10 and 0.83, spreads 0.019 and 0.077.
    assert abs(np.corrcoef(even, height[smeared])[0, 1]) < 0.2
    assert np.corrcoef(on_peaks, height[smeared])[0, 1] > 0.4
    assert on_peaks.std() > 2.0 * even.std()
