"""The sheet: named drawing papers, their tooth (height) and their embossed relief.

The construction stays the paper's (section 4.4: "embossing a noise texture and then compressing
its range near the white region"), with parameters that give real papers. Each paper type is a
height field (band-limited periodic noise, a coarser octave for charcoal paper, the faint
parallel lines of laid paper) from which two tiles are made:

- ``height``: the tooth, equalised to a uniform distribution in (0, 1), so that "charcoal sits
  where the height exceeds 1 - darkness" deposits exactly the drawing's mean tone (the
  compositor's tooth deposit, node_groups/sheet_compositor.py).
- ``wobble``: slow noises (about 8 and 40 pixels), uniform in (0, 1), that fade the contour's
  offset copies in and out (the hand's wandering line) and lose it for a stretch.
- ``relief``: the embossed height (its directional derivative), in [0, 1], which the compositor
  compresses near white as a shallow bump multiply.
- ``handling``: the hand's marks on the sheet (dust, finger swipes, eraser dabs;
  textures/handling.py), the same for every paper type.

Both tile in both axes; row 0 is the bottom row (as the CET).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import validate
from .handling import sheet_handling
from .paper import paper_height
from .spec_key import params_key

__all__ = ["PAPER_TYPES", "PAPER_COLOURS", "PaperType", "sheet_height", "sheet_tooth", "sheet_relief", "sheet_wobble", "SheetSpec",
           "paper_type", "paper_colour"]


@dataclass(frozen=True)
class PaperType:
    """What makes one drawing paper: its tooth size, roughness and default settings."""

    coarseness: float  # feature size of the fine tooth, pixels (Gaussian sigma)
    coarse_octave: float  # weight of a second octave at 3.5 x the feature size (charcoal paper)
    laid_lines: float  # amplitude of parallel lines (Ingres-type laid paper), in noise sigmas
    laid_period: float  # pixels between two laid lines
    depth: float  # default relief depth of the bump multiply
    tooth: float  # default share of the charcoal caught by the tooth (0: a plain multiply)


# Tooth sizes of a pixel or so: at 0.5-0.7 a light passage or a soft shadow's end broke into
# single-pixel dots ("digital noise", "an airbrush dot spray"); at about 3 the tooth's mottle
# replaced the strokes. Depths: 1.4 x those of the last version, which won four side-by-sides
# out of four against them; half of those lost four out of four ("a nearly flat, even off-white
# like a digital fill").
PAPER_TYPES = {
    "smooth": PaperType(0.7, 0.0, 0.0, 0.0, depth=0.042, tooth=0.25),  # bristol
    # Ordinary drawing paper. A finer tooth (coarseness 0.6): no difference in 16 of 16 side-by-sides
    # ("finer speckle in the darks, but the coarser paper reads more like embossed drawing paper").
    "medium": PaperType(0.9, 0.0, 0.0, 0.0, depth=0.07, tooth=0.4),
    "rough": PaperType(1.1, 0.6, 0.0, 0.0, depth=0.11, tooth=0.65),  # charcoal paper
    "laid": PaperType(0.9, 0.0, 0.9, 5.0, depth=0.07, tooth=0.45),  # Ingres-type laid paper
}

# Display (sRGB) colours of the sheet: off-white, warm cream, and two toned papers for chalk.
PAPER_COLOURS = {
    "white": (0.975, 0.968, 0.948),
    "cream": (0.955, 0.925, 0.845),
    "grey": (0.60, 0.595, 0.575),
    "blue_grey": (0.52, 0.57, 0.63),
    # Buff, the classic sheet for charcoal and white chalk: beside blue-grey it was preferred three
    # times of four ("a classic toned drawing sheet"; the blue: "a filter", "a flat digital fill").
    "tan": (0.74, 0.64, 0.50),
}


def paper_type(name) -> PaperType:
    """The PaperType of `name`; ValueError lists the known ones."""
    if name not in PAPER_TYPES:
        raise ValueError(f"paper_type must be one of {', '.join(PAPER_TYPES)}, got {name!r}")
    return PAPER_TYPES[name]


def paper_colour(name) -> tuple:
    """The display RGB of a paper colour `name`; ValueError lists the known ones."""
    if name not in PAPER_COLOURS:
        raise ValueError(f"colour must be one of {', '.join(PAPER_COLOURS)}, got {name!r}")
    return PAPER_COLOURS[name]


def _check(width, height, kind, coarseness, seed) -> tuple:
    width, height = validate.size("width", width), validate.size("height", height)
    spec = paper_type(kind)
    coarseness = spec.coarseness if coarseness is None else coarseness
    # The coarse octave is 3.5 x wider: it must still fit the tile several times.
    if min(width, height) < 10:  # else the range below is empty and its message reads [0.5, 0.15]
        raise ValueError(f"a paper tile must be at least 10 pixels a side (the tooth is at most a "
                         f"twentieth of it), got {width} x {height}")
    coarseness = validate.number("coarseness", coarseness, 0.5, min(width, height) / 20.0)
    return width, height, spec, coarseness, validate.seed(seed)


# The slope's weight in the tooth, against the height's 1: charcoal sits on the peaks, the slope
# only leans it to the shadowed side. At 1.5 viewers saw the darks "embossed like an overlay"; at
# 0.7 still "the same raised relief on top of the darks, as if under a textured plastic film"
# (three viewers, session 11). At 0.2 the next viewer did not name it; later ones called the
# darks' grain "mottled noise with no stroke direction" instead (session 12).
TOOTH_SLOPE = 0.2


def sheet_height(width: int, height: int, kind: str = "medium", coarseness=None, seed: int = 0) -> np.ndarray:
    """The paper's height field (float64, zero mean, unit variance), tiling in both axes.

    kind        a PAPER_TYPES name; coarseness (pixels) overrides its tooth size
    """
    width, height, spec, coarseness, seed = _check(width, height, kind, coarseness, seed)
    field = paper_height(width, height, coarseness, seed)
    if spec.coarse_octave:
        field = field + spec.coarse_octave * paper_height(width, height, 3.5 * coarseness, seed + 7919)
    if spec.laid_lines:
        # Parallel lines along u; a whole number of periods per tile keeps it seamless, and a
        # slow wobble keeps them from looking ruled.
        periods = max(1, round(height / spec.laid_period))
        v = np.arange(height)[:, None] / height
        u = np.arange(width)[None, :] / width
        wobble = 0.15 * np.sin(2 * math.pi * (3 * u + 0.3 * seed))
        field = field + spec.laid_lines * np.cos(2 * math.pi * (periods * v + wobble))
    field = field - field.mean()
    return field / (field.std() or 1.0)


def sheet_tooth(width: int = 512, height: int = 512, kind: str = "medium", coarseness=None, seed: int = 0,
                light_angle: float = 135.0):
    """The tooth: the height field, plus the slope that faces away from the relief's light, equalised
    to uniform values in (0, 1), float32.

    Uniform heights make the compositor's deposit h^((1 - d) / d) average exactly d: the
    drawing's tones survive while light passages touch only the peaks. The slope term puts the
    charcoal on the side of each grain that the relief shows in shadow, so the marks show the
    paper's own pattern (a viewer measured the marks' fine texture uncorrelated with the paper's)."""
    light_angle = validate.number("light_angle", light_angle, -360.0, 360.0)
    field = sheet_height(width, height, kind, coarseness, seed)  # unit variance already
    shadowed = 0.5 - _emboss(field, light_angle).astype(np.float64)
    return _equalised(field + TOOTH_SLOPE * shadowed / (shadowed.std() or 1.0))


