"""Where the add-on keeps its texture bank, and building it at registration.

An extension gets a per-user folder that survives upgrades (`extension_path_user`); the
add-on's own folder is wiped on upgrade and may be read-only. A legacy add-on (or a folder that
cannot be written) falls back to Blender's user cache, then to the system temp folder.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import bpy

from ...node_groups import CharcoalSettings
from ...node_groups.paper_compositor import PaperSettings
from ...textures import Bank, build_bank, default_specs

# The root package: "bl_ext.<repo>.charcoal" as an extension, "charcoal" as a plain module.
ROOT_PACKAGE = __package__.rsplit(".", 2)[0]  # charcoal_addon.engine lies two levels below it

_bank: Bank | None = None


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / ".write-test"
        probe.write_bytes(b"")
        probe.unlink()
        return True
    except OSError:
        return False


def candidate_folders() -> list[Path]:
    """Texture folders in order of preference."""
    folders = []
    try:
        folders.append(Path(bpy.utils.extension_path_user(ROOT_PACKAGE, path="textures", create=True)))
    except (ValueError, OSError, AttributeError):
        pass  # not running as an extension: fall through to the shared user folders
    user = bpy.utils.user_resource("DATAFILES", path="charcoal/textures")
    if user:
        folders.append(Path(user))
    folders.append(Path(tempfile.gettempdir()) / f"charcoal-textures-{os.getuid() if hasattr(os, 'getuid') else 'user'}")
    return folders


def texture_folder() -> Path:
    """The first writable candidate folder."""
    for folder in candidate_folders():
        if _writable(folder):
            return folder
    raise OSError("no writable folder for the charcoal textures (tried: "
                  + ", ".join(str(f) for f in candidate_folders()) + ")")


def installed_specs() -> list:
    """What registering generates: the paper's bank (CETs, papers), and the textures the default
    material and sheet use (the strokes, the relief and tooth tiles), so the first Apply waits for
    nothing."""
    extra = [CharcoalSettings().texture_spec(), *PaperSettings(edges=True).image_specs().values()]
    return default_specs() + [s for s in extra if s.name not in {d.name for d in default_specs()}]


def ensure_bank() -> Bank:
    """Build the bank (or reuse a valid one) once per session, and return it."""
    global _bank
    if _bank is None or not all(_bank.path(n).is_file() for n in _bank.entries):
        _bank = build_bank(texture_folder(), installed_specs())
    return _bank


def forget_bank() -> None:
    global _bank
    _bank = None
