"""The sheet in the compositor: charcoal caught by the paper's tooth, chalk, and the bump.

Per pixel of the rendered frame, in display values (the 'Standard' view transform):

    d      = 1 - luminance                      darkness of the drawing
    dep    = h ^ ((1 - d) / d)                  h: the tooth, uniform in (0, 1)
    d_eff  = d + tooth x (1 - FILLED d) x min(1, LIGHT_TOUCH d) x (dep - d)
                                                charcoal where it is caught (pressed: filled;
                                                touched lightly: less of it on the peaks)
    c_eff  = c + tooth x (h ^ ((1 - c) / c) - c)  c: the material's charcoal_chalk AOV
    sheet  = mix(colour, lum(colour), 1 - l) x bump x l, then mixed towards white by c_eff
             (l: the lightness 1 - d_eff with the contour and the construction lines, each laid
             on the tooth as a line, then compressed under MATTE_KNEE towards MATTE_FLOOR: matte
             darks; the charcoal is black, not the paper's hue)
    out    = mix(frame, sheet, strength)

Before the tooth, the hand's marks (`handled`) add to d: the dust, the finger swipes' smear and
the darks they drag along, and the eraser's dabs that lift it.

With h uniform, mean(h^p) = 1 / (p + 1) = d: the deposit keeps the drawing's mean tone, while a
light passage (d small, p large) darkens only the peaks of the tooth and leaves its valleys
white, and a dark one (p small) fills the valleys too. The same tooth runs through figure and
background, so the strokes break on it. Chalk is laid the same way, on the peaks. The bump is
the paper's section 4.4 relief, 1 - depth x (1 - relief)^2, faded where the charcoal fills the
paper (times the lightness squared, (1 - d_eff)^2), its depth and the sheet's light varied by
a slow noise u (depth x (1 -+ UNEVEN_RELIEF), light x (1 - UNEVEN_LIGHT |2u - 1|)): no sheet
is even. strength 0 returns the frame as it came (a Mix at factor 0), bit for bit.
"""

from __future__ import annotations

import math

from ..textures.handling import DRAG_ANGLE
from .graph import Graph
from .settings_table import PAPER, socket_options

