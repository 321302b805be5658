"""``dexonomy taxonomy``: the GRASP types as a table; ``dexonomy taxonomy show ID`` for one in full.

Both go through :func:`dexonomy_core.taxonomy.resolve_grasp_types`, so they accept every id form
(number, slug, name, ``fingertip``, a group, ``all``, comma lists). The taxonomy package is
imported inside the commands, keeping ``dexonomy --help`` free of pydantic.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import typer

if TYPE_CHECKING:
    from rich.console import Console

    from dexonomy_core.taxonomy import GraspType, Taxonomy

IDS_HELP = (
    "grasp types: a number (17), slug (17_index_finger_extension), name ('Index Finger Extension'), "
    "template group (fingertip), group (power, intermediate, precision, all), or several joined by commas"
)


def register(app: typer.Typer) -> None:
    """Attach the ``taxonomy`` commands to the root app."""
    taxonomy_app = typer.Typer(
        help="The GRASP taxonomy (Feix et al. 2016): 33 grasp types and the template groups.",
        invoke_without_command=True,
        no_args_is_help=False,
    )
    taxonomy_app.callback(invoke_without_command=True)(taxonomy_table)
    taxonomy_app.command("show")(taxonomy_show)
    app.add_typer(taxonomy_app, name="taxonomy")


def taxonomy_table(
    ctx: typer.Context,
    types: str = typer.Option("all", "--types", "-t", help=f"Which to list; {IDS_HELP}."),
) -> None:
    """List the grasp types of the GRASP taxonomy as a table (default: all 33)."""
    if ctx.invoked_subcommand is not None:
        return
    from rich import box
    from rich.table import Table

    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_types

    tax = default_taxonomy()
    selected = resolve_grasp_types(types, tax)
    console = _console()
    narrow = console.width < 130  # the slug carries the name: drop the name column on narrow terminals
    title = f"GRASP taxonomy: {len(selected)} grasp type{'s' if len(selected) != 1 else ''}"
    if narrow:
        table = Table(title=title, box=box.SIMPLE_HEAD, padding=(0, 0), pad_edge=False, collapse_padding=True)
    else:
        table = Table(title=title, box=box.HEAVY_HEAD)
    table.add_column("#", justify="right")
    table.add_column("slug", no_wrap=True)
    if not narrow:
        table.add_column("name")
    for col in ("group", "opp." if narrow else "opposition", "thumb"):
        table.add_column(col)
    table.add_column("VF1 / VF2", no_wrap=True)
    table.add_column("contacts", overflow="fold")
    for t in selected:
        cells = [
            str(t.number) if t.number is not None else "-",
            t.slug,
            *([] if narrow else [t.name]),
            t.group or "(template group)",
            t.opposition or "-",
            (t.thumb[:3] + "." if narrow else t.thumb) if t.thumb else "-",
            str(t.virtual_fingers) if t.virtual_fingers else "-",
            t.contacts.short().replace(" ", "").replace("palm", "palm ") if narrow else t.contacts.short(),
        ]
        table.add_row(*cells)
    counts = {g: sum(1 for t in selected if t.group == g) for g in ("power", "intermediate", "precision")}
    table.caption = " · ".join(f"{g} {n}" for g, n in counts.items() if n) + (
        "   contacts: palm, T(humb) I(ndex) M(iddle) R(ing) L(ittle)"
    )
    console.print(table)
    unlisted = [t for t in tax.template_groups if t not in selected]
    if unlisted:
        names = ", ".join(t.slug for t in unlisted)
        console.print(
            f"Template groups outside the taxonomy (not in 'all'): {names} — "
            f"e.g. `dexonomy taxonomy show {unlisted[0].slug}`."
        )


def taxonomy_show(
    grasp_type: str = typer.Argument(..., metavar="ID", help=f"The {IDS_HELP}."),
) -> None:
    """Show grasp types in full: classification, virtual fingers, expected contacts, source."""
    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_types

    tax = default_taxonomy()
    console = _console()
    for t in resolve_grasp_types(grasp_type, tax):
        _show_one(console, tax, t)


def _show_one(console: Console, tax: Taxonomy, t: GraspType) -> None:
    from rich.table import Table

    from dexonomy_core.taxonomy import FINGERS

    grid = Table(title=t.label, show_header=False, title_justify="left")
    grid.add_column("field", style="bold")
    grid.add_column("value")
    grid.add_row("number", str(t.number) if t.number is not None else "- (template group, not in 'all')")
    grid.add_row("slug", t.slug)
    grid.add_row("name", t.name)
    if t.aliases:
        grid.add_row("aliases", ", ".join(t.aliases))
    grid.add_row("group", t.group or "- (outside the taxonomy)")
    grid.add_row("opposition", t.opposition or "-")
    grid.add_row("thumb", t.thumb or "-")
    if t.virtual_fingers:
        grid.add_row("VF1", _vf_text(t.virtual_fingers.vf1))
        grid.add_row("VF2", _vf_text(t.virtual_fingers.vf2))
    grid.add_row("palm in contact", "yes" if t.contacts.palm else "no")
    for finger in FINGERS:
        links = t.contacts.phalanges(finger)
        grid.add_row(f"{finger} in contact", ", ".join(links) if links else "no")
    grid.add_row("contacts (short)", t.contacts.detail())
    if t.notes:
        grid.add_row("notes", t.notes)
    ids = [str(t.number), t.slug, repr(t.name)] if t.number is not None else [t.slug]
    grid.add_row("select with", ", ".join(ids))
    grid.add_row("defined in", tax.origins.get(t.slug, "?"))
    console.print(grid)


def _vf_text(value: str) -> str:
    if value == "palm":
        return "palm"
    names = ("thumb", "index", "middle", "ring", "little")
    lo, _, hi = value.partition("-")
    digits = range(int(lo), int(hi or lo) + 1)
    return f"{value} ({', '.join(names[d - 1] for d in digits)})"


def _console() -> Console:
    from rich.console import Console

    return Console()
