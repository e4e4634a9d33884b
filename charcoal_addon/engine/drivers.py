"""Drivers that tie a material's sockets to the scene: the sun's direction, the frame size.

Drivers (not update callbacks) so the values follow animation: a keyed sun turns the shading
frame by frame. Only simple expressions are used, which Blender evaluates without enabling
Python script auto-execution.
"""

from __future__ import annotations


def _same_driver(socket, index, expression, variables) -> bool:
    tree = socket.id_data
    data = tree.animation_data
    if data is None:
        return False
    path = socket.path_from_id("default_value")
    fcurve = data.drivers.find(path, index=max(index, 0))
    if fcurve is None or fcurve.driver.expression != expression:
        return False
    have = [(v.name, v.targets[0].id_type, v.targets[0].id, v.targets[0].data_path) for v in fcurve.driver.variables]
    return have == list(variables)


def _drive(socket, index, expression, variables):
    """variables: [(name, id_type, id, data_path)]. Leaves an identical driver as it is."""
    if _same_driver(socket, index, expression, variables):
        return None
    socket.driver_remove("default_value", index)
    fcurve = socket.driver_add("default_value", index)
    driver = fcurve.driver
    driver.type = "SCRIPTED"
    for name, id_type, target_id, path in variables:
        var = driver.variables.new()
        var.name = name
        var.type = "SINGLE_PROP"
        var.targets[0].id_type = id_type
        var.targets[0].id = target_id
        var.targets[0].data_path = path
    driver.expression = expression
    return fcurve


def drive_sun_direction(node, sun) -> None:
    """Combine XYZ node := the sun's +Z axis in world space (light travels along -Z)."""
    for row, axis in enumerate("XYZ"):
        socket = node.inputs[axis]
        if sun is None:
            socket.driver_remove("default_value")
            continue
        # RNA stores matrices column-major: matrix_world[2] is the Z axis column.
        _drive(socket, -1, "d", [("d", "OBJECT", sun, f"matrix_world[2][{row}]")])


def drive_light_energies(node, sun, overhead) -> None:
    """Combine XYZ node := (the sun's strength, the overhead light's or 0): a ground divides
    its light by them."""
    _drive(node.inputs["X"], -1, "e", [("e", "OBJECT", sun, "data.energy")])
    if overhead is None:
        node.inputs["Y"].driver_remove("default_value")
        node.inputs["Y"].default_value = 0.0
    else:
        _drive(node.inputs["Y"], -1, "e", [("e", "OBJECT", overhead, "data.energy")])


def drive_frame_size(mapping_node, scene) -> None:
    """Mapping node scale := the render size in pixels, so Window coordinates become pixels."""
    scale = mapping_node.inputs["Scale"]
    for index, axis in enumerate("xy"):
        _drive(scale, index, "size * percent / 100", [
            ("size", "SCENE", scene, f"render.resolution_{axis}"),
            ("percent", "SCENE", scene, "render.resolution_percentage"),
        ])


def drive_from_properties(material, rows) -> None:
    """Group sockets := the material's "charcoal_<setting>" custom properties (the settings
    table's animatable rows: node, socket, expression): plain ID properties, so keys and
    drivers still play in a file opened without the add-on."""
    nodes = material.node_tree.nodes
    for row in rows:
        if row.node not in nodes:  # a setting of the other grain mode: no node to drive here
            continue
        _drive(nodes[row.node].inputs[row.socket], -1, row.expression,
               [("v", "MATERIAL", material, f'["{row.key}"]')])


def drive_camera_focal(focal_node, type_node, scene) -> None:
    """Combine XYZ nodes := (frame pixels, lens / sensor, 1 / ortho scale) and the camera type
    (0 perspective, 1 orthographic) of the scene's camera, so strokes can keep their width on
    screen as the camera zooms. AUTO sensor fit: the sensor spans the frame's larger side."""
    frame = [("x", "SCENE", scene, "render.resolution_x"), ("y", "SCENE", scene, "render.resolution_y"),
             ("p", "SCENE", scene, "render.resolution_percentage")]
    _drive(focal_node.inputs["X"], -1, "max(x, y) * p / 100", frame)
    _drive(focal_node.inputs["Y"], -1, "l / s", [("l", "SCENE", scene, "camera.data.lens"),
                                                  ("s", "SCENE", scene, "camera.data.sensor_width")])
    _drive(focal_node.inputs["Z"], -1, "1 / o", [("o", "SCENE", scene, "camera.data.ortho_scale")])
    _drive(type_node.inputs["X"], -1, "t", [("t", "SCENE", scene, "camera.data.type")])