TOOTH_IMAGE_NODE = "Tooth"
WOBBLE_IMAGE_NODE = "Wobble"
HANDLING_IMAGE_NODE = "Handling"
CONSTRUCTION_IMAGE_NODE = "Construction Lines"  # frame-sized, drawn by the add-on (textures/construction.py)
ON_FIGURE = 0.3  # the share of a construction line's darkness left where it crosses a figure
LOST_STRETCH = 0.25  # the share of the outline left out altogether, in stretches
FOUND_BELOW = 0.1  # N.L under which a contour is fully found (the shadow side)
# Chalk: how much the tooth catches, how opaque it is at most, and the most asked of the tooth
# (below 1, so even the fullest chalk breaks on the tooth: viewers took solid chalk for
# "posterized specular highlights"). At 0.6 / 0.8 / 0.8 the highlights were "opaque white strokes
# with sharp edges, like a digital brush, with no chalk grain"; all of it on the tooth (1.0 / 0.7 /
# 0.6) won a side-by-side from either side (session 8), but two viewers of session 12 saw that
# chalk as "blocky white pixel specks", "salt noise, not dabs of chalk": 0.6 of it on the tooth.
# (Faint chalk touched lightly, its tooth share cut as LIGHT_TOUCH cuts charcoal's, against the
# "specks": no difference in 16 of 16 side-by-sides, session 14. At 0.3 on the tooth, smoother:
# lost 16 of 16, though only zoomed in, "smoother, filled highlights, like a digital soft brush";
# the broken chalk "skipping over the paper's grain", session 15.)
CHALK_TOOTH, CHALK_COVER, CHALK_MOST = 0.6, 0.7, 0.6
# How much of a line the tooth breaks, by the line's darkness: LINE_TOOTH + LINE_TOOTH_DARK x
# darkness. A heavy line is the stick dragged over the paper and breaks on it (at 0.3 for every
# line viewers saw "a smooth dark contour of even thickness all the way round, like a digital
# stroke"; the darker lines broken won two side-by-sides); a faint one fades rather than breaking
# into dots (0.45 for every line: faint lines "dissolve into dotted noise rather than a dragged
# line"; 0.8: "a chain of even dots").
LINE_TOOTH, LINE_TOOTH_DARK = 0.15, 0.6
LIGHT_TOUCH = 3.0  # the tooth's full share from darkness 1 / LIGHT_TOUCH; lighter, in proportion
# How much of the tooth the heaviest charcoal fills (tooth share x (1 - FILLED x darkness)): at 0.6
# the darks were "smooth grey with the relief on top"; real darks keep white pits where the
# charcoal skipped the paper's valleys (viewers, session 11).
FILLED = 0.3
UNEVEN_RELIEF = 0.5  # how far the relief's depth strays from the sheet's depth (0.5: half to 1.5 of it)
UNEVEN_LIGHT = 0.03  # how much darker the sheet is where it is least light
MATTE_FLOOR, MATTE_KNEE = 0.1, 0.22  # the drawn lightness under MATTE_KNEE is compressed towards MATTE_FLOOR
# The hand's marks, as darkness at full `Handling`: the dust's haze at most, a swipe's own smear
# on bare paper, the share of the darks' charcoal a swipe carries out, and the share of the
# charcoal an eraser dab lifts. The carried charcoal is the darks' trail along the drag,
# sum r^k d(p - k DRAG_STEP) over 2^DRAG_DOUBLINGS steps (about 60 pixels), by doubling.
# (A numpy mock-up on finished frames at the first values won 14 of 16 two-file pairs, 2
# undecided: "faint smudges and stray marks, which is what handling real charcoal leaves".)
# (At SWIPE_SMEAR 0.2, with the eraser's lift times 1 - d^2, two-file pairs chose them over 0.12
# and 1 - d 5 to 0, 11 undecided: "more visible smudges, like charcoal dust moved by a hand";
# the dust at 0.06 as well was "soft grey blobs with no direction, like an airbrush", session 27.)
DUST, SWIPE_SMEAR, SWIPE_CARRY, ERASE = 0.035, 0.2, 0.8, 0.6
SMEAR_BARE, SMEAR_GAIN = 0.8, 4.0  # a swipe's smear far from any charcoal; full from a mean darkness of 1 / GAIN
DRAG_STEP, DRAG_DOUBLINGS, DRAG_DECAY = 2.0, 5, 0.91
# A finger leaves a film of charcoal on the tooth's peaks and skips its valleys: the smudge's
# darkness times clamp((h - SMEAR_PEAKS_FROM) / SMEAR_PEAKS_SPAN, 0, 1), over that ramp's mean
# (the same mean tone; h is uniform), for SMEAR_ON_PEAKS of it at the default `Tooth` (less below).
# (The sheet's own catch leaves a light passage smooth, LIGHT_TOUCH, and smears laid so were
# "Gaussian-blurred stamps: real charcoal smudges pick up the paper's tooth", session 27.)
# Half of it, over a wide ramp: all of it over 0.3-0.7 was grainy "like real charcoal dust" in
# two-file pairs (16 to 0) yet, one at a time, "faint letter-like marks, a ghost watermark".
SMEAR_PEAKS_FROM, SMEAR_PEAKS_SPAN, SMEAR_ON_PEAKS, SMEAR_FULL_TOOTH = 0.25, 0.5, 0.5, 0.6
EPSILON = 1e-7  # with h <= 0.998, h^(1/EPSILON) is 0: white paper and no chalk deposit nothing


def linear_to_srgb(g: Graph, linear, prefix: str):
    """The sRGB transfer function (exact, piecewise) from Math nodes."""
    low = g.math("MULTIPLY", linear, 12.92, name=f"{prefix} Display Low")
    high = g.math("SUBTRACT", g.math("MULTIPLY", g.math("POWER", linear, 1.0 / 2.4, name=f"{prefix} Root"), 1.055,
                                     name=f"{prefix} Scale Up"), 0.055, name=f"{prefix} Display High")
    is_low = g.math("LESS_THAN", linear, 0.0031308, name=f"{prefix} Is Dark")
    return g.math("MULTIPLY_ADD", is_low, g.math("SUBTRACT", low, high, name=f"{prefix} Low Minus High"), high,
                  name=f"{prefix} Display")


def clamp01(g: Graph, value, name: str):
    """value clamped to [0, 1] by Math nodes (4.x compositors have no Clamp node)."""
    return g.math("MAXIMUM", g.math("MINIMUM", value, 1.0, name=f"{name} Top"), 0.0, name=name)


