"""``dexonomy taxonomy`` and ``dexonomy taxonomy show``: through CliRunner and the real console script."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import typer
from typer.testing import CliRunner

from dexonomy_core.cli import taxonomy as taxonomy_cli
from dexonomy_core.taxonomy import default_taxonomy

WIDE = {"COLUMNS": "200"}


@pytest.fixture(scope="module")
def app() -> typer.Typer:
    root = typer.Typer()

    @root.callback()
    def _root() -> None:
        """test root"""

    taxonomy_cli.register(root)
    return root


def run(app: typer.Typer, *args: str, env: dict[str, str] | None = None):  # type: ignore[no-untyped-def]
    return CliRunner().invoke(app, list(args), env=env or WIDE)


def test_table_lists_all_33_types(app: typer.Typer) -> None:
    result = run(app, "taxonomy")
    assert result.exit_code == 0, result.output
    out = result.output
    assert "GRASP taxonomy: 33 grasp types" in out
    for t in default_taxonomy().types:
        assert t.slug in out and t.name in out
    for header in ("slug", "name", "group", "opposition", "thumb", "VF1 / VF2", "contacts"):
        assert header in out
    assert "power 15 · intermediate 6 · precision 12" in out
    line17 = next(line for line in out.splitlines() if "17_index_finger_extension" in line)
    for cell in ("Index Finger Extension", "power", "palm", "adducted", "palm / 3-5", "palm T I M R L"):
        assert cell in line17
    assert "fingertip" in out.splitlines()[-1]  # the template group is named, outside the table


def test_table_on_a_narrow_terminal_keeps_whole_slugs(app: typer.Typer) -> None:
    result = run(app, "taxonomy", env={"COLUMNS": "80"})
    assert result.exit_code == 0, result.output
    for t in default_taxonomy().types:
        assert t.slug in result.output
    assert max(len(line) for line in result.output.splitlines()) <= 80


def test_table_selection(app: typer.Typer) -> None:
    result = run(app, "taxonomy", "--types", "intermediate")
    assert result.exit_code == 0, result.output
    assert "6 grasp types" in result.output
    assert "16_lateral" in result.output and "1_large_diameter" not in result.output


@pytest.mark.parametrize(
    "grasp_id", ["17", "17_index_finger_extension", "Index Finger Extension", "index finger extension"]
)
def test_show_accepts_every_id_form(app: typer.Typer, grasp_id: str) -> None:
    result = run(app, "taxonomy", "show", grasp_id)
    assert result.exit_code == 0, result.output
    out = result.output
    assert "17 Index Finger Extension" in out
    assert "3-5 (middle, ring, little)" in out
    assert "adducted" in out and "power" in out
    assert "distal, middle, proximal" in out  # index finger phalanges
    assert "grasp_types.yaml" in out


def test_show_fingertip(app: typer.Typer) -> None:
    result = run(app, "taxonomy", "show", "fingertip")
    assert result.exit_code == 0, result.output
    assert "template group, not in 'all'" in result.output
    assert "T d, I d, M d, R d, L d" in result.output


def _dexonomy(*args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "COLUMNS": "200"}
    env.pop("DEXONOMY_DEBUG", None)
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args], capture_output=True, text=True, env=env, timeout=60
    )


def test_console_script_table_and_show() -> None:
    table = _dexonomy("taxonomy")
    assert table.returncode == 0, table.stderr
    assert "33_inferior_pincer" in table.stdout
    show = _dexonomy("taxonomy", "show", "23")
    assert show.returncode == 0, show.stderr
    assert "23 Adduction Grip" in show.stdout and "intermediate" in show.stdout


def test_console_script_unknown_id_is_one_line() -> None:
    proc = _dexonomy("taxonomy", "show", "index finger extnsion")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "unknown grasp type 'index finger extnsion'" in lines[0]
    assert "did you mean '17_index_finger_extension'" in lines[0]
    assert "Traceback" not in proc.stderr
