"""`make bench`: speed as ratios against baselines measured in the same run.

Prints a table and writes it as JSON. Never part of `make test`: timings are reported, not
asserted.
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

MODELS = Path(__file__).resolve().parents[3] / "shared" / "models"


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


def _render_seconds(bpy, repeat=2) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        times.append(time.perf_counter() - start)
    return min(times)


def _bench_scene(mesh: str):
    """A bench scene: the bunny (~69k triangles) or a 1M-triangle sphere, camera, sun."""
    import bpy

    from charcoal.charcoal_addon import compat, scene_setup

    scene = scene_setup.empty_scene()
    if mesh == "bunny":
        objects = scene_setup.import_mesh(str(MODELS / "stanford-bunny.obj"))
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
    scene_setup.paper_world(scene)
    scene_setup.frame_camera(scene, objects)
    sun = scene_setup.add_sun(scene)
    triangles = sum(sum(len(p.vertices) - 2 for p in o.data.polygons) for o in objects)
    return scene, objects, sun, triangles


def _diffuse_material(bpy):
    from charcoal.charcoal_addon import compat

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
        scene, objects, sun, triangles = _bench_scene(mesh)
        diffuse = _diffuse_material(bpy)

        def use(mat, objects=objects):
            for obj in objects:
                obj.data.materials.clear()
                obj.data.materials.append(mat)

        use(diffuse)
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        diffuse_first = time.perf_counter() - start
        diffuse_steady = _render_seconds(bpy)
        for light in ("headlight", "sun", "scene"):
            charcoal = api.apply(objects, light=light, sun=sun.name, name=f"Charcoal {light}")
            start = time.perf_counter()
            bpy.ops.render.render(write_still=False)
            first = time.perf_counter() - start
            steady = _render_seconds(bpy)
            use(diffuse)  # the baseline again, interleaved, so drift hits both
            base = min(diffuse_steady, _render_seconds(bpy))
            use(charcoal)
            aim = "<= 1.15" if light == "scene" else "<= 1.0"
            rows.append({"name": f"{mesh} {triangles // 1000}k tris, charcoal {light}", "seconds": steady,
                         "baseline": "Diffuse BSDF", "baseline_seconds": base, "ratio": steady / base, "aim": aim})
            if light == "headlight":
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


def print_table(rows: list[dict]) -> None:
    print(f"{'benchmark':48} {'seconds':>10} {'baseline s':>11} {'ratio':>7}  aim")
    for r in rows:
        base = f"{r['baseline_seconds']:.4f}" if "baseline_seconds" in r else ""
        ratio = f"{r['ratio']:.2f}" if "ratio" in r else ""
        print(f"{r['name']:48} {r['seconds']:10.4f} {base:>11} {ratio:>7}  {r.get('aim', '')}")


def main(argv=None) -> int:
    import os
    import tempfile

    # Keep Blender's user config out of $HOME (set before bpy is first imported).
    os.environ.setdefault("BLENDER_USER_RESOURCES", tempfile.mkdtemp(prefix="charcoal-bench-"))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="out/bench.json")
    parser.add_argument("--only", choices=["textures", "material"], action="append")
    args = parser.parse_args(argv)
    only = set(args.only or ["textures", "material"])
    rows = bench_textures() if "textures" in only else []
    if "material" in only:
        rows += bench_material()
    print_table(rows)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"machine": platform.platform(), "python": platform.python_version(),
                               "numpy": np.__version__, "results": rows}, indent=2))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
