"""The shared shader group "Charcoal Strokes": nested charcoal marks from the stroke texture.

The default grain mode. The paper's CET lookup (u, v = C(N.L)) walks across CET rows that share
no grains wherever the shade moves; here the enhanced shade is a threshold instead (see
textures/strokes.py): a texel is charcoal where its stroke threshold is above the tone, so
darker tones only add marks and a moving light redraws almost nothing.

    tone      = clamp(C(N.L) / paper light)          above `Paper Light`: bare paper
    mark      = smoothstep(tone - soft, tone + soft, threshold)
    strokes   = max(main direction, cross-hatching in the darks, broad side-of-stick strokes,
                    an underlayer where the tone is dark)
    value     = 1 - marks x (1 - darkest)            matte darks, never pure black
    rubbed    = the tone, streaked by the blurred field, laid only in the rub's broad strokes
                (the broad field over the tone)      smudged passages keep their strokes

The texture is sampled at two octaves of the surface position ("Near", "Far", crossfaded by
`Octave Blend` as infinite-zoom textures do, the threshold fields as a union so the tone holds)
so strokes keep their width on screen while they stay on the surface. A low-frequency noise
("Region") picks the main stroke direction per region and where broad strokes sit, so no single
texture covers the whole figure alike.
"""

from __future__ import annotations

from .graph import Graph
from .settings_table import MATERIAL, socket_options

STROKES = "Charcoal Strokes"  # the group, and its node in each material
STROKES_VERSION = 11  # 2: chalk laid in strokes; 3: softer chalk, sharper regions; 4: chalk in broad strokes,
# Following Form; 5: an underlayer in the darks, the smudge streaked, chalk along the strokes; 6: the rub a soft
# ramp (no blobs), chalk gathered in the brightest part;
# 7: chalk hatched along the main strokes; 8: the rub nearly even (its streaks at 0.2, the smudge's at +-0.15);
# 9: the deepest shadows pressed towards the heaviest charcoal in streaks (Deep Press); 10: rubbed in broad strokes;
# 11: the octaves' stroke fields joined as a union (the tone holds as the camera dollies)
# The tone under which the underlayer is laid (growing to `Underlayer` at 0). Laid instead as the
# broad field's soft strokes, nested by the tone, so no smooth ramp is left under the darks: each
# of two viewers shown half the scenes one way and half the other scored both alike (2.5 and 2.5;
# 2.25 smooth, 2.0 in strokes; session 16).
UNDER_BELOW = 0.75
PRESS_BELOW = 0.5  # the tone under which the hand presses harder (fully at 0, by `Deep Press`)
PRESS_FROM = 0.35  # the rubbed field's value from which a streak is pressed (fully 0.25 above)
# How far the rubbed field's streaks spread the rubbed tone about its mean, and the smudge's
# darkening about its own (+- this): at 1.5 and 0.7 the rub was light grey with dark soft dabs,
# which every viewer of a smudged flat box called "marble" (sessions 9-11); nearly even, the rub
# reads as charcoal rubbed in, the strokes on top and the tooth's pits keep it from an airbrush
# gradient.
RUB_SPREAD = 0.2
SMUDGE_STREAKS = 0.15
RUB_EDGE = 1.0 / 3.0  # the tone range over which a rubbed stroke's edge fades (the broad field's, over the tone)
CHALK_MOST_STROKES = 0.8  # the share of the main field's strokes laid in chalk at full light


def _unit(g: Graph, operation: str, a, b, c=None, name: str = "", label: str = ""):
    """A Math node with its result clamped to [0, 1] (the node's own clamp: no extra node)."""
    inputs = {"Value": a, "Value_001": b}
    if c is not None:
        inputs["Value_002"] = c
    return g.add("ShaderNodeMath", name, {"operation": operation, "use_clamp": True}, label or name,
                 **inputs)["Value"]


def _mark(g: Graph, threshold, tone, sharpness, name: str):
    """smoothstep-like ramp: 1 where the threshold is above the tone, over 1/sharpness."""
    over = g.math("SUBTRACT", threshold, tone, name=f"{name} Over Tone")
    # Starts at the tone itself: a texel whose threshold is at or below it stays paper, so the
    # lightest tone (1) is bare paper however soft the edges.
    return _unit(g, "MULTIPLY", over, sharpness, name=name)


