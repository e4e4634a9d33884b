"""Parameter checks shared by every generator and setting: one clear ValueError each."""

from __future__ import annotations

import math

import numpy as np

MAX_SIZE = 4096


def number(name: str, value, low: float, high: float, integer: bool = False):
    """`value` as a finite float (or int) in [low, high]; ValueError naming `name` otherwise."""
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a number in [{low:g}, {high:g}], got {value!r}")
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number in [{low:g}, {high:g}], got {value!r}") from None
    if not (math.isfinite(result) and low <= result <= high):
        raise ValueError(f"{name} must be in [{low:g}, {high:g}], got {value!r}")
    if integer:
        if not result.is_integer():
            raise ValueError(f"{name} must be a whole number in [{low:g}, {high:g}], got {value!r}")
        return int(result)
    return result


def size(name: str, value) -> int:
    """An image side in texels: an integer in [2, MAX_SIZE]."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 2 <= value <= MAX_SIZE:
        raise ValueError(f"{name} must be an integer in [2, {MAX_SIZE}], got {value!r}")
    return int(value)


def seed(value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ValueError(f"seed must be a non-negative integer, got {value!r}")
    return int(value)