def _equalised(field) -> np.ndarray:
    ranks = np.empty(field.size, dtype=np.float64)
    ranks[np.argsort(field, axis=None, kind="stable")] = np.arange(field.size)
    return ((ranks + 0.5) / field.size).reshape(field.shape).astype(np.float32)


UNEVEN_SIZE = 120.0  # texels: the blur of the sheet's unevenness (patches of about 400 pixels)


def sheet_wobble(width: int = 512, height: int = 512, seed: int = 0) -> np.ndarray:
    """Three slow periodic noises, uniform in (0, 1), as float32 (height, width, 4): for the
    contour, R about 8 pixels (where its copies wander) and G about 40 pixels (where a line is
    lost for a stretch, and how wide it is drawn elsewhere); for the sheet, B blurred over
    UNEVEN_SIZE (patches of about 400 pixels: how strongly its relief shows and how light it is,
    which no real sheet has even); A is 1."""
    width, height, seed = validate.size("width", width), validate.size("height", height), validate.seed(seed)
    wander = _equalised(paper_height(width, height, min(8.0, min(width, height) / 8.0), seed + 101))
    stretch = _equalised(paper_height(width, height, min(40.0, min(width, height) / 8.0), seed + 211))
    uneven = _equalised(paper_height(width, height, min(UNEVEN_SIZE, min(width, height) / 8.0), seed + 307))
    return np.stack([wander, stretch, uneven, np.ones_like(wander)], axis=-1)


