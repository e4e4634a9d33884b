"""Contrast enhancement operators: shape, validation and round-trips."""

import math

import numpy as np
import pytest

from charcoal.textures import Banded, Gamma, Identity, PiecewiseLinear, Step, operator_from_dict

XS = np.linspace(0.0, 1.0, 1001)
ALL = [Identity(), Gamma(1.5), Gamma(3.5), Gamma(0.5), PiecewiseLinear(((0, 0), (0.4, 0.1), (0.8, 0.5), (1, 1))), Step(1), Step(4),
       Banded(Gamma(1.3), 3, 0.75), Banded(PiecewiseLinear(((0, 0), (0.5, 0.2), (1, 1))), 2, 1.0)]


@pytest.mark.parametrize("op", ALL, ids=lambda o: o.label)
def test_endpoints_and_range(op):
    ys = op(XS)
    assert ys[0] == pytest.approx(0.0) and ys[-1] == pytest.approx(1.0)
    assert ys.min() >= 0.0 and ys.max() <= 1.0


@pytest.mark.parametrize("op", ALL, ids=lambda o: o.label)
def test_monotone(op):
    assert np.all(np.diff(op(XS)) >= -1e-12)


@pytest.mark.parametrize("op", ALL, ids=lambda o: o.label)
def test_inputs_outside_unit_range_are_clipped(op):
    assert op(np.array([-3.0, 7.0])).tolist() == pytest.approx([0.0, 1.0])


@pytest.mark.parametrize("gamma", [1.01, 1.5, 2.5, 3.5, 8.0])
def test_gamma_above_one_lies_below_identity(gamma):
    inner = XS[1:-1]
    assert np.all(Gamma(gamma)(inner) < inner)


def test_gamma_matches_power_and_keeps_float32():
    x = np.float32([0.25, 0.5])
    y = Gamma(2.0)(x)
    assert y.dtype == np.float32 and y.tolist() == pytest.approx([0.0625, 0.25])


def test_piecewise_linear_interpolates_between_points():
    op = PiecewiseLinear(((0.0, 0.0), (0.5, 0.1), (1.0, 1.0)))
    assert op(np.array([0.25, 0.5, 0.75])).tolist() == pytest.approx([0.05, 0.1, 0.55])


def test_piecewise_linear_is_flat_beyond_its_end_points():
    op = PiecewiseLinear(((0.2, 0.0), (0.8, 1.0)))
    assert op(np.array([0.0, 0.1, 0.9, 1.0])).tolist() == pytest.approx([0, 0, 1, 1])


def test_step_gives_levels_plus_one_flat_tones():
    op = Step(3)
    assert sorted(set(np.round(op(XS), 9))) == pytest.approx([0, 1 / 3, 2 / 3, 1])
    assert Step(1)(np.array([0.49, 0.5])).tolist() == [0.0, 1.0]


def test_banding_groups_the_operators_tones_into_levels():
    # amount 1: the step of C (levels + 1 tones); 0: C itself; between, a mix of the two, so
    # each band keeps a little of the shading within it.
    smooth = Gamma(1.3)
    assert np.array_equal(Banded(smooth, 3, 0.0)(XS), smooth(XS))
    assert np.allclose(Banded(smooth, 3, 1.0)(XS), Step(3)(smooth(XS)))
    assert sorted(set(np.round(Banded(smooth, 3, 1.0)(XS), 9))) == pytest.approx([0, 1 / 3, 2 / 3, 1])
    half = Banded(smooth, 3, 0.5)(XS)
    assert np.allclose(half, 0.5 * smooth(XS) + 0.5 * Step(3)(smooth(XS)))
    jumps = np.diff(half)
    assert (jumps > 0.1).sum() == 3  # one drawn edge between neighbouring bands


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: Gamma(0), "gamma"),
        (lambda: Gamma(-1), "gamma"),
        (lambda: Gamma(math.nan), "gamma"),
        (lambda: Gamma(math.inf), "gamma"),
        (lambda: Gamma("steep"), "gamma"),
        (lambda: PiecewiseLinear(((0, 0),)), "at least 2"),
        (lambda: PiecewiseLinear(((0, 0), (1.5, 1))), r"points\[1\].x"),
        (lambda: PiecewiseLinear(((0, -0.1), (1, 1))), r"points\[0\].y"),
        (lambda: PiecewiseLinear(((0.5, 0), (0.2, 1))), "strictly increasing"),
        (lambda: PiecewiseLinear(((0.5, 0), (0.5, 1))), "strictly increasing"),
        (lambda: PiecewiseLinear(((0, 0.5), (1, 0.2))), "must not decrease"),
        (lambda: PiecewiseLinear(((0, math.nan), (1, 1))), "finite"),
        (lambda: PiecewiseLinear(((0, 0, 0), (1, 1))), "pair"),
        (lambda: PiecewiseLinear(5), "list of"),
        (lambda: Step(0), "levels"),
        (lambda: Step(-2), "levels"),
        (lambda: Step(2.5), "levels"),
        (lambda: Step(True), "levels"),
        (lambda: Banded(Gamma(1.3), 3, 1.5), "amount"),
        (lambda: Banded(Gamma(1.3), 0, 0.5), "levels"),
        (lambda: Banded("gamma", 3, 0.5), "base"),
        (lambda: Banded(Banded(Gamma(1.3)), 3, 0.5), "base"),
    ],
)
def test_invalid_parameters_name_the_parameter_and_range(make, name):
    with pytest.raises(ValueError, match=name):
        make()


def test_error_message_states_allowed_range():
    with pytest.raises(ValueError, match=r"> 0"):
        Gamma(0)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        PiecewiseLinear(((0, 0), (2, 1)))
    with pytest.raises(ValueError, match=r"\[1, 255\]"):
        Step(0)


@pytest.mark.parametrize("op", ALL, ids=lambda o: o.label)
def test_dict_round_trip(op):
    again = operator_from_dict(op.to_dict())
    assert again == op
    assert np.array_equal(again(XS), op(XS))


def test_dict_round_trip_survives_json():
    import json

    op = PiecewiseLinear(((0, 0), (0.3, 0.05), (1, 1)))
    assert operator_from_dict(json.loads(json.dumps(op.to_dict()))) == op


@pytest.mark.parametrize(
    "data, message",
    [({"kind": "sigmoid"}, "kind"), ({"kind": "gamma", "power": 2}, "takes"), ("gamma", "dict"), ({"kind": "gamma", "gamma": -2}, "gamma")],
)
def test_bad_dicts_are_rejected(data, message):
    with pytest.raises(ValueError, match=message):
        operator_from_dict(data)


def test_sample_for_a_blender_curve():
    xs, ys = Gamma(2.0).sample(5)
    assert xs.tolist() == pytest.approx([0, 0.25, 0.5, 0.75, 1])
    assert ys.tolist() == pytest.approx([0, 0.0625, 0.25, 0.5625, 1])
    with pytest.raises(ValueError, match="n"):
        Gamma(2.0).sample(1)
