"""``dexonomy stats RUN_DIR``: the run's metrics, counts and timings as a table.

Computed from the run's dataset (``dexonomy_core.dataset.summarise_run``), so it works on a run
that is still going or was killed; ``--write`` (re)writes ``RUN_DIR/summary.json``, ``--json``
prints the JSON instead of the table.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer


def register(app: typer.Typer) -> None:
    """Attach ``stats`` to the root app."""
    app.command("stats")(stats_command)


def _fmt(value: Any, kind: str = "") -> str:
    if value is None:
        return "-"
    if kind == "%":
        return f"{100 * value:.2f} %"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def render_summary(summary: dict[str, Any]) -> Any:
    """A rich renderable (metrics table, per-type table, per-stage table) of a summary."""
    from rich.console import Group
    from rich.table import Table

    t = summary.get("type") or {}
    head = Table(
        title=f"{summary.get('hand')} · {t.get('id')} · friction {summary.get('friction')} · seed {summary.get('seed')}"
    )
    head.add_column("metric")
    head.add_column("value", justify="right")
    rows = [
        ("attempts requested", _fmt(summary["attempts_requested"])),
        ("attempts (handed on by alignment)", _fmt(summary["attempts"])),
        ("successes", _fmt(summary["successes"])),
        ("GSR", _fmt(summary["gsr"], "%")),
        ("GSR per request", _fmt(summary["gsr_requested"], "%")),
        ("OSR", _fmt(summary["osr"], "%")),
        ("CLN mean (successes)", _fmt(summary["cln_mean"])),
        ("CDC median / mean mm", f"{_fmt(summary['cdc_median_mm'])} / {_fmt(summary['cdc_mean_mm'])}"),
        ("PD max / mean mm", f"{_fmt(summary['pd_max_mm'])} / {_fmt(summary['pd_mean_mm'])}"),
        ("SPD max mm", _fmt(summary["spd_max_mm"])),
        ("D (diversity)", _fmt(summary["diversity"], "%")),
        ("attempts / s (validation excluded)", _fmt(summary["attempts_per_second"])),
        ("validated / s", _fmt(summary["validated_per_second"])),
        ("peak RSS MB", _fmt(summary["peak_rss_mb"])),
    ]
    done, planned = summary.get("units_finished"), summary.get("units_planned")
    if done is not None and planned and done < planned:
        # a run in progress (or stopped): per-request rates count the requests still to come
        rows.insert(0, ("units finished (object-scale x epoch)", f"{done} of {planned} — not complete"))
    for name, value in rows:
        head.add_row(name, value)
    parts: list[Any] = [head]
    if summary.get("per_type"):
        pt = Table(title="per type")
        for col in ("type", "attempts", "successes", "GSR", "GSR/request", "OSR", "CLN"):
            pt.add_column(col, justify="left" if col == "type" else "right")
        for slug, v in summary["per_type"].items():
            pt.add_row(
                slug,
                str(v["attempts"]),
                str(v["successes"]),
                _fmt(v["gsr"], "%"),
                _fmt(v["gsr_requested"], "%"),
                _fmt(v["osr"], "%"),
                _fmt(v["cln_mean"]),
            )
        parts.append(pt)
    stages = sorted(set(summary.get("stage_counts", {})) | set(summary.get("seconds_by_stage", {})))
    if stages:
        st = Table(title="stages")
        for col in ("stage", "in", "out", "seconds"):
            st.add_column(col, justify="left" if col == "stage" else "right")
        for s in stages:
            c = summary["stage_counts"].get(s, {})
            st.add_row(s, _fmt(c.get("in")), _fmt(c.get("out")), _fmt(summary["seconds_by_stage"].get(s)))
        parts.append(st)
    return Group(*parts)


def stats_command(
    run_dir: Path = typer.Argument(
        ..., help="A run folder (`dexonomy synth --out`) or a build folder (`dexonomy build --out`)."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON instead of tables."),
    write: bool = typer.Option(False, "--write", help="Also (re)write RUN_DIR/summary.json."),
    per_object: bool = typer.Option(
        False, "--per-object", help="Also a table of successes / attempts per object and scale."
    ),
) -> None:
    """The run's metrics (GSR, OSR, CLN, CDC, PD, SPD, D), per-type and per-stage tables."""
    from dexonomy_core.build import is_build, summarise_build
    from dexonomy_core.dataset import summarise_run, write_summary

    summary = summarise_build(run_dir) if is_build(run_dir) else summarise_run(run_dir)
    if write:
        write_summary(run_dir, summary)
    if as_json:
        typer.echo(json.dumps(summary, indent=2, allow_nan=False))
        return
    from rich.console import Console

    console = Console()
    console.print(render_summary(summary))
    if per_object:
        console.print(render_per_object(summary))


def render_per_object(summary: dict[str, Any]) -> Any:
    """Successes / attempts per object (rows) and scale (columns), "-" where the alignment
    handed on no candidate; then the object-scales without a success, named."""
    from rich.table import Table

    rows = summary.get("per_object_scale") or []
    scales = sorted({r["scale"] for r in rows})
    cells = {(r["object"], r["scale"]): r for r in rows}
    missed = [f"{r['object']}@{r['scale']:g}" for r in rows if not r["successes"]]
    table = Table(title="per object-scale: successes / attempts")
    table.add_column("object")
    for sc in scales:
        table.add_column(f"{sc:g}", justify="right")
    for obj in sorted({r["object"] for r in rows}):
        out = []
        for sc in scales:
            r = cells.get((obj, sc))
            if r is None:
                out.append("")
            elif not r["attempts"]:
                out.append("[red]-[/red]")
            else:
                text = f"{r['successes']}/{r['attempts']}"
                out.append(text if r["successes"] else f"[red]{text}[/red]")
        table.add_row(obj, *out)
    from rich.console import Group
    from rich.text import Text

    line = f"{len(missed)} of {len(rows)} object-scales without a success" + (
        f": {', '.join(missed)}" if missed else ""
    )
    return Group(table, Text(line))
