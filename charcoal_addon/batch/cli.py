"""The `charcoal` command line: `charcoal textures`, `charcoal demo`.

Every failure a user can cause ends with one line on stderr and a non-zero exit, never a
traceback. Commands that need Blender import bpy only when they run.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
from pathlib import Path

from ...node_groups import PRESETS
from ...textures import build_bank
from ...textures.bank import default_specs
from ...textures.contact_sheet import contact_sheet
from .options import add_paper_options, add_setting_options

EXIT_USAGE = 2


class CommandError(Exception):
    """A user-facing failure: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        raise CommandError(message)


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    return value


def _write_bank(out: Path, args) -> "object":
    if not 32 <= args.size <= 4096:
        raise CommandError(f"--size must be 32 to 4096 texels (the coarsest paper needs 32), got {args.size}")
    try:
        # Specs validate their parameters when made, so a bad one stops before any write.
        specs = default_specs(args.size, seed=args.seed, gammas=args.gamma, densities=args.density)
        return build_bank(out, specs)
    except ValueError as error:
        raise CommandError(str(error)) from None
    except OSError as error:
        raise CommandError(f"cannot write the bank to {out}: {error.strerror or error}") from None


def _cmd_textures(args) -> int:
    bank = _write_bank(Path(args.out), args)
    print(
        f"charcoal: {len(bank.entries)} textures in {bank.folder} "
        f"({len(bank.generated)} generated, {len(bank.reused)} reused); manifest bank.json"
    )
    if args.contact_sheet:
        sheet = contact_sheet(bank, Path(args.out) / "contact_sheet.png")
        print(f"charcoal: contact sheet {sheet}")
    return 0


def _cmd_render(args) -> int:
    from .render_job import RenderJob, run_render_job  # imports bpy: lazy, so `charcoal textures` runs without it

    job = RenderJob.from_args(args)  # validates everything before Blender starts
    out = run_render_job(job)
    print(f"charcoal: wrote {out}")
    return 0


def _cmd_build(args) -> int:
    """The extension zip, built and validated by Blender's own tooling (bl_pkg, inside bpy)."""
    import bpy  # noqa: F401 (makes bl_pkg importable; lazy, like every bpy import here)
    import bl_pkg

    root = Path(__file__).resolve().parents[2]  # the extension root: charcoal_addon/batch/..
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    log = io.StringIO()
    with contextlib.redirect_stdout(log):
        code = bl_pkg.cli_extension(["build", "--source-dir", str(root), "--output-dir", str(out)])
    zips = sorted(out.glob("charcoal-*.zip"), key=lambda p: p.stat().st_mtime)
    if code != 0 or not zips:
        raise CommandError(f"extension build failed: {log.getvalue().strip().splitlines()[-1:]}")
    with contextlib.redirect_stdout(log):
        code = bl_pkg.cli_extension(["validate", str(zips[-1])])
    if code != 0:
        raise CommandError(f"built zip does not validate: {log.getvalue().strip().splitlines()[-1:]}")
    print(f"charcoal: built and validated {zips[-1]}")
    return 0


GALLERY_STYLES = ("light_sketch", "lightly_shaded", "smudged", "toon", "chalk")
GALLERY_PAPERS = ("smooth", "medium", "rough", "laid")
GALLERY_MODELS = {"teapot": "teapot.obj", "bunny": "stanford-bunny.obj"}


def _cmd_gallery(args) -> int:
    """The README's pictures: the built-in scene, the models in the paper's styles, the bank."""
    from .render_job import RenderJob, run_render_job

    out = Path(args.out)
    jobs = [RenderJob(mesh=None, output=out / f"default_{style}.png", preset=style, resolution=(480, 360),
                      samples=args.samples) for style in ("smudged", "light_sketch")]
    # One picture per paper type (the built-in scene, lightly shaded).
    jobs += [RenderJob(mesh=None, output=out / f"paper_{kind}.png", preset="lightly_shaded", resolution=(480, 360),
                       samples=args.samples, paper={"paper_type": kind}) for kind in GALLERY_PAPERS]
    models = Path(args.models) if args.models else None
    for name, file in GALLERY_MODELS.items() if models else ():
        if not (models / file).is_file():
            print(f"charcoal: gallery: no {file} in {models}; skipped")
            continue
        jobs += [RenderJob(mesh=str(models / file), output=out / f"{name}_{style}.png", preset=style,
                           resolution=(400, 320), samples=args.samples) for style in GALLERY_STYLES]
    for i, job in enumerate(jobs, 1):
        print(f"charcoal: gallery {i} of {len(jobs)}: {run_render_job(job).name}", flush=True)
    with tempfile.TemporaryDirectory() as folder:
        sheet = contact_sheet(build_bank(folder, default_specs(256)), out / "contact_sheet.png")
    print(f"charcoal: gallery: {len(jobs) + 1} pictures in {out} (contact sheet {sheet.name})")
    return 0


