"""``dexonomy build PLAN.yaml --out DATASET``: a dataset over hands x types x objects x scales x
seeds, unit by unit, on this machine's cores or a Ray cluster; resumable."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Any, Optional

import typer


def register(app: typer.Typer) -> None:
    """Attach ``build`` to the root app."""
    app.command("build")(build_command)


def build_command(
    plan_file: Path = typer.Argument(..., help="The build plan (YAML: hands, types, objects, scales, ...)."),
    out: Path = typer.Option(..., "--out", help="Dataset folder (created; the same plan resumes)."),
    executor: str = typer.Option("local", "--executor", help="Registered executor: local or ray."),
    ray_address: Optional[str] = typer.Option(  # noqa: UP045
        None, "--ray-address", help="Join the Ray cluster at this address (default: start one here)."
    ),
    jobs: int = typer.Option(0, "--jobs", min=0, help="Units at once (0: one per core)."),
    device: str = typer.Option("cpu", "--device", help="Alignment device of every unit: cpu or cuda."),
) -> None:
    """Run (or resume) the build of a plan; failed units are recorded and the build goes on."""
    from dexonomy_core.build import ExecutorOptions, build, load_plan
    from dexonomy_core.registries import check_device_name

    plan, _path = load_plan(plan_file)
    options = ExecutorOptions(
        jobs=jobs or (os.cpu_count() or 1), device=check_device_name(device), address=ray_address
    )
    if sys.stdout.isatty():
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
        with Progress(*columns) as bar:
            task = bar.add_task("units", total=None)

            def live(p: Any) -> None:
                failed = f", [red]{p.units_failed} failed[/red]" if p.units_failed else ""
                text = f"units: {p.attempts} attempts, {p.successes} successes{failed}"
                bar.update(
                    task, total=p.units_total, completed=p.units_done + p.units_failed, description=text
                )

            summary = build(plan, out, executor=executor, options=options, progress=live)
    else:
        summary = build(plan, out, executor=executor, options=options, progress=_progress_printer())
    typer.echo(
        f"{out}: {summary['units_finished']}/{summary['units_planned']} units, "
        f"{summary['attempts']} attempts, {summary['successes']} successes (GSR {100 * summary['gsr']:.1f} %)"
    )


def _progress_printer() -> Any:
    """A line at most every 10 s (and at the end), for output that is not a terminal."""
    last = [0.0]

    def show(p: Any) -> None:
        now = time.monotonic()
        ended = p.units_done + p.units_failed
        if now - last[0] < 10 and ended < p.units_total:
            return
        last[0] = now
        eta = f", ETA {p.eta_s:.0f} s" if p.eta_s is not None else ""
        failed = f", {p.units_failed} failed" if p.units_failed else ""
        typer.echo(
            f"[{ended}/{p.units_total}] units{failed}: {p.attempts} attempts, {p.successes} successes{eta}"
        )
        if p.failures and p.units_failed and p.failures[-1]:
            typer.echo(f"  failed: {p.failures[-1]}", err=True)
            p.failures[-1] = ""

    return show
