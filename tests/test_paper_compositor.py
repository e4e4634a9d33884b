"""The paper on the frame (compositor): range, screen-fixed pattern, pixel scale, graph surgery."""

import numpy as np
import pytest

from charcoal.textures import PAPER_COLOURS
from scenes import render, sphere_scene

pytestmark = pytest.mark.blender

SIZE, ORTHO = 96, 3.0


@pytest.fixture
def drawing(bpy_module):
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=64, rings=32)
    api.apply([sphere], preset="smudged")
    return scene, sphere


def background_mask(size, ortho, centre_px=(0.0, 0.0), radius=1.0, margin=3):
    """Pixels at least `margin` pixels outside a sphere of `radius` drawn at `centre_px`."""
    pixel = ortho / size
    c = np.arange(size) + 0.5 - size / 2
    dx, dy = c[None, :] - centre_px[0], c[:, None] - centre_px[1]
    return np.hypot(dx, dy) * pixel > radius + margin * pixel


def test_white_background_becomes_paper_within_its_depth(drawing, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import UNEVEN_LIGHT, UNEVEN_RELIEF

    scene, _ = drawing
    plain = render(tmp_path, "plain", scene)
    # The sheet alone (the contour and the construction lines have their own tests).
    api.add_paper(scene, depth=0.25, edges=False, construction=0.0)
    papered = render(tmp_path, "papered", scene)
    background = background_mask(SIZE, ORTHO)
    assert plain[background].min() == 1.0 and plain[background].max() == 1.0  # flat white
    values = papered[background]
    assert values.std() > 0.02  # no longer flat
    white = min(PAPER_COLOURS["white"])  # the sheet is off-white
    # The sheet is uneven: its relief strays from the depth by UNEVEN_RELIEF, its light by UNEVEN_LIGHT.
    deepest = 0.25 * (1.0 + UNEVEN_RELIEF)
    assert values.min() >= white * (1.0 - deepest) * (1.0 - UNEVEN_LIGHT) - 0.5 / 255 and values.max() <= 1.0
    assert np.median(values) > 1.0 - 0.25 / 2  # compressed near white


def test_paper_stays_fixed_on_the_frame_when_the_model_moves_or_the_camera_zooms(drawing, tmp_path):
    import bpy

    from charcoal.charcoal_addon import api

    scene, sphere = drawing
    api.add_paper(scene, edges=False, construction=0.0)  # the sheet alone: a contour and the lines move with the model
    first = render(tmp_path, "first", scene)
    shift = 8  # pixels
    sphere.location.x += shift * ORTHO / SIZE
    bpy.context.view_layer.update()
    moved = render(tmp_path, "moved", scene)
    scene.camera.data.ortho_scale = ORTHO * 0.8  # zoom in
    zoomed = render(tmp_path, "zoomed", scene)
    free = (background_mask(SIZE, ORTHO) & background_mask(SIZE, ORTHO, centre_px=(shift, 0))
            & background_mask(SIZE, ORTHO * 0.8, centre_px=(shift / 0.8, 0)))
    assert free.sum() > 1000
    assert np.array_equal(first[free], moved[free])
    assert np.array_equal(first[free], zoomed[free])


def _lag_of_peak(image, lo=8):
    """Lag (pixels) of the highest autocorrelation peak past `lo`, along rows."""
    centred = image - image.mean()
    spectrum = np.fft.rfft(centred, axis=1)
    acf = np.fft.irfft(spectrum * spectrum.conj(), n=image.shape[1], axis=1).mean(axis=0)
    return lo + int(np.argmax(acf[lo : image.shape[1] // 2 + 1]))


def test_paper_has_a_fixed_pixel_scale_at_any_resolution(bpy_module, tmp_path):
    import bpy

    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(128, ORTHO)
    bpy.data.objects.remove(sphere)  # an empty sheet
    api.add_paper(scene, tile=40, coarseness=1.5)  # a small tile: the period is visible
    lags = []
    for size in (128, 200):
        scene.render.resolution_x = scene.render.resolution_y = size
        lags.append(_lag_of_peak(render(tmp_path, f"sheet{size}", scene)))
    assert lags == [40, 40]


def test_strength_zero_is_bit_identical_to_no_paper(drawing, tmp_path):
    from charcoal.charcoal_addon import api

    scene, _ = drawing
    plain = render(tmp_path, "plain", scene)
    api.add_paper(scene, strength=0.0)
    zero = render(tmp_path, "zero", scene)
    assert np.array_equal(plain, zero)
    api.add_paper(scene, strength=1.0)
    assert not np.array_equal(plain, render(tmp_path, "full", scene))


def _links(tree):
    return sorted((l.from_node.name, l.from_socket.identifier, l.to_node.name, l.to_socket.identifier)
                  for l in tree.links)


def _user_graph(bpy, scene):
    """A compositor the user made: Render Layers -> their own node -> the output."""
    from charcoal.charcoal_addon.engine import compat

    tree = compat.compositor_tree(scene)
    output = compat.compositor_output(tree)
    layers = next(n for n in tree.nodes if n.bl_idname == "CompositorNodeRLayers")
    mine = tree.nodes.new("CompositorNodeRGBToBW")
    mine.name = "User Grey"
    extra = tree.nodes.new("CompositorNodeInvert")
    extra.name = "User Spare"
    tree.links.new(layers.outputs["Image"], mine.inputs["Image"])
    tree.links.new(mine.outputs["Val"], output.inputs["Image"])
    return tree


def test_users_compositor_survives_add_and_remove(drawing, tmp_path):
    import bpy

    from charcoal.charcoal_addon import api

    scene, _ = drawing
    tree = _user_graph(bpy, scene)
    nodes_before, links_before = sorted(n.name for n in tree.nodes), _links(tree)
    api.add_paper(scene)
    assert {"User Grey", "User Spare", "Charcoal Paper"} <= {n.name for n in tree.nodes}
    paper = tree.nodes["Charcoal Paper"]
    assert paper.inputs["Image"].links[0].from_node.name == "User Grey"
    once = (sorted(n.name for n in tree.nodes), _links(tree))
    api.add_paper(scene, strength=0.5)  # again: changes the value, adds nothing
    assert (sorted(n.name for n in tree.nodes), _links(tree)) == once
    assert tree.nodes["Charcoal Paper"].inputs["Strength"].default_value == pytest.approx(0.5)
    assert api.remove_paper(scene) is True
    assert sorted(n.name for n in tree.nodes) == nodes_before
    assert _links(tree) == links_before
    assert api.remove_paper(scene) is False


def test_paper_settings_are_validated(drawing):
    from charcoal.charcoal_addon import api

    scene, _ = drawing
    for changes in ({"strength": 2.0}, {"depth": -1}, {"coarseness": 0}, {"roughness": 1}):
        with pytest.raises(api.CharcoalError):
            api.add_paper(scene, **changes)
    assert api.paper_settings(scene) is None


def test_viewport_compositor_is_switched_on(drawing):
    import bpy

    from charcoal.charcoal_addon import api

    scene, _ = drawing
    api.add_paper(scene)
    spaces = [s for screen in bpy.data.screens for a in screen.areas for s in a.spaces if s.type == "VIEW_3D"]
    assert spaces and all(s.shading.use_compositor != "DISABLED" for s in spaces)


def test_each_file_draws_on_its_own_sheet_and_keeps_it(drawing, tmp_path):
    """No seed given: the file's own, from its name, kept when the paper changes or comes back;
    another file's name gives another sheet (another tooth), a given seed is used as it is."""
    import bpy

    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import paper

    scene, _ = drawing
    unsaved = api.add_paper(scene, edges=False).seed
    assert unsaved == paper.own_seed()
    assert api.add_paper(scene, depth=0.3).seed == unsaved  # a change keeps the sheet
    api.remove_paper(scene)
    assert api.add_paper(scene).seed == unsaved  # the same file, the same sheet
    api.remove_paper(scene)
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp_path / "another drawing.blend"))
    saved = api.add_paper(scene, edges=False)
    assert saved.seed == paper.own_seed() != unsaved
    # The group's tooth is the new sheet's (on 4.2 the tile is loaded, then copied frame-sized).
    assert saved.tooth_spec().name != api.PaperSettings(seed=unsaved).tooth_spec().name
    assert bpy.data.images.get(saved.tooth_spec().name) is not None
    assert api.add_paper(scene, seed=5).seed == 5


def _block_stats(image, block):
    """(standard deviation, mean) of each block x block square."""
    h, w = (s - s % block for s in image.shape)
    blocks = image[:h, :w].reshape(h // block, block, w // block, block).swapaxes(1, 2).reshape(-1, block * block)
    return blocks.std(axis=1), blocks.mean(axis=1)


def test_the_sheet_is_uneven_as_paper_is(bpy_module, tmp_path):
    """No sheet is even: over an empty sheet the relief shows more in some parts than in others
    and the paper is a little lighter in some, slowly (not from one pixel to the next)."""
    import bpy

    from charcoal.charcoal_addon import api
    from charcoal.node_groups.sheet_compositor import UNEVEN_LIGHT

    scene, sphere = sphere_scene(256, ORTHO)
    bpy.data.objects.remove(sphere)
    api.add_paper(scene, tile=256, edges=False)  # at 256 texels the unevenness is about 100 px across
    sheet = render(tmp_path, "sheet", scene)
    relief, light = _block_stats(sheet, 32)
    # An even sheet's blocks differ by their few bumps only (about 1.2x); this one's by 2x or more.
    assert relief.max() / relief.min() > 2.0, relief
    assert 0.004 < light.max() - light.min() < UNEVEN_LIGHT + 0.05
