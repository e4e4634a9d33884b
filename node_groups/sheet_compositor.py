"""The sheet in the compositor: charcoal caught by the paper's tooth, chalk, and the bump.

Per pixel of the rendered frame, in display values (the 'Standard' view transform):

    d      = 1 - luminance                      darkness of the drawing
    dep    = h ^ ((1 - d) / d)                  h: the tooth, uniform in (0, 1)
    d_eff  = d + tooth x (dep - d)              charcoal where it is caught
    c_eff  = c + tooth x (h ^ ((1 - c) / c) - c)  c: the material's charcoal_chalk AOV
    sheet  = colour x bump x (1 - d_eff), then mixed towards white by c_eff
    out    = mix(frame, sheet, strength)

With h uniform, mean(h^p) = 1 / (p + 1) = d: the deposit keeps the drawing's mean tone, while a
light passage (d small, p large) darkens only the peaks of the tooth and leaves its valleys
white, and a dark one (p small) fills the valleys too. The same tooth runs through figure and
background, so the strokes break on it. Chalk is laid the same way, on the peaks. The bump is
the paper's section 4.4 relief, 1 - depth x (1 - relief)^2. strength 0 returns the frame as it
came (a Mix at factor 0), bit for bit.
"""

from __future__ import annotations

from .graph import Graph

TOOTH_IMAGE_NODE = "Tooth"
WOBBLE_IMAGE_NODE = "Wobble"
LOST = 0.12  # the weight of a contour on the lightest side: faint, not gone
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


def tiled(g: Graph, node_name: str, label: str):
    """An image tiled over the frame at its native pixels; returns its grey value."""
    image = g.add("CompositorNodeImage", node_name, label=label)
    # "wrap" and "nearest" are set per Blender version by the builder (compat.NODE_OPTIONS).
    tile = g.add("CompositorNodeTranslate", f"Tile {node_name}", {"charcoal_wrap": True, "charcoal_nearest": True},
                 "Tile at native pixels", Image=image["Image"], X=0.0, Y=0.0)
    return g.add("CompositorNodeRGBToBW", f"{node_name} Grey", Image=tile["Image"])["Val"]


def caught(g: Graph, amount, tooth_height, tooth, prefix: str):
    """amount + tooth x (h^((1 - amount) / amount) - amount): `amount` caught by the tooth."""
    exponent = g.math("DIVIDE", g.math("SUBTRACT", 1.0, amount, name=f"{prefix} Left"),
                      g.math("MAXIMUM", amount, EPSILON, name=f"{prefix} Floor"), name=f"{prefix} Exponent")
    deposit = g.math("POWER", tooth_height, exponent, name=f"{prefix} Deposit", label="On the tooth")
    return g.math("MULTIPLY_ADD", tooth, g.math("SUBTRACT", deposit, amount, name=f"{prefix} Change"), amount,
                  name=f"{prefix} Caught")


def sobel(g: Graph, image, name: str):
    """Sum over channels of the Sobel gradient magnitude (one Filter node)."""
    edge = g.add("CompositorNodeFilter", name, {"charcoal_sobel": True}, "Sobel", Image=image, Fac=1.0)
    parts = g.add("CompositorNodeSeparateColor", f"{name} Channels", Image=edge["Image"])
    return g.math("ADD", g.math("ADD", parts["Red"], parts["Green"], name=f"{name} RG"), parts["Blue"],
                  name=f"{name} Sum")


