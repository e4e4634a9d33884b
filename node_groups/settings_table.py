"""The one table of settings: every setting of a material and of a scene's paper, one row each.

Everything else is derived from these rows: the fields and validation of `CharcoalSettings`
and `PaperSettings`, the group sockets' default/min/max, the add-on's properties and the
custom properties' ranges, the drivers of animatable settings, the command line options, and
the README's settings table (`markdown_table`; a test keeps README in step). Adding a setting
is adding a row here (and the graph that uses it). Pure Python: no bpy.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..textures import validate
from ..textures import PiecewiseLinear, Step, operator_from_dict
from ..textures.sheet import PAPER_COLOURS, PAPER_TYPES

OPERATORS = ("gamma", "curve", "step")
LIGHTS = ("key", "headlight", "sun", "scene", "shadow")
GRAIN_MODES = ("strokes", "paper")
SIMPLIFY = ("auto", "on", "off")
GRAIN_SPACES = ("object", "uv", "screen")
STAGES = ("final", "shade", "enhanced", "grain")

# The nodes the rows drive: the material's group nodes and its grain mapping, the compositor's
# paper group node.
ENHANCE_NODE = "Charcoal Enhance"
SMUDGE_NODE = "Charcoal Smudge"
MAPPING_NODE = "Grain Mapping"
STROKES_NODE = "Charcoal Strokes"
REFLECTED_NODE = "Reflected Light"
ZOOM_NODE = "Zoom Octave"
VARIETY_NODE = "Direction Variety"
SIZE_VARIETY_NODE = "Size Variety"
JITTER_NODE = "Tone Jitter"
FORM_PLANE_NODE = "Form Plane"  # the shading normal carried into the object grain plane
TABLE_NODE = "Table Line Weight"  # a ground's: the table's back edge
TABLE_EDGE_NODE = "Table Edge"
TABLE_ENDS_NODE = "Table Line Ends"  # which side the line runs off, where it is lifted (from the edge)
WALL_NODE = "Wall Weight"  # a ground's: the wall behind the table's back edge
WALL_TONE_NODE = "Wall Tone"  # its darkest tone as an enhanced shade (from `wall` and the paper light)
WALL_PLACE_NODE = "Wall Place"  # where its ellipse lies and how large (from the table edge)
PAPER_NODE = "Charcoal Paper"

DEGREES = "v * 0.017453292519943295"  # driver expression: degrees to radians

# Python annotations of the dataclass fields, per kind.
_ANNOTATIONS = {"float": "float", "bool": "bool", "int": "int", "choice": "str", "name": "str", "curve": "tuple",
                "operator": "dict | None", "vector3": "tuple", "size": "int"}


@dataclass(frozen=True)
class Setting:
    """One row: a setting, how it is checked, what it drives, and where it shows.

    kind: float | int | choice | name | curve | operator | vector3 | size
    hard: (min, max) enforced when a value is set; soft: the sliders' range (None: hard).
    animates: stored as the material's custom property "charcoal_<name>" and driven into
      `node`.`socket` by the driver `expression` of v (simple expressions only); else the
      value lives in the material's stored record and is written to the socket directly.
    flag: the `charcoal render` option ("" = none); section/label: the panel ("" = not shown).
    """

    name: str
    kind: str
    default: object
    hard: tuple | None = None
    soft: tuple | None = None
    choices: tuple = ()
    unit: str = ""
    animates: bool = False
    node: str = ""
    socket: str = ""
    expression: str = "v"
    flag: str = ""
    help: str = ""
    section: str = ""
    label: str = ""

    @property
    def annotation(self) -> str:
        return _ANNOTATIONS[self.kind]

    @property
    def key(self) -> str:
        """The material's custom property of an animatable setting."""
        return f"charcoal_{self.name}"

    @property
    def slider(self) -> tuple | None:
        return self.soft or self.hard

    def check(self, value):
        """`value` validated and normalised; ValueError naming the setting otherwise."""
        kind, name = self.kind, self.name
        if value is None and self.default is None and kind in ("float", "int"):
            return None  # "not set": the owner's own value (e.g. the paper type's depth)
        if kind == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{name} must be True or False, got {value!r}")
            return value
        if kind == "float":
            return validate.number(name, value, *self.hard)
        if kind == "int":
            return validate.number(name, value, *self.hard, integer=True)
        if kind == "size":
            return validate.size(name, value)
        if kind == "choice":
            if value not in self.choices:
                raise ValueError(f"{name} must be one of {', '.join(self.choices)}; got {value!r}")
            return value
        if kind == "name":
            if not isinstance(value, str):
                raise ValueError(f"{name} must be a name (text), got {value!r}")
            return value
        if kind == "curve":
            return PiecewiseLinear(value).points
        if kind == "operator":
            if value is None:
                return None
            return (value if hasattr(value, "to_dict") else operator_from_dict(value)).to_dict()
        if kind == "vector3":
            try:
                items = tuple(value)
            except TypeError:
                raise ValueError(f"{name} must be 3 numbers, got {value!r}") from None
            if len(items) != 3:
                raise ValueError(f"{name} must be 3 numbers, got {value!r}")
            return tuple(validate.number(f"{name}[{i}]", v, *self.hard) for i, v in enumerate(items))
        raise AssertionError(f"unknown kind {kind!r}")

    def socket_value(self, value) -> float:
        """What the setting's socket gets for `value` (the driver's expression, or an index)."""
        if self.kind == "choice":
            return float(self.choices.index(value))
        return float(_evaluate(self.expression, float(value)))

    def socket_options(self) -> dict:
        """default/min/max of the group input this setting drives, in the socket's units."""
        if self.kind == "choice":
            return {"default": 0.0, "min": 0.0, "max": float(len(self.choices) - 1)}
        low, high = self.hard
        return {"default": self.socket_value(self.default), "min": self.socket_value(low),
                "max": self.socket_value(high)}


