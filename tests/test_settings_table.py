"""The settings table is the one source: settings, sockets, options and README follow it."""

import argparse
import dataclasses
from pathlib import Path

import pytest

from charcoal.node_groups import CharcoalSettings, enhance_spec, smudge_spec
from charcoal.node_groups.charcoal_strokes import strokes_spec
from charcoal.node_groups.paper_compositor import PaperSettings, paper_spec
from charcoal.node_groups.settings_table import MATERIAL, PAPER, Setting, animated, markdown_table
from charcoal.charcoal_addon.batch.options import add_paper_options, add_setting_options, paper_changes, setting_changes

README = Path(__file__).resolve().parent.parent / "README.md"


@pytest.mark.parametrize("table", [MATERIAL, PAPER], ids=["material", "paper"])
def test_readme_holds_the_tables_verbatim(table):
    assert markdown_table(table) in README.read_text()


@pytest.mark.parametrize("cls, table", [(CharcoalSettings, MATERIAL), (PaperSettings, PAPER)])
def test_the_dataclass_fields_are_the_rows(cls, table):
    fields = dataclasses.fields(cls)
    assert [f.name for f in fields] == [r.name for r in table]
    assert [f.default for f in fields] == [r.default for r in table]
    cls()  # every default passes its own row's check


@pytest.mark.parametrize("cls, table", [(CharcoalSettings, MATERIAL), (PaperSettings, PAPER)])
def test_every_ranged_row_rejects_values_outside_its_range(cls, table):
    for row in table:
        if row.kind not in ("float", "int") or row.name == "coarseness":  # coarseness: the tile's bound first
            continue
        low, high = row.hard
        cls(**{row.name: low})
        cls(**{row.name: high})
        for bad in (low - 1, high + 1):
            with pytest.raises(ValueError, match=row.name):
                cls(**{row.name: bad})


def inputs(spec):
    return {s.name: s for s in spec.inputs}


def test_group_sockets_take_range_and_default_from_the_driving_row():
    groups = {"Charcoal Enhance": inputs(enhance_spec()), "Charcoal Smudge": inputs(smudge_spec()),
              "Charcoal Strokes": inputs(strokes_spec()), "Charcoal Paper": inputs(paper_spec())}
    driving = [r for r in MATERIAL + PAPER if r.socket]
    assert {r.name for r in animated()} <= {r.name for r in driving}
    # These drive Math nodes of the material itself (no group input to check).
    assert [r.name for r in driving if r.node not in groups] == [
        "direction_variety", "size_variety", "tone_jitter", "reflected_light", "table_line", "wall"]
    driving = [r for r in driving if r.node in groups]
    for row in driving:
        socket = groups[row.node][row.socket]
        assert (socket.default, socket.min, socket.max) == tuple(row.socket_options().values()), row.name
    angle = groups["Charcoal Enhance"]["Stroke Angle"]
    assert angle.default == pytest.approx(0.7853981633974483) and angle.max == pytest.approx(6.283185307179586)


def test_socket_values_follow_the_rows_expressions():
    values = CharcoalSettings(stroke_angle=90.0, stage="grain", gamma=3.0).socket_values()
    assert values[("Charcoal Enhance", "Stroke Angle")] == pytest.approx(1.5707963267948966)
    assert values[("Charcoal Smudge", "Stage")] == 3.0
    assert values[("Charcoal Enhance", "Gamma")] == 3.0


def test_command_line_options_are_the_rows_with_a_flag():
    parser = argparse.ArgumentParser()
    add_setting_options(parser)
    add_paper_options(parser)
    args = parser.parse_args(["--gamma", "3", "--levels", "4", "--stage", "grain", "--paper-strength", "0.5"])
    assert setting_changes(args) == {"gamma": 3.0, "levels": 4, "stage": "grain"}
    assert paper_changes(args) == {"strength": 0.5}
    with pytest.raises(SystemExit):
        parser.parse_args(["--light", "moon"])
    flags = {a.option_strings[0] for a in parser._actions if a.option_strings} - {"-h"}
    assert flags == {r.flag for r in MATERIAL + PAPER if r.flag}


def test_a_new_row_is_a_new_setting():
    row = Setting("sharpness", "float", 0.5, hard=(0.0, 1.0))
    assert row.check(0.25) == 0.25 and row.key == "charcoal_sharpness"
    with pytest.raises(ValueError, match="sharpness"):
        row.check(2.0)
