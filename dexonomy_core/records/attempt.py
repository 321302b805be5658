"""The identity of one grasp attempt, shared by every record that follows it through the stages."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from dexonomy_core.records.base import Record

ATTEMPT_FIELDS = ("id", "hand", "object_id", "object_scale", "template", "grasp_type")
"""The fields of :class:`Attempt`, in declaration order."""


@dataclass(frozen=True, eq=False)
class Attempt(Record):
    """Which attempt a record belongs to: one alignment sample of one template on one object.

    Attributes:
        id: the attempt's id, ``f"{batch_id}:{sample_id}"`` of its alignment sample; unique in a
            run and kept by every later record.
        hand: hand name.
        object_id: prepared object id.
        object_scale: metres per normalised unit of the prepared object.
        template: template name; the hand starts at its joints.
        grasp_type: the template's grasp-type slug.
    """

    id: str
    hand: str
    object_id: str
    object_scale: float
    template: str
    grasp_type: str

    def attempt(self) -> dict[str, Any]:
        """The identity fields as keyword arguments, to build the next stage's record."""
        return {name: getattr(self, name) for name in ATTEMPT_FIELDS}
