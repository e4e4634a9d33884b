"""Small separable filters on float32 images, with a wrap mode per axis.

The CET wraps in u (it tiles around the model) but not in v (v is tone: the darkest and the
lightest rows must not bleed into each other), so each axis picks its own edge rule.
"""

from __future__ import annotations

import math

import numpy as np


def gaussian_kernel(sigma: float) -> np.ndarray:
    """Normalised 1D Gaussian taps out to 2.5 sigma (98.8% of the mass; 1 tap for sigma 0)."""
    if sigma <= 0.0:
        return np.ones(1, dtype=np.float32)
    radius = max(1, int(math.ceil(2.5 * sigma)))
    t = np.arange(-radius, radius + 1, dtype=np.float64)
    k = np.exp(-0.5 * (t / sigma) ** 2)
    return (k / k.sum()).astype(np.float32)


def _pad(image: np.ndarray, axis: int, radius: int, wrap: bool) -> np.ndarray:
    # np.concatenate is several times quicker than np.pad for these thin borders.
    n = image.shape[axis]
    if radius > n:  # a blur wider than the image: rare, let np.pad handle the repeats
        widths = [(0, 0), (0, 0)]
        widths[axis] = (radius, radius)
        return np.pad(image, widths, mode="wrap" if wrap else "edge")
    if wrap:
        before, after = _window(image, axis, n - radius, radius), _window(image, axis, 0, radius)
    else:
        before = np.repeat(_window(image, axis, 0, 1), radius, axis=axis)
        after = np.repeat(_window(image, axis, n - 1, 1), radius, axis=axis)
    return np.concatenate([before, image, after], axis=axis)


def _window(array: np.ndarray, axis: int, start: int, n: int) -> np.ndarray:
    index = [slice(None), slice(None)]
    index[axis] = slice(start, start + n)
    return array[tuple(index)]  # a view: no copy per tap


def _taps(rows: np.ndarray, kernel: np.ndarray, axis: int, n: int, out: np.ndarray, scratch: np.ndarray) -> None:
    """out = sum_k kernel[k] * rows shifted by k along `axis` (rows already padded there)."""
    radius = len(kernel) // 2
    np.multiply(_window(rows, axis, radius, n), kernel[radius], out=out)
    for offset in range(1, radius + 1):
        # Symmetric taps: add the mirrored pair first, then scale once (half the multiplies).
        np.add(_window(rows, axis, radius - offset, n), _window(rows, axis, radius + offset, n), out=scratch)
        scratch *= kernel[radius + offset]
        out += scratch


def gaussian_blur(
    image: np.ndarray, sigma: float, wrap_rows: bool, wrap_cols: bool, chunk: int = 48
) -> np.ndarray:
    """Separable Gaussian blur; `wrap_cols` wraps along u (axis 1), `wrap_rows` along v.

    Works through bands of `chunk` rows, both passes per band, so the temporaries stay in the
    CPU cache: about twice as fast as two whole-image passes at 1024 x 1024.
    """
    kernel = gaussian_kernel(sigma)
    radius = len(kernel) // 2
    if radius == 0:
        return image.astype(np.float32)
    height, width = image.shape
    rows = _pad(image, 0, radius, wrap_rows).astype(np.float32, copy=False)  # vertical halo once
    out = np.empty((height, width), dtype=np.float32)
    band = min(chunk, height)
    across = np.empty((band + 2 * radius, width), dtype=np.float32)
    scratch_h = np.empty_like(across)
    scratch_v = np.empty((band, width), dtype=np.float32)
    for start in range(0, height, band):
        stop = min(start + band, height)
        n = stop - start
        halo = rows[start : stop + 2 * radius]
        across_n, scratch_n = across[: n + 2 * radius], scratch_h[: n + 2 * radius]
        _taps(_pad(halo, 1, radius, wrap_cols), kernel, 1, width, across_n, scratch_n)
        _taps(across_n, kernel, 0, n, out[start:stop], scratch_v[:n])
    return out
