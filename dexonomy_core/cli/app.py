"""Root of the ``dexonomy`` CLI.

Start-up must stay instant (``tools/bench/startup.py``): this module and the per-noun command
modules import only typer and the light core; mujoco, warp, pinocchio and coal are imported
inside the command functions that need them.
"""

from __future__ import annotations

import errno
import importlib
import os
import sys
from typing import Any

import typer

from dexonomy_core import __version__
from dexonomy_core.errors import DexonomyError

# Core command modules (dexonomy_core.cli.<name>), each exposing register(app).
CORE_COMMAND_MODULES = (
    "plugins",
    "hands",
    "taxonomy",
    "objects",
    "templates",
    "align",
    "synth",
    "grasp_at",
    "build",
    "stats",
    "report",
    "export",
    "render",
    "validate",
    "stages",
)

app = typer.Typer(
    name="dexonomy",
    help="Synthesise dexterous grasps of every GRASP-taxonomy type, for any object and any hand.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"dexonomy {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Show the version."
    ),
) -> None:
    """Synthesise dexterous grasps of every GRASP-taxonomy type, for any object and any hand."""


def _tidy_help() -> None:
    """Help as click writes it: a flag shows no ``<bool>``, an argument reads ``RUN_DIR`` (not
    ``{run_dir}``) in the usage line."""
    from typer import core

    if getattr(core, "_dexonomy_tidy", False):
        return
    display_type = core.TyperOption.display_type_rich

    def display_type_rich(self: core.TyperOption, ctx: Any) -> str | None:
        return None if self.is_flag and not self.count else display_type(self, ctx)

    def usage_name(self: core.TyperArgument) -> str:
        name = (self.metavar or self.name or "").upper()
        name = name if self.required else f"[{name}]"
        return name + ("..." if self.nargs != 1 else "")

    core.TyperOption.display_type_rich = display_type_rich  # type: ignore[method-assign]
    core.TyperArgument._usage_display_name = usage_name  # type: ignore[method-assign]
    rich_name = core.TyperArgument._rich_display_name
    core.TyperArgument._rich_display_name = lambda self: rich_name(self).upper()  # type: ignore[method-assign]
    core._dexonomy_tidy = True  # type: ignore[attr-defined]


def build_app() -> typer.Typer:
    """Attach the core commands and every plugin's commands to the root app (once)."""
    if getattr(app, "_dexonomy_built", False):
        return app
    _tidy_help()
    for name in CORE_COMMAND_MODULES:
        module = importlib.import_module(f"dexonomy_core.cli.{name}")
        module.register(app)
    from dexonomy_core.plugins import plugin_manager

    plugin_manager().hook.dexonomy_register_commands(app=app)
    app._dexonomy_built = True  # type: ignore[attr-defined]
    return app


def debug_enabled() -> bool:
    return os.environ.get("DEXONOMY_DEBUG", "") not in ("", "0", "false", "no")


def report_error(exc: DexonomyError) -> None:
    """One line on stderr: what is wrong and what to do."""
    typer.secho(f"error: {exc}", fg=typer.colors.RED, err=True)


def name_glfw_library() -> None:
    """Point pyGLFW at the library it bundles (``PYGLFW_LIBRARY``), the one it would pick.

    MuJoCo imports pyGLFW when ``MUJOCO_GL`` is unset, and pyGLFW then starts a Python child per
    candidate library to read its version: a command killed meanwhile leaves that child to print
    a BrokenPipeError traceback, and every command pays the child's start. A user's own
    ``PYGLFW_LIBRARY`` or ``MUJOCO_GL`` backend is left alone."""
    import importlib.util
    from pathlib import Path

    if sys.platform != "linux" or os.environ.get("PYGLFW_LIBRARY"):
        return
    if os.environ.get("MUJOCO_GL", "").strip().lower() not in ("", "glfw"):
        return
    spec = importlib.util.find_spec("glfw")
    if spec is None or not spec.submodule_search_locations:
        return
    variant = "wayland" if os.environ.get("XDG_SESSION_TYPE") == "wayland" else "x11"
    library = Path(next(iter(spec.submodule_search_locations))) / variant / "libglfw.so"
    if library.is_file():
        os.environ["PYGLFW_LIBRARY"] = str(library)


def main(argv: list[str] | None = None) -> None:
    """Console-script entry point: run the CLI, turning DexonomyError into one line + exit 2."""
    name_glfw_library()
    try:
        build_app()
        app(args=argv, prog_name="dexonomy", standalone_mode=True)
    except DexonomyError as exc:
        if debug_enabled():
            raise
        report_error(exc)
        sys.exit(2)
    except OSError as exc:
        if debug_enabled() or exc.errno not in (errno.ENOSPC, errno.EDQUOT):
            raise
        from pathlib import Path

        from dexonomy_core.errors import disk_full_error

        report_error(disk_full_error(Path(exc.filename).parent if exc.filename else Path.cwd()))
        sys.exit(2)


if __name__ == "__main__":  # pragma: no cover
    main()
