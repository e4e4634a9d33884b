"""The scripting API, for `blender -b --python` scripts and bpy-module users.

    from charcoal.charcoal_addon import api          # bl_ext.<repo>.charcoal.charcoal_addon
    mat = api.apply(bpy.context.selected_objects, preset="smudged", gamma=3.0)
    api.configure(mat, smudge=0.5, stage="enhanced")
    api.render("/tmp/drawing.png", resolution=(512, 512), samples=4)

Every function validates its input first and raises CharcoalError (a ValueError with a
one-line message) before anything in the file is modified.
"""

from __future__ import annotations

from pathlib import Path

import bpy

from ..node_groups import PRESETS, CharcoalSettings
from ..node_groups.paper_compositor import PaperSettings
from .engine import backdrop, camera, colour, compat, form, grain_turn, ground as charcoal_ground, material as charcoal_material, originals, output, paper as charcoal_paper
from .engine.messages import CharcoalError, info, warn

__all__ = ["usable_name", "CharcoalSettings", "PaperSettings", "add_paper", "remove_paper", "add_ground", "remove_ground", "paper_settings", "apply", "apply_each", "remove", "remove_all", "has_charcoal", "configure", "settings_of", "is_charcoal", "render", "check_output", "check_geometry", "CharcoalError", "PRESETS"]

DEFAULT_NAME = "Charcoal"


def _scene(scene):
    if scene is None:
        return bpy.context.scene
    if not isinstance(scene, bpy.types.Scene):
        raise CharcoalError(f"scene must be a Blender scene, got {scene!r}")
    return scene


def _settings(settings=None, preset=None, changes=None) -> CharcoalSettings:
    if settings is not None and preset is not None:
        raise CharcoalError("give settings or preset, not both")
    if preset is not None:
        if not isinstance(preset, str) or preset not in PRESETS:
            raise CharcoalError(f"preset must be one of {', '.join(PRESETS)}; got {preset!r}")
        settings = PRESETS[preset]
    try:
        if isinstance(settings, dict):
            settings = CharcoalSettings.from_dict(settings)
        settings = settings or CharcoalSettings()
        if not isinstance(settings, CharcoalSettings):
            raise CharcoalError(f"settings must be CharcoalSettings or a dict, got {type(settings).__name__}")
        return settings.updated(**(changes or {})).with_pinned_texture()
    except CharcoalError:
        raise
    except ValueError as error:
        raise CharcoalError(str(error)) from None


def _objects(objects) -> list:
    """One object, a list of them, or None (the selected ones), as a list; CharcoalError else."""
    if objects is None:
        objects = bpy.context.selected_objects
    if isinstance(objects, bpy.types.Object):
        return [objects]
    if isinstance(objects, (str, bytes)) or not hasattr(objects, "__iter__"):
        raise CharcoalError(f"objects must be Blender objects (one, or a list of them), got {objects!r}")
    objects = list(objects)
    for obj in objects:
        if not isinstance(obj, bpy.types.Object):
            raise CharcoalError(f"objects must be Blender objects, got {obj!r}")
    return objects


def _charcoal_material(material):
    """`material` if it is a Charcoal material; CharcoalError naming it else."""
    if not isinstance(material, bpy.types.Material) or not charcoal_material.is_charcoal(material):
        raise CharcoalError(f"{getattr(material, 'name', material)!r} is not a Charcoal material")
    return material


def _meshes(objects) -> list:
    meshes = []
    for obj in _objects(objects):
        if obj.type != "MESH":
            info(f"skipped {obj.name!r}: a {obj.type.lower()}, not a mesh")
        elif obj.data.library is not None:
            raise CharcoalError(f"mesh of {obj.name!r} is linked from a library: make it local first")
        else:
            meshes.append(obj)
    if not meshes:
        raise CharcoalError("no mesh objects to apply Charcoal to (select one or more meshes)")
    return meshes


