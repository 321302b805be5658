"""The import contract: the core never imports a plugin, and only the CLI (and ``python -m``)
imports the CLI. Read from the sources' import statements, so a lazy import inside a function
counts too."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _imports(path: Path) -> set[str]:
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module)
    return found


def _violations(folder: str, forbidden: str, allowed: tuple[str, ...] = ()) -> list[str]:
    out = []
    for path in sorted((REPO / folder).rglob("*.py")):
        rel = path.relative_to(REPO).as_posix()
        if rel.startswith(allowed):
            continue
        out += [
            f"{rel}: {m}" for m in sorted(_imports(path)) if m == forbidden or m.startswith(forbidden + ".")
        ]
    return out


def test_the_core_never_imports_a_plugin() -> None:
    assert _violations("dexonomy_core", "dexonomy_plugins") == []


@pytest.mark.parametrize("folder", ["dexonomy_core", "plugins"])
def test_only_the_cli_imports_the_cli(folder: str) -> None:
    allowed = ("dexonomy_core/cli/", "dexonomy_core/__main__.py")
    assert _violations(folder, "dexonomy_core.cli", allowed) == []


def _names_from(path: Path, module: str) -> set[str]:
    return {
        a.name
        for node in ast.walk(ast.parse(path.read_text(), str(path)))
        if isinstance(node, ast.ImportFrom) and node.module == module
        for a in node.names
    }


@pytest.mark.parametrize("folder", ["dexonomy_core", "plugins"])
def test_below_the_cli_registries_are_handed_in(folder: str) -> None:
    """Only the CLI takes the process-wide registries; every API below it takes them as an
    argument and falls back to the installed plugins through ``or_installed`` alone."""
    allowed = ("dexonomy_core/cli/", "dexonomy_core/plugins.py")
    found = [
        path.relative_to(REPO).as_posix()
        for path in sorted((REPO / folder).rglob("*.py"))
        if not path.relative_to(REPO).as_posix().startswith(allowed)
        and "registries" in _names_from(path, "dexonomy_core.plugins")
    ]
    assert found == []


def test_the_contract_sees_a_lazy_import(tmp_path: Path) -> None:
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from dexonomy_plugins.dexgraspbench import writer\n")
    assert "dexonomy_plugins.dexgraspbench" in _imports(src)


def _package_graph() -> dict[str, set[str]]:
    """Core package (``stages``, ``logging``, ...; a top-level module is its own) -> the core
    packages it imports, lazy and type-checking imports included."""
    graph: dict[str, set[str]] = {}
    core = REPO / "dexonomy_core"
    for path in sorted(core.rglob("*.py")):
        rel = path.relative_to(core)
        me = rel.parts[0].removesuffix(".py")
        for module in _imports(path):
            parts = module.split(".")
            if parts[0] == "dexonomy_core" and len(parts) > 1 and parts[1] != me:
                graph.setdefault(me, set()).add(parts[1])
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one node (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_core_packages_import_each_other_without_cycles() -> None:
    graph = _package_graph()
    assert "stages" in graph and "logging" in graph.get("pipeline", set())
    assert _cycles(graph) == []


def test_the_cycle_check_sees_a_cycle() -> None:
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
