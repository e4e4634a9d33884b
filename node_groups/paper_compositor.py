"""The compositor group "Charcoal Paper": the paper's 2D bump map on the rendered frame.

"After rendering the textured model, we use the hardware accelerated alpha blending to bump map
the paper texture on the rendered frame" (section 4.4). The relief image (an embossed noise,
full range) tiles the frame at its native pixel size, so the paper keeps its grain when the
model or camera moves, or the resolution changes. Each pixel is multiplied by

    bump = 1 - strength x depth x (1 - relief)^2

in display values, so a white background lands in [1 - depth, 1] and strength 0 changes
nothing. The multiply happens on scene-linear values: bump goes through the inverse sRGB curve
first (the 'Standard' view transform applies the curve again).
"""

from __future__ import annotations

from dataclasses import asdict

from ..textures import PaperSpec
from .graph import Graph
from .settings_table import PAPER, PAPER_NODE, socket_options, table_fields

PAPER_GROUP = "Charcoal Paper"
PAPER_VERSION = 2  # 2: Depth's default from the settings table (0.2)
PAPER_IMAGE_NODE = "Paper"


def paper_spec():
    g = Graph(PAPER_GROUP, "CompositorNodeTree", PAPER_VERSION, "Paper bump map on the frame")
    image = g.input("Image", "COLOR", default=(1.0, 1.0, 1.0, 1.0), description="The rendered frame")
    strength = g.input("Strength", description="0 leaves the frame unchanged", **socket_options(PAPER, "Strength"))
    depth = g.input("Depth", description="How far the relief darkens white", **socket_options(PAPER, "Depth"))
    paper = g.add("CompositorNodeImage", PAPER_IMAGE_NODE, label="Paper relief (tile)")
    # "wrap" and "nearest" are set per Blender version by the builder (compat.NODE_OPTIONS).
    tiled = g.add("CompositorNodeTranslate", "Tile Paper", {"charcoal_wrap": True, "charcoal_nearest": True},
                  "Tile at native pixels", Image=paper["Image"], X=0.0, Y=0.0)
    relief = g.add("CompositorNodeRGBToBW", "Relief", Image=tiled["Image"])["Val"]
    # Squaring the shadow keeps most of the sheet near white with darker pits of tooth, as
    # paper looks, instead of a relief centred on mid grey (still in [1 - depth, 1]).
    shadow = g.math("POWER", g.math("SUBTRACT", 1.0, relief, name="Shadow"), 2.0, name="Compress Near White")
    amount = g.math("MULTIPLY", g.math("MULTIPLY", shadow, depth, name="Shadow Depth"), strength, name="Bump Amount")
    bump = g.math("SUBTRACT", 1.0, amount, name="Bump", label="Bump (display)")
    bump_linear = g.srgb_to_linear(bump, "Bump")
    out = g.multiply_colors(image, bump_linear, name="Emboss", label="Frame x bump")
    g.output("Image", out, type="COLOR")
    return g.spec()


@table_fields(PAPER)
class PaperSettings:
    """The paper of one scene: one field per row of `settings_table.PAPER`."""

    def __post_init__(self):
        self.texture_spec()  # checks coarseness against the tile (at most tile / 8)

    def texture_spec(self) -> PaperSpec:
        """The relief tile at full range (depth 1): the group scales it by `depth`."""
        return PaperSpec(coarseness=self.coarseness, light_angle=self.light_angle, depth=1.0, width=self.tile,
                         height=self.tile, seed=self.seed)

    def socket_values(self) -> dict:
        """{input socket of the Charcoal Paper group node: value}."""
        return {row.socket: row.socket_value(getattr(self, row.name)) for row in PAPER if row.socket}

    def to_dict(self) -> dict:
        return asdict(self)

    def updated(self, **changes) -> "PaperSettings":
        unknown = sorted(set(changes) - set(asdict(self)))
        if unknown:
            raise ValueError(f"unknown paper setting(s) {', '.join(unknown)}; known: {', '.join(asdict(self))}")
        return PaperSettings(**{**asdict(self), **changes})