def _union_of_octaves(g: Graph, near, far, blend):
    """The two octaves' stroke fields (R, G, B) as a union: max(near^(1 / (1 - b)), far^(1 / b)).

    An infinite-zoom texture crossfades its octaves, but an average of two unrelated threshold
    fields is a third field with fewer extreme values: halfway between octaves a light tone kept
    about half its marks, so as the camera dollied a light passage's charcoal pulsed (a plane at
    tone 0.8 went from 0.045 to 0.10 dark and back over each octave; `tests/test_strokes.py`).
    As a union each texel keeps one octave's own threshold, thinned by the power, and for
    uniformly spread thresholds the share above any tone t stays P = 1 - t^(1-b) t^b = 1 - t:
    the tone holds at every blend (the same plane within 7%), and each mark stays crisp rather
    than a grey ghost of two. The rubbed field (A) is a blur and keeps the plain crossfade."""
    parts = [g.add("ShaderNodeSeparateColor", f"Stroke Fields {name}", Color=octave)
             for name, octave in (("Near", near), ("Far", far))]
    # 1 / max(share, 0.001): at blend 0 the far field's texels go to 0 (x^1000), and near is whole.
    exponents = [g.math("DIVIDE", 1.0, g.math("MAXIMUM", share, 1e-3, name=f"{name} Share Floor"),
                        name=f"{name} Exponent")
                 for name, share in (("Near", g.math("SUBTRACT", 1.0, blend, name="Near Share")), ("Far", blend))]
    fields = {}
    for channel in ("Red", "Green", "Blue"):
        near_part, far_part = (g.math("POWER", part[channel], exponent, name=f"{name} {channel} Thinned")
                               for name, part, exponent in zip(("Near", "Far"), parts, exponents))
        fields[channel] = g.math("MAXIMUM", near_part, far_part, name=f"Octaves {channel}")
    return fields


