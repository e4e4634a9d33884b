"""The default grain mode, strokes, rendered with EEVEE: what a viewer of the drawing notices."""

import math

import numpy as np
import pytest

from scenes import block_means, half_lag, render, sphere_scene, sun_rotation_towards

from charcoal.textures.filters import gaussian_blur

pytestmark = pytest.mark.blender

SIZE = 128


@pytest.fixture
def lit_sphere(bpy_module):
    from charcoal.charcoal_addon.batch import scene_setup

    scene, obj = sphere_scene(size=SIZE, segments=128, rings=64)
    sun = scene_setup.add_sun(scene, rotation=sun_rotation_towards((-0.5, 0.45, 0.75)))
    bpy_module.context.view_layer.update()
    return scene, obj, sun




def test_turning_the_light_two_degrees_redraws_few_marks(lit_sphere, tmp_path):
    """Coherence: darker tones only add marks, so a small light change flips few pixels
    (the paper's CET lookup redraws the grain wherever the tone moves)."""
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    figures = {}
    for mode in ("paper", "strokes"):
        mat = api.apply([obj], name=f"Coherence {mode}", preset="lightly_shaded", light="sun", sun=sun.name,
                        grain_mode=mode)
        api.configure(mat, stage="shade")
        inside = render(tmp_path, f"inside_{mode}", scene) > 0.01
        api.configure(mat, stage="final")
        sun.rotation_euler = sun_rotation_towards((-0.5, 0.45, 0.75))
        before = render(tmp_path, f"before_{mode}", scene)
        sun.rotation_euler.rotate_axis("X", math.radians(2.0))
        after = render(tmp_path, f"after_{mode}", scene)
        figures[mode] = float((np.abs(after - before)[inside] > 0.25).mean())
    assert figures["strokes"] <= 0.05, figures
    assert figures["paper"] > 2 * figures["strokes"], figures  # the old lookup for comparison


def test_light_sketch_leaves_the_lights_as_bare_paper(lit_sphere, tmp_path):
    """Closure: where N.L > 0.9 at least 70% of the pixels are paper white."""
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    mat = api.apply([obj], preset="light_sketch", light="sun", sun=sun.name)
    api.configure(mat, stage="shade")
    shade = render(tmp_path, "shade", scene)
    api.configure(mat, stage="final")
    final = render(tmp_path, "final", scene, samples=2)
    background = np.median(final[:4, :4])
    lit = shade > 0.9
    assert lit.sum() > 100
    assert (np.abs(final[lit] - background) <= 2 / 255).mean() >= 0.7


def test_smudged_darks_are_matte_not_black(lit_sphere, tmp_path):
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    mat = api.apply([obj], preset="smudged", light="sun", sun=sun.name)
    api.configure(mat, stage="shade")
    inside = render(tmp_path, "inside", scene) > 0.0 + 1e-9
    api.configure(mat, stage="final")
    final = render(tmp_path, "final", scene, samples=2)
    mask = _inside_disc(final.shape)
    assert np.percentile(final[mask], 1) >= 0.08
    assert final[mask].min() < 0.5  # still dark charcoal there


def test_the_deepest_shadows_are_pressed_in_streaks(lit_sphere, tmp_path):
    """Deep press: in the deepest shadows the hand presses towards the heaviest charcoal
    (viewers took the unpressed darks for "grey and washed out, more like pencil"), along streaks,
    so the darks stay broken rather than one flat fill; lighter tones are left as they were."""
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    mat = api.apply([obj], preset="smudged", light="sun", sun=sun.name, deep_press=0.0)
    api.configure(mat, stage="enhanced")
    tone = render(tmp_path, "enhanced", scene) / api.settings_of(mat).paper_light
    api.configure(mat, stage="final")
    free = render(tmp_path, "free", scene, samples=2)
    api.configure(mat, deep_press=1.0)
    pressed = render(tmp_path, "pressed", scene, samples=2)
    inside = _inside_disc(free.shape, shrink=0.9)
    deepest, light = inside & (tone < 0.15), inside & (tone > 0.6)
    assert deepest.sum() > 200 and light.sum() > 200
    # (0.30 -> 0.19 here.)
    assert pressed[deepest].mean() <= free[deepest].mean() - 0.06, (free[deepest].mean(), pressed[deepest].mean())
    assert np.percentile(pressed[deepest], 1) >= 0.08  # the heaviest charcoal, never black
    # Pressed streaks and lighter ones, not a flat fill: 0.031 here, 0.007 pressed everywhere.
    assert pressed[deepest].std() >= 0.02, pressed[deepest].std()
    assert np.abs(pressed[light] - free[light]).max() <= 2 / 255


