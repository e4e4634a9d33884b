"""The import graph (read with ast, nothing imported): no cycles, and arrows only one way.

    charcoal_addon/ui, charcoal_addon/batch -> charcoal_addon/api -> charcoal_addon/engine
                           charcoal_addon/* -> node_groups, textures (pure: never bpy)
"""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("charcoal_addon", "node_groups", "textures")


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path, tree=None) -> list:
    """[(module or package, names)] that `path` (or the ast `tree`) imports; our own by their
    repository names (charcoal_addon.engine), others by their top-level name (bpy)."""
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    found = []
    for node in ast.walk(tree or ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(alias.name.split(".")[0], ()) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                found.append((node.module.split(".")[0], ()))
                continue
            base = package[: len(package) - node.level + 1]
            target = ".".join(base + (node.module.split(".") if node.module else []))
            found.append((target, tuple(alias.name for alias in node.names)))
    return found


def modules() -> dict:
    return {module_name(path): path for package in PACKAGES for path in (ROOT / package).rglob("*.py")}


def resolve(found, known) -> set:
    """Each import as the modules it reaches: `from pkg import mod` reaches pkg.mod."""
    targets = set()
    for target, names in found:
        submodules = {f"{target}.{n}" for n in names} & set(known)
        targets |= submodules or {target}
    return targets


def graph() -> dict:
    known = modules()
    return {name: resolve(imports_of(path), known) for name, path in known.items()}


def room(module: str) -> str:
    parts = module.split(".")
    if parts[0] != "charcoal_addon":
        return parts[0]
    return ".".join(parts[:2]) if len(parts) > 1 else "charcoal_addon"


# Which rooms may import which (a module always may import its own room).
ALLOWED = {
    "textures": {"textures"},
    "node_groups": {"node_groups", "textures"},
    "charcoal_addon.engine": {"node_groups", "textures"},
    "charcoal_addon.api": {"charcoal_addon.engine", "node_groups", "textures"},
    "charcoal_addon.ui": {"charcoal_addon.api", "charcoal_addon.engine", "node_groups", "textures"},
    "charcoal_addon.batch": {"charcoal_addon.api", "charcoal_addon.engine", "node_groups", "textures"},
    # registration: the package's register() and the module that registers every room
    "charcoal_addon": {"charcoal_addon.addon"},
    "charcoal_addon.addon": {"charcoal_addon.engine", "charcoal_addon.ui"},
}
BLENDER = {"bpy", "mathutils", "bl_pkg", "bl_math", "gpu"}


def test_no_module_imports_against_the_arrows():
    edges = graph()
    wrong = []
    for module, targets in edges.items():
        for target in targets:
            if target.split(".")[0] not in PACKAGES:
                if target in BLENDER and room(module) in ("textures", "node_groups"):
                    wrong.append(f"{module} -> {target} (pure packages never import Blender)")
                continue
            if room(target) != room(module) and room(target) not in ALLOWED[room(module)]:
                wrong.append(f"{module} -> {target}")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycles():
    edges = graph()
    state, cycles = {}, []

    def visit(module, stack):
        state[module] = "open"
        for target in sorted(edges.get(module, ())):
            if target not in edges:
                continue
            if state.get(target) == "open":
                cycles.append(" -> ".join(stack[stack.index(target):] + [target]))
            elif target not in state:
                visit(target, stack + [target])
        state[module] = "done"

    for module in sorted(edges):
        if module not in state:
            visit(module, [module])
    assert not cycles, "\n".join(cycles)


def test_the_reader_sees_the_imports_it_should():
    edges = graph()  # the checks above mean something only if imports are found at all
    assert "charcoal_addon.api" in edges["charcoal_addon.ui.operators"]
    assert "charcoal_addon.engine.material" in edges["charcoal_addon.api"]
    assert "bpy" in edges["charcoal_addon.engine.compat"]
    assert "node_groups.settings_table" in edges["node_groups.settings"]


def test_no_function_level_imports_of_our_own_modules():
    """Our own modules are imported at module top, so no cycle can hide in a function. The
    exceptions: the CLI imports render_job (which imports bpy) when a command needs Blender,
    so `charcoal textures` runs without it; the package's register() imports the add-on."""
    known = modules()
    allowed = {("charcoal_addon", "charcoal_addon.addon"),
               ("charcoal_addon.batch.cli", "charcoal_addon.batch.render_job")}
    lazy = []
    for name, path in known.items():
        for fn in ast.walk(ast.parse(path.read_text())):
            if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for target in resolve(imports_of(path, ast.Module(body=fn.body, type_ignores=[])), known):
                    if target in known and (name, target) not in allowed:
                        lazy.append(f"{name}.{fn.name} imports {target}")
    assert not lazy, "\n".join(lazy)
