"""A small writer for GraphSpecs: add nodes, wire outputs into inputs, get a validated spec.

    g = Graph("Example", "ShaderNodeTree")
    x = g.input("X")
    y = g.math("POWER", x, g.input("Gamma", default=2.0))
    g.output("Y", y)
    spec = g.spec()

Inputs of `add()` take either an `Out` (a link) or a constant (the socket's value).
"""

from __future__ import annotations

from dataclasses import dataclass

from .spec import GROUP_INPUT, GROUP_OUTPUT, GraphSpec, Link, Node, Socket, validate


@dataclass(frozen=True)
class Out:
    """An output socket: node name and socket identifier (or interface name)."""

    node: str
    socket: str


class Handle:
    """A node being written: index it by output identifier to get an Out."""

    def __init__(self, name: str):
        self.name = name

    def __getitem__(self, socket: str) -> Out:
        return Out(self.name, socket)


class Graph:
    def __init__(self, name: str, tree_type: str = "ShaderNodeTree", version: int = 1, description: str = ""):
        self.name, self.tree_type, self.version, self.description = name, tree_type, version, description
        self._nodes: list = []
        self._links: list = []
        self._inputs: list = []
        self._outputs: list = []
        self._counts: dict = {}

    # interface ---------------------------------------------------------------------------
    def input(self, name: str, type: str = "FLOAT", default=None, min=None, max=None, description="") -> Out:
        if not any(s.name == name for s in self._inputs):
            self._inputs.append(Socket(name, type, default, min, max, description))
        return Out(GROUP_INPUT, name)

    def output(self, name: str, source: Out, type: str = "FLOAT", description: str = "") -> None:
        self._outputs.append(Socket(name, type, description=description))
        self._links.append(Link(source.node, source.socket, GROUP_OUTPUT, name))

    # nodes -------------------------------------------------------------------------------
    def add(self, type: str, name: str | None = None, props: dict | None = None, label: str = "", **inputs) -> Handle:
        """Add a node; keyword arguments are input identifiers (Out to link, else a value)."""
        if name is None:
            base = type.replace("ShaderNode", "").replace("CompositorNode", "")
            self._counts[base] = self._counts.get(base, 0) + 1
            name = f"{base} {self._counts[base]}"
        values = {}
        for socket, source in inputs.items():
            if isinstance(source, Out):
                self._links.append(Link(source.node, source.socket, name, socket))
            else:
                values[socket] = source
        self._nodes.append(Node(name, type, dict(props or {}), values, label))
        return Handle(name)

    def math(self, operation: str, a, b=None, c=None, name: str | None = None, label: str = "") -> Out:
        """A Math node; returns its Value output."""
        inputs = {"Value": a}
        if b is not None:
            inputs["Value_001"] = b
        if c is not None:
            inputs["Value_002"] = c
        return self.add("ShaderNodeMath", name, {"operation": operation}, label or operation.title(), **inputs)["Value"]

    def mix(self, factor, a, b, name: str | None = None, label: str = "") -> Out:
        """A float Mix node: a when factor is 0, b when it is 1."""
        node = self.add(
            "ShaderNodeMix", name, {"data_type": "FLOAT", "clamp_factor": True}, label,
            Factor_Float=factor, A_Float=a, B_Float=b,
        )
        return node["Result_Float"]

    def clamp(self, value, low=0.0, high=1.0, name: str | None = None, label: str = "") -> Out:
        return self.add("ShaderNodeClamp", name, {"clamp_type": "MINMAX"}, label, Value=value, Min=low, Max=high)["Result"]

    def srgb_to_linear(self, display, prefix: str) -> Out:
        """The sRGB transfer function's inverse (exact, piecewise), from Math nodes only so it
        builds in shader and compositor trees alike."""
        low = self.math("DIVIDE", display, 12.92, name=f"{prefix} Linear Low")
        high = self.math("POWER", self.math("DIVIDE", self.math("ADD", display, 0.055, name=f"{prefix} Offset"),
                                            1.055, name=f"{prefix} Scale"), 2.4, name=f"{prefix} Linear High")
        is_low = self.math("LESS_THAN", display, 0.04045, name=f"{prefix} Is Low")
        # high + is_low * (low - high): a select without a Mix node
        return self.math("MULTIPLY_ADD", is_low, self.math("SUBTRACT", low, high, name=f"{prefix} Low Minus High"),
                         high, name=f"{prefix} Linear")

    def multiply_colors(self, a, b, name: str | None = None, label: str = "") -> Out:
        """a x b per channel, unclamped (a Mix node in Multiply mode at factor 1)."""
        node = self.add("ShaderNodeMix", name, {"data_type": "RGBA", "blend_type": "MULTIPLY", "clamp_result": False,
                                                "clamp_factor": True}, label, Factor_Float=1.0, A_Color=a, B_Color=b)
        return node["Result_Color"]

    def equals(self, value, target: float, name: str | None = None) -> Out:
        """1 where value rounds to `target` (menu-like float sockets), else 0."""
        return self.math("COMPARE", value, float(target), 0.5, name=name, label=f"Is {target:g}")

    # result ------------------------------------------------------------------------------
    def spec(self) -> GraphSpec:
        return validate(
            GraphSpec(
                name=self.name,
                tree_type=self.tree_type,
                nodes=tuple(self._nodes),
                links=tuple(self._links),
                inputs=tuple(self._inputs),
                outputs=tuple(self._outputs),
                version=self.version,
                description=self.description,
            )
        )
