"""Pure-numpy texture engine: operators, contrast enhanced textures, paper, the bank, and the
construction lines the sheet lays over a drawing (`textures.construction`).

Never imports bpy, so scripts and tests use it in plain Python::

    from charcoal import textures
    op = textures.Gamma(2.5)
    image = textures.cet(op, density=1.0)        # float32 (512, 512), row 0 at v = 0
    relief = textures.paper(coarseness=2.0)      # float32 in [1 - depth, 1], tiles
    bank = textures.build_bank("/tmp/charcoal")  # reused when valid
"""

from .bank import Bank, BankEntry, CETSpec, PaperSpec, StrokeSpec, build_bank, default_specs, ensure_texture, spec_from_dict
from .cet import cet
from .operators import (
    OPERATOR_KINDS,
    Banded,
    Gamma,
    Identity,
    Operator,
    PiecewiseLinear,
    Step,
    operator_from_dict,
)
from .paper import paper
from .strokes import strokes
from .png import read_png16, write_png16
from .sheet import PAPER_COLOURS, PAPER_TYPES, SheetSpec, sheet_relief, sheet_tooth

__all__ = [
    "Operator", "Gamma", "PiecewiseLinear", "Step", "Banded", "Identity", "OPERATOR_KINDS",
    "operator_from_dict", "cet", "strokes", "paper", "CETSpec", "StrokeSpec", "PaperSpec", "Bank", "BankEntry",
    "build_bank", "default_specs", "ensure_texture", "spec_from_dict", "read_png16", "write_png16",
    "SheetSpec", "sheet_relief", "sheet_tooth", "PAPER_TYPES", "PAPER_COLOURS",
]