def _tile(g: Graph, node_name: str, label: str):
    image = g.add("CompositorNodeImage", node_name, label=label)
    # "wrap" and "nearest" are set per Blender version by the builder (compat.NODE_OPTIONS).
    return g.add("CompositorNodeTranslate", f"Tile {node_name}", {"charcoal_wrap": True, "charcoal_nearest": True},
                 "Tile at native pixels", Image=image["Image"], X=0.0, Y=0.0)["Image"]


def tiled(g: Graph, node_name: str, label: str):
    """An image tiled over the frame at its native pixels; returns its grey value."""
    return g.add("CompositorNodeRGBToBW", f"{node_name} Grey", Image=_tile(g, node_name, label))["Val"]


def tiled_channels(g: Graph, node_name: str, label: str):
    """An image of independent channels tiled like `tiled`; returns its Separate Color node."""
    return g.add("CompositorNodeSeparateColor", f"{node_name} Channels", Image=_tile(g, node_name, label))


def caught(g: Graph, amount, tooth_height, tooth, prefix: str):
    """amount + tooth x (h^((1 - amount) / amount) - amount): `amount` caught by the tooth."""
    exponent = g.math("DIVIDE", g.math("SUBTRACT", 1.0, amount, name=f"{prefix} Left"),
                      g.math("MAXIMUM", amount, EPSILON, name=f"{prefix} Floor"), name=f"{prefix} Exponent")
    deposit = g.math("POWER", tooth_height, exponent, name=f"{prefix} Deposit", label="On the tooth")
    return g.math("MULTIPLY_ADD", tooth, g.math("SUBTRACT", deposit, amount, name=f"{prefix} Change"), amount,
                  name=f"{prefix} Caught")


def drag_offsets() -> list:
    """Each doubling's move of the trail, in whole pixels (x right, y up): whole, so that every
    version's Translate moves it alike, whatever its interpolation."""
    ux, uy = math.cos(math.radians(DRAG_ANGLE)), math.sin(math.radians(DRAG_ANGLE))
    return [(round(DRAG_STEP * 2 ** n * ux), round(DRAG_STEP * 2 ** n * uy)) for n in range(DRAG_DOUBLINGS)]


def smear_on_peaks(g: Graph, smudge, tooth_height, tooth):
    """The smudge's darkness, SMEAR_ON_PEAKS of it laid on the tooth's peaks: the same on average."""
    ramp = clamp01(g, g.math("MULTIPLY_ADD", tooth_height, 1.0 / SMEAR_PEAKS_SPAN, -SMEAR_PEAKS_FROM / SMEAR_PEAKS_SPAN,
                             name="Smear Peak Ramp"), "Smear Peaks")
    mean = 1.0 - SMEAR_PEAKS_FROM - 0.5 * SMEAR_PEAKS_SPAN
    textured = g.math("MULTIPLY", g.math("MINIMUM", g.math("MULTIPLY", tooth, 1.0 / SMEAR_FULL_TOOTH,
                                                          name="Smear Tooth Share"), 1.0, name="Smear Tooth"),
                      SMEAR_ON_PEAKS, name="Smear On Peaks Share")
    # 1 + share x (ramp / mean - 1): 1 (an even film) on a sheet with no tooth.
    gain = g.math("MULTIPLY_ADD", textured, g.math("MULTIPLY_ADD", ramp, 1.0 / mean, -1.0, name="Smear Peak Gain"), 1.0,
                  name="Smear Gain")
    return g.math("MINIMUM", g.math("MULTIPLY", smudge, gain, name="Smudge On Peaks"), 1.0, name="Smudge On Tooth")


