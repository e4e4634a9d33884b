"""Command line options of the settings, made from the settings table's rows (bpy-free).

A row with a `flag` becomes that option; a paper row's option value lands in `paper_<name>`.
"""

from __future__ import annotations

import argparse

from ...node_groups.settings_table import MATERIAL, PAPER

PAPER_PREFIX = "paper_"


def add_setting_options(parser, table=MATERIAL, prefix: str = "") -> None:
    """One option per row with a flag: choices for a choice, else a number of the row's kind."""
    for row in table:
        if not row.flag:
            continue
        if row.kind == "choice":
            kind = {"choices": row.choices}
        elif row.kind == "bool":
            kind = {"action": argparse.BooleanOptionalAction, "default": None}
        else:
            kind = {"type": int if row.kind == "int" else float}
        unit = f" ({row.unit})" if row.unit else ""
        parser.add_argument(row.flag, dest=prefix + row.name, help=f"{row.help}{unit}", **kind)


def setting_changes(args, table=MATERIAL, prefix: str = "") -> dict:
    """{setting: value} for every option of `table` given on the command line."""
    return {row.name: getattr(args, prefix + row.name) for row in table
            if row.flag and getattr(args, prefix + row.name, None) is not None}


def add_paper_options(parser) -> None:
    add_setting_options(parser, PAPER, PAPER_PREFIX)


def paper_changes(args) -> dict:
    return setting_changes(args, PAPER, PAPER_PREFIX)
