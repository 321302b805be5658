"""``dexonomy export FORMAT RUN_DIR --out DIR``: a run's grasps in other tools' formats.

``dexonomy export dexgraspbench RUN_DIR --out DIR`` writes
``DIR/graspdata/<object>/<scaleXXX>/<i>.npy`` (docs/protocol.md) for the successful grasps.
"""

from __future__ import annotations

from pathlib import Path

import typer

export_app = typer.Typer(help="Export a run's grasps in other tools' formats.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    """Attach the ``export`` commands to the root app."""
    app.add_typer(export_app, name="export")


@export_app.command("dexgraspbench")
def dexgraspbench_command(
    run_dir: Path = typer.Argument(..., help="A run folder (written by `dexonomy synth --out`)."),
    out: Path = typer.Option(..., "--out", help="Export root; graspdata/ is written in it."),
    objects: Path | None = typer.Option(
        None, "--objects", help="Prepared objects folder (default: the one the run used)."
    ),
    all_grasps: bool = typer.Option(
        False, "--all", help="Export every grasp with its three poses, not only the successes."
    ),
    overwrite: bool = typer.Option(
        False, "--overwrite", help="Replace grasp files already in the --out folder."
    ),
) -> None:
    """DexGraspBench files (obj_path, obj_scale, obj_pose, pregrasp/grasp/squeeze_qpos) of a run."""
    from dexonomy_plugins.export_dexgraspbench import export_dexgraspbench

    report = export_dexgraspbench(
        run_dir, out, objects_dir=objects, successes_only=not all_grasps, overwrite=overwrite
    )
    from collections import Counter

    why = Counter(report.skipped.values()).most_common(3)
    skipped = f"; {len(report.skipped)} skipped: " + ", ".join(f"{n} {r}" for r, n in why) if why else ""
    typer.echo(f"wrote {len(report.files)} grasp files under {out / 'graspdata'}{skipped}")
    if not all_grasps and report.skipped:
        typer.echo("(only successful grasps are exported; --all exports every grasp with its poses)")