def _cmd_demo(args) -> int:
    """The main job on the built-in default: a charcoal drawing of the default scene."""
    out = Path(args.out)
    args.contact_sheet = True
    args_bank = argparse.Namespace(**vars(args))
    args_bank.out = str(out / "textures")
    _cmd_textures(args_bank)
    from .render_job import RenderJob, run_render_job

    for preset in ("smudged", "light_sketch"):
        job = RenderJob(mesh=None, output=out / f"default_{preset}.png", preset=preset, resolution=(640, 480),
                        samples=8, paper={})
        print(f"charcoal: wrote {run_render_job(job)}")
    return 0


def _add_bank_options(parser):
    parser.add_argument("--out", required=True, help="folder to write into (created if missing)")
    parser.add_argument("--gamma", type=_float, action="append", help="operator gamma (repeatable)")
    parser.add_argument("--density", type=_float, action="append", help="grain density (repeatable)")
    parser.add_argument("--size", type=int, default=512, help="texture width and height in texels (32-4096)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (same seed, same bytes)")


def add_render_options(parser) -> None:
    parser.add_argument("mesh", nargs="?", help="OBJ, PLY, STL, glTF or GLB file (default: the built-in scene)")
    parser.add_argument("-o", "--output", default="charcoal.png", help="PNG to write")
    parser.add_argument("--preset", choices=sorted(PRESETS), help="start from a built-in style")
    add_setting_options(parser)
    parser.add_argument("--resolution", help="WIDTHxHEIGHT in pixels (default 640x480; a .blend keeps its own)")
    parser.add_argument("--frames", help="render frames FIRST-LAST (or one frame) to out_####.png")
    parser.add_argument("--turntable", type=int, metavar="N", help="turn the model once over N frames")
    parser.add_argument("--blend", help="open this .blend and draw its meshes (keeps its camera and lights)")
    parser.add_argument("--collection", help="with --blend/--current-file: only the meshes of this collection")
    parser.add_argument("--current-file", action="store_true",
                        help="draw the file Blender has open (blender -b scene.blend --python ...)")
    parser.add_argument("--samples", type=int, default=8, help="EEVEE samples per pixel")
    parser.add_argument("--ortho", action="store_true", help="orthographic camera")
    parser.add_argument("--paper", action=argparse.BooleanOptionalAction, default=True,
                        help="emboss the paper on the frame (compositor); --no-paper for none")
    add_paper_options(parser)
    parser.add_argument("--ground", action=argparse.BooleanOptionalAction, default=None,
                        help="a ground that shows only the figures' cast and contact shadows, drawn in charcoal "
                        "(default: on for a mesh or the built-in scene, off for a .blend)")
    parser.add_argument("--wall", type=_float, metavar="DARKNESS",
                        help="with the ground: how dark the wall behind the table is hatched, 0 (bare paper) to 1 "
                        "(default 0.8)")
    parser.add_argument("--no-weld", dest="weld", action="store_false",
                        help="keep split vertices of imported meshes (welding smooths normals across seams)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="charcoal", description="Charcoal rendering (Majumder & Gopi 2002).")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    textures = commands.add_parser("textures", help="write the texture bank as PNGs + JSON manifest")
    _add_bank_options(textures)
    textures.add_argument("--contact-sheet", action="store_true", help="also write contact_sheet.png")
    textures.set_defaults(run=_cmd_textures)
    demo = commands.add_parser("demo", help="the main job on the built-in default")
    _add_bank_options(demo)
    demo.set_defaults(run=_cmd_demo)
    build = commands.add_parser("build", help="build the extension zip (Blender's tooling) and validate it")
    build.add_argument("--out", default="dist", help="folder for the zip")
    build.set_defaults(run=_cmd_build)
    gallery = commands.add_parser("gallery", help="render the README's pictures")
    gallery.add_argument("--out", default="docs", help="folder for the pictures")
    gallery.add_argument("--models", help="folder with teapot.obj and stanford-bunny.obj (../shared/models)")
    gallery.add_argument("--samples", type=int, default=8)
    gallery.set_defaults(run=_cmd_gallery)
    render = commands.add_parser("render", help="render a mesh file (or the built-in scene) in charcoal")
    add_render_options(render)
    render.set_defaults(run=_cmd_render)
    return parser


LINE_BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"  # what str.splitlines() breaks at


def one_line(text) -> str:
    """`text` with its line breaks escaped: input echoed in a message must not split it."""
    return "".join(repr(c)[1:-1] if c in LINE_BREAKS else c for c in str(text).strip())


def main(argv=None) -> int:
    try:
        args = build_parser().parse_args(argv)
        return args.run(args)
    except CommandError as error:
        print(f"charcoal: error: {one_line(error)}", file=sys.stderr)
        return EXIT_USAGE
    except ValueError as error:  # CharcoalError and the engine's own validation
        print(f"charcoal: error: {one_line(error)}", file=sys.stderr)
        return EXIT_USAGE
    except ModuleNotFoundError as error:
        if error.name not in ("bpy", "bl_pkg", "mathutils"):
            raise
        print("charcoal: error: this command needs Blender: pip install bpy, or run it inside Blender "
              "(charcoal_addon/batch/run_in_blender.py)", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("charcoal: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug, not bad input: one line unless asked for the trace
        if os.environ.get("CHARCOAL_DEBUG"):
            raise
        print(f"charcoal: internal error: {type(error).__name__}: {one_line(error)} (set CHARCOAL_DEBUG=1 for "
              f"the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
