"""User-facing messages from the API: printed for scripts, kept for operators to report."""

from __future__ import annotations

import sys

history: list = []


def info(text: str) -> None:
    history.append(("INFO", text))
    print(f"charcoal: {text}")


def warn(text: str) -> None:
    history.append(("WARNING", text))
    print(f"charcoal: warning: {text}", file=sys.stderr)


class CharcoalError(ValueError):
    """Bad input from a user or script: the message is one line and says what to change."""