def handled(g: Graph, darkness, on_frame, tooth_height, tooth):
    """The drawing's darkness with the hand's marks on it (textures/handling.py's tile): dust and
    swipes smear grey on the sheet, a swipe over the darks carries their charcoal along the drag
    (the trail less the darkness already there), and the eraser lifts a share of it all, less
    the heavier the passage.
    `Handling` 0 adds and lifts nothing."""
    amount = g.input("Handling", description="The hand's marks on the sheet (0: a clean sheet)",
                     **socket_options(PAPER, "Handling"))
    marks = tiled_channels(g, HANDLING_IMAGE_NODE, "The hand's marks (tile)")
    swipe, dust, eraser = (g.math("ADD", on_frame, marks[channel], name=f"{label} On Frame")
                           for channel, label in (("Red", "Swipe"), ("Green", "Dust"), ("Blue", "Eraser")))
    # Each doubling adds the trail so far, moved on by its own length and weighted by the decay
    # over that length: after n of them, weights r^k for k < 2^n, each step DRAG_STEP pixels.
    trail = darkness
    for n, (dx, dy) in enumerate(drag_offsets()):
        moved = g.add("CompositorNodeRGBToBW", f"Drag {n} Grey", Image=g.add(
            "CompositorNodeTranslate", f"Drag {n}", {}, "Carried along the drag", Image=trail, X=float(dx),
            Y=float(dy))["Image"])["Val"]
        moved = g.math("ADD", on_frame, moved, name=f"Drag {n} On Frame")
        trail = g.math("MULTIPLY_ADD", moved, DRAG_DECAY ** (2 ** n), trail, name=f"Trail {n}")
    weights = (1.0 - DRAG_DECAY ** (2 ** DRAG_DOUBLINGS)) / (1.0 - DRAG_DECAY)
    upstream = g.math("MULTIPLY", trail, 1.0 / weights, name="Upstream Darkness")
    carried = g.math("MAXIMUM", g.math("SUBTRACT", upstream, darkness, name="Dragged Beyond"), 0.0, name="Dragged")
    # The swipe carries where it is firm. Its own grey smear is the finger's charcoal: heaviest
    # where it came from the drawing, SMEAR_BARE of that far from it. (At 0.3 the margins' smears
    # all but went: two-file pairs chose the sheet with them at full weight 14 to 0, session 26.)
    firm = g.math("MINIMUM", g.math("MULTIPLY", swipe, 1.5, name="Swipe Firmness"), 1.0, name="Swipe Firm")
    dirty = g.math("MINIMUM", g.math("MULTIPLY", upstream, SMEAR_GAIN, name="Finger Charcoal"), 1.0, name="Finger Dirty")
    smear = g.math("MULTIPLY", swipe, g.math("MULTIPLY_ADD", dirty, SWIPE_SMEAR * (1.0 - SMEAR_BARE),
                                              SWIPE_SMEAR * SMEAR_BARE, name="Smear Share"), name="Smear")
    smudge = g.math("MULTIPLY_ADD", dust, DUST, g.math("MULTIPLY_ADD", g.math("MULTIPLY", firm, carried, name="Carried"),
                                                       SWIPE_CARRY, smear, name="Swipe Smudge"), name="Smudge")
    smudge = smear_on_peaks(g, g.math("MULTIPLY", smudge, amount, name="Smudge Here"), tooth_height, tooth)
    # Laid over the drawing as charcoal over charcoal (1 - (1 - d)(1 - s)), then lifted.
    smudged = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", g.math("SUBTRACT", 1.0, darkness, name="Drawn Light"),
                                             g.math("SUBTRACT", 1.0, smudge, name="Smudge Light"), name="Smudged Light"),
                     name="Smudged")
    # The eraser cleans light and middle passages and hardly dents the heaviest charcoal (its share
    # times 1 - d^2): dabs that lifted a dark shadow as much were pale spots, "white flecks" in it.
    erased = g.math("MULTIPLY", g.math("MULTIPLY", eraser, ERASE, name="Erased Share"), amount, name="Erased Here")
    not_heavy = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", smudged, smudged, name="Handled Squared"), name="Not Heavy")
    lift = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", erased, not_heavy, name="Erased Where Light"), name="Eraser Left")
    return g.math("MULTIPLY", smudged, lift, name="Handled Darkness")