def _spearman(a: np.ndarray, b: np.ndarray) -> float:
    """Spearman's rank correlation, tied values sharing their mean rank (bare paper is a tie)."""
    def ranks(x):
        order = np.argsort(x, kind="stable")
        r = np.empty(len(x))
        r[order] = np.arange(len(x))
        values, inverse = np.unique(x, return_inverse=True)
        return (np.bincount(inverse, r) / np.bincount(inverse))[inverse]
    return float(np.corrcoef(ranks(a), ranks(b))[0, 1])


def _inside_disc(shape, ortho_scale=2.4, shrink=0.97):
    size = shape[0]
    centres = (np.arange(size) + 0.5 - size / 2) / size * ortho_scale
    return centres[None, :] ** 2 + centres[:, None] ** 2 < shrink ** 2


@pytest.mark.parametrize("style", ["light_sketch", "lightly_shaded", "smudged", "toon", "chalk"])
def test_blurred_drawing_follows_the_enhanced_shade(lit_sphere, tmp_path, style):
    """Tone: at the stroke scale the drawing's tone rises with C(N.L): the strokes draw the
    shading, not noise over it."""
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    scene.render.resolution_x = scene.render.resolution_y = 256  # room for many stroke-sized blocks
    mat = api.apply([obj], preset=style, light="sun", sun=sun.name)
    api.configure(mat, stage="enhanced")
    enhanced = render(tmp_path, f"enhanced_{style}", scene)
    api.configure(mat, stage="final")
    final = render(tmp_path, f"final_{style}", scene, samples=2)
    inside = _inside_disc(final.shape, shrink=0.9)
    blocks = block_means(np.where(inside, final, np.nan), 16)
    target = block_means(np.where(inside, enhanced, np.nan), 16)
    keep = np.isfinite(blocks) & np.isfinite(target)
    assert _spearman(target[keep], blocks[keep]) >= 0.95, _spearman(target[keep], blocks[keep])


def _mark_width(image: np.ndarray) -> float:
    """The typical size of the marks: `half_lag` averaged over the two image axes."""
    return float(np.mean([half_lag(image, 0, 1), half_lag(image, 1, 0)]))


ACROSS_STEPS = ((1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2))


def _width_across(image: np.ndarray) -> float:
    """The marks' width across them: `half_lag` along eight directions of the pixel grid, the
    smallest (the strokes of a flat face run one way, so an axis can lie along them)."""
    return min(half_lag(image, dx, dy) for dx, dy in ACROSS_STEPS)


def _flat_plane(bpy, size: int = SIZE):
    """A plane facing the camera, filling the frame: (scene, plane, camera)."""
    from charcoal.charcoal_addon.batch import scene_setup
    from charcoal.charcoal_addon.engine import backdrop

    scene = scene_setup.empty_scene()
    bpy.ops.mesh.primitive_plane_add(size=20.0, rotation=(math.radians(90), 0.0, 0.0))
    plane = bpy.context.active_object
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    camera.location = (0.0, -8.0, 0.0)
    camera.rotation_euler = (math.radians(90), 0.0, 0.0)
    scene.render.resolution_x = scene.render.resolution_y = size
    backdrop.use_paper_world(scene)
    bpy.context.view_layer.update()
    return scene, plane, camera


# A flat mid tone over the whole plane (headlight N.L = 1, so the enhanced shade = the curve at
# 1): the curve operator pins the tone at 0.45.
FLAT_TONE = dict(light="headlight", operator="curve", curve=((0.0, 0.45), (1.0, 0.45)), paper_light=1.0, hatching=0.0)


