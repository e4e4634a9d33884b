"""Construction lines, without Blender: each figure's envelope of straight lines run past its corners."""

import numpy as np
import pytest

from charcoal.textures.construction import MIN_EXTENT, block_in, hull_sample

W, H = 320, 240


def square(x0, y0, side, step=2.0):
    """A filled square's points on the frame (x right, y down)."""
    xs, ys = np.meshgrid(np.arange(x0, x0 + side + 1e-9, step), np.arange(y0, y0 + side + 1e-9, step))
    return np.stack([xs.ravel(), ys.ravel()], axis=1)


def inside(image, x0, y0, side, margin):
    return image[int(y0 + margin):int(y0 + side - margin), int(x0 + margin):int(x0 + side - margin)]


def test_the_hull_sample_keeps_the_corners_of_a_cube():
    grid = np.stack(np.meshgrid(*[np.linspace(-1.0, 1.0, 21)] * 3), axis=-1).reshape(-1, 3)
    sample = hull_sample(grid)
    corners = {tuple(c) for c in np.array(np.meshgrid([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0])).T.reshape(-1, 3)}
    assert corners <= {tuple(p) for p in sample}
    assert len(sample) < len(grid) / 20  # a few points to project, not the mesh
    assert {tuple(p) for p in sample} <= {tuple(p) for p in grid}
    # The outline from any side is the cube's: the sample's extent along a direction is the grid's.
    rng = np.random.default_rng(1)
    for direction in rng.normal(size=(20, 3)):
        direction /= np.linalg.norm(direction)
        assert (sample @ direction).max() == pytest.approx((grid @ direction).max(), abs=0.05)


def test_lines_lie_on_the_envelope_and_run_past_its_corners():
    x0, y0, side = 110.0, 70.0, 100.0
    lines = block_in([square(x0, y0, side)], W, H, seed=3, weight=0.8)
    assert lines.dtype == np.float32 and lines.shape == (H, W)
    # Support lines touch the figure and lie outside it, their strands and second pass further
    # out: inside, only a line's waver and bow (a pixel or two) reach in.
    assert inside(lines, x0, y0, side, 3).max() == 0.0
    drawn = lines > 0.1
    ys, xs = np.nonzero(drawn)
    outside_box = (xs < x0 - 8) | (xs > x0 + side + 8) | (ys < y0 - 8) | (ys > y0 + side + 8)
    assert outside_box.sum() > 100  # past the corners
    assert 0.6 <= lines.max() <= 1.0  # the hardest stretch near the weight (two passes)
    shorter = block_in([square(x0, y0, side)], W, H, seed=3, weight=0.8, overshoot=0.0)
    assert (shorter > 0.1).sum() < drawn.sum()


def test_no_line_crosses_the_whole_frame():
    # A long, thin figure: its envelope's sides are spread round the circle (at least 360 / 8
    # degrees apart, give or take a little), so its corners lie near it, and so do its lines.
    size = 2000
    thin = np.array([[900.0, 995.0], [1100.0, 995.0], [1100.0, 1005.0], [900.0, 1005.0]])
    farthest = 0.0
    for seed in range(10):
        ys, xs = np.nonzero(block_in([thin], size, size, seed=seed) > 0.05)
        farthest = max(farthest, np.hypot(xs - 1000.0, ys - 1000.0).max())
    assert 110.0 < farthest < 300.0  # past its ends (100 px from its middle), not far past


def test_the_same_figures_and_seed_give_the_same_lines():
    figure = square(60.0, 50.0, 80.0)
    first = block_in([figure], W, H, seed=5)
    assert np.array_equal(first, block_in([figure], W, H, seed=5))
    assert not np.array_equal(first, block_in([figure], W, H, seed=6))


def test_a_figures_lines_stay_when_another_comes():
    left, right = square(20.0, 60.0, 80.0), square(220.0, 60.0, 80.0)
    alone = block_in([left], W, H, seed=2, keys=[11])
    both = block_in([right, left], W, H, seed=2, keys=[12, 11])
    assert np.array_equal(alone[:, :150], both[:, :150])
    assert both[:, 200:].max() > 0.1


def test_overlapping_figures_are_blocked_in_as_one():
    big, small = square(80.0, 40.0, 160.0), square(120.0, 80.0, 50.0)
    lines = block_in([big, small], W, H, seed=4)
    # The small one inside the big one's box: no envelope of its own across the big one.
    assert inside(lines, 80.0, 40.0, 160.0, 3).max() == 0.0
    apart = block_in([square(20.0, 60.0, 60.0), square(200.0, 60.0, 60.0)], W, H, seed=4)
    assert apart[:, :120].max() > 0.1 and apart[:, 170:].max() > 0.1


