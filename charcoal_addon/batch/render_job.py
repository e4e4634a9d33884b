"""One `charcoal render` job: validated up front, then run in Blender.

A job draws one of: the built-in scene, a mesh file, an existing .blend (`blend`), or the file
Blender already has open (`current_file`, for `blender -b scene.blend --python ...`). It renders
one still, a frame range, or a turntable, printing progress per frame and a summary line.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import bpy
from mathutils import Vector

from ...node_groups import PRESETS, CharcoalSettings
from ...node_groups import STYLE_PAPER
from ...node_groups.paper_compositor import PaperSettings
from .. import api
from ..engine import compat, output, paper
from ..engine.messages import CharcoalError
from . import scene_setup
from .options import paper_changes, setting_changes

TURNTABLE = "Charcoal Turntable"


def parse_resolution(text: str) -> tuple:
    """'640x480' -> (640, 480), with render()'s bounds."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise CharcoalError(f"resolution must look like 640x480, got {text!r}") from None
    return api.check_resolution((width, height))


def parse_frames(text: str) -> tuple:
    """'1-24' or '7' -> (first, last)."""
    try:
        parts = [int(p) for p in text.split("-", 1)] if not text.startswith("-") else None
    except ValueError:
        parts = None
    if not parts or (len(parts) == 2 and parts[1] < parts[0]) or parts[0] < 0:
        raise CharcoalError(f"frames must look like 1-24 (first-last, first <= last) or 7, got {text!r}")
    return parts[0], parts[-1]


def frame_path(output: Path, frame: int) -> Path:
    """out.png -> out_0001.png; out_####.png -> out_0001.png (Blender's # padding)."""
    stem = output.stem
    runs = list(re.finditer("#+", stem))
    if runs:  # the last run of #, as Blender numbers frames
        run = runs[-1]
        return output.with_name(f"{stem[:run.start()]}{frame:0{len(run.group())}d}{stem[run.end():]}{output.suffix}")
    return output.with_name(f"{stem}_{frame:04d}{output.suffix}")


@dataclass
class RenderJob:
    mesh: str | None
    output: Path
    preset: str | None = None
    changes: dict = field(default_factory=dict)
    resolution: tuple | None = (640, 480)  # None: keep the .blend's own
    samples: int = 8
    ortho: bool = False
    weld: bool = True
    light: str | None = None
    paper: dict | None = field(default_factory=dict)  # PaperSettings changes; None: no paper
    frames: tuple | None = None  # (first, last)
    turntable: int | None = None  # frames for one full turn
    blend: str | None = None
    collection: str | None = None
    current_file: bool = False
    ground: bool | None = None  # None: on for a mesh or the built-in scene, off for a .blend
    wall: float | None = None  # the ground's wall (None: the ground's default)

    def __post_init__(self):
        if self.light is not None:
            self.changes = {**self.changes, "light": self.light}
        self.settings = self._settings()
        self.paper_settings = None
        if self.paper is not None:
            try:
                style_paper = STYLE_PAPER.get(self.preset, {})  # e.g. the chalk style's toned paper
                self.paper_settings = PaperSettings().updated(**{**style_paper, **self.paper})
            except ValueError as error:
                raise CharcoalError(str(error)) from None
        sources = [s for s in (self.mesh, self.blend) if s is not None] + (["open file"] if self.current_file else [])
        if len(sources) > 1:
            raise CharcoalError("give one of a mesh file, --blend FILE or --current-file")
        for path in (self.mesh, self.blend):
            if path is not None and not output.user_path(path).is_file():
                raise CharcoalError(f"file not found: {path}")
        if self.blend is not None and Path(self.blend).suffix.lower() != ".blend":
            raise CharcoalError(f"--blend needs a .blend file, got {Path(self.blend).name}")
        if self.collection is not None and self.blend is None and not self.current_file:
            raise CharcoalError("--collection selects meshes of a .blend (--blend or --current-file)")
        self.output = api.check_output(self.output)  # made and probed now, before any work
        if not 1 <= int(self.samples) <= 4096:
            raise CharcoalError(f"samples must be in [1, 4096], got {self.samples}")
        if self.turntable is not None and not 2 <= self.turntable <= 3600:
            raise CharcoalError(f"turntable must be 2 to 3600 frames, got {self.turntable}")
        if self.wall is not None and not 0.0 <= self.wall <= 1.0:  # (NaN fails too)
            raise CharcoalError(f"wall must be a number in [0, 1], got {self.wall}")
        ground_off = self.ground is False or (self.ground is None and (self.blend is not None or self.current_file))
        if self.wall is not None and ground_off:
            raise CharcoalError("--wall is the ground's wall: add --ground")
        if self.turntable is not None and self.frames is not None:
            raise CharcoalError("give --frames or --turntable, not both")

    def _settings(self) -> CharcoalSettings:
        base = PRESETS[self.preset] if self.preset else CharcoalSettings()
        try:
            return base.updated(**self.changes)
        except ValueError as error:
            raise CharcoalError(str(error)) from None

    @property
    def is_sequence(self) -> bool:
        return self.frames is not None or self.turntable is not None

    @classmethod
    def from_args(cls, args) -> "RenderJob":
        changes = setting_changes(args)
        paper = paper_changes(args) if args.paper else None
        keep_resolution = (args.blend or args.current_file) and args.resolution is None
        return cls(mesh=args.mesh, output=Path(args.output), preset=args.preset, changes=changes,
                   resolution=None if keep_resolution else parse_resolution(args.resolution or "640x480"),
                   samples=args.samples, ortho=args.ortho, weld=args.weld, paper=paper,
                   frames=parse_frames(args.frames) if args.frames else None, turntable=args.turntable,
                   blend=args.blend, collection=args.collection, current_file=args.current_file,
                   ground=args.ground, wall=args.wall)


