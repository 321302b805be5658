"""The GRASP taxonomy: grasp-type records, the file schema and the one grasp-type resolver.

>>> from dexonomy_core.taxonomy import resolve_grasp_types
>>> [t.slug for t in resolve_grasp_types("17,fingertip")]
['17_index_finger_extension', 'fingertip']

Types come from every file registered through the ``dexonomy_register_taxonomy`` hook (the
built-in ``taxonomy_grasp`` plugin registers ``taxonomy/grasp_types.yaml``). Light imports only
(pydantic, PyYAML); the CLI still imports this package inside its commands.
"""

from dexonomy_core.taxonomy.resolver import (
    Taxonomy,
    UnknownGraspTypeError,
    default_taxonomy,
    load_taxonomy,
    registered_sources,
    registered_template_dirs,
    resolve_grasp_type,
    resolve_grasp_types,
)
from dexonomy_core.taxonomy.schema import (
    FINGERS,
    GROUPS,
    PHALANGES,
    Contacts,
    GraspType,
    GraspTypesFile,
    VirtualFingers,
    load_types_file,
    snake_case,
)

__all__ = [
    "FINGERS",
    "GROUPS",
    "PHALANGES",
    "Contacts",
    "GraspType",
    "GraspTypesFile",
    "Taxonomy",
    "UnknownGraspTypeError",
    "VirtualFingers",
    "default_taxonomy",
    "load_taxonomy",
    "load_types_file",
    "registered_sources",
    "registered_template_dirs",
    "resolve_grasp_type",
    "resolve_grasp_types",
    "snake_case",
]
