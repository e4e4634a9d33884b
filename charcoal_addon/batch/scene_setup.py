"""Scenes for `charcoal render`: the built-in default, imported meshes, framing."""

from __future__ import annotations

import math

import bpy
from mathutils import Vector

from ..engine import output
from ..engine.ground import SIZE as GROUND_SIZE
from ..engine.messages import CharcoalError, info

IMPORTERS = {
    ".obj": lambda path: bpy.ops.wm.obj_import(filepath=path),
    ".ply": lambda path: bpy.ops.wm.ply_import(filepath=path),
    ".stl": lambda path: bpy.ops.wm.stl_import(filepath=path),
    ".gltf": lambda path: bpy.ops.import_scene.gltf(filepath=path),
    ".glb": lambda path: bpy.ops.import_scene.gltf(filepath=path),
}


def empty_scene():
    """The factory scene with every object removed (keeps render settings and world)."""
    bpy.ops.wm.read_homefile(app_template="", use_empty=True)
    return bpy.context.scene


def _smooth(obj) -> None:
    for poly in obj.data.polygons:
        poly.use_smooth = True


def default_scene():
    """The built-in scene: Suzanne above a ring, a ball beside them, a camera and a sun."""
    scene = empty_scene()
    bpy.ops.mesh.primitive_monkey_add(size=2.0, location=(0.0, 0.0, 0.35), rotation=(math.radians(-12), 0, 0))
    monkey = bpy.context.active_object
    monkey.name = "Suzanne"
    modifier = monkey.modifiers.new("Smooth", "SUBSURF")
    modifier.levels = modifier.render_levels = 2
    _smooth(monkey)
    bpy.ops.mesh.primitive_torus_add(major_radius=1.5, minor_radius=0.3, location=(0.0, 0.2, -0.75),
                                     major_segments=96, minor_segments=24)
    torus = bpy.context.active_object
    torus.name = "Ring"
    _smooth(torus)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5, location=(1.75, -0.3, -0.45), segments=64, ring_count=32)
    sphere = bpy.context.active_object
    sphere.name = "Ball"
    _smooth(sphere)
    add_sun(scene)
    return scene, [monkey, torus, sphere]


DRAWING_LIGHT = (0.698, -0.611, 0.349)  # Euler XYZ radians (40, -35, 20 degrees)


def add_sun(scene, name="Charcoal Sun", rotation=DRAWING_LIGHT):
    """A Sun light lighting from the upper left front (the usual drawing light)."""
    sun = bpy.data.objects.get(name)
    if sun is None:
        sun = bpy.data.objects.new(name, bpy.data.lights.new(name, "SUN"))
        scene.collection.objects.link(sun)
    sun.data.energy = 1.0
    sun.data.angle = 0.0
    sun.rotation_euler = rotation
    return sun


def import_mesh(path: str) -> list:
    """Import a mesh file with Blender's own importer; return the new mesh objects."""
    file = output.user_path(path)
    if not file.is_file():
        raise CharcoalError(f"mesh file not found: {path}")
    importer = IMPORTERS.get(file.suffix.lower())
    if importer is None:
        raise CharcoalError(f"unsupported mesh format {file.suffix or '(none)'}: use {', '.join(IMPORTERS)}")
    before = set(bpy.data.objects)
    try:
        importer(str(file))
    except RuntimeError as error:
        raise CharcoalError(f"could not import {file.name}: {str(error).strip().splitlines()[-1]}") from None
    meshes = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
    if not meshes or not any(len(o.data.polygons) for o in meshes):
        raise CharcoalError(f"{file.name} holds no mesh faces")
    return meshes


def weld_and_smooth(objects, distance=1e-5) -> None:
    """Merge split vertices and smooth the shading, so normals do not break at mesh seams
    (split vertices break the normals at a seam, so N.L and with it the grain break there)."""
    import bmesh

    for obj in objects:
        mesh = bmesh.new()
        mesh.from_mesh(obj.data)
        bmesh.ops.remove_doubles(mesh, verts=mesh.verts, dist=distance)
        mesh.to_mesh(obj.data)
        mesh.free()
        _smooth(obj)


