"""``dexonomy plugins``: every loaded plugin, its hooks and where it came from."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    app.command("plugins")(plugins_command)


def plugins_command() -> None:
    """List every loaded plugin, the hooks it implements and its distribution."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.plugins import disabled_plugin_names, plugin_infos, registries

    regs = registries()
    provided: dict[str, list[str]] = {}
    for kind, reg in (("hand", regs.hands), ("stage", regs.stages), ("sink", regs.sinks)):
        for entry in reg.entries():
            provided.setdefault(entry.source, []).append(f"{kind} {entry.name}")
    for tentry in regs.taxonomy.types_files:
        provided.setdefault(tentry.source, []).append(f"types {tentry.name}")
    for tentry in regs.taxonomy.template_dirs:
        provided.setdefault(tentry.source, []).append(f"templates {tentry.item}")

    table = Table(title="dexonomy plugins")
    for col in ("plugin", "distribution", "module", "hooks", "provides"):
        table.add_column(col, overflow="fold")
    for info in plugin_infos():
        dist = f"{info.distribution} {info.version}".strip()
        table.add_row(
            info.name,
            dist,
            info.module,
            "\n".join(h.removeprefix("dexonomy_") for h in info.hooks),
            "\n".join(provided.get(info.name, [])),
        )
    console = Console()
    console.print(table)
    disabled = disabled_plugin_names()
    if disabled:
        from dexonomy_core.plugins import _entry_points

        known = {ep.name for ep in _entry_points()}
        console.print(f"disabled by DEXONOMY_DISABLE_PLUGINS: {', '.join(sorted(disabled & known)) or '-'}")
        unknown = sorted(disabled - known)
        if unknown:
            console.print(
                f"[yellow]DEXONOMY_DISABLE_PLUGINS names no plugin {', '.join(unknown)}[/yellow] "
                f"(plugins: {', '.join(sorted(known))})"
            )
