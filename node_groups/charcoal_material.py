"""The tree of one Charcoal material: its light, grain space, curve and CET around the groups.

    Geometry ─ light stage ─ Shade ─┬──────────────── Charcoal Enhance ── Lookup ── CET image ─┐
                                    └─ Operator Curve ┘        │                             │
    Texture coordinates ─ Grain Mapping ─ Grain Position ──────┘   Charcoal Smudge ◄──────────┘
                                                                         └─ Material Output

The light stage gives N.L for a white model under a white light at infinity, per pixel from
the interpolated normal (the paper's Phong-shaded model without Gouraud banding):
- headlight: L is the direction towards the viewer (Geometry > Incoming);
- sun: L is a Sun object's +Z axis, driven from its matrix, so it follows an animated sun;
- scene: a white Diffuse BSDF through Shader to RGB (EEVEE only): every light, with shadows.
- shadow (a ground under the figures): how much of a Sun's light reaches the surface (its light
  with shadows over its N.L, by Shader to RGB), and of an overhead soft Sun's (the contact
  shadow): 1 where the ground is open, so it stays bare paper and only the shadows are drawn.
"""

from __future__ import annotations

from .charcoal_shader import ENHANCE, SMUDGE
from .charcoal_strokes import STROKES
from .graph import Graph
from .settings import CharcoalSettings
from .settings_table import ENHANCE_NODE, FORM_PLANE_NODE, JITTER_NODE, MAPPING_NODE, VARIETY_NODE, REFLECTED_NODE, SMUDGE_NODE, STROKES_NODE, ZOOM_NODE
from .settings_table import SIZE_VARIETY_NODE
from .settings_table import TABLE_EDGE_NODE, TABLE_ENDS_NODE, TABLE_NODE, WALL_NODE, WALL_PLACE_NODE, WALL_TONE_NODE
from .spec import GraphSpec, Ref

# Node names the add-on looks up (drivers, the panel's curve widget, the image swap).
CURVE_NODE = "Operator Curve"
IMAGE_NODE = "Grain Texture"
STROKE_IMAGE_NODES = ("Strokes Near", "Strokes Far", "Strokes Jitter")
SUN_NODE = "Sun Direction"
SUN_ENERGY_NODE = "Light Energies"
# The overhead soft Sun of a ground's contact shadow, if the file has one (light shadow).
CONTACT_LIGHT = "Charcoal Contact Light"
# The key light's direction (towards the light) in the shader's camera space: left, up, in front
# (42 degrees from the view). Further round, 53 degrees (more of each form in shadow): 6 for, 5
# against, 5 undecided in side-by-sides (session 14), so it stayed.
KEY_LIGHT_VIEW = (-0.45, 0.5, -0.74)
KEY_NODE = "Key Direction"
CAMERA_FOCAL_NODE = "Camera Focal"
CAMERA_TYPE_NODE = "Camera Type"
NOISE_NODE = "Stroke Regions"
OUTPUT_NODE = "Material Output"
# How far (in half-widths of the line) a ground's table line wavers, and how far it bows.
TABLE_WAVER, TABLE_BOW = 1.5, 2.0
# The table line's pressure along its length: a x sin + b x sin + c (clamped to 0..1), two swells
# of different lengths; with these about a tenth of the line is lifted off (a fifth is under 0.2)
# and a sixth pressed fully. (At c = 0.6, a twelfth lifted: once a light table tone kept all its
# marks, session 23, the lifted stretches no longer stood out from the strokes under them.)
TABLE_SWELL = (0.45, 0.35, 0.55)
TABLE_FADE_IN = 0.18  # the share of the frame over which the line comes in from the side it runs off
# The smoothed shading normal a Geometry Nodes modifier writes (object space), if any.
SMOOTH_NORMAL_ATTRIBUTE = "charcoal_normal"
# Faces the Charcoal Form modifier found flat (1; 0 curved, and where there is no modifier).
FLAT_ATTRIBUTE = "charcoal_flat"
# Each object's turn (Euler XYZ, radians; an object custom property) from its own axes to those of
# the object its material's grain plane was laid from: none, (0, 0, 0), on that object itself.
GRAIN_TURN_ATTRIBUTE = "charcoal_grain_turn"
# Float AOVs (view-layer passes) the material writes, for compositing (the paper registers them).
AOVS = ("charcoal_shade", "charcoal_enhanced", "charcoal_grain", "charcoal_tone", "charcoal_chalk")
# A colour AOV for the sheet's contour: the view-space shading normal's x and y, and 1 / depth
# (0 on the background and on a ground, which has no contour). One pass instead of Blender's
# Normal and Z passes, which cost more render time.
CONTOUR_AOV = "charcoal_contour"
# A ground's open table: its shade held at OPEN_TABLE_SHADE (the ground's curve draws it as the
# table's tone) within TABLE_TONE_NEAR of an ellipse of TABLE_TONE_ELLIPSE half-sides about the
# frame's middle (window coordinates), back to 1 over TABLE_TONE_SPAN more. (Held only to 0.3 and
# back over 0.45: "the table mostly blank, the objects float"; see GROUND_STROKE_ANGLE.)
OPEN_TABLE_SHADE, TABLE_TONE_ELLIPSE, TABLE_TONE_NEAR, TABLE_TONE_SPAN = 0.97, (0.5, 0.6), 0.45, 0.6
# A ground's wall, past the table's back edge: hatched at its darkest within WALL_NEAR of an
# ellipse of WALL_ELLIPSE half-sides (times the scene's size, about the scene's centre, near
# (0.5, 0.6) of the frame: settings.wall_place), its reach ragged by the jitter's strokes (up to
# WALL_RAG more), back to paper over WALL_SPAN.
WALL_ELLIPSE, WALL_NEAR, WALL_SPAN, WALL_RAG = (0.8, 0.5), 0.45, 0.6, 0.4
# And back to paper before the ground's own edge (its Generated coordinates: 0 at the middle, 1
# at the edge of its square): from a low camera the far edge of the plane lay across the frame
# under the wall's hatching as a hard line (viewers: "a ruler-straight upper edge on the table
# tone, edge to edge", "a filled rectangle with noise"). Thinned out from WALL_FAR_FROM of the
# way out, gone WALL_FAR_SPAN further, the reach ragged by the jitter's strokes (up to
# WALL_FAR_RAG sooner); far enough out to leave the wall as it was to the eye below it.
WALL_FAR_FROM, WALL_FAR_SPAN, WALL_FAR_RAG = 0.4, 0.45, 0.25
# Near the horizon the far ground is foreshortened into a few rows, and so is that fade: under a
# nearly level camera the hatching still stopped "in a razor-straight horizontal edge". So it
# also thins out by how low the camera's ray runs over the ground there (the sine of its angle,
# the Incoming vector's height): from WALL_LOW_FROM to paper at WALL_LOW_TO, about 4.6 degrees
# of the picture, whatever the foreshortening, each stroke of the jitter's gone up to WALL_LOW_RAG
# of that sooner. (From 0.09, and not ragged, the fade was still a 30-pixel band ending in a
# straight line, "a sharp horizontal top edge, like a mask" to a viewer in four drawings of
# eight; session 17.)
WALL_LOW_FROM, WALL_LOW_TO, WALL_LOW_RAG = 0.11, 0.03, 0.8
FULL_LIGHT_FROM = 0.985  # the shade from which the tone jitter fades out, gone at 1 (see _jittered)
FORESHORTENED_MOST = 0.05  # the least |N.V| and |N.A| a ground's foreshortening is measured with
REGION_PIXELS = 70.0  # the stroke regions' size (150 px did not take the "camouflage" away)


