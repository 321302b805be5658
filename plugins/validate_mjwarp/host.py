"""The host's part of ``validate:mjwarp``: each grasp's checks before any simulation, its
starting state and its trajectory's waypoints, all by the CPU validator's scene of its
object-scale, in this process or spread over worker processes (a scene compiled about once
per worker, as the CPU validator does).

The device then needs only numbers: :class:`GraspStart` per grasp and :class:`UnitFacts` per
object-scale, cheap to send back from a worker.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mujoco.batch import ValidationJob, ValidatorCache, chunks_by_scene
from dexonomy_plugins.validate_mujoco.engine import ValidationOutcome, trajectory_waypoints

from dexonomy_core.errors import DexonomyError

PER_WORLD = (
    "body_mass",
    "body_subtreemass",
    "body_inertia",
    "body_ipos",
    "body_iquat",
    "body_invweight0",
    "dof_invweight0",
)
"""Model fields that depend on the object's pieces (its inertia), set per world in a batch of
several object-scales from each one's own compiled scene."""


@dataclass
class GraspStart:
    """One grasp, ready for the device (or failed before it).

    Attributes:
        outcome: the precheck's outcome (``success``: to simulate; completed by the device).
        obj_pose: (7,) object pose at the start (m, quaternion w, x, y, z).
        qpos, mocap_pos, mocap_quat, ctrl: the starting state the CPU validator sets.
        pos, quat, targets: (N, 3 / 4 / nu) root target position, quaternion and actuator
            targets of each waypoint of the trajectory.
        holds: (N,) steps each waypoint is held.
    """

    outcome: ValidationOutcome
    obj_pose: np.ndarray | None = None
    qpos: np.ndarray | None = None
    mocap_pos: np.ndarray | None = None
    mocap_quat: np.ndarray | None = None
    ctrl: np.ndarray | None = None
    pos: np.ndarray | None = None
    quat: np.ndarray | None = None
    targets: np.ndarray | None = None
    holds: tuple[int, ...] = ()


@dataclass
class UnitFacts:
    """What a batch needs of an object-scale's own compiled scene.

    Attributes:
        fields: its values of the :data:`PER_WORLD` model fields.
        object_geom_pos: (k, 3) positions of its convex pieces in the object body.
    """

    fields: dict[str, np.ndarray]
    object_geom_pos: np.ndarray


def prepare_jobs(
    cache: ValidatorCache, jobs: list[ValidationJob]
) -> tuple[list[GraspStart], dict[tuple[str, str, float], UnitFacts]]:
    """One :class:`GraspStart` per job, in order, and the facts of every object-scale met; a
    broken input is a failed outcome (``filter == "input"``), as on the CPU."""
    import mujoco

    out: list[GraspStart] = []
    facts: dict[tuple[str, str, float], UnitFacts] = {}
    scratch: dict[tuple[str, str, float], Any] = {}
    for job in jobs:
        key = job.scene_key
        try:
            validator = cache.validator(key)
            obj, poses = validator.inputs(job.obj_pose, job.pregrasp, job.grasp, job.squeeze)
        except DexonomyError as exc:
            out.append(GraspStart(ValidationOutcome(success=False, reason=str(exc), filter="input")))
            continue
        outcome = validator.precheck(obj, poses)
        if not outcome.success:
            out.append(GraspStart(outcome))
            continue
        scene, model = validator.scene, validator.model
        if key not in facts:
            facts[key] = UnitFacts(
                {name: np.array(getattr(model, name)) for name in PER_WORLD},
                np.array(model.geom_pos[scene.object_geom_ids]),
            )
            scratch[key] = mujoco.MjData(model)
        d = scratch[key]
        targets = validator.start(d, obj, poses)
        waypoints = trajectory_waypoints(poses, targets, validator.config)
        out.append(
            GraspStart(
                outcome,
                obj_pose=obj,
                qpos=d.qpos.copy(),
                mocap_pos=d.mocap_pos.copy(),
                mocap_quat=d.mocap_quat.copy(),
                ctrl=np.array(targets[0]),
                pos=np.array([w[0] for w in waypoints]),
                quat=np.array([w[1] for w in waypoints]),
                targets=np.array([w[2] for w in waypoints]),
                holds=tuple(w[3] for w in waypoints),
            )
        )
    return out, facts


def _prepare_chunk(
    jobs: list[ValidationJob],
) -> tuple[list[GraspStart], dict[tuple[str, str, float], UnitFacts]]:
    from dexonomy_plugins.validate_mujoco.batch import worker_cache

    return prepare_jobs(worker_cache(), jobs)


def prepare_all(
    cache: ValidatorCache, jobs: list[ValidationJob], pool: Any | None
) -> tuple[list[GraspStart], dict[tuple[str, str, float], UnitFacts]]:
    """:func:`prepare_jobs` over all ``jobs``: here, or in chunks of one object-scale on the
    pool's worker processes (``pool``: a ``ValidationPool``, or None)."""
    if pool is None or len(jobs) < 2:
        return prepare_jobs(cache, jobs)
    starts: list[GraspStart | None] = [None] * len(jobs)
    facts: dict[tuple[str, str, float], UnitFacts] = {}
    executor = pool.executor()
    futures = [
        (idx, executor.submit(_prepare_chunk, [jobs[i] for i in idx]))
        for idx in chunks_by_scene(jobs, pool.n_workers)
    ]
    for idx, fut in futures:
        part, part_facts = fut.result()
        facts.update(part_facts)
        for i, s in zip(idx, part, strict=True):
            starts[i] = s
    return [s for s in starts if s is not None], facts