def build_edges(g: Graph, tooth_height, tooth, on_frame, wobble):
    """Lost-and-found contour darkness from the material's contour AOV (0 where `Edges` is 0).

    Found where the depth or the normal breaks (silhouettes, creases) on a figure; its weight
    follows the figure's tone there (heavy on the shadow side, `Lit Line` of that on the lit side), drawn as
    three light passes offset by a pixel or two and faded in and out by a slow noise, then
    caught by the tooth, the more the heavier the line. One Sobel filter and no blur: on a
    software compositor each filter or blur costs more than all the Math nodes together.
    wobble: the slow noises' channels (the sheet's own tile, already on the frame). Returns the
    line's darkness and where a figure is (1, from the same pass; 0 on the background and a
    ground)."""
    weight = g.input("Edges", default=0.0, min=0.0, max=1.0, description="Contour weight (0: no contour)")
    geometry = g.input("Contour Geometry", "COLOR", default=(0.0, 0.0, 0.0, 1.0),
                       description="The charcoal_contour AOV: view normal x, y and 1 / depth")
    shade = g.input("Shade", default=1.0, min=0.0, max=1.0, description="The charcoal_shade AOV: N.L")
    # Faint on the lit side, not gone (viewers, twice: "edges vanish wherever the light hits; a
    # person would have drawn the ellipse"); the rubbed style's fainter still (its settings).
    lit = g.input("Lit Line", default=0.5, min=0.0, max=1.0,
                  description="The contour's weight on the lit side, as a share of the shadow side's")
    nearness = g.add("CompositorNodeSeparateColor", "Contour Parts", Image=geometry)["Blue"]
    breaks = g.add("CompositorNodeSeparateColor", "Contour Breaks", Image=g.add(
        "CompositorNodeFilter", "Contour Edges", {"charcoal_sobel": True}, "Sobel", Image=geometry, Fac=1.0)["Image"])
    # Relative depth breaks of 10% or more: Sobel(1 / z) x z. Only on a figure (1 / z > 0): not on
    # the background's side of a silhouette, nor on a ground (its border and horizon are no line).
    on_figure = g.math("GREATER_THAN", nearness, 0.0, name="On A Figure")
    relative = g.math("DIVIDE", breaks["Blue"], g.math("MAXIMUM", nearness, 1e-6, name="Safe Nearness"),
                      name="Relative Depth Break")
    from_depth = clamp01(g, g.math("SUBTRACT", relative, 0.4, name="Depth Threshold"), "Depth Break")
    turn = g.math("ADD", breaks["Red"], breaks["Green"], name="Normal Turn")
    from_normal = clamp01(g, g.math("MULTIPLY", g.math("SUBTRACT", turn, 0.8, name="Normal Threshold"), 0.6,
                                    name="Normal Gain"), "Normal Break")
    sharp = g.math("MULTIPLY", g.math("MAXIMUM", from_depth, from_normal, name="Break"), on_figure, name="Edge")
    # From N.L, not the drawn tone: smooth (no flicker with the strokes under it), and a rim is
    # where the form turns away from the view, so even its lit side has a dark enhanced tone
    # under a light from the front. Lit rims (N.L above FOUND_BELOW + 0.35) lose their line.
    tone = clamp01(g, g.math("MULTIPLY", g.math("SUBTRACT", FOUND_BELOW + 0.35, shade, name="Shade Darkness"),
                             1.0 / 0.35, name="Tone Gain"), "Tone")
    found = g.math("MULTIPLY", weight, g.math("MULTIPLY_ADD", tone, g.math("SUBTRACT", 1.0, lit, name="Found Share"), lit,
                                              name="Lost Or Found"),
                   name="Edge Weight")
    # Weighted where the figure is, then widened a pixel each way, so the line straddles the
    # silhouette (the filters mark only the figure's side), before the passes move it about.
    # The slow noises: where the hand pressed (R, ~8 px) and, along stretches (G, ~40 px), where
    # the line is lost altogether (viewers: "a perfect closed contour of even thickness").
    stretch = g.math("ADD", on_frame, wobble["Green"], name="Stretch On Frame")
    kept = clamp01(g, g.math("MULTIPLY_ADD", stretch, 4.0, -4.0 * LOST_STRETCH, name="Stretch Kept"), "Line Kept")
    weighted = g.math("MULTIPLY", g.math("MULTIPLY", sharp, found, name="Found Edge"), kept, name="Weighted Edge")
    # Widened where the stretch noise is high (up to a pixel each way): 1 to 3 pixels wide.
    breadth = clamp01(g, g.math("MULTIPLY_ADD", stretch, 2.0, -0.3, name="Breadth Gain"), "Line Breadth")
    around = None
    for i, (dx, dy) in enumerate(((1, 0), (-1, 0), (0, 1), (0, -1))):
        moved = g.add("CompositorNodeRGBToBW", f"Edge Widen {i} Grey", Image=g.add(
            "CompositorNodeTranslate", f"Edge Widen {i}", {}, "Widen", Image=weighted, X=float(dx), Y=float(dy))["Image"])
        moved = g.math("ADD", on_frame, moved["Val"], name=f"Edge Widen {i} On Frame")
        around = moved if around is None else g.math("MAXIMUM", around, moved, name=f"Edge Widened {i}")
    edge = g.math("MAXIMUM", weighted, g.math("MULTIPLY", around, breadth, name="Widened By Breadth"), name="Widened Edge")
    # Where the hand pressed: the slow noise, and the noise folded about its middle (|2w - 1|,
    # heavy where the noise is at either extreme), a second pattern from the same sample. (A
    # second, shifted sample would differ on 4.2, whose frame-sized tile wraps at the frame.)
    slow = g.math("ADD", on_frame, wobble["Red"], name="Wobble On Frame")
    other = g.math("ABSOLUTE", g.math("MULTIPLY_ADD", slow, 2.0, -1.0, name="Wobble Centred"), name="Wobble Folded")
    fades = {"pressed": g.math("MULTIPLY_ADD", other, 0.65, 0.35, name="Pressure"),
             "eased": g.math("SUBTRACT", 1.0, other, name="Eased"), "up": slow,
             "down": g.math("SUBTRACT", 1.0, slow, name="Fade Down")}
    lightness = None
    # (dx, dy, share, how the slow noise fades it): the hand's tries at the line, each heavier in
    # some places and lighter or gone in others, so the weight changes along the line.
    # Spread over 2-3 pixels and off the exact silhouette here and there: not a traced hairline.
    # (A fifth pass 6 px off, a "restated" line, was read by two viewers as "a thin, clean traced
    # edge apart from the mass" and "a stray hairline": not kept.)
    # Offsets of a pixel (at 2, the copies read as "doubled, ghosted edges" once the lit side's
    # line was drawn). Two mock-ups in numpy on the finished line, side by side (session 16): the
    # line wandering off the silhouette by a slow 2.5 px displacement, 3 for, 3 against, 10
    # undecided ("a shifted copy"); and lost where both of its sides are dark (a shadow side on
    # its cast shadow, merged as artists do), 4 for, 5 against, 7 undecided ("blob-like masses").
    for i, (dx, dy, share, fade) in enumerate(((0, 0, 0.75, "pressed"), (1, 1, 0.55, "eased"), (1, -1, 0.5, "up"),
                                               (-1, 1, 0.5, "down"))):
        # The fade comes first: a node takes its first input's domain, and a shifted copy's
        # domain would leave a black band along the frame's border.
        copy = edge if i == 0 else g.add("CompositorNodeTranslate", f"Edge Copy {i}", {}, "Offset copy", Image=edge,
                                         X=float(dx), Y=float(dy))["Image"]
        if i:
            copy = g.math("ADD", on_frame, g.add("CompositorNodeRGBToBW", f"Edge Copy {i} Grey", Image=copy)["Val"],
                          name=f"Edge Copy {i} On Frame")
        faded = g.math("MULTIPLY", fades[fade], copy, name=f"Pass {i} Faded")
        pass_light = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", faded, share, name=f"Pass {i}"), name=f"Pass {i} Light")
        lightness = pass_light if lightness is None else g.math("MULTIPLY", lightness, pass_light,
                                                                name=f"Passes To {i}")
    line = g.math("SUBTRACT", 1.0, lightness, name="Line")
    # A line is the stick's edge dragged over the paper: part of it lands on the tooth, the more
    # the heavier the line.
    share = g.math("MULTIPLY_ADD", line, LINE_TOOTH_DARK, LINE_TOOTH, name="Line Tooth Share")
    return caught(g, line, tooth_height, share, "Line"), on_figure


