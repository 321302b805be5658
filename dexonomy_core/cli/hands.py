"""``dexonomy hands``: placeholder until the hands commands land."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    """Attach the ``hands`` commands to the root app."""
