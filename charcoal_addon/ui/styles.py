"""Styles: the built-in presets and the user's own, saved in the extension's user folder.

A style is the look of a material (operator, grain, smudge, stage), not where its grain sits
or which light shades it, so a style moves between models and scenes. User styles are JSON
files in the extension's user folder (kept across upgrades; the add-on's own folder is wiped
and may be read-only), with a fallback for a legacy add-on install.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import bpy

from ...node_groups import PRESETS, STYLE_PAPER, CharcoalSettings
from .. import api
from ..engine.texture_cache import ROOT_PACKAGE

# Where a material sits (its grain plane, light, a ground's table edge): not part of its look.
PLACEMENT = ("grain_space", "uv_map", "object_plane", "object_scale", "light", "sun", "table_line", "table_edge")
MAX_BYTES = 64 * 1024  # a style is a few hundred bytes: anything far larger is not one
NAME = re.compile(r"^[\w][\w \-]{0,62}$")


def folder() -> Path:
    try:
        return Path(bpy.utils.extension_path_user(ROOT_PACKAGE, path="styles", create=True))
    except (ValueError, OSError, AttributeError):
        return Path(bpy.utils.user_resource("SCRIPTS", path="presets/charcoal_styles", create=True))


def look(settings: CharcoalSettings) -> dict:
    return {k: v for k, v in settings.to_dict().items() if k not in PLACEMENT}


def user_styles() -> list:
    return sorted(p.stem for p in folder().glob("*.json"))


def save(name: str, settings: CharcoalSettings) -> Path:
    if not NAME.match(name or "") or name in PRESETS:
        raise api.CharcoalError(f"style name must be 1-63 letters, digits, spaces, - or _ and not a built-in; "
                                f"got {name!r}")
    path = folder() / f"{name}.json"
    path.write_text(json.dumps(look(settings), indent=2, sort_keys=True))
    return path


def _checked(name: str) -> str:
    if not NAME.match(name or ""):
        raise api.CharcoalError(f"style name must be 1-63 letters, digits, spaces, - or _; got {name!r}")
    return name


def load(name: str) -> dict:
    """The look of a built-in or user style, as settings changes."""
    if name in PRESETS:
        return look(PRESETS[name])
    path = folder() / f"{_checked(name)}.json"
    try:
        if path.stat().st_size > MAX_BYTES:
            raise ValueError(f"larger than {MAX_BYTES // 1024} KiB")
        data = json.loads(path.read_text())
        CharcoalSettings.from_dict(data)  # validate before anything changes
    except (OSError, ValueError, TypeError, RecursionError) as error:  # RecursionError: nesting too deep
        text = str(error) if not isinstance(error, RecursionError) else "nested too deeply"
        text = " ".join(text.split())  # one line, however the file was written
        raise api.CharcoalError(f"style {name!r} cannot be read: {text[:200]}{'...' if len(text) > 200 else ''}") from None
    return data


def remove(name: str) -> bool:
    path = folder() / f"{_checked(name)}.json"
    if path.is_file():
        path.unlink()
        return True
    return False


def apply(material, name: str) -> CharcoalSettings:
    changes = load(name)
    if "curve" in changes:
        changes["curve"] = tuple(tuple(p) for p in changes["curve"])
    settings = api.configure(material, **changes)
    paper = STYLE_PAPER.get(name)
    if paper and api.paper_settings(bpy.context.scene) is not None:  # the style's sheet, if paper is on
        api.add_paper(bpy.context.scene, **paper)
    return settings
