"""The tree of one Charcoal material: its light, grain space, curve and CET around the groups.

    Geometry ─ light stage ─ Shade ─┬──────────────── Charcoal Enhance ── Lookup ── CET image ─┐
                                    └─ Operator Curve ┘        │                             │
    Texture coordinates ─ Grain Mapping ─ Grain Position ──────┘   Charcoal Smudge ◄──────────┘
                                                                         └─ Material Output

The light stage gives N.L for a white model under a white light at infinity, per pixel from
the interpolated normal (the paper's Phong-shaded model without Gouraud banding):
- headlight: L is the direction towards the viewer (Geometry > Incoming);
- sun: L is a Sun object's +Z axis, driven from its matrix, so it follows an animated sun;
- scene: a white Diffuse BSDF through Shader to RGB (EEVEE only): every light, with shadows.
"""

from __future__ import annotations

from .charcoal_shader import ENHANCE, SMUDGE
from .graph import Graph
from .settings import CharcoalSettings
from .settings_table import ENHANCE_NODE, MAPPING_NODE, SMUDGE_NODE
from .spec import GraphSpec, Ref

# Node names the add-on looks up (drivers, the panel's curve widget, the image swap).
CURVE_NODE = "Operator Curve"
IMAGE_NODE = "Grain Texture"
SUN_NODE = "Sun Direction"
OUTPUT_NODE = "Material Output"


def _light_stage(g: Graph, light: str, geometry):
    if light == "headlight":
        return g.add("ShaderNodeVectorMath", "Headlight N.L", {"operation": "DOT_PRODUCT"},
                     Vector=geometry["Normal"], Vector_001=geometry["Incoming"])["Value"]
    if light == "sun":
        sun = g.add("ShaderNodeCombineXYZ", SUN_NODE, label="Sun Direction (driven)", X=0.0, Y=0.0, Z=1.0)
        return g.add("ShaderNodeVectorMath", "Sun N.L", {"operation": "DOT_PRODUCT"},
                     Vector=geometry["Normal"], Vector_001=sun["Vector"])["Value"]
    diffuse = g.add("ShaderNodeBsdfDiffuse", "White Diffuse", Color=(1.0, 1.0, 1.0, 1.0), Roughness=0.0)
    # Shader to RGB gives radiance: a white Lambertian surface under irradiance E reflects
    # E N.L / pi, so times pi a Sun of strength 1 gives exactly N.L. (The colour becomes a
    # float by luminance: white light on white.)
    light = g.add("ShaderNodeShaderToRGB", "Scene Light", Shader=diffuse["BSDF"])["Color"]
    return g.math("MULTIPLY", light, 3.14159265, name="Radiance To Shade", label="x pi")


def _grain_position(g: Graph, space: str):
    if space == "uv":
        source = g.add("ShaderNodeUVMap", "Grain UV")["UV"]
    else:
        source = g.add("ShaderNodeTexCoord", "Texture Coordinate")["Window" if space == "screen" else "Object"]
    # Rotation and scale are socket values: the object plane, the UV scale, or the driven frame size.
    return g.add("ShaderNodeMapping", MAPPING_NODE, {"vector_type": "POINT"}, "Grain Mapping (pixels)",
                 Vector=source, Location=(0.0, 0.0, 0.0), Rotation=(0.0, 0.0, 0.0), Scale=(1.0, 1.0, 1.0))["Vector"]


def material_spec(settings: CharcoalSettings) -> GraphSpec:
    """The material tree for these settings (its structure depends on light and grain space)."""
    light, space = settings.structure()
    g = Graph(f"Charcoal material ({light}, {space})", tree_type="Material")
    geometry = g.add("ShaderNodeNewGeometry", "Geometry")
    shade = _light_stage(g, light, geometry)
    curve = g.add("ShaderNodeFloatCurve", CURVE_NODE, label="Operator Curve C", Factor=1.0, Value=shade)
    position = _grain_position(g, space)
    enhance = g.add("ShaderNodeGroup", ENHANCE_NODE, {"node_tree": Ref("node_group", ENHANCE)},
                    Shade=shade, **{"Curve Shade": curve["Value"], "Grain Position": position})
    # Closest: the CET is already blurred at texel scale and drawn at about a texel per pixel,
    # so bilinear adds little, while EEVEE's mipmapped Linear sampling measured 4-15x slower
    # per render on a software GPU (llvmpipe), where batch renders and CI run.
    image = g.add("ShaderNodeTexImage", IMAGE_NODE, {"interpolation": "Closest", "extension": "REPEAT"},
                  "CET", Vector=enhance["Lookup"])
    smudge = g.add("ShaderNodeGroup", SMUDGE_NODE, {"node_tree": Ref("node_group", SMUDGE)},
                   Grain=image["Color"], Shade=enhance["Shade"], **{"Enhanced Shade": enhance["Enhanced Shade"]})
    g.add("ShaderNodeOutputMaterial", OUTPUT_NODE, {"target": "ALL"}, Surface=smudge["Shader"])
    return g.spec()
