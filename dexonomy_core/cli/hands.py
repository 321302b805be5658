"""``dexonomy hands``: list the registered hands and check their descriptions.

``dexonomy hands list`` shows every hand a plugin registered (name, plugin, DoF, actuators,
model source). ``dexonomy hands check [NAME ...]`` loads each hand's MJCF, validates the
description against the real geometry and prints a table; exit status 1 if any check fails
(2 for a description that does not load: one line saying what and where).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import typer

if TYPE_CHECKING:
    from rich.console import Console

    from dexonomy_core.hand.loader import LoadedHand
    from dexonomy_core.registries import CheckResult

hands_app = typer.Typer(help="List and check hand descriptions.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    """Attach the ``hands`` commands to the root app."""
    app.add_typer(hands_app, name="hands")


def _source_text(desc: object) -> str:
    from dexonomy_core.hand.schema import AssetSource, FileSource, MenagerieSource

    model = getattr(desc, "model", None)
    if isinstance(model, MenagerieSource):
        return f"menagerie {model.menagerie}/{model.entry}"
    if isinstance(model, AssetSource):
        return f"asset {model.asset.folder}@{model.asset.commit} ({model.asset.license})"
    if isinstance(model, FileSource):
        return f"file {model.file}"
    return "?"


@hands_app.command("list")
def list_command() -> None:
    """Every registered hand: name, plugin, DoF, actuators, model source."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.errors import DexonomyError
    from dexonomy_core.hand.loader import build_hand, read_description
    from dexonomy_core.plugins import registries

    table = Table(title="dexonomy hands")
    for col in ("name", "plugin", "DoF", "actuators", "model source"):
        table.add_column(col, overflow="fold")
    for entry in registries().hands.entries():
        try:
            desc = read_description(entry.item)
            hand = build_hand(desc, entry.item)
            table.add_row(entry.name, entry.source, str(hand.dof), str(hand.model.nu), _source_text(desc))
        except DexonomyError as exc:
            table.add_row(entry.name, entry.source, "-", "-", f"[red]does not load: {exc}[/red]")
    Console().print(table)


@hands_app.command("check")
def check_command(
    names: list[str] = typer.Argument(
        None, help="Hand names or hand.yaml paths (default: every registered hand)."
    ),
    steps: int = typer.Option(1000, min=1, help="MuJoCo steps of the simulation check."),
    verbose: bool = typer.Option(
        False, "--verbose", "-v", help="Show every row, not only a summary per check."
    ),
) -> None:
    """Load each hand, validate its description against the model, print a table of checks."""
    from rich.console import Console

    from dexonomy_core.plugins import registries

    targets = list(names) if names else registries().hands.names()
    console = Console()
    failed = 0
    for target in targets:
        failed += _check_one(target, steps, verbose, console)
    if failed:
        raise typer.Exit(code=1)


def hand_check_rows(hand: LoadedHand, steps: int = 1000) -> list[CheckResult]:
    """Every row of ``hands check`` for a loaded hand: names, geometry, simulation, plugin hooks."""
    from dexonomy_core.hand.checks import check_simulation, geometric_checks
    from dexonomy_core.plugins import plugin_manager
    from dexonomy_core.registries import CheckResult

    desc = hand.description
    rows = [
        CheckResult(
            "names resolve",
            True,
            f"{len(desc.link_names())} links, {hand.dof} joints, {hand.model.nu} actuators found in the model",
        )
    ]
    rows += geometric_checks(hand)
    rows += check_simulation(hand, steps=steps)
    hook = plugin_manager().hook.dexonomy_check_hand
    for impl in reversed(hook.get_hookimpls()):  # plugin (registration) order
        extra = cast("list[CheckResult] | None", impl.function(hand=hand))
        for row in extra or []:
            rows.append(row)
    return rows


def _check_one(target: str, steps: int, verbose: bool, console: Console) -> int:
    from rich.table import Table

    from dexonomy_core.hand import load_hand

    hand = load_hand(target)
    rows = hand_check_rows(hand, steps=steps)
    table = Table(title=f"hands check {hand.name}  ({hand.yaml_path})")
    for col in ("check", "subject", "result", "detail"):
        table.add_column(col, overflow="fold")
    shown: dict[str, list[CheckResult]] = {}
    for row in rows:
        shown.setdefault(row.check, []).append(row)
    for check, group in shown.items():
        bad = [r for r in group if not r.ok]
        if verbose or len(group) == 1:
            for r in group:
                table.add_row(
                    r.check, r.subject, "[green]ok[/green]" if r.ok else "[red]FAIL[/red]", r.detail
                )
            continue
        for r in bad:
            table.add_row(r.check, r.subject, "[red]FAIL[/red]", r.detail)
        if len(bad) < len(group):
            table.add_row(
                check, f"{len(group) - len(bad)} of {len(group)}", "[green]ok[/green]", "use -v for every row"
            )
    console.print(table)
    n_bad = sum(not r.ok for r in rows)
    verdict = "[green]passed[/green]" if not n_bad else f"[red]{n_bad} check(s) failed[/red]"
    console.print(f"{hand.name}: {len(rows)} checks, {verdict}")
    return int(n_bad > 0)
