"""The Geometry Nodes group "Charcoal Simplify": the shading normal blurred over the mesh.

An artist draws the big forms, not every bump of a scan. Blurring the normal over the mesh's
neighbours (a few iterations of Blur Attribute) and storing it as the point attribute the
material reads (`charcoal_normal`, object space) takes a scanned mesh's small bumps out of N.L
before the lookup, so they stop breaking the strokes. It is evaluated when the mesh changes,
not per frame (a modifier's result is cached while only the transform moves).
"""

from __future__ import annotations

from .charcoal_material import SMOOTH_NORMAL_ATTRIBUTE
from .graph import Graph

SIMPLIFY = "Charcoal Simplify"
SIMPLIFY_VERSION = 1


def simplify_name(iterations: int) -> str:
    """One group per blur strength: a modifier's own input values are stored differently across
    Blender versions, a constant in the group is the same everywhere."""
    return f"{SIMPLIFY} x{iterations}"


def simplify_spec(iterations: int = 12):
    g = Graph(simplify_name(iterations), "GeometryNodeTree", SIMPLIFY_VERSION,
              "Blurred shading normal for the charcoal lookup")
    geometry = g.input("Geometry", "GEOMETRY")
    normal = g.add("GeometryNodeInputNormal", "Normal")["Normal"]
    blurred = g.add("GeometryNodeBlurAttribute", "Blur Normal", {"data_type": "FLOAT_VECTOR"},
                    Value=normal, Iterations=int(iterations), Weight=1.0)["Value"]
    stored = g.add("GeometryNodeStoreNamedAttribute", "Store Smoothed Normal",
                   {"data_type": "FLOAT_VECTOR", "domain": "POINT"}, Geometry=geometry,
                   Name=SMOOTH_NORMAL_ATTRIBUTE, Value=blurred)["Geometry"]
    g.output("Geometry", stored, type="GEOMETRY")
    return g.spec()
