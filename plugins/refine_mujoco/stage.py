"""The ``refine:mujoco`` stage: alignment candidates in, refined grasps (three poses) out.

A candidate names its hand, template, object and scale, and holds the object pose in the hand
root frame (``T_hand_obj``). The stage puts the hand root at the world origin (identity), the
object at ``T_world_obj = T_hand_obj`` (fixed), refines with :class:`~.engine.Refiner` and hands
on a :class:`~dexonomy_core.records.RefinedGrasp` per candidate that passed; every other
candidate is a :class:`~dexonomy_core.stages.Drop` with the failed filter, a one-line reason and
the RefinedGrasp as it stood (its poses and metrics, for the dataset).

Context: in a run the templates and objects come from the run's context (:meth:`open`; its
template library is live, so evolved templates are found too); used alone, the stage is given
them with :meth:`provide` or its constructor. An object not given is read from
``config.objects_dir/<object_id>/`` (else the context's ``objects_dir``). A candidate whose
template, object or hand cannot be found is dropped (filter ``"input"``), never crashing the
batch.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from dexonomy_plugins.refine_mujoco.config import MujocoRefineConfig
from dexonomy_plugins.refine_mujoco.engine import FILTERS, RefineOutcome, Refiner

from dexonomy_core.errors import DexonomyError
from dexonomy_core.records.alignment import AlignmentCandidate
from dexonomy_core.records.grasp import RefinedGrasp
from dexonomy_core.records.objects import PreparedObject
from dexonomy_core.records.template import GraspTemplate
from dexonomy_core.stages.base import BaseStage, Drop, StageConfig, StageResult
from dexonomy_core.stages.context import RunContext


class MujocoRefineStage(BaseStage[Sequence[AlignmentCandidate], list[RefinedGrasp]]):
    """Refinement stage on CPU MuJoCo (one process; deterministic: the seed changes nothing).

    Args:
        config: a :class:`MujocoRefineConfig` or a mapping of its values.
        templates: templates the candidates may name (more with :meth:`provide`).
        objects: prepared objects the candidates may name (more with :meth:`provide`).
        pieces: object id -> convex pieces in the normalised object frame ((V_k, 3) arrays,
            scaled by each candidate's scale), for objects without a folder (primitives).
    """

    kind = "refine"
    name = "mujoco"
    Config = MujocoRefineConfig
    filters = ("input", *FILTERS)

    def __init__(
        self,
        config: Mapping[str, Any] | StageConfig | None = None,
        *,
        templates: Iterable[GraspTemplate] = (),
        objects: Iterable[PreparedObject] = (),
        pieces: Mapping[str, Sequence[np.ndarray]] | None = None,
    ) -> None:
        super().__init__(config)
        self._templates: dict[tuple[str, str], GraspTemplate] = {}
        self._objects: dict[str, PreparedObject] = {}
        self._refiners: dict[str, Refiner] = {}
        self._pieces: dict[tuple[str, float], list[np.ndarray]] = {}
        self._raw_pieces: dict[str, list[np.ndarray]] = {}
        self.provide(templates=templates, objects=objects, pieces=pieces)

    def provide(
        self,
        *,
        templates: Iterable[GraspTemplate] = (),
        objects: Iterable[PreparedObject] = (),
        pieces: Mapping[str, Sequence[np.ndarray]] | None = None,
    ) -> None:
        """Make templates, prepared objects or raw pieces known (later ones replace earlier)."""
        for t in templates:
            self._templates[(t.hand, t.name)] = t
        objects = list(objects)
        changed = {o.id for o in objects} | set(pieces or {})
        for o in objects:
            self._objects[o.id] = o
        for oid, arrays in (pieces or {}).items():
            self._raw_pieces[oid] = [np.asarray(a, dtype=np.float64).reshape(-1, 3) for a in arrays]
        for key in [k for k in self._pieces if k[0] in changed]:
            del self._pieces[key]

    def open(self, context: RunContext) -> None:
        """Refine the run's candidates: its hand, its (live) template library, its objects."""
        super().open(context)
        self.provide(objects=context.objects)
        self._refiners.setdefault(context.hand.name, Refiner(context.hand, self.config))

    # ------------------------------------------------------------------ lookups

    def _refiner(self, hand: str) -> Refiner:
        if hand not in self._refiners:
            from dexonomy_core.hand import load_hand

            self._refiners[hand] = Refiner(load_hand(hand), self.config)
        return self._refiners[hand]

    def _template(self, hand: str, name: str) -> GraspTemplate:
        from dexonomy_core.errors import ConfigError

        template = self._templates.get((hand, name))
        if template is None and self.context is not None and self.context.hand.name == hand:
            with contextlib.suppress(ConfigError):
                template = self.context.template(name)
        if template is None:
            known = sorted(n for h, n in self._templates if h == hand)
            if self.context is not None and self.context.hand.name == hand:
                known = sorted({*known, *(t.name for t in self.context.templates)})
            raise ConfigError(
                f"template {name!r} of hand {hand!r} was not given to the stage",
                f"pass it with provide(templates=...) or the run's library; known: {', '.join(known[:20]) or 'none'}",
            )
        return template

    def _object_pieces(self, object_id: str, scale: float) -> list[np.ndarray]:
        key = (object_id, float(scale))
        if key not in self._pieces:
            from dexonomy_core.errors import ObjectError
            from dexonomy_core.sim.scene import load_convex_pieces

            if object_id in self._raw_pieces:
                self._pieces[key] = [p * float(scale) for p in self._raw_pieces[object_id]]
                return self._pieces[key]
            source: Any = self._objects.get(object_id)
            if source is None:
                objects_dir = self.config.objects_dir or (self.context.objects_dir if self.context else None)
                if objects_dir is None:
                    raise ObjectError(
                        f"object {object_id!r} was not given to the stage",
                        "pass it with provide(objects=...) or set objects_dir",
                    )
                source = Path(objects_dir) / object_id
            self._pieces[key] = load_convex_pieces(source, scale)
        return self._pieces[key]

    # ------------------------------------------------------------------ running

    def refine_candidate(self, c: AlignmentCandidate) -> tuple[RefineOutcome, GraspTemplate]:
        """Refine one candidate (raises DexonomyError on bad input)."""
        template = self._template(c.hand, c.template)
        pieces = self._object_pieces(c.object_id, c.object_scale)
        outcome = self._refiner(c.hand).refine(
            template,
            np.asarray(c.T_hand_obj),
            pieces,
            key=(c.object_id, float(c.object_scale)),
            torque_length=float(c.object_scale),
        )
        return outcome, template

    def run(self, batch: Sequence[AlignmentCandidate]) -> StageResult[list[RefinedGrasp]]:
        kept: list[RefinedGrasp] = []
        drops: list[Drop] = []
        t0 = time.perf_counter()
        for c in batch:
            try:
                outcome, _template = self.refine_candidate(c)
            except DexonomyError as exc:
                drops.append(Drop(c.id, f"input: {exc}", "input"))
                continue
            record = to_record(c, outcome)
            if outcome.passed:
                kept.append(record)
            else:
                drops.append(Drop(c.id, outcome.reason, outcome.filter, record))
        return StageResult.from_items(
            self.kind, self.name, batch, kept, drops, timings={"refine": time.perf_counter() - t0}
        )


def to_record(c: AlignmentCandidate, outcome: RefineOutcome) -> RefinedGrasp:
    """The RefinedGrasp of one candidate's refinement outcome."""
    return RefinedGrasp(
        **c.attempt(),
        T_world_obj=np.asarray(c.T_hand_obj),
        joint_names=outcome.joint_names,
        pregrasp=outcome.pregrasp,
        grasp=outcome.grasp,
        squeeze=outcome.squeeze,
        contacts=outcome.contacts,
        quality=outcome.quality,
        checks=outcome.checks,
        reason=outcome.reason,
        steps=outcome.steps,
    )
