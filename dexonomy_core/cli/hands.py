"""``dexonomy hands``: list the registered hands and check their descriptions.

``dexonomy hands list`` shows every hand a plugin registered (name, plugin, DoF, actuators,
model source). ``dexonomy hands check [NAME ...]`` loads each hand's MJCF, validates the
description against the real geometry and prints a table; exit status 1 if any check fails
(2 for a description that does not load: one line saying what and where).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Optional, cast

import typer

if TYPE_CHECKING:
    from rich.console import Console

    from dexonomy_core.hand.loader import LoadedHand
    from dexonomy_core.registries import CheckResult

hands_app = typer.Typer(help="List and check hand descriptions.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    """Attach the ``hands`` commands and ``add-hand`` to the root app."""
    app.add_typer(hands_app, name="hands")
    app.command("add-hand")(add_hand_command)


def add_hand_command(
    name: str = typer.Argument(..., help="The new hand's name (lower-case, e.g. leap)."),
    menagerie: Optional[str] = typer.Option(  # noqa: UP045
        None, "--menagerie", help="A MuJoCo Menagerie robot (e.g. leap_hand); fetched and cached."
    ),
    entry: str = typer.Option("right_hand", "--entry", help="The Menagerie robot's entry (MJCF)."),
    model: Optional[Path] = typer.Option(None, "--model", help="Or an MJCF file of the hand."),  # noqa: UP045
    palm: Optional[str] = typer.Option(  # noqa: UP045
        None, "--palm", help="The palm body, if not the body where the finger chains branch."
    ),
    out: Optional[Path] = typer.Option(  # noqa: UP045
        None, "--out", help="The plugin package folder to write (default ./dexonomy-hand-NAME)."
    ),
    force: bool = typer.Option(False, "--force", help="Write into an existing folder."),
    steps: int = typer.Option(1000, min=1, help="MuJoCo steps of the simulation check."),
) -> None:
    """Onboard a new hand: infer its fingers and palm from the model, derive the geometry
    (palm frame, keypoints, skeleton) from its collision geoms, write a plugin package that
    registers it, and run `hands check` on it."""
    from rich.console import Console

    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand.onboard import (
        describe_hand,
        infer_structure,
        load_model,
        package_names,
        write_hand_package,
    )
    from dexonomy_core.registries import normalise_name

    if normalise_name(name) != name or not name.isidentifier():
        raise ConfigError(
            f"hand name {name!r} is not a lower-case identifier", f"e.g. {normalise_name(name)}"
        )
    if (menagerie is None) == (model is None):
        raise ConfigError(
            "give the model: --menagerie ROBOT or --model FILE (one of them)", "e.g. --menagerie leap_hand"
        )
    source = {"menagerie": menagerie, "entry": entry} if menagerie else {"file": str(model.resolve())}  # type: ignore[union-attr]
    out = out or Path(package_names(name)[0])
    if out.exists() and any(out.iterdir()) and not force:
        raise ConfigError(f"{out} exists and is not empty", "pass --force to write into it, or another --out")
    console = Console()
    structure = infer_structure(load_model(source), palm)
    console.print(f"palm: {structure.palm}")
    for finger, links in structure.fingers.items():
        console.print(f"  {finger}: {', '.join(links)}")
    what = f"MuJoCo Menagerie {menagerie} ({entry})" if menagerie else f"{model}"
    _, module = package_names(name)
    description, added = describe_hand(
        name,
        source,
        structure,
        f"{name}, onboarded by dexonomy add-hand from {what}.",
        out / module / "hands" / name,
    )
    notes = [*structure.notes, *added]
    hand_yaml = write_hand_package(out, name, description, notes)
    for note in notes:
        console.print(f"[yellow]note:[/yellow] {note}")
    console.print(f"wrote {hand_yaml} and the plugin package {out}")
    failed = _check_one(str(hand_yaml), steps, False, console)
    template_dir = out / module / "templates" / name
    starter = _write_starter_template(hand_yaml, template_dir, console) if not failed else None
    dist, _ = package_names(name)
    console.print(
        "next:\n"
        f"  pip install -e {out}                      # registers the hand {name!r} ({dist})\n"
        f"  dexonomy hands check {name}\n"
        + (
            f"  dexonomy templates render {starter} --out renders/   # look at the starter template\n"
            if starter
            else ""
        )
        + f"  dexonomy templates new --hand {name} --type 1 ... --out {template_dir / '1_large_diameter.yaml'}\n"
        f"  dexonomy synth --hand {name} --type fingertip --objects OBJECTS --out RUN"
    )
    if failed:
        raise typer.Exit(code=1)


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
    loaded = broken = 0
    for entry in registries().hands.entries():
        try:
            desc = read_description(entry.item)
            hand = build_hand(desc, entry.item)
            table.add_row(entry.name, entry.source, str(hand.dof), str(hand.model.nu), _source_text(desc))
            loaded += 1
        except DexonomyError as exc:
            table.add_row(entry.name, entry.source, "-", "-", f"[red]does not load: {exc}[/red]")
            broken += 1
    Console().print(table)
    if broken and not loaded:
        raise typer.Exit(code=1)  # not one hand usable: a script must see it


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


def _write_starter_template(hand_yaml: Path, template_dir: Path, console: Console) -> Path | None:
    """The starter fingertip templates of a new hand (every tip pad on a virtual sphere, three
    sizes), checked and written into ``template_dir``; the first one's path, or None (with a
    note) when none can be made."""
    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import template_to_yaml
    from dexonomy_core.templates.starter import starter_fingertip_templates

    made, skipped = starter_fingertip_templates(load_hand(hand_yaml))  # each failure is in skipped
    for why in skipped:
        console.print(f"[yellow]note:[/yellow] no starter template {why}")
    paths = []
    for template in made:
        path = template_dir / f"{template.name}.yaml"
        path.write_text(
            "# Written by `dexonomy add-hand`: a starter template (tip pads on a virtual sphere in front of\n"
            "# the palm) so that `synth --type fingertip` runs; replace it with annotated ones.\n"
            + template_to_yaml(template, notes="starter fingertip template of dexonomy add-hand")
        )
        paths.append(path)
    if paths:
        console.print(
            f"wrote {len(paths)} starter fingertip templates in {template_dir}: synth --type fingertip can run"
        )
    return paths[0] if paths else None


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
