"""``dexonomy stages``: the registered stages, and the conformance suite run on any of them."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

stages_app = typer.Typer(help="Registered stages and their conformance check.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(stages_app, name="stages")


@stages_app.command("list")
def list_command() -> None:
    """Every registered stage: kind, name, the plugin that registered it."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.plugins import registries

    table = Table(title="dexonomy stages")
    for col in ("stage", "plugin"):
        table.add_column(col)
    for entry in registries().stages.entries():
        table.add_row(entry.name, entry.source)
    Console().print(table)


@stages_app.command("check")
def check_command(
    stage: str = typer.Argument(..., help="KIND:NAME of a registered stage, e.g. validate:mujoco."),
    hand: str = typer.Option("allegro", "--hand", help="Hand whose templates make the inputs."),
    grasp_type: str = typer.Option("fingertip", "--type", help="Grasp type of the templates used."),
    objects: Optional[Path] = typer.Option(  # noqa: UP045
        None, "--objects", help="Prepared objects (default: the demo objects, made once into the cache)."
    ),
    config: str = typer.Option("{}", "--config", help="The stage's config as JSON."),
    upstream: str = typer.Option(
        "", "--upstream", help="Stages making the input, e.g. align=warp,refine=mujoco (default: built-ins)."
    ),
    seed: int = typer.Option(0, "--seed", help="Seed of the inputs."),
) -> None:
    """Run the conformance suite on a registered stage; exit 1 if a rule breaks."""
    import json

    from rich.console import Console

    from dexonomy_core.conformance import run_checks, standard_input
    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.objects.folder import prepared_object_records
    from dexonomy_core.plugins import registries
    from dexonomy_core.stages import RunContext
    from dexonomy_core.taxonomy import resolve_grasp_types
    from dexonomy_core.templates import TemplateLibrary

    kind, sep, name = stage.partition(":")
    if not sep or not name:
        raise ConfigError(f"{stage!r} is not KIND:NAME", "e.g. dexonomy stages check validate:mujoco")
    try:
        values = json.loads(config)
    except json.JSONDecodeError as exc:
        raise ConfigError(f"--config is not JSON ({exc.msg})", "e.g. --config '{\"jobs\": 1}'") from None
    if not isinstance(values, dict):
        raise ConfigError("--config must be a JSON object", "e.g. --config '{\"jobs\": 1}'")
    try:
        chosen = dict(pair.split("=", 1) for pair in upstream.split(",") if pair.strip())
    except ValueError:
        raise ConfigError(f"--upstream {upstream!r} is not KIND=NAME,...", "e.g. align=warp") from None
    regs = registries()
    factory = regs.stages.get_stage(kind, name)  # an unknown stage lists the registered ones
    loaded = load_hand(hand)
    slugs = [t.slug for t in resolve_grasp_types(grasp_type)]
    library = TemplateLibrary(loaded)
    templates = library.of_types(slugs)
    if objects is None:
        from dexonomy_core.demo import make_demo_objects
        from dexonomy_core.paths import cache_dir

        objects = cache_dir() / "demo-objects"
        make_demo_objects(objects)
    objs = prepared_object_records(objects, None)
    context = RunContext(
        hand=loaded, templates=templates, objects=tuple(objs), objects_dir=objects.resolve(),
        seed=seed, registries=regs,
    )  # fmt: skip
    console = Console()
    console.print(f"checking {kind}:{name} on {hand} {grasp_type} templates, object {objs[0].id} ...")
    make_input = standard_input(kind, context, upstream=chosen)
    outcome = run_checks(factory, make_input, values, context)
    for rule, problem in outcome:
        mark = "[green]ok[/green]  " if not problem else "[red]FAIL[/red]"
        console.print(f"  {mark} {rule}" + (f": {problem}" if problem else ""))
    failed = [rule for rule, problem in outcome if problem]
    if failed:
        console.print(f"[red]{kind}:{name} breaks {len(failed)} of {len(outcome)} rules[/red]")
        raise typer.Exit(1)
    console.print(f"{kind}:{name} passes all {len(outcome)} rules")