def test_strokes_keep_their_width_on_screen_when_the_camera_zooms(bpy_module, tmp_path):
    """Zoom: 2x closer, the strokes stay on the surface yet keep their width within 1.5x."""
    from charcoal.charcoal_addon import api

    scene, plane, camera = _flat_plane(bpy_module)
    api.apply([plane], **FLAT_TONE)
    far = render(tmp_path, "far", scene)
    camera.location = (0.0, -4.0, 0.0)
    bpy_module.context.view_layer.update()
    near = render(tmp_path, "near", scene)
    ratio = _mark_width(near) / _mark_width(far)
    assert 1 / 1.5 <= ratio <= 1.5, ratio
    # ... and they are marks, not pixel noise: 3 texels wide at 2 texels a pixel, tapered (1.4 to
    # 1.7 over an octave of blends since the octaves are joined as a union; the old average's
    # ghosts of two octaves measured 1.6 to 2.0).
    assert _mark_width(far) >= 1.2


def test_a_light_tone_keeps_its_charcoal_as_the_camera_dollies(bpy_module, tmp_path):
    """Zoom coherence: over one octave of a dolly (eight steps, so the octave crossfade runs
    through every blend), a flat light tone keeps its share of charcoal. Averaged, the two
    octaves' threshold fields lost about half the light marks between octaves (darkness 0.045 to
    0.10 and back, max / min 2.25); joined as a union they hold it (1.07)."""
    from charcoal.charcoal_addon import api

    scene, plane, camera = _flat_plane(bpy_module)
    api.apply([plane], **dict(FLAT_TONE, curve=((0.0, 0.8), (1.0, 0.8))), size_variety=0.0)
    darkness = []
    for step in range(8):
        camera.location = (0.0, -8.0 * 2 ** (step / 8), 0.0)
        bpy_module.context.view_layer.update()
        darkness.append(1.0 - render(tmp_path, f"dolly{step}", scene).mean())
    assert min(darkness) > 0.03, darkness  # the tone is drawn at all
    assert max(darkness) / min(darkness) < 1.25, darkness


def test_stroke_size_changes_from_region_to_region(bpy_module, tmp_path):
    """Size variety: one flat tone is drawn with larger strokes in some parts of the surface and
    finer ones in others; at 0 only the broad strokes' regions differ from the rest."""
    from charcoal.charcoal_addon import api

    scene, plane, _ = _flat_plane(bpy_module, size=192)
    mat = api.apply([plane], **FLAT_TONE, size_variety=0.0)
    spreads = {}
    for variety in (0.0, 2.0):
        api.configure(mat, size_variety=variety)
        image = render(tmp_path, f"variety_{variety}", scene)
        # Overlapping patches, and the widest quarter against the finest: one patch's count of
        # strokes is small, so its extremes are noise.
        widths = np.sort([_width_across(image[y:y + 64, x:x + 64]) for y in range(0, 129, 32) for x in range(0, 129, 32)])
        spreads[variety] = widths[-6:].mean() / widths[:6].mean()
    assert spreads[2.0] >= 1.6 and spreads[2.0] >= 1.3 * spreads[0.0], spreads


def _stroke_direction(patch: np.ndarray) -> float:
    """The marks' direction in a patch, degrees in [0, 180) from the image's x axis (up is
    positive): the commonest direction of the local structure tensor (over a few pixels, which
    also smooths the pixel grid's staircase), weighted by its strength. Not the patch's mean
    tensor: where two fields' strokes meet (45 and 107 degrees) the mean lands between them
    (76), on no stroke at all."""
    gy, gx = np.gradient(patch)
    gy = -gy  # image rows run down; angles are measured with y up
    jxx, jxy, jyy = (gaussian_blur(v, 2.0, wrap_rows=False, wrap_cols=False) for v in (gx * gx, gx * gy, gy * gy))
    across = 0.5 * np.degrees(np.arctan2(2 * jxy, jxx - jyy)) % 180.0
    strength = np.hypot(jxx - jyy, 2 * jxy)  # the anisotropic part: strokes, not speckle
    counts, _ = np.histogram(across, bins=36, range=(0.0, 180.0), weights=strength)
    smoothed = sum(w * np.roll(counts, k) for k, w in ((-2, 1), (-1, 2), (0, 3), (1, 2), (2, 1)))  # wraps at 180
    # The peak's direction: the mean of its bin and its neighbours (doubled angles, circular).
    bins = np.arange(np.argmax(smoothed) - 1, np.argmax(smoothed) + 2) % 36
    doubled = np.radians((bins + 0.5) * 10.0)
    theta = 0.5 * math.degrees(math.atan2((counts[bins] * np.sin(doubled)).sum(), (counts[bins] * np.cos(doubled)).sum()))
    return (theta + 90.0) % 180.0


