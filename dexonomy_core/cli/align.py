"""``dexonomy align``: run the global-alignment stage alone and write its candidates.

The stage implementation is looked up by name among the registered ``align`` stages (the
built-in one is ``warp``); the command only builds the request and writes the outputs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def register(app: typer.Typer) -> None:
    app.command("align")(align_command)


def parse_scales(text: str) -> list[float]:
    """``"0.05,0.08"`` -> [0.05, 0.08]; every scale positive and finite (metres, half diagonal)."""
    import math

    from dexonomy_core.errors import ConfigError

    try:
        values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ConfigError(
            f"--scales {text!r} is not a list of numbers", "e.g. --scales 0.05,0.08,0.11"
        ) from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise ConfigError(
            f"--scales {text!r}: every scale must be a positive number (metres)", "e.g. --scales 0.05,0.08"
        )
    return values


def align_command(
    hand: str = typer.Option(..., "--hand", help="Hand name (`dexonomy hands list`)."),
    template: str = typer.Option(
        ..., "--template", help="Template file stem, or a grasp-type id (all its templates)."
    ),
    objects: Path = typer.Option(
        ..., "--objects", help="Folder of prepared objects (`dexonomy objects prepare`)."
    ),
    out: Path = typer.Option(..., "--out", help="Output folder: candidates.npz, summary.json, MCAP log."),
    scales: str = typer.Option(
        "0.05,0.08,0.11,0.14,0.17,0.20", "--scales", help="Object scales, metres (half the diagonal)."
    ),
    samples: int = typer.Option(1024, "--samples", min=1, help="Initial samples per object-scale."),
    seed: int = typer.Option(0, "--seed", help="Seed of every random draw."),
    device: str = typer.Option("cpu", "--device", help="cpu, cuda or cuda:N."),
    only: Optional[str] = typer.Option(None, "--only", help="Comma-separated object ids."),  # noqa: UP045
    aligner: str = typer.Option("warp", "--aligner", help="Registered align stage."),
    log: str = typer.Option("mcap", "--log", help="Comma-separated sinks ('' for none)."),
) -> None:
    """Align objects to a template's contacts: sample, optimise, filter; write the candidates."""
    import json

    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand import load_hand
    from dexonomy_core.logging import RunInfo, RunSinks, make_stage_log, new_run_id
    from dexonomy_core.plugins import registries
    from dexonomy_core.records import AlignmentRequest
    from dexonomy_core.templates import TemplateLibrary

    loaded = load_hand(hand)
    chosen = TemplateLibrary(loaded).resolve(template)
    from dexonomy_core.objects.folder import prepared_object_records

    objs = prepared_object_records(objects, only)
    request = AlignmentRequest(
        batch_id="align",
        hand=loaded.name,
        templates=tuple(chosen),
        objects=tuple(objs),
        scales=tuple(parse_scales(scales)),
        samples=samples,
    )
    regs = registries()
    sinks = RunSinks([s.strip() for s in log.split(",") if s.strip()], regs.sinks)  # names checked now
    stage = regs.stages.get_stage("align", aligner)({"device": device})
    stage_result, result = stage.run_request(request, loaded, seed=seed)
    out.mkdir(parents=True, exist_ok=True)
    paths = result.save(out)
    summary = json.loads(paths["summary"].read_text())
    summary.update(
        {
            "hand": loaded.name,
            "template": template,
            "templates": [t.name for t in chosen],
            "scales": list(request.scales),
            "samples_per_object_scale": samples,
        }
    )
    paths["summary"].write_text(json.dumps(summary, indent=2) + "\n")

    config = {
        "command": "align",
        "hand": loaded.name,
        "template": template,
        "objects": str(objects),
        "scales": list(request.scales),
        "samples": samples,
        "seed": seed,
        "device": device,
        "aligner": aligner,
        "stage_config": result.config,
    }
    run = RunInfo(run_id=f"align-{new_run_id()}", run_dir=out, seed=seed, config=config)
    with sinks.open(run):
        sinks.write(make_stage_log(stage_result, sample_size=run.log_sample_size))

    table = Table(title=f"align {loaded.name} / {template}: {result.samples} samples on {result.device}")
    for col in ("filter", "reached", "removed", "pass rate"):
        table.add_column(col)
    for f in stage_result.filters:
        table.add_row(
            f.name, str(f.n_in), str(f.removed), f"{(f.n_in - f.removed) / f.n_in:.3f}" if f.n_in else "-"
        )
    console = Console()
    console.print(table)
    console.print(
        f"kept {result.kept} candidates in {summary['seconds_total']:.2f} s ({summary['samples_per_second']:.0f} samples/s); wrote {out}"
    )