def _evaluate(expression: str, v: float) -> float:
    # The driver's own expression, so the socket value is the one Blender's driver computes.
    return eval(expression, {"__builtins__": {}}, {"v": v})  # noqa: S307 (our table's literals)


MATERIAL = (
    Setting("operator", "choice", "gamma", choices=OPERATORS, node=ENHANCE_NODE, socket="Operator",
            flag="--operator", help="contrast enhancement operator C of the model: gamma x^gamma, curve "
            "(piecewise-linear points), step (levels + 1 tones)", section="Contrast Enhancement", label="Operator"),
    Setting("gamma", "float", 1.8, hard=(0.01, 20.0), soft=(0.1, 8.0), animates=True, node=ENHANCE_NODE,
            socket="Gamma", flag="--gamma", help="the gamma operator's exponent (> 1 enhances contrast)",
            section="Contrast Enhancement", label="Gamma"),
    Setting("curve", "curve", ((0.0, 0.0), (0.35, 0.08), (0.75, 0.55), (1.0, 1.0)),
            help="the curve operator's (x, y) points, kept in the material's Operator Curve node",
            section="Contrast Enhancement", label="Curve"),
    Setting("levels", "int", 3, hard=(1, 255), soft=(1, 8), animates=True, node=ENHANCE_NODE, socket="Levels",
            flag="--levels", help="the step operator's (and banding's) number of steps", section="Contrast Enhancement",
            label="Levels"),
    Setting("banding", "float", 0.0, hard=(0.0, 1.0), animates=True, node=ENHANCE_NODE, socket="Banding",
            flag="--banding", help="how far the gamma or curve operator's tones are grouped into `levels` + 1 "
            "tones, as an artist groups values into planes (0: a smooth ramp; the step operator is all bands)",
            section="Contrast Enhancement", label="Banding"),
    Setting("texture_operator", "operator", None,
            help="the CET's operator as a dict, fixed when applied (default: the model's; gamma 2.5 for a step)"),
    Setting("grain_mode", "choice", "strokes", choices=GRAIN_MODES, flag="--grain-mode",
            help="strokes: nested charcoal strokes (coherent, bare-paper lights); paper: the paper's exact CET "
            "lookup at (u, v = C(N.L))", section="Grain", label="Grain Mode"),
    Setting("stroke_density", "float", 2.5, hard=(0.05, 16.0), soft=(0.5, 6.0), unit="coverage",
            flag="--stroke-density", help="strokes: how many times the strokes cover the texture",
            section="Strokes", label="Stroke Density"),
    Setting("mark_length", "float", 18.0, hard=(2.0, 128.0), soft=(4.0, 64.0), unit="texels", flag="--mark-length",
            help="strokes: mean stroke length", section="Strokes", label="Mark Length"),
    Setting("mark_width", "float", 3.0, hard=(0.5, 32.0), soft=(0.5, 8.0), unit="texels", flag="--mark-width",
            help="strokes: mean stroke width", section="Strokes", label="Mark Width"),
    Setting("paper_light", "float", 0.6, hard=(0.05, 1.0), animates=True, node=STROKES_NODE, socket="Paper Light",
            flag="--paper-light", help="strokes: enhanced shade above which the paper is left bare",
            section="Strokes", label="Paper Light"),
    Setting("darkest", "float", 0.13, hard=(0.0, 0.9), animates=True, node=STROKES_NODE, socket="Darkest",
            flag="--darkest", help="strokes: tone of the heaviest charcoal (matte, never black)",
            section="Strokes", label="Darkest"),
    Setting("deep_press", "float", 1.0, hard=(0.0, 1.0), animates=True, node=STROKES_NODE, socket="Deep Press",
            flag="--deep-press", help="strokes: how hard the deepest shadows are pressed, in streaks, towards the "
            "heaviest charcoal (0: every stroke keeps its own pressure)", section="Strokes", label="Deep Press"),
    Setting("direction_variety", "float", 70.0, hard=(0.0, 180.0), unit="degrees", animates=True, node=VARIETY_NODE,
            socket="Value_001", expression=DEGREES, flag="--direction-variety",
            help="strokes: how far the hatching direction turns from one object to the next", section="Strokes",
            label="Direction Variety"),
    Setting("size_variety", "float", 1.0, hard=(0.0, 2.0), unit="octaves", animates=True, node=SIZE_VARIETY_NODE,
            socket="Value_001", flag="--size-variety",
            help="strokes: how far the strokes' size changes from one region of a figure to the next (1: from 0.7x "
            "to 1.4x; 0: one size)", section="Strokes", label="Size Variety"),
    Setting("follow_form", "float", 0.8, hard=(0.0, 1.0), animates=True, node=ENHANCE_NODE, socket="Follow Form",
            flag="--follow-form", help="strokes: how far the hatching turns, in steps, to run along a curved "
            "form's outline where it turns away; flat faces are crossed instead (0: one angle per object)", section="Strokes", label="Follow Form"),
    Setting("tone_jitter", "float", 0.0, hard=(0.0, 0.5), animates=True, node=JITTER_NODE, socket="Value_001",
            flag="--tone-jitter", help="strokes: how far the hand wavers where a tone ends (ragged edges of toon bands)",
            section="Strokes", label="Tone Jitter"),
    Setting("hatching", "float", 0.5, hard=(0.0, 1.0), animates=True, node=STROKES_NODE, socket="Hatching",
            flag="--hatching", help="strokes: cross-hatching in the darks", section="Strokes", label="Hatching"),
    Setting("underlayer", "float", 0.6, hard=(0.0, 1.0), animates=True, node=STROKES_NODE, socket="Underlayer",
            flag="--underlayer", help="strokes: darkness of a tone laid under the strokes in the darks (the stick's "
            "side, rubbed in), so the gaps between strokes are grey, not bare paper (0: none)", section="Strokes",
            label="Underlayer"),
    Setting("softness", "float", 0.06, hard=(0.005, 0.5), animates=True, node=STROKES_NODE, socket="Softness",
            help="strokes: tone range over which a mark's edge fades in", section="Strokes", label="Softness"),
    Setting("smudge_depth", "float", 0.3, hard=(0.0, 1.0), animates=True, node=STROKES_NODE, socket="Smudge Depth",
            help="strokes: how far smudging darkens by the enhanced shade", section="Strokes", label="Smudge Depth"),
    Setting("simplify", "choice", "auto", choices=SIMPLIFY, flag="--simplify",
            help="blur the shading normal over the mesh (a Geometry Nodes modifier) so small bumps stop breaking "
            "the strokes; auto: on for dense meshes", section="Strokes", label="Simplify"),
    Setting("simplify_iterations", "int", 12, hard=(1, 200), soft=(1, 50), help="blur passes of simplify",
            section="Strokes", label="Simplify Passes"),
    Setting("zoom_reference", "float", 100.0, hard=(1e-6, 1e9), unit="px/unit",
            help="object space: pixels per world unit when applied (strokes keep their width as the camera zooms)"),
    Setting("density", "float", 1.0, hard=(0.0, 16.0), soft=(0.0, 4.0), unit="grains/texel", flag="--density",
            help="grains per CET texel: softer charcoal is denser", section="Grain", label="Density"),
    Setting("grain_size", "float", 1.0, hard=(1.0, 16.0), unit="texels", help="grain diameter",
            section="Grain", label="Grain Size"),
    Setting("blur", "float", 0.8, hard=(0.0, 8.0), unit="texels", help="blur of the CET",
            section="Grain", label="Blur"),
    Setting("seed", "int", 0, hard=(0, 2**31 - 1), help="random seed of the CET's grains"),
    Setting("grain_space", "choice", "object", choices=GRAIN_SPACES, flag="--grain-space",
            help="where the grain sticks: object (on the surface), uv, screen", section="Grain", label="Grain Space"),
    Setting("uv_map", "name", "", help="UV map of the uv grain space (empty: the active one)",
            section="Grain", label="UV Map"),
    Setting("grain_scale", "float", 1.8, hard=(0.05, 64.0), soft=(0.5, 8.0), unit="px/texel", animates=True,
            node=ENHANCE_NODE, socket="Grain Scale", flag="--grain-scale", help="pixels per CET texel",
            section="Grain", label="Grain Scale"),
    Setting("stroke_angle", "float", 45.0, hard=(-360.0, 360.0), unit="degrees", animates=True, node=ENHANCE_NODE,
            socket="Stroke Angle", expression=DEGREES, flag="--stroke-angle",
            help="direction of u, so of the strokes", section="Grain", label="Stroke Angle"),
    Setting("stroke_length", "float", 12.0, hard=(0.1, 1024.0), soft=(1.0, 64.0), unit="texels", animates=True,
            node=ENHANCE_NODE, socket="Stroke Length", help="a stroke ends after about this many texels",
            section="Grain", label="Stroke Length"),
    Setting("grain_jitter", "float", 16.0, hard=(0.0, 128.0), soft=(0.0, 32.0), unit="CET rows", animates=True,
            node=ENHANCE_NODE, socket="Grain Jitter", help="CET rows cycled across strokes (0: the paper's "
            "pure lookup)", section="Grain", label="Grain Jitter"),
    Setting("object_plane", "vector3", (-1.5707963, 0.0, 0.0), hard=(-1e3, 1e3), unit="radians",
            help="object space: the grain plane (Euler XYZ), the camera's view plane when applied"),
    Setting("object_scale", "vector3", (100.0, 100.0, 100.0), hard=(1e-6, 1e9), unit="px/unit",
            help="object space: pixels per unit of the object's scaled axes at the framing when applied"),
    Setting("uv_scale", "float", 1024.0, hard=(1e-3, 1e7), unit="px/UV unit", help="uv space: pixels per UV unit"),
    Setting("smudge", "float", 0.0, hard=(0.0, 1.0), animates=True, node=SMUDGE_NODE, socket="Smudge",
            flag="--smudge", help="0 grainy strokes only .. 1 the paper's smudged look",
            section="Smudge and Light", label="Smudge"),
    Setting("reflected_light", "float", 0.1, hard=(0.0, 1.0), animates=True, node=REFLECTED_NODE,
            socket="Value_001", expression="-v", flag="--reflected-light",
            help="lift of the shadow's far side (0: the paper's clamped N.L)", section="Smudge and Light",
            label="Reflected Light"),
    Setting("light", "choice", "key", choices=LIGHTS, flag="--light",
            help="light at infinity of N.L: key (a drawing's light, upper left, fixed to the view), headlight "
            "(from the viewer), sun (a Sun object), scene (every light), shadow (a ground: only a Sun's cast "
            "shadow and the contact shadow are drawn, the rest is bare paper)",
            section="Smudge and Light", label="Light"),
    Setting("table_line", "float", 0.0, hard=(0.0, 1.0), animates=True, node=TABLE_NODE, socket="Value_001",
            help="light shadow (a ground): how dark the table's back edge is drawn behind the figures (0: none)"),
    Setting("wall", "float", 0.0, hard=(0.0, 1.0), node=WALL_NODE, socket="Value_001",
            help="light shadow (a ground): how dark the wall behind the table's back edge is hatched, in the middle "
            "of the frame, fading out towards its edges (0: bare paper; needs a table edge)"),
    Setting("table_edge", "vector3", (0.0, 1.0, 0.0), hard=(-1e9, 1e9), unit="1/half-width",
            help="light shadow: the table's back edge, the world line a x + b y = c as (a, b, c), scaled so "
            "that a x + b y - c is 1 half a line's width away (set by the ground from the camera)"),
    Setting("sun", "name", "", help="the Sun object of light sun or shadow", section="Smudge and Light", label="Sun"),
    Setting("stage", "choice", "final", choices=STAGES, node=SMUDGE_NODE, socket="Stage", flag="--stage",
            help="what the material shows (the paper's Figure 2): final, shade N.L, enhanced C(N.L), grain",
            section="Smudge and Light", label="Stage"),
)