def _turn(a: float, b: float) -> float:
    """The angle between two line directions, degrees in [0, 90]."""
    d = abs(a - b) % 180.0
    return min(d, 180.0 - d)


def test_hatching_turns_with_the_form_near_the_outline(bpy_module, tmp_path):
    """Follow form: near a ball's outline the strokes run along it (upright at the left and right
    rims, level at the top and bottom), while the middle, facing the view, keeps the drawing's
    angle; with follow_form 0 the rims keep the drawing's directions."""
    from charcoal.charcoal_addon import api

    size = 192
    scene, obj = sphere_scene(size=size, segments=128, rings=64)
    # A flat mid tone everywhere (the curve operator) at one stroke size, so only the direction differs.
    common = dict(light="headlight", operator="curve", curve=((0.0, 0.5), (1.0, 0.5)), paper_light=1.0, hatching=0.0,
                  direction_variety=0.0, size_variety=0.0, stage="grain")
    disc = size / 2.4  # the ball's radius in pixels (ortho scale 2.4, radius 1)
    c, r = size / 2, int(size * 0.06)
    rims = {"left": (c, c - 0.85 * disc), "right": (c, c + 0.85 * disc), "top": (c - 0.85 * disc, c),
            "bottom": (c + 0.85 * disc, c), "middle": (c, c)}

    def directions(image):
        return {k: _stroke_direction(image[int(y) - r:int(y) + r, int(x) - r:int(x) + r]) for k, (y, x) in rims.items()}

    mat = api.apply([obj], follow_form=1.0, **common)
    following = render(tmp_path, "follow", scene)
    api.configure(mat, follow_form=0.0)
    straight = render(tmp_path, "straight", scene)
    turned, one = directions(following), directions(straight)
    for side in ("left", "right"):
        assert _turn(turned[side], 90.0) <= 25.0, turned
    for side in ("top", "bottom"):
        assert _turn(turned[side], 0.0) <= 25.0, turned
    # Without it, the drawing's angle (45) or, in some regions, the texture's second direction
    # (within 20 degrees: the slanted ends of the groups of hatching pull the estimate a little).
    for side in ("left", "right", "top", "bottom"):
        assert min(_turn(one[side], 45.0), _turn(one[side], 45.0 + 62.0)) <= 20.0, one
    changed = np.abs(following - straight) > 2 / 255

    def share(y, x):
        return changed[int(y) - r:int(y) + r, int(x) - r:int(x) + r].mean()
    # Facing the view: untouched (but for a texel or two the shader compiler rounds otherwise).
    assert share(*rims["middle"]) <= 0.02
    assert min(share(*rims[side]) for side in ("left", "right", "top", "bottom")) >= 0.3


def test_a_plane_seen_aslant_is_hatched_across_its_outline(bpy_module, tmp_path):
    """Flat faces keep the drawing's hatching, turned only to cross their outline: a plane tilted
    away from the view (its outline level on screen) with the drawing's angle 10 degrees off
    level is hatched at 45 or more degrees to it, not turned along it as a curved surface would
    be (viewers called a box's long faces hatched along their edges "wood grain")."""
    from charcoal.charcoal_addon import api

    scene, plane, _ = _flat_plane(bpy_module, size=160)
    plane.rotation_euler = (math.radians(30.0), 0.0, 0.0)  # its normal 60 degrees off the view, up
    bpy_module.context.view_layer.update()
    common = dict(FLAT_TONE, direction_variety=0.0, size_variety=0.0, stroke_angle=10.0, stage="grain")
    middle = slice(40, 120)
    api.apply([plane], follow_form=1.0, **common)
    crossing = _stroke_direction(render(tmp_path, "crossing", scene)[middle, middle])
    assert _turn(crossing, 0.0) >= 35.0, crossing  # across the level outline (45 in the plane) ...
    assert _turn(crossing, 10.0) >= 25.0, crossing  # ... turned from the drawing's angle to do it