def _shading_normal(g: Graph, geometry):
    """The smoothed normal where a simplify modifier wrote one, else the surface normal."""
    stored = g.add("ShaderNodeAttribute", "Smoothed Normal", {"attribute_type": "GEOMETRY",
                                                              "attribute_name": SMOOTH_NORMAL_ATTRIBUTE})["Vector"]
    world = g.add("ShaderNodeVectorTransform", "Smoothed Normal World",
                  {"vector_type": "VECTOR", "convert_from": "OBJECT", "convert_to": "WORLD"}, Vector=stored)["Vector"]
    length = g.add("ShaderNodeVectorMath", "Smoothed Normal Length", {"operation": "LENGTH"}, Vector=stored)["Value"]
    has = g.math("GREATER_THAN", length, 0.5, name="Has Smoothed Normal")
    # Pick first, normalise after, and transform as a plain vector (a NORMAL transform normalises):
    # normalising the missing attribute's zero vector gives NaN (4.2, Cycles), and a NaN survives
    # a mix factor of 0. (Non-uniform object scale bends the smoothed normal slightly.)
    picked = g.add("ShaderNodeMix", "Pick Normal", {"data_type": "VECTOR", "factor_mode": "UNIFORM",
                                                    "clamp_factor": True},
                   Factor_Float=has, A_Vector=geometry["Normal"], B_Vector=world)["Result_Vector"]
    return g.add("ShaderNodeVectorMath", "Shading Normal", {"operation": "NORMALIZE"}, Vector=picked)["Vector"]


def _light_stage(g: Graph, light: str, geometry, normal):
    if light == "headlight":
        return g.add("ShaderNodeVectorMath", "Headlight N.L", {"operation": "DOT_PRODUCT"},
                     Vector=normal, Vector_001=geometry["Incoming"])["Value"]
    if light == "key":
        # A drawing's key light: fixed to the view, from the upper left and in front, so the
        # lit side's rim stays light and form shadows fall on the lower right.
        key = g.add("ShaderNodeVectorTransform", KEY_NODE, {"vector_type": "VECTOR", "convert_from": "CAMERA",
                                                            "convert_to": "WORLD"}, "Key Light (view space)",
                    Vector=KEY_LIGHT_VIEW)
        return g.add("ShaderNodeVectorMath", "Key N.L", {"operation": "DOT_PRODUCT"},
                     Vector=normal, Vector_001=key["Vector"])["Value"]
    if light == "sun":
        return _sun_shade(g, normal)
    if light == "shadow":
        return _shadow_stage(g, geometry)
    diffuse = g.add("ShaderNodeBsdfDiffuse", "White Diffuse", Color=(1.0, 1.0, 1.0, 1.0), Roughness=0.0,
                    Normal=normal)
    # Shader to RGB gives radiance: a white Lambertian surface under irradiance E reflects
    # E N.L / pi, so times pi a Sun of strength 1 gives exactly N.L. (The colour becomes a
    # float by luminance: white light on white.)
    light = g.add("ShaderNodeShaderToRGB", "Scene Light", Shader=diffuse["BSDF"])["Color"]
    return g.math("MULTIPLY", light, 3.14159265, name="Radiance To Shade", label="x pi")


def _sun_shade(g: Graph, normal):
    sun = g.add("ShaderNodeCombineXYZ", SUN_NODE, label="Sun Direction (driven)", X=0.0, Y=0.0, Z=1.0)
    return g.add("ShaderNodeVectorMath", "Sun N.L", {"operation": "DOT_PRODUCT"},
                 Vector=normal, Vector_001=sun["Vector"])["Value"]


