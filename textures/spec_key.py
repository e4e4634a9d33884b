"""The short key of a texture spec's parameters, in its name and file (shared by every spec)."""

from __future__ import annotations

import hashlib
import json


def params_key(params: dict) -> str:
    return hashlib.sha256(json.dumps(params, sort_keys=True).encode()).hexdigest()[:8]
