"""The paper texture (the paper's sections 3.4 and 4.4).

"We generate paper textures of varying coarseness by embossing a noise texture and then
compressing its range near the white region of the gray scale." Here:

1. noise: white noise low-passed with a Gaussian whose width in texels is the coarseness
   (the feature size). Filtering in the Fourier domain makes it periodic, so the paper tiles
   seamlessly in both axes, as a frame-sized bump map needs.
2. emboss: the directional derivative of that noise along the relief light's angle (again
   spectral, so it stays periodic), i.e. the shading of a height field lit from one side.
3. compress: the embossed relief is mapped into [1 - depth, 1], near white.

Array layout as for the CET: row 0 is the bottom row.
"""

from __future__ import annotations

import math

import numpy as np

from . import validate

__all__ = ["paper", "paper_height"]


def check_paper_params(width, height, coarseness, light_angle, depth, seed) -> tuple:
    """Validated, normalised paper parameters; ValueError names the first bad one."""
    width = validate.size("width", width)
    height = validate.size("height", height)
    return (
        width,
        height,
        validate.number("coarseness", coarseness, 0.5, min(width, height) / 8.0),
        validate.number("light_angle", light_angle, -360.0, 360.0),
        validate.number("depth", depth, 0.0, 1.0),
        validate.seed(seed),
    )


def paper_height(width: int, height: int, coarseness: float, seed: int = 0) -> np.ndarray:
    """Periodic band-limited noise (float64, zero mean, unit variance): the paper's height."""
    width, height, coarseness, _, _, seed = check_paper_params(width, height, coarseness, 0.0, 0.0, seed)
    rng = np.random.default_rng(seed)
    spectrum = np.fft.rfft2(rng.standard_normal((height, width)))
    fy = np.fft.fftfreq(height)[:, None]
    fx = np.fft.rfftfreq(width)[None, :]
    # Gaussian blur of sigma = coarseness texels, as a Fourier-domain multiply.
    spectrum *= np.exp(-2.0 * (math.pi * coarseness) ** 2 * (fx * fx + fy * fy))
    spectrum[0, 0] = 0.0
    field = np.fft.irfft2(spectrum, s=(height, width))
    return field / (field.std() or 1.0)


def paper(
    width: int = 512,
    height: int = 512,
    coarseness: float = 2.0,
    light_angle: float = 135.0,
    depth: float = 0.25,
    seed: int = 0,
) -> np.ndarray:
    """Embossed paper: float32 (height, width) in [1 - depth, 1], tiling in both axes.

    coarseness   feature size of the paper's tooth, in texels (Gaussian sigma of the noise)
    light_angle  direction the relief is lit from, degrees counter-clockwise from +u
    depth        how far the relief's shadows reach below white (0 = flat white paper)
    """
    width, height, coarseness, light_angle, depth, seed = check_paper_params(
        width, height, coarseness, light_angle, depth, seed
    )
    heightfield = paper_height(width, height, coarseness, seed)
    spectrum = np.fft.rfft2(heightfield)
    fy = np.fft.fftfreq(heightfield.shape[0])[:, None]
    fx = np.fft.rfftfreq(heightfield.shape[1])[None, :]
    theta = math.radians(light_angle)
    # d/ds along (cos, sin): multiply by 2*pi*i*(fx cos + fy sin). Row index grows with v.
    spectrum *= 2j * math.pi * (fx * math.cos(theta) + fy * math.sin(theta))
    relief = np.fft.irfft2(spectrum, s=heightfield.shape)
    # Normalise robustly (a few outliers must not squash everyone else to mid-grey).
    scale = np.percentile(np.abs(relief), 99.5) or 1.0
    relief = np.clip(relief / scale, -1.0, 1.0)
    # Facing the light (positive slope) stays white; the far slopes drop towards 1 - depth.
    shade = 0.5 * (1.0 + relief)
    out = 1.0 - depth * (1.0 - shade)
    return out.astype(np.float32)
