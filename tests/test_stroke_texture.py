"""The stroke texture (pure numpy): nested thresholds, elongated marks, tiling, validation."""

import numpy as np
import pytest

from charcoal.textures import Gamma, Identity, StrokeSpec, spec_from_dict
from charcoal.textures.strokes import GROUP_PITCH_OF_LENGTH, stroke_field, strokes


@pytest.fixture(scope="module")
def texture():
    return strokes(Identity(), width=256, height=256, seed=3)


def test_coverage_follows_the_operator(texture):
    """A fraction 1 - C^-1(t) of the texels is charcoal at tone t (here C = identity)."""
    for channel in range(4):
        field = texture[..., channel]
        for tone in (0.2, 0.4, 0.6, 0.8):
            assert abs((field > tone).mean() - (1.0 - tone)) < 0.01
    field = stroke_field(Gamma(2.0), 2.5, 256, 256, 20.0, 3.0, 0.0, 7.0, 0.2, seed=1)
    for tone in (0.1, 0.3, 0.6):
        assert abs((field > tone).mean() - (1.0 - tone ** 0.5)) < 0.01


def test_marks_only_add_as_the_tone_darkens(texture):
    """Nested: every texel dark at tone t is dark at every darker tone, and strokes grow."""
    field = texture[..., 0]
    previous = field > 0.95
    for tone in np.linspace(0.9, 0.0, 10):
        dark = field > tone
        assert np.all(dark[previous])
        assert dark.sum() > previous.sum()
        previous = dark


def _correlation(field, dy, dx):
    a = field - field.mean()
    return float((a * np.roll(a, (dy, dx), axis=(0, 1))).mean() / a.var())


def test_strokes_are_elongated_along_their_direction(texture):
    fine = texture[..., 0] > 0.6
    # Along u, not across. (Groups of hatching keep rows alike two rows over, 6 texels across:
    # scattered round grains would be as alike across as along.)
    assert _correlation(fine, 0, 6) > 2 * _correlation(fine, 6, 0)
    cross = texture[..., 1] > 0.6  # strokes at 62 degrees to u
    along = _correlation(cross, 5, 3)  # (dy, dx) = 5.8 px along 59 degrees
    assert along > 1.8 * _correlation(cross, -3, 5)


def test_hatching_is_laid_in_rows_at_mid_tones():
    """The fine strokes lie side by side in rows (pitch 256 / 80 = 3.2 texels for 3-texel strokes),
    every other row darkening first: at a mid tone the coverage one row over is far less alike
    than two rows over. Random centres (the broad field's) leave both uncorrelated, with clumps
    and gaps instead."""
    in_rows = stroke_field(Identity(), 2.5, 256, 256, 18.0, 3.0, 0.0, 7.0, 0.2, seed=3, rows=True)
    scattered = stroke_field(Identity(), 2.5, 256, 256, 18.0, 3.0, 0.0, 7.0, 0.2, seed=3, rows=False)
    for tone in (0.5, 0.7):
        hatched, loose = in_rows > tone, scattered > tone
        assert _correlation(hatched, 3, 0) < 0.05 and _correlation(hatched, 6, 0) > _correlation(hatched, 3, 0) + 0.15
        assert abs(_correlation(loose, 3, 0)) < 0.05 and abs(_correlation(loose, 6, 0)) < 0.05


def _dark_runs_along_u(dark):
    """Lengths of the runs of dark texels along each texel row."""
    edges = np.diff(np.pad(dark.astype(np.int8), ((0, 0), (1, 1))), axis=1)
    return np.nonzero(edges == -1)[1] - np.nonzero(edges == 1)[1]


def test_hatching_rows_end_in_groups_not_streaks():
    """A row's strokes in a group of hatching are laid at the group's middle, not in a chain of
    random ones end to end (which ran on into long streaks across a flat face: "wood grain"):
    at mid tones hardly a dark run along u is longer than a group's pitch (about 2.2 stroke
    lengths, dividing the width: 256 / 6 texels here; chained, 8% of them were at tone 0.5)."""
    in_rows = stroke_field(Identity(), 2.5, 256, 256, 18.0, 3.0, 0.0, 7.0, 0.2, seed=3, rows=True)
    group = 256 / round(256 / (GROUP_PITCH_OF_LENGTH * 18.0))
    for tone in (0.5, 0.7):
        runs = _dark_runs_along_u(in_rows > tone)
        assert (runs > group).mean() < 0.03, (tone, (runs > group).mean())
        assert np.percentile(runs, 95) < group


def test_texture_tiles_in_both_axes(texture):
    """The wrap seam is no different from any other pair of neighbouring texels."""
    field = texture[..., 0]
    inner = np.abs(np.diff(field, axis=1)).mean()
    seam = np.abs(field[:, 0] - field[:, -1]).mean()
    assert seam < 1.3 * inner
    inner_v = np.abs(np.diff(field, axis=0)).mean()
    assert np.abs(field[0] - field[-1]).mean() < 1.3 * inner_v


def test_same_seed_same_texture_and_spec_round_trip():
    a = StrokeSpec(width=64, height=64, length=8.0, seed=5)
    assert np.array_equal(a.generate(), a.generate())
    assert spec_from_dict(a.params()) == a
    assert a.name != StrokeSpec(width=64, height=64, length=8.0, seed=6).name


@pytest.mark.parametrize("bad", [dict(density=0.0), dict(length=1.0), dict(thickness=-1), dict(angle_spread=120),
                                 dict(seed=-1), dict(width=1)])
def test_bad_parameters_name_themselves(bad):
    name = next(iter(bad))
    with pytest.raises(ValueError, match=name):
        StrokeSpec(**bad)