def build_construction(g: Graph, tooth_height, on_frame, on_figure=None):
    """The construction lines' darkness: the add-on's frame-sized image of them (drawn at full
    weight) times `Construction`, laid on the tooth as the contour's line is (a heavier line
    breaks more), so they are charcoal on the paper, not lines over it. Where a figure is (with
    the contour's pass: `on_figure`), only ON_FIGURE of it: an artist's block-in is covered by
    the tone or rubbed out inside the form (drawn across the objects, a viewer named them "cut
    straight through solid objects", session 17)."""
    weight = g.input("Construction", description="Darkness of the construction lines (0: none)",
                     **socket_options(PAPER, "Construction"))
    drawn = g.add("CompositorNodeRGBToBW", "Construction Grey", Image=g.add(
        "CompositorNodeImage", CONSTRUCTION_IMAGE_NODE, label="Construction lines (frame, drawn by the add-on)")["Image"])
    on_frame_lines = g.math("ADD", on_frame, drawn["Val"], name="Construction On Frame")
    if on_figure is not None:
        weight = g.math("MULTIPLY", weight, g.math("MULTIPLY_ADD", on_figure, ON_FIGURE - 1.0, 1.0,
                                                   name="Construction Off Figures"), name="Construction Here")
    line = clamp01(g, g.math("MULTIPLY", on_frame_lines, weight, name="Construction Weighted"), "Construction Line")
    share = g.math("MULTIPLY_ADD", line, LINE_TOOTH_DARK, LINE_TOOTH, name="Construction Tooth Share")
    return caught(g, line, tooth_height, share, "Construction")