def test_a_flat_face_is_hatched_one_way(bpy_module, tmp_path):
    """A plane facing the view is hatched in one direction all over, as an artist lays a face:
    no regions of the texture's second direction (62 degrees off), which on a book's front read
    as dabs every which way ("marble")."""
    from charcoal.charcoal_addon import api

    scene, plane, _ = _flat_plane(bpy_module, size=192)
    api.apply([plane], **FLAT_TONE, direction_variety=0.0, size_variety=0.0, stroke_angle=30.0, stage="grain")
    image = render(tmp_path, "one_way", scene)
    turns = [_turn(_stroke_direction(image[y:y + 48, x:x + 48]), 30.0) for y in range(0, 192, 48) for x in range(0, 192, 48)]
    assert max(turns) <= 15.0, np.round(turns, 1)


def test_a_smudged_flat_tone_is_rubbed_evenly(bpy_module, tmp_path):
    """Smudged, a flat mid tone is charcoal rubbed in evenly with strokes on top, not light grey
    with soft dark dabs (viewers of a smudged box: "marble"): blurred over a few strokes, the tone
    varies little across the plane."""
    from charcoal.charcoal_addon import api

    scene, plane, _ = _flat_plane(bpy_module, size=192)
    api.apply([plane], preset="smudged", **FLAT_TONE)
    # (0.051 here; 0.075 with the rub's streaks spread 1.5 and regions of the second direction.)
    blocks = block_means(render(tmp_path, "rubbed", scene), 32)
    assert blocks.std() <= 0.062, blocks.std()


def test_objects_scaled_unlike_the_first_get_strokes_of_the_same_shape(bpy_module, tmp_path):
    """A shared material takes its grain plane from the first object, but each object's strokes
    are laid in its own scaled coordinates: a plane beside one squashed to a quarter of its
    height has strokes at the drawing's angle and of the same width (not squashed in turn)."""
    from charcoal.charcoal_addon import api

    scene, plane, _ = _flat_plane(bpy_module, size=160)
    tilt = (math.radians(30.0), 0.0, 0.0)  # aslant, so a plane's hatching has one direction (crossing)
    plane.rotation_euler, plane.scale, plane.location.x = tilt, (0.25, 0.5, 1.0), 2.6
    bpy_module.ops.mesh.primitive_plane_add(size=20.0, rotation=tilt, location=(-2.6, 0.0, 0.0))
    squashed = bpy_module.context.active_object
    squashed.scale = (0.25, 0.125, 1.0)  # a quarter of the other's height
    bpy_module.context.view_layer.update()
    api.apply([squashed, plane], **FLAT_TONE, direction_variety=0.0, size_variety=0.0, follow_form=1.0,
              stroke_angle=45.0, stage="grain")
    image = render(tmp_path, "both", scene)
    left, right = image[72:88, 10:70], image[40:120, 90:150]
    for patch in (left, right):
        assert _turn(_stroke_direction(patch), 45.0) <= 15.0, _stroke_direction(patch)
    assert 1 / 1.5 <= _mark_width(left) / _mark_width(right[32:48]) <= 1.5, (_mark_width(left), _mark_width(right))


@pytest.mark.parametrize("turn", [(60.0, 0.0), (60.0, 35.0)], ids=["spun", "spun-and-aslant"])
def test_objects_turned_unlike_the_first_are_hatched_at_the_drawings_angle(bpy_module, tmp_path, turn):
    """A shared material lays its grain in the view plane carried into the first object's space;
    another object turned unlike it (spun on the view's axis, or also turned aslant) is hatched
    at the drawing's angle too, as if it had been the first, not through the first one's plane
    seen from aside (eggs turned every which way were hatched in rings round a point)."""
    from charcoal.charcoal_addon import api
    from charcoal.node_groups.charcoal_material import GRAIN_TURN_ATTRIBUTE

    scene, first, _ = _flat_plane(bpy_module, size=160)
    first.scale, first.location.x = (0.25, 0.5, 1.0), -2.6
    # The view's axis is world Y: Euler XYZ (90, y, z) faces the camera, then spins by y about
    # the view's axis and turns by z about the vertical.
    bpy_module.ops.mesh.primitive_plane_add(size=20.0, location=(2.6, 0.0, 0.0),
                                            rotation=[math.radians(a) for a in (90.0, *turn)])
    turned = bpy_module.context.active_object
    turned.scale = (0.25, 0.5, 1.0)
    bpy_module.context.view_layer.update()
    api.apply([first, turned], **FLAT_TONE, direction_variety=0.0, size_variety=0.0, follow_form=0.0,
              stroke_angle=45.0, stage="grain")
    image = render(tmp_path, "both", scene)
    left, right = (_stroke_direction(image[40:120, x:x + 60]) for x in (10, 90))
    # Before each object turned into the first one's axes the turned plane's strokes lay 63
    # degrees off the drawing's angle (spun) and 77 (spun and aslant).
    assert _turn(left, 45.0) <= 15.0 and _turn(right, 45.0) <= 15.0, (left, right)
    api.remove([first, turned])
    assert GRAIN_TURN_ATTRIBUTE not in turned.keys() and GRAIN_TURN_ATTRIBUTE not in first.keys()


