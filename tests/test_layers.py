"""The package's imports point one way: no import circle, and no import against the layer order.

Every ``import`` in ``gisynth/`` is read with ``ast`` (function-level and ``TYPE_CHECKING`` ones
too: a type checker and a reader follow them as well). The order is the one docs/architecture.md
states; a package may import from its own layer and the layers before it.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "gisynth"

# Lowest first. The entries are the top-level modules and packages of gisynth/ ("gisynth" is
# the package's own __init__, the public API).
LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors", "arrays", "limits", "files", "geometry"),
    ("spec",),
    ("automata",),
    ("game", "families"),
    ("solve", "symbolic"),
    ("explain",),
    ("inference", "learn"),
    ("report", "control", "sweep", "hybrid", "check"),
    ("pipeline", "gisynth"),
    ("view", "cli", "__main__"),
)
LAYER_OF = {part: depth for depth, parts in enumerate(LAYERS) for part in parts}


def module_files() -> dict[str, Path]:
    """Dotted module name -> file, for every module of the package."""
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


def imports_of(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The gisynth modules ``name`` imports anywhere in its file (a name imported from a package
    counts as its submodule when there is one, else as the package)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    targets = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            wanted = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            wanted = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in modules else base for alias in node.names]
        else:
            continue
        for target in wanted:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name:
                targets.add(target)
    return targets


def import_graph() -> dict[str, set[str]]:
    modules = module_files()
    return {name: imports_of(name, path, modules) for name, path in modules.items()}


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def part_of(module: str) -> str:
    """The top-level module or package of gisynth/ that ``module`` belongs to."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "gisynth"


def test_every_part_of_the_package_has_a_layer():
    parts = {part_of(name) for name in module_files()}
    assert sorted(parts - set(LAYER_OF)) == []


def test_no_import_circle():
    assert circles(import_graph()) == []


def test_imports_follow_the_layer_order():
    upward = [f"{source} -> {target}" for source, targets in sorted(import_graph().items()) for target in sorted(targets)
              if LAYER_OF.get(part_of(target), 0) > LAYER_OF.get(part_of(source), 0)]
    assert upward == []


@pytest.mark.parametrize("graph, expected", [
    ({"a": {"b"}, "b": {"a"}, "c": {"a"}}, [["a", "b"]]),
    ({"a": {"b"}, "b": {"c"}, "c": set()}, []),
    ({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"d"}}, [["a", "b", "c"]]),
])
def test_circles_finds_each_circle(graph, expected):
    assert circles(graph) == expected