def _resolve_grain_space(settings: CharcoalSettings, meshes, changes, scene) -> CharcoalSettings:
    if settings.grain_space == "uv":
        missing = [o.name for o in meshes if not o.data.uv_layers]
        if missing:
            warn(f"{', '.join(missing)} has no UV map: grain space falls back from 'uv' to 'object'")
            settings = settings.updated(grain_space="object")
    if settings.grain_space == "object" and not {"object_plane", "object_scale"} & set(changes):
        # A shared material has one plane, laid from the first object; the others turn into its
        # axes (grain_turn, after they are assigned).
        bpy.context.view_layer.update()  # scripts may have moved things since the last update
        try:
            plane, scale = camera.object_grain_plane(scene, meshes[0])
            zoom = camera.pixels_per_unit(scene, meshes[0].matrix_world.translation)
            settings = settings.updated(object_plane=plane, object_scale=scale, zoom_reference=zoom)
        except ValueError as error:  # a zero scale, a camera at the object: no size to give strokes
            raise CharcoalError(f"{meshes[0].name!r} cannot be sized from the camera ({error})") from None
    return settings


def _assign(obj, mat) -> None:
    if not obj.material_slots:
        obj.data.materials.append(mat)
        return
    for slot in obj.material_slots:
        if slot.material != mat:
            slot.material = mat


def _material_named(name: str):
    # Blender names hold at most 63 bytes (longer ones are cut, and would not be found again).
    if not isinstance(name, str) or not name.strip() or len(name.encode()) > 63:
        raise CharcoalError(f"material name must be text of 1 to 63 bytes, got {name!r}")
    mat = bpy.data.materials.get(name)
    if mat is not None and mat.library is not None:
        raise CharcoalError(f"material {name!r} is linked from {mat.library.filepath}: left untouched")
    if mat is not None and not charcoal_material.is_charcoal(mat):
        # The file's own material of that name: Charcoal's nodes would replace the user's.
        raise CharcoalError(f"material {name!r} is the file's own, not a Charcoal one: left untouched "
                            f"(give Charcoal another name)")
    return mat


def usable_name(name: str = DEFAULT_NAME) -> str:
    """`name`, or where the file's own material holds it, the first of "<name> 2", "<name> 3", ...
    that is free or Charcoal's (the panel's Apply uses it: a user's "Charcoal" stays theirs)."""
    for candidate in [name] + [f"{name} {n}" for n in range(2, 1000)]:
        existing = bpy.data.materials.get(candidate)
        if existing is None or (existing.library is None and charcoal_material.is_charcoal(existing)):
            return candidate
    raise CharcoalError(f"no free material name like {name!r}")


def apply(objects=None, settings=None, *, preset=None, name=DEFAULT_NAME, scene=None, **changes):
    """Give the mesh objects one shared Charcoal material and return it.

    settings: CharcoalSettings or dict; preset: a name in PRESETS; keyword changes override
    single settings (gamma=3.0, smudge=0.5, ...). Non-mesh objects are skipped with a message.
    Applying the same settings again changes nothing.
    """
    scene = _scene(scene)
    meshes = _meshes(objects)
    _material_named(name)  # a bad name fails before the framing is computed
    chosen = _resolve_grain_space(_settings(settings, preset, changes), meshes, changes, scene)
    charcoal_material.check(chosen)  # fail before creating anything
    mat = _material_named(name) or bpy.data.materials.new(name)
    charcoal_material.set_settings(mat, chosen, scene)
    originals.record_view(scene)  # the first apply's settings: remove() puts them back
    if originals.record_world(scene):  # the drawing on white paper, not on the scene's world
        backdrop.use_paper_world(scene)
    for obj in meshes:
        originals.record(obj)  # before the slots change; kept from the first apply on
        _assign(obj, mat)
        form.update(obj, chosen.simplify, chosen.simplify_iterations)
    if chosen.grain_space == "object":  # the plane was laid from the first object: each other one turns into it
        grain_turn.update(mat, meshes[0])
    message = colour.use_display_values(scene)
    if message:
        info(message)
    return mat


def apply_each(objects=None, settings=None, *, preset=None, name=DEFAULT_NAME, scene=None, **changes) -> list:
    """Like apply(), but one material per object ("<name>.<object>"), for per-object styles."""
    meshes = _meshes(objects)
    if not isinstance(name, str):
        raise CharcoalError(f"material name must be text of 1 to 63 bytes, got {name!r}")
    for obj in meshes:  # every name is checked before the first object changes
        _material_named(f"{name}.{obj.name}")
    return [apply([o], settings, preset=preset, name=f"{name}.{o.name}", scene=scene, **changes) for o in meshes]


