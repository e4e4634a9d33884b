"""The node-graph specs, checked without Blender: valid, readable layout, settings mapping."""

import numpy as np
import pytest

from charcoal.node_groups import CharcoalSettings, PRESETS, enhance_spec, material_spec, smudge_spec
from charcoal.node_groups.graph import Graph, Out
from charcoal.node_groups.settings import GRAIN_SPACES, LIGHTS
from charcoal.node_groups.spec import GROUP_INPUT, GROUP_OUTPUT, Link, Socket, SpecError, layout, signature, validate


def all_specs():
    yield enhance_spec()
    yield smudge_spec()
    for light in LIGHTS:
        for space in GRAIN_SPACES:
            yield material_spec(CharcoalSettings(light=light, grain_space=space))


@pytest.mark.parametrize("spec", list(all_specs()), ids=lambda s: s.name)
def test_every_spec_validates_and_lays_out_left_to_right(spec):
    validate(spec)
    where = layout(spec)
    for link in spec.links:
        assert where[link.from_node][0] < where[link.to_node][0], link  # data flows rightwards
    assert len(set(where.values())) == len(where)  # no two nodes on top of each other


def test_specs_are_deterministic():
    assert signature(enhance_spec()) == signature(enhance_spec())
    assert signature(material_spec(CharcoalSettings())) == signature(material_spec(CharcoalSettings(gamma=3)))


def test_only_light_and_grain_space_change_the_material_structure():
    base = signature(material_spec(CharcoalSettings()))
    for changes in ({"gamma": 3.1}, {"density": 2.0}, {"smudge": 1.0}, {"grain_scale": 3.0}, {"stroke_angle": 10},
                    {"curve": ((0, 0), (1, 1))}, {"operator": "step"}, {"stage": "grain"}, {"levels": 5}):
        assert signature(material_spec(CharcoalSettings(**changes))) == base, changes
    assert signature(material_spec(CharcoalSettings(light="sun"))) != base
    assert signature(material_spec(CharcoalSettings(grain_space="screen"))) != base


@pytest.mark.parametrize("mode", ["strokes", "paper"])
@pytest.mark.parametrize("space", ["object", "uv", "screen"])
@pytest.mark.parametrize("light", ["key", "headlight", "sun", "scene", "shadow"])
def test_socket_values_address_real_sockets(light, space, mode):
    """Every structure's values land on nodes its material has (a ground under the paper's
    exact lookup once asked for the table line's nodes, which only strokes draw: a KeyError)."""
    from charcoal.node_groups.charcoal_strokes import strokes_spec

    settings = CharcoalSettings(light=light, grain_space=space, grain_mode=mode)
    spec = material_spec(settings)
    groups = {"Charcoal Enhance": enhance_spec(), "Charcoal Smudge": smudge_spec(), "Charcoal Strokes": strokes_spec()}
    nodes = {n.name for n in spec.nodes}
    for (node, socket), _ in settings.socket_values().items():
        if node in groups:
            assert node in nodes and socket in {s.name for s in groups[node].inputs}, (node, socket)
        else:
            assert node in nodes, node


def test_validator_catches_an_unlinked_output():
    g = Graph("NoOut")
    g._outputs.append(Socket("Y"))
    with pytest.raises(SpecError, match="not linked"):
        g.spec()


def test_validator_catches_an_input_linked_twice():
    g = Graph("Twice")
    g.add("ShaderNodeMath", "A", Value=g.add("ShaderNodeMath", "B")["Value"])
    g._links.append(Link("C", "Value", "A", "Value"))
    g.add("ShaderNodeMath", "C")
    with pytest.raises(SpecError, match="linked twice"):
        g.spec()


def test_validator_catches_a_cycle():
    g = Graph("Loop")
    g.add("ShaderNodeMath", "A", Value=Out("B", "Value"))
    g.add("ShaderNodeMath", "B", Value=Out("A", "Value"))
    with pytest.raises(SpecError, match="cycle"):
        g.spec()


def test_validator_catches_unknown_nodes_and_sockets():
    g = Graph("Unknown")
    g.output("Y", Out("Ghost", "Value"))
    with pytest.raises(SpecError, match="unknown node"):
        g.spec()
    g = Graph("UnknownInput")
    g.add("ShaderNodeMath", "A", Value=Out(GROUP_INPUT, "Nothing"))
    with pytest.raises(SpecError, match="unknown group input"):
        g.spec()


def test_group_input_and_output_are_not_spec_nodes():
    assert all(n.name not in (GROUP_INPUT, GROUP_OUTPUT) for n in enhance_spec().nodes)


@pytest.mark.parametrize(
    "changes, name",
    [({"gamma": 0}, "gamma"), ({"gamma": -1}, "gamma"), ({"density": -0.1}, "density"), ({"smudge": 1.5}, "smudge"),
     ({"light": "moon"}, "light"), ({"grain_space": "world"}, "grain_space"), ({"stage": "x"}, "stage"),
     ({"operator": "sigmoid"}, "operator"), ({"curve": ((0, 0),)}, "points"), ({"levels": 0}, "levels"),
     ({"grain_scale": 0}, "grain_scale"), ({"colour": 1}, "unknown")],
)
def test_settings_reject_bad_values_with_the_name(changes, name):
    with pytest.raises(ValueError, match=name):
        CharcoalSettings().updated(**changes)


