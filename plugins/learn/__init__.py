"""Built-in plugin ``learn``: data for learning grasp models (``dexonomy learn``).

``dexonomy learn prepare`` turns runs and builds into a learning set — successful grasps as
arrays, single-view depth point clouds of each object, a split by object (:mod:`.prepare`,
:mod:`.views`). Nothing heavy is imported here (plugins load for ``--help``).
"""

from __future__ import annotations

from pathlib import Path

import typer

from dexonomy_core.hookspecs import hookimpl

learn_app = typer.Typer(
    help="Learning sets for grasp models: grasps, depth views, object splits.", no_args_is_help=True
)


@learn_app.command("prepare")
def prepare_command(
    sources: list[Path] = typer.Argument(
        ..., help="Run or build folders (`dexonomy synth` / `build` --out)."
    ),
    out: Path = typer.Option(..., "--out", help="The learning set's folder (created; views are reused)."),
    objects: Path | None = typer.Option(None, "--objects", help="Prepared objects (default: the runs')."),
    views: int = typer.Option(8, "--views", min=1, help="Depth views per object."),
    points: int = typer.Option(1024, "--points", min=16, help="Points per view."),
    test_fraction: float = typer.Option(0.2, "--test-fraction", min=0.0, max=0.95, help="Objects held out."),
    seed: int = typer.Option(0, "--seed"),
) -> None:
    """Successful grasps as arrays, single-view point clouds of each object, a split by object."""
    from dexonomy_plugins.learn.prepare import prepare_learning_set

    meta = prepare_learning_set(
        sources, out, objects_dir=objects, views=views, points=points, test_fraction=test_fraction, seed=seed
    )
    typer.echo(
        f"{meta['grasps']} grasps of {meta['objects']} objects ({', '.join(meta['types'])}), "
        f"{views} views x {points} points each; wrote {out}"
    )


@hookimpl
def dexonomy_register_commands(app: typer.Typer) -> None:
    app.add_typer(learn_app, name="learn")