def build_sheet(g: Graph, image, strength, depth, relief_grey, edges: bool = False):
    """The sheet's nodes in `g` after the relief (with `edges`, the contour): the frame output."""
    tooth = g.input("Tooth", default=0.6, min=0.0, max=1.0, description="How much of the charcoal the tooth catches")
    colour = g.input("Paper Colour", "COLOR", default=(1.0, 1.0, 1.0, 1.0), description="The sheet (scene linear)")
    chalk = g.input("Chalk", default=0.0, min=0.0, max=1.0, description="White chalk (the charcoal_chalk AOV)")
    chalk_amount = g.input("Chalk Amount", default=0.0, min=0.0, max=1.0,
                           description="How strongly the lights become chalk (toned paper; 0 on white paper)")
    luminance = g.add("CompositorNodeRGBToBW", "Luminance", Image=image)["Val"]
    # A node computes over its first input's domain (5.x): a tile first would crop the frame to
    # the tile's size (and repeat it beyond) once the frame is larger than the tile. So each tile
    # is first added to a zero on the frame's domain, where it is sampled (wrapping) per pixel.
    on_frame = g.math("MULTIPLY", luminance, 0.0, name="Frame Domain")
    # Into [0.002, 0.998]: a texel at exactly 1 (8-bit frame images on 4.2) would catch
    # charcoal and chalk even where there is none.
    height = g.math("MULTIPLY_ADD", g.math("ADD", on_frame, tiled(g, TOOTH_IMAGE_NODE, "Paper tooth (height tile)"),
                                           name="Tooth On Frame"), 0.996, 0.002, name="Tooth Inside")
    relief_grey = g.math("ADD", on_frame, relief_grey, name="Relief On Frame")
    display = linear_to_srgb(g, clamp01(g, luminance, "Clamp Luminance"), "Frame")
    darkness = handled(g, g.math("SUBTRACT", 1.0, display, name="Darkness"), on_frame, height, tooth)
    # Pressed hard, charcoal fills the tooth: the darker the passage, the less of it the tooth
    # breaks up, so the strokes' own direction shows in the darks (viewers saw the darks as "a
    # uniform, directionless speckle fill").
    pressed = g.math("MULTIPLY", tooth, g.math("MULTIPLY_ADD", darkness, -FILLED, 1.0, name="Tooth Left"),
                     name="Tooth Where Pressed")
    # Touched lightly, less of it is caught: the deposit of a light passage is near-black dots on
    # the highest peaks, which every viewer named "salt-and-pepper noise", "lone dots" (session
    # 11). A share, not a cap, so the passage's mean tone is kept.
    touched = g.math("MINIMUM", g.math("MULTIPLY", darkness, LIGHT_TOUCH, name="Light Touch"), 1.0,
                     name="Light Touch Most")
    pressed = g.math("MULTIPLY", pressed, touched, name="Tooth Where Touched")
    charcoal = caught(g, darkness, height, pressed, "Charcoal")
    chalk_wanted = g.math("MINIMUM", g.math("MULTIPLY", clamp01(g, chalk, "Clamp Chalk"), chalk_amount,
                                            name="Chalk Asked"), CHALK_MOST, name="Chalk Wanted")
    # Chalk is drier than charcoal: it sits on the peaks (a larger tooth share) and never covers
    # the paper completely, so the paper's colour shows through it.
    chalk_on = g.math("MULTIPLY", caught(g, chalk_wanted, height, CHALK_TOOTH, "Chalk"), CHALK_COVER, name="Chalk Laid")

    shadow = g.math("POWER", g.math("SUBTRACT", 1.0, relief_grey, name="Shadow"), 2.0, name="Compress Near White")
    lightness = g.math("SUBTRACT", 1.0, charcoal, name="Lightness")
    # The relief shows where the paper is bare and fades where charcoal fills it (viewers saw "the
    # paper texture pressed evenly through every dark area"): its depth times the lightness.
    # Squared: a third of the relief left under a dark passage still read, on toned paper's deeper
    # relief, as "the bump pattern pressed with equal strength through the darkest areas".
    bare = g.math("MULTIPLY", lightness, lightness, name="Bare Share")
    # No sheet is even: its relief shows more in some parts than in others, and it is a little
    # lighter in some (a slow noise; viewers: "a perfectly even emboss pattern, the same in every
    # corner, a texture overlay"). The relief at 1 -+ UNEVEN_RELIEF of `depth` (the same on
    # average: a shallower sheet lost a side-by-side); the light from the same noise folded about
    # its middle (another pattern from the same sample).
    slow = tiled_channels(g, WOBBLE_IMAGE_NODE, "Slow noises (tile)")
    uneven = g.math("ADD", on_frame, slow["Blue"], name="Sheet Uneven")
    depth = g.math("MULTIPLY", depth, g.math("MULTIPLY_ADD", uneven, 2.0 * UNEVEN_RELIEF, 1.0 - UNEVEN_RELIEF,
                                             name="Relief Here"), name="Depth Here")
    bump = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", g.math("MULTIPLY", shadow, depth, name="Shadow Depth"), bare,
                                          name="Relief Where Bare"), name="Bump")
    folded = g.math("ABSOLUTE", g.math("MULTIPLY_ADD", uneven, 2.0, -1.0, name="Uneven Centred"), name="Uneven Folded")
    bump = g.math("MULTIPLY", bump, g.math("MULTIPLY_ADD", folded, -UNEVEN_LIGHT, 1.0, name="Sheet Light"),
                  name="Uneven Bump")
    on_figure = None
    if edges:
        line, on_figure = build_edges(g, height, tooth, on_frame, slow)
        lightness = g.math("MULTIPLY", lightness, g.math("SUBTRACT", 1.0, line, name="Line Lightness"),
                           name="Drawn Lightness")
    lightness = g.math("MULTIPLY", lightness, g.math("SUBTRACT", 1.0, build_construction(g, height, on_frame, on_figure),
                                                     name="Construction Lightness"), name="Blocked-In Lightness")
    # Matte darks: charcoal reflects some light however much of it lies there, so where a line
    # crosses the heaviest charcoal the lightness is compressed from KNEE into [MATTE_FLOOR, KNEE]
    # (l' = max(l, FLOOR + (1 - FLOOR / KNEE) l): the same above KNEE), keeping the tooth's
    # variation instead of clipping it flat. The contour over a shadow side went to 0.03, "close
    # to digital black" (session 18; photographed charcoal's darks are 0.12-0.2).
    lightness = g.math("MAXIMUM", lightness, g.math("MULTIPLY_ADD", lightness, 1.0 - MATTE_FLOOR / MATTE_KNEE,
                                                    MATTE_FLOOR, name="Matte Compressed"), name="Matte Lightness")
    grey = g.math("MULTIPLY", bump, lightness, name="Sheet Grey")
    # Charcoal is a black pigment on the paper, not a tint of it: the denser it lies, the less of
    # the paper's hue is left (multiplied through, the darks of toned paper read as "blue-black",
    # "brown sepia, a colour tint laid over the image"). The paper's own luminance, so the darks
    # keep their depth.
    neutral = g.add("CompositorNodeRGBToBW", "Paper Luminance", Image=colour)["Val"]
    pigment = g.add("ShaderNodeMix", "Charcoal Pigment", {"data_type": "RGBA", "blend_type": "MIX", "clamp_result": False,
                                                          "clamp_factor": True}, "Paper hue under the charcoal",
                    Factor_Float=g.math("SUBTRACT", 1.0, lightness, name="Drawn Darkness"), A_Color=colour,
                    B_Color=neutral)["Result_Color"]
    sheet = g.multiply_colors(pigment, g.srgb_to_linear(grey, "Sheet"), name="On The Paper")
    chalked = g.add("ShaderNodeMix", "Chalk Over", {"data_type": "RGBA", "blend_type": "MIX", "clamp_result": False,
                                                    "clamp_factor": True}, "Chalk over the paper",
                    Factor_Float=chalk_on, A_Color=sheet, B_Color=(1.0, 1.0, 1.0, 1.0))["Result_Color"]
    return g.add("ShaderNodeMix", "Strength Mix", {"data_type": "RGBA", "blend_type": "MIX", "clamp_result": False,
                                                   "clamp_factor": True}, "Frame .. sheet",
                 Factor_Float=strength, A_Color=image, B_Color=chalked)["Result_Color"]