@pytest.mark.parametrize("data", [{"curve": [1, 2]}, {"object_plane": 5}, {"curve": "steep"}])
def test_malformed_settings_dicts_are_value_errors(data):
    with pytest.raises(ValueError):
        CharcoalSettings.from_dict(data)


def test_pinning_fixes_the_texture_operator():
    pinned = CharcoalSettings(gamma=3.0, grain_mode="paper").with_pinned_texture()
    assert pinned.texture_operator == {"kind": "gamma", "gamma": 3.0}
    assert pinned.updated(gamma=1.5).texture_spec().operator.gamma == 3.0  # the image stays


def test_settings_round_trip_and_presets():
    for preset in PRESETS.values():
        assert CharcoalSettings.from_dict(preset.to_dict()) == preset
    s = CharcoalSettings(texture_operator={"kind": "gamma", "gamma": 3.0}, operator="curve", grain_mode="paper")
    assert s.texture_spec().operator.gamma == 3.0  # the paper's section 5: texture and model differ
    assert CharcoalSettings(operator="step", grain_mode="paper").texture_spec().operator.kind == "gamma"


def test_every_style_names_its_sheets_own_settings():
    """Choosing one style after another puts each sheet setting a style has back: every style
    names the same ones (None: the paper type's), and each is a valid sheet."""
    from charcoal.node_groups import STYLE_PAPER
    from charcoal.node_groups.paper_compositor import PaperSettings

    assert set(STYLE_PAPER) == set(PRESETS)
    for name, paper in STYLE_PAPER.items():
        assert {"tooth", "lit_line"} <= set(paper), name
        PaperSettings().updated(**paper)  # raises on a bad value
    assert STYLE_PAPER["smudged"]["lit_line"] < STYLE_PAPER["lightly_shaded"]["lit_line"]  # rubbed: lit edges fainter


def test_each_scene_has_its_own_table_line_ends():
    """The table line runs off the sheet on either side, by the scene (its table edge), and is
    lifted before the other edge at 0.90-0.96 of the way across; the same scene keeps its own."""
    from charcoal.node_groups.settings import table_line_ends

    edges = [(0.0, 0.3 + 0.01 * i, 40.0 + 3.7 * i) for i in range(200)]
    ends = [table_line_ends(e) for e in edges]
    share_right = sum(right for right, _ in ends) / len(ends)
    assert 0.3 < share_right < 0.7
    assert all(0.90 <= lifted <= 0.96 for _, lifted in ends)
    assert len({round(lifted, 3) for _, lifted in ends}) > 50  # not one place for every scene
    assert table_line_ends(edges[7]) == ends[7]
    settings = CharcoalSettings(light="shadow", table_edge=edges[7])
    right, lifted = ends[7]
    assert settings.socket_values()[("Table Line Ends", "X")] == float(right)
    assert settings.socket_values()[("Table Line Ends", "Y")] == lifted


def test_each_scene_lays_its_wall_in_its_own_place():
    """The wall's ellipse moves and grows by the scene (its table edge), within the frame's upper
    middle; the same scene keeps its own; its darkest tone follows `wall` and the paper light."""
    from charcoal.node_groups.settings import WALL_DEPTH, wall_place

    edges = [(0.0, 0.3 + 0.01 * i, 40.0 + 3.7 * i) for i in range(200)]
    places = [wall_place(e) for e in edges]
    across, up, size = (np.array(p) for p in zip(*places))
    assert 0.38 <= across.min() and across.max() <= 0.62 and across.std() > 0.04
    assert 0.54 <= up.min() and up.max() <= 0.66 and up.std() > 0.02
    assert 0.85 <= size.min() and size.max() <= 1.15 and size.std() > 0.05
    assert wall_place(edges[7]) == places[7]
    values = CharcoalSettings(light="shadow", table_edge=edges[7], wall=0.8, paper_light=0.6).socket_values()
    assert (values[("Wall Place", "X")], values[("Wall Place", "Y")], values[("Wall Place", "Z")]) == places[7]
    assert values[("Wall Tone", "Value_001")] == pytest.approx(0.6 * (1 - WALL_DEPTH * 0.8))
    assert values[("Wall Weight", "Value_001")] == 0.8
    assert ("Wall Place", "X") not in CharcoalSettings(wall=0.8).socket_values()  # a figure's: no wall


def test_the_sheets_paper_free_tiles_are_shared_by_every_paper_type():
    """The slow noises and the hand's marks do not depend on the paper type, its coarseness or
    its light: one bank entry each per tile and seed, not one per paper type."""
    from charcoal.node_groups.paper_compositor import PaperSettings
    from charcoal.node_groups.sheet_compositor import HANDLING_IMAGE_NODE, TOOTH_IMAGE_NODE, WOBBLE_IMAGE_NODE

    medium = PaperSettings(seed=7).image_specs()
    rough = PaperSettings(seed=7, paper_type="rough", coarseness=3.0, light_angle=90.0).image_specs()
    for node in (WOBBLE_IMAGE_NODE, HANDLING_IMAGE_NODE):
        assert medium[node].name == rough[node].name
    assert medium[TOOTH_IMAGE_NODE].name != rough[TOOTH_IMAGE_NODE].name
    assert PaperSettings(seed=8).image_specs()[HANDLING_IMAGE_NODE].name != medium[HANDLING_IMAGE_NODE].name
