"""The stroke texture: the CET rebuilt as nested charcoal strokes (a threshold texture).

The paper's CET drops grains at random positions whose tone coordinate is C(U), and looks the
grain up at (u, v = enhanced shade). Neighbouring rows of a CET share no grains, so wherever the
shade moves the lookup walks across unrelated rows: rings around every highlight, and grain that
is drawn anew whenever the light moves. Here the same construction is kept but the grains are
strokes and their tone coordinate becomes a threshold, as in tonal art maps and threshold
textures:

- each stroke is an elongated, tapered mark of random length and width, at random position,
  with a tone coordinate y = C(U); in the fine fields (R, G) the strokes are then hatched in rows
  (see _in_rows): moved onto rows across their direction, their coordinate mostly the row's;
- a texel stores the largest y of the strokes over it, weighted by how deep inside the stroke
  it lies (the edges and tapered ends only show in darker tones, as pressure does);
- the values are ranked over the texture and passed through C again, so a fraction
  1 - C^-1(t) of the covered texels has a threshold above t.

A pixel of tone t is charcoal where the threshold is above t. Darker tones therefore only add
marks and widen them; a mark once drawn stays drawn at every darker tone (coherent under a
moving light, no whorls), and the operator still decides how fast marks crowd into the darks.

One RGBA texture carries four such fields for one fetch in the shader:
R  fine strokes along u (the main hatching direction)
G  fine strokes at `cross_angle` to u (a second direction: another region's strokes, or
   cross-hatching in the darks)
B  broad, soft strokes (the side of the stick) slightly off the main direction; also where a
   smudge's rub is laid (node_groups/charcoal_strokes.py)
A  R blurred: strokes rubbed into the paper, for smudging without an airbrush gradient

Array layout as the CET: (height, width, 4) float32, row 0 at v = 0. Tiles in both axes.
"""

from __future__ import annotations

import math

import numpy as np

from . import validate
from .operators import Operator

__all__ = ["strokes", "stroke_field", "check_stroke_params"]



def check_stroke_params(density, width, height, length, thickness, angle_spread, cross_angle, seed) -> tuple:
    """Validated, normalised stroke-texture parameters; ValueError names the first bad one."""
    width = validate.size("width", width)
    height = validate.size("height", height)
    return (
        validate.number("density", density, 0.05, 16.0),
        width,
        height,
        validate.number("length", length, 2.0, min(width, height) / 4.0),
        validate.number("thickness", thickness, 0.5, 64.0),
        validate.number("angle_spread", angle_spread, 0.0, 90.0),
        validate.number("cross_angle", cross_angle, -180.0, 180.0),
        validate.seed(seed),
    )


