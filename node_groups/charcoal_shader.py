"""The two shared shader groups of the Charcoal material (the paper's Figure 2).

"Charcoal Enhance" is the contrast enhanced model and the grain lookup: it clamps the shade
N.L, applies the operator C (gamma, the material's curve, or a step), and turns the grain
position into the CET coordinate (u along the stroke direction, v = the enhanced shade).

"Charcoal Smudge" takes the CET sample: the grainy strokes, multiplied by the enhanced shade
for smudging, then the output stage switch, encoded for the 'Standard' view transform.

Everything per material (the light, the grain space, the CET image, the operator curve) lives
in the material's own tree around these groups (see charcoal_material.py): one shared group
cannot hold a different image or curve for each material.
"""

from __future__ import annotations

from .graph import Graph
from .settings_table import MATERIAL, socket_options

ENHANCE = "Charcoal Enhance"  # the groups' names (each material's group nodes are named alike)
SMUDGE = "Charcoal Smudge"

# Bump when a group's nodes, links or interface change: saved files with an older group get it
# rebuilt. 2: the inputs' ranges come from the settings table (Stroke Angle got its range).
# 3: Stroke Position output (strokes grain mode), Rubbed Grain and Smudge Shade inputs.
# 4: Form Normal and Follow Form (hatching that turns with the form). 5: Flat (planes keep the angle).
# 6: a flat face is hatched one way (no regions of the second direction on it). 7: Banding.
ENHANCE_VERSION = 7
SMUDGE_VERSION = 3


def _socket(name: str) -> dict:
    """default/min/max of a group input that a setting drives (from its row)."""
    return socket_options(MATERIAL, name)


FORM_STEP = 0.5235988  # 30 degrees: the hatching turns towards the form in whole steps
PLANE_CROSSING = 0.7853982  # 45 degrees: the least angle between a plane's hatching and its outline


def _form_angle(g: Graph, angle):
    """The stroke angle turned towards the outline's direction where a curved surface turns away
    from the view, and away from it on a flat one: an artist's hatching wraps round a form but
    crosses a plane. "Form Normal" is the shading normal in the grain plane (x, y); where it
    faces the view (short x, y) the strokes keep the drawing's angle. "Flat" (the Charcoal Form
    modifier's flat faces) picks the rule.

    Curved: whole steps, not a smooth turn, since the grain position is turned about the plane's
    origin and a smoothly varying angle would shear the strokes; within a step they stay
    straight, and a step's border is where one patch of hatching meets the next.
    Flat: a plane's normal is one, so any turn keeps its strokes straight: they are turned just
    far enough to cross the outline at PLANE_CROSSING or more. Turned along it (or left at an
    object's angle that happened to lie near it), a box's long faces seen obliquely were hatched
    along their long edges, and every viewer called them "wood grain".
    Unlinked (the paper's lookup), the angle is unchanged. Returns the angle and how far the
    main direction holds (0..1: following the form, or on a flat face; for the strokes' regions)."""
    form = g.add("ShaderNodeSeparateXYZ", "Form Normal", Vector=g.input(
        "Form Normal", "VECTOR", default=(0.0, 0.0, 0.0), description="Shading normal in the grain plane"))
    follow = g.input("Follow Form", description="0 one angle, 1 strokes along the outline", **_socket("Follow Form"))
    flat = g.input("Flat", default=0.0, min=0.0, max=1.0, description="1 on a flat face (its hatching crosses it)")
    # (x + 1e-6: atan2(0, 0) is undefined in GLSL, and a normal facing the view straight on has it.)
    away = g.math("ADD", form["X"], 1e-6, name="Normal X Off Zero")
    outline = g.math("ADD", g.math("ARCTAN2", form["Y"], away, name="Normal Angle"), 1.5707963, name="Outline Angle")
    # The turn from the drawing's angle to the outline's, as lines: within +-90 degrees.
    turn = g.math("WRAP", g.math("SUBTRACT", outline, angle, name="Turn To Outline"), 1.5707963, -1.5707963,
                  name="Shortest Turn")
    squared = g.math("MULTIPLY_ADD", form["X"], form["X"], g.math("MULTIPLY", form["Y"], form["Y"],
                                                                   name="Normal Y Squared"), name="Normal XY Squared")
    sideways = g.math("SQRT", squared, name="Sideways")  # 0 facing the view, 1 edge-on
    turning = g.clamp(g.math("MULTIPLY_ADD", sideways, 2.5, -0.6, name="Turning Away"), name="Turning")
    following = g.math("MULTIPLY", turning, follow, name="Following Form")
    curved = g.math("MULTIPLY", following, g.math("SUBTRACT", 1.0, flat, name="Curved Here"), name="Following Curve")
    steps = g.math("ROUND", g.math("DIVIDE", g.math("MULTIPLY", turn, curved, name="Wanted Turn"), FORM_STEP,
                                   name="Turn Steps"), name="Whole Steps")
    # Flat: away from the outline by what the strokes lack of PLANE_CROSSING (0 if they cross enough).
    short = g.math("MAXIMUM", g.math("SUBTRACT", PLANE_CROSSING, g.math("ABSOLUTE", turn, name="Off Outline"),
                                     name="Crossing Short"), 0.0, name="Crossing Lacking")
    side = g.math("SIGN", g.math("ADD", turn, 1e-6, name="Turn Off Zero"), name="Outline Side")
    # A plane's outline direction is well defined unless it faces the view squarely (a steeper
    # ramp than a curve's), and half of Follow Form already crosses it fully.
    seen_aslant = g.clamp(g.math("MULTIPLY", sideways, 8.0, name="Plane Aslant"), name="Plane Seen Aslant")
    crossing_wanted = g.math("MULTIPLY", g.clamp(g.math("MULTIPLY", follow, 2.0, name="Crossing Asked")),
                             g.math("MULTIPLY", seen_aslant, flat, name="Plane Here"), name="Crossing Wanted")
    crossing = g.math("MULTIPLY", g.math("MULTIPLY", short, side, name="Away From Outline"), crossing_wanted,
                      name="Plane Turn")
    turned = g.math("MULTIPLY_ADD", steps, FORM_STEP, angle, name="Curve Angle")
    # A plane is hatched one way, as an artist lays a face: regions of the texture's second
    # direction on a book's front read as dabs every which way ("marble", session 12), and only
    # the main direction is the one turned to cross the outline.
    one_way = g.math("MAXIMUM", following, flat, name="Following Or Flat")
    return g.math("SUBTRACT", turned, crossing, name="Form Angle"), one_way