def test_a_flat_figure_seen_off_the_cameras_axis_keeps_its_strokes_to_scale(bpy_module, tmp_path):
    """A user's own table top in charcoal (a flat face, not the add-on's ground), seen along one
    ray by a low camera looking straight at the spot and by one whose axis is 7.5 degrees higher:
    off the axis the plane is stretched up the frame (by |N.V| / |N.A|), and its strokes with it,
    unless they are drawn to scale as the ground's are."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    from charcoal.charcoal_addon import api

    size = 192
    scene, table, camera = _flat_plane(bpy_module, size=size)
    table.rotation_euler, table.location = (0.0, 0.0, 0.0), (0.0, 0.0, -1.0)  # level, under the view
    camera.location = (0.0, -9.0, 0.55)
    spot = Vector((0.0, -3.4, -1.0))
    heights = {}
    for tilt in (8.0, 15.5):
        camera.rotation_euler = (math.radians(90.0 - tilt), 0.0, 0.0)
        bpy_module.context.view_layer.update()
        api.apply([table], **FLAT_TONE, direction_variety=0.0, size_variety=0.0)  # laid from this view
        image = render(tmp_path, f"tilt{tilt}", scene)
        at = world_to_camera_view(scene, camera, spot)
        row, column = round((1.0 - at.y) * size), round(at.x * size)
        heights[tilt] = half_lag(image[row - 12:row + 13, column - 40:column + 41], 0, 1)
    # Marks 2.25 and 1.22 px tall before flat faces were drawn to scale, 1.22 and 1.14 after.
    assert heights[8.0] / heights[15.5] < 1.3, heights


def test_the_underlayer_greys_the_gaps_between_the_strokes_in_the_darks(lit_sphere, tmp_path):
    """Darks are built up, not stencilled: under the strokes a tone is laid where the tone is
    dark, so the gaps between strokes there are grey rather than bare paper (viewers: "sharp-edged
    light islands inside the darks"); the lights are left as they were."""
    from charcoal.charcoal_addon import api

    scene, obj, sun = lit_sphere
    # The smooth tone (unbanded): in the banded style's darkest band every stroke is drawn, so
    # there are no gaps for the underlayer to grey.
    mat = api.apply([obj], preset="lightly_shaded", light="sun", sun=sun.name, underlayer=0.0, banding=0.0,
                    gamma=1.8, paper_light=0.6, tone_jitter=0.0)
    api.configure(mat, stage="enhanced")
    enhanced = render(tmp_path, "enhanced", scene)
    api.configure(mat, stage="final")
    stencilled = render(tmp_path, "no_underlayer", scene)
    api.configure(mat, underlayer=0.8)
    built_up = render(tmp_path, "underlayer", scene)
    inside = _inside_disc(enhanced.shape, shrink=0.95)
    paper_light = api.settings_of(mat).paper_light
    darks = inside & (enhanced < 0.3 * paper_light)
    lights = inside & (enhanced > 0.8 * paper_light)
    assert darks.sum() > 200 and lights.sum() > 200
    gaps_before, gaps_after = (stencilled[darks] > 0.7).mean(), (built_up[darks] > 0.7).mean()
    assert gaps_before > 0.015, gaps_before  # without it the darks have paper between the strokes (2%)
    assert gaps_after < 0.3 * gaps_before, (gaps_before, gaps_after)
    assert np.array_equal(built_up[lights], stencilled[lights])