def _take_off(obj) -> bool:
    if obj.type != "MESH" or obj.library is not None or obj.data.library is not None or charcoal_ground.is_ground(obj):
        return False  # not ours to restore (a ground goes with the scene's last figure)
    if not originals.restore(obj) and originals.uses_charcoal(obj):
        # Applied before originals were recorded (v0.1): nothing to go back to, so empty the slots.
        for slot in obj.material_slots:
            if charcoal_material.is_charcoal(slot.material):
                slot.material = None
        info(f"{obj.name!r}: no record of its materials from before Charcoal; its slots are left empty")
    form.remove(obj)
    grain_turn.remove(obj)
    return True


def _figures(scene) -> list:
    """The scene's objects drawn in charcoal (the ground is not a figure)."""
    return [o for o in scene.objects if originals.uses_charcoal(o) and not charcoal_ground.is_ground(o)]


def _finish_scene(scene) -> None:
    """The last charcoal object of `scene` gone: its view settings and world back, the paper and
    ground off."""
    if not _figures(scene):
        originals.restore_view(scene)
        originals.restore_world(scene)
        remove_paper(scene)
        charcoal_ground.remove(scene)


def remove(objects=None, *, scene=None) -> int:
    """Take Charcoal off the objects: each slot gets back the material it had before the first
    apply. When the scene has no charcoal object left its view transform, look, exposure and
    gamma come back and the paper comes off; Charcoal's materials, node groups and images that
    nothing uses are removed. Returns how many objects were restored."""
    scene = _scene(scene)
    objects = _objects(objects)
    count = sum(_take_off(obj) for obj in objects)
    # Every scene the objects are in (remove() names objects, not scenes), and the one given.
    scenes = [scene] + [s for o in objects for s in o.users_scene if s != scene]
    for each in dict.fromkeys(scenes):
        _finish_scene(each)
    originals.purge()
    return count


def has_charcoal(obj) -> bool:
    """True for an object that shows a Charcoal material or keeps a record of its originals."""
    return isinstance(obj, bpy.types.Object) and obj.type == "MESH" and not charcoal_ground.is_ground(obj) and (
        originals.uses_charcoal(obj) or originals.has_record(obj))


def remove_all() -> int:
    """remove() for every object and scene of the file: the file as it was before Charcoal."""
    charcoal_ground.remove()
    objects = [o for o in bpy.data.objects if o.type == "MESH" and (originals.has_record(o) or originals.uses_charcoal(o))]
    count = sum(_take_off(obj) for obj in objects)
    for scene in bpy.data.scenes:
        _finish_scene(scene)
    originals.purge()
    return count


def configure(material, scene=None, **changes) -> CharcoalSettings:
    """Change settings of a Charcoal material in place; returns the new settings."""
    _charcoal_material(material)
    scene = _scene(scene)
    try:
        settings = charcoal_material.read_settings(material).updated(**changes).with_pinned_texture()
    except ValueError as error:
        raise CharcoalError(str(error)) from None
    users = [o for o in scene.objects if o.type == "MESH" and any(s.material == material for s in o.material_slots)]
    if "grain_space" in changes and users:  # the same fallback and framing as apply()
        settings = _resolve_grain_space(settings, users, changes, scene)
    charcoal_material.set_settings(material, settings, scene)
    if {"simplify", "simplify_iterations"} & set(changes):
        for obj in users:
            form.update(obj, settings.simplify, settings.simplify_iterations)
    originals.purge(kinds=("images",))  # a texture swapped out is dropped, not left to pile up
    return settings


def add_paper(scene=None, **changes):
    """Put the paper on the scene's frame (the compositor), or change it; returns its settings.

    changes: strength (0..1), coarseness (pixels), light_angle (degrees), depth (0..1), tile,
    seed (which sheet; by default the file's own, from its name, so each drawing has its own
    sheet and the same file always gets the same one).
    """
    scene = _scene(scene)
    current = charcoal_paper.read_settings(scene) or PaperSettings()
    unknown = sorted(repr(k) for k in set(changes) - set(current.to_dict()))
    if unknown:  # named here, quoted: a name may hold anything
        raise CharcoalError(f"unknown paper setting(s) {', '.join(unknown)}; known: {', '.join(current.to_dict())}")
    try:
        settings = current.updated(**changes)
    except ValueError as error:
        raise CharcoalError(str(error)) from None
    if settings.seed is None:  # a new sheet: the file's own, kept from now on
        settings = settings.updated(seed=charcoal_paper.own_seed())
    originals.record_compositor(scene)  # remove_paper() takes away a compositor the paper brought
    charcoal_paper.add(scene, settings)
    return settings


