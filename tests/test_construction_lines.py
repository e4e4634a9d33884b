"""Construction lines in Blender: drawn round each figure, laid on the tooth, following the camera."""

import numpy as np
import pytest

from scenes import render, sphere_scene

pytestmark = pytest.mark.blender

SIZE, ORTHO = 128, 4.0


def _lines_image(bpy):
    from charcoal.charcoal_addon.engine.construction import IMAGE_NAME

    image = bpy.data.images.get(IMAGE_NAME)
    assert image is not None
    width, height = image.size
    pixels = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    return pixels.reshape(height, width, 4)[::-1, :, 0]  # row 0 at the top, as renders read


def _figure_scene(bpy):
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=48, rings=24)
    api.apply([sphere], preset="lightly_shaded")
    return scene, sphere


def test_lines_are_drawn_round_the_figure_and_laid_on_the_paper(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from scenes import sphere_normal_dot_view

    scene, sphere = _figure_scene(bpy_module)
    api.add_paper(scene, edges=False, construction=0.0)
    without = render(tmp_path, "without", scene)
    api.add_paper(scene, edges=False, construction=0.6)
    lines = _lines_image(bpy_module)
    assert lines.shape == (SIZE, SIZE)
    drawn = render(tmp_path, "with", scene)
    # The sphere (radius 1 in a 4-unit frame): the lines are its envelope, outside it and all
    # round it (their run past the corners: tests/test_construction.py).
    _, radius = sphere_normal_dot_view(SIZE, ORTHO)  # each pixel's distance from the middle, in radii
    marked = lines > 0.3
    assert marked.sum() > 100
    assert marked[radius < 0.95].mean() < 0.02
    assert 1.05 < radius[lines > 0.05].max() < 2.0
    ys, xs = np.nonzero(marked)
    for right in (xs > SIZE / 2, xs < SIZE / 2):
        for below in (ys > SIZE / 2, ys < SIZE / 2):
            assert (right & below).sum() > 5
    # On the paper: darker where the lines are, by about their weight, and broken by the tooth.
    darkening = without - drawn
    assert darkening[marked].mean() > 0.15
    assert darkening[marked].std() > 0.05
    assert np.abs(darkening[lines == 0.0]).max() < 2.5 / 255  # nothing else changed


def test_the_lines_follow_the_figure_as_it_moves(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    scene, sphere = _figure_scene(bpy_module)
    api.add_paper(scene, edges=False)
    sphere.location = (0.0, 0.0, 0.0)
    sphere.keyframe_insert("location", frame=1)
    sphere.location = (0.8, 0.0, 0.0)
    sphere.keyframe_insert("location", frame=10)
    scene.frame_set(1)
    first = _lines_image(bpy_module)
    scene.frame_set(10)  # frame_change_post redraws them
    moved = _lines_image(bpy_module)
    columns = lambda lines: np.nonzero((lines > 0.3).any(axis=0))[0]  # noqa: E731
    shift = columns(moved).mean() - columns(first).mean()
    assert shift == pytest.approx(0.8 * SIZE / ORTHO, abs=6.0)  # the same lines, 26 px to the right
    scene.frame_set(1)
    assert np.array_equal(_lines_image(bpy_module), first)  # and back: the same lines again
    # A render of the frame draws the lines of that frame (render_pre), whatever was drawn last.
    scene.frame_set(10)
    assert np.array_equal(_lines_image(bpy_module), moved)


def test_a_saved_file_keeps_its_lines(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.construction import IMAGE_NAME

    scene, _ = _figure_scene(bpy_module)
    api.add_paper(scene)
    lines = _lines_image(bpy_module)
    path = tmp_path / "drawing.blend"
    bpy_module.ops.wm.save_as_mainfile(filepath=str(path))
    bpy_module.ops.wm.open_mainfile(filepath=str(path))
    image = bpy_module.data.images.get(IMAGE_NAME)
    assert image is not None and image.packed_file is not None  # a worker without the add-on has them
    assert np.abs(_lines_image(bpy_module) - lines).max() <= 1.0 / 255


def test_taking_the_paper_off_takes_the_lines_and_their_handlers(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import construction, originals, paper

    scene, _ = _figure_scene(bpy_module)
    api.add_paper(scene)
    assert paper._after_update in bpy_module.app.handlers.depsgraph_update_post
    api.remove_paper(scene)
    for kind, handler in paper.HANDLERS:
        assert handler not in getattr(bpy_module.app.handlers, kind)
    originals.purge()
    assert bpy_module.data.images.get(construction.IMAGE_NAME) is None


def test_a_bad_weight_is_one_line_and_changes_nothing(bpy_module):
    from charcoal.charcoal_addon import api

    scene, _ = _figure_scene(bpy_module)
    api.add_paper(scene)
    with pytest.raises(api.CharcoalError, match="construction must be in"):
        api.add_paper(scene, construction=1.5)
    assert api.paper_settings(scene).construction == pytest.approx(0.35)


def test_a_render_draws_the_lines_of_its_own_camera(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    scene, _ = _figure_scene(bpy_module)
    api.add_paper(scene, edges=False, construction=0.6)
    before = _lines_image(bpy_module)
    scene.camera.location.x += 1.0  # moved by a script: no frame change, no viewport
    drawn = render(tmp_path, "moved", scene)
    after = _lines_image(bpy_module)
    assert not np.array_equal(before, after)
    columns = np.nonzero((after > 0.3).any(axis=0))[0]
    assert columns.mean() < SIZE / 2 - 10  # the sphere is now left of the frame's middle
    assert (drawn[after > 0.3] < 0.9).mean() > 0.5


def test_lines_are_faint_where_they_cross_a_figure(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.construction import IMAGE_NAME
    from charcoal.node_groups.sheet_compositor import ON_FIGURE
    from scenes import sphere_normal_dot_view

    scene, _ = _figure_scene(bpy_module)
    api.add_paper(scene, construction=0.0)
    without = render(tmp_path, "without", scene)
    api.add_paper(scene, construction=0.6)
    # A band of line across the sphere and the paper beside it (nothing moves, so a render
    # does not redraw the image).
    image = bpy_module.data.images[IMAGE_NAME]
    band = np.zeros((SIZE, SIZE, 4), dtype=np.float32)
    band[..., 3] = 1.0
    band[:, 60:68, :3] = 1.0
    image.pixels.foreach_set(band.ravel())
    image.update()
    drawn = render(tmp_path, "band", scene)
    _, radius = sphere_normal_dot_view(SIZE, ORTHO)
    in_band = np.zeros((SIZE, SIZE), dtype=bool)
    in_band[:, 61:67] = True
    relative = 1.0 - drawn / np.maximum(without, 1e-3)  # the line's share of what was there
    on, off = relative[in_band & (radius < 0.9)].mean(), relative[in_band & (radius > 1.2)].mean()
    assert off > 0.4
    assert on / off == pytest.approx(ON_FIGURE, abs=0.12)


def test_each_scene_renders_its_own_lines(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    first, sphere = _figure_scene(bpy_module)
    api.add_paper(first, edges=False)
    bpy_module.ops.scene.new(type="FULL_COPY")  # the second scene: its own sphere and camera
    second = bpy_module.context.scene
    next(o for o in second.objects if o.type == "MESH").location.x += 0.8
    bpy_module.context.view_layer.update()
    api.add_paper(second, edges=False)
    # One image for the file (the paper's group is one): each render draws its scene's lines
    # into it, and nothing else (the viewport's scene is the second) redraws it before the
    # frame is composited.
    composited = {}

    def after_render(scene, *_):
        composited[scene.name] = _lines_image(bpy_module)

    bpy_module.app.handlers.render_post.append(after_render)
    try:
        for scene in (first, second, first):
            render(tmp_path, scene.name, scene)
            assert np.array_equal(composited[scene.name], _lines_drawn_for(bpy_module, scene))
    finally:
        bpy_module.app.handlers.render_post.remove(after_render)
    assert not np.array_equal(composited[first.name], composited[second.name])


def _lines_drawn_for(bpy, scene):
    """The scene's lines drawn afresh, then the image put back as it was."""
    from charcoal.charcoal_addon.engine import construction, paper

    image = bpy.data.images[construction.IMAGE_NAME]
    kept = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(kept)
    construction.draw(scene, paper.read_settings(scene), paper.paper_node(scene), force=True)
    lines = _lines_image(bpy)
    image.pixels.foreach_set(kept)
    return lines


def test_an_image_of_the_users_with_the_same_name_is_left_alone(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import construction

    scene, _ = _figure_scene(bpy_module)
    theirs = bpy_module.data.images.new(construction.IMAGE_NAME, 8, 8)
    theirs.pixels.foreach_set(np.full(8 * 8 * 4, 0.25, dtype=np.float32))
    api.add_paper(scene)
    ours = construction.lines_image()
    assert ours is not None and ours != theirs and tuple(ours.size) == (SIZE, SIZE)
    assert tuple(theirs.size) == (8, 8) and theirs.pixels[0] == pytest.approx(0.25, abs=1.0 / 255)  # (8 bits)


def test_editing_a_mesh_waits_for_object_mode(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import construction

    scene, sphere = _figure_scene(bpy_module)
    api.add_paper(scene, edges=False)
    before = construction._drawn["state"]
    bpy_module.context.view_layer.objects.active = sphere
    bpy_module.ops.object.mode_set(mode="EDIT")
    bpy_module.ops.transform.translate(value=(0.5, 0.0, 0.0))  # the whole mesh, in edit mode
    bpy_module.context.view_layer.update()
    assert construction._drawn["state"] == before  # no hull sampled while editing
    bpy_module.ops.object.mode_set(mode="OBJECT")
    bpy_module.context.view_layer.update()
    assert construction._drawn["state"] != before  # back in object mode, the lines follow
