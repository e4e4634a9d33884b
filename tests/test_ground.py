"""The ground: only the figures' cast and contact shadows, drawn in charcoal; nothing else of it."""

import math

import numpy as np
import pytest

from scenes import half_lag, render, sphere_scene, sun_rotation_towards

pytestmark = pytest.mark.blender

SIZE, ORTHO = 128, 6.0
LIGHT = np.array([-1.0, 0.4, 1.0]) / np.linalg.norm([-1.0, 0.4, 1.0])  # towards the sun


def _ground_points(size=SIZE, ortho=ORTHO):
    """World (x, y) of each pixel's centre for the camera on +Z looking down (row 0 at the top)."""
    c = (np.arange(size) + 0.5 - size / 2) * ortho / size
    return np.meshgrid(c, -c)


def _in_cube_shadow(x, y, z, half=1.0):
    """Whether the ray from (x, y, z) towards the sun meets the cube [-half, half]^3 (slabs)."""
    p = np.stack([x, y, np.full_like(x, z)])
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - p) / LIGHT[:, None, None]
        t2 = (half - p) / LIGHT[:, None, None]
    near = np.minimum(t1, t2).max(axis=0)
    far = np.maximum(t1, t2).min(axis=0)
    return (far >= np.maximum(near, 0.0))


def _shadow_core(x, y):
    """Ground points deep in the cube's cast shadow (that of a cube of 0.8 of its size) and off
    its foot: strokes there are the cast shadow's, not its soft edge's or the contact shadow's."""
    return _in_cube_shadow(x, y, -1.0, half=0.8) & (np.maximum(np.abs(x), np.abs(y)) > 1.3)


def _clear_of_the_shadow(x, y):
    """Ground points out of the cube's cast shadow even with the cube grown by 0.3 each way (so
    off its soft edge and the contact shadow at its foot too)."""
    return ~_in_cube_shadow(x - 0.3 * np.sign(x), y - 0.3 * np.sign(y), -1.0)


def _table_tone_reach(x, y):
    """Where a ground point lies in the open table's tone ellipse (window coordinates): < 1 inside."""
    return np.hypot(x / ORTHO / 0.5, y / ORTHO / 0.6)


def _side_view_scene(bpy, size):
    """The unit sphere seen from the side by a perspective camera, looking along +y a little down
    (so the table's back edge and the wall behind it are in the picture)."""
    scene, sphere = sphere_scene(size, segments=32, rings=16)
    camera = scene.camera
    camera.data.type = "PERSP"
    camera.location = (0.0, -9.0, 2.5)
    camera.rotation_euler = (1.32, 0.0, 0.0)
    bpy.context.view_layer.update()
    return scene, sphere, camera


def _cube_scene(bpy, light="sun", preset="lightly_shaded"):
    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(SIZE, ORTHO, segments=16, rings=8)
    bpy.data.objects.remove(sphere)
    bpy.ops.mesh.primitive_cube_add(size=2.0)
    cube = bpy.context.active_object
    bpy.ops.object.light_add(type="SUN")
    sun = bpy.context.active_object
    sun.rotation_euler = sun_rotation_towards(tuple(LIGHT))
    sun.data.angle = 0.0
    mat = api.apply([cube], preset=preset, light=light, sun=sun.name if light == "sun" else "")
    return scene, cube, sun, mat