def _shadow_stage(g: Graph, geometry):
    """The share of the light that reaches the surface: 1 in the open, 0 in full shadow.

    Shader to RGB gives the light with shadows, E N.L / pi per lamp for a white Lambertian
    surface; over the light without shadows (each lamp's E N.L, driven) that is the share.
    Two lamps count: the Sun (its cast shadow) and, where the ground has one, an overhead
    soft Sun (its shadow pools under each figure: the contact shadow). The raw surface normal:
    a ground has no small bumps to simplify."""
    diffuse = g.add("ShaderNodeBsdfDiffuse", "Ground Diffuse", Color=(1.0, 1.0, 1.0, 1.0), Roughness=0.0,
                    Normal=geometry["Normal"])
    light = g.add("ShaderNodeShaderToRGB", "Light With Shadows", Shader=diffuse["BSDF"])["Color"]
    energies = g.add("ShaderNodeSeparateXYZ", "Light Energy Parts", Vector=g.add(
        "ShaderNodeCombineXYZ", SUN_ENERGY_NODE, label="Sun, overhead energy (driven)", X=1.0, Y=0.0, Z=0.0)["Vector"])
    facing = g.math("MAXIMUM", _sun_shade(g, geometry["Normal"]), 0.0, name="Sun Facing")
    up = g.math("MAXIMUM", g.add("ShaderNodeSeparateXYZ", "Ground Normal", Vector=geometry["Normal"])["Z"], 0.0,
                name="Overhead Facing")
    unshadowed = g.math("MULTIPLY_ADD", facing, energies["X"], g.math("MULTIPLY", up, energies["Y"], name="Overhead Light"),
                        name="Light Without Shadows")
    radiance = g.math("MULTIPLY", g.math("MAXIMUM", unshadowed, 1e-4, name="Some Light"), 1.0 / 3.14159265,
                      name="Radiance Without Shadows")
    return g.math("MINIMUM", g.math("DIVIDE", light, radiance, name="Light Share"), 1.0, name="Ground Shade")


def _reflected(g: Graph, shade):
    """max(N.L, -r N.L): the far side of the shadow lifted by r (the socket holds -r)."""
    back = g.math("MULTIPLY", shade, 0.0, name=REFLECTED_NODE, label="Reflected (-r)")
    return g.math("MAXIMUM", shade, back, name="Shade With Reflection")


def _object_scale(g: Graph):
    """Each object's own scale (x, y, z), the lengths of its axes carried into the world: a
    shared material's Object coordinates are the mesh's, before the object's scale, so a book
    scaled to (1.4, 0.9, 0.2) had strokes five times shorter up its faces than along them, and
    so had every other object that took the plane and scale from it."""
    lengths = {}
    for axis, unit in zip("XYZ", ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))):
        carried = g.add("ShaderNodeVectorTransform", f"Object {axis} Axis", {"vector_type": "VECTOR",
                        "convert_from": "OBJECT", "convert_to": "WORLD"}, Vector=unit)["Vector"]
        lengths[axis] = g.add("ShaderNodeVectorMath", f"Object {axis} Scale", {"operation": "LENGTH"},
                              Vector=carried)["Value"]
    return g.add("ShaderNodeCombineXYZ", "Object Scale", **lengths)["Vector"]


def _grain_turn(g: Graph):
    """The object's turn into its material's grain plane (GRAIN_TURN_ATTRIBUTE).

    One material has one grain plane: the view plane carried into the space of the object it was
    laid from. Another object sharing it, turned unlike that one, saw its strokes through a plane
    that was not its view: projected from aside, the straight strokes became the plane's sections
    of its surface, rings round the point the projection met it (the eggs' "concentric ring
    target", named by viewers of every round since session 19). Turned first into that object's
    axes, each object is hatched as if from its own view when Charcoal was applied, and still on
    its surface as it moves. An object without the property (0, 0, 0) is not turned."""
    return g.add("ShaderNodeAttribute", "Grain Turn", {"attribute_type": "OBJECT",
                                                        "attribute_name": GRAIN_TURN_ATTRIBUTE})["Vector"]


def _turned_into_plane(g: Graph, vector, turn, name: str):
    return g.add("ShaderNodeVectorRotate", name, {"rotation_type": "EULER_XYZ", "invert": False},
                 Vector=vector, Rotation=turn)["Vector"]


def _grain_position(g: Graph, space: str, object_scale=None, turn=None):
    if space == "uv":
        source = g.add("ShaderNodeUVMap", "Grain UV")["UV"]
    else:
        source = g.add("ShaderNodeTexCoord", "Texture Coordinate")["Window" if space == "screen" else "Object"]
    if space == "object":
        source = g.add("ShaderNodeVectorMath", "Scaled Object Position", {"operation": "MULTIPLY"},
                       Vector=source, Vector_001=object_scale)["Vector"]
        source = _turned_into_plane(g, source, turn, "Position In Plane Axes")
    # Rotation and scale are socket values: the object plane, the UV scale, or the driven frame size.
    return g.add("ShaderNodeMapping", MAPPING_NODE, {"vector_type": "POINT"}, "Grain Mapping (pixels)",
                 Vector=source, Location=(0.0, 0.0, 0.0), Rotation=(0.0, 0.0, 0.0), Scale=(1.0, 1.0, 1.0))["Vector"]


def _table_place(g: Graph, geometry):
    """(offset, side, placed) of a ground's point from the table's back edge: offset, the world
    line a x + b y - c bowed a little over the frame (1 at half the line's width, > 0 behind
    it); side, across the frame (0 .. 1); placed, a phase from where the point lies on the
    ground, so each scene's line differs (a viewer shown six pictures saw "the same template
    line in every one")."""
    at = g.add("ShaderNodeSeparateXYZ", "Table Position", Vector=geometry["Position"])
    flat = g.add("ShaderNodeCombineXYZ", "Table Point", X=at["X"], Y=at["Y"], Z=1.0)["Vector"]
    offset = g.add("ShaderNodeVectorMath", TABLE_EDGE_NODE, {"operation": "DOT_PRODUCT"}, "Table Edge (a, b, -c)",
                   Vector=flat, Vector_001=(0.0, 1.0, 0.0))["Value"]
    # A hand's long line bows a little over its length and is not ruled.
    side = g.add("ShaderNodeSeparateXYZ", "Table Frame Position", Vector=g.add(
        "ShaderNodeTexCoord", "Table Frame Coordinate")["Window"])["X"]
    placed = g.math("MULTIPLY", g.math("ADD", at["X"], at["Y"], name="Table Place"), 0.9, name="Table Place Phase")
    bow = g.math("MULTIPLY", g.math("SINE", g.math("MULTIPLY_ADD", side, 5.0, placed, name="Table Bow Phase"),
                                    name="Table Bow Wave"), TABLE_BOW, name="Table Bow")
    return g.math("ADD", offset, bow, name="Table Line Bowed"), side, placed


