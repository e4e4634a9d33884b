"""Node graphs as plain data: what a tree holds, checked and laid out without Blender.

A GraphSpec lists nodes (name, Blender type, properties, input values) and links between
sockets. Node sockets are addressed by identifier ("Value_001", "A_Float"), which stays the
same across Blender versions and is unique where names repeat; the group's own input and
output nodes are addressed by interface socket name. One builder in charcoal_addon turns a
spec into a tree; `validate()` catches mistakes before Blender sees them, and `layout()` puts
nodes in readable columns (by longest path from the inputs).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

GROUP_INPUT = "Group Input"
GROUP_OUTPUT = "Group Output"

SOCKET_TYPES = {
    "FLOAT": "NodeSocketFloat",
    "VECTOR": "NodeSocketVector",
    "COLOR": "NodeSocketColor",
    "SHADER": "NodeSocketShader",
    "INT": "NodeSocketInt",
    "GEOMETRY": "NodeSocketGeometry",
}


@dataclass(frozen=True)
class Socket:
    """One socket of a group's interface."""

    name: str
    type: str = "FLOAT"
    default: Any = None
    min: float | None = None
    max: float | None = None
    description: str = ""

    @property
    def bl_socket_type(self) -> str:
        return SOCKET_TYPES[self.type]


@dataclass(frozen=True)
class Ref:
    """A reference to a tree outside the spec (a node group, by name) for a node property."""

    kind: str  # "node_group"
    name: str


@dataclass(frozen=True)
class Node:
    name: str
    type: str
    props: dict = field(default_factory=dict)
    values: dict = field(default_factory=dict)
    label: str = ""


@dataclass(frozen=True)
class Link:
    from_node: str
    from_socket: str
    to_node: str
    to_socket: str


@dataclass(frozen=True)
class GraphSpec:
    """A node tree: a group (with an interface and a version) or a material's tree."""

    name: str
    tree_type: str  # "ShaderNodeTree" for groups, "Material" for a material's own tree
    nodes: tuple
    links: tuple
    inputs: tuple = ()
    outputs: tuple = ()
    version: int = 1
    description: str = ""

    @property
    def is_group(self) -> bool:
        return self.tree_type != "Material"


class SpecError(ValueError):
    """A graph spec that cannot be built."""


def validate(spec: GraphSpec) -> GraphSpec:
    """Check names, links and acyclicity; return the spec (SpecError on the first problem)."""
    names = [n.name for n in spec.nodes]
    if len(set(names)) != len(names):
        dupes = sorted({n for n in names if names.count(n) > 1})
        raise SpecError(f"{spec.name}: node names repeat: {dupes}")
    inputs = {s.name for s in spec.inputs}
    outputs = {s.name for s in spec.outputs}
    if len(inputs) != len(spec.inputs) or len(outputs) != len(spec.outputs):
        raise SpecError(f"{spec.name}: interface socket names repeat")
    for s in spec.inputs + spec.outputs:
        if s.type not in SOCKET_TYPES:
            raise SpecError(f"{spec.name}: socket {s.name!r} has unknown type {s.type!r}")
    by_name = {n.name: n for n in spec.nodes}
    if spec.is_group:
        for special in (GROUP_INPUT, GROUP_OUTPUT):
            if special in by_name:
                raise SpecError(f"{spec.name}: {special!r} is added by the builder, not the spec")
    linked_inputs = set()
    for link in spec.links:
        if link.from_node == GROUP_INPUT:
            if link.from_socket not in inputs:
                raise SpecError(f"{spec.name}: link from unknown group input {link.from_socket!r}")
        elif link.from_node not in by_name:
            raise SpecError(f"{spec.name}: link from unknown node {link.from_node!r}")
        if link.to_node == GROUP_OUTPUT:
            if link.to_socket not in outputs:
                raise SpecError(f"{spec.name}: link to unknown group output {link.to_socket!r}")
        elif link.to_node not in by_name:
            raise SpecError(f"{spec.name}: link to unknown node {link.to_node!r}")
        key = (link.to_node, link.to_socket)
        if key in linked_inputs:
            raise SpecError(f"{spec.name}: input {link.to_node}.{link.to_socket} is linked twice")
        linked_inputs.add(key)
        if link.to_node != GROUP_OUTPUT and link.to_socket in by_name[link.to_node].values:
            raise SpecError(f"{spec.name}: {link.to_node}.{link.to_socket} has both a link and a value")
    for output in outputs:
        if (GROUP_OUTPUT, output) not in linked_inputs:
            raise SpecError(f"{spec.name}: group output {output!r} is not linked")
    layout(spec)  # raises on a cycle
    return spec


def layout(spec: GraphSpec, dx: float = 240.0, dy: float = 190.0) -> dict:
    """Node locations {name: (x, y)}: a column per longest-path depth, in spec order."""
    names = [n.name for n in spec.nodes]
    if spec.is_group:
        names = [GROUP_INPUT] + names + [GROUP_OUTPUT]
    parents = {n: set() for n in names}
    for link in spec.links:
        if link.from_node in parents and link.to_node in parents:
            parents[link.to_node].add(link.from_node)
    depth: dict = {}
    visiting: set = set()

    def depth_of(name: str) -> int:
        if name in depth:
            return depth[name]
        if name in visiting:
            raise SpecError(f"{spec.name}: the links form a cycle through {name!r}")
        visiting.add(name)
        depth[name] = 1 + max((depth_of(p) for p in parents[name]), default=-1)
        visiting.discard(name)
        return depth[name]

    for name in names:
        depth_of(name)
    if spec.is_group:  # the output sits alone in the last column
        depth[GROUP_OUTPUT] = 1 + max(d for n, d in depth.items() if n != GROUP_OUTPUT)
    rows: dict = {}
    locations = {}
    for name in names:
        column = depth[name]
        row = rows.get(column, 0)
        rows[column] = row + 1
        locations[name] = (column * dx, -row * dy)
    return locations


def signature(spec: GraphSpec) -> tuple:
    """What must match for a built tree to be this spec: node types and links (not values)."""
    return (
        tuple(sorted((n.name, n.type) for n in spec.nodes)),
        tuple(sorted((l.from_node, l.from_socket, l.to_node, l.to_socket) for l in spec.links)),
        tuple((s.name, s.type) for s in spec.inputs),
        tuple((s.name, s.type) for s in spec.outputs),
    )