def world_points(objects, limit=20000) -> list:
    """World-space vertex positions of the evaluated meshes (subsampled to about `limit`)."""
    import numpy as np

    depsgraph = bpy.context.evaluated_depsgraph_get()
    points = []
    for obj in objects:
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        count = len(mesh.vertices)
        coords = np.empty(count * 3, dtype=np.float64)
        mesh.vertices.foreach_get("co", coords)
        evaluated.to_mesh_clear()
        coords = coords.reshape(-1, 3)[:: max(1, count * len(objects) // limit)]
        matrix = obj.matrix_world
        points.extend(matrix @ Vector(c) for c in coords)
    return points or [o.matrix_world.translation for o in objects]


def frame_camera(scene, objects, ortho=False, margin=1.1, direction=(0.35, -1.0, 0.3)):
    """Place a camera at `direction` from `objects` (front right, a little above: Blender's
    front is -Y), looking at them so that their vertices just fill the frame."""
    bpy.context.view_layer.update()
    corners = world_points(objects)
    low = Vector(tuple(min(c[i] for c in corners) for i in range(3)))
    high = Vector(tuple(max(c[i] for c in corners) for i in range(3)))
    centre, radius = (low + high) / 2, max((high - low).length / 2, 1e-6)
    camera = scene.camera
    if camera is None:
        camera = bpy.data.objects.new("Charcoal Camera", bpy.data.cameras.new("Charcoal Camera"))
        scene.collection.objects.link(camera)
        scene.camera = camera
    view = Vector(direction).normalized()  # from the centre towards the camera
    rotation = (-view).to_track_quat("-Z", "Y")  # look back at the centre
    right, up = rotation @ Vector((1, 0, 0)), rotation @ Vector((0, 1, 0))
    data = camera.data
    data.type = "ORTHO" if ortho else "PERSP"
    data.sensor_fit = "AUTO"
    aspect = scene.render.resolution_x / scene.render.resolution_y
    offsets = [c - centre for c in corners]
    # Centre the drawing in the frame: shift sideways to the middle of its extent.
    across = [o.dot(right) for o in offsets]
    upward = [o.dot(up) for o in offsets]
    centre = centre + right * (max(across) + min(across)) / 2 + up * (max(upward) + min(upward)) / 2
    offsets = [c - centre for c in corners]
    if ortho:
        half_w = max(abs(o.dot(right)) for o in offsets) * margin
        half_h = max(abs(o.dot(up)) for o in offsets) * margin
        data.ortho_scale = 2 * max(half_w, half_h * aspect) if aspect >= 1 else 2 * max(half_w / aspect, half_h)
        distance = 4 * radius
    else:
        data.lens = 50.0
        # AUTO sensor fit spans the larger side: tangents of the half angles across and up.
        wide = data.sensor_width / 2 / data.lens
        tan_x, tan_y = (wide, wide / aspect) if aspect >= 1 else (wide * aspect, wide)
        # Moving along the view axis leaves each corner's right/up offsets unchanged, so the
        # nearest distance that fits every corner is a max over corners.
        distance = max(o.dot(view) + max(abs(o.dot(right)) / tan_x, abs(o.dot(up)) / tan_y) * margin
                       for o in offsets)
    camera.location = centre + view * distance
    camera.rotation_euler = rotation.to_euler()
    bpy.context.view_layer.update()  # matrix_world is stale until the depsgraph runs
    # Far enough for the whole ground (GROUND_SIZE figure radii across): clipped at 4 x the
    # distance, its far part ended in a hard line across the wall's hatching, which the wall's
    # own fade towards the ground's edge is there to avoid.
    data.clip_start, data.clip_end = distance * 0.01, max(distance * 4, distance + GROUND_SIZE * radius)
    info(f"camera framed on {len(objects)} object(s), {'orthographic' if ortho else 'perspective'}")
    return camera
