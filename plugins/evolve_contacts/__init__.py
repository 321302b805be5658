"""Built-in plugin ``evolve_contacts``: template evolution (METHOD.md §6), stage ``evolve:contacts``.

A validated grasp becomes a new template of the same type: the grasp's joints, and each of
the parent template's contacts moved to a real (measured) contact on the same link when one
lies near it (within ``match_radius_m`` and ``match_angle_deg``), otherwise carried along
unchanged. See :mod:`dexonomy_plugins.evolve_contacts.stage`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import StageRegistry


def make_stage(config: Mapping[str, Any] | None = None) -> Any:
    """Factory registered as ``evolve:contacts`` (bind the template library before running)."""
    from dexonomy_plugins.evolve_contacts.stage import ContactEvolver

    return ContactEvolver(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    registry.add("evolve", "contacts", make_stage, default_for=("cpu", "cuda"))
