"""A ground under the figures that shows only their shadows, drawn in charcoal.

A figure floating on white reads as a render. The ground is a large plane at the figures'
lowest point with a Charcoal material in light 'shadow' (node_groups/charcoal_material.py):
where the light reaches it, it is bare paper; in the figures' cast shadow and their contact
shadow it goes through the same tone -> strokes path as the figures, with their style.
Nothing else of the ground is drawn but the table line (the table's back edge behind the
figures, drawn by its material: `table_edge`): it writes no contour pass, so the sheet draws no
line on it, and its border and horizon do not show.

The contact shadow is the shadow of a soft overhead Sun ("Charcoal Contact Light"): it pools
under each figure, darkest where the figure meets the ground, and works with any camera
(EEVEE's Ambient Occlusion node is screen-space: it misses an orthographic view and under
overhangs). It is left out with light 'scene', where it would light the figures too.

The shadow needs a real lamp. A figure lit by 'sun' or 'scene' casts with that Sun; 'key' and
'headlight' are computed in the shader, so a Sun is made for them ("Charcoal Shadow Light"),
parented to the camera along the same view-fixed direction, so the shadow falls where the
drawing's light says. Everything made here is tagged and removed again by `remove`.
"""

from __future__ import annotations

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Matrix, Vector

from ...node_groups.charcoal_material import CONTACT_LIGHT, KEY_LIGHT_VIEW, OPEN_TABLE_SHADE
from .camera import frame_size as camera_frame
from .messages import CharcoalError

GROUND_NAME = "Charcoal Ground"
LIGHT_NAME = "Charcoal Shadow Light"
TAG = "charcoal_ground"  # on every ID made here: the ground object, its mesh, its lamp
# The plane's side, in figure radii: a low camera sees its far edge, where the wall has faded out
# first (charcoal_material.WALL_FAR_FROM); a larger plane only moves that edge nearer the horizon.
SIZE = 60.0
# The ground's operator: open ground (2/3 of the light or more) is bare paper; the cast or the
# contact shadow alone (contact / (1 + contact) of the light: 1/2 at contact 1) a mid-dark 0.3;
# both, where they meet, the darkest.
# Narrow steps: a soft penumbra over a wide step was drawn as sparse marks (part of what viewers
# called "an airbrush-style dot spray" at a shadow's end; the rest is the soft lamps' sampling noise).
# The cast or contact shadow alone at 0.2 lost two-file pairs 0 to 7 ("a dark oval with a smooth,
# hard edge, like a digital fill"), at 0.4 1 to 8 ("pale with only stray marks", session 20).
GROUND_TONES = ((0.0, 0.05), (0.32, 0.05), (0.35, 0.3), (0.635, 0.3), (0.655, 1.0), (1.0, 1.0))
# Degrees from the picture's horizontal. Laid on the table, the strokes fan out towards a
# vanishing point (viewers: "radiate from a point"), yet at 8 degrees, with the table tone drawn
# only near the figures, the cast shadows read as "soft, blended, airbrush-like blobs" and the
# figures as floating on a blank table: 20 degrees and the wide table tone won 16 of 16 (session 14).
# Level strokes (0 degrees: lines parallel to the picture do not converge) lost 14 of 14 decided
# side-by-sides to the fan (session 16): "flat, evenly spaced horizontal dashes that look stamped",
# "a scan-line texture"; the fan read as "strokes swung by a hand". As two-file pairs (session 20):
# 10 degrees lost 0 to 14 ("even horizontal banding like a filter's scanlines"), 30 lost 2 to 5.
GROUND_STROKE_ANGLE = 20.0
# Longer strokes than the figures' (texels): the table laid with a hand's repeated sweep. At the
# figures' 18 viewers saw "the same short dashes at the same angle, as if stamped"; at 40 the longer
# strokes won four side-by-sides of four ("the way a hand repeats a motion", session 12). At 26, as
# two-file pairs: 2 for, 3 against, 11 undecided (session 20).
GROUND_MARK_LENGTH = 40.0
# The most paper light a ground takes from its figures' style: the open table's bare paper is
# held a hair under shade 1 here and there (its lamps' sampling), which a paper light of 1 (toon)
# drew as faint strokes over the whole far table, "short marks scattered in the empty paper" (14% of
# it; 3% at 0.9, under 1% at 0.75). 0.6, lightly shaded's own (the others 0.55-0.65) before it
# and smudged were banded with light strokes up to 0.8: at 0.75 their open table's fade reached
# the frame's corners, at 0.65 it left faint marks (3/255) past the fade (session 19).
GROUND_PAPER_LIGHT = 0.6
# The most smudge a ground takes from its figures' style: a table and its cast shadows are hatched,
# not rubbed. Rubbed as the smudged style's figures are (0.6), the bowl's cast shadow and the
# table tone behind it read as "a soft, airbrushed grey halo with hatching laid on top"; at 0.2
# two viewers shown two-file pairs chose the hatched ground 4 to 0 ("separate strokes with paper
# between them" against "softened into an even grey", session 20).
GROUND_SMUDGE = 0.2
GROUND_JITTER = 0.04  # how ragged a shadow's edge is (more cuts it into bars of the jitter's strokes)
# The table line: how far behind the figures' back (in figure radii) and half its width (pixels).
TABLE_MARGIN, TABLE_LINE_PX = 0.35, 2.6
# Its darkness by default. The drawings with and without it, side by side: 16 of 16 undecided
# ("one side just has an extra edge line that a person or a filter could equally have drawn",
# session 16), though single drawings' viewers name its even width ("ruler-straight"). Broken into
# stretches by a slow wave along it, its pieces read as "a straight line that stops abruptly", "a
# stray short line at the left edge" (two viewers, half the scenes each way: 2.6 and 2.9 against
# 2.75 and 3.0 unbroken). Swelling softly to nothing in stretches instead, and coming in from
# nothing at the side it runs off (charcoal_material.TABLE_SWELL, TABLE_FADE_IN), it won two-file
# pairs 8 to 0, 8 undecided ("lines that fade in and out and stop before the edge", session 21).
TABLE_LINE = 0.85
TABLE_TONE = 0.5  # the open table in the middle of the frame, hatched to tone 0.8 by default
TABLE_TONE_DEPTH = 0.4  # the table's tone at table_tone 1: 0.6 (as a share of the paper light)
# The wall behind the table's back edge, hatched to 1 - 0.8 x WALL_DEPTH (settings.py), 0.5 of the
# paper light, by default: a bare wall lost 16 side-by-sides of 16 to a hatched one (session 15).
WALL = 0.8


