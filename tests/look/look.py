"""Judging the look: fresh still lifes, a round of drawings, and what a viewer is shown.

The look is judged by viewers who are not told what they see (../shared/notes/LOOK.md). Every
round needs the same things: scenes that are in no test and no gallery, the drawings rendered
the way a user renders them, neutral names, and for a comparison the two sides balanced. This
script makes them, so rounds of different sessions can be compared (same scenes, same sheets):

    .venv/bin/python tests/look/look.py scenes OUT/scenes          # eight still lifes (.blend)
    .venv/bin/python tests/look/look.py round OUT/scenes OUT/base  # one drawing per scene
    .venv/bin/python tests/look/look.py round OUT/scenes OUT/new --extra "--wall 1"
    .venv/bin/python tests/look/look.py viewer OUT/base OUT/shown  # img_a.png .. and key.txt
    .venv/bin/python tests/look/look.py pairs OUT/base OUT/new OUT/pairs
    .venv/bin/python tests/look/look.py split OUT/base OUT/new OUT/split

`pairs` writes two folders (`a`, and `b` with every pair's order swapped), one for each of two
viewers, with as many pairs showing the first round as picture 1 as picture 2; `split` writes
two folders of single drawings, the first viewer seeing half the scenes from the first round
and half from the second, the other viewer the rest (a first-impression comparison). Each folder
has its key beside it, never in it. What to ask is in PROMPTS.md.

Scenes are built from Blender primitives: turned forms from smooth profiles, lumpy fruit and
stones, eggs in a bowl; the cameras differ in height and angle. Each scene has the style it is
drawn in and its own sheet (paper seed), so a round shows every style.
"""

from __future__ import annotations

import argparse
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

# (scene, style, paper seed): every style, two of the commonest.
ROUND = (("onions", "lightly_shaded", 801), ("pitcher", "smudged", 802), ("loaf", "light_sketch", 803),
         ("gourd", "toon", 804), ("kettle", "chalk", 805), ("eggs", "smudged", 806),
         ("bottles", "lightly_shaded", 807), ("pebbles", "light_sketch", 808))
CHARCOAL = Path(sys.executable).with_name("charcoal")  # the venv's command, beside its python


# Scenes (bpy) ---------------------------------------------------------------------------------

def _smooth_profile(points, per: int = 6):
    """A Catmull-Rom curve through (radius, height) points: a turned form without facets."""
    padded = [points[0], *points, points[-1]]
    out = []
    for i in range(1, len(padded) - 2):
        p0, p1, p2, p3 = padded[i - 1:i + 3]
        for k in range(per):
            t = k / per
            out.append(tuple(0.5 * (2 * p1[j] + (p2[j] - p0[j]) * t + (2 * p0[j] - 5 * p1[j] + 4 * p2[j] - p3[j]) * t * t
                                    + (3 * p1[j] - p0[j] - 3 * p2[j] + p3[j]) * t ** 3) for j in range(2)))
    out.append(points[-1])
    return [(max(r, 0.005), z) for r, z in out]


def _turned(bpy, name, profile, location, segments=64):
    import bmesh

    mesh, bm = bpy.data.meshes.new(name), bmesh.new()
    rings = [[bm.verts.new((r * math.cos(2 * math.pi * i / segments), r * math.sin(2 * math.pi * i / segments), z))
              for i in range(segments)] for r, z in _smooth_profile(profile)]
    for low, high in zip(rings, rings[1:]):
        for i in range(segments):
            bm.faces.new((low[i], low[(i + 1) % segments], high[(i + 1) % segments], high[i]))
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.collection.objects.link(obj)
    obj.location = location
    _smooth(obj)
    return obj


def _smooth(obj):
    for polygon in obj.data.polygons:
        polygon.use_smooth = True