def _rank(values: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Covered texels (value > 0) ranked uniformly into (uncovered fraction, 1]; the rest 0.

    Ties (overlaps of the same stroke weight) are broken at random so the ranks stay uniform.
    """
    flat = values.ravel()
    covered = flat > 0.0
    out = np.zeros(flat.shape, dtype=np.float64)
    n = int(covered.sum())
    if n:
        keys = flat[covered] + rng.random(n) * 1e-7
        order = np.argsort(keys, kind="stable")
        ranks = np.empty(n, dtype=np.float64)
        ranks[order] = np.arange(1, n + 1, dtype=np.float64) / n
        start = 1.0 - n / flat.size  # the fraction no stroke touches never turns dark
        out[covered] = start + (1.0 - start) * ranks
    return out.reshape(values.shape)


def _directional_blur(field: np.ndarray, along: float, across: float) -> np.ndarray:
    """A Gaussian blur of a tiling field, sigma `along` u and `across` v (texels), by FFT."""
    fy = np.fft.fftfreq(field.shape[0])[:, None]
    fx = np.fft.rfftfreq(field.shape[1])[None, :]
    gain = np.exp(-2.0 * math.pi ** 2 * ((fx * along) ** 2 + (fy * across) ** 2))
    return np.fft.irfft2(np.fft.rfft2(field) * gain, s=field.shape).astype(np.float32)


ROW_CLASSES = 16  # rows come in this many ranks, interleaved (a 1-D ordered dither)
ROW_ORDER = 0.6  # the share of a stroke's tone coordinate its row decides
FREE_BELOW = 0.4  # strokes of a lower tone coordinate (drawn in the darks only) are not moved into rows
GROUP_PITCH_OF_LENGTH = 2.2  # hatched groups follow each other along a band this many mean stroke lengths apart
GROUP_SLANT = 0.8  # how far (in group pitches) a group's ends move along the row from its first row to its last


def _bit_reversed(n: int) -> np.ndarray:
    """0 .. n-1 (n a power of two) in bit-reversed order, divided by n: 0, 1/2, 1/4, 3/4, ..."""
    bits = n.bit_length() - 1
    return np.array([int(format(i, f"0{bits}b")[::-1], 2) for i in range(n)], dtype=np.float64) / n


def _unit_hash(keys: np.ndarray, salt: int) -> np.ndarray:
    """A fixed pseudo-random value in [0, 1) per integer key (the same key, the same value)."""
    mixed = (keys.astype(np.uint64) * np.uint64(2654435761) + np.uint64(salt * 40503)) % np.uint64(2**32)
    mixed = (mixed ^ (mixed >> np.uint64(15))) * np.uint64(2246822519) % np.uint64(2**32)
    return ((mixed ^ (mixed >> np.uint64(13))) % np.uint64(1 << 20)).astype(np.float64) / float(1 << 20)


def _in_rows(cx, cy, order, lengths, angle: float, thickness: float, length: float, width: int, height: int, rng):
    """Strokes laid as a hand hatches: in rows, side by side, in groups. Returns the centres,
    tone coordinates and lengths, those of the hatched strokes changed.

    Rows: centres move onto rows across their direction and take their tone coordinate mostly
    from the row. Random centres leave clumps and gaps at every mid tone (viewers: "flame-shaped
    light gaps", "camouflage patches"); here the rows that darken first are every other one,
    then the ones between (bit-reversed ranks), so a mid tone is evenly spaced hatching and
    darker tones fill in between. The row pitch is a little over the stroke width and divides
    the texture's height, so level rows tile (and the group pitch divides its width).

    Groups: along a band of ROW_CLASSES rows, the strokes of a row that fall in one group are laid
    at the group's middle, each about the group's length (one stroke, gone over again), not in a
    chain of random ones end to end: chained strokes ran on into long streaks across a flat face
    (viewers: "wood grain", "a procedural pattern"). A group's ends slant, the same way everywhere by more or less per band (a wrist sweeps the strokes
    across the rows; slants of both signs met as chevrons), and each group starts the row
    interleaving at its own phase, so a flat tone is not one periodic grating (viewers:
    "regular, evenly spaced stripes, a processing artifact").

    Still nested (a stroke's coordinate never changes), and still a threshold per stroke."""
    count = max(ROW_CLASSES, int(round(height / (thickness * 1.15) / ROW_CLASSES)) * ROW_CLASSES)
    pitch = height / count
    nx, ny = -math.sin(angle), math.cos(angle)  # across the strokes
    across = cx * nx + cy * ny
    row = np.round(across / pitch)
    shift = row * pitch - across + rng.uniform(-0.25, 0.25, cx.shape) * pitch
    along = cx * -ny + cy * nx
    band = np.floor(row / ROW_CLASSES).astype(np.int64)
    group_pitch = width / max(1, round(width / (GROUP_PITCH_OF_LENGTH * length)))
    slant = (0.4 + 0.6 * _unit_hash(band, 3)) * GROUP_SLANT * group_pitch / ROW_CLASSES
    start = _unit_hash(band, 1) * group_pitch + (row - band * ROW_CLASSES) * slant
    group = np.floor((along + start) / group_pitch)
    slide = (group + 0.5 + rng.uniform(-0.12, 0.12, cx.shape)) * group_pitch - start - along
    alike = group_pitch * rng.uniform(0.6, 0.95, cx.shape)
    phase = np.floor(_unit_hash(group.astype(np.int64) * 7919 + band, 2) * ROW_CLASSES).astype(np.int64)
    ranks = _bit_reversed(ROW_CLASSES)[(row.astype(np.int64) + phase) % ROW_CLASSES]
    coordinate = ROW_ORDER * (ranks + rng.random(cx.shape) / ROW_CLASSES) + (1.0 - ROW_ORDER) * order
    # The strokes that only the darks draw stay where they fell: the last gaps of a dark passage
    # filled in rows were regular light stripes (viewers: "evenly spaced white eraser streaks").
    hatched = coordinate > FREE_BELOW
    shift = np.where(hatched, shift, 0.0)
    slide = np.where(hatched, slide, 0.0)
    return cx + shift * nx - slide * ny, cy + shift * ny + slide * nx, coordinate, np.where(hatched, alike, lengths)


def stroke_field(
    operator: Operator,
    density: float,
    width: int,
    height: int,
    length: float,
    thickness: float,
    angle: float,
    angle_spread: float,
    softness: float,
    seed: int,
    rows: bool = False,
) -> np.ndarray:
    """One field of nested strokes: float32 (height, width) thresholds in [0, 1], tiling.

    density    strokes cover the texture about `density` times over (before overlaps)
    length     mean stroke length in texels (each stroke 0.5x .. 1.6x of it)
    thickness  mean stroke width in texels (0.6x .. 1.5x)
    angle      mean direction in degrees from +u; each stroke within +-angle_spread
    softness   0 hard-edged marks .. 1 soft marks that fade across their width
    rows       hatching: strokes laid side by side in rows (see _in_rows), not at random
    """
    rng = np.random.default_rng(seed)
    mean_area = length * 1.05 * thickness * 1.05 * 0.8
    count = max(1, int(round(density * width * height / mean_area)))
    lengths = length * rng.uniform(0.5, 1.6, count)
    widths = thickness * rng.uniform(0.6, 1.5, count)
    angles = np.radians(angle + rng.uniform(-angle_spread, angle_spread, count))
    cx, cy = rng.uniform(0, width, count), rng.uniform(0, height, count)
    order = rng.random(count)
    if rows:
        cx, cy, order, lengths = _in_rows(cx, cy, order, lengths, math.radians(angle), thickness, length, width, height,
                                          rng)
    tone = operator.apply_unit(order)  # the CET's grain coordinate y = C(U)
    # Straight: bowed by a quarter of the half length (a wrist's arc, most one way) the strokes
    # were 5 for, 6 against, 5 undecided side by side, "curly swirls that look like noise" (session 16).
    pressure_start = rng.uniform(0.75, 1.0, count)  # heavier where the stick lands
    field = np.zeros(height * width, dtype=np.float64)
    # Strokes in batches of similar size, each over a square window around its centre.
    # The window of the field's widest stroke at its most tilted angle (strokes of a field
    # share a direction, so a tilted rectangle's bounding box is far smaller than a square).
    tilt = np.radians(angle) + np.radians(angle_spread) * np.array([-1.0, 1.0])
    half_l, half_w = lengths.max() / 2, widths.max() / 2
    reach_x = int(math.ceil(max(half_l * abs(math.cos(t)) + half_w * abs(math.sin(t)) for t in tilt) + 1.5))
    reach_y = int(math.ceil(max(half_l * abs(math.sin(t)) + half_w * abs(math.cos(t)) for t in tilt) + 1.5))
    oy, ox = np.meshgrid(np.arange(-reach_y, reach_y + 1), np.arange(-reach_x, reach_x + 1), indexing="ij")
    oy, ox = oy.ravel(), ox.ravel()
    batch = max(1, 2_000_000 // oy.size)
    for start in range(0, count, batch):
        sl = slice(start, start + batch)
        px = np.floor(cx[sl])[:, None] + ox[None, :]
        py = np.floor(cy[sl])[:, None] + oy[None, :]
        dx, dy = px + 0.5 - cx[sl, None], py + 0.5 - cy[sl, None]
        c, s = np.cos(angles[sl])[:, None], np.sin(angles[sl])[:, None]
        along = (dx * c + dy * s) / (lengths[sl, None] / 2)  # -1 .. 1 over the stroke
        across = np.abs(-dx * s + dy * c)
        # Tapered ends: the half width shrinks towards both tips (more at the tail).
        taper = np.sqrt(np.clip(1.0 - np.abs(along) ** 2.5, 0.0, 1.0))
        half = widths[sl, None] / 2 * taper
        edge = np.clip(half + 0.5 - across, 0.0, 1.0)  # 1 inside, anti-aliased rim
        depth = np.clip(1.0 - across / np.maximum(half, 1e-3), 0.0, 1.0) ** (0.5 + 1.5 * softness)
        inside = edge * (1.0 - softness + softness * depth)
        # The stick lifts off towards the end of the stroke.
        pressure = pressure_start[sl, None] * (1.0 - 0.35 * (along + 1.0) / 2)
        value = np.where(np.abs(along) <= 1.0, inside * pressure, 0.0) * tone[sl, None]
        keep = value > 0.0
        index = (py.astype(np.int64) % height) * width + (px.astype(np.int64) % width)
        np.maximum.at(field, index[keep], value[keep])
    return operator.apply_unit(_rank(field.reshape(height, width), rng)).astype(np.float32)


# How soft the hatching's marks are across and along (stroke_field's softness): a mark's threshold
# falls from its spine to its rim, so where a tone's edge crosses a stroke it narrows to a tapered
# hair. At 0.2 the threshold was nearly even over a mark: a stroke just past the tone showed whole,
# a light grey parallelogram cut square by the iso-tone ("blocky, jagged, rectangular fragments").
# 0.6 won two-file pairs 2 to 0, 14 undecided ("directional stroke marks" against "blotchy dabs").
HATCH_SOFTNESS = 0.6


def strokes(
    operator: Operator,
    density: float = 2.5,
    width: int = 512,
    height: int = 512,
    length: float = 18.0,
    thickness: float = 2.2,
    angle_spread: float = 7.0,
    cross_angle: float = 62.0,
    seed: int = 0,
) -> np.ndarray:
    """The RGBA stroke texture (see the module docstring): float32 (height, width, 4)."""
    if not isinstance(operator, Operator):
        raise ValueError(f"operator must be a charcoal.textures operator, got {operator!r}")
    density, width, height, length, thickness, angle_spread, cross_angle, seed = check_stroke_params(
        density, width, height, length, thickness, angle_spread, cross_angle, seed)
    fine = stroke_field(operator, density, width, height, length, thickness, 0.0, angle_spread, HATCH_SOFTNESS, seed,
                        rows=True)
    cross = stroke_field(operator, density, width, height, length * 0.9, thickness, cross_angle, angle_spread,
                         HATCH_SOFTNESS, seed + 1, rows=True)
    broad = stroke_field(operator, density * 0.8, width, height, min(length * 2.2, min(width, height) / 4.0),
                         thickness * 2.0, 14.0, angle_spread, 0.7, seed + 2)
    # Rubbed: the fine strokes blurred across a few texels, re-ranked so it still nests.
    # Smeared along the strokes (a finger drags charcoal the way it was laid), little across.
    rubbed = _directional_blur(fine, along=thickness * 2.5, across=max(0.8, thickness * 0.5))
    rubbed = operator.apply_unit(_rank(rubbed + 1e-6, np.random.default_rng(seed + 3))).astype(np.float32)
    return np.stack([fine, cross, broad, rubbed], axis=-1)
