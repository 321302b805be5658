"""``dexonomy synth`` (the whole pipeline) and ``dexonomy demo`` (a bundled default run)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Optional

import typer


def register(app: typer.Typer) -> None:
    app.command("synth")(synth_command)
    app.command("demo")(demo_command)


def print_summary(summary: dict, title: str) -> None:
    """The closing tables, as ``dexonomy stats`` prints them, under ``title``."""
    from rich.console import Console

    from dexonomy_core.cli.stats import render_summary

    console = Console()
    console.print(title)
    console.print(render_summary(summary))
    skipped = (summary.get("type") or {}).get("skipped_without_templates") or []
    if skipped:
        console.print(
            f"{len(skipped)} type(s) skipped, the hand has no template of them: {', '.join(skipped)}"
        )


def _progress():
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        transient=True,
    )


PLAIN_EVERY_S = 5.0
"""Seconds between two progress lines when stderr is not a terminal."""


def run_synthesis(config_values: dict) -> dict:
    import sys
    import time

    from dexonomy_core.synth import load_config, synthesize

    config = load_config(config_values)
    done_before = _units_done(Path(config.out))
    plain = not sys.stderr.isatty()  # no live bar when redirected: a line every PLAIN_EVERY_S
    last = [-PLAIN_EVERY_S]
    with _progress() as bar:
        task = bar.add_task("synthesising", total=None)

        def report(what: str, done: int, total: int) -> None:
            bar.update(task, description=what, completed=done - 1, total=total)
            now = time.monotonic()
            if plain and (now - last[0] >= PLAIN_EVERY_S or done == total):
                last[0] = now
                print(f"[{done}/{total}] {what}", file=sys.stderr, flush=True)

        summary = synthesize(config, progress=report)
    planned = summary.get("units_planned")
    if done_before and planned:
        from rich.console import Console

        Console(stderr=True).print(
            f"the run was already complete ({planned} units): nothing was redone"
            if done_before >= planned
            else f"resumed at unit {done_before + 1}/{planned}"
        )
    return summary


def _units_done(out: Path) -> int:
    """Units a run folder already holds (0: none, or not a run)."""
    from dexonomy_core.errors import DexonomyError

    if not (out / "config.json").is_file():
        return 0
    try:
        from dexonomy_core.dataset import load_run

        return len(load_run(out).done_keys())
    except DexonomyError:
        return 0


def synth_command(
    hand: Optional[str] = typer.Option(  # noqa: UP045
        None, "--hand", help="Required (or --config): hand name (`dexonomy hands list`)."
    ),
    grasp_type: Optional[str] = typer.Option(  # noqa: UP045
        None,
        "--type",
        help="Required (or --config): grasp-type id — number, slug, name, fingertip, power|intermediate|precision|all, or a comma list.",
    ),
    objects: Optional[Path] = typer.Option(  # noqa: UP045
        None,
        "--objects",
        help="Required (or --config): folder of prepared objects (`dexonomy objects prepare`).",
    ),
    out: Optional[Path] = typer.Option(  # noqa: UP045
        None,
        "--out",
        help="Required (or --config): run folder (created; a run with the same parameters is resumed).",
    ),
    config: Optional[Path] = typer.Option(  # noqa: UP045
        None,
        "--config",
        help="Repeat a run from its RUN_DIR/config.json (--hand/--type/--objects/--out override it).",
    ),
    scales: str = typer.Option(
        "0.05,0.08,0.11,0.14,0.17,0.20", "--scales", help="Object scales, metres (half the diagonal)."
    ),
    attempts: int = typer.Option(
        20, "--attempts", min=1, help="Alignment candidates per object-scale over the whole run."
    ),
    epochs: int = typer.Option(
        1, "--epochs", min=1, help="Split the attempts over epochs; templates evolve in between."
    ),
    friction: str = typer.Option(
        "normal",
        "--friction",
        help="Validation friction: normal (tangential 0.6, torsional 0.02) or hard (0.3, 0.002).",
    ),
    seed: int = typer.Option(0, "--seed", help="Root seed: every random draw of the run derives from it."),
    jobs: Optional[int] = typer.Option(  # noqa: UP045
        None, "--jobs", min=0, help="Validation processes (default or 0: one per core)."
    ),
    device: str = typer.Option("cpu", "--device", help="Alignment device: cpu, cuda or cuda:N."),
    samples: int | None = typer.Option(
        None,
        "--samples",
        min=1,
        help="Alignment samples per object-scale and epoch (default: 256 x the epoch's attempts, 1024 to 8192).",
    ),
    only: Optional[str] = typer.Option(None, "--only", help="Comma-separated object ids."),  # noqa: UP045
    no_evolve: bool = typer.Option(False, "--no-evolve", help="Do not grow the template library."),
    validate_batch: int = typer.Option(
        0,
        "--validate-batch",
        min=0,
        help="Validate consecutive units together once they hold this many attempts (a GPU validator wants thousands; templates then evolve per group).",
    ),
    log: str = typer.Option("mcap", "--log", help="Comma-separated sinks ('' for none)."),
    protocol: Optional[str] = typer.Option(  # noqa: UP045
        None,
        "--protocol",
        help="A named validation protocol: dexgraspbench judges as DexGraspBench does (docs/protocol.md).",
    ),
    aligner: Optional[str] = typer.Option(  # noqa: UP045
        None, "--aligner", help="Registered align stage (`dexonomy stages list`; default: the device's)."
    ),
    refiner: Optional[str] = typer.Option(None, "--refiner", help="Registered refine stage."),  # noqa: UP045
    validator: Optional[str] = typer.Option(None, "--validator", help="Registered validate stage."),  # noqa: UP045
    evolver: Optional[str] = typer.Option(None, "--evolver", help="Registered evolve stage."),  # noqa: UP045
) -> None:
    """Synthesise grasps of the given types: align, refine, validate, evolve; resumable."""
    import json

    from dexonomy_core.cli.align import parse_scales
    from dexonomy_core.errors import ConfigError

    if config is not None:
        try:
            values = dict(json.loads(config.read_text())["synth"])
        except (OSError, ValueError, KeyError) as exc:
            raise ConfigError(
                f"{config}: not a run config.json ({exc})", "pass RUN_DIR/config.json of a dexonomy run"
            ) from None
        given = {
            "hand": hand,
            "types": grasp_type,
            "objects_dir": str(objects) if objects else None,
            "out": str(out) if out else None,
        }
        values.update({k: v for k, v in given.items() if v is not None})
        values["jobs"] = jobs or values.get("jobs") or (os.cpu_count() or 1)
        summary = run_synthesis(values)
        print_summary(summary, f"dexonomy synth (from {config}) -> {values['out']}")
        return
    missing = [
        flag
        for flag, v in (("--hand", hand), ("--type", grasp_type), ("--objects", objects), ("--out", out))
        if v is None
    ]
    if missing:
        raise ConfigError(
            f"missing option(s) {', '.join(missing)}",
            "give them, or --config RUN_DIR/config.json to repeat a run",
        )
    values = {
        "hand": hand, "types": grasp_type, "objects_dir": str(objects), "out": str(out),
        "scales": parse_scales(scales), "attempts": attempts, "epochs": epochs, "friction": friction,
        "seed": seed, "device": device, "samples": samples, "evolve": not no_evolve,
        "validate_batch": validate_batch,
        "objects": [x.strip() for x in only.split(",")] if only else None,
        "sinks": [s for s in log.split(",") if s.strip()],
        "aligner": aligner, "refiner": refiner, "validator": validator, "evolver": evolver,
    }  # fmt: skip
    if jobs:  # 0: one per core, the default (as `objects prepare --jobs 0`)
        values["jobs"] = jobs
    if protocol is not None:
        values["validate"] = {"preset": protocol}
    summary = run_synthesis(values)
    print_summary(summary, f"dexonomy synth {hand} {grasp_type} -> {out}")


def demo_command(
    out: Path = typer.Option(
        Path("runs/demo"), "--out", help="Demo folder: OUT/objects (the objects made) and OUT/run (the run)."
    ),
    attempts: int = typer.Option(4, "--attempts", min=1, help="Attempts per object and scale in each epoch."),
    jobs: Optional[int] = typer.Option(  # noqa: UP045
        None, "--jobs", min=1, help="Worker processes (default: one per core)."
    ),
) -> None:
    """A real synthesis on a bundled default: objects made here (box, cylinder, sphere, mug),
    Allegro fingertip grasps, a few attempts, two epochs — a minute or two on 2 cores. Look at
    the result with `dexonomy stats OUT/run` and `dexonomy render OUT/run`."""
    from rich.console import Console

    from dexonomy_core.demo import make_demo_objects
    from dexonomy_core.hand import load_hand

    console = Console()
    load_hand("allegro")  # a missing hand model is reported before the objects are made
    objects_dir = out / "objects"
    console.print(f"preparing the demo objects in {objects_dir} ...")
    make_demo_objects(objects_dir)
    values = {
        "hand": "allegro", "types": "fingertip", "objects_dir": str(objects_dir), "out": str(out / "run"),
        "scales": [0.04, 0.06], "attempts": attempts, "epochs": 2, "seed": 0,
    }  # fmt: skip
    if jobs is not None:
        values["jobs"] = jobs
    summary = run_synthesis(values)
    print_summary(summary, f"dexonomy demo -> {out / 'run'}")
