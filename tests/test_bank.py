"""The texture bank: built once, reused while valid, repaired when damaged."""

import json
import os

import numpy as np
import pytest

from charcoal.textures import CETSpec, Gamma, PaperSpec, build_bank, default_specs, read_png16, cet, paper
from charcoal.textures.bank import MANIFEST

SMALL = [CETSpec(Gamma(g), d, width=64, height=64) for g in (1.5, 3.0) for d in (0.5, 1.0)] + [
    PaperSpec(coarseness=2.0, width=64, height=64)
]


def test_build_writes_every_file_and_manifest(tmp_path):
    bank = build_bank(tmp_path, SMALL)
    assert sorted(bank.generated) == sorted(s.name for s in SMALL) and bank.reused == []
    manifest = json.loads((tmp_path / MANIFEST).read_text())
    assert len(manifest["entries"]) == len(SMALL)
    for entry in manifest["entries"]:
        assert (tmp_path / entry["file"]).is_file()
        assert entry["params"]["kind"] in ("cet", "paper")


def test_files_hold_the_generated_textures(tmp_path):
    bank = build_bank(tmp_path, SMALL)
    spec = SMALL[0]
    stored = read_png16(bank.path(spec.name))
    expected = cet(spec.operator, spec.density, 64, 64)
    assert np.abs(stored - expected).max() <= 0.5 / 65535 + 1e-7  # 16-bit rounding only
    paper_spec = SMALL[-1]
    assert np.abs(read_png16(bank.path(paper_spec.name)) - paper(64, 64, 2.0)).max() < 1e-4


def test_intact_bank_is_reused_not_rebuilt(tmp_path):
    build_bank(tmp_path, SMALL)
    stamps = {p.name: p.stat().st_mtime_ns for p in tmp_path.glob("*.png")}
    again = build_bank(tmp_path, SMALL)
    assert again.generated == [] and len(again.reused) == len(SMALL)
    assert {p.name: p.stat().st_mtime_ns for p in tmp_path.glob("*.png")} == stamps


@pytest.mark.parametrize("damage", ["delete", "truncate", "flip_byte"])
def test_damaged_file_is_regenerated(tmp_path, damage):
    bank = build_bank(tmp_path, SMALL)
    victim = SMALL[1].name
    path = bank.path(victim)
    original = path.read_bytes()
    if damage == "delete":
        path.unlink()
    elif damage == "truncate":
        path.write_bytes(original[: len(original) // 2])
    else:
        data = bytearray(original)
        data[len(data) // 2] ^= 0xFF
        path.write_bytes(bytes(data))
    again = build_bank(tmp_path, SMALL)
    assert again.generated == [victim]
    assert path.read_bytes() == original


def test_corrupt_manifest_rebuilds_everything(tmp_path):
    build_bank(tmp_path, SMALL)
    (tmp_path / MANIFEST).write_text("{ not json")
    assert len(build_bank(tmp_path, SMALL).generated) == len(SMALL)


def test_changed_parameters_regenerate_only_that_texture(tmp_path):
    build_bank(tmp_path, SMALL)
    changed = SMALL[:-1] + [PaperSpec(coarseness=3.0, width=64, height=64)]
    again = build_bank(tmp_path, changed)
    assert again.generated == [changed[-1].name]


def test_default_bank_has_the_papers_operators_and_densities():
    specs = default_specs()
    cets = [s for s in specs if s.kind == "cet"]
    assert {s.operator.gamma for s in cets} == {1.5, 2.5, 3.5}
    assert len(cets) == 12 and len([s for s in specs if s.kind == "paper"]) == 3
    assert len({s.name for s in specs}) == len(specs)


def test_duplicate_specs_are_rejected(tmp_path):
    with pytest.raises(ValueError, match="distinct"):
        build_bank(tmp_path, [SMALL[0], SMALL[0]])


def test_spec_validation_happens_before_anything_is_written(tmp_path):
    with pytest.raises(ValueError, match="density"):
        CETSpec(Gamma(2.0), density=-1)
    assert not os.listdir(tmp_path)