def build_edges(g: Graph, darkness, tooth_height, tooth, on_frame):
    """Lost-and-found contour darkness from the Normal and Depth passes (0 where `Edges` is 0).

    Found where the depth or the normal breaks (silhouettes, creases); its weight follows the
    drawing's tone nearby (heavy on the shadow side, LOST on the lit side), drawn as three light
    passes offset by a pixel or two and faded in and out by a slow noise, then caught by the
    tooth, so a faint line breaks into the peaks."""
    weight = g.input("Edges", default=0.0, min=0.0, max=1.0, description="Contour weight (0: no contour)")
    normal = g.input("Normal", "COLOR", default=(0.0, 0.0, 0.0, 1.0), description="The Normal pass")
    depth = g.input("Depth Pass", default=1.0, description="The Depth (Z) pass")
    # Relative depth breaks of 10% or more: Sobel(1 / z) x z. 1 / z is 0 on the background as
    # outside the frame (so the frame's border draws no line); z is capped for the background.
    near_z = g.math("MAXIMUM", depth, 1e-3, name="Depth Near")
    inverse = g.math("DIVIDE", 1.0, near_z, name="Inverse Depth")
    relative = g.math("MULTIPLY", sobel(g, inverse, "Depth Edges"), g.math("MINIMUM", near_z, 1e4, name="Depth Far"),
                      name="Relative Depth Break")
    from_depth = clamp01(g, g.math("SUBTRACT", relative, 0.4, name="Depth Threshold"), "Depth Break")
    from_normal = clamp01(g, g.math("MULTIPLY", g.math("SUBTRACT", sobel(g, normal, "Normal Edges"), 1.0,
                                                       name="Normal Threshold"), 0.5, name="Normal Gain"),
                          "Normal Break")
    sharp = g.math("MAXIMUM", from_depth, from_normal, name="Edge")
    # The filters mark the object's side of a silhouette: a small blur spreads the line over
    # the boundary, a charcoal line's width (2-3 px) rather than a one-pixel rim.
    spread = g.add("CompositorNodeBlur", "Edge Spread", {"charcoal_blur": True}, "Line width", Image=sharp)
    edge = clamp01(g, g.math("MULTIPLY", g.add("CompositorNodeRGBToBW", "Edge Spread Grey",
                                               Image=spread["Image"])["Val"], 2.0, name="Edge Gain"), "Line Width")
    # The tone beside the edge (the background side of a silhouette is white): one small blur.
    near = g.add("CompositorNodeBlur", "Tone Nearby", {"charcoal_blur_wide": True}, "Tone nearby", Image=darkness)
    # Squared: only a passage darker than about half finds its line; lighter ones lose it.
    tone = g.math("POWER", clamp01(g, g.math("MULTIPLY", g.add("CompositorNodeRGBToBW", "Tone Grey",
                                                                Image=near["Image"])["Val"], 2.0, name="Tone Gain"),
                                   "Tone Clamp"), 2.0, name="Tone")
    found = g.math("MULTIPLY", weight, g.math("MULTIPLY_ADD", tone, 1.0 - LOST, LOST, name="Lost Or Found"),
                   name="Edge Weight")
    wobble = g.math("ADD", on_frame, tiled(g, WOBBLE_IMAGE_NODE, "Slow noise (tile)"), name="Wobble On Frame")
    fades = {"whole": None, "up": wobble,
             "down": g.math("SUBTRACT", 1.0, wobble, name="Fade Down")}
    lightness = None
    # (dx, dy, share, how the slow noise fades it): the hand's two or three tries at the line.
    for i, (dx, dy, share, fade) in enumerate(((0, 0, 0.9, "whole"), (2, -1, 0.6, "up"), (-1, 2, 0.6, "down"))):
        # The fade comes first: a node takes its first input's domain, and a shifted copy's
        # domain would leave a black band along the frame's border.
        copy = edge if i == 0 else g.add("CompositorNodeTranslate", f"Edge Copy {i}", {}, "Offset copy", Image=edge,
                                         X=float(dx), Y=float(dy))["Image"]
        if i:
            copy = g.add("CompositorNodeRGBToBW", f"Edge Copy {i} Grey", Image=copy)["Val"]
        faded = copy if fades[fade] is None else g.math("MULTIPLY", fades[fade], copy, name=f"Pass {i} Faded")
        amount = g.math("MULTIPLY", faded, share, name=f"Pass {i} Share")
        pass_light = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", amount, found, name=f"Pass {i}"), name=f"Pass {i} Light")
        lightness = pass_light if lightness is None else g.math("MULTIPLY", lightness, pass_light,
                                                                name=f"Passes To {i}")
    line = g.math("SUBTRACT", 1.0, lightness, name="Line")
    # A line is the stick's edge dragged over the paper: most of it lands on the tooth (more than
    # the sheet's tooth share), so a faint, lost line breaks into the peaks.
    return caught(g, line, tooth_height, 0.8, "Line")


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
    darkness = g.math("SUBTRACT", 1.0, display, name="Darkness")
    charcoal = caught(g, darkness, height, tooth, "Charcoal")
    chalk_wanted = g.math("MULTIPLY", clamp01(g, chalk, "Clamp Chalk"), chalk_amount, name="Chalk Wanted")
    chalk_on = caught(g, chalk_wanted, height, tooth, "Chalk")

    shadow = g.math("POWER", g.math("SUBTRACT", 1.0, relief_grey, name="Shadow"), 2.0, name="Compress Near White")
    bump = g.math("SUBTRACT", 1.0, g.math("MULTIPLY", shadow, depth, name="Shadow Depth"), name="Bump")
    lightness = g.math("SUBTRACT", 1.0, charcoal, name="Lightness")
    if edges:
        line = build_edges(g, darkness, height, tooth, on_frame)
        lightness = g.math("MULTIPLY", lightness, g.math("SUBTRACT", 1.0, line, name="Line Lightness"),
                           name="Drawn Lightness")
    grey = g.math("MULTIPLY", bump, lightness, name="Sheet Grey")
    sheet = g.multiply_colors(colour, g.srgb_to_linear(grey, "Sheet"), name="On The Paper")
    chalked = g.add("ShaderNodeMix", "Chalk Over", {"data_type": "RGBA", "blend_type": "MIX", "clamp_result": False,
                                                    "clamp_factor": True}, "Chalk over the paper",
                    Factor_Float=chalk_on, A_Color=sheet, B_Color=(1.0, 1.0, 1.0, 1.0))["Result_Color"]
    return g.add("ShaderNodeMix", "Strength Mix", {"data_type": "RGBA", "blend_type": "MIX", "clamp_result": False,
                                                   "clamp_factor": True}, "Frame .. sheet",
                 Factor_Float=strength, A_Color=image, B_Color=chalked)["Result_Color"]