def ground_tones(table_tone: float, paper_light: float) -> tuple:
    """The ground's operator curve: GROUND_TONES, with the band of shade the material holds the
    open table at (OPEN_TABLE_SHADE, moved either way by the tone jitter) drawn at the table's
    tone, 1 - TABLE_TONE_DEPTH x table_tone of the paper light, up to just over the band's middle
    and back to bare paper by the jitter's reach above it: the jitter cuts the band's strokes."""
    if table_tone <= 0.0:
        return GROUND_TONES
    table = paper_light * (1.0 - TABLE_TONE_DEPTH * table_tone)
    toned_to, bare_from = OPEN_TABLE_SHADE + GROUND_JITTER / 8, OPEN_TABLE_SHADE + GROUND_JITTER / 2
    return GROUND_TONES[:4] + ((0.655, table), (toned_to, table), (bare_from, 1.0), (1.0, 1.0))
# Radians: the overhead light's spread, how far the contact shadow reaches. Narrow: at 0.8 the
# contact shadow's wide penumbra ended in "a wide spray of loose dots" (the steps of GROUND_TONES
# over a slow gradient); 0.25 won a side-by-side comparison on two scenes (session 7). At 0.08
# (crisper contact crescents) two-file pairs were 16 of 16 undecided (session 20).
CONTACT_ANGLE = 0.25


def is_ground(obj) -> bool:
    return obj is not None and bool(obj.get(TAG))


def figures_bounds(objects) -> tuple:
    """(centre, radius, lowest z) of the objects' world bounding boxes."""
    corners = [obj.matrix_world @ Vector(c) for obj in objects for c in obj.bound_box]
    if not corners:
        raise CharcoalError("the ground needs at least one mesh object to stand under")
    low = Vector((min(c[i] for c in corners) for i in range(3)))
    high = Vector((max(c[i] for c in corners) for i in range(3)))
    centre = (low + high) / 2
    return centre, max((high - low).length / 2, 1e-3), low.z


def _tagged(id_block):
    id_block[TAG] = True
    return id_block


