"""``dexonomy export FORMAT RUN_DIR --out DIR``: a run's grasps in another tool's format.

The formats are the registered exporters (``dexonomy_register_exporters``); the built-in one is
``dexgraspbench`` (``DIR/graspdata/<object>/<scaleXXX>/<i>.npy``, docs/protocol.md).
"""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    """Attach the ``export`` command to the root app."""
    app.command("export")(export_command)


def export_command(
    fmt: str = typer.Argument(..., metavar="FORMAT", help="A registered export format, e.g. dexgraspbench."),
    run_dir: Path = typer.Argument(..., help="A run folder (written by `dexonomy synth --out`)."),
    out: Path = typer.Option(..., "--out", help="Export root (created)."),
    objects: Path | None = typer.Option(
        None, "--objects", help="Prepared objects folder (default: the one the run used)."
    ),
    hand: str | None = typer.Option(None, "--hand", help="The hand (default: the run's)."),
    all_grasps: bool = typer.Option(
        False, "--all", help="Export every grasp with its three poses, not only the successes."
    ),
    overwrite: bool = typer.Option(
        False, "--overwrite", help="Replace grasp files already in the --out folder."
    ),
) -> None:
    """Write a run's grasps in another tool's format (dexgraspbench: one .npy per grasp)."""
    from collections import Counter

    from dexonomy_core.export import export

    report = export(
        fmt, run_dir, out, objects_dir=objects, successes_only=not all_grasps, overwrite=overwrite, hand=hand
    )
    why = Counter(report.skipped.values()).most_common(3)
    skipped = f"; {len(report.skipped)} skipped: " + ", ".join(f"{n} {r}" for r, n in why) if why else ""
    rows = f" ({report.grasps} grasps)" if report.grasps != len(report.files) else ""
    typer.echo(f"wrote {len(report.files)} files{rows} under {out}{skipped}")
    if not all_grasps and report.skipped:
        typer.echo("(only successful grasps are exported; --all exports every grasp with its poses)")
