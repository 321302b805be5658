"""Meta-tests of the plugin contract: every hook is documented and exercised by a test."""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest

from dexonomy_core import hookspecs

TESTS = Path(__file__).resolve().parent.parent
HOOKS = sorted(
    name for name, _ in inspect.getmembers(hookspecs, inspect.isfunction) if name.startswith("dexonomy_")
)


def test_there_are_hooks() -> None:
    assert {"dexonomy_register_hands", "dexonomy_register_commands", "dexonomy_check_hand"} <= set(HOOKS)


@pytest.mark.parametrize("hook", HOOKS)
def test_hook_is_documented(hook: str) -> None:
    doc = inspect.getdoc(getattr(hookspecs, hook)) or ""
    assert "Args:" in doc and "Call semantics:" in doc and "Since" in doc, f"{hook} lacks the doc template"
    for param in inspect.signature(getattr(hookspecs, hook)).parameters:
        assert f"{param}:" in doc, f"{hook}: parameter {param} undocumented"


@pytest.mark.parametrize("hook", HOOKS)
def test_hook_is_exercised_by_a_test(hook: str) -> None:
    sources = [p.read_text() for p in TESTS.rglob("test_*.py") if p.name != Path(__file__).name]
    assert any(hook in s for s in sources), f"no test mentions {hook}"
