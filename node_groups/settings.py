"""The settings of one charcoal material, validated, and what they mean for its graph.

A `CharcoalSettings` is a plain value (presets, scripts, the CLI all make one). It maps onto
the material's graph in two ways: `socket_values()` gives every socket value (changing those
never relinks nodes, so the shader is not recompiled) and `texture_spec()` names the CET
image (a new density or texture operator only swaps the image). Only `light` and
`grain_space` change the graph's structure (`structure()`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace

from ..textures import validate
from ..textures import CETSpec, Gamma, Identity, Operator, PiecewiseLinear, Step, StrokeSpec, operator_from_dict

OPERATORS = ("gamma", "curve", "step")
LIGHTS = ("key", "headlight", "sun", "scene")
GRAIN_MODES = ("strokes", "paper")
SIMPLIFY = ("auto", "on", "off")
GRAIN_SPACES = ("object", "uv", "screen")
STAGES = ("final", "shade", "enhanced", "grain")

# The CET's size: wide enough that u repeats rarely on screen, tall enough for smooth tones.
TEXTURE_SIZE = 512


_number = validate.number


def _vector3(name, value, low, high):
    try:
        items = tuple(value)
    except TypeError:
        raise ValueError(f"{name} must be 3 numbers, got {value!r}") from None
    if len(items) != 3:
        raise ValueError(f"{name} must be 3 numbers, got {value!r}")
    return tuple(_number(f"{name}[{i}]", v, low, high) for i, v in enumerate(items))


def _choice(name, value, allowed):
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}; got {value!r}")
    return value


@dataclass(frozen=True)
class CharcoalSettings:
    """Everything that shapes one charcoal material (units in the comments)."""

    # The contrast enhanced model: which operator C is applied to the shade N.L.
    operator: str = "gamma"  # gamma | curve | step
    gamma: float = 1.8  # y = x^gamma
    curve: tuple = ((0.0, 0.0), (0.35, 0.08), (0.75, 0.55), (1.0, 1.0))  # piecewise-linear points
    levels: int = 3  # step: levels + 1 flat tones
    # The contrast enhanced texture. Its operator defaults to the model's (a gamma for a step
    # model, whose own CET would be a few lines); section 5 of the paper mixes the two.
    texture_operator: dict | None = None
    density: float = 1.0  # grains per texel
    grain_size: float = 1.0  # texels
    blur: float = 0.8  # texels
    seed: int = 0
    # Which grain: nested charcoal strokes (the default) or the paper's exact CET lookup
    # (u, v = C(N.L)), kept for the paper's Figure 5 and the stage tests.
    grain_mode: str = "strokes"  # strokes | paper
    stroke_density: float = 2.5  # strokes: how many times the strokes cover the texture
    mark_length: float = 18.0  # strokes: mean stroke length, texels
    mark_width: float = 2.6  # strokes: mean stroke width, texels
    paper_light: float = 0.7  # enhanced shade above which the paper is left bare
    darkest: float = 0.13  # tone of the heaviest charcoal: matte, never black
    hatching: float = 0.5  # cross-hatching in the darks, 0 .. 1
    softness: float = 0.06  # tone range over which a mark's edge fades in
    smudge_depth: float = 0.3  # strokes: how far smudging darkens by the enhanced shade
    reflected_light: float = 0.2  # lift of the shadow's far side (0: the paper's clamped N.L)
    # Simplify as an artist does: blur the shading normal over the mesh before the lookup
    # (a Geometry Nodes modifier), so a scan's small bumps stop breaking the strokes.
    simplify: str = "auto"  # auto (on for dense meshes) | on | off
    simplify_iterations: int = 12  # blur passes over the mesh's neighbours
    # Object space: pixels per world unit on screen when the material was applied; strokes
    # switch octaves (keep their width on screen) as the camera zooms away from that.
    zoom_reference: float = 100.0
    # How the CET is laid on the surface.
    grain_space: str = "object"  # object | uv | screen
    uv_map: str = ""  # "" = the active UV map
    grain_scale: float = 1.4  # pixels per texel (object space: at the framing when applied)
    stroke_angle: float = 45.0  # degrees: direction of u, so of the strokes
    stroke_length: float = 12.0  # texels a stroke runs before the next one draws other grains
    grain_jitter: float = 16.0  # CET rows cycled across strokes (0 = the paper's pure lookup)
    # Object space: the grain plane is the camera's view plane when the material was applied,
    # carried into object space (Euler XYZ radians), at the pixels per object unit of that
    # framing (per axis, so object scale is undone). apply() fills both in from the camera.
    object_plane: tuple = (-1.5707963, 0.0, 0.0)  # default: the front view (XZ plane)
    object_scale: tuple = (100.0, 100.0, 100.0)
    uv_scale: float = 1024.0  # UV space: pixels per UV unit
    # Smudging: 0 grainy strokes only, 1 the paper's smudged look (texture x enhanced shade).
    smudge: float = 0.0
    # The light at infinity of N.L.
    light: str = "key"  # key (upper left, fixed to the view) | headlight | sun | scene
    sun: str = ""  # name of the Sun object for light = sun
    # What the material shows (the paper's Figure 2 stages).
    stage: str = "final"  # final | shade | enhanced | grain

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        _choice("operator", self.operator, OPERATORS)
        set_("gamma", Gamma(_number("gamma", self.gamma, 0.01, 20.0)).gamma)
        set_("curve", PiecewiseLinear(self.curve).points)
        set_("levels", Step(self.levels).levels)
        if self.texture_operator is not None:
            op = self.texture_operator
            set_("texture_operator", (op if isinstance(op, Operator) else operator_from_dict(op)).to_dict())
        set_("density", _number("density", self.density, 0.0, 16.0))
        set_("grain_size", _number("grain_size", self.grain_size, 1.0, 16.0))
        set_("blur", _number("blur", self.blur, 0.0, 8.0))
        set_("seed", _number("seed", self.seed, 0, 2**31 - 1, integer=True))
        _choice("grain_mode", self.grain_mode, GRAIN_MODES)
        set_("stroke_density", _number("stroke_density", self.stroke_density, 0.05, 16.0))
        set_("mark_length", _number("mark_length", self.mark_length, 2.0, 128.0))
        set_("mark_width", _number("mark_width", self.mark_width, 0.5, 32.0))
        set_("paper_light", _number("paper_light", self.paper_light, 0.05, 1.0))
        set_("darkest", _number("darkest", self.darkest, 0.0, 0.9))
        set_("hatching", _number("hatching", self.hatching, 0.0, 1.0))
        set_("softness", _number("softness", self.softness, 0.005, 0.5))
        set_("smudge_depth", _number("smudge_depth", self.smudge_depth, 0.0, 1.0))
        set_("reflected_light", _number("reflected_light", self.reflected_light, 0.0, 1.0))
        _choice("simplify", self.simplify, SIMPLIFY)
        set_("simplify_iterations", _number("simplify_iterations", self.simplify_iterations, 1, 200, integer=True))
        set_("zoom_reference", _number("zoom_reference", self.zoom_reference, 1e-6, 1e9))
        _choice("grain_space", self.grain_space, GRAIN_SPACES)
        if not isinstance(self.uv_map, str):
            raise ValueError(f"uv_map must be a UV map name, got {self.uv_map!r}")
        set_("grain_scale", _number("grain_scale", self.grain_scale, 0.05, 64.0))
        set_("stroke_angle", _number("stroke_angle", self.stroke_angle, -360.0, 360.0))
        set_("stroke_length", _number("stroke_length", self.stroke_length, 0.1, 1024.0))
        set_("grain_jitter", _number("grain_jitter", self.grain_jitter, 0.0, 128.0))
        set_("object_plane", _vector3("object_plane", self.object_plane, -1e3, 1e3))
        set_("object_scale", _vector3("object_scale", self.object_scale, 1e-6, 1e9))
        set_("uv_scale", _number("uv_scale", self.uv_scale, 1e-3, 1e7))
        set_("smudge", _number("smudge", self.smudge, 0.0, 1.0))
        _choice("light", self.light, LIGHTS)
        if not isinstance(self.sun, str):
            raise ValueError(f"sun must be an object name, got {self.sun!r}")
        _choice("stage", self.stage, STAGES)

    # conversions -------------------------------------------------------------------------
    def to_dict(self) -> dict:
        data = asdict(self)
        data["curve"] = [list(p) for p in self.curve]
        data["object_plane"] = list(self.object_plane)
        data["object_scale"] = list(self.object_scale)
        return data

    @classmethod
    def from_dict(cls, data: dict) -> "CharcoalSettings":
        if not isinstance(data, dict):
            raise ValueError(f"settings must be a dict, got {data!r}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"unknown setting(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        data = dict(data)
        try:
            if "curve" in data:
                data["curve"] = tuple(tuple(p) for p in data["curve"])
            for key in ("object_plane", "object_scale"):
                if key in data:
                    data[key] = tuple(data[key])
        except TypeError:
            raise ValueError("curve must be (x, y) pairs and object_plane/object_scale 3 numbers") from None
        return cls(**data)

    def updated(self, **changes) -> "CharcoalSettings":
        """A copy with `changes` applied (validated; unknown names are an error)."""
        known = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - known)
        if unknown:
            raise ValueError(f"unknown setting(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        return replace(self, **changes)

    # meaning -----------------------------------------------------------------------------
    def model_operator(self) -> Operator:
        return {"gamma": lambda: Gamma(self.gamma), "curve": lambda: PiecewiseLinear(self.curve),
                "step": lambda: Step(self.levels)}[self.operator]()

    def texture_spec(self):
        """The texture this material samples: a StrokeSpec, or the paper's CETSpec."""
        if self.grain_mode == "strokes":
            # The construction's C(U) is the identity here: the model's C already sets the tone
            # that the thresholds are compared with, and applying it to both would cancel it
            # (coverage 1 - C^-1(C(N.L)) = 1 - N.L, a gamma slider that does nothing).
            return StrokeSpec(Identity(), self.stroke_density, TEXTURE_SIZE, TEXTURE_SIZE, self.mark_length,
                              self.mark_width, seed=self.seed)
        return self.cet_spec()

    def cet_spec(self) -> CETSpec:
        """The paper's CET for these settings (the texture of grain mode 'paper')."""
        if self.texture_operator is not None:
            op = operator_from_dict(self.texture_operator)
        elif self.operator == "step":
            op = Gamma(2.5)
        else:
            op = self.model_operator()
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

    def socket_values(self) -> dict:
        """{(node name, input socket): value} for every value the settings set in the graph."""
        spec = self.texture_spec()
        enhance = {
            "Operator": float(OPERATORS.index(self.operator)),
            "Gamma": self.gamma,
            "Levels": float(self.levels),
            "Grain Scale": self.grain_scale,
            "Stroke Angle": math.radians(self.stroke_angle),
            "Grain Jitter": self.grain_jitter,
            "Stroke Length": self.stroke_length,
            "Texture Width": float(spec.width),
            "Texture Height": float(spec.height),
        }
        smudge = {"Smudge": self.smudge, "Stage": float(STAGES.index(self.stage))}
        values = {("Charcoal Enhance", k): v for k, v in enhance.items()}
        values.update({("Charcoal Smudge", k): v for k, v in smudge.items()})
        values[("Reflected Light", "Value_001")] = -self.reflected_light
        if self.grain_mode == "strokes":
            strokes = {"Paper Light": self.paper_light, "Darkest": self.darkest, "Hatching": self.hatching,
                       "Softness": self.softness, "Smudge Depth": self.smudge_depth}
            values.update({("Charcoal Strokes", k): v for k, v in strokes.items()})
            if self.grain_space == "object":
                values[("Zoom Octave", "Value")] = self.zoom_reference
        if self.grain_space == "object":
            values[("Grain Mapping", "Rotation")] = self.object_plane
            values[("Grain Mapping", "Scale")] = self.object_scale
        elif self.grain_space == "uv":
            values[("Grain Mapping", "Scale")] = (self.uv_scale, self.uv_scale, 1.0)
        return values


PRESETS = {
    # Strokes (the default grain): each style keeps the lights as bare paper.
    # The paper's left teapot: low density, high contrast, no smudge; lit silhouettes dissolve.
    "light_sketch": CharcoalSettings(gamma=2.0, paper_light=0.55, hatching=0.0, darkest=0.2, stroke_density=2.2,
                                     smudge=0.0),
    "lightly_shaded": CharcoalSettings(gamma=1.8, paper_light=0.7, hatching=0.4, smudge=0.25),  # missile, pig
    # Tones rubbed in, strokes and tooth still visible through the smudge (bunny, Venus).
    "smudged": CharcoalSettings(gamma=1.6, paper_light=0.8, hatching=0.5, smudge=1.0),
    "toon": CharcoalSettings(operator="step", levels=2, paper_light=0.9, hatching=0.3, smudge=0.5),  # section 6
}
