"""Object pre-processing: real, messy meshes in; simulation-ready object folders out.

Light to import: the heavy work (trimesh, warp, coacd, scikit-image) is imported inside the
functions that need it. See :mod:`dexonomy_core.objects.folder` for the on-disk layout.
"""

from __future__ import annotations

from dexonomy_core.objects.folder import (
    PreparedObjectFolder,
    list_prepared_objects,
    load_prepared_object,
    read_failures,
)
from dexonomy_core.objects.prepare import PrepareParams, prepare_object

__all__ = [
    "PrepareParams",
    "PreparedObjectFolder",
    "list_prepared_objects",
    "load_prepared_object",
    "prepare_object",
    "read_failures",
]
