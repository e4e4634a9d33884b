"""The settings of one charcoal material, validated, and what they mean for its graph.

A `CharcoalSettings` is a plain value (presets, scripts, the CLI all make one). It maps onto
the material's graph in two ways: `socket_values()` gives every socket value (changing those
never relinks nodes, so the shader is not recompiled) and `texture_spec()` names the CET
image (a new density or texture operator only swaps the image). Only `light`, `grain_space`
and `grain_mode` change the graph's structure (`structure()`).
"""

from __future__ import annotations

import math

from dataclasses import asdict, fields, replace

from ..textures import Banded, CETSpec, Gamma, Identity, Operator, PiecewiseLinear, Step, StrokeSpec, operator_from_dict
from .settings_table import ENHANCE_NODE, FORM_PLANE_NODE, MAPPING_NODE, MATERIAL, STROKES_NODE, VARIETY_NODE, JITTER_NODE, ZOOM_NODE, table_fields
from .settings_table import SIZE_VARIETY_NODE
from .settings_table import TABLE_EDGE_NODE, TABLE_ENDS_NODE, TABLE_NODE, WALL_NODE, WALL_PLACE_NODE, WALL_TONE_NODE
from .settings_table import GRAIN_MODES, GRAIN_SPACES, LIGHTS, OPERATORS, SIMPLIFY, STAGES  # noqa: F401 (their names, here too)

# The CET's size: wide enough that u repeats rarely on screen, tall enough for smooth tones.
TEXTURE_SIZE = 512
STROKE_OVERSAMPLE = 2  # stroke texture texels per texel of the settings (1024 texels across)
# How far below the paper light a ground's wall is hatched at `wall` 1 (its darkest tone, in the
# middle of the frame): 0.625 of it; the ground's default 0.8 hatches it to 0.5 of the paper light.
# Side by side, that wall beat one at 0.6 by 15 to 0 (1 undecided, most picks zoomed in), and 0.6
# beat 0.78 by 16 to 0 (session 15): the more worked wall read as "a person building up tone".
WALL_DEPTH = 0.625