def _table_weight(g: Graph):
    """The table line's weight (driven: 0 where a ground has no line)."""
    return g.math("MULTIPLY", 1.0, 0.0, name=TABLE_NODE, label="Table line weight")


def _past_the_table(g: Graph, bowed):
    """0 on the table, 1 past its back edge: from a half-width behind the line's (unwavered)
    middle, fully a half-width further on."""
    return g.clamp(g.math("SUBTRACT", bowed, 1.0, name="Past The Table"), name="Beyond The Table")


def _off_the_table(g: Graph, shade, beyond, weight):
    """The shade lifted to open paper past the table's back edge, where there is one: beyond it
    there is no table for a shadow to fall on (viewers: a cast shadow "pokes up above the table
    line, which makes no physical sense"). The shadow ends under the line."""
    on = g.math("GREATER_THAN", weight, 0.0, name="Table Line On")
    return g.math("MAXIMUM", shade, g.math("MULTIPLY", beyond, on, name="Open Past The Table"), name="Shade On The Table")


def _open_table(g: Graph, shade):
    """The shade of the open table held just under 1 (OPEN_TABLE_SHADE) in the middle of the
    frame, back to 1 towards its edges (an ellipse, TABLE_TONE_NEAR .. + TABLE_TONE_SPAN of its
    half-sides): the ground's curve draws that band as the table's light tone (ground.py,
    `table_tone`), and the tone jitter, moving the shade across the band's end, cuts it into
    broken strokes that thin out towards the frame's edges. Never lighter than the shade: the
    shadows keep their tones. Viewers shown the same drawing with the table bare and toned
    preferred the toned table three times of three from either side ("an artist blocking in the
    table surface"; bare: "a rendered shape with a sketch filter, set on a blank sheet"); faded
    by the distance from the figures on the table instead, it reached the near corners of the
    frame as "speckle, dirt"."""
    frame = g.add("ShaderNodeSeparateXYZ", "Open Table Frame", Vector=g.add("ShaderNodeTexCoord", "Open Table Coordinate")["Window"])
    across = g.math("DIVIDE", g.math("SUBTRACT", frame["X"], 0.5, name="Table Frame X"), TABLE_TONE_ELLIPSE[0], name="Table Across")
    up = g.math("DIVIDE", g.math("SUBTRACT", frame["Y"], 0.5, name="Table Frame Y"), TABLE_TONE_ELLIPSE[1], name="Table Up")
    out = g.math("SQRT", g.math("MULTIPLY_ADD", across, across, g.math("MULTIPLY", up, up, name="Table Up Squared"),
                                name="Table Out Squared"), name="Table Out")
    fade = g.clamp(g.math("MULTIPLY_ADD", out, 1.0 / TABLE_TONE_SPAN, -TABLE_TONE_NEAR / TABLE_TONE_SPAN,
                          name="Table Tone Fades"), name="Table Tone Faded")
    held = g.math("MULTIPLY_ADD", fade, 1.0 - OPEN_TABLE_SHADE, OPEN_TABLE_SHADE, name="Open Table Shade")
    return g.math("MINIMUM", shade, held, name="Shade With Open Table")


def _before_the_ground_ends(g: Graph, wobble, incoming):
    """0 .. 1: how far the wall has faded towards the ground's own edge and towards the horizon
    (see WALL_FAR_FROM, WALL_LOW_FROM)."""
    square = g.add("ShaderNodeSeparateXYZ", "Ground Square", Vector=g.add(
        "ShaderNodeTexCoord", "Ground Coordinate")["Generated"])
    out = [g.math("ABSOLUTE", g.math("MULTIPLY_ADD", square[axis], 2.0, -1.0, name=f"Ground {axis} Centred"),
                  name=f"Ground {axis} Out") for axis in "XY"]
    edge = g.math("MULTIPLY_ADD", wobble, WALL_FAR_RAG, g.math("MAXIMUM", *out, name="Ground Out"),
                  name="Ground Out Ragged")
    far = g.clamp(g.math("MULTIPLY_ADD", edge, 1.0 / WALL_FAR_SPAN, -WALL_FAR_FROM / WALL_FAR_SPAN,
                         name="Wall Far Fades"), name="Wall Far Faded")
    low = g.add("ShaderNodeSeparateXYZ", "Ray Over Ground", Vector=incoming)["Z"]
    low = g.math("MULTIPLY_ADD", low, -1.0 / (WALL_LOW_FROM - WALL_LOW_TO),
                 WALL_LOW_FROM / (WALL_LOW_FROM - WALL_LOW_TO), name="Wall Low Fades")
    low = g.clamp(g.math("MULTIPLY_ADD", wobble, WALL_LOW_RAG, low, name="Wall Low Ragged"), name="Wall Low Faded")
    return g.math("MAXIMUM", far, low, name="Wall Far Or Low")


