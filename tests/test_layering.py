"""The house's arrows run one way: every import of every module (top level,
inside functions, relative, and the modules named in ``lazy_exports``) is
parsed with ``ast`` and checked against the allowed arrows between
subpackages (docs/architecture.md); the observed graph must be acyclic."""

import ast
from pathlib import Path

import pytest

import drake_susp

PACKAGE = Path(drake_susp.__file__).resolve().parent
ROOT = "drake_susp"

#: subpackage -> the subpackages it may import (besides itself).
_LOW = {"core", "suspension", "kinematics", "vehicle", "ride"}
_ROOMS = {"dynamics", "loads", "studies"}
ALLOWED = {
    "core": set(),
    "suspension": {"core"},
    "kinematics": {"core", "suspension"},
    "vehicle": {"core"},
    "ride": {"core", "vehicle"},
    **{room: set(_LOW) for room in _ROOMS},
    "viz": _LOW | _ROOMS,
    "cli": _LOW | _ROOMS | {"viz", ROOT},
    "sdf": set(),
}


def _module_name(path):
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    is_package = parts[-1] == "__init__"
    if is_package:
        parts.pop()
    return ".".join(parts), is_package


def _resolve(module, is_package, level, target):
    """Absolute name of a relative import ``from <level dots><target>``."""
    base = module.split(".") if is_package else module.split(".")[:-1]
    if level > 1:
        base = base[:-(level - 1)]
    return ".".join(base + ([target] if target else []))


def imports_of(path, module=None, is_package=False):
    """Absolute drake_susp module names ``path`` imports, with line numbers
    (``module``: its dotted name, by default from its place in the package)."""
    if module is None:
        module, is_package = _module_name(path)
    tree = ast.parse(path.read_text(), str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            name = _resolve(module, is_package, node.level, node.module) if node.level \
                else node.module
            found.append((name, node.lineno))
            # `from drake_susp import kinematics`, `from . import closure`: a module
            found += [(f"{name}.{a.name}", node.lineno) for a in node.names]
        elif isinstance(node, ast.Call) and getattr(node.func, "id", None) == "lazy_exports":
            for key in getattr(node.args[1], "keys", []) if len(node.args) > 1 else []:
                if isinstance(key, ast.Constant) and isinstance(key.value, str):
                    target = key.value
                    name = _resolve(module, True, 1, target.lstrip(".")) \
                        if target.startswith(".") else target
                    found.append((name, key.lineno))
    return [(n, line) for n, line in found if n == ROOT or n.startswith(ROOT + ".")]


def _subpackage(name):
    parts = name.split(".")
    return parts[1] if len(parts) > 1 and (PACKAGE / parts[1]).is_dir() else ROOT


def _modules():
    return sorted(p for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def _edges():
    edges = []
    for path in _modules():
        module, _ = _module_name(path)
        src = _subpackage(module)
        for target, line in imports_of(path):
            dst = _subpackage(target)
            if src != dst:
                edges.append((src, dst, f"{path.relative_to(PACKAGE.parent)}:{line} -> {target}"))
    return edges


def test_every_subpackage_has_a_rule():
    subpackages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists()}
    assert subpackages <= set(ALLOWED), subpackages - set(ALLOWED)


def test_no_upward_imports():
    bad = [where for src, dst, where in _edges()
           if src != ROOT and dst not in ALLOWED[src]]
    assert not bad, "imports against the arrows:\n" + "\n".join(bad)


def test_subpackage_graph_is_acyclic():
    graph = {}
    for src, dst, _ in _edges():
        if src != ROOT:                          # the root may re-export anything
            graph.setdefault(src, set()).add(dst)
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in graph.get(node, ()):
            if state.get(nxt) == "open":
                pytest.fail("circular imports: " + " -> ".join(stack + [node, nxt]))
            if nxt not in state:
                visit(nxt, stack + [node])
        state[node] = "done"

    for node in list(graph):
        if node not in state:
            visit(node, [])


def test_the_parser_sees_every_kind_of_import(tmp_path):
    """Guard on the checker itself: a function-level import, a relative
    import, an import of the root and a lazy_exports entry are all found."""
    probe = tmp_path / "probe.py"
    probe.write_text("def f():\n    from ..vehicle import modes\n    import drake_susp.viz.x\n"
                     "from drake_susp import ride\n"
                     "lazy_exports(__name__, {'.assembly': ['x'], 'drake_susp.cli.main': ['y']})\n"
                     "from . import closure\n")
    found = {n for n, _ in imports_of(probe, "drake_susp.kinematics.probe")}
    assert {"drake_susp.vehicle.modes", "drake_susp.viz.x", "drake_susp.ride",
            "drake_susp.kinematics.closure", "drake_susp.cli.main"} <= found
    subpackages = {_subpackage(n) for n in found}
    assert {"vehicle", "viz", "ride", "kinematics", "cli"} <= subpackages
