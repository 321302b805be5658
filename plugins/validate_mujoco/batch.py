"""Validate many grasps: one compiled scene per (hand, object, scale), processes over grasps.

A :class:`ValidationJob` names its hand (registered name or hand.yaml path) and its object
folder (docs/protocol.md layout) instead of carrying models, so jobs are cheap to send to worker
processes. Each process keeps the hands and scenes it has built, and jobs are grouped by
(hand, object, scale) before being split into chunks, so a scene is compiled about once per
worker. A job whose input is broken (missing object, wrong vector length) gets a failed
outcome with ``filter == "input"``; the batch goes on.

A run validates object-scale after object-scale: :class:`ValidationPool` keeps the worker
processes (and the hands they loaded) for all of them instead of starting a pool per call.
"""

from __future__ import annotations

import math
import os
from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.engine import GraspValidator, ValidationOutcome, scene_for

from dexonomy_core.errors import DexonomyError
from dexonomy_core.so3 import IDENTITY_POSE, qpos_in_object_frame
from dexonomy_core.workers import exit_with_parent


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

    @classmethod
    def in_object_frame(
        cls,
        id: str,
        hand: str,
        object_folder: str,
        scale: float,
        T_world_obj: np.ndarray,
        pregrasp: np.ndarray,
        grasp: np.ndarray,
        squeeze: np.ndarray,
    ) -> ValidationJob:
        """The job of a grasp of our records, posed in the object's frame: the object at the
        origin in its own orientation, the hand around it (each (7 + n,) as above, in the world
        of ``T_world_obj``).

        The six external forces act along the world axes, so the frame decides which way they
        push. The reference validates in the object's frame (it keeps each object at its
        canonical pose and poses the hand), so the forces push along the object's axes, a
        different direction for every grasp relative to the hand. Our records keep the hand
        root near the world origin instead: validated there, every grasp would be pushed along
        the same hand axes, one of them straight out of the palm.
        """
        return cls(
            id,
            hand,
            object_folder,
            scale,
            IDENTITY_POSE.copy(),
            qpos_in_object_frame(T_world_obj, pregrasp),
            qpos_in_object_frame(T_world_obj, grasp),
            qpos_in_object_frame(T_world_obj, squeeze),
        )

    @property
    def scene_key(self) -> tuple[str, str, float]:
        return (self.hand, os.path.abspath(self.object_folder), float(self.scale))


class ValidatorCache:
    """Hands and validators built so far in this process, keyed by (hand, object, scale).

    Hands are kept; validators (a compiled scene each) are kept for the ``max_scenes`` most
    recently used scenes, so a long run's memory does not grow with its object-scales (jobs
    come grouped by scene, a run visits one object-scale after another).
    """

    def __init__(self, config: MujocoValidateConfig, max_scenes: int = 8) -> None:
        self.config = config
        self.max_scenes = max(1, max_scenes)
        self._hands: dict[str, Any] = {}
        self._validators: OrderedDict[tuple[str, str, float], GraspValidator] = OrderedDict()
        self.scenes_built = 0

    def hand(self, name: str) -> Any:
        if name not in self._hands:
            from dexonomy_core.hand import load_hand

            self._hands[name] = load_hand(name, variant=self.config.hand_variant)
        return self._hands[name]

    def validator(self, key: tuple[str, str, float]) -> GraspValidator:
        if key in self._validators:
            self._validators.move_to_end(key)
            return self._validators[key]
        from dexonomy_core.sim.scene import load_convex_pieces

        hand_name, folder, scale = key
        pieces = load_convex_pieces(folder, scale)
        validator = GraspValidator(scene_for(self.hand(hand_name), pieces, self.config), self.config)
        self._validators[key] = validator
        self.scenes_built += 1
        while len(self._validators) > self.max_scenes:
            self._validators.popitem(last=False)
        return validator

    def run(self, job: ValidationJob) -> ValidationOutcome:
        """Validate one job; a broken input becomes a failed outcome (``filter == "input"``)."""
        try:
            validator = self.validator(job.scene_key)
            return validator.validate(job.obj_pose, job.pregrasp, job.grasp, job.squeeze)
        except DexonomyError as exc:
            return ValidationOutcome(success=False, reason=str(exc), filter="input")


_WORKER: ValidatorCache | None = None


def _init_worker(config_class: type[MujocoValidateConfig], config_json: str) -> None:
    global _WORKER
    exit_with_parent()  # a killed run leaves no chunk of validations running on
    _WORKER = ValidatorCache(config_class.model_validate_json(config_json))


