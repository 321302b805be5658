"""Example plugin: registers ``validate:gravity_first`` (see README.md)."""

from __future__ import annotations

from typing import Any

from dexonomy_core.hookspecs import hookimpl


def _factory(config: Any) -> Any:
    from dexonomy_example_stage.stage import GravityFirstValidator

    return GravityFirstValidator(config)


@hookimpl
def dexonomy_register_stages(registry: Any) -> None:
    """Register ``validate:gravity_first``."""
    registry.add("validate", "gravity_first", _factory)