PAPER = (
    Setting("strength", "float", 1.0, hard=(0.0, 1.0), node=PAPER_NODE, socket="Strength",
            flag="--paper-strength", help="0 leaves the frame unchanged (bit-identical) .. 1", section="Paper",
            label="Strength"),
    Setting("paper_type", "choice", "medium", choices=tuple(PAPER_TYPES), flag="--paper-type",
            help="smooth (bristol), medium tooth, rough charcoal paper, laid (Ingres lines)", section="Paper",
            label="Paper Type"),
    Setting("colour", "choice", "white", choices=tuple(PAPER_COLOURS), flag="--paper-colour",
            help="off-white, cream, or toned grey / blue-grey / tan (white chalk shows on those)", section="Paper",
            label="Colour"),
    Setting("coarseness", "float", None, hard=(0.5, 512.0), soft=(0.5, 16.0), unit="pixels",
            flag="--paper-coarseness", help="size of the paper's tooth (none: the paper type's; at most a tile / 8)",
            section="Paper", label="Coarseness"),
    Setting("light_angle", "float", 135.0, hard=(-360.0, 360.0), unit="degrees", help="where the relief is lit from"),
    Setting("depth", "float", None, hard=(0.0, 1.0), help="how far below white the relief reaches on average (none: the "
            "paper type's)", section="Paper", label="Depth"),
    Setting("tooth", "float", None, hard=(0.0, 1.0), flag="--paper-tooth",
            help="how much of the charcoal (and chalk) the tooth catches (none: the paper type's)",
            section="Paper", label="Tooth"),
    Setting("chalk", "float", None, hard=(0.0, 1.0), flag="--chalk",
            help="how strongly the lightest tones become white chalk (none: 1 on toned paper, 0 on "
            "white and cream)", section="Paper", label="Chalk"),
    Setting("edges", "bool", True, flag="--edges", help="lost-and-found contour from the material's charcoal_contour pass",
            section="Paper", label="Edges"),
    # 0.4: against 0.75, two viewers shown each pair as two files chose it 7 to 0 (9 undecided):
    # "a dark, even, unbroken line read as machine-made, a lighter, uneven line that fades in and
    # out as drawn by hand" (session 18; singles named "the same dark contour band on every form").
    Setting("edge_weight", "float", 0.4, hard=(0.0, 1.0), flag="--edge-weight",
            help="the contour's darkness on the shadow side", section="Paper", label="Edge Weight"),
    Setting("lit_line", "float", 0.5, hard=(0.0, 1.0), flag="--lit-line",
            help="the contour's darkness on the lit side, as a share of the shadow side's (lost and found; 0: lost)",
            section="Paper", label="Lit Line"),
    Setting("construction", "float", 0.35, hard=(0.0, 1.0), node=PAPER_NODE, socket="Construction",
            flag="--construction", help="darkness of the construction lines: the straight lines that block each "
            "figure in, run past its corners and left faint (0: none)", section="Paper", label="Construction Lines"),
    Setting("handling", "float", 1.0, hard=(0.0, 1.0), node=PAPER_NODE, socket="Handling", flag="--handling",
            help="the marks of a hand on the sheet: charcoal dust, finger swipes that drag the darks out, eraser "
            "dabs that lift them (0: a clean sheet)", section="Paper", label="Handling Marks"),
    Setting("passes", "bool", False, flag="--passes",
            help="register every stage pass (charcoal_shade, _enhanced, _grain, _tone) for compositing; off: only the "
            "passes the sheet reads (each pass costs render time)", section="Paper", label="Stage Passes"),
    Setting("tile", "size", 1024, hard=(2, validate.MAX_SIZE), unit="pixels",
            help="side of the repeating tile (1024: no repeat shows across a frame of that size)"),
    Setting("seed", "int", None, hard=(0, 2**31 - 1), flag="--paper-seed",
            help="which sheet: the random seed of its tooth and relief (none: the file's own, from its name, fixed when "
            "the paper is added, so every drawing gets its own sheet)", section="Paper", label="Sheet"),
)


