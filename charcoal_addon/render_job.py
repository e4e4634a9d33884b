"""One `charcoal render` job: validated up front, then run in Blender."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..node_groups import PRESETS, CharcoalSettings
from .messages import CharcoalError

SETTING_OPTIONS = ("operator", "gamma", "levels", "density", "smudge", "light", "grain_space", "grain_scale",
                   "stroke_angle", "stage")


def parse_resolution(text: str) -> tuple:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise CharcoalError(f"resolution must look like 640x480, got {text!r}") from None
    if not (16 <= width <= 16384 and 16 <= height <= 16384):
        raise CharcoalError(f"resolution must be between 16 and 16384 pixels a side, got {text}")
    return width, height


@dataclass
class RenderJob:
    mesh: str | None
    output: Path
    preset: str | None = None
    changes: dict = field(default_factory=dict)
    resolution: tuple = (640, 480)
    samples: int = 8
    ortho: bool = False
    weld: bool = True
    light: str | None = None

    def __post_init__(self):
        if self.light is not None:
            self.changes = {**self.changes, "light": self.light}
        self.settings = self._settings()
        if self.mesh is not None and not Path(self.mesh).expanduser().is_file():
            raise CharcoalError(f"mesh file not found: {self.mesh}")
        self.output = Path(self.output).expanduser().resolve()
        if self.output.suffix.lower() != ".png":
            raise CharcoalError(f"output must be a .png file, got {self.output.name}")
        if not 1 <= int(self.samples) <= 4096:
            raise CharcoalError(f"samples must be in [1, 4096], got {self.samples}")

    def _settings(self) -> CharcoalSettings:
        base = PRESETS[self.preset] if self.preset else CharcoalSettings()
        try:
            return base.updated(**self.changes)
        except ValueError as error:
            raise CharcoalError(str(error)) from None

    @classmethod
    def from_args(cls, args) -> "RenderJob":
        changes = {k: getattr(args, k) for k in SETTING_OPTIONS if getattr(args, k, None) is not None}
        return cls(mesh=args.mesh, output=Path(args.output), preset=args.preset, changes=changes,
                   resolution=parse_resolution(args.resolution), samples=args.samples, ortho=args.ortho,
                   weld=args.weld)


def run_render_job(job: RenderJob) -> Path:
    """Build the scene, apply the material, render; returns the PNG written."""
    from . import api, scene_setup

    if job.mesh is None:
        scene, objects = scene_setup.default_scene()
    else:
        scene = scene_setup.empty_scene()
        objects = scene_setup.import_mesh(job.mesh)
        if job.weld:
            scene_setup.weld_and_smooth(objects)
    scene.render.resolution_x, scene.render.resolution_y = job.resolution
    scene.render.resolution_percentage = 100
    scene_setup.paper_world(scene)
    scene_setup.frame_camera(scene, objects, ortho=job.ortho)
    settings = job.settings
    if settings.light in ("sun", "scene") and not any(o.type == "LIGHT" for o in scene.objects):
        sun = scene_setup.add_sun(scene)
        if settings.light == "sun":
            settings = settings.updated(sun=sun.name)
    elif settings.light == "sun" and not settings.sun:
        settings = settings.updated(sun=next(o.name for o in scene.objects if o.type == "LIGHT"))
    job.output.parent.mkdir(parents=True, exist_ok=True)
    api.apply(objects, settings)
    return api.render(job.output, scene=scene, samples=job.samples)