def test_nothing_to_block_in_draws_nothing():
    assert block_in([], W, H).max() == 0.0
    assert block_in([square(60.0, 50.0, 80.0)], W, H, weight=0.0).max() == 0.0
    tiny = square(100.0, 100.0, MIN_EXTENT / 2, step=0.5)
    assert block_in([tiny], W, H).max() == 0.0
    off_frame = square(5000.0, 5000.0, 100.0)
    assert block_in([off_frame], W, H).max() == 0.0
    holes = square(60.0, 50.0, 80.0)
    holes[::7] = np.nan  # points behind the camera, or undefined, are left out
    assert block_in([holes], W, H).max() > 0.1
    assert block_in([holes[:0]], W, H).max() == 0.0


@pytest.mark.parametrize("kwargs, message", [
    ({"width": 1}, "width"), ({"height": 10**6}, "height"), ({"weight": 1.5}, "weight"),
    ({"overshoot": -1.0}, "overshoot"), ({"sides": (2, 5)}, "sides"), ({"sides": (6, 5)}, "sides"),
    ({"sides": 5}, "sides"), ({"seed": -1}, "seed"), ({"keys": [1, 2]}, "keys"), ({"keys": [-3]}, "seed"),
])
def test_bad_input_is_named(kwargs, message):
    arguments = {"figures": [square(60.0, 50.0, 80.0)], "width": W, "height": H, **kwargs}
    with pytest.raises(ValueError, match=message):
        block_in(**arguments)


def test_a_figure_must_be_points_on_the_frame():
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        block_in([np.zeros((10, 3))], W, H)
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        hull_sample(np.zeros((10, 2)))


def test_the_hull_sample_of_many_points_is_taken_in_chunks(monkeypatch):
    from charcoal.textures import construction

    rng = np.random.default_rng(3)
    cloud = rng.normal(size=(3 * construction.HULL_CHUNK + 17, 3))
    cloud[-1] = (9.0, 9.0, 9.0)  # an extreme point in the last, short chunk
    chunked = {tuple(p) for p in hull_sample(cloud)}
    monkeypatch.setattr(construction, "HULL_CHUNK", len(cloud))  # all of them at once
    assert chunked == {tuple(p) for p in hull_sample(cloud)}
    assert (9.0, 9.0, 9.0) in chunked


@pytest.mark.parametrize("whole", [30.0, 200.0, 1500.0])
def test_a_long_line_is_laid_as_several_overlapping_strokes(whole):
    # A ruled line is one stroke end to end; a hand lays a long guide line as a few shorter
    # strokes along one course, each running on into the next (or stopping just short of it).
    from charcoal.textures.construction import PIECE_LENGTH, PIECE_OVERLAP, _pieces

    for seed in range(20):
        pieces = _pieces(whole, np.random.default_rng(seed))
        assert pieces[0][0] == 0.0 and pieces[-1][1] == 1.0  # from end to end of the line
        assert whole / PIECE_LENGTH[1] - 1 <= len(pieces) <= whole / PIECE_LENGTH[0] + 1
        for (_, end), (start, _) in zip(pieces, pieces[1:]):
            assert -PIECE_OVERLAP[1] <= (start - end) * whole <= -PIECE_OVERLAP[0] + 1e-9  # into the last, or a small gap
        assert all(0.0 <= a < b <= 1.0 for a, b in pieces)
    if whole >= 1000.0:
        assert len(pieces) >= 8


def test_the_second_pass_restates_the_line_drifting_away_from_one_end():
    # Two parallel passes read as a ruled double line; a hand restating a line starts on the
    # first and strays from it as it goes.
    from charcoal.textures.construction import PASSES, _draw

    rows = np.arange(200.0)[:, None]

    def centre(image, x0):
        part = image[:, x0:x0 + 60]
        return (part * rows).sum() / part.sum()

    for seed in range(6):
        passes = [np.zeros((200, 700), dtype=np.float32) for _ in PASSES]
        _draw(passes, np.array([100.0, 100.0]), np.array([600.0, 100.0]), (0.0, 1.0), np.random.default_rng(seed),
              1.0, 0.0)
        apart = [centre(passes[1], x0) - centre(passes[0], x0) for x0 in (105, 535)]
        assert min(apart) > 0.5  # the second pass beside the first, away from the figure
        assert abs(apart[1] - apart[0]) > 1.0  # pixels further apart at one end (at least 0.3 x RESTATED_DRIFT x 500)
