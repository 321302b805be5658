"""Every command's --help reads as click's: flags show no ``<bool>``, usage lines name arguments
in capitals (``RUN_DIR``, not ``{run_dir}``) — issue 25, item 10."""

from __future__ import annotations

import re

import typer
from typer.main import get_command
from typer.testing import CliRunner

from dexonomy_core.cli.app import build_app


def _paths(group, prefix=()):  # every command path of the click tree
    for name, cmd in getattr(group, "commands", {}).items():
        yield (*prefix, name)
        yield from _paths(cmd, (*prefix, name))


def test_flags_show_no_type_and_usage_names_arguments_in_capitals():
    app: typer.Typer = build_app()
    paths = list(_paths(get_command(app)))
    assert len(paths) > 20
    runner = CliRunner()
    for path in paths:
        res = runner.invoke(app, [*path, "--help"], env={"COLUMNS": "80"})
        assert res.exit_code == 0, (path, res.output)
        assert "<bool>" not in res.output, path
        usage = next(line for line in res.output.splitlines() if "Usage:" in line)
        assert not re.search(r"\{[a-z_]+\}", usage), (path, usage)
