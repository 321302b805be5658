"""Grasp templates: a hand configuration plus the contacts it is meant to make."""

# ruff: noqa: RUF009  (array()/record() are dataclass field factories, like dataclasses.field)

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dexonomy_core.records.base import Record, RecordError, array, records

PALM_GROUP = "palm"
"""Name of the required-contact group of the palm links."""


@dataclass(frozen=True, eq=False)
class Contact(Record):
    """One hand contact of a template, fixed in its link's frame.

    Attributes:
        link: hand link (MuJoCo body name) that carries the contact.
        point: (3,) float64, metres, link frame: the contact point on the link's surface.
        normal: (3,) float64, unit, link frame: the surface normal pointing OUT of the hand
            (toward the object).
        keypoint: name of the hand description's keypoint it came from, or ``""``.
    """

    link: str
    point: np.ndarray = array(np.float64, (3,), doc="metres, link frame")
    normal: np.ndarray = array(np.float64, (3,), doc="unit vector, link frame, out of the hand")
    keypoint: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        norm = float(np.linalg.norm(self.normal))
        if not np.isfinite(norm) or abs(norm - 1.0) > 1e-6:
            raise RecordError(
                f"contact on {self.link!r} has a normal of length {norm:.6g}", "give a unit normal vector"
            )


@dataclass(frozen=True, eq=False)
class ContactGroup(Record):
    """A required-contact group: a refined grasp must touch (< 2 mm) at least one of ``links``.

    Attributes:
        name: the finger name (``"index"``, ``"thumb"``) or ``"palm"``.
        links: hand links (MuJoCo body names) of the group.
    """

    name: str
    links: tuple[str, ...]


def required_groups_from_contacts(
    contacts: Sequence[Contact], fingers: Mapping[str, Sequence[str]], palm_links: Sequence[str]
) -> tuple[ContactGroup, ...]:
    """The required-contact groups of a template (METHOD.md §0).

    One group per finger that carries at least one contact (all of that finger's links), plus the
    palm group only if a palm link carries a contact. Groups come in the order of ``fingers``
    with the palm last.

    Args:
        contacts: the template's contacts.
        fingers: finger name -> its links (the hand description's order).
        palm_links: the hand's palm links.

    Raises:
        RecordError: a contact sits on a link that belongs to no finger and not to the palm.
    """
    contact_links = {c.link for c in contacts}
    known = {link for links in fingers.values() for link in links} | set(palm_links)
    stray = sorted(contact_links - known)
    if stray:
        raise RecordError(
            f"contacts on {', '.join(stray)} belong to no finger and not to the palm",
            f"use links of the hand description: {', '.join(sorted(known))}",
        )
    groups = [
        ContactGroup(name, tuple(links)) for name, links in fingers.items() if contact_links & set(links)
    ]
    if contact_links & set(palm_links):
        groups.append(ContactGroup(PALM_GROUP, tuple(palm_links)))
    return tuple(groups)


@dataclass(frozen=True, eq=False)
class GraspTemplate(Record):
    """A grasp template: joint configuration + contacts, for one hand and one grasp type.

    The hand root sits at the identity of the template frame (templates say nothing about where
    the object is; the alignment stage finds object poses in the hand root frame).

    Attributes:
        hand: hand name (registry key, ``"allegro"``).
        grasp_type: grasp-type slug (``"1_large_diameter"``) or ``"fingertip"``.
        name: unique template name (the file stem, ``"fingertip_wide"``; evolved ones get a suffix).
        joints: joint name -> angle (radians; metres for a prismatic joint), every actuated
            joint of the hand.
        contacts: the hand contacts the template is meant to make.
        required_groups: groups of which a refined grasp must touch at least one link each.
        n_evo: evolution steps from the human-annotated template (0 for an annotated one).
        parent: name of the template it evolved from (``None`` for an annotated one).
        source: where it came from (a file path, or ``"evolved:<grasp id>"``).
    """

    hand: str
    grasp_type: str
    name: str
    joints: dict[str, float]
    contacts: tuple[Contact, ...] = records(Contact)
    required_groups: tuple[ContactGroup, ...] = records(ContactGroup)
    n_evo: int = 0
    parent: str | None = None
    source: str = ""

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "joints", {str(k): float(v) for k, v in self.joints.items()})
        if self.n_evo < 0:
            raise RecordError(f"template {self.name!r} has n_evo = {self.n_evo}", "n_evo counts from 0")
        if self.n_evo > 0 and not self.parent:
            raise RecordError(f"evolved template {self.name!r} names no parent", "set parent")

    def qpos(self, joint_names: Sequence[str]) -> np.ndarray:
        """(n,) float64 joint angles in the order of ``joint_names`` (e.g. MuJoCo's order).

        Raises:
            RecordError: a name in ``joint_names`` is not in the template (the message lists them).
        """
        missing = [j for j in joint_names if j not in self.joints]
        if missing:
            raise RecordError(
                f"template {self.name!r} has no angle for joint(s) {', '.join(missing)}",
                f"its joints are: {', '.join(self.joints)}",
            )
        return np.array([self.joints[j] for j in joint_names], dtype=np.float64)

    def contact_points(self) -> tuple[list[str], np.ndarray, np.ndarray]:
        """Links, (m, 3) points and (m, 3) normals of the contacts, each in its link's frame."""
        links = [c.link for c in self.contacts]
        pts = np.array([c.point for c in self.contacts], dtype=np.float64).reshape(-1, 3)
        nrm = np.array([c.normal for c in self.contacts], dtype=np.float64).reshape(-1, 3)
        return links, pts, nrm

    def summary(self) -> dict[str, Any]:
        """A short description (no arrays) for tables and logs."""
        return {
            "name": self.name,
            "hand": self.hand,
            "grasp_type": self.grasp_type,
            "contacts": len(self.contacts),
            "groups": [g.name for g in self.required_groups],
            "n_evo": self.n_evo,
            "parent": self.parent,
        }