def _round(bpy, name, location, radius, scale=(1.0, 1.0, 1.0), lumps=0.0):
    """A UV sphere scaled to `scale`, its surface pushed about by a cloud noise (lumps, in units)."""
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=radius, location=location)
    obj = bpy.context.object
    obj.name, obj.scale = name, scale
    bpy.ops.object.transform_apply(scale=True)
    if lumps:
        texture = bpy.data.textures.new(f"{name} lumps", "CLOUDS")
        texture.noise_scale = radius * 0.8
        modifier = obj.modifiers.new("lumps", "DISPLACE")
        modifier.texture, modifier.strength, modifier.texture_coords = texture, lumps, "GLOBAL"
        bpy.ops.object.modifier_apply(modifier=modifier.name)
    _smooth(obj)
    return obj


def _camera(bpy, location, target, lens=50.0):
    from mathutils import Vector

    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    bpy.context.collection.objects.link(camera)
    camera.location, camera.data.lens = location, lens
    camera.rotation_euler = (Vector(target) - Vector(location)).to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.camera = camera


def _onions(bpy):
    _round(bpy, "onion", (0, 0, 0.45), 0.5, (1, 1, 0.85), lumps=0.05)
    _round(bpy, "shallot", (0.85, 0.35, 0.32), 0.36, (1, 1, 0.9), lumps=0.04)
    _round(bpy, "garlic", (-0.7, 0.5, 0.28), 0.3, (1.2, 0.9, 0.9), lumps=0.03)
    _camera(bpy, (1.2, -4.2, 2.0), (0.1, 0.2, 0.35), 55)


def _pitcher(bpy):
    # Its lip turns over and down inside, so the mouth shows an opening (a profile that stopped at
    # the rim showed the inside's back faces as a flat lid: "the vase mouth has no opening").
    _turned(bpy, "pitcher", [(0.01, 0), (0.45, 0.0), (0.55, 0.3), (0.6, 0.7), (0.48, 1.1), (0.35, 1.35), (0.42, 1.55),
                             (0.40, 1.58), (0.37, 1.56), (0.31, 1.38), (0.4, 1.0), (0.02, 0.9)], (0, 0, 0))
    _round(bpy, "lemon", (0.9, -0.3, 0.25), 0.25, lumps=0.02)
    _camera(bpy, (-2.0, -4.0, 2.4), (0.2, 0, 0.7))  # high enough to see into the mouth


def _loaf(bpy):
    _round(bpy, "loaf", (0, 0, 0.3), 0.6, (1.6, 0.9, 0.55), lumps=0.08)
    _round(bpy, "apple", (1.25, -0.5, 0.27), 0.27, (1, 1, 0.92), lumps=0.03)
    _camera(bpy, (3.0, -3.2, 2.6), (0.2, 0, 0.2))


def _gourd(bpy):
    _turned(bpy, "gourd", [(0.01, 0), (0.35, 0.02), (0.55, 0.25), (0.5, 0.5), (0.3, 0.7), (0.22, 0.95), (0.25, 1.2),
                           (0.18, 1.4), (0.02, 1.45)], (0, 0, 0))
    _round(bpy, "plum", (-0.9, 0.2, 0.3), 0.32, (1, 1, 0.9), lumps=0.04)
    _camera(bpy, (0.5, -3.8, 1.0), (-0.2, 0, 0.6), 45)


def _kettle(bpy):
    _turned(bpy, "kettle", [(0.01, 0), (0.6, 0.0), (0.72, 0.25), (0.7, 0.5), (0.5, 0.75), (0.25, 0.85), (0.12, 0.95),
                            (0.02, 1.0)], (0, 0, 0))
    # The handle an arch over the lid, its ends in the shoulders (a ring round the narrow neck
    # floated beside it: "the handle floats").
    bpy.ops.mesh.primitive_torus_add(major_radius=0.36, minor_radius=0.04, location=(0, 0, 0.74),
                                     rotation=(math.radians(90), 0, 0))
    _smooth(bpy.context.object)
    _camera(bpy, (2.8, -3.4, 2.2), (0, 0, 0.5))


