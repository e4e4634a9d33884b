"""Fuzzed command lines and style files (Hypothesis): `charcoal` exits 0 or 2 with at most one
line on stderr, never a traceback; a style file of any content is loaded or refused in one line,
leaving the material unchanged."""

import json

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from charcoal.charcoal_addon import api
from charcoal.charcoal_addon.batch import cli, render_job

pytestmark = pytest.mark.blender
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def render_flags() -> list:
    parser = cli.build_parser()
    render = parser._subparsers._group_actions[0].choices["render"]
    return sorted(s for a in render._actions for s in a.option_strings if s not in ("-h", "--help"))


TOKENS = st.sampled_from(render_flags()) | st.sampled_from(
    ["nan", "inf", "-inf", "1e999", "-1", "0", "1", "3", "2.5", "16x16", "0x0", "1x2x3", "9-2", "1-", "-3", "1-3",
     "x.png", "~0", "~no_such_user/x.png", "/proc/x.png", "out/x.jpg", "sub/y_####.png", "smudged", "sun", "uv", "", " ", "\n", "é", "--"]) \
    | st.text(max_size=10)


@FUZZ
@given(st.lists(TOKENS, max_size=8))
def test_render_command_lines(monkeypatch, tmp_path, capsys, tokens):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(render_job, "run_render_job", lambda job: job.output)  # validation is under test
    code = cli.main(["render", *tokens])
    err = capsys.readouterr().err.strip()
    assert code in (0, 2), err
    assert len(err.splitlines()) <= 1 and "Traceback" not in err, err
    assert (code == 0) == (err == ""), err


@pytest.mark.parametrize("args", [["~no_such_user/cow.obj"], ["-o", "~no_such_user/x.png"], ["--blend", "~0"]])
def test_a_home_folder_of_no_user_is_refused_in_one_line(monkeypatch, tmp_path, capsys, args):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(render_job, "run_render_job", lambda job: api.check_output(job.output))
    code = cli.main(["render", *args])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "no such user" in err, err


@FUZZ
@given(st.lists(st.text(max_size=10), max_size=5))
def test_any_command_line(monkeypatch, tmp_path, capsys, tokens):
    if tokens and tokens[0] in ("demo", "build", "gallery", "textures", "render"):
        tokens = ["nonsense", *tokens]  # those do real work: fuzzed above (render) or elsewhere
    code = cli.main(tokens)
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err


from test_fuzz_api import snapshot  # noqa: E402 (after the marks: a helper, not a test)
from test_fuzz_settings import values  # noqa: E402

STYLE_TEXTS = (st.dictionaries(st.text(max_size=8) | st.sampled_from(["gamma", "smudge", "curve", "levels", "stage"]),
                               values, max_size=4).map(json.dumps)
               | st.sampled_from(["[" * 100000 + "]" * 100000, '{"gamma": 1e999}', '{"gamma": NaN}', "", "\x00",
                                  '{"smudge": "' + "x" * (3 << 20) + '"}', "[]", "null", '{"curve": [[0, 0]]}'])
               | st.text(max_size=30))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(STYLE_TEXTS)
def test_style_files_of_any_content(bpy_module, text):
    from charcoal.charcoal_addon.ui import styles  # noqa: PLC0415 (tests may import late)

    bpy = bpy_module
    cube = bpy.data.objects["Cube"]
    material = cube.active_material if api.is_charcoal(cube.active_material) else api.apply([cube])
    (styles.folder() / "fuzzed.json").write_text(text)
    before = snapshot(bpy)
    try:
        styles.apply(material, "fuzzed")
    except api.CharcoalError as error:
        assert "\n" not in str(error) and len(str(error)) < 1000, str(error)[:300]
        assert snapshot(bpy) == before
