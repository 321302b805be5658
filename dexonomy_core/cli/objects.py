"""``dexonomy objects``: placeholder until the objects commands land."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    """Attach the ``objects`` commands to the root app."""
