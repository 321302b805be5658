"""``dexonomy render RUN_DIR`` (a run's gallery) and ``dexonomy templates render`` (template PNGs).

Rendering is offscreen: EGL where a GPU exists, OSMesa on the CPU (Debian ``libosmesa6``);
``MUJOCO_GL=egl|osmesa`` forces one. mujoco and Pillow are imported inside the commands.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def _style(width: int, height: int, shadows: bool):
    from dexonomy_core.render import RenderStyle

    return RenderStyle(width=width, height=height, shadows=shadows)


def _check_gl() -> str:
    """Create the offscreen context now (RenderUnavailableError, one line, when none loads)."""
    from dexonomy_core.render.gl import backend_name, gl_context

    gl_context()
    return str(backend_name())


def templates_render_command(
    name: str = typer.Argument(
        ..., help="Template name (file stem), a grasp-type id (all its templates), or a template .yaml file."
    ),
    hand: Optional[str] = typer.Option(  # noqa: UP045
        None, "--hand", help="The hand (default: the one a template file names)."
    ),
    out: Path = typer.Option(..., "--out", help="Folder for the PNGs (<hand>_<template>.png)."),
    width: int = typer.Option(640, "--width", help="Image width, pixels."),
    height: int = typer.Option(480, "--height", help="Image height, pixels."),
    shadows: bool = typer.Option(True, "--shadows/--no-shadows", help="Cast shadows."),
    sheet: bool = typer.Option(
        True, "--sheet/--no-sheet", help="Also a labelled sheet <hand>_templates.png of 2+ templates."
    ),
) -> None:
    """A PNG of each template: the hand at the template joints, contacts (red) and normals (orange)."""
    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.render import render_templates
    from dexonomy_core.templates import load_template, template_file_path

    if hand is None:
        path = template_file_path(name)
        if path is None:
            raise ConfigError(f"no --hand for {name!r}", "give --hand, or the path of a template file")
        hand = load_template(path).hand  # checks the file first: its errors name it
    backend = _check_gl()
    loaded = load_hand(hand)
    for path, seconds in render_templates(loaded, name, out, _style(width, height, shadows), sheet=sheet):
        typer.echo(f"wrote {path} ({seconds:.2f} s, {backend})")


def render_command(
    run_dirs: list[Path] = typer.Argument(
        ..., help="Run folder(s) written by `dexonomy synth --out` (one hand)."
    ),
    out: Optional[Path] = typer.Option(  # noqa: UP045
        None, "--out", help="Folder for <type>.png and contact_sheet.png (default RUN_DIR/gallery)."
    ),
    types: Optional[str] = typer.Option(  # noqa: UP045
        None, "--types", help="Only these grasp types (ids, slugs, groups: '1,17', 'power')."
    ),
    objects: Optional[Path] = typer.Option(  # noqa: UP045
        None, "--objects", help="Prepared objects folder (default: synth.objects_dir of config.json)."
    ),
    width: int = typer.Option(640, "--width", help="Image width, pixels."),
    height: int = typer.Option(480, "--height", help="Image height, pixels."),
    shadows: bool = typer.Option(True, "--shadows/--no-shadows", help="Cast shadows."),
) -> None:
    """One PNG per grasp type (its best validated grasp: success, then lowest penetration, then
    highest CLN) and a labelled contact sheet of all types."""
    from dexonomy_core.render import render_run

    backend = _check_gl()
    out_dir = out if out is not None else run_dirs[0] / "gallery"
    result = render_run(
        run_dirs,
        out_dir,
        types=types,
        objects_dir=objects,
        style=_style(width, height, shadows),
        progress=lambda slug, path, s: typer.echo(f"wrote {path} ({s:.2f} s, {backend})"),
    )
    for slug in result.missing:
        typer.echo(f"no validated grasp of {slug}: an empty cell on the sheet")
    typer.echo(f"wrote {result.sheet} ({len(result.images)} types, {len(result.missing)} without a grasp)")


def register(app: typer.Typer) -> None:
    """Attach ``dexonomy render`` to the root app and ``render`` to ``dexonomy templates`` (once)."""
    from dexonomy_core.cli.templates import templates_app

    for target, command in ((app, render_command), (templates_app, templates_render_command)):
        if not any(c.name == "render" for c in target.registered_commands):  # idempotent
            target.command("render")(command)