def strokes_spec():
    g = Graph(STROKES, version=STROKES_VERSION, description="Nested charcoal strokes from the enhanced shade")
    enhanced = g.input("Enhanced Shade", default=0.5, min=0.0, max=1.0, description="C(N.L)")
    near = g.input("Near", "COLOR", default=(0.0, 0.0, 0.0, 1.0), description="Stroke texture at the finer octave")
    near_rubbed = g.input("Near Rubbed", default=0.0, min=0.0, max=1.0)
    far = g.input("Far", "COLOR", default=(0.0, 0.0, 0.0, 1.0), description="Stroke texture at the coarser octave")
    far_rubbed = g.input("Far Rubbed", default=0.0, min=0.0, max=1.0)
    blend = g.input("Octave Blend", default=0.0, min=0.0, max=1.0, description="0 near, 1 far")
    region = g.input("Region", "COLOR", default=(0.5, 0.5, 0.5, 1.0), description="Low-frequency noise per region")
    following = g.input("Following Form", default=0.0, min=0.0, max=1.0,
                        description="Where the hatching keeps its main direction: along the outline, or "
                                    "on a flat face (from Charcoal Enhance)")
    paper_light = g.input("Paper Light", **socket_options(MATERIAL, "Paper Light"),
                          description="Enhanced shade above which the paper is left bare")
    darkest = g.input("Darkest", **socket_options(MATERIAL, "Darkest"), description="Tone of the heaviest charcoal")
    softness = g.input("Softness", **socket_options(MATERIAL, "Softness"), description="Tone range of a mark's edge")
    hatching = g.input("Hatching", **socket_options(MATERIAL, "Hatching"), description="Cross-hatching in the darks")
    underlayer = g.input("Underlayer", **socket_options(MATERIAL, "Underlayer"),
                         description="Darkness of the tone laid under the strokes at the darkest")
    deep_press = g.input("Deep Press", **socket_options(MATERIAL, "Deep Press"),
                         description="How hard the deepest shadows are pressed towards the heaviest charcoal")
    smudge_depth = g.input("Smudge Depth", **socket_options(MATERIAL, "Smudge Depth"),
                           description="How far smudging darkens by the enhanced shade")

    fields = _union_of_octaves(g, near, far, blend)
    rubbed_field = g.mix(blend, near_rubbed, far_rubbed, name="Rubbed Field")
    regions = g.add("ShaderNodeSeparateColor", "Regions", Color=region)

    tone = _unit(g, "DIVIDE", enhanced, paper_light, name="Tone", label="Tone (1 = bare paper)")
    sharp = g.math("DIVIDE", 1.0, softness, name="Sharpness")
    # Region masks: the noise is near 0.5 on average; a steep ramp makes patches, not a blend.
    # Where the hatching follows the form, the main field is the one that runs along the outline;
    # on a flat face it is the one turned to cross the outline.
    direction = g.math("MULTIPLY", _unit(g, "MULTIPLY_ADD", regions["Red"], 12.0, -5.5, name="Direction Region"),
                       g.math("SUBTRACT", 1.0, following, name="Free Of Form"), name="Direction Where Free")
    broad_region = _unit(g, "MULTIPLY_ADD", regions["Green"], 5.0, -2.3, name="Broad Region")
    main = g.mix(direction, fields["Red"], fields["Green"], name="Main Field")
    other = g.mix(direction, fields["Green"], fields["Red"], name="Other Field")

    main_marks = _mark(g, main, tone, sharp, "Main Marks")
    # Cross-hatching: the other direction, only in tones below about 0.45.
    hatch_tone = g.math("MULTIPLY", tone, 2.2, name="Hatch Tone")
    hatch = g.math("MULTIPLY", _mark(g, other, hatch_tone, sharp, "Hatch Marks"), hatching, name="Hatching Amount")
    # Broad strokes: the side of the stick, softer edged and lighter.
    broad = _mark(g, fields["Blue"], tone, g.math("MULTIPLY", sharp, 0.5, name="Broad Sharpness"), "Broad Marks")
    broad = g.math("MULTIPLY", g.math("MULTIPLY", broad, broad_region, name="Broad Where"), 0.5, name="Broad Amount")
    marks = g.math("MAXIMUM", g.math("MAXIMUM", main_marks, hatch, name="Marks And Hatching"), broad, name="Strokes")
    # The deepest shadows are filled in between the strokes (charcoal worked into the paper),
    # from the rubbed field so the fill has the strokes' grain, not a smooth gradient.
    fill = g.math("MULTIPLY", _unit(g, "MULTIPLY_ADD", tone, -4.0, 1.4, name="Deep Shadow"),
                  _mark(g, rubbed_field, g.math("MULTIPLY", tone, 0.5, name="Fill Tone"), 4.0, "Fill Marks"),
                  name="Shadow Fill")
    marks = g.math("MAXIMUM", marks, g.math("MULTIPLY", fill, 0.85, name="Fill Amount"), name="Marks")
    # Under the strokes in the darks, a tone laid first (the stick's side, rubbed in), so the gaps
    # between strokes are grey, not paper: viewers saw the gaps of the darks as "sharp-edged light
    # islands, camouflage", tone computed from a render rather than built up with marks. The
    # rubbed field gives it the strokes' grain; the sheet's tooth breaks it into pits.
    grained = g.math("MULTIPLY_ADD", rubbed_field, 0.5, 0.75, name="Under Grain")
    under = _unit(g, "MULTIPLY", g.math("MULTIPLY", _unit(g, "MULTIPLY_ADD", tone, -1.0 / UNDER_BELOW, 1.0,
                                                          name="Under Darks"), grained, name="Grained Under"),
                  underlayer, name="Underlayer")
    marks = g.math("MAXIMUM", marks, under, name="Marks On Underlayer")

    # Rubbed: the tone, 1 - t on average, streaked by the blurred field (k (field - t) + 1 - t, 0 at
    # bare paper): charcoal dragged along the strokes, and the strokes stay on top. (A steep ramp
    # of the blurred field, as before, cut it into blobs: "camouflage", "flame-shaped patches".)
    rubbed_marks = _unit(g, "MULTIPLY_ADD", g.math("SUBTRACT", rubbed_field, tone, name="Rubbed Over Tone"), RUB_SPREAD,
                         g.math("SUBTRACT", 1.0, tone, name="Rubbed Mean"), name="Rubbed Marks")
    # Rubbed in strokes: a finger or stump lays the rub in broad strokes of its own, more of them
    # the darker the passage (the broad field over the tone, nested, soft-edged over RUB_EDGE of
    # it), with the strokes on paper between them. Rubbed all over, a smudged sphere was "a smooth,
    # almost airbrushed gradient"; in strokes, two-file pairs of all eight look-kit scenes in the
    # smudged style chose it 13 to 0, 3 undecided ("visible, varied hand strokes", session 22).
    cover = _unit(g, "MULTIPLY_ADD", g.math("SUBTRACT", fields["Blue"], tone, name="Rub Over Tone"), 1.0 / RUB_EDGE,
                  0.5, name="Rubbed Here")
    rubbed = g.math("MAXIMUM", g.math("MULTIPLY", marks, 0.8, name="Strokes Under Rub"),
                    g.math("MULTIPLY", g.math("MULTIPLY", rubbed_marks, cover, name="Rub Where"), 0.85,
                           name="Rub Amount"), name="Rubbed")

    # (The rub left out of the lights, so strokes alone draw them: 4 for, 4 against, session 14.)
    # Pressure: a hand presses lighter in light passages and unevenly along the page. Taken from
    # the mark's own threshold (constant along a stroke), not from the tone (which would lay a
    # smooth CG gradient under the marks): strokes that already show in light tones are light
    # grey, the darks add heavier ones. Still nested: a mark never changes once drawn.
    tone_pressure = g.math("MULTIPLY_ADD", g.math("POWER", main, 3.0, name="Light Marks"), -0.45, 1.0,
                           name="Tone Pressure")
    patch_pressure = g.math("MULTIPLY_ADD", fields["Blue"], 0.12, 0.88, name="Patch Pressure")
    heaviest = g.math("SUBTRACT", 1.0, darkest, name="Heaviest")
    weight = g.math("MULTIPLY", g.math("MULTIPLY", tone_pressure, patch_pressure, name="Pressure"), heaviest,
                    name="Charcoal Weight")
    # Pressed hard in the deepest shadows (tone under PRESS_BELOW), along streaks of the rubbed
    # field: there the marks go to the heaviest charcoal, between the streaks they keep their own
    # pressure, so the darks are rich and still broken. Side by side with the unpressed darks this
    # was chosen 11 to 0 (5 undecided), pressed everywhere 16 of 16 ("charcoal is known for velvety
    # blacks", the other side's darks "grey and washed out, more like pencil"; session 14). But
    # pressed everywhere the strokes (about 92% of the texture in the deepest tones) became one flat
    # fill before the sheet: a cast shadow's spread fell from 0.038 to 0.007. The gaps pressed as well
    # split viewers 9 to 9 ("smooth near-black masses"; "heavy passages usually break up").
    streak = _unit(g, "MULTIPLY_ADD", rubbed_field, 4.0, -4.0 * PRESS_FROM, name="Pressed Streaks")
    deepest = _unit(g, "MULTIPLY_ADD", tone, -1.0 / PRESS_BELOW, 1.0, name="Deep Shadow Press")
    pressed = g.math("MULTIPLY", g.math("MULTIPLY", deepest, streak, name="Pressed Here"), deep_press,
                     name="Pressed Share")
    weight = g.math("MULTIPLY_ADD", g.math("SUBTRACT", heaviest, weight, name="Pressure Left"), pressed, weight,
                    name="Pressed Weight")
    strokes = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", marks, weight, name="Stroke Darkness"), name="Strokes Value")
    rubbed_value = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", rubbed, weight, name="Rubbed Darkness"),
                          name="Rubbed Value")
    # What smudging multiplies by: the enhanced shade (the paper's smudge), compressed so the
    # strokes stay visible through it and bare paper stays bare.
    # Rubbed by a finger along the strokes: the darkening follows the rubbed field (mean 1), so the
    # multiply is streaked, not the smooth gradient viewers called "airbrush under a grain filter",
    # and it darkens only where the rub was laid (`cover`).
    streaks = g.math("MULTIPLY_ADD", rubbed_field, 2.0 * SMUDGE_STREAKS, 1.0 - SMUDGE_STREAKS, name="Smudge Streaks")
    smudge_shade = _unit(g, "SUBTRACT", 1.0, g.math("MULTIPLY", g.math("MULTIPLY", g.math(
        "SUBTRACT", 1.0, tone, name="Tone Darkness"), smudge_depth, name="Smudge Darkening"), g.math(
        "MULTIPLY", streaks, cover, name="Streaks Where Rubbed"), name="Streaked Darkening"), name="Smudge Shade")

    # White chalk (on toned paper) where the shade is above the paper light: 0 at it, 1 at full light.
    light = _unit(g, "DIVIDE", g.math("SUBTRACT", enhanced, paper_light, name="Above Paper Light"),
                  g.math("SUBTRACT", 1.0001, paper_light, name="Light Range"), name="Chalk Light")
    # Hatched: chalk strokes in the main field's direction, more of them the lighter the passage
    # (0.8 of them at full light), so the lights read as strokes laid with the stick. Chalk from
    # the broad field read as "posterized specular highlights" (islands with the highlight's edge)
    # and, gathered in the brightest part (the light squared), as "glossy photographic glints";
    # hatched strokes beat the gathered chalk in a side-by-side comparison (session 7).
    chalk = _mark(g, main, g.math("SUBTRACT", 1.0, g.math("MULTIPLY", light, CHALK_MOST_STROKES, name="Chalk Strokes Asked"),
                                  name="Chalk Tone"),
                  g.math("MULTIPLY", sharp, 0.25, name="Chalk Sharpness"), "Chalk")

    g.output("Strokes", strokes)
    g.output("Rubbed", rubbed_value)
    g.output("Smudge Shade", smudge_shade)
    g.output("Tone", tone)
    g.output("Chalk", chalk)
    return g.spec()