def sheet_relief(width: int = 512, height: int = 512, kind: str = "medium", coarseness=None, light_angle: float = 135.0,
                 seed: int = 0) -> np.ndarray:
    """The embossed height in [0, 1] (0.5 flat), float32: the paper's relief at full depth."""
    light_angle = validate.number("light_angle", light_angle, -360.0, 360.0)
    return _emboss(sheet_height(width, height, kind, coarseness, seed), light_angle)


def _emboss(field, light_angle: float) -> np.ndarray:
    """The height field's derivative along the light, scaled into [0, 1] (0.5 flat), float32."""
    spectrum = np.fft.rfft2(field)
    fy = np.fft.fftfreq(field.shape[0])[:, None]
    fx = np.fft.rfftfreq(field.shape[1])[None, :]
    theta = math.radians(light_angle)
    spectrum *= 2j * math.pi * (fx * math.cos(theta) + fy * math.sin(theta))  # d/ds along the light
    relief = np.fft.irfft2(spectrum, s=field.shape)
    scale = np.percentile(np.abs(relief), 99.5) or 1.0
    return (0.5 * (1.0 + np.clip(relief / scale, -1.0, 1.0))).astype(np.float32)


LAYERS = ("relief", "height", "wobble", "handling")


@dataclass(frozen=True)
class SheetSpec:
    """One tile of a paper type for the texture bank: its `layer` is one of LAYERS."""

    paper_type: str = "medium"
    layer: str = "relief"
    coarseness: float | None = None
    light_angle: float = 135.0
    width: int = 512
    height: int = 512
    seed: int = 0
    kind = "sheet"

    @property
    def channels(self) -> int:
        return 4 if self.layer in ("wobble", "handling") else 1

    def __post_init__(self):
        if self.layer not in LAYERS:
            raise ValueError(f"layer must be one of {', '.join(map(repr, LAYERS))}, got {self.layer!r}")
        width, height, spec, coarseness, seed = _check(self.width, self.height, self.paper_type, self.coarseness,
                                                       self.seed)
        for name, value in (("width", width), ("height", height), ("coarseness", float(coarseness)), ("seed", seed),
                            ("light_angle", validate.number("light_angle", self.light_angle, -360.0, 360.0))):
            object.__setattr__(self, name, value)

    def params(self) -> dict:
        return {"kind": self.kind, "paper_type": self.paper_type, "layer": self.layer,
                "coarseness": float(self.coarseness), "light_angle": float(self.light_angle), "width": self.width,
                "height": self.height, "seed": self.seed, "channels": self.channels}

    @property
    def name(self) -> str:
        return f"sheet_{self.paper_type}_{self.layer}_{params_key(self.params())}"

    def generate(self) -> np.ndarray:
        if self.layer == "wobble":
            return sheet_wobble(self.width, self.height, self.seed)
        if self.layer == "handling":
            return sheet_handling(self.width, self.height, self.seed)
        if self.layer == "height":
            return sheet_tooth(self.width, self.height, self.paper_type, self.coarseness, self.seed, self.light_angle)
        return sheet_relief(self.width, self.height, self.paper_type, self.coarseness, self.light_angle, self.seed)
