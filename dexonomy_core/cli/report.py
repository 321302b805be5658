"""``dexonomy report RUN_OR_DATASET --out DIR``: a static HTML page with the figures of a run or
a build."""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    """Attach ``report`` to the root app."""
    app.command("report")(report_command)


def report_command(
    source: Path = typer.Argument(
        ..., help="A run folder (`dexonomy synth --out`) or a build folder (`dexonomy build --out`)."
    ),
    out: Path = typer.Option(..., "--out", help="Folder of the page (index.html) and its PNG figures."),
    contact_sheet: bool = typer.Option(
        True, "--contact-sheet/--no-contact-sheet", help="Render each type's best grasp."
    ),
) -> None:
    """GSR per type beside the paper's, success per object and scale, CLN / PD, throughput, best grasps."""
    from dexonomy_core.report import write_report

    report = write_report(source, out, contact_sheet=contact_sheet)
    for note in report.notes:
        typer.echo(note, err=True)
    typer.echo(f"wrote {report.page} ({len(report.figures)} figures)")
