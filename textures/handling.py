"""The hand's marks on the sheet: charcoal dust, finger swipes and eraser dabs.

A charcoal drawing is handled while it is made: dust from the stick settles on the sheet, the
side of the hand and the fingers drag charcoal out of the darks, and the eraser lifts a patch
here and there. A sheet with none of this is a print. One periodic tile holds where each happens;
the compositor (node_groups/sheet_compositor.py, `handled`) turns it into charcoal on the tooth:

- R, the **swipes**: soft finger drags, elongated along DRAG_ANGLE (within SWIPE_SPREAD), heavy
  where the finger came down and trailing off along the drag, streaked along it (the finger's
  ridges and the grains it carried). Where a swipe crosses the drawing's darks it carries their
  charcoal along the drag; on bare paper it leaves a faint grey smear.
- G, the **dust**: a slow, patchy haze (clean in places), about a few hundredths of darkness.
- B, the **eraser**: a few dabs (short ovals, firmer-edged than a swipe) that lift charcoal.
- A is 1.

Values are in [0, 1]; the tile wraps in both axes; row 0 is the bottom row (as every tile of the
bank), and angles are counter-clockwise from the tile's x axis with y up.
"""

from __future__ import annotations

import math

import numpy as np

from . import validate
from .paper import paper_height

__all__ = ["DRAG_ANGLE", "sheet_handling"]

# The direction the hand drags charcoal, on the picture: down and to the right (a right hand
# resting on the sheet below and right of where it draws). The compositor carries the darks along
# this direction (node_groups/sheet_compositor.py).
DRAG_ANGLE = -40.0
SWIPE_SPREAD = 18.0  # degrees: each swipe's angle strays about this much from DRAG_ANGLE
SWIPE_BEND = 0.12  # the arc's bulge, as a share of the swipe's length (a normal deviate's spread)
SWIPES_PER_MEGAPIXEL = 36  # about 12 over a 640 x 480 frame (the count two viewers chose, session 26)
ERASURES_PER_MEGAPIXEL = 16
# Pixels; lengths spread evenly in log (more short dabs of a finger than long drags). Swipes all of
# one size, shape and fade were "faint grey swooshes at the margins that look stamped", "generated
# from one template" (session 27): so each has its own length, its own fade along the drag (a
# finger lifting early or late, SWIPE_FADE) and an edge that wavers (SWIPE_RAGGED of its width).
SWIPE_LENGTH, SWIPE_WIDTH = (40.0, 180.0), (10.0, 28.0)
SWIPE_FADE = (0.7, 2.2)  # the exponent of its fade along the drag, (1 - t)^fade
SWIPE_RAGGED = 0.35
SWIPE_STREAKS = (0.05, 0.2)  # the streaks' contrast along a swipe (the finger's ridges)
# Dabs, not swathes: a swathe 40-120 pixels long crossing a figure and the paper beside it was
# "a straight, pale band, like a mask seam, not an eraser mark" to both viewers of session 26.
ERASER_LENGTH, ERASER_WIDTH = (18.0, 45.0), (8.0, 16.0)
DUST_SIZE = 60.0  # pixels: the dust's patches