def test_the_ground_draws_the_cast_and_contact_shadow_and_nothing_else(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api

    scene, cube, sun, _ = _cube_scene(bpy_module)
    bare = render(tmp_path, "bare", scene, samples=2)
    ground_material = api.add_ground(scene=scene, table_tone=0.0)  # the table's own tone: its test below
    assert api.settings_of(ground_material).light == "shadow"
    assert api.settings_of(ground_material).sun == sun.name
    drawn = render(tmp_path, "ground", scene, samples=2)
    x, y = _ground_points()
    outside = (np.abs(x) > 1.06) | (np.abs(y) > 1.06)  # the cube covers [-1, 1]^2 from above
    shadow = _in_cube_shadow(x, y, -1.0) & outside
    top = (np.abs(x) < 0.97) & (np.abs(y) < 0.97)
    assert np.array_equal(drawn[top], bare[top])  # the figure is not touched
    # Open ground, away from the shadow and the cube's foot: bare paper, like no ground at all.
    far = outside & _clear_of_the_shadow(x, y) & (np.hypot(x, y) > 2.2)
    assert far.sum() > 2000
    assert (np.abs(drawn[far] - bare[far]) <= 2 / 255).mean() >= 0.97
    # The cast shadow (its core, off the cube's foot) is drawn: dark, with strokes in it.
    core = shadow & _shadow_core(x, y)
    assert core.sum() > 200
    assert 1.0 - drawn[core].mean() > 0.25
    # Marks and paper between them, not a flat CG shadow: hatched, with no underlayer greying the
    # gaps (0.27 here; 0.22 with the figure's underlayer, the render's own noise about 0.01).
    assert api.settings_of(ground_material).underlayer == 0.0
    assert drawn[core].std() > 0.2
    # The contact shadow: a band along the foot of the lit side (no cast shadow there).
    foot = (x > -1.2) & (x < -1.04) & (np.abs(y) < 0.6)
    assert not shadow[foot].any()
    assert 1.0 - drawn[foot].mean() > 0.05 + (1.0 - drawn[far].mean())


def test_a_ground_under_the_papers_exact_lookup(bpy_module, tmp_path):
    """Figures drawn with the paper's own lookup (grain mode paper) get a ground too, drawn with
    strokes: the lookup has no bare paper for the open ground, which stays paper; the cast shadow
    is drawn. Asking the ground itself for the paper's lookup is refused, leaving the file as it was."""
    from charcoal.charcoal_addon import api

    scene, cube, sun, _ = _cube_scene(bpy_module)
    api.apply([cube], grain_mode="paper", light="sun", sun=sun.name)
    bare = render(tmp_path, "bare", scene, samples=2)
    before = set(bpy_module.data.objects.keys()), set(bpy_module.data.materials.keys())
    with pytest.raises(api.CharcoalError, match="strokes") as error:
        api.add_ground(scene=scene, grain_mode="paper")
    assert "\n" not in str(error.value)
    assert (set(bpy_module.data.objects.keys()), set(bpy_module.data.materials.keys())) == before
    ground_material = api.add_ground(scene=scene, table_tone=0.0)  # the open table left bare, to compare
    settings = api.settings_of(ground_material)
    assert (settings.grain_mode, settings.light) == ("strokes", "shadow")
    drawn = render(tmp_path, "paper_ground", scene, samples=2)
    x, y = _ground_points()
    outside = (np.abs(x) > 1.06) | (np.abs(y) > 1.06)
    core = outside & _shadow_core(x, y)
    far = outside & _clear_of_the_shadow(x, y) & (np.hypot(x, y) > 2.2)
    assert core.sum() > 200 and far.sum() > 2000
    assert (np.abs(drawn[far] - bare[far]) <= 2 / 255).mean() >= 0.97  # open ground: paper
    assert drawn[far].mean() - drawn[core].mean() > 0.15


def test_no_contour_on_the_ground(bpy_module, tmp_path):
    """The ground's border and horizon draw no line; the figure keeps its contour."""
    from mathutils import Vector

    from charcoal.charcoal_addon import api

    scene, cube, sun, _ = _cube_scene(bpy_module)
    camera = scene.camera
    camera.data.type = "PERSP"
    camera.location = (0.0, -14.0, 3.0)  # low: the ground runs to the horizon inside the frame
    camera.rotation_euler = (Vector((0.0, 0.0, 0.0)) - camera.location).to_track_quat("-Z", "Y").to_euler()
    api.add_ground(scene=scene)
    api.add_paper(scene, edges=False)
    without = render(tmp_path, "no_edges", scene)
    api.add_paper(scene, edges=True)
    lined = render(tmp_path, "edges", scene)
    line = without - lined
    rows_with_line = (line > 0.15).sum(axis=1)
    # The horizon (the plane's far edge) is a full-width depth break: no row carries a line
    # across most of the frame; the cube's contour is drawn.
    assert rows_with_line.max() < SIZE * 0.4
    assert (line > 0.15).sum() > 30


def test_the_ground_follows_the_key_light_and_comes_off_with_the_figures(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import ground

    scene, cube, sun, mat = _cube_scene(bpy_module, light="key")
    api.add_ground(scene=scene)
    api.add_ground(scene=scene, contact=0.2)  # again: moved and changed, not doubled
    made = [o for o in bpy_module.data.objects if ground.is_ground(o)]
    assert sorted(o.name for o in made) == sorted([ground.LIGHT_NAME, ground.GROUND_NAME, ground.CONTACT_LIGHT])
    lamp = bpy_module.data.objects[ground.LIGHT_NAME]
    assert lamp.parent == scene.camera  # view-fixed, as the key light
    # Its light comes from where the key light's N.L says: the upper left, in front.
    bpy_module.context.view_layer.update()
    towards = lamp.matrix_world.to_3x3() @ __import__("mathutils").Vector((0.0, 0.0, 1.0))
    view = scene.camera.matrix_world.to_3x3().inverted() @ towards
    assert view.x < -0.3 and view.y > 0.3 and view.z > 0.5
    assert bpy_module.data.objects[ground.CONTACT_LIGHT].data.energy < 0.2
    ground_object = bpy_module.data.objects[ground.GROUND_NAME]
    assert not api.has_charcoal(ground_object)  # not a figure: Remove Charcoal does not count it
    assert api.remove([ground_object], scene=scene) == 0 and ground_object.data.materials[0] is not None
    assert api.remove([cube], scene=scene) == 1
    assert not any(ground.is_ground(o) for o in bpy_module.data.objects)
    assert ground.GROUND_NAME not in bpy_module.data.materials
    assert ground.LIGHT_NAME not in bpy_module.data.lights


def test_ground_input_is_validated(bpy_module):
    from charcoal.charcoal_addon import api

    scene, cube, sun, mat = _cube_scene(bpy_module)
    before = set(bpy_module.data.objects.keys())
    for kwargs in ({"contact": -1.0}, {"contact": "x"}, {"nonsense": 1}, {"light": "shadow"}, {"gamma": -2},
                   {"table_line": 2.0}, {"table_line": float("nan")}, {"table_line": True}):
        with pytest.raises(api.CharcoalError) as error:
            api.add_ground(scene=scene, **kwargs)
        assert "\n" not in str(error.value)
    assert set(bpy_module.data.objects.keys()) == before
    api.remove([cube], scene=scene)
    with pytest.raises(api.CharcoalError, match="figures"):
        api.add_ground(scene=scene)


def test_cast_shadows_with_scene_lights_are_drawn_in_strokes(bpy_module, tmp_path):
    """light 'scene': a ball's shadow on the cube's top goes through the tone -> strokes path."""
    from charcoal.charcoal_addon import api

    scene, cube, sun, _ = _cube_scene(bpy_module, light="scene")
    bpy_module.ops.mesh.primitive_uv_sphere_add(radius=0.45, location=(0.0, 0.0, 1.9), segments=32, ring_count=16)
    ball = bpy_module.context.active_object
    mat = api.apply([cube, ball], preset="lightly_shaded", light="scene")
    drawn = render(tmp_path, "scene", scene, samples=2)
    x, y = _ground_points()
    top = (np.abs(x) < 0.95) & (np.abs(y) < 0.95) & (np.hypot(x, y) > 0.55)  # the cube's top, not the ball
    # The ball's shadow on the top (z = 1): the ray towards the sun passes within 0.45 of its centre.
    p = np.stack([x, y, np.ones_like(x)]) - np.array([0.0, 0.0, 1.9])[:, None, None]
    along = np.tensordot(LIGHT, p, axes=1)
    miss = np.sqrt(np.maximum((p ** 2).sum(axis=0) - along ** 2, 0.0))
    shadowed = top & (along < 0) & (miss < 0.35)
    lit = top & (miss > 0.6)
    assert shadowed.sum() > 40 and lit.sum() > 400
    assert drawn[lit].mean() - drawn[shadowed].mean() > 0.25
    # Strokes, not a flat rendered shadow: the same shadow drawn as its enhanced shade (one flat
    # band of the lightly shaded style's tones) spreads far less (0.002). The strokes' spread is
    # 0.026 here: the underlayer greys the gaps between them, strokes laid in rows leave fewer and
    # more even gaps than scattered ones (0.1 with bare, scattered gaps), and soft marks taper
    # rather than end square.
    api.configure(mat, stage="enhanced")
    flat = render(tmp_path, "flat", scene, samples=2)
    assert drawn[shadowed].std() > max(0.02, 5.0 * flat[shadowed].std())


def test_a_foreign_object_with_the_grounds_name_is_left_alone(bpy_module):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import ground

    scene, cube, sun, _ = _cube_scene(bpy_module)
    bpy_module.ops.mesh.primitive_plane_add()
    bpy_module.context.active_object.name = ground.CONTACT_LIGHT  # the user's own object
    before = set(bpy_module.data.objects.keys()), set(bpy_module.data.lights.keys()), set(bpy_module.data.materials.keys())
    with pytest.raises(api.CharcoalError, match="rename it first"):
        api.add_ground(scene=scene)
    assert (set(bpy_module.data.objects.keys()), set(bpy_module.data.lights.keys()),
            set(bpy_module.data.materials.keys())) == before


def test_no_shadow_is_drawn_past_the_table_line(bpy_module, tmp_path):
    """A low Sun from the front throws the sphere's shadow far back, past the table's back edge:
    with the table line drawn, the ground past it is open paper (there is no table there for a
    shadow to fall on); without a line the same shadow runs on."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api

    scene, sphere = sphere_scene(128, segments=32, rings=16)
    camera = scene.camera
    camera.data.type = "PERSP"
    camera.location = (0.0, -9.0, 6.0)
    camera.rotation_euler = (1.05, 0.0, 0.0)  # from higher up: the ground behind spreads over more rows
    bpy_module.ops.object.light_add(type="SUN")
    sun = bpy_module.context.active_object
    sun.rotation_euler = sun_rotation_towards((1.0, -1.0, 0.4))  # low, from the front right
    sun.data.angle = 0.0
    bpy_module.context.view_layer.update()
    api.apply([sphere], preset="lightly_shaded", light="sun", sun=sun.name)
    # The wall left bare: past the edge it would be hatched (its own test below).
    api.add_ground(scene=scene, table_line=0.0, wall=0.0)
    open_ground = render(tmp_path, "open", scene, samples=2)
    material = api.add_ground(scene=scene, table_line=1.0, wall=0.0)
    on_table = render(tmp_path, "table", scene, samples=2)
    a, b, c = api.settings_of(material).table_edge
    row = round((1.0 - world_to_camera_view(scene, camera, Vector((0.0, c / b, -1.0))).y) * 128)
    # The ground behind the line (above it in the picture, clear of its bow and waver), left of
    # the sphere: where the shadow runs back.
    centre = world_to_camera_view(scene, camera, Vector((-1.2, 0.0, 0.0))).x * 128
    past = (slice(8, row - 12), slice(0, round(centre)))
    assert (open_ground[past] < 0.6).sum() > 60  # the long shadow, where nothing stops it
    assert (on_table[past] < 0.85).sum() <= 3  # past the table's edge: paper


def test_the_table_line_is_drawn_behind_the_figure(bpy_module, tmp_path):
    """Seen from the side, the ground draws the table's back edge: a line across the picture
    just behind the figure, at the row where that edge projects, hidden by the figure, running
    off the sheet on the scene's own side and lifted before the other; none from above, and
    none at table_line 0."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api
    from charcoal.node_groups.settings import table_line_ends

    scene, sphere, camera = _side_view_scene(bpy_module, 160)
    api.apply([sphere], preset="light_sketch")
    api.add_ground(scene=scene, table_line=0.0)
    without = render(tmp_path, "without", scene, samples=2)
    material = api.add_ground(scene=scene, table_line=1.0)
    settings = api.settings_of(material)
    assert settings.table_line == 1.0
    drawn = render(tmp_path, "with", scene, samples=2)
    a, b, c = settings.table_edge
    assert abs(a) < 1e-6 and b > 0  # across the view: a line of constant y, behind the sphere (y > 1)
    def pixel(point):
        at = world_to_camera_view(scene, camera, Vector(point))
        return np.array([at.x * 160, (1.0 - at.y) * 160])

    row = round(pixel((0.0, c / b, -1.0))[1])
    centre = pixel((0.0, 0.0, 0.0))
    radius = np.linalg.norm(pixel((1.0, 0.0, 0.0)) - centre)
    rows, columns = np.mgrid[0:160, 0:160]
    sphere = np.hypot(columns + 0.5 - centre[0], rows + 0.5 - centre[1]) < radius - 1.5
    line = (without - drawn) > 0.15
    assert 20 < row < centre[1] + radius  # behind the figure's foot, in the picture
    runs_off_right, _ = table_line_ends(settings.table_edge)
    # Between the sheet's side it runs off and the sphere.
    left = line[:, int(centre[0] + radius + 2):128] if runs_off_right else line[:, 32:int(centre[0] - radius - 2)]
    assert left.shape[1] > 8
    # Drawn along the edge's row (give or take its bow and waver, a few pixels), and nowhere else.
    assert left[row - 9:row + 10].any(axis=0).mean() > 0.6
    assert not left[:row - 13].any() and not left[row + 14:].any()
    assert line[sphere].mean() < 0.01  # hidden by the figure in front
    assert not (line[:, :8] if runs_off_right else line[:, -8:]).any()  # lifted before the other edge
    camera.location, camera.rotation_euler = (0.0, 0.0, 10.0), (0.0, 0.0, 0.0)
    bpy_module.context.view_layer.update()
    assert api.settings_of(api.add_ground(scene=scene, table_line=1.0)).table_line == 0.0  # from above: none


def test_the_table_line_comes_in_from_nothing_and_is_lost_and_found(bpy_module, tmp_path):
    """A hand's long line: it comes in from nothing at the side of the sheet it runs off (not at
    full weight to the edge, like a rendered horizon), and along its length the stick is lifted
    in stretches and pressed in others (not one weight from end to end)."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api
    from charcoal.node_groups.settings import table_line_ends

    scene, sphere, camera = _side_view_scene(bpy_module, 160)
    sphere.scale = (0.5, 0.5, 0.5)  # a small figure, so most of the line shows
    scene.render.resolution_x, scene.render.resolution_y = 400, 120
    bpy_module.context.view_layer.update()
    api.apply([sphere], preset="light_sketch")
    api.add_ground(scene=scene, table_line=0.0, wall=0.0)
    without = render(tmp_path, "without", scene, samples=2)
    material = api.add_ground(scene=scene, table_line=1.0, wall=0.0)
    drawn = render(tmp_path, "with", scene, samples=2)
    a, b, c = api.settings_of(material).table_edge
    at = world_to_camera_view(scene, camera, Vector((0.0, c / b, -0.5)))  # the ground: at the figure's foot
    row = round((1.0 - at.y) * 120)
    left, right = (world_to_camera_view(scene, camera, Vector((x, 0.0, 0.0))).x * 400 for x in (-0.6, 0.6))
    # The line's darkness per column (its darkest pixel about the edge's row), over 9 columns.
    darkness = np.clip(without - drawn, 0.0, None)[row - 10:row + 11].max(axis=0)
    darkness = np.convolve(darkness, np.ones(9) / 9, mode="same")
    runs_off_right, _ = table_line_ends(api.settings_of(material).table_edge)
    columns = np.arange(400)
    clear = (columns < left - 4) | (columns > right + 4)
    peak = darkness[clear].max()
    assert peak > 0.3
    edge = darkness[-16:-4] if runs_off_right else darkness[4:16]  # the run-off side's last 3%
    assert edge.mean() < 0.35 * peak, (edge.mean(), peak)
    # Along the line, clear of the figure and of both ends: lifted in places, pressed in others.
    along = darkness[clear & (columns > 60) & (columns < 340)]
    assert np.quantile(along, 0.1) < 0.3 * peak and np.quantile(along, 0.9) > 0.7 * peak, np.quantile(along, (0.1, 0.9))


def test_the_wall_behind_the_table_is_hatched_and_fades_out(bpy_module, tmp_path):
    """Seen from the side, the ground hatches the wall past the table's back edge: strokes with
    paper between them in the middle of the frame, thinning out towards the frame's top corners,
    gone before the ground's own far edge and, under a level camera, near the horizon; the table
    in front of the edge is untouched; none at wall 0, and none from above."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.ground import WALL

    size = 160
    scene, sphere, camera = _side_view_scene(bpy_module, size)
    api.apply([sphere], preset="lightly_shaded")
    api.add_ground(scene=scene, wall=0.0)
    bare = render(tmp_path, "bare", scene, samples=2)
    material = api.add_ground(scene=scene)
    settings = api.settings_of(material)
    assert settings.wall == WALL
    hatched = render(tmp_path, "wall", scene, samples=2)
    a, b, c = settings.table_edge
    at = world_to_camera_view(scene, camera, Vector((0.0, c / b, -1.0)))
    row = round((1.0 - at.y) * size)
    centre = world_to_camera_view(scene, camera, Vector((0.0, 0.0, 0.0)))
    top = round((1.0 - world_to_camera_view(scene, camera, Vector((0.0, 0.0, 1.0))).y) * size)
    rows, columns = np.mgrid[0:size, 0:size]
    clear = np.abs(columns + 0.5 - centre.x * size) > 0.3 * size  # left and right of the sphere
    wall = (rows < row - 13) & (rows > row - 45) & clear & (np.abs(columns - size / 2) < 0.42 * size)
    corners = (rows < 12) & (np.abs(columns - size / 2) > 0.4 * size)
    assert 40 < row < 120 and top < row and wall.sum() > 400 and corners.sum() > 200
    marked = hatched < bare - 0.1
    assert (bare[wall] > 0.97).mean() > 0.99  # bare paper there without the wall
    # Strokes with paper between them, not a grey fill (0.17 of it marked here, darker by 0.07 on
    # average); none in the top corners.
    assert 0.08 < marked[wall].mean() < 0.9, marked[wall].mean()
    assert bare[wall].mean() - hatched[wall].mean() > 0.035
    assert marked[corners].mean() < 0.5 * marked[wall].mean()  # thinning out towards the corners
    # And gone before the ground's own far edge, which a low camera sees across the frame: no
    # hard, ruled upper edge to the hatching.
    ground = bpy_module.data.objects["Charcoal Ground"]
    far = max((ground.matrix_world @ v.co).y for v in ground.data.vertices)
    far_row = round((1.0 - world_to_camera_view(scene, camera, Vector((0.0, far, ground.location.z))).y) * size)
    under_edge = (rows > far_row) & (rows <= far_row + 4) & clear & (np.abs(columns - size / 2) < 0.42 * size)
    assert 0 < far_row < row - 45 and under_edge.sum() > 100 and (bare[under_edge] > 0.97).mean() > 0.99
    # (0.15 of it marked there before the wall thinned out towards the ground's edge)
    assert marked[under_edge].mean() < 0.02, marked[under_edge].mean()
    # In front of the table's edge nothing changes: the table, its shadows and the sphere.
    front = rows > row + 14
    assert np.abs(hatched[front] - bare[front]).max() <= 2 / 255
    # A level camera half a unit above the table: the far ground is foreshortened into a few rows
    # under the horizon. Where the camera's ray runs under 1.4 degrees over the ground there the
    # wall has thinned out to paper (WALL_LOW_FROM), though the ground's own fade has not begun:
    # the enhanced stage there is paper (0.64 on average before, 8% of it paper).
    height = 0.5
    camera.location, camera.rotation_euler = (0.0, -9.0, ground.location.z + height), (math.pi / 2, 0.0, 0.0)
    bpy_module.context.view_layer.update()
    api.configure(api.add_ground(scene=scene), stage="enhanced")
    level = render(tmp_path, "level", scene, samples=1)
    spread = math.tan(camera.data.angle / 2.0)
    across = ((columns + 0.5) / size - 0.5) * 2.0 * spread
    up = (0.5 - (rows + 0.5) / size) * 2.0 * spread
    lowness = -up / np.sqrt(across ** 2 + 1.0 + up ** 2)  # the sine of the ray's angle under the horizon
    reach = height / np.maximum(-up, 1e-9)  # how far along the view it meets the ground
    out = np.maximum(np.abs(across * reach), np.abs(camera.location.y + reach - ground.location.y)) / (
        far - ground.location.y)  # the ground's Generated coordinates, 0 at its middle, 1 at its edge
    low = (lowness > 0.005) & (lowness < 0.025) & (out < 0.35) & (np.abs(across) > 0.3 * spread)
    assert low.sum() > 100 and (level[low] > 0.97).mean() > 0.9 and level[low].mean() > 0.97, level[low].mean()
    camera.location, camera.rotation_euler = (0.0, 0.0, 10.0), (0.0, 0.0, 0.0)
    bpy_module.context.view_layer.update()
    assert api.settings_of(api.add_ground(scene=scene)).wall == 0.0  # from above: no back edge, no wall
    for value in (1.5, -0.1, float("nan"), True, "dark"):
        with pytest.raises(api.CharcoalError, match="wall"):
            api.add_ground(scene=scene, wall=value)


def test_the_open_table_is_hatched_in_the_middle_of_the_frame_and_fades_out(bpy_module, tmp_path):
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.ground import GROUND_PAPER_LIGHT, GROUND_TONES

    scene, cube, sun, figure = _cube_scene(bpy_module)
    assert api.settings_of(api.add_ground(scene=scene, table_tone=0.0)).curve == GROUND_TONES
    bare = render(tmp_path, "bare", scene, samples=2)
    settings = api.settings_of(api.add_ground(scene=scene, table_tone=1.0))
    paper_light = min(api.settings_of(figure).paper_light, GROUND_PAPER_LIGHT)  # the ground's
    assert (0.975, pytest.approx(0.6 * paper_light)) in [(x, y) for x, y in settings.curve]
    toned = render(tmp_path, "toned", scene, samples=2)
    x, y = _ground_points()
    out = _table_tone_reach(x, y)
    open_ground = ((np.abs(x) > 1.1) | (np.abs(y) > 1.1)) & _clear_of_the_shadow(x, y)
    middle = open_ground & (out < 0.6)  # held in the table's band: hatched
    edge = open_ground & (out > 1.1)  # past the fade: bare paper
    assert middle.sum() > 300 and edge.sum() > 300
    marked = (toned[middle] < bare[middle] - 0.1).mean()
    assert 0.05 < marked < 0.7  # strokes with paper between them, not a grey fill
    assert np.abs(toned[edge] - bare[edge]).max() <= 2 / 255
    # It never lightens: the cast shadow keeps its tones.
    shadow = _shadow_core(x, y)
    assert toned[shadow].mean() <= bare[shadow].mean() + 0.01
    with pytest.raises(api.CharcoalError, match="table_tone"):
        api.add_ground(scene=scene, table_tone=1.5)


def test_a_style_that_draws_up_to_white_leaves_the_far_table_bare(bpy_module, tmp_path):
    """Toon draws up to a paper light of 1; its ground takes at most GROUND_PAPER_LIGHT, so the
    open table's bare paper (held a hair under shade 1 here and there) draws no strokes far
    from the figure (there were "short marks scattered in the empty paper")."""
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.ground import GROUND_PAPER_LIGHT

    scene, cube, sun, figure = _cube_scene(bpy_module, preset="toon")
    assert api.settings_of(figure).paper_light == 1.0
    bare = render(tmp_path, "bare", scene, samples=2)
    assert api.settings_of(api.add_ground(scene=scene)).paper_light == GROUND_PAPER_LIGHT
    drawn = render(tmp_path, "ground", scene, samples=2)
    x, y = _ground_points()
    outside = (np.abs(x) > 1.1) | (np.abs(y) > 1.1)
    far = outside & _clear_of_the_shadow(x, y) & (_table_tone_reach(x, y) > 1.1)
    assert far.sum() > 300
    changed = (np.abs(drawn[far] - bare[far]) > 2 / 255).mean()
    assert changed <= 0.01, changed  # (14% with the paper light of 1)


def test_a_framed_camera_sees_the_whole_ground(bpy_module):
    """The command line frames its camera on the figures; its clip end reaches past the ground's
    far corners, so the ground is never cut off in a hard line across the wall's hatching (at 4 x
    the camera's distance it was, in every mesh render's upper frame)."""
    from mathutils import Vector

    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.batch import scene_setup

    scene, sphere = sphere_scene(64, segments=16, rings=8)
    camera = scene_setup.frame_camera(scene, [sphere])
    api.apply([sphere], preset="lightly_shaded")
    api.add_ground(scene=scene)
    ground = bpy_module.data.objects["Charcoal Ground"]
    forward = camera.matrix_world.to_3x3() @ Vector((0.0, 0.0, -1.0))
    depths = [(ground.matrix_world @ v.co - camera.matrix_world.translation).dot(forward) for v in ground.data.vertices]
    assert max(depths) < camera.data.clip_end, (max(depths), camera.data.clip_end)
    assert camera.data.clip_start < 0.05 * (camera.matrix_world.translation - sphere.location).length


def test_a_smudged_figures_cast_shadow_is_hatched_not_rubbed(bpy_module, tmp_path):
    """The ground takes at most GROUND_SMUDGE of its figures' smudge: the smudged style's cast
    shadow keeps separate strokes with paper between them (rubbed at the figure's 0.6 it read as
    "a soft, airbrushed grey halo")."""
    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine.ground import GROUND_SMUDGE

    scene, cube, sun, figure = _cube_scene(bpy_module, preset="smudged")
    assert api.settings_of(figure).smudge > GROUND_SMUDGE
    ground_material = api.add_ground(scene=scene, table_tone=0.0)
    assert api.settings_of(ground_material).smudge == GROUND_SMUDGE
    drawn = render(tmp_path, "ground", scene, samples=2)
    core = _shadow_core(*_ground_points())
    assert core.sum() > 200
    # Strokes with paper between them: a share of the core is nearly paper.
    light_share = (drawn[core] > 0.8).mean()
    assert light_share > 0.2, light_share


def test_a_ground_seen_off_the_cameras_axis_keeps_its_strokes_to_scale(bpy_module, tmp_path):
    """Perspective: one stretch of a cast shadow on the ground, seen along the same ray by a
    camera looking straight at it and by one whose axis is 7.5 degrees higher. Off the axis a
    ground seen aslant is stretched up the frame (by |N.V| / |N.A|, 1.9 here), and its strokes
    grew with it into blocks; drawn to scale, they are as tall in both."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api

    size = 192
    scene, sphere, camera = _side_view_scene(bpy_module, size)
    bpy_module.ops.object.light_add(type="SUN")
    sun = bpy_module.context.active_object
    sun.rotation_euler = sun_rotation_towards((0.0, 0.94, 0.34))  # low, behind: the shadow comes forward
    camera.location = (0.0, -9.0, 0.55)
    spot = Vector((0.0, -3.4, -1.0))  # on the ground, in the sphere's shadow
    heights = {}
    for tilt in (8.0, 15.5):
        camera.rotation_euler = (math.radians(90.0 - tilt), 0.0, 0.0)
        bpy_module.context.view_layer.update()
        api.apply([sphere], preset="lightly_shaded", light="sun", sun=sun.name)  # laid from this view
        api.add_ground(scene=scene, table_tone=0.0, table_line=0.0, wall=0.0)
        image = render(tmp_path, f"tilt{tilt}", scene, samples=2)
        at = world_to_camera_view(scene, camera, spot)
        row, column = round((1.0 - at.y) * size), round(at.x * size)
        patch = image[row - 12:row + 13, column - 40:column + 41]
        assert 0.2 < (patch < 0.6).mean() < 0.9, (tilt, (patch < 0.6).mean())  # in the hatched shadow
        heights[tilt] = half_lag(patch, 0, 1)
    assert heights[8.0] / heights[15.5] < 1.3, heights
