"""The hand's marks on the sheet (textures/handling.py): dust, finger swipes, eraser dabs."""

import math

import numpy as np
import pytest

from charcoal.textures import SheetSpec
from charcoal.textures.bank import spec_from_dict
from charcoal.textures.handling import DRAG_ANGLE, sheet_handling

SIDE = 1024


@pytest.fixture(scope="module")
def marks():
    return sheet_handling(SIDE, SIDE, seed=3)


def _moved(field, distance, angle):
    """field(p + distance x direction): rows are y up (row 0 is the bottom, as every tile)."""
    dx = round(distance * math.cos(math.radians(angle)))
    dy = round(distance * math.sin(math.radians(angle)))
    return np.roll(field, (-dy, -dx), axis=(0, 1))


def _lagged(field, distance, angle):
    return np.corrcoef(field.ravel(), _moved(field, distance, angle).ravel())[0, 1]


def test_the_tile_is_float_in_0_1_seeded_and_opaque(marks):
    assert marks.shape == (SIDE, SIDE, 4) and marks.dtype == np.float32
    assert marks.min() >= 0.0 and marks.max() <= 1.0 and np.all(marks[..., 3] == 1.0)
    np.testing.assert_array_equal(marks, sheet_handling(SIDE, SIDE, seed=3))
    assert not np.array_equal(marks, sheet_handling(SIDE, SIDE, seed=4))
    swipes, dust, eraser = marks[..., 0], marks[..., 1], marks[..., 2]
    # Marks here and there, not a layer over everything: most of the sheet has no swipe or eraser.
    assert 0.005 < (swipes > 0.05).mean() < 0.2 and 0.001 < (eraser > 0.05).mean() < 0.1
    assert (dust == 0).mean() > 0.1 and 0.1 < dust.mean() < 0.5  # a patchy haze, clean in places


def test_marks_wrap_across_the_tiles_edges():
    """A swipe that runs off one edge goes on at the other: one laid over the tile's corner is
    the same swipe as one laid in its middle, moved."""
    from charcoal.textures.handling import _lay

    for hard in (False, True):
        middle, corner = np.zeros((128, 160)), np.zeros((128, 160))
        _lay(middle, np.random.default_rng(1), (80, 64), DRAG_ANGLE, 90.0, 20.0, streaks=not hard, hard=hard)
        _lay(corner, np.random.default_rng(1), (0, 0), DRAG_ANGLE, 90.0, 20.0, streaks=not hard, hard=hard)
        assert middle.max() > 0.4 and (middle > 0.05).mean() < 0.2
        np.testing.assert_array_equal(np.roll(middle, (-64, -80), axis=(0, 1)), corner)


def test_swipes_run_along_the_drag_and_the_eraser_across_it(marks):
    swipes, eraser = marks[..., 0], marks[..., 2]
    along, across = _lagged(swipes, 20, DRAG_ANGLE), _lagged(swipes, 20, DRAG_ANGLE + 90.0)
    assert along > 1.8 * across, (along, across)
    assert _lagged(eraser, 10, DRAG_ANGLE + 90.0) > 1.8 * _lagged(eraser, 10, DRAG_ANGLE)


@pytest.mark.parametrize("seed", range(6))
def test_a_swipe_comes_down_firm_and_trails_off_along_the_drag(seed):
    """Where the finger came down the swipe rises at once; along the drag it fades out slowly,
    whatever its own fade: its strongest point lies in the first third of its length, and it
    keeps a tenth of that over at least a third more."""
    from charcoal.textures.handling import _lay

    field, length = np.zeros((256, 256)), 150.0
    _lay(field, np.random.default_rng(seed), (128, 128), 0.0, length, 20.0, streaks=False, hard=False)
    along = field.max(axis=0)  # the drag runs along x: the strongest across each column
    touched = np.flatnonzero(along > 0.01)
    start, peak = touched[0], int(np.argmax(along))
    assert abs(start - (128 - length / 2)) < 4 and touched[-1] < 128 + length / 2 + 4
    assert peak - start < length / 3, (start, peak)
    assert np.flatnonzero(along > 0.1 * along.max())[-1] - peak > length / 3


def test_the_marks_are_a_layer_of_the_sheet_in_the_bank():
    spec = SheetSpec("medium", "handling", width=64, height=64, seed=5)
    assert spec.channels == 4 and spec_from_dict(spec.params()) == spec
    np.testing.assert_array_equal(spec.generate(), sheet_handling(64, 64, seed=5))
    with pytest.raises(ValueError, match="layer must be one of"):
        SheetSpec("medium", "hands")
