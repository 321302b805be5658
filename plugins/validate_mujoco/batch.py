"""Validate many grasps: one compiled scene per (hand, object, scale), processes over grasps.

A :class:`ValidationJob` names its hand (registered name or hand.yaml path) and its object
folder (PROTOCOL.md layout) instead of carrying models, so jobs are cheap to send to worker
processes. Each process keeps the hands and scenes it has built, and jobs are grouped by
(hand, object, scale) before being split into chunks, so a scene is compiled about once per
worker. A job whose input is broken (missing object, wrong vector length) gets a failed
outcome with ``filter == "input"``; the batch goes on.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.engine import GraspValidator, ValidationOutcome, scene_for

from dexonomy_core.errors import DexonomyError


@dataclass(frozen=True)
class ValidationJob:
    """One grasp to validate.

    Attributes:
        id: the grasp's id.
        hand: hand name (registered) or path of a hand.yaml.
        object_folder: prepared object folder (``urdf/meshes/convex_piece_<k>.obj``).
        scale: metres per normalised unit.
        obj_pose: (7,) object pose in the world (m, quat w,x,y,z).
        pregrasp, grasp, squeeze: (7 + n,) hand root pose in the world then n joints (MuJoCo order).
    """

    id: str
    hand: str
    object_folder: str
    scale: float
    obj_pose: np.ndarray
    pregrasp: np.ndarray
    grasp: np.ndarray
    squeeze: np.ndarray

    @property
    def scene_key(self) -> tuple[str, str, float]:
        return (self.hand, os.path.abspath(self.object_folder), float(self.scale))


class ValidatorCache:
    """Hands and validators built so far in this process, keyed by (hand, object, scale)."""

    def __init__(self, config: MujocoValidateConfig) -> None:
        self.config = config
        self._hands: dict[str, Any] = {}
        self._validators: dict[tuple[str, str, float], GraspValidator] = {}
        self.scenes_built = 0

    def hand(self, name: str) -> Any:
        if name not in self._hands:
            from dexonomy_core.hand import load_hand

            self._hands[name] = load_hand(name)
        return self._hands[name]

    def validator(self, key: tuple[str, str, float]) -> GraspValidator:
        if key not in self._validators:
            from dexonomy_core.sim.scene import load_convex_pieces

            hand_name, folder, scale = key
            pieces = load_convex_pieces(folder, scale)
            self._validators[key] = GraspValidator(
                scene_for(self.hand(hand_name), pieces, self.config), self.config
            )
            self.scenes_built += 1
        return self._validators[key]

    def run(self, job: ValidationJob) -> ValidationOutcome:
        """Validate one job; a broken input becomes a failed outcome (``filter == "input"``)."""
        try:
            validator = self.validator(job.scene_key)
            return validator.validate(job.obj_pose, job.pregrasp, job.grasp, job.squeeze)
        except DexonomyError as exc:
            return ValidationOutcome(success=False, reason=str(exc), filter="input")


_WORKER: ValidatorCache | None = None


def _init_worker(config_json: str) -> None:
    global _WORKER
    _WORKER = ValidatorCache(MujocoValidateConfig.model_validate_json(config_json))


def _run_chunk(jobs: list[ValidationJob]) -> list[ValidationOutcome]:
    assert _WORKER is not None
    return [_WORKER.run(job) for job in jobs]


def _chunks(jobs: Sequence[ValidationJob], n_workers: int) -> list[list[int]]:
    """Job indices grouped by scene key, split so every worker gets several chunks."""
    groups: dict[tuple[str, str, float], list[int]] = {}
    for i, job in enumerate(jobs):
        groups.setdefault(job.scene_key, []).append(i)
    size = max(1, math.ceil(len(jobs) / (4 * n_workers)))
    out: list[list[int]] = []
    for idx in groups.values():
        out.extend(idx[k : k + size] for k in range(0, len(idx), size))
    return out


def validate_jobs(
    jobs: Sequence[ValidationJob],
    config: MujocoValidateConfig | None = None,
    *,
    n_jobs: int | None = None,
    progress: Callable[[int], None] | None = None,
    cache: ValidatorCache | None = None,
) -> list[ValidationOutcome]:
    """Validate ``jobs``, in this process (``n_jobs == 1``) or in worker processes.

    Args:
        jobs: the grasps.
        config: protocol and speed-up settings (default: the protocol, normal friction).
        n_jobs: worker processes (default ``config.jobs``); 1 runs here.
        progress: called with the number of grasps finished since the last call.
        cache: validators to reuse when running in this process.

    Returns:
        One outcome per job, in the order of ``jobs``.
    """
    config = config or MujocoValidateConfig()
    n_workers = max(1, int(n_jobs or config.jobs))
    if n_workers == 1 or len(jobs) <= 1:
        cache = cache or ValidatorCache(config)
        outcomes = []
        for job in jobs:
            outcomes.append(cache.run(job))
            if progress:
                progress(1)
        return outcomes

    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    results: list[ValidationOutcome | None] = [None] * len(jobs)
    chunks = _chunks(jobs, n_workers)
    # forkserver: workers fork from a clean server that has imported MuJoCo and this module
    # once (cheap to start, and safe beside threads such as Warp's in the parent); spawn where
    # it is unavailable.
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
    if ctx.get_start_method() == "forkserver":
        ctx.set_forkserver_preload(["mujoco", "dexonomy_plugins.validate_mujoco.batch", "dexonomy_core.hand"])
    with ProcessPoolExecutor(
        max_workers=min(n_workers, len(chunks)),
        mp_context=ctx,
        initializer=_init_worker,
        initargs=(config.model_dump_json(),),
    ) as pool:
        futures = {pool.submit(_run_chunk, [jobs[i] for i in idx]): idx for idx in chunks}
        for fut in as_completed(futures):
            idx = futures[fut]
            for i, outcome in zip(idx, fut.result(), strict=True):
                results[i] = outcome
            if progress:
                progress(len(idx))
    return [r for r in results if r is not None]