def _lay(field, rng, centre, angle, length, width, streaks: bool, hard: bool) -> None:
    """Lays one swipe or eraser dab into `field` (max), wrapping at the tile's edges."""
    height, width_px = field.shape
    # A finger moves in an arc, not a ruled line (straight swipes alike in an empty corner were "a
    # low-opacity stamped brush"): the path bulges sideways by `bend` pixels at its middle.
    bend = 0.0 if hard else rng.normal(0.0, SWIPE_BEND) * length
    reach = int(math.ceil(0.5 * length + 3.0 * width + abs(bend)))
    rows = (np.arange(-reach, reach + 1) + int(centre[1])) % height
    cols = (np.arange(-reach, reach + 1) + int(centre[0])) % width_px
    dy, dx = np.meshgrid(np.arange(-reach, reach + 1, dtype=np.float64), np.arange(-reach, reach + 1, dtype=np.float64),
                         indexing="ij")
    ux, uy = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    along = (dx * ux + dy * uy) / length + 0.5  # 0 where it came down, 1 where it left the sheet
    inside = (along > 0.0) & (along < 1.0)
    t = np.clip(along, 0.0, 1.0)
    across = ((-dx * uy + dy * ux) - bend * 4.0 * t * (1.0 - t)) / width
    if hard:  # an eraser's dab: an elongated oval, even inside, its edge soft over a third of it
        oval = (2.0 * along - 1.0) ** 2 + (2.0 * across) ** 2
        profile = np.clip((1.0 - oval) * 3.0, 0.0, 1.0)
    else:  # a finger: down firmly, then trailing off; soft across, its edge wavering along it
        waver = np.interp(t, np.linspace(0.0, 1.0, 7), rng.uniform(-1.0, 1.0, 7))
        spread = 0.45 * (1.0 + SWIPE_RAGGED * waver)
        profile = np.where(inside, (1.0 - t) ** rng.uniform(*SWIPE_FADE) * np.clip(t * 8.0, 0.0, 1.0), 0.0) * np.exp(
            -0.5 * (across / spread) ** 2)
    if streaks:
        # Streaks along the drag: a noise of the across coordinate only, smoothed over a pixel or so.
        lanes = np.convolve(rng.standard_normal(int(8 * width) + 9), np.hanning(5) / np.hanning(5).sum(), "same")
        lanes = (lanes - lanes.mean()) / (lanes.std() or 1.0)
        index = np.clip(np.round((across + 4.0) * width).astype(int), 0, lanes.size - 1)
        # Faint: the compositor lays the swipe on the tooth's peaks, which gives it its grain.
        profile = profile * np.clip(0.8 + rng.uniform(*SWIPE_STREAKS) * lanes[index], 0.0, 1.3)
    profile = np.where(inside, np.clip(profile * rng.uniform(0.5, 1.0), 0.0, 1.0), 0.0)
    block = field[np.ix_(rows, cols)]
    field[np.ix_(rows, cols)] = np.maximum(block, profile)


def _count(per_megapixel: float, width: int, height: int, rng) -> int:
    return int(rng.poisson(per_megapixel * width * height / 1e6))


def sheet_handling(width: int = 1024, height: int = 1024, seed: int = 0) -> np.ndarray:
    """The tile of the hand's marks (see the module), float32 (height, width, 4)."""
    width, height, seed = validate.size("width", width), validate.size("height", height), validate.seed(seed)
    rng = np.random.default_rng(seed + 409)
    swipes = np.zeros((height, width))
    for _ in range(_count(SWIPES_PER_MEGAPIXEL, width, height, rng)):
        _lay(swipes, rng, (rng.uniform(0, width), rng.uniform(0, height)),
                DRAG_ANGLE + rng.normal(0.0, SWIPE_SPREAD), math.exp(rng.uniform(*np.log(SWIPE_LENGTH))),
                rng.uniform(*SWIPE_WIDTH),
                streaks=True, hard=False)
    eraser = np.zeros((height, width))
    for _ in range(_count(ERASURES_PER_MEGAPIXEL, width, height, rng)):
        # The eraser is rubbed back and forth across the drag rather than along it.
        _lay(eraser, rng, (rng.uniform(0, width), rng.uniform(0, height)),
                DRAG_ANGLE + 90.0 + rng.normal(0.0, 25.0), rng.uniform(*ERASER_LENGTH), rng.uniform(*ERASER_WIDTH),
                streaks=False, hard=True)
    dust = paper_height(width, height, min(DUST_SIZE, min(width, height) / 8.0), seed + 419)
    dust = np.clip(0.5 * dust + 0.2, 0.0, 1.0)  # clean where the slow noise is low
    return np.stack([swipes, dust, eraser, np.ones_like(dust)], axis=-1).astype(np.float32)