def _wall(g: Graph, enhanced, beyond, wobble, incoming):
    """The enhanced shade with the wall past the table's back edge hatched in: at its darkest
    (`Wall Tone`, from `wall`) in the middle of the frame, back to paper towards the frame's
    edges over a reach made ragged by the jitter's strokes, so the marks thin out as a hand's
    do; the nested strokes draw it with the figures' own marks. Nothing where `wall` is 0.
    Viewers shown the same drawings with the wall bare and hatched chose the hatched wall 16
    times of 16, in every style ("the background worked in by hand, the pale gourd set off
    against it, a typical charcoal still-life approach"; session 15). Tried and left (session 16):
    its strokes laid on the frame at a diagonal instead of the ground's (3 for, 3 against, 10
    undecided side by side); both stroke directions in regions (a woven, parquet look); a rubbed
    underlayer under its strokes (a smooth grey cloud)."""
    weight = g.math("MULTIPLY", 1.0, 0.0, name=WALL_NODE, label="Wall weight")
    darkest = g.math("MULTIPLY", 1.0, 1.0, name=WALL_TONE_NODE, label="Wall's darkest (enhanced shade)")
    place = g.add("ShaderNodeSeparateXYZ", "Wall Place Parts", Vector=g.add(
        "ShaderNodeCombineXYZ", WALL_PLACE_NODE, label="Centre across, up; size (from the table edge)",
        X=0.5, Y=0.6, Z=1.0)["Vector"])
    frame = g.add("ShaderNodeSeparateXYZ", "Wall Frame", Vector=g.add("ShaderNodeTexCoord", "Wall Coordinate")["Window"])
    across = g.math("DIVIDE", g.math("SUBTRACT", frame["X"], place["X"], name="Wall Frame X"), WALL_ELLIPSE[0],
                    name="Wall Across")
    up = g.math("DIVIDE", g.math("SUBTRACT", frame["Y"], place["Y"], name="Wall Frame Y"), WALL_ELLIPSE[1], name="Wall Up")
    out = g.math("DIVIDE", g.math("SQRT", g.math("MULTIPLY_ADD", across, across, g.math(
        "MULTIPLY", up, up, name="Wall Up Squared"), name="Wall Out Squared"), name="Wall Out Unscaled"),
        place["Z"], name="Wall Out")
    ragged = g.math("MULTIPLY_ADD", wobble, WALL_RAG, out, name="Wall Reach Ragged")
    fade = g.clamp(g.math("MULTIPLY_ADD", ragged, 1.0 / WALL_SPAN, -WALL_NEAR / WALL_SPAN, name="Wall Fades"),
                   name="Wall Faded")
    fade = g.math("MAXIMUM", fade, _before_the_ground_ends(g, wobble, incoming), name="Wall Fade")
    wall = g.math("MULTIPLY_ADD", fade, g.math("SUBTRACT", 1.0, darkest, name="Wall To Paper"), darkest, name="Wall Shade")
    where = g.math("MULTIPLY", beyond, g.math("GREATER_THAN", weight, 0.0, name="Wall On"), name="On The Wall")
    return g.mix(where, enhanced, wall, name="Table Or Wall")


def _table_line(g: Graph, table, weight, wobble):
    """A ground's table line: the lightness (1 - darkness) of the table's back edge behind the
    figures (table: `_table_place`'s), wavering and pressed unevenly by `wobble` (the jitter's
    smeared strokes, 0..1): a drawing's setting, not a rendered horizon. Figures in front hide it."""
    bowed, side, placed = table
    # The scene's own ends (set with the table edge: settings.table_line_ends): flipped, it runs
    # off on the right.
    ends = g.add("ShaderNodeSeparateXYZ", "Table Line End Parts", Vector=g.add(
        "ShaderNodeCombineXYZ", TABLE_ENDS_NODE, label="Runs off right (0/1), lifted at (from the table edge)", X=0.0, Y=0.9556)["Vector"])
    from_start = g.math("MULTIPLY_ADD", ends["X"], g.math("MULTIPLY_ADD", side, -2.0, 1.0, name="Table Side Flipped"),
                        side, name="Table Side From Start")
    wavered = g.math("MULTIPLY_ADD", wobble, TABLE_WAVER, bowed, name="Table Line Wavers")
    across = g.math("ABSOLUTE", g.math("SUBTRACT", wavered, TABLE_WAVER / 2, name="Table Line Centred"),
                    name="Table Line Across")
    on_line = g.clamp(g.math("MULTIPLY_ADD", across, -2.0, 2.0, name="Table Line Core"), name="On Table Line")
    # Lost and found along its length: two slow swells of the hand's pressure, which together lift
    # the stick off in stretches (about a sixth of the line) and press it hardest in others, and
    # the jitter's strokes. (Swelling only between 0.4 and 1, it read as "the same weight from edge
    # to edge, level and unchanging", session 21.)
    slow = g.math("SINE", g.math("MULTIPLY_ADD", side, 11.0, g.math("MULTIPLY", placed, 2.0, name="Table Swell Place"),
                                 name="Table Swell Phase"), name="Table Swell Wave")
    slower = g.math("SINE", g.math("MULTIPLY_ADD", side, 4.3, g.math("MULTIPLY", placed, 3.1, name="Table Swell Place 2"),
                                   name="Table Swell Phase 2"), name="Table Swell Wave 2")
    swell = g.clamp(g.math("MULTIPLY_ADD", slow, TABLE_SWELL[0], g.math("MULTIPLY_ADD", slower, TABLE_SWELL[1],
                                                                         TABLE_SWELL[2], name="Table Swell Slower"),
                           name="Table Swell Sum"), name="Table Swell")
    pressure = g.math("MULTIPLY", g.clamp(g.math("MULTIPLY_ADD", wobble, 1.8, -0.1, name="Table Line Pressure"),
                                          name="Table Pressure"), swell, name="Table Pressed")
    # Off the sheet on one side (faded in there, below); lifted raggedly before the other.
    end = g.math("MULTIPLY_ADD", g.math("SINE", g.math("MULTIPLY", placed, 1.7, name="Table End Place"),
                                        name="Table End Wave"), 0.04, g.math("MULTIPLY", wobble, 0.08,
                                                                            name="Table End Waver"), name="Table End Shift")
    kept = g.clamp(g.math("MULTIPLY", g.math("SUBTRACT", ends["Y"], g.math("ADD", from_start, end, name="Table End"),
                                             name="Table Left To Lift"), 9.0, name="Table Line End"), name="Table Kept")
    # Comes in from nothing at the side it runs off (over TABLE_FADE_IN of the frame, raggedly): at
    # full weight to the sheet's edge it "crosses the whole page" like a rendered horizon.
    fade_in = g.clamp(g.math("MULTIPLY_ADD", from_start, 1.0 / TABLE_FADE_IN, g.math(
        "MULTIPLY_ADD", wobble, -0.4, 0.2, name="Table Fade Waver"), name="Table Fade In Ramp"), name="Table Fade In")
    kept = g.math("MULTIPLY", kept, fade_in, name="Table Kept Both Ends")
    darkness = g.math("MULTIPLY", g.math("MULTIPLY", g.math("MULTIPLY", on_line, pressure, name="Table Line Pressed"),
                                         kept, name="Table Line Drawn"), weight, name="Table Line Darkness")
    return g.math("SUBTRACT", 1.0, darkness, name="Table Line Lightness")