def _plane(scene, centre, radius, z):
    obj = bpy.data.objects.get(GROUND_NAME)
    if obj is not None and not is_ground(obj):
        raise CharcoalError(f"an object named {GROUND_NAME!r} is not Charcoal's ground: rename it first")
    half = SIZE * radius / 2
    verts = [(-half, -half, 0.0), (half, -half, 0.0), (half, half, 0.0), (-half, half, 0.0)]
    if obj is None:
        mesh = _tagged(bpy.data.meshes.new(GROUND_NAME))
        mesh.from_pydata(verts, [], [(0, 1, 2, 3)])
        obj = _tagged(bpy.data.objects.new(GROUND_NAME, mesh))
    else:
        for vertex, co in zip(obj.data.vertices, verts):
            vertex.co = co
        obj.data.update()
    if scene.collection.objects.get(obj.name) is None:
        scene.collection.objects.link(obj)
    obj.location = (centre.x, centre.y, z)
    obj.rotation_euler = (0.0, 0.0, 0.0)
    obj.scale = (1.0, 1.0, 1.0)
    # It only receives: it casts no shadow on the figures, and no picking it by mistake.
    obj.visible_shadow = False
    obj.hide_select = True
    return obj


def _lamp(scene, name):
    """Charcoal's own Sun `name` in `scene` (made if missing)."""
    sun = bpy.data.objects.get(name)
    if sun is not None and not is_ground(sun):
        raise CharcoalError(f"an object named {name!r} is not Charcoal's: rename it first")
    if sun is None:
        sun = _tagged(bpy.data.objects.new(name, _tagged(bpy.data.lights.new(name, "SUN"))))
    if scene.collection.objects.get(sun.name) is None:
        scene.collection.objects.link(sun)
    return sun


def _towards(sun) -> Vector:
    """The world direction towards the Sun (its +Z), from its parent and basis as set now (the
    depsgraph may not have updated matrix_world yet)."""
    matrix = sun.matrix_basis
    if sun.parent is not None:
        matrix = sun.parent.matrix_world @ sun.matrix_parent_inverse @ matrix
    return (matrix.to_3x3() @ Vector((0.0, 0.0, 1.0))).normalized()


def _contact_light(scene, strength: float, sun) -> None:
    """The overhead soft Sun, its energy `strength` x the shadow Sun's light on the ground now
    (so at strength 1 half the light is left in the cast shadow, half in the contact
    shadow, none where they meet); none at strength 0."""
    if strength <= 0:
        _remove_object(bpy.data.objects.get(CONTACT_LIGHT))
        return
    lamp = _lamp(scene, CONTACT_LIGHT)
    lamp.parent = None
    lamp.matrix_world = Matrix.Identity(4)  # +Z up: its light falls straight down
    lamp.data.angle = CONTACT_ANGLE
    facing = max(_towards(sun).z, 0.2)
    lamp.data.energy = strength * sun.data.energy * facing


def _view_light(scene, towards_light_in_view):
    """A Sun parented to the camera whose light comes from `towards_light_in_view` (camera
    space of the shader: x right, y up, z away from the viewer)."""
    camera = scene.camera  # check() made sure there is one
    sun = _lamp(scene, LIGHT_NAME)
    sun.data.energy = 1.0
    sun.data.angle = 0.05  # a slightly soft edge, as a drawn shadow's
    # The shader's camera space looks along +z; the camera object's local space along -z.
    x, y, z = towards_light_in_view
    axis = Vector((x, y, -z)).normalized()
    sun.parent = camera
    sun.matrix_parent_inverse = Matrix.Identity(4)
    sun.matrix_basis = axis.to_track_quat("Z", "Y").to_matrix().to_4x4()
    return sun


def _scene_suns(scene) -> list:
    return [o for o in scene.objects if o.type == "LIGHT" and o.data.type == "SUN" and not is_ground(o)]


def shadow_light(scene, settings):
    """The Sun whose shadows the ground shows, for figures with these settings."""
    if settings.light == "sun":
        return bpy.data.objects[settings.sun]
    if settings.light == "scene":
        return _scene_suns(scene)[0]  # check() made sure there is one
    return _view_light(scene, (0.0, 0.0, -1.0) if settings.light == "headlight" else KEY_LIGHT_VIEW)


def check(scene, objects, settings) -> None:
    """Raise CharcoalError if the ground cannot be made here (before anything is made)."""
    figures_bounds(objects)
    for name in (GROUND_NAME, LIGHT_NAME, CONTACT_LIGHT):
        obj = bpy.data.objects.get(name)
        if obj is not None and not is_ground(obj):
            raise CharcoalError(f"an object named {name!r} is not Charcoal's: rename it first")
    if settings.light in ("key", "headlight") and scene.camera is None:
        raise CharcoalError("the ground's shadow with a key light or headlight needs a scene camera")
    if settings.light == "scene" and not _scene_suns(scene):
        raise CharcoalError("the ground's shadow with light 'scene' needs a Sun light in the scene")


