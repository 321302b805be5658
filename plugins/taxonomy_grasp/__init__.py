"""Built-in plugin ``taxonomy_grasp``: the 33 GRASP types, the ``fingertip`` group and the templates.

Registers the bundled ``taxonomy/grasp_types.yaml`` and the ``taxonomy/templates/`` folder
(``<hand>/<slug>[_<variant>].yaml``) through the same hook a third-party plugin would use; both
are found with :func:`dexonomy_core.paths.bundled_dir`, so they work from a checkout and from an
installed wheel.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dexonomy_core.hookspecs import hookimpl
from dexonomy_core.paths import bundled_dir

if TYPE_CHECKING:
    from dexonomy_core.registries import TaxonomyRegistry


@hookimpl
def dexonomy_register_taxonomy(registry: TaxonomyRegistry) -> None:
    """Add the bundled grasp-types file and the bundled template folder."""
    root = bundled_dir("taxonomy")
    registry.add_types_file(root / "grasp_types.yaml")
    registry.add_template_dir(root / "templates")
