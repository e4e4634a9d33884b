"""User-facing messages from the API (printed: scripts and the command line read them)."""

from __future__ import annotations

import sys


def info(text: str) -> None:
    print(f"charcoal: {text}")


def warn(text: str) -> None:
    print(f"charcoal: warning: {text}", file=sys.stderr)


class CharcoalError(ValueError):
    """Bad input from a user or script: the message is one line and says what to change."""
