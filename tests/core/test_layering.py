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


def test_the_contract_sees_a_lazy_import(tmp_path: Path) -> None:
    src = tmp_path / "m.py"
    src.write_text("def f():\n    from dexonomy_plugins.dexgraspbench import writer\n")
    assert "dexonomy_plugins.dexgraspbench" in _imports(src)
