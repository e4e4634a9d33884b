"""A labelled contact sheet of a texture bank, like the paper's Figure 4 (needs Pillow).

Tooling for people outside Blender (Blender does not ship Pillow): the add-on never imports it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .bank import Bank
from .png import read_png16

__all__ = ["contact_sheet"]


def _caption(params: dict) -> str:
    if params["kind"] == "cet":
        op = params["operator"]
        numbers = [f"{k} {v:g}" for k, v in op.items() if isinstance(v, (int, float))]
        return ", ".join((numbers or [op["kind"]]) + [f"density {params['density']:g}"])
    return f"paper coarseness {params['coarseness']:g}, depth {params['depth']:g}"


def contact_sheet(bank: Bank, path, tile: int = 256, columns: int | None = None) -> Path:
    """Write every image of `bank` side by side, each captioned with its parameters.

    Each CET shows a `tile`-wide strip at its full height and native texel size, so every tone
    row from v = 0 (bottom) to v = 1 (top) is visible; nothing is resampled.
    """
    try:
        from PIL import Image, ImageDraw
    except ImportError:  # pragma: no cover - Pillow is a dev dependency
        raise RuntimeError("the contact sheet needs Pillow: pip install pillow") from None
    entries = list(bank.entries.values())
    cets = [e for e in entries if e.params["kind"] == "cet"]
    papers = [e for e in entries if e.params["kind"] == "paper"]
    # One row per operator (densities across), as Figure 4 lays out; papers on the last row.
    rows: dict = {}
    for e in cets:
        rows.setdefault(repr(e.params["operator"]), []).append(e)
    grid = list(rows.values()) + ([papers] if papers else [])
    columns = columns or max(len(r) for r in grid)
    caption_h = 18
    tall = max(e.params["height"] for e in entries)
    sheet = Image.new("L", (columns * (tile + 8) + 8, len(grid) * (tall + caption_h + 8) + 8), 255)
    draw = ImageDraw.Draw(sheet)
    for r, row in enumerate(grid):
        for c, entry in enumerate(row[:columns]):
            pixels = read_png16(bank.folder / entry.file, bottom_up=False)
            image = Image.fromarray((np.clip(pixels, 0, 1) * 255 + 0.5).astype(np.uint8), "L")
            image = image.crop((0, 0, min(tile, image.width), image.height))
            x, y = 8 + c * (tile + 8), 8 + r * (tall + caption_h + 8)
            sheet.paste(image, (x, y + caption_h))
            draw.text((x, y + 3), _caption(entry.params), fill=0)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(path)
    return path