def row(table, name: str) -> Setting:
    """The row called `name` of `table`."""
    return next(s for s in table if s.name == name)


def socket_options(table, socket: str) -> dict:
    """default/min/max for the group input `socket`, from the row that drives it."""
    return next(s for s in table if s.socket == socket).socket_options()


def animated(table=MATERIAL) -> tuple:
    return tuple(s for s in table if s.animates)


def table_fields(table):
    """Class decorator: the rows as the fields (and defaults) of a frozen dataclass, whose
    __post_init__ then checks every value through its row."""

    def decorate(cls):
        cls.__annotations__ = {s.name: s.annotation for s in table}
        for s in table:
            setattr(cls, s.name, s.default)
        cls.TABLE = table
        original = cls.__dict__.get("__post_init__")

        def __post_init__(self):
            for s in table:
                object.__setattr__(self, s.name, s.check(getattr(self, s.name)))
            if original is not None:
                original(self)

        cls.__post_init__ = __post_init__
        return dataclass(frozen=True)(cls)

    return decorate


def _number(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _range(s: Setting) -> str:
    if s.kind == "choice":
        return " \\| ".join(s.choices)
    if s.hard is None:
        return ""
    return f"{_number(s.hard[0])} .. {_number(s.hard[1])}"


def _default(s: Setting) -> str:
    if s.kind == "curve":
        return "4 points"
    if s.default is None:
        return "none"
    if s.kind == "vector3":
        return ", ".join(_number(v) for v in s.default)
    if s.default == "":
        return '""'
    return _number(s.default)


def markdown_table(table) -> str:
    """The README's table of these settings (README must contain it verbatim)."""
    lines = ["| setting | range | default | unit | animates | option | meaning |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for s in table:
        option = f"`{s.flag}`" if s.flag else ""
        lines.append(f"| `{s.name}` | {_range(s)} | {_default(s)} | {s.unit} | {'yes' if s.animates else ''} | "
                     f"{option} | {s.help} |")
    return "\n".join(lines) + "\n"