def _scene_and_objects(job: RenderJob):
    if job.blend is not None or job.current_file:
        if job.blend is not None:
            bpy.ops.wm.open_mainfile(filepath=str(output.user_path(job.blend).resolve()))
        scene = bpy.context.scene
        if job.collection is not None:
            collection = bpy.data.collections.get(job.collection)
            if collection is None:
                raise CharcoalError(f"no collection {job.collection!r} in {bpy.data.filepath or 'this file'}")
            candidates = collection.all_objects
        else:
            candidates = scene.objects
        objects = [o for o in candidates if o.type == "MESH"]
        if not objects:
            raise CharcoalError(f"no mesh objects to draw in {job.collection or scene.name!r}")
        return scene, objects, False
    if job.mesh is None:
        scene, objects = scene_setup.default_scene()
    else:
        scene = scene_setup.empty_scene()
        objects = scene_setup.import_mesh(job.mesh)
        if job.weld:
            scene_setup.weld_and_smooth(objects)
    return scene, objects, True


def add_turntable(scene, objects, frames: int):
    """Parent `objects` to an empty at their centre that turns once about Z over `frames`
    frames (linear, so the frame after the last one would equal the first)."""
    points = scene_setup.world_points(objects)  # imported meshes keep their origin at 0: use the geometry
    centre = Vector(tuple((min(p[i] for p in points) + max(p[i] for p in points)) / 2 for i in range(3)))
    pivot = bpy.data.objects.new(TURNTABLE, None)
    scene.collection.objects.link(pivot)
    pivot.location = centre
    bpy.context.view_layer.update()
    for obj in objects:
        world = obj.matrix_world.copy()
        obj.parent = pivot
        obj.matrix_parent_inverse = pivot.matrix_world.inverted()
        obj.matrix_world = world
    first = scene.frame_start
    pivot.rotation_euler = (0.0, 0.0, 0.0)
    pivot.keyframe_insert("rotation_euler", index=2, frame=first)
    pivot.rotation_euler = (0.0, 0.0, 2 * math.pi * (frames - 1) / frames)
    pivot.keyframe_insert("rotation_euler", index=2, frame=first + frames - 1)
    _make_linear(pivot)
    scene.frame_end = first + frames - 1
    return pivot


def _make_linear(obj) -> None:
    for curve in compat.action_fcurves(obj.animation_data.action):
        for key in curve.keyframe_points:
            key.interpolation = "LINEAR"


def run_render_job(job: RenderJob) -> Path:
    """Build or open the scene, apply the material, render; returns the (first) PNG written."""
    scene, objects, built = _scene_and_objects(job)
    if job.resolution is not None:
        scene.render.resolution_x, scene.render.resolution_y = job.resolution
        scene.render.resolution_percentage = 100
    if built or scene.camera is None:
        scene_setup.frame_camera(scene, objects, ortho=job.ortho)
    settings = job.settings
    lights = [o for o in scene.objects if o.type == "LIGHT" and o.data.type == "SUN"]
    if settings.light in ("sun", "scene") and not any(o.type == "LIGHT" for o in scene.objects):
        lights = [scene_setup.add_sun(scene)]
    if settings.light in ("sun", "shadow") and not settings.sun:
        if not lights:
            raise CharcoalError("light 'sun' needs a Sun light in the scene")
        settings = settings.updated(sun=lights[0].name)
    if job.turntable:
        add_turntable(scene, objects, job.turntable)
    api.apply(objects, settings, scene=scene)
    if job.ground if job.ground is not None else built:
        api.add_ground(objects, scene=scene, **({} if job.wall is None else {"wall": job.wall}))
    if job.paper_settings is not None:
        api.add_paper(scene, **job.paper_settings.to_dict())
    api.check_output(job.output)  # still writable now the scene is built
    api.check_geometry(scene)
    try:
        if not job.is_sequence:
            return api.render(job.output, scene=scene, samples=job.samples)
        return render_sequence(job, scene)
    finally:
        paper.remove_handler()


def render_sequence(job: RenderJob, scene) -> Path:
    if job.turntable:
        first, last = scene.frame_start, scene.frame_start + job.turntable - 1
    else:
        first, last = job.frames
    count = last - first + 1
    start = time.perf_counter()
    paths = []
    for i, frame in enumerate(range(first, last + 1), 1):
        began = time.perf_counter()
        scene.frame_set(frame)
        try:
            paths.append(api.render(frame_path(job.output, frame), scene=scene, samples=job.samples))
        except (CharcoalError, RuntimeError, OSError) as error:
            done = f"frames {first}-{frame - 1} are written" if frame > first else "no frame was written"
            raise CharcoalError(f"frame {frame} ({i} of {count}) failed: {(str(error).strip().splitlines() or [type(error).__name__])[-1]}; "
                                f"{done}, none for {frame}") from None
        spent = time.perf_counter() - began
        average = (time.perf_counter() - start) / i
        print(f"charcoal: frame {i} of {count} (#{frame}) in {spent:.2f} s, {average:.2f} s/frame, "
              f"{average * (count - i):.0f} s left", flush=True)
    total = time.perf_counter() - start
    print(f"charcoal: rendered {count} frame(s) {first}-{last} in {total:.1f} s ({total / count:.2f} s/frame) "
          f"to {paths[0].parent}")
    return paths[0]
