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
    aligner: Optional[str] = typer.Option(  # noqa: UP045
        None, "--aligner", help="Registered align stage (default: the device's)."
    ),
    log: str = typer.Option("mcap", "--log", help="Comma-separated sinks ('' for none)."),
) -> None:
    """Align objects to a template's contacts: sample, optimise, filter; write the candidates."""
    import json

    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand import load_hand
    from dexonomy_core.logging import RunInfo, new_run_id
    from dexonomy_core.objects.folder import prepared_object_records
    from dexonomy_core.pipeline import Pipeline
    from dexonomy_core.plugins import registries
    from dexonomy_core.records import AlignmentRequest
    from dexonomy_core.stages import RunContext
    from dexonomy_core.templates import TemplateLibrary

    loaded = load_hand(hand)
    library = TemplateLibrary(loaded)
    chosen = library.resolve(template)
    objs = prepared_object_records(objects, only)
    request = AlignmentRequest(
        batch_id="align",
        hand=loaded.name,
        templates=tuple(chosen),
        objects=tuple(objs),
        scales=tuple(parse_scales(scales)),
        samples=samples,
        seed=seed,
    )
    regs = registries()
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
    }
    run = RunInfo(run_id=f"align-{new_run_id()}", run_dir=out, seed=seed, config=config)
    context = RunContext(
        hand=loaded, templates=library, objects=tuple(objs), objects_dir=objects.resolve(),
        seed=seed, device=device, registries=regs,
    )  # fmt: skip
    aligner = aligner or regs.stages.default_name("align", device)
    config["aligner"] = aligner
    stage = regs.stages.get_stage("align", aligner)({})
    sink_names = [s.strip() for s in log.split(",") if s.strip()]
    out.mkdir(parents=True, exist_ok=True)
    with Pipeline([stage], sinks=sink_names, run=run, registries=regs, context=context) as pipeline:
        result = pipeline.run_stage(stage, request)
    full = result.detail if result.detail is not None else result.output
    full.kept().save_npz(out / "candidates.npz")
    seconds = float(result.timings.get("total", result.seconds))
    summary = {
        "samples": result.n_in,
        "kept": result.n_out,
        "removed_by": result.removed_by(),
        "seconds_total": seconds,
        "samples_per_second": result.n_in / seconds if seconds > 0 else float("nan"),
        "timings": dict(result.timings),
        "device": device,
        "seed": seed,
        "config": stage.config.model_dump(mode="json"),
        "hand": loaded.name,
        "template": template,
        "templates": [t.name for t in chosen],
        "objects": [o.id for o in objs],
        "scales": list(request.scales),
        "samples_per_object_scale": samples,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")

    table = Table(title=f"align {loaded.name} / {template}: {result.n_in} samples on {device}")
    for col in ("filter", "reached", "removed", "pass rate"):
        table.add_column(col)
    for f in result.filters:
        table.add_row(
            f.name, str(f.n_in), str(f.removed), f"{(f.n_in - f.removed) / f.n_in:.3f}" if f.n_in else "-"
        )
    console = Console()
    console.print(table)
    console.print(
        f"kept {result.n_out} candidates in {seconds:.2f} s ({summary['samples_per_second']:.0f} samples/s); wrote {out}"
    )
