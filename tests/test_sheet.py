"""The sheet's textures: paper types, tooth (height) and relief tiles, and their bank specs."""

import numpy as np
import pytest

from charcoal.textures import PAPER_COLOURS, PAPER_TYPES, SheetSpec, build_bank, sheet_relief, sheet_tooth
from charcoal.textures.sheet import sheet_height
from charcoal.textures.bank import spec_from_dict


@pytest.mark.parametrize("kind", sorted(PAPER_TYPES))
def test_tooth_is_uniform_float32_and_tiles(kind):
    tooth = sheet_tooth(128, 96, kind, seed=3)
    assert tooth.dtype == np.float32 and tooth.shape == (96, 128)
    assert 0.0 < tooth.min() and tooth.max() < 1.0
    # Equalised: every decile holds a tenth of the texels (what keeps the deposit's mean tone).
    counts = np.histogram(tooth, bins=10, range=(0, 1))[0]
    assert np.abs(counts - tooth.size / 10).max() <= 1
    for axis in (0, 1):  # the seam is no bigger a step than any other neighbour step
        steps = np.abs(np.diff(tooth, axis=axis)).mean()
        seam = np.abs(np.take(tooth, 0, axis=axis) - np.take(tooth, -1, axis=axis)).mean()
        assert seam < 1.3 * steps


def test_relief_and_tooth_are_one_sheet():
    # The relief is the height's emboss: its derivative along the light follows the height's.
    field, relief = sheet_height(128, 128, "medium"), sheet_relief(128, 128, "medium", light_angle=0.0)
    slope = np.roll(field, -1, axis=1) - np.roll(field, 1, axis=1)
    assert np.corrcoef(slope.ravel(), relief.ravel())[0, 1] > 0.5
    assert relief.dtype == np.float32 and 0.0 <= relief.min() and relief.max() <= 1.0
    # And the tooth is the same grain: charcoal on its peaks, leaning a little to the side the
    # relief shows in shadow (its light's side away), so the marks show the paper's own pattern
    # without its emboss; still uniform in (0, 1) for the deposit.
    tooth = sheet_tooth(128, 128, "medium", light_angle=0.0)
    assert np.corrcoef(tooth.ravel(), field.ravel())[0, 1] > 0.9
    assert -0.4 < np.corrcoef(tooth.ravel(), relief.ravel())[0, 1] < -0.1
    assert abs(np.histogram(tooth, bins=10, range=(0, 1))[0] / tooth.size - 0.1).max() < 0.01


def _feature_size(image):
    centred = image - image.mean()
    acf = np.fft.ifft(np.abs(np.fft.fft(centred, axis=1)) ** 2, axis=1).real.mean(axis=0)
    return int(np.argmax(acf / acf[0] < 0.5))


def test_paper_types_differ_as_real_papers():
    def grain(kind):  # the height as uniform ranks (the tooth before it leans to the relief's slope)
        field = sheet_height(256, 256, kind)
        return np.argsort(np.argsort(field, axis=None)).reshape(field.shape) / field.size

    sizes = {k: _feature_size(grain(k)) for k in PAPER_TYPES}
    assert sizes["smooth"] <= sizes["medium"] < sizes["rough"]  # charcoal paper: a coarser tooth
    assert 1 <= sizes["smooth"] and sizes["medium"] <= 3  # fine tooth, 1-3 pixels
    laid = sheet_tooth(256, 256, "laid")
    rows = laid.mean(axis=1) - 0.5  # the laid lines run along u: rows alternate light and dark
    assert rows.std() > 3 * (sheet_tooth(256, 256, "medium").mean(axis=1) - 0.5).std()
    assert PAPER_TYPES["smooth"].depth < PAPER_TYPES["medium"].depth < PAPER_TYPES["rough"].depth


def test_default_sheet_is_off_white_and_shallow():
    # The group's bump on the default colour, as the compositor computes it (display values).
    kind = PAPER_TYPES["medium"]
    relief = sheet_relief(640, 480, "medium")
    luminance = np.dot(PAPER_COLOURS["white"], (0.2126, 0.7152, 0.0722))
    sheet = luminance * (1.0 - kind.depth * (1.0 - relief) ** 2)
    assert sheet.mean() >= 0.94 and sheet.std() <= 0.03
    assert luminance < 1.0  # off-white


def test_deterministic_and_seeded():
    assert sheet_tooth(64, 64, seed=1).tobytes() == sheet_tooth(64, 64, seed=1).tobytes()
    assert sheet_tooth(64, 64, seed=1).tobytes() != sheet_tooth(64, 64, seed=2).tobytes()


@pytest.mark.parametrize("kwargs, name", [({"paper_type": "canvas"}, "paper_type"), ({"layer": "x"}, "layer"),
                                          ({"coarseness": 0.1}, "coarseness"), ({"width": 0}, "width"),
                                          ({"light_angle": float("nan")}, "light_angle"), ({"seed": -1}, "seed")])
def test_invalid_spec(kwargs, name):
    with pytest.raises(ValueError, match=name):
        SheetSpec(**kwargs)


def test_bank_round_trip(tmp_path):
    specs = [SheetSpec("rough", "height", width=64, height=64), SheetSpec("rough", "relief", width=64, height=64)]
    bank = build_bank(tmp_path, specs)
    assert sorted(bank.generated) == sorted(s.name for s in specs)
    assert [spec_from_dict(s.params()) for s in specs] == specs
    assert build_bank(tmp_path, specs).reused == [s.name for s in specs]


def test_the_sheets_unevenness_is_uniform_and_slow():
    from charcoal.textures.sheet import sheet_wobble

    slow = sheet_wobble(256, 256, seed=2)
    uneven, wander = slow[..., 2], slow[..., 0]
    counts = np.histogram(uneven, bins=10, range=(0, 1))[0]
    assert np.abs(counts - uneven.size / 10).max() <= 1  # equalised: every share of the sheet alike

    def lagged(field, lag):
        return np.corrcoef(field.ravel(), np.roll(field, lag, axis=1).ravel())[0, 1]

    # Patches far larger than the contour's wander: still alike 20 texels on, where the wander is not.
    assert lagged(uneven, 20) > 0.7 and lagged(wander, 20) < 0.3