def _jittered(g: Graph, shade, position):
    """shade + (s - 1/2) x jitter, s the smeared strokes of the stroke texture at a quarter of
    the grain's scale: where each tone ends moves by stroke-shaped amounts, so a hard band edge
    (toon's step) comes out ragged, as strokes stopped by hand. One texture fetch (a procedural
    noise here measured 20% of a render on a software GPU)."""
    at = g.add("ShaderNodeVectorMath", "Jitter Position", {"operation": "SCALE"}, Vector=position, Scale=0.25)["Vector"]
    noise = g.add("ShaderNodeTexImage", STROKE_IMAGE_NODES[2], {"interpolation": "Closest", "extension": "REPEAT"},
                  "Jitter strokes", Vector=at)["Alpha"]
    wobble = g.math("MULTIPLY", g.math("SUBTRACT", noise, 0.5, name="Centred Jitter"), 0.0, name=JITTER_NODE,
                    label="Tone jitter")
    # None in full light (a shade from FULL_LIGHT_FROM up to 1): the jitter makes a tone's end
    # ragged, it does not draw on open paper. (A ground's lit paper past the table tone's fade, at
    # shade 1, was jittered down into the curve's last ramp; its few marks were hidden only while
    # the octaves' crossfade lost half of every light tone's marks, session 23.)
    calm = g.clamp(g.math("MULTIPLY_ADD", shade, 1.0 / (1.0 - FULL_LIGHT_FROM), -FULL_LIGHT_FROM / (1.0 - FULL_LIGHT_FROM),
                          name="Full Light"), name="Calm In Full Light")
    wobble = g.math("MULTIPLY", wobble, g.math("SUBTRACT", 1.0, calm, name="Jitter Left"), name="Jitter Here")
    return g.math("ADD", shade, wobble, name="Jittered Shade"), noise


def _turned_per_object(g: Graph, position, form_normal):
    """The grain position (and the normal in its plane) turned about its origin by an angle of
    each object's own (Object Info's random, times the variety): an artist hatches each thing in
    its own direction, not the whole sheet along one diagonal. Constant over an object, so the
    strokes stay straight."""
    random = g.add("ShaderNodeObjectInfo", "Object Info")["Random"]
    angle = g.math("MULTIPLY", g.math("SUBTRACT", random, 0.5, name="Centred Random"), 0.0, name=VARIETY_NODE,
                   label="Direction variety (radians)")
    turned = g.add("ShaderNodeVectorRotate", "Turn Per Object", {"rotation_type": "Z_AXIS", "invert": False},
                   Vector=position, Angle=angle)["Vector"]
    if form_normal is None:
        return turned, None
    return turned, g.add("ShaderNodeVectorRotate", "Turn Form Per Object", {"rotation_type": "Z_AXIS", "invert": False},
                         Vector=form_normal, Angle=angle)["Vector"]


def _form_normal(g: Graph, space: str, normal, object_scale=None, turn=None):
    """The shading normal in the grain's plane (its x, y tell which way the outline runs):
    object grain, the object's normal through the grain plane's rotation and scale (so it stays
    on the surface as the camera moves, like the strokes); screen grain, the view's normal;
    UV grain has no plane (None)."""
    if space == "uv":
        return None
    if space == "screen":
        return g.add("ShaderNodeVectorTransform", "Form View Normal", {"vector_type": "NORMAL", "convert_from": "WORLD",
                                                                        "convert_to": "CAMERA"}, Vector=normal)["Vector"]
    local = g.add("ShaderNodeVectorTransform", "Form Object Normal", {"vector_type": "NORMAL", "convert_from": "WORLD",
                                                                       "convert_to": "OBJECT"}, Vector=normal)["Vector"]
    # In the object's scaled coordinates (those the strokes are laid in) a normal goes by 1 / scale.
    local = g.add("ShaderNodeVectorMath", "Form Scaled Normal", {"operation": "DIVIDE"}, Vector=local,
                  Vector_001=object_scale)["Vector"]
    local = _turned_into_plane(g, local, turn, "Form Normal In Plane Axes")
    return g.add("ShaderNodeMapping", FORM_PLANE_NODE, {"vector_type": "NORMAL"}, "Form Plane (the grain plane)",
                 Vector=local, Location=(0.0, 0.0, 0.0), Rotation=(0.0, 0.0, 0.0), Scale=(1.0, 1.0, 1.0))["Vector"]


def _zoom_octave(g: Graph):
    """log2 of how much smaller the surface is on screen now than when the grain was laid.

    Pixels per world unit now = frame pixels x (lens / sensor / depth) for a perspective camera,
    frame pixels / ortho scale for an orthographic one (both driven from the scene's camera).
    """
    view = g.add("ShaderNodeTexCoord", "Camera Coordinate")["Camera"]
    depth = g.math("ABSOLUTE", g.add("ShaderNodeSeparateXYZ", "View Position", Vector=view)["Z"], name="View Depth")
    camera = g.add("ShaderNodeSeparateXYZ", "Camera Focal Parts", Vector=g.add(
        "ShaderNodeCombineXYZ", CAMERA_FOCAL_NODE, label="Frame px, lens/sensor, 1/ortho (driven)",
        X=1000.0, Y=1.44, Z=0.1)["Vector"])
    ortho = g.add("ShaderNodeCombineXYZ", CAMERA_TYPE_NODE, label="Camera type (driven)", X=0.0, Y=0.0, Z=0.0)
    is_ortho = g.add("ShaderNodeSeparateXYZ", "Camera Type Parts", Vector=ortho["Vector"])["X"]
    perspective = g.math("DIVIDE", camera["Y"], g.math("MAXIMUM", depth, 1e-6, name="Safe Depth"),
                         name="Perspective Per Unit")
    per_unit = g.mix(is_ortho, perspective, camera["Z"], name="Per Unit")
    pixels = g.math("MULTIPLY", camera["X"], per_unit, name="Pixels Per Unit Now")
    return g.math("LOGARITHM", g.math("DIVIDE", 100.0, pixels, name=ZOOM_NODE, label="Pixels per unit when laid / now"),
                  2.0, name="Octave")


