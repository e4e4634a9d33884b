"""Contrast enhancement operators (the paper's section 3.1.1).

An operator C maps a gray value x in [0, 1] to y in [0, 1]. The paper's family is
y = x^gamma (gamma > 1 enhances contrast); it also uses piecewise-linear curves, and a step
gives toon shading (its section 6). Every operator here is:

- vectorised: ``op(array)`` returns an array of the same shape, clipped input;
- a plain value: ``op.to_dict()`` / ``operator_from_dict(d)`` round-trip it for presets;
- sampleable: ``op.sample(n)`` gives n points for a Blender curve.

Bad parameters raise ValueError naming the parameter and the allowed range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np

__all__ = [
    "Operator",
    "Gamma",
    "PiecewiseLinear",
    "Step",
    "Banded",
    "Identity",
    "operator_from_dict",
    "OPERATOR_KINDS",
]


def _finite_number(name: str, value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return number


class Operator:
    """Base of the contrast enhancement operators: a monotone map of [0, 1] onto [0, 1]."""

    kind: str = ""

    def __call__(self, x):
        x = np.clip(np.asarray(x, dtype=np.float32 if _is_f32(x) else np.float64), 0.0, 1.0)
        return self._apply(x)

    def apply_unit(self, x: np.ndarray) -> np.ndarray:
        """C(x) for an array already known to lie in [0, 1] (skips the clip; may reuse x)."""
        return self._apply(x)

    def _apply(self, x: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def to_dict(self) -> dict:
        raise NotImplementedError  # pragma: no cover - abstract

    def sample(self, n: int = 64) -> tuple[np.ndarray, np.ndarray]:
        """n evenly spaced x in [0, 1] and C(x), to plot or export the operator's curve. Kept for
        users of the textures API (README: op.sample(64)); the add-on itself does not call it."""
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
            raise ValueError(f"n (sample count) must be an integer >= 2, got {n!r}")
        xs = np.linspace(0.0, 1.0, int(n))
        return xs, self(xs)

    @property
    def label(self) -> str:
        """A short human-readable name, used in file names and contact sheets."""
        raise NotImplementedError  # pragma: no cover - abstract


def _is_f32(x) -> bool:
    return isinstance(x, np.ndarray) and x.dtype == np.float32


@dataclass(frozen=True)
class Identity(Operator):
    """y = x: no enhancement (the paper's Phong-shade index of Figure 5, left)."""

    kind = "identity"

    def _apply(self, x):
        return x

    def to_dict(self):
        return {"kind": self.kind}

    @property
    def label(self):
        return "identity"


@dataclass(frozen=True)
class Gamma(Operator):
    """y = x^gamma; gamma > 1 darkens mid-tones and so enhances contrast (Figure 3)."""

    gamma: float = 2.5
    kind = "gamma"

    def __post_init__(self):
        gamma = _finite_number("gamma", self.gamma)
        if gamma <= 0.0:
            raise ValueError(f"gamma must be > 0 (contrast enhancing when > 1), got {self.gamma!r}")
        object.__setattr__(self, "gamma", gamma)

    def _apply(self, x):
        return np.power(x, x.dtype.type(self.gamma))

    def apply_unit(self, x):
        return np.power(x, x.dtype.type(self.gamma), out=x)  # in place: x is a scratch draw

    def to_dict(self):
        return {"kind": self.kind, "gamma": self.gamma}

    @property
    def label(self):
        return f"gamma{self.gamma:g}"


@dataclass(frozen=True)
class PiecewiseLinear(Operator):
    """A curve through user points (x, y), linear between them, flat beyond the ends.

    x must be strictly increasing and y must not decrease: a contrast enhancement operator
    keeps the order of tones, otherwise the CET's rows would not grow lighter with v.
    """

    points: tuple = ((0.0, 0.0), (0.5, 0.2), (1.0, 1.0))
    kind = "piecewise_linear"

    def __post_init__(self):
        try:
            raw = [tuple(p) for p in self.points]
        except TypeError:
            raise ValueError(f"points must be a list of (x, y) pairs, got {self.points!r}") from None
        if len(raw) < 2:
            raise ValueError(f"points needs at least 2 (x, y) pairs, got {len(raw)}")
        clean = []
        for i, pair in enumerate(raw):
            if len(pair) != 2:
                raise ValueError(f"points[{i}] must be an (x, y) pair, got {pair!r}")
            x = _finite_number(f"points[{i}].x", pair[0])
            y = _finite_number(f"points[{i}].y", pair[1])
            for name, v in (("x", x), ("y", y)):
                if not 0.0 <= v <= 1.0:
                    raise ValueError(f"points[{i}].{name} must be in [0, 1], got {v!r}")
            clean.append((x, y))
        for i in range(1, len(clean)):
            if clean[i][0] <= clean[i - 1][0]:
                raise ValueError(
                    f"points x must be strictly increasing (sorted, no repeats): "
                    f"points[{i}].x = {clean[i][0]!r} after {clean[i - 1][0]!r}"
                )
            if clean[i][1] < clean[i - 1][1]:
                raise ValueError(
                    f"points y must not decrease (an operator keeps tone order): "
                    f"points[{i}].y = {clean[i][1]!r} after {clean[i - 1][1]!r}"
                )
        object.__setattr__(self, "points", tuple(clean))

    def _apply(self, x):
        xs, ys = zip(*self.points)
        return np.interp(x, xs, ys).astype(x.dtype, copy=False)

    def to_dict(self):
        return {"kind": self.kind, "points": [list(p) for p in self.points]}

    @property
    def label(self):
        return "pwl" + "_".join(f"{x:g}-{y:g}" for x, y in self.points)


@dataclass(frozen=True)
class Step(Operator):
    """Toon shading: `levels` steps, so levels + 1 flat tones from 0 to 1 (section 6).

    y = min(floor(x * (levels + 1)), levels) / levels; one level is a black/white threshold
    at 0.5.
    """

    levels: int = 3
    kind = "step"

    def __post_init__(self):
        levels = self.levels
        if isinstance(levels, bool) or not isinstance(levels, (int, np.integer)):
            if isinstance(levels, float) and math.isfinite(levels) and levels.is_integer():
                levels = int(levels)
            else:
                raise ValueError(f"levels must be an integer in [1, 255], got {self.levels!r}")
        if not 1 <= levels <= 255:
            raise ValueError(f"levels must be an integer in [1, 255], got {self.levels!r}")
        object.__setattr__(self, "levels", int(levels))

    def _apply(self, x):
        n = self.levels
        return (np.minimum(np.floor(x * (n + 1)), n) / n).astype(x.dtype, copy=False)

    def to_dict(self):
        return {"kind": self.kind, "levels": self.levels}

    @property
    def label(self):
        return f"step{self.levels}"


@dataclass(frozen=True)
class Banded(Operator):
    """A smooth operator's tones grouped into bands: y = (1 - amount) C(x) + amount S(C(x)), S
    the step of `levels` steps. An artist groups values into a few planes (light, half tone,
    shadow), each laid evenly, rather than following every change of the shade; `amount` 1 is
    all bands, 0 the operator itself. Monotone, as both parts are."""

    base: Operator = None
    levels: int = 3
    amount: float = 0.5
    kind = "banded"

    def __post_init__(self):
        if isinstance(self.base, dict):
            object.__setattr__(self, "base", operator_from_dict(self.base))
        if not isinstance(self.base, Operator) or isinstance(self.base, Banded):
            raise ValueError(f"base must be an operator (not itself banded), got {self.base!r}")
        object.__setattr__(self, "levels", Step(self.levels).levels)
        amount = _finite_number("amount", self.amount)
        if not 0.0 <= amount <= 1.0:
            raise ValueError(f"amount must be in [0, 1], got {self.amount!r}")
        object.__setattr__(self, "amount", amount)

    def _apply(self, x):
        y = self.base.apply_unit(x.copy())
        return ((1.0 - self.amount) * y + self.amount * Step(self.levels).apply_unit(y)).astype(x.dtype, copy=False)

    def to_dict(self):
        return {"kind": self.kind, "base": self.base.to_dict(), "levels": self.levels, "amount": self.amount}

    @property
    def label(self):
        return f"{self.base.label}-bands{self.levels}x{self.amount:g}"


OPERATOR_KINDS = {cls.kind: cls for cls in (Identity, Gamma, PiecewiseLinear, Step, Banded)}


def operator_from_dict(data: dict) -> Operator:
    """Rebuild an operator from ``Operator.to_dict()`` output (presets, manifests)."""
    if not isinstance(data, dict):
        raise ValueError(f"operator must be a dict with a 'kind', got {data!r}")
    kind = data.get("kind")
    if kind not in OPERATOR_KINDS:
        raise ValueError(f"operator kind must be one of {sorted(OPERATOR_KINDS)}, got {kind!r}")
    params = {k: v for k, v in data.items() if k != "kind"}
    cls = OPERATOR_KINDS[kind]
    allowed = set(cls.__dataclass_fields__)
    unknown = set(params) - allowed
    if unknown:
        raise ValueError(f"operator {kind!r} takes {sorted(allowed) or 'no parameters'}, got {sorted(unknown)}")
    if kind == "piecewise_linear" and "points" in params:
        params["points"] = tuple(tuple(p) if isinstance(p, Iterable) else p for p in params["points"])
    return cls(**params)
