"""Checks that can be made before a render starts, so a run fails before its first frame and
never leaves a half-written file behind."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from .messages import CharcoalError


def user_path(text) -> Path:
    """`text` as a path with ~ expanded; CharcoalError (not RuntimeError) for ~user of no user."""
    try:
        return Path(text).expanduser()
    except (RuntimeError, KeyError):
        raise CharcoalError(f"cannot expand the home folder in {str(text)!r}: no such user") from None
    except TypeError:
        raise CharcoalError(f"a path must be text, got {text!r}") from None


def check_writable(folder: Path, create: bool) -> None:
    """Fail unless a file can be made in `folder` (made first if `create`): probed by writing
    one, since permissions alone do not tell (root, /proc, read-only mounts)."""
    if create:
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise CharcoalError(f"cannot create the output folder {folder}: {error.strerror or error}") from None
    if not folder.is_dir():
        raise CharcoalError(f"output folder {folder} does not exist")
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".charcoal-probe-"):
            pass
    except OSError as error:
        raise CharcoalError(f"cannot write into the output folder {folder}: {error.strerror or error}") from None


def partial_path(path: Path) -> Path:
    """Where a render is written before it is renamed to `path` (same folder: an atomic rename)."""
    return path.with_name(f".{path.stem}.charcoal-partial{path.suffix}")


def finish(partial: Path, path: Path) -> None:
    """Move a finished render into place, in one step."""
    os.replace(partial, path)


def discard(partial: Path) -> None:
    try:
        partial.unlink()
    except FileNotFoundError:
        pass


def non_finite_vertices(mesh) -> int:
    """How many vertices of `mesh` have a NaN or infinite coordinate."""
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return int((~np.isfinite(co.reshape(-1, 3))).any(axis=1).sum())


def check_finite(objects) -> None:
    """Fail on the first (evaluated) mesh object with non-finite vertices, naming it and the count."""
    for obj in objects:
        bad = non_finite_vertices(obj.data)
        if bad:
            raise CharcoalError(f"mesh {obj.name!r} has {bad} vertices with non-finite (NaN or infinite) "
                                f"coordinates: fix them or hide the object from renders")
