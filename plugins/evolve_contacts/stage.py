"""The ``evolve:contacts`` stage: validated grasps -> new templates (METHOD.md §6, paper §IV-E).

Rules, applied to each grasp of the batch in order (deterministic; no randomness):

1. the grasp must be a validated success with a grasp pose (else dropped, ``not_success`` /
   ``no_pose``), its template must be in the bound library (``unknown_template``) and of the
   same grasp type (``type_mismatch``);
2. the parent must be eligible: ``parent.n_evo <= max_parent_n_evo`` (default 2, so templates
   are at most 3 evolution steps from the annotated one; ``depth``);
3. the library must have room: evolved templates in the library plus those made in this batch
   stay below ``max_evolved`` (``library_full``);
4. the new template has the grasp's joint angles (joints the grasp does not name keep the
   parent's), and each parent contact is **updated** to a measured contact of the grasp on the
   same link that is a real contact (signed distance ≤ ``contact_distance_m``), lies within
   ``match_radius_m`` of the parent contact's point and whose normal is within
   ``match_angle_deg`` of the parent contact's normal (both in the link frame, so joint changes
   do not matter); pairs are matched greedily, closest first, each measured contact used at
   most once (``unique_matches``). A contact with no such match is **carried along**
   unchanged. Required-contact groups are the parent's (contacts never change link);
5. name ``<parent>~e<k>`` with the smallest k ≥ 1 not already a name in the library or the
   batch; ``n_evo = parent.n_evo + 1``; ``parent`` set; ``source = "evolved:<grasp id>"``.

The stage does not change the library: the orchestrator adds the output templates to it (so
that a run killed before a unit is committed never leaves templates of lost grasps behind).
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from dexonomy_core.errors import StageError
from dexonomy_core.records import Contact, Grasp, GraspTemplate
from dexonomy_core.stages import BaseStage, Drop, StageConfig, StageResult


class EvolveContactsConfig(StageConfig):
    """Configuration of ``evolve:contacts``.

    Attributes:
        match_radius_m: a measured contact updates a template contact only within this
            distance of it, metres, link frame (reference code: 3 cm).
        match_angle_deg: ... and only if their normals differ by at most this angle, degrees
            (reference code: 45°).
        contact_distance_m: measured contacts farther from the object than this (signed
            distance, metres) are not real contacts; ``None`` accepts every measured contact.
        max_parent_n_evo: templates with ``n_evo`` above this never become parents (2).
        max_evolved: evolved templates the library may hold (reference code: 1024).
        unique_matches: a measured contact updates at most one template contact.
    """

    match_radius_m: float = Field(0.03, gt=0)
    match_angle_deg: float = Field(45.0, gt=0, le=180)
    contact_distance_m: float | None = Field(0.002)
    max_parent_n_evo: int = Field(2, ge=0)
    max_evolved: int = Field(1024, ge=0)
    unique_matches: bool = True


@dataclass(frozen=True)
class ContactUpdate:
    """How one parent contact became the child's.

    Attributes:
        index: the contact's index in the parent.
        link: its link.
        updated: True if moved to a measured contact, False if carried along.
        distance_m: distance to the matched measured contact (NaN if carried).
        angle_deg: normal angle to it (NaN if carried).
    """

    index: int
    link: str
    updated: bool
    distance_m: float = float("nan")
    angle_deg: float = float("nan")


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else v


def match_contacts(
    template: GraspTemplate, grasp: Grasp, config: EvolveContactsConfig
) -> tuple[tuple[Contact, ...], list[ContactUpdate]]:
    """The child's contacts: each parent contact moved to a near real contact on its link, or kept.

    Args:
        template: the parent template (contacts in link frames).
        grasp: the validated grasp (``contacts``: measured, link frames).
        config: thresholds.

    Returns:
        ``(contacts, updates)``: the child's contacts in the parent's order, and one
        :class:`ContactUpdate` per contact.
    """
    cos_max = math.cos(math.radians(config.match_angle_deg))
    measured = [
        m
        for m in grasp.contacts
        if config.contact_distance_m is None
        or (math.isfinite(m.distance) and m.distance <= config.contact_distance_m)
    ]
    pairs: list[tuple[float, int, int, float]] = []
    for i, c in enumerate(template.contacts):
        for j, m in enumerate(measured):
            if m.link != c.link:
                continue
            d = float(np.linalg.norm(np.asarray(m.point_link) - c.point))
            cos = float(np.dot(_unit(np.asarray(m.normal_link)), c.normal))
            if d <= config.match_radius_m and cos >= cos_max - 1e-12:
                pairs.append((d, i, j, math.degrees(math.acos(max(-1.0, min(1.0, cos))))))
    pairs.sort()
    chosen: dict[int, tuple[int, float, float]] = {}
    used: set[int] = set()
    for d, i, j, angle in pairs:
        if i in chosen or (config.unique_matches and j in used):
            continue
        chosen[i] = (j, d, angle)
        used.add(j)
    contacts: list[Contact] = []
    updates: list[ContactUpdate] = []
    for i, c in enumerate(template.contacts):
        if i in chosen:
            j, d, angle = chosen[i]
            m = measured[j]
            contacts.append(
                Contact(
                    link=c.link,
                    point=np.asarray(m.point_link, float),
                    normal=_unit(np.asarray(m.normal_link, float)),
                )
            )
            updates.append(ContactUpdate(i, c.link, True, d, angle))
        else:
            contacts.append(c)
            updates.append(ContactUpdate(i, c.link, False))
    return tuple(contacts), updates


def evolved_name(parent: str, taken: set[str]) -> str:
    """``<parent>~e<k>`` with the smallest k >= 1 not in ``taken``."""
    k = 1
    while f"{parent}~e{k}" in taken:
        k += 1
    return f"{parent}~e{k}"


def evolve_template(
    parent: GraspTemplate, grasp: Grasp, name: str, config: EvolveContactsConfig
) -> tuple[GraspTemplate, list[ContactUpdate]]:
    """The template a validated grasp makes from its parent (rule 4 and 5 of the module doc)."""
    if grasp.grasp is None:
        raise StageError(f"grasp {grasp.id!r} has no grasp pose", "evolve only refined, validated grasps")
    joints = dict(parent.joints)
    for jn, q in zip(grasp.joint_names, grasp.grasp.qpos, strict=True):
        if jn in joints:
            joints[jn] = float(q)
    contacts, updates = match_contacts(parent, grasp, config)
    child = GraspTemplate(
        hand=parent.hand,
        grasp_type=parent.grasp_type,
        name=name,
        joints=joints,
        contacts=contacts,
        required_groups=parent.required_groups,
        n_evo=parent.n_evo + 1,
        parent=parent.name,
        source=f"evolved:{grasp.id}",
    )
    return child, updates


class _Library:
    """A read-only view of what the stage was bound to (TemplateLibrary, mapping or templates)."""

    def __init__(self, templates: Any) -> None:
        self.source = templates

    def _all(self) -> dict[str, GraspTemplate]:
        src = self.source
        if isinstance(src, Mapping):
            return dict(src)
        return {t.name: t for t in src}  # TemplateLibrary and sequences iterate over templates

    def snapshot(self) -> dict[str, GraspTemplate]:
        return self._all()


class ContactEvolver(BaseStage[Sequence[Grasp], list[GraspTemplate]]):
    """Stage ``evolve:contacts``: validated grasps -> new templates (see the module docstring).

    Args:
        config: :class:`EvolveContactsConfig` values.
        templates: the template library to find parents in and to keep names unique against (a
            :class:`~dexonomy_core.templates.TemplateLibrary`, a name -> template mapping, or an
            iterable of templates); read afresh on every run, so a growing library is seen.
            Can also be given later with :meth:`bind`; in a run, :meth:`open` binds the run's
            library.
    """

    kind = "evolve"
    name = "contacts"
    Config = EvolveContactsConfig

    def __init__(
        self, config: Mapping[str, Any] | StageConfig | None = None, *, templates: Any = None
    ) -> None:
        super().__init__(config)
        self._library = _Library(templates) if templates is not None else None

    def bind(self, templates: Any) -> ContactEvolver:
        """Use ``templates`` (library, mapping or iterable) as the parents; returns self."""
        self._library = _Library(templates)
        return self

    def open(self, context: Any) -> None:
        """Find parents in the run's (live) template library."""
        super().open(context)
        self.bind(context.templates)

    def run(self, batch: Sequence[Grasp]) -> StageResult[list[GraspTemplate]]:
        cfg: EvolveContactsConfig = self.config
        t0 = time.perf_counter()
        items = list(batch)
        if items and self._library is None:
            raise StageError(
                "stage evolve:contacts has no template library",
                "open it with the run's context, or call stage.bind(library) before running it",
            )
        library = self._library.snapshot() if self._library is not None else {}
        taken = set(library)
        n_evolved = sum(1 for t in library.values() if t.n_evo > 0)
        kept: list[GraspTemplate] = []
        drops: list[Drop] = []
        updates: dict[str, list[dict[str, Any]]] = {}
        for g in items:
            parent = library.get(g.template)
            if not g.success:
                drops.append(Drop(g.id, "not a validated success", "not_success", None))
            elif g.grasp is None or not g.joint_names:
                drops.append(Drop(g.id, "has no grasp pose", "no_pose", None))
            elif parent is None:
                drops.append(
                    Drop(g.id, f"template {g.template!r} is not in the library", "unknown_template", None)
                )
            elif parent.grasp_type != g.grasp_type:
                drops.append(
                    Drop(
                        g.id,
                        f"grasp is {g.grasp_type} but template {parent.name!r} is {parent.grasp_type}",
                        "type_mismatch",
                        None,
                    )
                )
            elif parent.n_evo > cfg.max_parent_n_evo:
                drops.append(
                    Drop(
                        g.id,
                        f"template {parent.name!r} has n_evo {parent.n_evo} (parents need n_evo <= {cfg.max_parent_n_evo})",
                        "depth",
                        None,
                    )
                )
            elif n_evolved + len(kept) >= cfg.max_evolved:
                drops.append(
                    Drop(
                        g.id,
                        f"the library holds {cfg.max_evolved} evolved templates (max_evolved)",
                        "library_full",
                        None,
                    )
                )
            else:
                name = evolved_name(parent.name, taken)
                child, ups = evolve_template(parent, g, name, cfg)
                taken.add(name)
                kept.append(child)
                updates[name] = [u.__dict__ for u in ups]
        result = StageResult.from_items(self.kind, self.name, items, kept, drops, one_to_one=False)
        result.timings["evolve"] = time.perf_counter() - t0
        result.detail = {"updates": updates}
        return result


def evolved_only(templates: Iterable[GraspTemplate]) -> list[GraspTemplate]:
    """The evolved templates (``n_evo > 0``) of an iterable, in order."""
    return [t for t in templates if t.n_evo > 0]