def _size_by_region(g: Graph, regions):
    """Octaves by which the strokes are larger (> 0) or finer here: a slow noise, centred, times
    `Size Variety` (driven). A hand's strokes are not one size over a whole figure (viewers:
    "the same size and density of flecks on every surface", "stamped dabs"). Constant where the
    surface is, so the strokes stay put; only their scale differs from region to region."""
    blue = g.add("ShaderNodeSeparateColor", "Size Region Parts", Color=regions)["Blue"]
    # The noise is near 0.5 (about +-0.08): a ramp over +-0.083 spreads it over [-0.5, 0.5].
    ramp = g.add("ShaderNodeMath", "Size Region", {"operation": "MULTIPLY_ADD", "use_clamp": True},
                 Value=blue, Value_001=6.0, Value_002=-2.5)["Value"]
    centred = g.math("SUBTRACT", ramp, 0.5, name="Size Centred")
    return g.math("MULTIPLY", centred, 0.0, name=SIZE_VARIETY_NODE, label="Size variety (octaves)")


def _octaves(g: Graph, octave):
    """(texture scale, blend): the octave split into a whole one (the scale) and the blend to
    the next (the infinite-zoom crossfade: continuous as the octave moves)."""
    whole = g.math("FLOOR", octave, name="Whole Octave")
    blend = g.math("SUBTRACT", octave, whole, name="Octave Blend")
    scale = g.math("POWER", 2.0, g.math("MULTIPLY", whole, -1.0, name="Minus Octave"), name="Octave Scale")
    return scale, blend


def _foreshortened(g: Graph, geometry):
    """Octaves by which strokes on a plane are drawn finer where perspective stretches them.

    Object grain is laid in the view plane (an orthographic projection from the camera when the
    material was set), and the zoom keeps it to scale by depth alone; but off the view's axis a
    ground seen aslant is stretched up the frame by |N.V| / |N.A| (V the ray through the pixel,
    A the camera's axis), so low in a low camera's frame its texels grew to blocks of 3-4 px
    ("blocky, stair-stepped, like compression artefacts" beside a cast shadow, two viewers of
    two). So the octave moves by log2(|N.A| / |N.V|), each floored at FORESHORTENED_MOST.
    On a ground, and on a figure's faces the Charcoal Form modifier found flat (a user's own table
    top or floor drawn in charcoal was stretched the same way); not on a curved surface, which
    turns both dots to 0 together at its rim."""
    facing_ray = g.math("ABSOLUTE", g.add("ShaderNodeVectorMath", "Aslant Facing Ray", {"operation": "DOT_PRODUCT"},
                                          Vector=geometry["Normal"], Vector_001=geometry["Incoming"])["Value"],
                        name="Aslant Facing Ray Abs")
    in_view = g.add("ShaderNodeVectorTransform", "Aslant Normal In View", {"vector_type": "NORMAL", "convert_from": "WORLD",
                                                                            "convert_to": "CAMERA"}, Vector=geometry["Normal"])
    facing_axis = g.math("ABSOLUTE", g.add("ShaderNodeSeparateXYZ", "Aslant Normal View Parts",
                                           Vector=in_view["Vector"])["Z"], name="Aslant Facing Axis")
    stretch = g.math("DIVIDE", g.math("MAXIMUM", facing_axis, FORESHORTENED_MOST, name="Aslant Axis Floor"),
                     g.math("MAXIMUM", facing_ray, FORESHORTENED_MOST, name="Aslant Ray Floor"), name="Aslant Stretch")
    return g.math("LOGARITHM", stretch, 2.0, name="Aslant Octaves")


def _strokes(g: Graph, space: str, enhance, position, one_direction: bool = False, geometry=None, flat=None):
    """The stroke texture at two octaves of the surface, and the Charcoal Strokes group.
    one_direction: no regions of the other direction (a ground's cast shadows, hatched one way);
    with `geometry` (the Geometry node), drawn to scale where perspective stretches it: all over
    (a ground), or by `flat` (a figure's flat faces, from the Charcoal Form modifier)."""
    stroke_position = enhance["Stroke Position"]
    regions = g.add("ShaderNodeTexNoise", NOISE_NODE, {"noise_dimensions": "3D"}, "Stroke Regions",
                    Vector=position, Scale=1.0 / REGION_PIXELS, Detail=0.0)["Color"]
    size = _size_by_region(g, regions)
    # Object grain follows the zoom; screen and UV grain keep one scale (only the regions' sizes).
    octave = g.math("ADD", _zoom_octave(g), size, name="Octave Here") if space == "object" else size
    if geometry is not None and space == "object":
        stretch = _foreshortened(g, geometry)
        if flat is not None:
            stretch = g.math("MULTIPLY", stretch, flat, name="Flat Face Octaves")
        octave = g.math("ADD", octave, stretch, name="Octave Drawn To Scale")
    scale, blend = _octaves(g, octave)
    near_at = g.add("ShaderNodeVectorMath", "Near Position", {"operation": "SCALE"}, Vector=stroke_position,
                    Scale=scale)["Vector"]
    far_at = g.add("ShaderNodeVectorMath", "Far Position", {"operation": "SCALE"}, Vector=near_at, Scale=0.5)["Vector"]
    near, far = (g.add("ShaderNodeTexImage", name, {"interpolation": "Closest", "extension": "REPEAT"}, name,
                       Vector=at) for name, at in zip(STROKE_IMAGE_NODES[:2], (near_at, far_at)))
    return g.add("ShaderNodeGroup", STROKES_NODE, {"node_tree": Ref("node_group", STROKES)},
                 Near=near["Color"], Far=far["Color"], **{
                     "Enhanced Shade": enhance["Enhanced Shade"], "Near Rubbed": near["Alpha"],
                     "Far Rubbed": far["Alpha"], "Octave Blend": blend, "Region": regions,
                     "Following Form": 1.0 if one_direction else enhance["Following Form"]})


