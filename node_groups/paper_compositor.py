"""The compositor group "Charcoal Paper": the sheet (tooth, chalk) and the paper's 2D bump map on the frame.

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

from ..textures.sheet import SheetSpec, paper_colour, paper_type
from .graph import Graph
from .settings_table import PAPER, PAPER_NODE, socket_options, table_fields
from .sheet_compositor import HANDLING_IMAGE_NODE, TOOTH_IMAGE_NODE, WOBBLE_IMAGE_NODE, build_sheet, tiled

PAPER_GROUP = "Charcoal Paper"
PAPER_VERSION = 24  # 24: heavier swipe smears, the eraser lifting middle tones; 23: the hand's marks (dust, swipes dragging the darks, eraser dabs); 22: matte darks (a line over the heaviest charcoal compressed towards 0.1, not black); 21: construction lines (an image the add-on draws, and their weight; faint on figures); 20: darks fill less of the tooth, chalk 0.6 on it; 19: a light passage less caught by the tooth (no dark specks); 18: the charcoal neutral on toned paper (black, not the paper's hue); 17: Lit Line (an input); 16: chalk all on the tooth (at most 0.6 of it, 70% opaque); 15: heavier lines broken more by the tooth; 14: an uneven sheet (its relief and light vary slowly); 13: heavy charcoal fills the tooth, the relief fades with the lightness squared; 12: lit lines drawn (LOST 0.5), passes 1 px off, less broken by the tooth, drier chalk; 11: chalk always broken by the tooth, lines lost in stretches and of varying width; 10: relief faded under charcoal; 9: contour from the material's pass, line pressure, drier chalk; 8: no contour on grounds or the background side; 2: Depth default from the table; 3: the sheet (tooth, colour, chalk); 4: Chalk Amount; 5: lines on the tooth; 6: line tooth 0.8; 7: tiles on the frame domain
PAPER_IMAGE_NODE = "Paper"


def paper_spec(edges: bool = False):
    """The group; with `edges`, also the contour's nodes (without, they cost nothing)."""
    g = Graph(PAPER_GROUP, "CompositorNodeTree", PAPER_VERSION, "The sheet on the frame: tooth, chalk, bump")
    image = g.input("Image", "COLOR", default=(1.0, 1.0, 1.0, 1.0), description="The rendered frame")
    strength = g.input("Strength", description="0 leaves the frame unchanged", **socket_options(PAPER, "Strength"))
    depth = g.input("Depth", default=0.05, min=0.0, max=1.0, description="How far the relief darkens white")
    relief = tiled(g, PAPER_IMAGE_NODE, "Paper relief (tile)")
    g.output("Image", build_sheet(g, image, strength, depth, relief, edges), type="COLOR")
    return g.spec()


# The relief's depth on toned paper, times the paper type's: at 2.5 (since the types' depths were
# made 1.4 x deeper) viewers called it "a heavy embossed canvas / stucco texture filter", "rough
# plaster"; 1.8 won a side-by-side on the jug from either side and one of two on a bottle (session 8),
# but with the toned styles' chalk and darks since, two viewers of session 12 saw the buff sheet at
# 1.8 (and at 1.15, 0.081 deep) as "embossed stucco or leatherette", "the strongest raised
# texture of the set".
TONED_RELIEF = 0.8


def _srgb_to_linear(value: float) -> float:
    return value / 12.92 if value < 0.04045 else ((value + 0.055) / 1.055) ** 2.4


@table_fields(PAPER)
class PaperSettings:
    """The paper of one scene: one field per row of `settings_table.PAPER` (coarseness, depth
    and tooth: None is the paper type's own value)."""

    def __post_init__(self):
        self.texture_spec()  # checks coarseness against the tile (at most tile / 8)

    def resolved(self, name: str):
        """A setting's value in effect: coarseness, depth and tooth fall back to the paper type's."""
        fallback = {"coarseness": lambda: self.feature_size, "depth": lambda: self.relief_depth,
                    "tooth": lambda: self.tooth_share, "chalk": lambda: self.chalk_amount,
                    "seed": lambda: self.sheet_seed}
        value = getattr(self, name)
        return fallback[name]() if value is None and name in fallback else value

    @property
    def chalk_amount(self) -> float:
        """White chalk in the lights: on toned paper only, unless set."""
        return (1.0 if self.toned else 0.0) if self.chalk is None else self.chalk

    @property
    def toned(self) -> bool:
        return self.colour not in ("white", "cream")

    @property
    def relief_depth(self) -> float:
        """The paper type's depth, deeper on a toned sheet: the same relief is faint on a mid
        tone (viewers saw "one perfectly even flat colour, no texture")."""
        if self.depth is not None:
            return self.depth
        return paper_type(self.paper_type).depth * (TONED_RELIEF if self.toned else 1.0)

    @property
    def tooth_share(self) -> float:
        return paper_type(self.paper_type).tooth if self.tooth is None else self.tooth

    @property
    def sheet_seed(self) -> int:
        """The seed in effect (none yet: 0; `api.add_paper` fixes the file's own when it adds the paper)."""
        return 0 if self.seed is None else self.seed

    @property
    def feature_size(self) -> float:
        return self.texture_spec().coarseness

    def texture_spec(self) -> SheetSpec:
        """The relief tile at full range (depth 1): the group scales it by `depth`."""
        return SheetSpec(self.paper_type, "relief", self.coarseness, self.light_angle, self.tile, self.tile, self.sheet_seed)

    def tooth_spec(self) -> SheetSpec:
        """The tooth (height) tile of the same sheet."""
        return SheetSpec(self.paper_type, "height", self.coarseness, self.light_angle, self.tile, self.tile, self.sheet_seed)

    def image_specs(self) -> dict:
        """Group image node name -> texture spec."""
        # The slow noises and the hand's marks are the same on every paper type: keyed by the tile
        # and seed only, so another paper type, coarseness or light reuses them from the bank.
        wobble, handling = (SheetSpec(layer=layer, width=self.tile, height=self.tile, seed=self.sheet_seed)
                            for layer in ("wobble", "handling"))
        specs = {PAPER_IMAGE_NODE: self.texture_spec(), TOOTH_IMAGE_NODE: self.tooth_spec()}
        return {**specs, WOBBLE_IMAGE_NODE: wobble, HANDLING_IMAGE_NODE: handling}

    def socket_values(self) -> dict:
        colour = tuple(_srgb_to_linear(c) for c in paper_colour(self.colour)) + (1.0,)
        return {"Strength": self.strength, "Depth": self.relief_depth, "Tooth": self.tooth_share, "Chalk Amount": self.chalk_amount,
                "Paper Colour": colour, "Construction": self.construction, "Handling": self.handling, **({"Edges": self.edge_weight, "Lit Line": self.lit_line} if self.edges else {})}

    def to_dict(self) -> dict:
        return asdict(self)

    def updated(self, **changes) -> "PaperSettings":
        unknown = sorted(set(changes) - set(asdict(self)))
        if unknown:
            raise ValueError(f"unknown paper setting(s) {', '.join(unknown)}; known: {', '.join(asdict(self))}")
        return PaperSettings(**{**asdict(self), **changes})
