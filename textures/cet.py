"""The contrast enhanced texture (CET), exactly as the paper's section 3.1.2 builds it.

N = density x width x height black grains are dropped on a white image. A grain's x is
uniform; its y is C(U) for U uniform, so the operator C decides how grains crowd towards the
dark rows. The splatted image is then blurred. Row v holds the tone for enhanced shade v:
looked up at (u, v = C(N.L)), one texture carries every tone (Figure 4).

Array layout: ``cet(...)[i]`` is the row at v = (i + 0.5) / height, so row 0 is v = 0, the
bottom of the texture, as Blender stores image pixels. (Flip it to write a top-down PNG.)
The texture wraps seamlessly in u and does not wrap in v.
"""

from __future__ import annotations

import math

import numpy as np

from . import validate
from .filters import gaussian_blur
from .operators import Operator

__all__ = ["cet", "check_cet_params", "grain_offsets"]


def check_cet_params(density, width, height, grain_size, blur, seed) -> tuple:
    """Validated, normalised CET parameters; ValueError names the first bad one."""
    width = validate.size("width", width)
    height = validate.size("height", height)
    if width * height >= 2**24:  # the float32 index math in cet() stays exact below this
        raise ValueError(f"width x height must be below {2**24} texels, got {width} x {height}")
    return (
        validate.number("density", density, 0.0, 16.0),
        width,
        height,
        validate.number("grain_size", grain_size, 1.0, 32.0),
        validate.number("blur", blur, 0.0, 32.0),
        validate.seed(seed),
    )


def grain_offsets(grain_size: float) -> list[tuple[int, int]]:
    """Texel offsets (dy, dx) covered by one grain: a disc of diameter `grain_size` texels."""
    r = grain_size / 2.0
    reach = int(math.floor(r))
    offsets = [
        (dy, dx)
        for dy in range(-reach, reach + 1)
        for dx in range(-reach, reach + 1)
        if dx * dx + dy * dy <= r * r
    ]
    return offsets or [(0, 0)]


def cet(
    operator: Operator,
    density: float = 1.0,
    width: int = 512,
    height: int = 512,
    grain_size: float = 1.0,
    blur: float = 0.8,
    seed: int = 0,
) -> np.ndarray:
    """Contrast enhanced texture: float32 (height, width) in [0, 1], row 0 at v = 0.

    operator    the contrast enhancement operator C applied to each grain's y coordinate
    density     grains per texel (the paper's grain density: softer charcoal is denser)
    grain_size  grain diameter in texels (a disc; 1 is a single texel)
    blur        Gaussian sigma in texels of the final blur (0 = none)
    seed        the same seed gives the same bytes
    """
    if not isinstance(operator, Operator):
        raise ValueError(f"operator must be a charcoal.textures operator, got {operator!r}")
    density, width, height, grain_size, blur, seed = check_cet_params(density, width, height, grain_size, blur, seed)
    rng = np.random.default_rng(seed)
    n = int(round(density * width * height))
    # One draw of 2N uniforms: row 0 gives x, row 1 gives U for the y coordinate.
    uniforms = rng.random((2, n), dtype=np.float32)
    columns, rows = uniforms[0], operator.apply_unit(uniforms[1])
    # Texel index row * width + column, computed in float32 (exact below 2^24 texels) so
    # there is one integer conversion; float rounding can land on the far edge: clamp.
    # (u < 1 in float32 times the width stays below it, so columns need no clamp.)
    np.multiply(columns, width, out=columns)
    np.floor(columns, out=columns)
    np.multiply(rows, height, out=rows)
    np.floor(rows, out=rows)
    np.minimum(rows, height - 1, out=rows)
    rows *= width
    rows += columns
    index = rows.astype(np.int32)

    white = np.ones(height * width, dtype=bool)
    white[index] = False
    white = white.reshape(height, width)
    offsets = grain_offsets(grain_size)
    if len(offsets) > 1:
        centres = white
        white = np.ones_like(centres)
        for dy, dx in offsets:
            # u wraps (np.roll); v does not, so shift rows without wrapping.
            shifted = np.roll(centres, dx, axis=1)
            if dy > 0:
                white[dy:] &= shifted[:-dy]
            elif dy < 0:
                white[:dy] &= shifted[-dy:]
            else:
                white &= shifted

    if blur == 0.0:
        return white.astype(np.float32)
    image = gaussian_blur(white, blur, wrap_rows=False, wrap_cols=True)
    np.clip(image, 0.0, 1.0, out=image)
    return image