def remove_paper(scene=None) -> bool:
    """Take the paper off; the compositor links are restored. False if there was none."""
    scene = _scene(scene)
    removed = charcoal_paper.remove(scene)
    if removed:
        originals.restore_compositor(scene)
        if not any(charcoal_paper.read_settings(s) for s in bpy.data.scenes):
            charcoal_paper.remove_handler()  # no paper left to refresh or draw lines on
            charcoal_paper.restore_viewports()
    return removed


def add_ground(objects=None, *, scene=None, material=None, contact=1.0, table_line=charcoal_ground.TABLE_LINE,
               table_tone=charcoal_ground.TABLE_TONE, wall=charcoal_ground.WALL, **changes):
    """A ground under the figures that shows only their cast and contact shadows, drawn with
    their material's strokes (nothing else of it is drawn); returns its material.

    objects: the figures (default: the scene's charcoal objects); material: whose style the
    shadows are drawn in (default: the first figure's charcoal material); contact: darkness of
    the contact shadow, 0 (none) to 1 (as dark as the cast shadow; half the light stays in each);
    table_line: how dark the table's back edge is drawn behind the figures, 0 (none) to 1;
    table_tone: how much the open table in the middle of the frame is hatched, 0 (bare paper) to 1;
    wall: how dark the wall behind the table's back edge is hatched, 0 (bare paper) to 1 (none
    when the camera looks straight down: no back edge);
    changes: material settings for the ground (any style setting). Adding again moves it under
    the figures as they stand now."""
    scene = _scene(scene)
    figures = [o for o in (_figures(scene) if objects is None else _meshes(objects)) if not charcoal_ground.is_ground(o)]
    if not figures:
        raise CharcoalError("add_ground needs figures: apply Charcoal to some mesh objects first")
    if material is None:
        material = next((s.material for o in figures for s in o.material_slots
                         if charcoal_material.is_charcoal(s.material)), None)
    else:
        _charcoal_material(material)
    base = charcoal_material.read_settings(material) if material is not None else CharcoalSettings()
    try:
        base = base.updated(**changes)
    except (TypeError, ValueError) as error:
        raise CharcoalError(str(error).splitlines()[0]) from None
    for name, value in (("contact", contact), ("table_line", table_line), ("table_tone", table_tone), ("wall", wall)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= value <= 1.0:
            raise CharcoalError(f"{name} must be a number in [0, 1], got {value!r}")
    if base.light == "shadow":
        raise CharcoalError("add_ground draws the shadows of figures lit by key, headlight, sun or scene")
    if changes.get("grain_mode", "strokes") != "strokes":
        raise CharcoalError("the ground is drawn with strokes (grain mode 'paper' leaves no open ground bare)")
    charcoal_material.check(base)
    charcoal_ground.check(scene, figures, base)
    existing = _material_named(charcoal_ground.GROUND_NAME)  # a linked one or the user's own is refused here, first
    ground, settings = charcoal_ground.add(scene, figures, base, float(contact), float(table_line), float(table_tone),
                                           float(wall))
    try:
        # The ground's own grain plane (strokes in the picture plane), as apply() lays a figure's.
        settings = _resolve_grain_space(settings, [ground], {}, scene)
    except CharcoalError:
        charcoal_ground.remove(scene)  # no half-made ground left behind
        raise
    mat = existing or bpy.data.materials.new(charcoal_ground.GROUND_NAME)
    charcoal_material.set_settings(mat, settings, scene)
    ground.data.materials.clear()
    ground.data.materials.append(mat)
    return mat


def remove_ground(scene=None) -> bool:
    """Take the ground (and the lamp made for its shadow) away. False if there was none."""
    removed = charcoal_ground.remove(_scene(scene))
    originals.purge()
    return removed


def paper_settings(scene=None):
    """The scene's PaperSettings, or None without paper."""
    return charcoal_paper.read_settings(_scene(scene))


def settings_of(material) -> CharcoalSettings:
    """The Charcoal material's settings as they stand now (keys and drivers included)."""
    return charcoal_material.read_settings(_charcoal_material(material))


def is_charcoal(material) -> bool:
    """True for a material that Charcoal made (any version)."""
    return isinstance(material, bpy.types.Material) and charcoal_material.is_charcoal(material)


MIN_SIDE, MAX_SIDE = 16, 16384  # pixels a side: the command line and render() agree


def check_resolution(resolution) -> tuple:
    """(width, height) as whole pixels, each side in [MIN_SIDE, MAX_SIDE]; CharcoalError else."""
    try:
        width, height = (int(v) for v in resolution)
    except (TypeError, ValueError):
        raise CharcoalError(f"resolution must be (width, height), got {resolution!r}") from None
    if not (MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE):
        raise CharcoalError(f"resolution must be between {MIN_SIDE} and {MAX_SIDE} pixels a side, "
                            f"got {width} x {height}")
    return width, height


def render(filepath, *, scene=None, resolution=None, samples=None, engine="EEVEE") -> Path:
    """Render the scene's camera view to a PNG at `filepath` with EEVEE (or 'CYCLES')."""
    scene = _scene(scene)
    # Everything is checked before the scene is touched.
    if scene.camera is None:
        raise CharcoalError(f"scene {scene.name!r} has no camera to render from")
    if engine not in ("EEVEE", "CYCLES"):
        raise CharcoalError(f"engine must be EEVEE or CYCLES, got {engine!r}")
    path = output.user_path(filepath).resolve()
    if path.suffix.lower() != ".png" or "#" in path.name:
        raise CharcoalError(f"render writes a .png without '#' in its name, got {path.name}")
    output.check_writable(path.parent, create=False)
    if resolution is not None:
        width, height = check_resolution(resolution)
    if samples is not None and (isinstance(samples, bool) or not isinstance(samples, int) or not 1 <= samples <= 4096):
        raise CharcoalError(f"samples must be a whole number in [1, 4096], got {samples!r}")
    check_geometry(scene)
    render_settings = scene.render
    render_settings.engine = compat.eevee_engine() if engine == "EEVEE" else "CYCLES"
    if resolution is not None:
        render_settings.resolution_x, render_settings.resolution_y = width, height
        render_settings.resolution_percentage = 100
    if samples is not None:
        if engine == "EEVEE":
            scene.eevee.taa_render_samples = int(samples)
        else:
            scene.cycles.samples = int(samples)
    render_settings.image_settings.file_format = "PNG"
    # Written under a temporary name and renamed when whole: a failed render leaves no file.
    partial = output.partial_path(path)
    try:
        _render_still(scene, partial)
        if not partial.is_file():
            raise CharcoalError(f"the render wrote no file {path.name}")
        output.finish(partial, path)
    finally:
        output.discard(partial)
    return path


def _render_still(scene, path: Path) -> None:
    # The scene's own output path comes back: left on the temporary name, the next F12 or
    # farm render of the file would write there.
    kept = (scene.render.filepath, scene.render.use_file_extension)
    scene.render.filepath = str(path)
    scene.render.use_file_extension = True  # the name already ends in .png: nothing is added
    try:
        bpy.ops.render.render(write_still=True, scene=scene.name)
    finally:
        scene.render.filepath, scene.render.use_file_extension = kept


def check_output(filepath, *, create=True) -> Path:
    """The resolved PNG path if a render can be written there (its folder made if `create`);
    CharcoalError else. For batch runs, before the first frame."""
    path = output.user_path(filepath).resolve()
    if path.suffix.lower() != ".png":
        raise CharcoalError(f"output must be a .png file, got {path.name}")
    output.check_writable(path.parent, create=create)
    return path


def check_geometry(scene=None) -> None:
    """CharcoalError naming the first mesh to render with non-finite vertex coordinates."""
    scene = _scene(scene)
    shown = [o for o in scene.objects if o.type == "MESH" and not o.hide_render]
    if scene == bpy.context.scene:  # the evaluated meshes: shape keys and modifiers applied
        depsgraph = bpy.context.evaluated_depsgraph_get()
        shown = [o.evaluated_get(depsgraph) for o in shown]
    output.check_finite(shown)
