"""Grasp-quality QP (paper §III, METHOD.md §3): single grasps and large batches.

* :func:`grasp_quality` — one grasp, dense (DAQP by default; any ``g``, ``λ``, caps).
* :func:`grasp_quality_batched` — many grasps of the same padded m with a validity mask, the
  g = 0 metric solved exactly (Wolfe's minimum-norm point; NumPy or a Warp kernel on CPU/CUDA).
* :mod:`~dexonomy_core.quality.wrench` — contact frames, the 6-edge wrench basis, torque scaling.

Importing this package pulls in NumPy only; DAQP, Clarabel and Warp are imported where used.
"""

from dexonomy_core.quality.batched import BatchQualityResult, grasp_quality_batched
from dexonomy_core.quality.qp import QualityResult, grasp_quality, wrench_matrix
from dexonomy_core.quality.wrench import (
    EDGES_PER_CONTACT,
    contact_forces,
    primitive_wrenches,
    tangent_frames,
)

__all__ = [
    "EDGES_PER_CONTACT",
    "BatchQualityResult",
    "QualityResult",
    "contact_forces",
    "grasp_quality",
    "grasp_quality_batched",
    "primitive_wrenches",
    "tangent_frames",
    "wrench_matrix",
]
