"""The ``validate:mujoco`` stage: RefinedGrasp records in, validated Grasp records out."""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mujoco.batch import (
    ValidationJob,
    ValidationPool,
    ValidatorCache,
    validate_jobs,
)
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.engine import ValidationOutcome

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import Grasp, RefinedGrasp, StageVerdict
from dexonomy_core.stages.base import BaseStage, Drop, StageResult


class MujocoValidateStage(BaseStage[Sequence[RefinedGrasp], list[Grasp]]):
    """Validate refined grasps on CPU MuJoCo (docs/protocol.md); see :class:`MujocoValidateConfig`.

    Every input is either kept (a successful :class:`Grasp`) or dropped with the failed
    :class:`Grasp` as the drop's record (``filter``: ``penetration``, ``displacement``,
    ``rotation``, ``unstable`` or ``input``). Objects are read from
    ``<config.objects_dir>/<object_id>/`` (default: the run context's ``objects_dir``).
    """

    kind = "validate"
    name = "mujoco"
    Config = MujocoValidateConfig

    def __init__(self, config: Any = None) -> None:
        super().__init__(config)
        self._cache = ValidatorCache(self.config)
        self._pool: ValidationPool | None = None

    def open(self, context: Any) -> None:
        """Judge the run's grasps: its objects folder unless the config names one."""
        super().open(context)
        if not self.config.objects_dir and context.objects_dir is not None:
            self.config = self.config.model_copy(update={"objects_dir": str(context.objects_dir)})
            self._cache = ValidatorCache(self.config)

    def close(self) -> None:
        """Stop the worker processes kept for this stage's batches."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None

    def _workers(self) -> ValidationPool | None:
        """The stage's worker processes (``jobs > 1``; their processes start when a batch first
        needs them) kept for the following batches: a run calls the stage once per object-scale."""
        if self.config.jobs > 1 and self._pool is None:
            self._pool = ValidationPool(self.config, self.config.jobs)
        return self._pool

    def _outcomes(self, jobs: list[ValidationJob]) -> list[ValidationOutcome]:
        """One outcome per job, in order (a subclass may simulate them another way)."""
        # validate_jobs runs a batch of one here; the pool's processes start only when needed
        return validate_jobs(jobs, self.config, cache=self._cache, pool=self._workers())

    def _job(self, r: RefinedGrasp) -> ValidationJob:
        if r.pregrasp is None or r.grasp is None or r.squeeze is None:
            raise ConfigError(
                f"refined grasp {r.id!r} lacks a pose", "validate only grasps that passed refinement"
            )
        if not self.config.objects_dir:
            raise ConfigError(
                f"validate:{self.name} needs objects_dir", "set objects_dir to the prepared objects folder"
            )
        hand_joints = list(self._cache.hand(r.hand).joint_names)
        order = np.arange(len(hand_joints))
        if r.joint_names and list(r.joint_names) != hand_joints:
            missing = sorted(set(hand_joints) - set(r.joint_names))
            if missing or len(r.joint_names) != len(hand_joints):
                raise ConfigError(
                    f"refined grasp {r.id!r} joints do not match hand {r.hand!r} (missing {missing})",
                    "record the hand's joints in MuJoCo order",
                )
            order = np.array([list(r.joint_names).index(j) for j in hand_joints])

        def vec(pose: Any) -> np.ndarray:
            return np.concatenate([pose.root_pose, np.asarray(pose.qpos)[order]])

        make = ValidationJob.in_object_frame if self.config.force_frame == "object" else ValidationJob
        return make(
            r.id,
            r.hand,
            str(Path(self.config.objects_dir) / r.object_id),
            r.object_scale,
            np.asarray(r.T_world_obj, dtype=np.float64),
            vec(r.pregrasp),
            vec(r.grasp),
            vec(r.squeeze),
        )

    def run(self, batch: Sequence[RefinedGrasp]) -> StageResult[list[Grasp]]:
        start = time.perf_counter()
        outcomes: dict[str, ValidationOutcome] = {}
        jobs: list[ValidationJob] = []
        for r in batch:
            try:
                jobs.append(self._job(r))
            except ConfigError as exc:
                outcomes[r.id] = ValidationOutcome(success=False, reason=str(exc), filter="input")
        verdicts = self._outcomes(jobs)
        for job, outcome in zip(jobs, verdicts, strict=True):
            outcomes[job.id] = outcome
        kept: list[Grasp] = []
        drops: list[Drop] = []
        friction = self.config.friction_name
        for r in batch:
            out = outcomes[r.id]
            verdict = StageVerdict(self.kind, self.name, out.success, out.reason, out.filter)
            grasp = Grasp(
                **r.attempt(),
                T_world_obj=r.T_world_obj,
                joint_names=r.joint_names,
                pregrasp=r.pregrasp,
                grasp=r.grasp,
                squeeze=r.squeeze,
                contacts=r.contacts,
                verdicts=(verdict,),
                validation=out.to_record(r.id, friction, timing=False),  # timings: StageResult.timings
            )
            if out.success:
                kept.append(grasp)
            else:
                drops.append(Drop(r.id, out.reason, out.filter, grasp))
        cpu = sum(o.cpu_seconds for o in outcomes.values())
        return StageResult.from_items(
            self.kind,
            self.name,
            list(batch),
            kept,
            drops,
            timings={"simulate": time.perf_counter() - start, "cpu_seconds": cpu},
        )
