"""`charcoal textures`: writes the bank; bad input gives one line and a non-zero exit."""

import json

import pytest

from scenes import run_cli


def test_textures_writes_pngs_and_a_manifest(tmp_path):
    out = tmp_path / "bank"
    result = run_cli(["textures", "--out", str(out), "--size", "64", "--gamma", "2", "--density", "0.5"], timeout=120)
    assert result.returncode == 0, result.stderr
    manifest = json.loads((out / "bank.json").read_text())
    files = sorted(p.name for p in out.glob("*.png"))
    assert sorted(e["file"] for e in manifest["entries"]) == files
    assert len(files) == 1 + 3  # one CET and the three papers
    cet_entry = next(e for e in manifest["entries"] if e["params"]["kind"] == "cet")
    assert cet_entry["params"]["operator"] == {"kind": "gamma", "gamma": 2.0}
    assert cet_entry["params"]["density"] == 0.5


def test_contact_sheet(tmp_path):
    from PIL import Image

    result = run_cli(["textures", "--out", str(tmp_path), "--size", "64", "--contact-sheet"], timeout=120)
    assert result.returncode == 0, result.stderr
    sheet = Image.open(tmp_path / "contact_sheet.png")
    assert sheet.width > 4 * 64 and sheet.height > 4 * 64


@pytest.mark.parametrize(
    "args, words",
    [
        (["textures", "--out", "X", "--gamma", "0"], "gamma"),
        (["textures", "--out", "X", "--gamma", "steep"], "gamma"),
        (["textures", "--out", "X", "--density", "-2"], "density"),
        (["textures", "--out", "X", "--size", "1"], "--size"),
        (["textures", "--out", "X", "--size", "16"], "--size"),
        (["textures"], "--out"),
        (["paint"], "invalid choice"),
        (["textures", "--out", "/proc/no/such/place"], "cannot write"),
    ],
)
def test_bad_input_exits_non_zero_with_one_line(tmp_path, args, words):
    args = [str(tmp_path / a) if a == "X" else a for a in args]
    result = run_cli(args, timeout=120)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("charcoal: error:") and words in lines[0]
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "X").exists()
