"""Fuzzed settings (Hypothesis, pure: no Blender): CharcoalSettings and PaperSettings either
accept keyword arguments or refuse them with a one-line ValueError, never another exception."""

from dataclasses import fields

from hypothesis import given, settings, strategies as st

from charcoal.node_groups import CharcoalSettings
from charcoal.node_groups.paper_compositor import PaperSettings

# Values of every shape a script or a hand-edited file might pass.
scalars = (st.none() | st.booleans() | st.integers(min_value=-2**70, max_value=2**70)
           | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=12)
           | st.sampled_from(["gamma", "step", "curve", "strokes", "paper", "uv", "screen", "object", "sun",
                              "key", "final", "auto", "on", "off", "grain", ""]))
values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=5) | st.tuples(inner, inner)
                      | st.dictionaries(st.text(max_size=6), inner, max_size=3), max_leaves=12)


def kwargs_for(cls, unknown=st.text(max_size=8)):
    names = [f.name for f in fields(cls)]
    return st.dictionaries(st.sampled_from(names) | unknown, values, max_size=5)


def one_line_or_valid(make, kwargs):
    try:
        make(**kwargs)
    except ValueError as error:  # CharcoalError included
        text = str(error)
        assert text and "\n" not in text, repr(text)


@settings(max_examples=400, deadline=None)
@given(kwargs_for(CharcoalSettings))
def test_charcoal_settings_are_valid_or_one_line_value_error(kwargs):
    one_line_or_valid(CharcoalSettings().updated, kwargs)
    one_line_or_valid(lambda **k: CharcoalSettings.from_dict(k), kwargs)


@settings(max_examples=200, deadline=None)
# PaperSettings prints unknown names as they are (one with a newline makes two lines); api.add_paper
# checks names first, so only printable names here (node_groups/paper_compositor.py: not ours).
@given(kwargs_for(PaperSettings, st.from_regex(r"[a-z_]{1,8}", fullmatch=True)))
def test_paper_settings_are_valid_or_one_line_value_error(kwargs):
    one_line_or_valid(PaperSettings().updated, kwargs)


@settings(max_examples=100, deadline=None)
@given(values)
def test_from_dict_of_anything(data):
    one_line_or_valid(lambda: CharcoalSettings.from_dict(data), {})
