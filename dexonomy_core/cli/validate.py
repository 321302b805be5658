"""``dexonomy validate``: re-judge grasps with a registered validate stage.

GRASPS is a run folder of ours (``dexonomy synth``; every attempt that reached the run's
validation is validated again, e.g. at another friction; ``--include-rejected`` also takes the
attempts that a refinement filter rejected after they had their three poses) or files / folders
of a registered grasp format (DexGraspBench ``graspdata/<object>/<scale>/<i>.npy``, e.g. from
BODex, DexGraspNet or the reference code). The work is :func:`dexonomy_core.validation.validate`.
"""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    """Attach ``validate`` to the root app."""
    app.command("validate")(validate_command)


def validate_command(
    grasps: list[Path] = typer.Argument(
        ..., help="A run folder, or grasp files / folders (DexGraspBench .npy)."
    ),
    out: Path = typer.Option(..., "--out", help="Output folder: validation.jsonl and summary.json."),
    hand: str | None = typer.Option(None, "--hand", help="The hand of grasp files (a run knows its own)."),
    friction: str = typer.Option("normal", "--friction", help="normal (0.6/0.02) or hard (0.3/0.002)."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Worker processes."),
    include_rejected: bool = typer.Option(
        False,
        "--include-rejected",
        help="A run: also validate attempts a refinement filter rejected (they have poses, the run never validated them).",
    ),
    validator: str | None = typer.Option(
        None,
        "--validator",
        help="Registered validate stage (default: the run's, else the registered default).",
    ),
    reader: str | None = typer.Option(
        None, "--format", help="Registered grasp-file format (default: the first that claims the files)."
    ),
    protocol: str | None = typer.Option(
        None,
        "--protocol",
        help="A named protocol of the validator: dexgraspbench reproduces DexGraspBench's verdicts (docs/protocol.md).",
    ),
    device: str | None = typer.Option(
        None, "--device", help="Device of a validator that runs on one (mjwarp: cuda, cuda:N or cpu)."
    ),
    chunk: int | None = typer.Option(
        None,
        "--chunk",
        min=1,
        help="Grasps handed to the validator per call [default: 4096 with --device cuda, else 64].",
    ),
) -> None:
    """Validate grasps under the six-force protocol (docs/protocol.md) and write the verdicts."""
    import json

    from rich.console import Console
    from rich.progress import Progress

    from dexonomy_core.validation import FILE_CHUNK, GPU_CHUNK, validate

    console = Console()
    with Progress(console=console, transient=True) as bar:
        task = bar.add_task("validate", total=None)
        report = validate(
            grasps,
            hand=hand,
            friction=friction,
            jobs=jobs,
            out=out,
            include_rejected=include_rejected,
            validator=validator,
            reader=reader,
            protocol=protocol,
            config={"device": device} if device else None,
            chunk=chunk or (GPU_CHUNK if device and device.startswith("cuda") else FILE_CHUNK),
            progress=lambda done, total: bar.update(task, completed=done, total=total),
        )
    n, ok = len(report.grasps), report.successes
    console.print(
        f"validated {n} grasps at {report.friction} friction: {ok} succeeded ({(ok / n if n else 0):.1%}); wrote {out}"
    )
    summary = json.loads((out / "summary.json").read_text())
    console.print_json(json.dumps({k: v for k, v in summary.items() if not isinstance(v, (dict, list))}))
