"""What the camera sees of the frame: its size in pixels, and pixels per world unit.

Object-space grain is laid in the camera's view plane at the pixel scale of the framing when
the material is applied; these give that plane and scale.
"""

from __future__ import annotations


def frame_size(scene) -> tuple:
    """The rendered frame's (width, height) in pixels, as floats (resolution x percentage).
    drivers.drive_frame_size computes the same as a driver, so it follows render changes."""
    pct = scene.render.resolution_percentage / 100.0
    return scene.render.resolution_x * pct, scene.render.resolution_y * pct


def pixels_per_unit(scene, point) -> float:
    """Pixels that one world unit covers at `point`, seen through the scene's camera."""
    camera = scene.camera
    if camera is None:
        return 100.0
    width, height = frame_size(scene)
    data = camera.data
    # The sensor (or ortho scale) spans the fitted side: the larger one for AUTO.
    fit = data.sensor_fit if data.sensor_fit != "AUTO" else ("HORIZONTAL" if width >= height else "VERTICAL")
    pixels = width if fit == "HORIZONTAL" else height
    if data.type == "ORTHO":
        extent = data.ortho_scale
    else:
        depth = -(camera.matrix_world.inverted() @ point).z
        if depth < data.clip_start:
            # Behind the camera or at it (an object off-screen when applied): its distance, so
            # the strokes get a size it could be seen at, not one from a depth of nearly zero.
            depth = max((point - camera.matrix_world.translation).length, data.clip_start, 1e-6)
        sensor = data.sensor_height if data.sensor_fit == "VERTICAL" else data.sensor_width
        extent = depth * sensor / data.lens
    return pixels / extent


def object_grain_plane(scene, obj) -> tuple:
    """(object_plane, object_scale) that make object-space grain look, from the camera at
    this moment, like screen-space grain: the view plane carried into the object's space."""
    rotation = obj.matrix_world.to_quaternion()
    if scene.camera is not None:
        view = scene.camera.matrix_world.to_quaternion()
        rotation = view.inverted() @ rotation
    if min(abs(s) for s in obj.matrix_world.to_scale()) < 1e-9:
        raise ValueError("its scale is zero along an axis")
    # Per world unit: the material scales each object's coordinates by its own scale, so objects
    # of a shared material scaled unlike the first one get strokes of the same size and shape.
    per_unit = pixels_per_unit(scene, obj.matrix_world.translation)
    return tuple(rotation.to_euler("XYZ")), (per_unit,) * 3