def _aov(g: Graph, name: str, value) -> None:
    g.add("ShaderNodeOutputAOV", f"AOV {name}", {"aov_name": name}, Value=value)


def _contour_aov(g: Graph, normal) -> None:
    """(view normal x, view normal y, 1 / depth) into the colour AOV the sheet's contour reads."""
    view_normal = g.add("ShaderNodeVectorTransform", "View Normal", {"vector_type": "NORMAL", "convert_from": "WORLD",
                                                                      "convert_to": "CAMERA"}, Vector=normal)["Vector"]
    view = g.add("ShaderNodeSeparateXYZ", "View Normal Parts", Vector=view_normal)
    at = g.add("ShaderNodeSeparateXYZ", "Contour Position", Vector=g.add("ShaderNodeTexCoord", "Contour Coordinate")["Camera"])
    nearness = g.math("DIVIDE", 1.0, g.math("MAXIMUM", g.math("ABSOLUTE", at["Z"], name="Contour Depth"), 1e-6,
                                            name="Contour Safe Depth"), name="Nearness")
    packed = g.add("ShaderNodeCombineXYZ", "Contour Geometry", X=view["X"], Y=view["Y"], Z=nearness)["Vector"]
    g.add("ShaderNodeOutputAOV", f"AOV {CONTOUR_AOV}", {"aov_name": CONTOUR_AOV}, Color=packed)


def material_spec(settings: CharcoalSettings) -> GraphSpec:
    """The material tree for these settings (its structure depends on light, grain space and
    grain mode)."""
    light, space, mode = settings.structure()
    g = Graph(f"Charcoal material ({light}, {space}, {mode})", tree_type="Material")
    geometry = g.add("ShaderNodeNewGeometry", "Geometry")
    normal = _shading_normal(g, geometry)
    shade = _reflected(g, _light_stage(g, light, geometry, normal))
    object_scale, turn = (_object_scale(g), _grain_turn(g)) if space == "object" else (None, None)
    position = _grain_position(g, space, object_scale, turn)
    table = table_weight = None
    if light == "shadow" and mode == "strokes":
        table, table_weight = _table_place(g, geometry), _table_weight(g)
        beyond = _past_the_table(g, table[0])
        shade = _off_the_table(g, _open_table(g, shade), beyond, table_weight)
    if mode == "strokes":
        shade, wobble = _jittered(g, shade, position)
    curve = g.add("ShaderNodeFloatCurve", CURVE_NODE, label="Operator Curve C", Factor=1.0, Value=shade)
    enhanced = curve["Value"]
    if table is not None:
        enhanced = _wall(g, enhanced, beyond, wobble, geometry["Incoming"])
    lookup = {"Shade": shade, "Curve Shade": enhanced, "Grain Position": position}
    if mode == "strokes":
        lookup["Grain Position"], form = _turned_per_object(g, position, _form_normal(g, space, normal, object_scale, turn))
        if form is not None:  # UV grain has no plane to turn in
            lookup["Form Normal"] = form
            lookup["Flat"] = g.add("ShaderNodeAttribute", "Flat Faces", {"attribute_type": "GEOMETRY",
                                                                        "attribute_name": FLAT_ATTRIBUTE})["Fac"]
    enhance = g.add("ShaderNodeGroup", ENHANCE_NODE, {"node_tree": Ref("node_group", ENHANCE)}, **lookup)
    if mode == "paper":
        # Closest: the CET is already blurred at texel scale and drawn at about a texel per pixel,
        # so bilinear adds little, while EEVEE's mipmapped Linear sampling measured 4-15x slower
        # per render on a software GPU (llvmpipe), where batch renders and CI run.
        image = g.add("ShaderNodeTexImage", IMAGE_NODE, {"interpolation": "Closest", "extension": "REPEAT"},
                      "CET", Vector=enhance["Lookup"])
        grain, rubbed, smudge_shade = image["Color"], image["Color"], enhance["Enhanced Shade"]
    else:
        ground = light == "shadow"
        strokes = _strokes(g, space, enhance, position, one_direction=ground, geometry=geometry,
                           flat=None if ground else lookup.get("Flat"))
        grain, rubbed, smudge_shade = strokes["Strokes"], strokes["Rubbed"], strokes["Smudge Shade"]
        if light != "shadow":  # a ground's open paper is not a light to chalk in
            _aov(g, "charcoal_chalk", strokes["Chalk"])
    if light != "shadow":
        _contour_aov(g, normal)
    if light == "shadow" and mode == "strokes":  # the table line, drawn with the shadows' charcoal
        drawn = _table_line(g, table, table_weight, wobble)
        grain = g.math("MULTIPLY", grain, drawn, name="Grain With Table Line")
        rubbed = g.math("MULTIPLY", rubbed, drawn, name="Rubbed With Table Line")
    smudge = g.add("ShaderNodeGroup", SMUDGE_NODE, {"node_tree": Ref("node_group", SMUDGE)},
                   Grain=grain, Shade=enhance["Shade"], **{
                       "Rubbed Grain": rubbed, "Enhanced Shade": enhance["Enhanced Shade"],
                       "Smudge Shade": smudge_shade})
    g.add("ShaderNodeOutputMaterial", OUTPUT_NODE, {"target": "ALL"}, Surface=smudge["Shader"])
    for name, value in (("charcoal_shade", enhance["Shade"]), ("charcoal_enhanced", enhance["Enhanced Shade"]),
                        ("charcoal_grain", grain), ("charcoal_tone", smudge["Display"])):
        _aov(g, name, value)
    return g.spec()
