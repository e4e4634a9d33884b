"""The texture bank: the CETs and papers kept ready at run time (the paper's section 4.1).

"We generate a set of contrast enhanced textures using different contrast enhancement
operators and grain densities ... as a part of preprocessing. At run-time, we use one resident
texture at a time." The bank is that set, written to a cache folder as 16-bit PNGs with a
manifest (``bank.json``: each image's parameters, file and SHA-256). Building it again reuses
every file whose parameters match and whose bytes still hash right, and regenerates the rest.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .cet import cet, check_cet_params
from .operators import Gamma, Operator, operator_from_dict
from .paper import check_paper_params, paper
from .png import write_png16, write_png16_rgba
from .spec_key import params_key as _params_key
from .sheet import SheetSpec
from .strokes import check_stroke_params, strokes

__all__ = ["CETSpec", "StrokeSpec", "PaperSpec", "Bank", "BankEntry", "build_bank", "default_specs", "ensure_texture", "spec_from_dict"]

MANIFEST = "bank.json"
FORMAT_VERSION = 8  # bump when generation changes, so old caches are rebuilt (3: the tooth follows the relief;
# 4: fine strokes in rows, the tooth leans less to the relief and is coarser; 5: the sheet's unevenness in the
# wobble tile's blue; 6: hatching in groups, not chained end to end; 7: the tooth leans less to the relief;
# 8: softer hatching marks, strokes.HATCH_SOFTNESS)


@dataclass(frozen=True)
class CETSpec:
    """Parameters of one contrast enhanced texture (see charcoal.textures.cet)."""

    operator: Operator = field(default_factory=lambda: Gamma(2.5))
    density: float = 1.0
    width: int = 512
    height: int = 512
    grain_size: float = 1.0
    blur: float = 0.8
    seed: int = 0
    kind = "cet"

    def __post_init__(self):
        if not isinstance(self.operator, Operator):
            raise ValueError(f"operator must be a charcoal.textures operator, got {self.operator!r}")
        values = check_cet_params(self.density, self.width, self.height, self.grain_size, self.blur, self.seed)
        for name, value in zip(("density", "width", "height", "grain_size", "blur", "seed"), values):
            object.__setattr__(self, name, value)

    def params(self) -> dict:
        return {
            "kind": self.kind,
            "operator": self.operator.to_dict(),
            "density": float(self.density),
            "width": self.width,
            "height": self.height,
            "grain_size": float(self.grain_size),
            "blur": float(self.blur),
            "seed": self.seed,
        }

    @property
    def name(self) -> str:
        return f"cet_{self.operator.label}_d{self.density:g}_{_params_key(self.params())}"

    def generate(self) -> np.ndarray:
        return cet(self.operator, self.density, self.width, self.height, self.grain_size, self.blur, self.seed)


@dataclass(frozen=True)
class StrokeSpec:
    """Parameters of one stroke texture (see charcoal.textures.strokes): an RGBA threshold map."""

    operator: Operator = field(default_factory=lambda: Gamma(1.0))
    density: float = 2.5
    width: int = 512
    height: int = 512
    length: float = 18.0
    thickness: float = 2.6
    angle_spread: float = 7.0
    cross_angle: float = 62.0
    seed: int = 0
    kind = "strokes"
    channels = 4

    def __post_init__(self):
        if not isinstance(self.operator, Operator):
            raise ValueError(f"operator must be a charcoal.textures operator, got {self.operator!r}")
        names = ("density", "width", "height", "length", "thickness", "angle_spread", "cross_angle", "seed")
        values = check_stroke_params(*(getattr(self, n) for n in names))
        for name, value in zip(names, values):
            object.__setattr__(self, name, value)

    def params(self) -> dict:
        return {"kind": self.kind, "operator": self.operator.to_dict(), "density": float(self.density),
                "width": self.width, "height": self.height, "length": float(self.length),
                "thickness": float(self.thickness), "angle_spread": float(self.angle_spread),
                "cross_angle": float(self.cross_angle), "seed": self.seed}

    @property
    def name(self) -> str:
        return f"strokes_{self.operator.label}_l{self.length:g}_{_params_key(self.params())}"

    def generate(self) -> np.ndarray:
        return strokes(self.operator, self.density, self.width, self.height, self.length, self.thickness,
                       self.angle_spread, self.cross_angle, self.seed)


@dataclass(frozen=True)
class PaperSpec:
    """Parameters of one paper texture (see charcoal.textures.paper)."""

    coarseness: float = 2.0
    light_angle: float = 135.0
    depth: float = 0.25
    width: int = 512
    height: int = 512
    seed: int = 0
    kind = "paper"

    def __post_init__(self):
        names = ("width", "height", "coarseness", "light_angle", "depth", "seed")
        values = check_paper_params(*(getattr(self, n) for n in names))
        for name, value in zip(names, values):
            object.__setattr__(self, name, value)

    def params(self) -> dict:
        return {
            "kind": self.kind,
            "coarseness": float(self.coarseness),
            "light_angle": float(self.light_angle),
            "depth": float(self.depth),
            "width": self.width,
            "height": self.height,
            "seed": self.seed,
        }

    @property
    def name(self) -> str:
        return f"paper_c{self.coarseness:g}_{_params_key(self.params())}"

    def generate(self) -> np.ndarray:
        return paper(self.width, self.height, self.coarseness, self.light_angle, self.depth, self.seed)


def spec_from_dict(params: dict):
    """Inverse of ``spec.params()``."""
    params = dict(params)
    kind = params.pop("kind", None)
    if kind == "cet":
        params["operator"] = operator_from_dict(params["operator"])
        return CETSpec(**params)
    if kind == "paper":
        return PaperSpec(**params)
    if kind == "strokes":
        params["operator"] = operator_from_dict(params["operator"])
        return StrokeSpec(**params)
    if kind == "sheet":
        params.pop("channels", None)  # follows from the layer (in params so the file name does)
        return SheetSpec(**params)
    raise ValueError(f"bank entry kind must be 'cet', 'strokes', 'paper' or 'sheet', got {kind!r}")


# The paper's Figure 3 operators times a range of grain densities (Figure 4), plus three paper
# coarsenesses from fine to coarse tooth.
DEFAULT_GAMMAS = (1.5, 2.5, 3.5)
DEFAULT_DENSITIES = (0.25, 0.5, 1.0, 2.0)
DEFAULT_COARSENESS = (1.0, 2.0, 4.0)


def default_specs(size: int = 512, seed: int = 0, gammas=None, densities=None) -> list:
    """The bank the add-on installs (12 CETs and 3 papers), or that grid of other gammas or
    densities, at another size or seed (each paper gets seed + its index)."""
    cets = [CETSpec(Gamma(g), d, width=size, height=size, seed=seed)
            for g in gammas or DEFAULT_GAMMAS for d in densities or DEFAULT_DENSITIES]
    papers = [PaperSpec(coarseness=c, width=size, height=size, seed=seed + i) for i, c in enumerate(DEFAULT_COARSENESS)]
    return cets + papers


@dataclass(frozen=True)
class BankEntry:
    name: str
    params: dict
    file: str
    sha256: str

    def spec(self):
        return spec_from_dict(self.params)


@dataclass
class Bank:
    """A built bank: its folder, its entries by name, and what this build did."""

    folder: Path
    entries: dict
    generated: list
    reused: list

    def path(self, name: str) -> Path:
        return self.folder / self.entries[name].file



def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _atomic_write_bytes(path: Path, write) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=path.suffix)
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _read_manifest(folder: Path) -> dict:
    try:
        data = json.loads((folder / MANIFEST).read_text())
    except (OSError, ValueError):
        return {}
    if not isinstance(data, dict) or data.get("format") != FORMAT_VERSION:
        return {}
    entries = data.get("entries")
    return {e["name"]: e for e in entries if isinstance(e, dict) and "name" in e} if isinstance(entries, list) else {}


def _still_valid(folder: Path, old: dict | None, params: dict) -> bool:
    if not old or old.get("params") != params:
        return False
    path = folder / str(old.get("file", ""))
    try:
        return path.is_file() and _sha256(path) == old.get("sha256")
    except OSError:
        return False


def _ensure_entry(folder: Path, old: dict | None, spec) -> tuple:
    """(entry dict, generated?) for one spec: reuse the old entry if it is still valid."""
    params, name = spec.params(), spec.name
    if _still_valid(folder, old, params):
        return old, False
    path = folder / f"{name}.png"
    image = spec.generate()
    writer = write_png16_rgba if image.ndim == 3 else write_png16
    _atomic_write_bytes(path, lambda tmp: writer(tmp, image))
    return {"name": name, "params": params, "file": path.name, "sha256": _sha256(path)}, True


def _write_manifest(folder: Path, entries: dict) -> None:
    manifest = {"format": FORMAT_VERSION, "entries": [e.__dict__ for e in entries.values()]}
    text = json.dumps(manifest, indent=2, sort_keys=True)
    try:
        if (folder / MANIFEST).read_text() == text:
            return  # unchanged: leave the file alone (farm workers share the folder)
    except OSError:
        pass
    _atomic_write_bytes(folder / MANIFEST, lambda tmp: Path(tmp).write_text(text))


def build_bank(folder, specs=None) -> Bank:
    """Generate (or reuse) every texture of `specs` in `folder`; return the Bank.

    Files whose parameters and content hash match the manifest are kept as they are; missing,
    corrupt or outdated ones are regenerated. The manifest is rewritten atomically at the end
    (when it changed) and lists `specs` and every other intact texture it listed before.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    specs = default_specs() if specs is None else list(specs)
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise ValueError("specs must be distinct: two entries share the same parameters")
    old = _read_manifest(folder)
    entries, generated, reused = {}, [], []
    for spec in specs:
        entry, made = _ensure_entry(folder, old.get(spec.name), spec)
        (generated if made else reused).append(spec.name)
        entries[spec.name] = BankEntry(spec.name, entry["params"], entry["file"], entry["sha256"])
    # Textures added beside the bank (ensure_texture: a material's own density, the strokes) stay
    # listed while their files are intact: a worker that builds the bank must not forget them.
    for name, entry in old.items():
        if name not in entries and _still_valid(folder, entry, entry.get("params")):
            entries[name] = BankEntry(name, entry["params"], entry["file"], entry["sha256"])
    _write_manifest(folder, entries)
    return Bank(folder, entries, generated, reused)


def ensure_texture(folder, spec) -> Path:
    """The file of one texture in the bank at `folder`, generating it (and listing it in the
    manifest beside the others) if it is missing or damaged. For textures outside the
    default bank, e.g. a material's own density or operator."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    old = _read_manifest(folder)
    entry, made = _ensure_entry(folder, old.get(spec.name), spec)
    if made or spec.name not in old:
        entries = {n: BankEntry(n, e["params"], e["file"], e["sha256"]) for n, e in old.items()}
        entries[spec.name] = BankEntry(spec.name, entry["params"], entry["file"], entry["sha256"])
        _write_manifest(folder, entries)
    return folder / entry["file"]
