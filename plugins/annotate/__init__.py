"""Built-in plugin ``annotate``: the annotation web app (``dexonomy annotate``).

Click a point on an object, pick a grasp type, get validated grasps there in seconds
(:mod:`.grasp_panel`, a client of :class:`dexonomy_core.grasp_at.GraspAtSession`); pose a hand
and place contacts with the mouse to author templates (:mod:`.template_panel`). Served with
viser (extra ``[annotate]``); nothing heavy is imported here (plugins load for ``--help``).
"""

from __future__ import annotations

from pathlib import Path

import typer

from dexonomy_core.hookspecs import hookimpl


def annotate_command(
    hand: str = typer.Option(..., "--hand", help="Registered hand name or hand.yaml path."),
    objects: Path = typer.Option(
        ..., "--objects", help="Folder of prepared objects (`dexonomy objects prepare`)."
    ),
    out: Path = typer.Option(
        Path("annotations"),
        "--out",
        help="Default folder of saved grasps (grasps/) and templates (templates/HAND/).",
    ),
    host: str = typer.Option(
        "127.0.0.1", "--host", help="Interface to serve on; 0.0.0.0 exposes the app to your network."
    ),
    port: int = typer.Option(8080, "--port", min=1, max=65535, help="TCP port (the next free one if taken)."),
    device: str = typer.Option("cpu", "--device", help="Warp device of the alignment."),
    budget_s: float = typer.Option(5.0, "--budget-s", min=0.5, help="Seconds a click may take."),
) -> None:
    """Serve the annotation app: grasps at a clicked point, and template authoring, in the browser."""
    import time

    from dexonomy_core.errors import ConfigError

    try:
        from dexonomy_plugins.annotate.app import AnnotateApp
    except ImportError as exc:  # viser is an extra
        raise ConfigError(
            f"the annotation app needs viser ({exc.name} is missing)", "pip install 'dexonomy[annotate]'"
        ) from None
    with AnnotateApp(
        hand, objects, out_dir=out, host=host, port=port, device=device, budget_s=budget_s
    ) as app:
        typer.echo(f"dexonomy annotate: open {app.url} (Ctrl-C stops it)")
        if host in ("127.0.0.1", "localhost"):
            typer.echo("only this machine can reach it; --host 0.0.0.0 serves it to your network")
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            typer.echo("stopped")


@hookimpl
def dexonomy_register_commands(app: typer.Typer) -> None:
    app.command("annotate")(annotate_command)