def _eggs(bpy):
    for i, (x, y, s) in enumerate(((-0.05, -0.05, 1.0), (0.5, 0.4, 0.9), (-0.5, 0.45, 0.95))):
        _round(bpy, f"egg {i}", (x, y, 0.3 * s), 0.3 * s, (1, 1.35, 1)).rotation_euler = (math.radians(80), 0, i * 0.9)
    _turned(bpy, "bowl", [(0.02, 0.0), (0.5, 0.0), (1.0, 0.15), (1.15, 0.4), (1.12, 0.42), (0.95, 0.18), (0.48, 0.05),
                          (0.02, 0.05)], (0.05, 0, -0.02))
    _camera(bpy, (-1.5, -3.6, 3.0), (0, 0, 0.2))


def _bottles(bpy):
    _turned(bpy, "bottle", [(0.01, 0), (0.3, 0.0), (0.32, 0.9), (0.2, 1.15), (0.1, 1.3), (0.1, 1.6), (0.12, 1.65),
                            (0.02, 1.66)], (-0.3, 0.3, 0))
    _turned(bpy, "jar", [(0.01, 0), (0.4, 0.0), (0.42, 0.5), (0.36, 0.6), (0.37, 0.68), (0.02, 0.7)], (0.5, -0.2, 0))
    _camera(bpy, (0.6, -4.5, 1.4), (0.1, 0, 0.6))


def _pebbles(bpy):
    rng = random.Random(3)
    for i in range(5):
        r = rng.uniform(0.2, 0.42)
        location = (rng.uniform(-1, 1), rng.uniform(-0.6, 0.8), r * 0.45)
        _round(bpy, f"pebble {i}", location, r, (rng.uniform(1, 1.6), 1, 0.5), lumps=0.05)
    _camera(bpy, (-2.4, -3.0, 2.8), (0, 0.1, 0))


SCENES = {"onions": _onions, "pitcher": _pitcher, "loaf": _loaf, "gourd": _gourd, "kettle": _kettle,
          "eggs": _eggs, "bottles": _bottles, "pebbles": _pebbles}


def build_scenes(out: Path) -> None:
    os.environ.setdefault("BLENDER_USER_RESOURCES", tempfile.mkdtemp(prefix="charcoal-look-"))
    import bpy

    out.mkdir(parents=True, exist_ok=True)
    for name, build in SCENES.items():
        bpy.ops.wm.read_factory_settings(use_empty=True)
        bpy.context.scene.render.resolution_x, bpy.context.scene.render.resolution_y = 640, 480
        build(bpy)
        bpy.ops.wm.save_as_mainfile(filepath=str(out / f"{name}.blend"))
        print(f"look: {out / name}.blend")


# Rounds, and what a viewer is shown ----------------------------------------------------------------

def render_round(scenes: Path, out: Path, extra: str) -> None:
    """Each scene in its style, as a user renders it (defaults but the style and sheet)."""
    _check(scenes, ".blend", "scenes")
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, BLENDER_USER_RESOURCES=str(out / ".resources"))
    for name, style, seed in ROUND:
        subprocess.run([str(CHARCOAL), "render", "--blend", str(scenes / f"{name}.blend"), "--ground", "--preset", style,
                        "--paper-seed", str(seed), "-o", str(out / f"{name}.png"), *extra.split()], env=env, check=True)
    shutil.rmtree(out / ".resources", ignore_errors=True)


def _check(folder: Path, suffix: str, made_by: str) -> Path:
    """`folder`, if it holds every scene's file; else one line and exit."""
    missing = [name for name, _, _ in ROUND if not (folder / f"{name}{suffix}").is_file()]
    if missing:
        raise SystemExit(f"look: {folder} has no {missing[0]}{suffix} (make it with `look.py {made_by}`)")
    return folder