@table_fields(MATERIAL)
class CharcoalSettings:
    """Everything that shapes one charcoal material: one field per row of
    `settings_table.MATERIAL` (range, unit, meaning there), each checked through its row.

    Object space: the grain plane is the camera's view plane when the material was applied,
    carried into object space, at the pixels per object unit of that framing (per axis, so
    object scale is undone); apply() fills both in from the camera. The CET's operator
    defaults to the model's (a gamma for a step model, whose own CET would be a few lines).
    """

    def __post_init__(self):
        Step(self.levels)  # the step operator's own check of its levels

    # conversions -------------------------------------------------------------------------
    def to_dict(self) -> dict:
        data = asdict(self)
        data["curve"] = [list(p) for p in self.curve]
        data["object_plane"] = list(self.object_plane)
        data["object_scale"] = list(self.object_scale)
        data["table_edge"] = list(self.table_edge)
        return data

    @classmethod
    def from_dict(cls, data: dict) -> "CharcoalSettings":
        if not isinstance(data, dict):
            raise ValueError(f"settings must be a dict, got {data!r}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(repr(k) for k in set(data) - known)  # repr: a name may hold a newline
        if unknown:
            raise ValueError(f"unknown setting(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        data = dict(data)
        try:
            if "curve" in data:
                data["curve"] = tuple(tuple(p) for p in data["curve"])
            for key in ("object_plane", "object_scale", "table_edge"):
                if key in data:
                    data[key] = tuple(data[key])
        except TypeError:
            raise ValueError("curve must be (x, y) pairs and object_plane/object_scale/table_edge 3 numbers") from None
        return cls(**data)

    def updated(self, **changes) -> "CharcoalSettings":
        """A copy with `changes` applied (validated; unknown names are an error)."""
        known = {f.name for f in fields(self)}
        unknown = sorted(repr(k) for k in set(changes) - known)  # repr: a name may hold a newline
        if unknown:
            raise ValueError(f"unknown setting(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        return replace(self, **changes)

    # meaning -----------------------------------------------------------------------------
    def model_operator(self) -> Operator:
        """C of the model (the enhanced stage): the operator, its tones banded by `banding`."""
        smooth = self._smooth_operator()
        if self.operator == "step" or self.banding == 0.0:
            return smooth
        return Banded(smooth, self.levels, self.banding)

    def _smooth_operator(self) -> Operator:
        return {"gamma": lambda: Gamma(self.gamma), "curve": lambda: PiecewiseLinear(self.curve),
                "step": lambda: Step(self.levels)}[self.operator]()

    def texture_spec(self):
        """The texture this material samples: a StrokeSpec, or the paper's CETSpec."""
        if self.grain_mode == "strokes":
            # The construction's C(U) is the identity here: the model's C already sets the tone
            # that the thresholds are compared with, and applying it to both would cancel it
            # (coverage 1 - C^-1(C(N.L)) = 1 - N.L, a gamma slider that does nothing).
            # Drawn at STROKE_OVERSAMPLE texels per texel of the settings (sizes, grain scale), so a
            # texel is under a pixel: sampled Closest, 1.8 px texels showed as "square pixel-blocks".
            size = TEXTURE_SIZE * STROKE_OVERSAMPLE
            return StrokeSpec(Identity(), self.stroke_density, size, size, self.mark_length * STROKE_OVERSAMPLE,
                              self.mark_width * STROKE_OVERSAMPLE, seed=self.seed)
        return self.cet_spec()

    def cet_spec(self) -> CETSpec:
        """The paper's CET for these settings (the texture of grain mode 'paper')."""
        if self.texture_operator is not None:
            op = operator_from_dict(self.texture_operator)
        elif self.operator == "step":
            op = Gamma(2.5)
        else:
            # Unbanded: banding animates, and the texture must not change with a socket value.
            op = self._smooth_operator()
        return CETSpec(op, self.density, TEXTURE_SIZE, TEXTURE_SIZE, self.grain_size, self.blur, self.seed)

    def with_pinned_texture(self) -> "CharcoalSettings":
        """These settings with the CET's operator fixed to what it is now, so later changes of
        the model's operator (a slider, a keyframe) move socket values only, never the image."""
        if self.texture_operator is not None:
            return self
        return self.updated(texture_operator=self.cet_spec().operator.to_dict())

    def structure(self) -> tuple:
        """The settings that decide which nodes exist and how they link."""
        return (self.light, self.grain_space, self.grain_mode)

    @property
    def _draws_table_line(self) -> bool:
        """Whether the material has a table line's nodes: light shadow with strokes (a ground's
        always; light shadow with the paper's lookup, set by hand, has none)."""
        return self.light == "shadow" and self.grain_mode == "strokes"

    def socket_values(self) -> dict:
        """{(node name, input socket): value} for every value the settings set in the graph
        (animatable ones included: the value their driver gives)."""
        values = {(row.node, row.socket): row.socket_value(getattr(self, row.name))
                  for row in MATERIAL if row.socket
                  and (row.node not in (STROKES_NODE, VARIETY_NODE, JITTER_NODE, SIZE_VARIETY_NODE) or self.grain_mode == "strokes")
                  and (row.node not in (TABLE_NODE, WALL_NODE) or self._draws_table_line)}
        if self._draws_table_line:
            # The wall's darkest tone, as an enhanced shade: `wall` of WALL_DEPTH below the paper
            # light (the ground's curve holds the paper light in its points the same way).
            values[(WALL_TONE_NODE, "Value_001")] = self.paper_light * (1.0 - WALL_DEPTH * self.wall)
            values[(WALL_PLACE_NODE, "X")], values[(WALL_PLACE_NODE, "Y")], values[(WALL_PLACE_NODE, "Z")] = \
                wall_place(self.table_edge)
            a, b, c = self.table_edge
            values[(TABLE_EDGE_NODE, "Vector_001")] = (a, b, -c)
            runs_off_right, lifted_at = table_line_ends(self.table_edge)
            values[(TABLE_ENDS_NODE, "X")] = 1.0 if runs_off_right else 0.0
            values[(TABLE_ENDS_NODE, "Y")] = lifted_at
        # The lookup counts the settings' texels (an oversampled stroke texture spans the same 512).
        values[(ENHANCE_NODE, "Texture Width")] = float(TEXTURE_SIZE)
        values[(ENHANCE_NODE, "Texture Height")] = float(TEXTURE_SIZE)
        if self.grain_space == "object":
            values[(MAPPING_NODE, "Rotation")] = self.object_plane
            values[(MAPPING_NODE, "Scale")] = self.object_scale
            if self.grain_mode == "strokes":
                values[(ZOOM_NODE, "Value")] = self.zoom_reference
                values[(FORM_PLANE_NODE, "Rotation")] = self.object_plane
                values[(FORM_PLANE_NODE, "Scale")] = self.object_scale
        elif self.grain_space == "uv":
            values[(MAPPING_NODE, "Scale")] = (self.uv_scale, self.uv_scale, 1.0)
        return values


def _edge_hash(table_edge, weights, scale: float) -> float:
    """A scene's own number in [0, 1) from where its table edge lies (the fractional part of a
    scaled sine, the shader hash): each use takes its own weights, so they do not agree."""
    spread = math.sin(sum(float(v) * w for v, w in zip(table_edge, weights))) * scale
    return spread - math.floor(spread)


def table_line_ends(table_edge) -> tuple:
    """(runs off on the right, lifted at): which side of the sheet a table line runs off, and
    where across the frame (0 .. 1, from the side it runs off) it is lifted on the other; the
    scene's own, a hash of where its table edge lies. A hand does not start every drawing's line
    at the same side (viewers shown six pictures: "the same table line in every image, from the
    left edge to about x 590: a template")."""
    h = _edge_hash(table_edge, (12.9898, 78.233, 0.3719), 43758.5453)
    # Lifted late (0.90 .. 0.96): earlier, a line behind a figure near the sheet's side "stops at
    # the leg and never picks up again, as if masked".
    return h >= 0.5, 0.90 + 0.06 * ((h * 7.31) % 1.0)


def wall_place(table_edge) -> tuple:
    """(centre across, centre up, size) of the wall's hatched ellipse in the frame (window
    coordinates; size times WALL_ELLIPSE): the scene's own, from a hash of where its table edge
    lies, so the wall is not laid in one place in every drawing (a viewer shown ten saw "hatching
    concentrated in an oval behind the objects" in all of them)."""
    h = _edge_hash(table_edge, (39.3468, 11.1351, 0.8127), 24634.6345)
    return 0.5 + 0.24 * (h - 0.5), 0.6 + 0.12 * ((h * 5.17) % 1.0 - 0.5), 0.85 + 0.3 * ((h * 3.71) % 1.0)


PRESETS = {
    # Strokes (the default grain): each style keeps the lights as bare paper.
    # The paper's left teapot: low density, high contrast, no smudge; lit silhouettes dissolve.
    # Half the size variety: its few strokes show the shading only where they are laid evenly
    # (the blurred drawing's rank correlation with C(N.L), 0.967 at one size, 0.944 at full variety).
    # Finer marks (2 texels, the others' 3): at 3 its darks were "chunky, angular, cut-out-looking
    # pieces", "a digital charcoal filter"; at 2 "fine, hair-like hatching that fades out", "charcoal
    # or pencil sketch" (it won 3 of 3 decided side-by-sides, 5 undecided; session 13).
    # No deep press here nor in chalk: the side-by-sides that chose it (session 14) showed the other
    # three styles.
    # Paper light 0.75 (C(N.L) = N.L^2: the lights above N.L 0.87 stay bare, so closure holds), not
    # 0.55: at 0.55 only a dark crescent along each shadow side was drawn, "an evenly dense dark
    # band hugging the outline, like a filter"; at 0.75 light hatching runs into the half-tones,
    # "strokes that follow the object's shape": two-file pairs of all eight look-kit scenes in this
    # style chose it 11 to 3, 2 undecided (session 21).
    # Hatched across the forms at the drawing's angle (follow form 0), its tones' ends ragged (tone
    # jitter 0.3): turned along the outline, with clean iso-tone ends, its shadow side was "a
    # regular fringe of short strokes lined up along the outline, like a brush stamped along a
    # path" under "flat white tops"; hatched across, two-file pairs of all eight look-kit scenes in
    # this style chose it 14 to 2 ("diagonal hatching gives the stones middle tones", "graded tone
    # built up from strokes across the form", session 22).
    "light_sketch": CharcoalSettings(gamma=2.0, paper_light=0.75, hatching=0.0, darkest=0.2, stroke_density=2.2,
                                     smudge=0.0, underlayer=0.0, size_variety=0.5, mark_width=2.0, deep_press=0.0,
                                     follow_form=0.0, tone_jitter=0.3),
    # More paper left bare (0.6; at 0.7 "the box's face covered in an even, blotchy speckle": it won
    # a side-by-side from either side, session 7).
    # Unrubbed (smudge 0) against 0.25, side by side: 8 for, 7 against, 1 undecided (session 16).
    # Its tones banded (three levels, 0.75 of the way, edges made ragged by the tone jitter), with a
    # gentler gamma and light strokes carried up to 0.8 of the light: toon's drawings, shown as
    # two-file pairs against this style's and the smudged one's, were chosen 8 to 0 ("strokes carry
    # right through the shading", the other "smooth, glowing gradients that looked digital"); this
    # style and smudged, banded, against the smooth gamma: 6 to 1, 1 undecided, the four unchanged
    # scenes all undecided ("hand strokes carried into the lit areas", session 19).
    # Its tone built from the strokes alone (no underlayer, unrubbed), as the light sketch's: single
    # viewers' first-named tell, round after round, was "a smooth render gradient under the strokes,
    # which sit on top instead of building the tone". Two-file pairs of all eight look-kit scenes
    # with this style and toon so chose it 9 to 0, 23 undecided ("separate, sharp-edged strokes"
    # against "smoothed into soft, blended tone, like a filter", session 24; in the first of two
    # trials the smudged style was unrubbed too, in the second only without its underlayer).
    "lightly_shaded": CharcoalSettings(gamma=1.3, banding=0.75, levels=3, paper_light=0.8, tone_jitter=0.15,
                                       hatching=0.4, smudge=0.0, underlayer=0.0),  # missile, pig
    # Tones rubbed in, strokes and tooth still visible through the smudge (bunny, Venus). Rubbed
    # 0.6 of the way: fully rubbed, spheres read as "smooth photographic gradients with speckle on
    # top"; at 0.6 the strokes along the form show through (it won a side-by-side, session 7).
    # Paper left from 0.65 (it was 0.8): rubbed up to the lights, every viewer of the flat-box
    # scenes called the smudged drawing "marble", "a painterly filter", "no light area left as
    # clean paper" (two rounds, session 11). Broader strokes (grain scale 2.8, from 1.8) lost 9 to 1
    # side by side, 6 undecided: the finer, "thin crossing hatch lines like a real stick of
    # charcoal", the broader "a soft airbrushed gradient" (session 15). Rubbed 0.4 of the way
    # against 0.6: 7 for, 6 against, 3 undecided, no pick at first glance (session 16).
    # Banded as lightly shaded is, softer (0.6 of the way, gamma 1.2), session 19.
    # Its underlayer kept: without it, two-file pairs of its two look-kit scenes were undecided 4 of 4
    # (session 24), and a flat rubbed tone was less even (blocks' spread 0.062 against 0.051).
    "smudged": CharcoalSettings(gamma=1.2, banding=0.6, levels=3, paper_light=0.8, tone_jitter=0.15, hatching=0.5,
                                smudge=0.6, underlayer=0.45),
    # The academic drawing: charcoal for the shadows, white chalk for the lights, the mid tones
    # the toned paper itself (its sheet: STYLE_PAPER).
    # Its lights' edge made ragged by the tone jitter (a hard iso-line of the shade read as
    # "a render's highlight cut out at a threshold").
    "chalk": CharcoalSettings(gamma=1.5, paper_light=0.6, hatching=0.4, smudge=0.2, darkest=0.12, tone_jitter=0.15,
                              deep_press=0.0),
    # Toon as a value study: three flat tones whose edges are ragged strokes, not cel-shading
    # thresholds (viewers' word for two levels with hard edges). Crisp marks on the tooth, the
    # lowest step drawn at its own tone: with soft-edged marks (softness 0.15), a smoother tooth
    # (0.3) and lighter steps (paper light 0.9) three viewers of four named it "pencil",
    # "graphite" first; crisp and on the tooth it scored 3.0 against 2.25 (session 12). Unrubbed
    # (smudge 0), two-file pairs of all eight look-kit scenes in this style chose the rubbed one 7
    # to 1, 8 undecided ("softer, grainier, powdery" against "crisper, higher-contrast", session 21).
    # But unrubbed and with no underlayer either, its gourd was chosen by all four viewers who
    # decided (of four; "separate, hatched strokes that follow the curve" against "smoother, almost
    # airbrushed"; lightly shaded's pairs, session 24).
    "toon": CharcoalSettings(operator="step", levels=3, paper_light=1.0, hatching=0.3, smudge=0.0, tone_jitter=0.2,
                             softness=0.08, underlayer=0.0),  # section 6
}


# The sheet a style is drawn on, where it needs its own (paper settings changes).
# Smudged asks less of the tooth: its mid greys, fully caught by a fine tooth, read as "a
# stippled print" (viewers, round 8); rubbed charcoal fills the tooth's valleys. (Toon did too,
# until its smoother marks read as "graphite", session 12.)
# Every style names its tooth (None: the paper type's), so choosing one after another puts it back.
# Rubbed, the lit side's contour is fainter (lit_line 0.25: it won side-by-sides on the bowl and on
# the cow from either side, and one of two on the jug; on the other styles no preference held).
STYLE_PAPER = {"light_sketch": {"tooth": None, "lit_line": 0.5}, "lightly_shaded": {"tooth": None, "lit_line": 0.5},
               "chalk": {"colour": "tan", "tooth": None, "lit_line": 0.5},
               "smudged": {"tooth": 0.3, "lit_line": 0.25}, "toon": {"tooth": None, "lit_line": 0.5}}
