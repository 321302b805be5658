"""Typed records that flow between the pipeline stages, with JSON round-trip.

Every record is a frozen dataclass (:class:`Record`): numpy arrays of documented dtype, shape,
units and frame, read-only after construction; ``to_dict()`` / ``from_dict()`` round-trip
through plain JSON types and ``json_schema()`` describes them for schema'd sinks.

Data flow (METHOD.md §0)::

    AlignmentRequest --align--> AlignmentBatch (N samples) --kept--> [AlignmentCandidate]
        --refine--> [RefinedGrasp] --validate--> [Grasp] (+ ValidationResult) --evolve--> [GraspTemplate]

Quaternions are w, x, y, z everywhere; lengths in metres; angles in radians.
"""

from dexonomy_core.records.alignment import (
    KEPT,
    AlignmentBatch,
    AlignmentCandidate,
    AlignmentRequest,
    SurfaceFocus,
)
from dexonomy_core.records.attempt import ATTEMPT_FIELDS, Attempt
from dexonomy_core.records.base import Record, RecordError, array, record, records
from dexonomy_core.records.grasp import (
    DIRECTIONS,
    Grasp,
    HandPose,
    MeasuredContact,
    RefinedGrasp,
    StageVerdict,
    ValidationResult,
)
from dexonomy_core.records.objects import PreparedObject
from dexonomy_core.records.template import (
    PALM_GROUP,
    Contact,
    ContactGroup,
    GraspTemplate,
    required_groups_from_contacts,
)

__all__ = [
    "ATTEMPT_FIELDS",
    "DIRECTIONS",
    "KEPT",
    "PALM_GROUP",
    "AlignmentBatch",
    "AlignmentCandidate",
    "AlignmentRequest",
    "Attempt",
    "Contact",
    "ContactGroup",
    "Grasp",
    "GraspTemplate",
    "HandPose",
    "MeasuredContact",
    "PreparedObject",
    "Record",
    "RecordError",
    "RefinedGrasp",
    "StageVerdict",
    "SurfaceFocus",
    "ValidationResult",
    "array",
    "record",
    "records",
    "required_groups_from_contacts",
]