def _fresh(folder: Path) -> Path:
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    return folder


def _letters(n: int):
    return [f"img_{chr(ord('a') + i)}.png" for i in range(n)]


def show(drawings: Path, out: Path, seed: str = "look") -> None:
    """The round under neutral names in a shuffled order; the key beside the folder."""
    _check(drawings, ".png", "round")
    names = [name for name, _, _ in ROUND]
    random.Random(seed).shuffle(names)
    folder = _fresh(out)
    with open(f"{out}.key.txt", "w") as key:
        for shown, name in zip(_letters(len(names)), names):
            shutil.copy(drawings / f"{name}.png", folder / shown)
            key.write(f"{shown} {name}\n")


def pairs(first: Path, second: Path, out: Path) -> None:
    """Pairs (first and second round of each scene), half with the first shown as picture 1;
    folder b has every pair swapped, for a second viewer.

    Each picture is its own file (pair_3_1.png, pair_3_2.png), not one side-by-side image: in
    side-by-sides four viewers of session 18 called the right half "softer, slightly blurred" in
    every pair, two identical drawings included, and picked the left in 31 of 32 pairs whichever
    drawing was there (most likely they see a wide image's right half at less detail)."""
    for drawings in (first, second):
        _check(drawings, ".png", "round")
    names = [name for name, _, _ in ROUND]
    rng = random.Random(f"{first}{second}")
    rng.shuffle(names)
    first_shown_first = [i % 2 == 0 for i in range(len(names))]
    rng.shuffle(first_shown_first)
    for view, swap in (("a", False), ("b", True)):
        folder = _fresh(out / view)
        with open(out / f"{view}.key.txt", "w") as key:
            for i, (name, first_one) in enumerate(zip(names, first_shown_first), 1):
                first_one ^= swap
                for number, drawings in enumerate((first, second) if first_one else (second, first), 1):
                    shutil.copy(drawings / f"{name}.png", folder / f"pair_{i}_{number}.png")
                key.write(f"pair_{i} {name} 1={'first' if first_one else 'second'}\n")


def split(first: Path, second: Path, out: Path) -> None:
    """Two viewers' folders of single drawings: the first sees half the scenes from the first
    round and the rest from the second; the other viewer the opposite."""
    for drawings in (first, second):
        _check(drawings, ".png", "round")
    names = [name for name, _, _ in ROUND]
    rng = random.Random(f"{first}{second}split")
    half = set(rng.sample(names, len(names) // 2))
    for view in ("a", "b"):
        order = names[:]
        rng.shuffle(order)
        folder = _fresh(out / view)
        with open(out / f"{view}.key.txt", "w") as key:
            for shown, name in zip(_letters(len(order)), order):
                from_first = (name in half) == (view == "a")
                shutil.copy((first if from_first else second) / f"{name}.png", folder / shown)
                key.write(f"{shown} {name} {'first' if from_first else 'second'}\n")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="look.py", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("scenes").add_argument("out", type=Path)
    rounds = commands.add_parser("round")
    rounds.add_argument("scenes", type=Path)
    rounds.add_argument("out", type=Path)
    rounds.add_argument("--extra", default="", help="more `charcoal render` options, for every drawing")
    shown = commands.add_parser("viewer")
    shown.add_argument("drawings", type=Path)
    shown.add_argument("out", type=Path)
    for name in ("pairs", "split"):
        command = commands.add_parser(name)
        command.add_argument("first", type=Path)
        command.add_argument("second", type=Path)
        command.add_argument("out", type=Path)
    args = parser.parse_args(argv)
    if args.command == "scenes":
        build_scenes(args.out)
    elif args.command == "round":
        render_round(args.scenes, args.out, args.extra)
    elif args.command == "viewer":
        show(args.drawings, args.out)
    else:
        (pairs if args.command == "pairs" else split)(args.first, args.second, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