def _step(g: Graph, x, steps, prefix: str, name: str, label: str):
    """min(floor(x (levels + 1)) / levels, 1): levels + 1 flat tones (textures.operators.Step).
    steps: (levels, levels + 1), shared by the step operator and the bands."""
    levels, levels_plus_one = steps
    floor = g.math("FLOOR", g.math("MULTIPLY", x, levels_plus_one, name=f"{prefix} Scale"), name=f"{prefix} Floor")
    return g.math("MINIMUM", g.math("DIVIDE", floor, levels, name=f"{prefix} Divide"), 1.0, name=name, label=label)


def enhance_spec():
    g = Graph(ENHANCE, version=ENHANCE_VERSION, description="Contrast enhanced shade and CET lookup")
    shade = g.clamp(g.input("Shade", default=0.5, min=0.0, max=1.0, description="Diffuse shade N.L"),
                    name="Clamp Shade", label="Shade N.L")
    curve_shade = g.clamp(g.input("Curve Shade", default=0.5, description="The material's operator curve of the shade"),
                          name="Clamp Curve", label="Curve C(N.L)")
    operator = g.input("Operator", description="0 gamma, 1 curve, 2 step", **_socket("Operator"))
    gamma = g.input("Gamma", **_socket("Gamma"))
    levels = g.input("Levels", **_socket("Levels"))

    # The three operators; all are cheap, so choosing one is a socket value, not a relink.
    powered = g.math("POWER", shade, gamma, name="Gamma Operator", label="x^gamma")
    steps = (levels, g.math("ADD", levels, 1.0, name="Levels Plus One"))
    stepped = _step(g, shade, steps, "Step", name="Step Operator", label="Step")
    picked = g.mix(g.equals(operator, 1, name="Is Curve"), powered, curve_shade, name="Pick Curve")
    # Banding: the smooth operator's tones grouped into levels + 1 (C(N.L) stepped as the step
    # operator steps N.L), mixed in by `Banding`: the tone in planes, each hatched evenly, with
    # a drawn edge between them rather than one smooth ramp of stroke density.
    banded = _step(g, picked, steps, "Band", name="Banded", label="C(N.L) in bands")
    banding = g.input("Banding", **_socket("Banding"))
    grouped = g.mix(banding, picked, banded, name="Grouped Tones")
    enhanced = g.mix(g.equals(operator, 2, name="Is Step"), grouped, stepped, name="Enhanced Shade", label="C(N.L)")

    # Grain coordinates: rotate the grain position by the stroke angle; u runs along it.
    position = g.add("ShaderNodeSeparateXYZ", "Grain Position", Vector=g.input(
        "Grain Position", "VECTOR", default=(0.0, 0.0, 0.0), description="Grain-space position in pixels"))
    angle, following = _form_angle(g, g.input("Stroke Angle", description="Direction of u, radians",
                                              **_socket("Stroke Angle")))
    cos_a, sin_a = g.math("COSINE", angle, name="Cos Angle"), g.math("SINE", angle, name="Sin Angle")
    x, y = position["X"], position["Y"]
    along = g.math("MULTIPLY_ADD", y, sin_a, g.math("MULTIPLY", x, cos_a, name="X Cos"), name="Along Stroke")
    across = g.math("SUBTRACT", g.math("MULTIPLY", y, cos_a, name="Y Cos"),
                    g.math("MULTIPLY", x, sin_a, name="X Sin"), name="Across Stroke")
    scale = g.input("Grain Scale", description="Pixels per CET texel", **_socket("Grain Scale"))
    along_texels = g.math("DIVIDE", along, scale, name="Along Texels")
    across_texels = g.math("DIVIDE", across, scale, name="Across Texels")
    width = g.input("Texture Width", default=512.0, min=2.0)
    height = g.input("Texture Height", default=512.0, min=2.0)
    u = g.math("DIVIDE", along_texels, width, name="U")

    # Stroke length: at a fixed tone the CET varies along u only, so the paper's pure lookup
    # draws endless streaks wherever the shade is flat. Across the strokes,
    # step to the next CET row every `length` texels, cycling through `jitter` rows: strokes
    # then end after about `length` texels and neighbours draw other grains, while the tone
    # moves by at most jitter/2 rows. Math DIVIDE gives 0 for x/0, so jitter 0 is exactly the
    # paper's lookup.
    jitter = g.input("Grain Jitter", description="CET rows cycled across strokes", **_socket("Grain Jitter"))
    length = g.input("Stroke Length", description="Texels before a stroke ends", **_socket("Stroke Length"))
    period = g.math("MULTIPLY", length, jitter, name="Jitter Period")
    phase = g.math("FRACT", g.math("DIVIDE", across_texels, period, name="Jitter Cycles"), name="Jitter Phase")
    offset_rows = g.math("MULTIPLY", g.math("SUBTRACT", phase, 0.5, name="Centre Phase"), jitter, name="Jitter Rows")
    v_raw = g.math("ADD", enhanced, g.math("DIVIDE", offset_rows, height, name="Jitter V"), name="V Jittered")
    # v must not wrap (the darkest row next to the lightest): keep it half a texel inside.
    half = g.math("DIVIDE", 0.5, height, name="Half Texel")
    v = g.clamp(v_raw, half, g.math("SUBTRACT", 1.0, half, name="Top Texel"), name="V")
    lookup = g.add("ShaderNodeCombineXYZ", "Lookup", X=u, Y=v, Z=0.0)
    # The stroke texture is looked up in the plane only (the tone is its threshold).
    stroke_position = g.add("ShaderNodeCombineXYZ", "Stroke Position", X=u,
                            Y=g.math("DIVIDE", across_texels, height, name="Across V"), Z=0.0)

    g.output("Shade", shade)
    g.output("Enhanced Shade", enhanced)
    g.output("Lookup", lookup["Vector"], type="VECTOR")
    g.output("Stroke Position", stroke_position["Vector"], type="VECTOR")
    g.output("Following Form", following)
    return g.spec()


