"""Run `charcoal` inside Blender: blender -b scene.blend --python charcoal_addon/batch/run_in_blender.py -- ARGS

ARGS are those of the `charcoal` command (render, textures, ...). With a .blend opened by
Blender and no mesh or --blend given, `render` draws that open file (--current-file).
Works from a source checkout, an installed extension, or with the bpy module:

    blender -b shot.blend --python charcoal_addon/batch/run_in_blender.py -- render --preset smudged -o out.png
    python charcoal_addon/batch/run_in_blender.py -- render --turntable 24 -o turn.png
"""

import importlib.util
import sys
from pathlib import Path


def _import_charcoal():
    """The charcoal package this file belongs to, importable without pip (Blender's Python)."""
    root = Path(__file__).resolve().parents[2]  # charcoal_addon/batch/ -> the package root
    if __package__:  # imported as part of the package already
        return sys.modules[__package__.rsplit(".", 2)[0]]
    name = "charcoal"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, root / "__init__.py", submodule_search_locations=[str(root)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def main(argv) -> int:
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    _import_charcoal()
    import bpy

    from charcoal.charcoal_addon.batch import cli

    if args[:1] == ["render"] and bpy.data.filepath:
        rest = args[1:]
        draws_something_else = any(a == "--blend" or a == "--current-file" for a in rest) or any(
            not a.startswith("-") and Path(a).suffix.lower() in (".obj", ".ply", ".stl", ".gltf", ".glb")
            for a in rest)
        if not draws_something_else:
            args = ["render", "--current-file", *rest]
    return cli.main(args)


if __name__ == "__main__":
    code = main(sys.argv)
    if code:
        sys.exit(code)