def table_edge(scene, objects, z: float):
    """The table's back edge on the ground at height z: (a, b, c), the world line a x + b y = c
    across the view, TABLE_MARGIN behind the figures, scaled to half a line's width on screen
    now (TABLE_LINE_PX); None where the camera looks (nearly) straight down or there is none."""
    camera = scene.camera
    if camera is None:
        return None
    forward = camera.matrix_world.to_3x3() @ Vector((0.0, 0.0, -1.0))
    across = Vector((forward.x, forward.y))
    if across.length < 0.2:  # from above, a table has no back edge in the picture
        return None
    away = across.normalized()
    corners = [obj.matrix_world @ Vector(c) for obj in objects for c in obj.bound_box]
    centre, radius, _ = figures_bounds(objects)
    back = max(Vector((c.x, c.y)).dot(away) for c in corners) + TABLE_MARGIN * radius
    point = Vector((centre.x, centre.y)) + away * (back - Vector((centre.x, centre.y)).dot(away))
    on_ground = Vector((point.x, point.y, z))
    step = 0.01 * radius
    width, height = camera_frame(scene)
    ends = [world_to_camera_view(scene, camera, on_ground + Vector((away.x, away.y, 0.0)) * t) for t in (0.0, step)]
    pixels = ((ends[1].x - ends[0].x) * width, (ends[1].y - ends[0].y) * height)
    per_unit = (pixels[0] ** 2 + pixels[1] ** 2) ** 0.5 / step
    if ends[0].z <= 0 or per_unit <= 0:  # behind the camera
        return None
    half_width = TABLE_LINE_PX / per_unit
    return (away.x / half_width, away.y / half_width, back / half_width)


def add(scene, objects, settings, contact: float, table_line: float = 0.0, table_tone: float = 0.0,
        wall: float = 0.0):
    """The ground under `objects`; returns (ground object, the settings for its material).
    table_line: how dark the table's back edge is drawn (0: none); table_tone: how much the open
    table in the middle of the frame is hatched (0: bare paper); wall: how dark the wall past the
    table's back edge is hatched (0: bare paper; none where the table has no back edge in the
    picture, as from above)."""
    check(scene, objects, settings)
    centre, radius, low = figures_bounds(objects)
    sun = shadow_light(scene, settings)
    _contact_light(scene, 0.0 if settings.light == "scene" else contact, sun)
    ground = _plane(scene, centre, radius, low)
    # An artist lays a cast shadow as one flat tone, hatched in one direction, flatter than the
    # figures' strokes (the receding plane), darker where the contact shadow joins it; not a
    # rendered penumbra. So three flat tones with steep steps (GROUND_TONES), their edges made
    # ragged by the tone jitter; no cross-hatching, no per-object turn, no turn with the form
    # (a flat ground's normal, seen from above, would turn every stroke level: viewers saw
    # "stacked horizontal rectangular smears"), no underlayer (its broad, soft field under the
    # hatching read, in a cow's cast shadow, as "a smooth airbrushed grey with no strokes") and
    # little rubbing (GROUND_SMUDGE).
    # Always strokes, whatever the figures' grain mode: the paper's exact lookup has no bare paper
    # for the open ground (its lightest row still carries grains), so it would grain the whole
    # background.
    paper_light = min(settings.paper_light, GROUND_PAPER_LIGHT)
    # Its tones are already flat steps: no banding on top (it would move the table's own tone).
    settings = settings.updated(grain_mode="strokes", operator="curve", curve=ground_tones(table_tone, paper_light),
                                banding=0.0, paper_light=paper_light, tone_jitter=GROUND_JITTER,
                                smudge=min(settings.smudge, GROUND_SMUDGE),
                                hatching=0.0, underlayer=0.0, direction_variety=0.0, follow_form=0.0,
                                stroke_angle=GROUND_STROKE_ANGLE, mark_length=GROUND_MARK_LENGTH)
    edge = table_edge(scene, objects, low) if table_line > 0 or wall > 0 else None
    if edge is not None:
        settings = settings.updated(table_line=table_line, table_edge=edge, wall=wall)
    else:
        settings = settings.updated(table_line=0.0, wall=0.0)
    return ground, settings.updated(light="shadow", sun=sun.name, simplify="off")


def _remove_object(obj) -> None:
    if obj is None:
        return
    data = obj.data
    bpy.data.objects.remove(obj)
    if data is not None and data.users == 0:
        (bpy.data.meshes if isinstance(data, bpy.types.Mesh) else bpy.data.lights).remove(data)


def remove(scene=None) -> bool:
    """Delete the ground, its mesh and the lamps made for it (those of `scene`, or of every
    scene). True if any was."""
    made = [o for o in (scene.objects if scene is not None else bpy.data.objects) if is_ground(o)]
    for obj in made:
        _remove_object(obj)
    return bool(made)
