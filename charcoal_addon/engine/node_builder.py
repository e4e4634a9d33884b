"""The one builder: turns a GraphSpec (node_groups/) into a Blender node tree.

Find-or-create by name: a group whose stored version and structure match its spec is left as
it is (building twice changes nothing); an older or edited one is cleared and rebuilt in place,
so every material that uses it follows.
"""

from __future__ import annotations

import bpy

from ...node_groups.spec import GROUP_INPUT, GROUP_OUTPUT, GraphSpec, Ref, layout, signature
from . import compat
from .messages import CharcoalError

VERSION_KEY = "charcoal_version"


class BuildError(RuntimeError):
    """A spec that does not fit this Blender (a missing socket or node type)."""


def _socket(sockets, key: str, where: str):
    """A socket by identifier, else by (unique) name: group nodes only have names to go by."""
    for socket in sockets:
        if socket.identifier == key:
            return socket
    named = [s for s in sockets if s.name == key]
    if len(named) == 1:
        return named[0]
    raise BuildError(f"{where}: no socket {key!r} (has {[s.identifier for s in sockets]})")


def _socket_key(node, socket) -> str:
    if node.bl_idname in ("NodeGroupInput", "NodeGroupOutput", "ShaderNodeGroup", "CompositorNodeGroup",
                          "GeometryNodeGroup"):
        return socket.name
    return socket.identifier


def _resolve(value):
    if isinstance(value, Ref):
        tree = bpy.data.node_groups.get(value.name)
        if tree is None:
            raise BuildError(f"node group {value.name!r} must be built before it is used")
        return tree
    return value


def tree_signature(tree) -> tuple:
    """The signature() of a built tree, for comparing with its spec."""
    special = ("NodeGroupInput", "NodeGroupOutput")
    nodes = tuple(sorted((n.name, n.bl_idname) for n in tree.nodes if n.bl_idname not in special))
    names = {n.name: (GROUP_INPUT if n.bl_idname == "NodeGroupInput" else
                      GROUP_OUTPUT if n.bl_idname == "NodeGroupOutput" else n.name) for n in tree.nodes}
    links = tuple(sorted(
        (names[l.from_node.name], _socket_key(l.from_node, l.from_socket),
         names[l.to_node.name], _socket_key(l.to_node, l.to_socket))
        for l in tree.links
    ))
    interface = getattr(tree, "interface", None)
    items = [i for i in interface.items_tree if i.item_type == "SOCKET"] if interface else []
    kinds = {"NodeSocketFloat": "FLOAT", "NodeSocketVector": "VECTOR", "NodeSocketColor": "COLOR",
             "NodeSocketShader": "SHADER", "NodeSocketInt": "INT", "NodeSocketGeometry": "GEOMETRY"}
    ins = tuple((i.name, kinds.get(i.socket_type, i.socket_type)) for i in items if i.in_out == "INPUT")
    outs = tuple((i.name, kinds.get(i.socket_type, i.socket_type)) for i in items if i.in_out == "OUTPUT")
    return nodes, links, ins, outs


def expected_signature(spec: GraphSpec) -> tuple:
    """signature(spec) as this Blender builds it: node types and socket names translated."""
    nodes, links, ins, outs = signature(spec)
    types = {n.name: compat.translate_node(spec.tree_type, n.type) for n in spec.nodes}

    def key(node, socket):
        version = types.get(node)
        return version["sockets"].get(socket, socket) if version else socket

    nodes = tuple(sorted((name, (types[name] or {"type": kind})["type"]) for name, kind in nodes))
    links = tuple(sorted((a, key(a, x), b, key(b, y)) for a, x, b, y in links))
    return nodes, links, ins, outs


def _build_interface(tree, spec: GraphSpec) -> None:
    tree.interface.clear()
    for in_out, sockets in (("OUTPUT", spec.outputs), ("INPUT", spec.inputs)):
        for s in sockets:
            item = tree.interface.new_socket(name=s.name, in_out=in_out, socket_type=s.bl_socket_type)
            item.description = s.description
            if s.default is not None:
                item.default_value = s.default
            if s.min is not None:
                item.min_value = s.min
            if s.max is not None:
                item.max_value = s.max


def _fill(tree, spec: GraphSpec) -> None:
    """Clear `tree` and create the spec's nodes and links in it."""
    tree.nodes.clear()
    nodes = {}
    if spec.is_group:
        nodes[GROUP_INPUT] = tree.nodes.new("NodeGroupInput")
        nodes[GROUP_OUTPUT] = tree.nodes.new("NodeGroupOutput")
    renamed = {}  # node name -> socket identifier map, where this Blender names them otherwise
    for node_spec in spec.nodes:
        version = compat.translate_node(spec.tree_type, node_spec.type) or {"type": node_spec.type,
                                                                             "sockets": {}, "props": {}}
        try:
            node = tree.nodes.new(version["type"])
        except RuntimeError as error:
            raise BuildError(f"{spec.name}: cannot create a {version['type']}: {error}") from None
        node.name = node_spec.name
        if node.name != node_spec.name:
            raise BuildError(f"{spec.name}: node name {node_spec.name!r} is taken")
        node.label = node_spec.label
        sockets = renamed[node_spec.name] = version["sockets"]
        for prop, value in node_spec.props.items():  # first: properties change the sockets
            if prop in compat.NODE_OPTIONS:
                compat.set_option(node, prop, value)
                continue
            prop = version["props"].get(prop, prop)
            if prop is not None:
                setattr(node, prop, _resolve(value))
        for key, value in node_spec.values.items():
            _socket(node.inputs, sockets.get(key, key), f"{spec.name}/{node.name}").default_value = value
        nodes[node_spec.name] = node
    for link in spec.links:
        source, target = nodes[link.from_node], nodes[link.to_node]
        out_key = renamed.get(link.from_node, {}).get(link.from_socket, link.from_socket)
        in_key = renamed.get(link.to_node, {}).get(link.to_socket, link.to_socket)
        tree.links.new(
            _socket(source.outputs, out_key, f"{spec.name}/{source.name}"),
            _socket(target.inputs, in_key, f"{spec.name}/{target.name}"),
        )
    for name, (x, y) in layout(spec).items():
        nodes[name].location = (x, y)


def ensure_group(spec: GraphSpec) -> tuple:
    """(tree, built): the node group of `spec`, created or rebuilt only when missing, outdated
    or altered."""
    tree = bpy.data.node_groups.get(spec.name)
    if tree is not None and tree.library is not None:
        raise CharcoalError(f"node group {spec.name!r} is linked from a library: make it local to rebuild it")
    if tree is not None and tree.bl_idname != spec.tree_type:
        tree.name = f"{spec.name} (old)"  # a user tree of another kind: keep it, make ours
        tree = None
    if tree is None:
        tree = bpy.data.node_groups.new(spec.name, spec.tree_type)
    elif tree.get(VERSION_KEY) == spec.version and tree_signature(tree) == expected_signature(spec):
        return tree, False
    _build_interface(tree, spec)
    _fill(tree, spec)
    tree[VERSION_KEY] = spec.version
    if spec.description and hasattr(tree, "description"):
        tree.description = spec.description
    return tree, True


def ensure_tree(tree, spec: GraphSpec) -> bool:
    """Make a material's `tree` hold `spec`; True if it had to be rebuilt."""
    if tree_signature(tree)[:2] == expected_signature(spec)[:2]:
        return False
    _fill(tree, spec)
    return True
