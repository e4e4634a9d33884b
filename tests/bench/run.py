"""`make bench`: speed as ratios against baselines measured in the same run.

Prints a table and writes it as JSON. Never part of `make test`: timings are reported, not
asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

# The scanned models are not in the repository: they live beside it (../shared/models), or
# wherever CHARCOAL_MODELS points. Without them the bunny rows are skipped, saying so.
MODELS = Path(os.environ.get("CHARCOAL_MODELS", Path(__file__).resolve().parents[3] / "shared" / "models"))
BUNNY = MODELS / "stanford-bunny.obj"


def have_bunny(what: str) -> bool:
    """True if the bunny is there; else says which bench is skipped and where it looked."""
    if BUNNY.is_file():
        return True
    print(f"bench: skipping {what}: no {BUNNY.name} in {MODELS} (outside the repository; set CHARCOAL_MODELS)")
    return False


def best_of(fn, repeat: int = 7) -> float:
    """Best wall time in seconds over `repeat` calls (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def best_of_pair(baseline, subject, repeat: int = 15) -> tuple[float, float]:
    """Best times of two functions measured alternately, so drift hits both alike."""
    baseline(), subject()
    base, subj = [], []
    for _ in range(repeat):
        for fn, times in ((baseline, base), (subject, subj)):
            start = time.perf_counter()
            fn()
            times.append(time.perf_counter() - start)
    return min(base), min(subj)


def bench_textures() -> list[dict]:
    from charcoal.textures import Gamma, build_bank, cet

    size, density = 1024, 1.0
    n = int(density * size * size)
    # The floor: the 2N uniform numbers the CET draws, in the dtype it draws them (float32).
    # Interleaved with the CET so both see the same machine state (allocator, caches).
    floor, one = best_of_pair(
        lambda: np.random.default_rng(0).random((2, n), dtype=np.float32),
        lambda: cet(Gamma(2.5), density, size, size),
    )
    rows = [
        {"name": "cet 1024x1024 density 1.0", "seconds": one, "baseline": "2N uniforms (float32)",
         "baseline_seconds": floor, "ratio": one / floor, "aim": "<= 4"},
    ]

    def cold_bank():
        with tempfile.TemporaryDirectory() as folder:
            build_bank(folder)

    cold = best_of(cold_bank, repeat=3)
    with tempfile.TemporaryDirectory() as folder:
        build_bank(folder)
        warm = best_of(lambda: build_bank(folder), repeat=5)
    rows.append({"name": "bank, cold (15 textures + PNG + manifest)", "seconds": cold, "aim": "< 1 s"})
    rows.append({"name": "bank, reused (hash check only)", "seconds": warm, "baseline": "bank cold",
                 "baseline_seconds": cold, "ratio": warm / cold})
    return rows


# Material rows: charcoal and the Diffuse baseline rendered back to back this many times; the row
# is the median of the pairs' ratios. The fastest of three alternations each (until session 24)
# let one lucky baseline render set a whole row: the paper's lookup, a material no change touched,
# read 0.86 to 1.32 within one run while a 1M baseline ranged from 3.75 to 4.85 s.
PAIRS = 7


def _render_seconds(bpy, repeat=2) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        times.append(time.perf_counter() - start)
    return min(times)


def paired_ratios(baseline, subject, pairs: int = PAIRS) -> dict:
    """Each pair's subject / baseline seconds, measured back to back (the order alternating, so
    neither side always renders first after a switch): a drift in the machine's speed over the
    run hits both sides of a pair alike. The median ratio, the middle half's spread, and the
    medians of each side's seconds."""
    ratios, base, subj = [], [], []
    for i in range(pairs):
        if i % 2:
            s, b = subject(), baseline()
        else:
            b, s = baseline(), subject()
        base.append(b)
        subj.append(s)
        ratios.append(s / b)
    low, mid, high = np.percentile(ratios, [25, 50, 75])
    return {"ratio": float(mid), "spread": f"{low:.2f}-{high:.2f}", "seconds": float(np.median(subj)),
            "baseline_seconds": float(np.median(base))}


def _bench_scene(mesh: str):
    """A bench scene: the bunny (~69k triangles) or a 1M-triangle sphere, camera, sun."""
    import bpy

    from charcoal.charcoal_addon.engine import compat

    from charcoal.charcoal_addon.batch import scene_setup
    from charcoal.charcoal_addon.engine import backdrop

    scene = scene_setup.empty_scene()
    if mesh == "bunny":
        objects = scene_setup.import_mesh(str(BUNNY))
    elif mesh == "sphere1m":
        bpy.ops.mesh.primitive_uv_sphere_add(segments=1024, ring_count=512)
        objects = [bpy.context.active_object]
    else:  # the paper's teapot size: about 1.6k triangles
        bpy.ops.mesh.primitive_uv_sphere_add(segments=40, ring_count=21)
        objects = [bpy.context.active_object]
    for obj in objects:
        for poly in obj.data.polygons:
            poly.use_smooth = True
    scene.render.resolution_x, scene.render.resolution_y = 640, 480
    scene.render.engine = compat.eevee_engine()
    scene.eevee.taa_render_samples = 1
    backdrop.use_paper_world(scene)
    scene_setup.frame_camera(scene, objects)
    sun = scene_setup.add_sun(scene)
    triangles = sum(sum(len(p.vertices) - 2 for p in o.data.polygons) for o in objects)
    return scene, objects, sun, triangles


def _diffuse_material(bpy):
    from charcoal.charcoal_addon.engine import compat

    mat = bpy.data.materials.new("Plain Diffuse")
    compat.ensure_material_nodes(mat)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    out = nodes.new("ShaderNodeOutputMaterial")
    links.new(diffuse.outputs[0], out.inputs["Surface"])
    return mat


def bench_material(meshes=("small", "bunny", "sphere1m")) -> list[dict]:
    import bpy

    from charcoal.charcoal_addon import api

    rows = []
    for mesh in meshes:
        if mesh == "bunny" and not have_bunny("the bunny's material rows"):
            continue
        scene, objects, sun, triangles = _bench_scene(mesh)
        diffuse = _diffuse_material(bpy)

        def use(mat, objects=objects):
            for obj in objects:
                obj.data.materials.clear()
                obj.data.materials.append(mat)

        def timed(mat):
            """One render of the objects in `mat` (switched to it first, as the other side is)."""
            def render():
                use(mat)
                return _render_seconds(bpy, repeat=1)
            return render

        use(diffuse)
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        diffuse_first = time.perf_counter() - start
        for light, mode in (("key", "strokes"), ("headlight", "strokes"), ("sun", "strokes"), ("scene", "strokes"),
                            ("sun", "paper")):
            charcoal = api.apply(objects, light=light, sun=sun.name, grain_mode=mode, simplify="off",
                                 name=f"Charcoal {light} {mode}")
            start = time.perf_counter()
            bpy.ops.render.render(write_still=False)
            first = time.perf_counter() - start
            aim = "<= 1.15" if light == "scene" else "<= 1.1"
            measured = paired_ratios(timed(diffuse), timed(charcoal))
            steady = measured["seconds"]
            rows.append({"name": f"{mesh} {triangles // 1000}k tris, {mode} {light}", "baseline": "Diffuse BSDF",
                         **measured, "aim": aim})
            if light == "headlight" and mode == "strokes":
                rows.append({"name": f"{mesh} first render (shader compile)", "seconds": first,
                             "baseline": "Diffuse first render", "baseline_seconds": diffuse_first,
                             "ratio": first / diffuse_first})
                api.configure(charcoal, gamma=3.3)
                start = time.perf_counter()
                bpy.ops.render.render(write_still=False)
                changed = time.perf_counter() - start
                rows.append({"name": f"{mesh} re-render after a gamma change", "seconds": changed,
                             "baseline": "steady re-render", "baseline_seconds": steady,
                             "ratio": changed / steady, "aim": "<= 1.2"})
    return rows


def bench_simplify() -> list[dict]:
    """The Charcoal Form modifier's cost: once per mesh change (its evaluation) with the flat
    faces alone and with simplify's blurred normal, each against the same mesh change without
    the modifier; and a steady render with simplify, against one with the flat faces alone."""
    import bpy

    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import form

    if not have_bunny("the simplify rows"):
        return []
    scene, objects, sun, triangles = _bench_scene("bunny")
    mat = api.apply(objects, light="sun", sun=sun.name, simplify="off")

    def evaluate():
        for obj in objects:
            obj.data.update()  # a mesh change: the modifier runs again
        bpy.context.evaluated_depsgraph_get().update()

    flat_only = best_of(evaluate, repeat=5)
    bpy.ops.render.render(write_still=False)  # warm: the first render after a change uploads the mesh
    steady_plain = _render_seconds(bpy, repeat=3)
    for obj in objects:
        form.remove(obj)
    bare = best_of(evaluate, repeat=5)
    api.configure(mat, simplify="on")
    smoothed = best_of(evaluate, repeat=5)
    bpy.ops.render.render(write_still=False)
    steady_smoothed = _render_seconds(bpy, repeat=3)
    mesh = f"bunny {triangles // 1000}k tris"
    return [{"name": f"flat faces: mesh change, {mesh}", "seconds": flat_only,
             "baseline": "the same mesh change without the modifier", "baseline_seconds": bare,
             "ratio": flat_only / bare},
            {"name": f"simplify (and flat faces): mesh change, {mesh}", "seconds": smoothed,
             "baseline": "the same mesh change without the modifier", "baseline_seconds": bare,
             "ratio": smoothed / bare},
            {"name": "simplify: steady render (no mesh change)", "seconds": steady_smoothed,
             "baseline": "render with the flat faces alone", "baseline_seconds": steady_plain,
             "ratio": steady_smoothed / steady_plain, "aim": "~1 (cached per mesh change)"}]


def bench_coherence(size=192) -> list[dict]:
    """Share of the model's pixels changing by more than 0.25 when the Sun turns by 2 degrees."""
    import math

    import bpy

    from charcoal.charcoal_addon import api

    scene, objects, sun, _ = _bench_scene("small")
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.filepath = str(Path(tempfile.mkdtemp(prefix="charcoal-coherence-")) / "frame.png")
    rows = []
    for mode in ("strokes", "paper"):
        mat = api.apply(objects, preset="lightly_shaded", light="sun", sun=sun.name, grain_mode=mode,
                        name=f"Coherence {mode}")
        frames = []
        for turn in (0.0, 2.0):
            sun.rotation_euler = (0.698 + math.radians(turn), -0.611, 0.349)
            bpy.ops.render.render(write_still=True)
            frames.append(_read_png(scene.render.filepath)[..., :3].mean(axis=2))
        api.configure(mat, stage="shade")
        bpy.ops.render.render(write_still=True)
        inside = _read_png(scene.render.filepath)[..., :3].mean(axis=2) > 0.01
        api.configure(mat, stage="final")
        changed = float((np.abs(frames[1] - frames[0])[inside] > 0.25).mean())
        rows.append({"name": f"coherence, sun turned 2 deg, {mode}", "seconds": 0.0, "value": changed,
                     "aim": "<= 0.05" if mode == "strokes" else "(the paper's lookup)"})
    return rows


def bench_paper(repeat=5) -> list[dict]:
    """Compositing the sheet at 1920 x 1080 against the same render without it (no paper, no
    passes), measured alternately so drift hits both; the passes the sheet registers count."""
    import bpy

    from charcoal.charcoal_addon import api

    scene, objects, sun, _ = _bench_scene("small")
    scene.render.resolution_x, scene.render.resolution_y = 1920, 1080
    api.apply(objects, light="sun", sun=sun.name)
    view_layer = scene.view_layers[0]

    def without():
        api.remove_paper(scene)
        while len(view_layer.aovs):
            view_layer.aovs.remove(view_layer.aovs[0])

    times = {"alone": [], "paper": [], "clean": [], "edges": []}  # clean: the default, without the hand's marks
    for round_ in range(repeat + 1):  # the first round builds the shaders: not counted
        for state in times:
            if state == "alone":
                without()
            else:
                api.add_paper(scene, edges=state != "paper", handling=0.0 if state == "clean" else 1.0)
            start = time.perf_counter()
            bpy.ops.render.render(write_still=False)
            if round_:
                times[state].append(time.perf_counter() - start)
    alone, paper, clean, edges = (min(times[k]) for k in ("alone", "paper", "clean", "edges"))
    return [{"name": "render + sheet (no edges), 1920x1080", "seconds": paper, "baseline": "render alone",
             "baseline_seconds": alone, "ratio": paper / alone, "extra_seconds": paper - alone},
            {"name": "render + sheet + edges (default), 1920x1080", "seconds": edges, "baseline": "render alone",
             "baseline_seconds": alone, "ratio": edges / alone, "aim": "<= 1.25"},
            {"name": "the hand's marks (default), 1920x1080", "seconds": edges, "baseline": "the same sheet without them",
             "baseline_seconds": clean, "ratio": edges / clean}]


def bench_construction(repeat=5) -> list[dict]:
    """The construction lines: redrawing them after a camera move (project the figures' hull
    samples, draw the lines, upload the frame-sized image), on the bunny at 1920 x 1080, against
    a steady render of the same frame; the first draw samples the mesh's hull (once per mesh
    change). And the sheet's compositing with the lines against the sheet without them."""
    import bpy

    from charcoal.charcoal_addon import api
    from charcoal.charcoal_addon.engine import construction, paper

    if not have_bunny("the construction rows"):
        return []
    scene, objects, sun, triangles = _bench_scene("bunny")
    scene.render.resolution_x, scene.render.resolution_y = 1920, 1080
    api.apply(objects, light="sun", sun=sun.name)
    construction._hulls.clear()
    start = time.perf_counter()
    api.add_paper(scene)  # draws them: the hull sample is taken here
    first = time.perf_counter() - start
    settings, node = paper.read_settings(scene), paper.paper_node(scene)

    def redraw():  # what a camera move costs (the handler's state check would let it through)
        assert construction.draw(scene, settings, node, force=True)

    redrawn = best_of(redraw, repeat=repeat)
    times = {"with": [], "without": []}
    for round_ in range(3):
        for state in times:
            api.add_paper(scene, construction=0.35 if state == "with" else 0.0)
            start = time.perf_counter()
            bpy.ops.render.render(write_still=False)
            if round_:
                times[state].append(time.perf_counter() - start)
    with_lines, without = min(times["with"]), min(times["without"])
    mesh = f"bunny {triangles // 1000}k tris"
    return [{"name": f"construction lines: redraw after a camera move, {mesh}, 1920x1080", "seconds": redrawn,
             "baseline": "render + sheet, no lines", "baseline_seconds": without, "ratio": redrawn / without},
            {"name": f"construction lines: first draw (hull sample), {mesh}", "seconds": first,
             "aim": "once per mesh change"},
            {"name": "render + sheet + lines, 1920x1080", "seconds": with_lines, "baseline": "render + sheet, no lines",
             "baseline_seconds": without, "ratio": with_lines / without}]


def _read_png(path) -> np.ndarray:
    import bpy

    image = bpy.data.images.load(str(path), check_existing=False)
    w, h = image.size
    pixels = np.empty(w * h * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return pixels.reshape(h, w, 4)[::-1]  # row 0 at the top


def _vector_pass(bpy, scene, path) -> np.ndarray:
    """Blender's vector pass of the current frame (pixels; x right, y up): routed to the
    compositor output for one render, saved as a float EXR and read back."""
    from charcoal.charcoal_addon.engine import compat

    tree = compat.compositor_tree(scene)
    output = compat.compositor_output(tree)
    layers = next(n for n in tree.nodes if n.bl_idname == "CompositorNodeRLayers")
    old = output.inputs["Image"].links[0].from_socket if output.inputs["Image"].is_linked else None
    settings = scene.render.image_settings
    fmt, depth = settings.file_format, settings.color_depth
    scene.view_layers[0].use_pass_vector = True
    tree.links.new(layers.outputs["Vector"], output.inputs["Image"])
    settings.file_format, settings.color_depth = "OPEN_EXR", "32"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)
    settings.file_format, settings.color_depth = fmt, depth
    if old is not None:
        tree.links.new(old, output.inputs["Image"])
    return _read_png(path)


def _grow(mask, pixels=2):
    """The mask dilated by `pixels` (edge pixels are anti-aliased differently per render)."""
    out = mask.copy()
    for _ in range(pixels):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


def _blur(image, sigma=2.0):
    from charcoal.textures.filters import gaussian_blur

    return gaussian_blur(image.astype(np.float32), sigma, wrap_rows=False, wrap_cols=False)


def _warp_back(previous, vectors):
    """previous(x + v(x)) by bilinear sampling: frame t seen from frame t+1's pixels."""
    h, w = previous.shape
    rows, cols = np.mgrid[0:h, 0:w].astype(np.float64)
    r = np.clip(rows - vectors[..., 1], 0, h - 1.001)  # vector y points up, rows down
    c = np.clip(cols + vectors[..., 0], 0, w - 1.001)
    r0, c0 = r.astype(int), c.astype(int)
    fr, fc = r - r0, c - c0
    top = previous[r0, c0] * (1 - fc) + previous[r0, c0 + 1] * fc
    bottom = previous[r0 + 1, c0] * (1 - fc) + previous[r0 + 1, c0 + 1] * fc
    return top * (1 - fr) + bottom * fr


def bench_temporal(frames_per_turn=72, frames=6, size=192) -> list[dict]:
    """A bunny turntable in object-space and screen-space grain: frame-to-frame change, and the
    error after warping the previous frame along Blender's vector pass (low = the grain moves
    with the surface); the paper on the frame must not change at all.

    With the sun turning with the model the shade is fixed on the surface, which isolates where
    the grain is anchored; with a fixed sun the shade, and so the CET row, changes too."""
    if not have_bunny("temporal coherence"):
        return []
    import tempfile

    import bpy

    from charcoal.charcoal_addon import api

    from charcoal.charcoal_addon.batch import scene_setup
    from charcoal.charcoal_addon.engine import backdrop
    from charcoal.charcoal_addon.batch.render_job import add_turntable

    rows = []
    folder = Path(tempfile.mkdtemp(prefix="charcoal-temporal-"))
    for light in ("turning", "fixed"):
        for space in ("object", "screen"):
            scene = scene_setup.empty_scene()
            objects = scene_setup.import_mesh(str(BUNNY))
            scene_setup.weld_and_smooth(objects)
            scene.render.resolution_x = scene.render.resolution_y = size
            backdrop.use_paper_world(scene)
            scene_setup.frame_camera(scene, objects)
            sun = scene_setup.add_sun(scene)
            api.apply(objects, preset="lightly_shaded", light="sun", sun=sun.name, grain_space=space)
            pivot = add_turntable(scene, objects, frames_per_turn)
            if light == "turning":
                bpy.context.view_layer.update()
                world = sun.matrix_world.copy()
                sun.parent = pivot
                sun.matrix_parent_inverse = pivot.matrix_world.inverted()
                sun.matrix_world = world
            api.add_paper(scene)
            images, vectors, plain = [], [], []
            for frame in range(1, frames + 1):
                scene.frame_set(frame)
                name = f"{light}_{space}_{frame}"
                images.append(_read_png(api.render(folder / f"{name}.png", scene=scene, samples=4))[..., 0])
                vectors.append(_vector_pass(bpy, scene, folder / f"{name}.exr"))
            api.remove_paper(scene)  # without paper the white background marks what is model
            for frame in range(1, frames + 1):
                scene.frame_set(frame)
                plain.append(_read_png(api.render(folder / f"plain_{frame}.png", scene=scene, samples=1))[..., 0])
            raw, blurred, warped, paper_change = [], [], [], []
            for t in range(frames - 1):
                a, b = images[t], images[t + 1]
                drawn = [plain[t] < 0.999, plain[t + 1] < 0.999]
                model = ~_grow(~drawn[0]) & ~_grow(~drawn[1])  # inside the model in both frames
                paper = ~_grow(drawn[0]) & ~_grow(drawn[1])  # clear of it in both
                raw.append(np.abs(b - a)[model].mean())
                blurred.append(np.abs(_blur(b) - _blur(a))[model].mean())
                warped.append(np.abs(b - _warp_back(a, vectors[t + 1]))[model].mean())
                paper_change.append(np.abs(b - a)[paper].max())
            rows.append({"name": f"turntable, {light} sun, {space}-space grain", "seconds": 0.0,
                         "value": float(np.mean(raw)), "blurred": float(np.mean(blurred)),
                         "warp_error": float(np.mean(warped)), "paper_max_change": float(np.max(paper_change)),
                         "degrees_per_frame": 360.0 / frames_per_turn})
    return rows


def print_table(rows: list[dict]) -> None:
    print(f"{'benchmark':48} {'seconds':>10} {'baseline s':>11} {'ratio':>7}  aim")
    for r in rows:
        base = f"{r['baseline_seconds']:.4f}" if "baseline_seconds" in r else ""
        ratio = f"{r['ratio']:.2f}" if "ratio" in r else (f"{r['value']:.3f}" if "value" in r else "")
        spread = f"  (middle half {r['spread']})" if "spread" in r else ""
        print(f"{r['name']:48} {r['seconds']:10.4f} {base:>11} {ratio:>7}  {r.get('aim', '')}{spread}")


def main(argv=None) -> int:
    # Keep Blender's user config out of $HOME (set before bpy is first imported).
    os.environ.setdefault("BLENDER_USER_RESOURCES", tempfile.mkdtemp(prefix="charcoal-bench-"))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="out/bench.json")
    kinds = ["textures", "material", "simplify", "coherence", "paper", "construction", "temporal"]
    parser.add_argument("--only", choices=kinds, action="append")
    args = parser.parse_args(argv)
    only = set(args.only or kinds)
    rows = bench_textures() if "textures" in only else []
    if "material" in only:
        rows += bench_material()
    if "simplify" in only:
        rows += bench_simplify()
    if "coherence" in only:
        rows += bench_coherence()
    if "paper" in only:
        rows += bench_paper()
    if "construction" in only:
        rows += bench_construction()
    temporal = bench_temporal() if "temporal" in only else []
    print_table(rows)
    for r in temporal:
        print(f"{r['name']:48} mean |I(t+1) - I(t)| {r['value']:.4f}, blurred {r['blurred']:.4f}, "
              f"after warping along the vector pass {r['warp_error']:.4f}; paper max change {r['paper_max_change']:.4f}")
    rows += temporal
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"machine": platform.platform(), "python": platform.python_version(),
                               "numpy": np.__version__, "results": rows}, indent=2))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
