"""The package's imports obey its layers (``scenegraph/_layers.py``, ``docs/architecture.md``).

Every ``import`` statement of every module of ``scenegraph`` is read with :mod:`ast` (at module level
and inside functions) and resolved to the module it names:

* every module belongs to a layer, and imports only modules of its own layer or lower ones;
* the backend imports nothing of the package but itself, the plain render data and the exceptions;
* the internal imports form no cycle;
* an internal import inside a function is only the lazy import of the backend (which loads pyrender
  and OpenGL, so ``import scenegraph`` stays light), and says so in a comment on its line.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from scenegraph._layers import BACKEND_MAY_IMPORT, LAYERS, layer_of

PACKAGE = Path(__file__).resolve().parents[2] / "scenegraph"
LAZY_ALLOWED = ("scenegraph.backend",)


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _resolve(module: str, is_package: bool, level: int, name: str | None) -> str:
    base = module.split(".") if is_package else module.split(".")[:-1]
    if level > 1:
        base = base[: len(base) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def _known(target: str) -> str:
    while target not in MODULES and "." in target:
        target = target.rsplit(".", 1)[0]
    return target


def _imports(module: str):
    """(target module, inside a function?, line number, line text) for each internal import of ``module``."""
    path = MODULES[module]
    source = path.read_text(encoding="utf-8")
    lines = source.splitlines()
    is_package = path.name == "__init__.py"

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.Import):
                targets = [a.name for a in child.names]
            elif isinstance(child, ast.ImportFrom):
                base = (_resolve(module, is_package, child.level, child.module) if child.level
                        else child.module or "")
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in child.names]
            else:
                targets = []
            for target in targets:
                if target == "scenegraph" or target.startswith("scenegraph."):
                    yield _known(target), in_function, child.lineno, lines[child.lineno - 1]
            yield from visit(child, in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)))

    yield from visit(ast.parse(source), False)


EDGES = {module: sorted({(t, f, n, text) for t, f, n, text in _imports(module) if t != module})
         for module in MODULES}


def test_every_module_is_in_a_layer():
    for module in MODULES:
        layer_of(module)  # raises for a module outside every layer


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_layer_imports_upward(module):
    mine = layer_of(module)
    upward = [f"{module}:{n} imports {t} ({LAYERS[layer_of(t)][0]} is above {LAYERS[mine][0]})"
              for t, _, n, _ in EDGES[module] if layer_of(t) > mine]
    assert not upward, "\n".join(upward)


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("scenegraph.backend")))
def test_the_backend_sees_only_plain_data(module):
    bad = [f"{module}:{n} imports {t}" for t, _, n, _ in EDGES[module] if not t.startswith(BACKEND_MAY_IMPORT)]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("module", sorted(MODULES))
def test_function_level_imports_are_only_the_commented_lazy_backend(module):
    bad = [f"{module}:{n}: {text.strip()}" for t, inside, n, text in EDGES[module]
           if inside and not (t.startswith(LAZY_ALLOWED) and "#" in text)]
    assert not bad, "an internal import inside a function dodges a cycle or a layer:\n" + "\n".join(bad)


def _cycles() -> list[list[str]]:
    """Strongly connected components (size > 1) of the import graph (Tarjan, iterative)."""
    graph = {m: sorted({t for t, _, _, _ in EDGES[m]}) for m in MODULES}
    index, low, on_stack, stack, found, counter = {}, {}, set(), [], [], [0]
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(graph[root]))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter[0]
                    counter[0] += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(graph[child])))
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


def test_no_import_cycles():
    cycles = _cycles()
    assert not cycles, "import cycles:\n" + "\n".join(" <-> ".join(c) for c in cycles)