def smudge_spec():
    g = Graph(SMUDGE, version=SMUDGE_VERSION, description="Grainy strokes, smudging and output stage")
    grain = g.input("Grain", default=1.0, min=0.0, max=1.0, description="The CET sample, or the strokes")
    rubbed = g.input("Rubbed Grain", default=1.0, min=0.0, max=1.0,
                     description="What smudging turns the grain into (the grain itself for the paper's CET)")
    enhanced = g.input("Enhanced Shade", default=0.5, min=0.0, max=1.0)
    modulation = g.input("Smudge Shade", default=0.5, min=0.0, max=1.0,
                         description="What smudging multiplies by (the enhanced shade in the paper)")
    shade = g.input("Shade", default=0.5, min=0.0, max=1.0)
    smudge = g.input("Smudge", description="0 grainy strokes, 1 smudged", **_socket("Smudge"))
    stage = g.input("Stage", description="0 final, 1 shade, 2 enhanced, 3 grain", **_socket("Stage"))

    # Smudging: the textured model modulated by the enhanced model, by `smudge`.
    smeared = g.mix(smudge, grain, rubbed, name="Rub Grain")
    amount = g.mix(smudge, 1.0, modulation, name="Smudge Amount")
    final = g.math("MULTIPLY", smeared, amount, name="Smudged", label="Grain x C(N.L)")

    shown = g.mix(g.equals(stage, 1, name="Is Shade Stage"), final, shade, name="Stage Shade")
    shown = g.mix(g.equals(stage, 2, name="Is Enhanced Stage"), shown, enhanced, name="Stage Enhanced")
    shown = g.mix(g.equals(stage, 3, name="Is Grain Stage"), shown, grain, name="Stage Grain")
    display = g.clamp(shown, name="Display Value")

    # A drawing is designed in display values (the paper's framebuffer). Emission is scene
    # linear and the 'Standard' view transform applies the sRGB curve, so undo that curve
    # here: a display value d then lands in the PNG as round(255 d).
    linear = g.srgb_to_linear(display, "sRGB")
    emission = g.add("ShaderNodeEmission", "Emission", Color=linear, Strength=1.0)

    g.output("Shader", emission["Emission"], type="SHADER")
    g.output("Display", display)
    return g.spec()
