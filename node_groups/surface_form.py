"""The Geometry Nodes group "Charcoal Form": what the material needs to know of the mesh's form.

Two point-of-view facts an artist has and a shader does not:

- **Which faces are flat.** An artist wraps hatching round a curved form but lays a plane in
  one direction: turned along the outline, the long flat faces of a box seen obliquely (a book's
  front, a table top) were hatched along their long edges, and every viewer called them "wood
  grain". A face is flat where its edges meet its neighbours either in one plane or at a crease;
  `charcoal_flat` (face domain, 1 flat, 0 curved) is 1 minus the mean angle of its smooth edges
  (those under CREASE) over FULLY_CURVED. The material keeps the drawing's angle there.
- **The big forms** (simplify, with iterations > 0): the shading normal blurred over the mesh's
  neighbours (Blur Attribute), stored as `charcoal_normal` (point domain, object space), so a
  scanned mesh's small bumps stop breaking the strokes.

A modifier's result is cached while only the transform moves: both are computed when the mesh
changes, not per frame.
"""

from __future__ import annotations

from .charcoal_material import FLAT_ATTRIBUTE, SMOOTH_NORMAL_ATTRIBUTE
from .graph import Graph

FORM = "Charcoal Form"
FORM_VERSION = 1
CREASE = 0.7  # radians (40 degrees): an edge sharper than this bounds two planes, it does not curve
FULLY_CURVED = 0.01  # radians (0.6 degrees): a face whose smooth edges bend this much on average is curved


def form_name(iterations: int) -> str:
    """One group per blur strength (0: none): a modifier's own input values are stored
    differently across Blender versions, a constant in the group is the same everywhere."""
    return f"{FORM} x{iterations}"


def form_spec(iterations: int = 0):
    g = Graph(form_name(iterations), "GeometryNodeTree", FORM_VERSION,
              "Flat faces and the blurred shading normal, for the charcoal material")
    geometry = g.input("Geometry", "GEOMETRY")
    angle = g.add("GeometryNodeInputMeshEdgeAngle", "Edge Angle")["Unsigned Angle"]
    smooth = g.math("MULTIPLY", angle, g.math("LESS_THAN", angle, CREASE, name="Is Smooth Edge"), name="Smooth Bend")
    # Evaluated on the edges first: a face's mean of its edges' angles would count a crease.
    per_edge = g.add("GeometryNodeFieldOnDomain", "Bend Per Edge", {"domain": "EDGE", "data_type": "FLOAT"},
                     Value=smooth)["Value"]
    curved = g.clamp(g.math("DIVIDE", per_edge, FULLY_CURVED, name="Bend Over Curved"), name="Curved")
    flat = g.math("SUBTRACT", 1.0, curved, name="Flat")
    geometry = g.add("GeometryNodeStoreNamedAttribute", "Store Flat Faces", {"data_type": "FLOAT", "domain": "FACE"},
                     Geometry=geometry, Name=FLAT_ATTRIBUTE, Value=flat)["Geometry"]
    if iterations > 0:
        normal = g.add("GeometryNodeInputNormal", "Normal")["Normal"]
        blurred = g.add("GeometryNodeBlurAttribute", "Blur Normal", {"data_type": "FLOAT_VECTOR"},
                        Value=normal, Iterations=int(iterations), Weight=1.0)["Value"]
        geometry = g.add("GeometryNodeStoreNamedAttribute", "Store Smoothed Normal",
                         {"data_type": "FLOAT_VECTOR", "domain": "POINT"}, Geometry=geometry,
                         Name=SMOOTH_NORMAL_ATTRIBUTE, Value=blurred)["Geometry"]
    g.output("Geometry", geometry, type="GEOMETRY")
    return g.spec()