def worker_cache() -> ValidatorCache:
    """The hands and validators of this worker process of a :class:`ValidationPool` (for a
    function a pool's executor runs in place of :func:`_run_chunk`)."""
    assert _WORKER is not None, "not in a ValidationPool worker"
    return _WORKER


def _run_chunk(jobs: list[ValidationJob]) -> list[ValidationOutcome]:
    assert _WORKER is not None
    return [_WORKER.run(job) for job in jobs]


def chunks_by_scene(jobs: Sequence[ValidationJob], n_workers: int) -> list[list[int]]:
    """Job indices grouped by scene key, split so every worker gets several chunks."""
    groups: dict[tuple[str, str, float], list[int]] = {}
    for i, job in enumerate(jobs):
        groups.setdefault(job.scene_key, []).append(i)
    size = max(1, math.ceil(len(jobs) / (4 * n_workers)))
    out: list[list[int]] = []
    for idx in groups.values():
        out.extend(idx[k : k + size] for k in range(0, len(idx), size))
    return out


class ValidationPool:
    """Worker processes for many :func:`validate_jobs` calls with one config.

    Started on first use, kept until :meth:`close` (or the end of a ``with`` block): each
    worker loads a hand once and keeps its recent scenes, so validating a run unit by unit costs
    one pool start-up, not one per unit. Workers fork from a forkserver that has imported MuJoCo
    and this module once (cheap to start, and safe beside threads such as Warp's in the
    parent); spawn where forkserver is unavailable.
    """

    def __init__(self, config: MujocoValidateConfig, n_workers: int) -> None:
        self.config = config
        self.n_workers = max(1, int(n_workers))
        self._executor: Any = None

    def executor(self) -> Any:
        if self._executor is None:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            methods = multiprocessing.get_all_start_methods()
            ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
            if ctx.get_start_method() == "forkserver":
                ctx.set_forkserver_preload(
                    ["mujoco", "dexonomy_plugins.validate_mujoco.batch", "dexonomy_core.hand"]
                )
            self._executor = ProcessPoolExecutor(
                max_workers=self.n_workers,
                mp_context=ctx,
                initializer=_init_worker,
                initargs=(type(self.config), self.config.model_dump_json()),
            )
        return self._executor

    def close(self) -> None:
        """Stop the workers (idempotent)."""
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None

    def __enter__(self) -> ValidationPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def validate_jobs(
    jobs: Sequence[ValidationJob],
    config: MujocoValidateConfig | None = None,
    *,
    n_jobs: int | None = None,
    progress: Callable[[int], None] | None = None,
    cache: ValidatorCache | None = None,
    pool: ValidationPool | None = None,
) -> list[ValidationOutcome]:
    """Validate ``jobs``, in this process (``n_jobs == 1``) or in worker processes.

    Args:
        jobs: the grasps.
        config: protocol and speed-up settings (default: the protocol, normal friction; the
            pool's config when ``pool`` is given).
        n_jobs: worker processes (default ``config.jobs``, or the pool's size); 1 runs here.
        progress: called with the number of grasps finished since the last call.
        cache: validators to reuse when running in this process.
        pool: worker processes to reuse (kept open afterwards); default: a pool for this call.

    Returns:
        One outcome per job, in the order of ``jobs``.
    """
    config = config or (pool.config if pool else MujocoValidateConfig())
    if pool is not None and pool.config != config:
        raise ValueError("validate_jobs: the pool was started with another config")
    n_workers = max(1, int(n_jobs or (pool.n_workers if pool else config.jobs)))
    if n_workers == 1 or len(jobs) <= 1:
        cache = cache or ValidatorCache(config)
        outcomes = []
        for job in jobs:
            outcomes.append(cache.run(job))
            if progress:
                progress(1)
        return outcomes

    from concurrent.futures import as_completed

    results: list[ValidationOutcome | None] = [None] * len(jobs)
    chunks = chunks_by_scene(jobs, n_workers)
    own = pool is None
    workers = pool or ValidationPool(config, min(n_workers, len(chunks)))
    try:
        executor = workers.executor()
        futures = {executor.submit(_run_chunk, [jobs[i] for i in idx]): idx for idx in chunks}
        for fut in as_completed(futures):
            idx = futures[fut]
            for i, outcome in zip(idx, fut.result(), strict=True):
                results[i] = outcome
            if progress:
                progress(len(idx))
    finally:
        if own:
            workers.close()
    return [r for r in results if r is not None]
