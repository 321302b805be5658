"""Built-in hands: registers every ``hands/<name>/hand.yaml`` bundled with dexonomy.

Registered through the entry point ``hands_builtin`` in pyproject.toml, exactly as a third-party
package would register its own hands. Only paths are registered here (cheap: this runs for
every command); the YAML is validated when the hand is loaded.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import HandRegistry


@hookimpl
def dexonomy_register_hands(registry: HandRegistry) -> None:
    """Register each bundled ``hands/<name>/hand.yaml`` under its folder name."""
    from dexonomy_core.paths import bundled_dir

    for yaml_path in sorted(bundled_dir("hands").glob("*/hand.yaml")):
        registry.add(yaml_path.parent.name, yaml_path)
