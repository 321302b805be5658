"""``dexonomy taxonomy``: placeholder until the taxonomy commands land."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    """Attach the ``taxonomy`` commands to the root app."""
