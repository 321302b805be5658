"""The ``validate:mjwarp`` stage: ``validate:mujoco``'s records and protocol, simulated on MuJoCo Warp."""

from __future__ import annotations

import sys
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig
from dexonomy_plugins.validate_mjwarp.engine import (
    BatchTimings,
    Item,
    WarpBatch,
    check_device,
    import_mjwarp,
)
from dexonomy_plugins.validate_mujoco.batch import ValidationJob
from dexonomy_plugins.validate_mujoco.engine import GraspValidator, ValidationOutcome
from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage

from dexonomy_core.errors import DexonomyError


class MjwarpValidateStage(MujocoValidateStage):
    """Validate refined grasps on MuJoCo Warp; see :class:`MjwarpValidateConfig`.

    The same inputs, outputs, drops and filters as ``validate:mujoco`` (whose job building and
    record assembly it inherits); the grasps of a call are simulated together as the worlds of
    batches of up to ``worlds // 6`` grasps of one hand (:class:`WarpBatch`). Building the
    stage fails with one line when mujoco-warp is missing or the device is not there.
    """

    name = "mjwarp"
    Config = MjwarpValidateConfig

    def __init__(self, config: Any = None) -> None:
        super().__init__(config)
        import_mjwarp()
        check_device(self.config.device)
        self.batch_worlds: list[int] = []
        """Worlds of each batch of the last call (six per simulated grasp)."""
        self.batch_timings: list[BatchTimings] = []
        """Where the time of each batch of the last call went."""

    def _workers(self) -> None:
        return None  # one device runs every batch

    def _outcomes(self, jobs: list[ValidationJob]) -> list[ValidationOutcome]:
        start, cpu_start = time.perf_counter(), time.process_time()
        outcomes: list[ValidationOutcome | None] = [None] * len(jobs)
        units: dict[tuple[str, str, float], tuple[GraspValidator, list[Item]]] = {}
        for i, job in enumerate(jobs):
            try:
                validator = self._cache.validator(job.scene_key)
                obj, poses = validator.inputs(job.obj_pose, job.pregrasp, job.grasp, job.squeeze)
            except DexonomyError as exc:
                outcomes[i] = ValidationOutcome(success=False, reason=str(exc), filter="input")
                continue
            out = outcomes[i] = validator.precheck(obj, poses)
            if out.success:
                units.setdefault(job.scene_key, (validator, []))[1].append((obj, poses, out))
        batches = [WarpBatch(self._cache.hand(hand), b, self.config) for hand, b in self._batches(units)]
        self.batch_worlds = [6 * len(b.items) for b in batches]
        self.batch_timings = [b.timings for b in batches]
        switch = sys.getswitchinterval()
        # the next batch is prepared on the host while the device simulates this one; the
        # simulating thread needs the interpreter only to launch a step, so it gets it often
        sys.setswitchinterval(min(switch, 2e-4))
        try:
            with ThreadPoolExecutor(1, thread_name_prefix="mjwarp-prepare") as ahead:
                pending = ahead.submit(batches[0].prepare) if batches else None
                for k, batch in enumerate(batches):
                    assert pending is not None
                    prepared = pending.result()
                    pending = ahead.submit(batches[k + 1].prepare) if k + 1 < len(batches) else None
                    batch.simulate(prepared)
        finally:
            sys.setswitchinterval(switch)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
        done = [o for o in outcomes if o is not None]
        for o in done:  # the call's time, shared out over its grasps
            o.seconds, o.cpu_seconds = wall / len(done), cpu / len(done)
        return done

    def _batches(
        self, units: dict[tuple[str, str, float], tuple[GraspValidator, list[Item]]]
    ) -> list[tuple[str, list[tuple[GraspValidator, tuple[str, float], list[Item]]]]]:
        """Batches of at most ``worlds // 6`` grasps of one hand, whole object-scales where
        they fit (a larger one is split)."""
        per_batch = max(1, self.config.worlds // 6)
        out: list[tuple[str, list[tuple[GraspValidator, tuple[str, float], list[Item]]]]] = []
        by_hand: dict[str, list[tuple[GraspValidator, tuple[str, float], list[Item]]]] = {}
        for (hand, folder, scale), (validator, items) in units.items():
            for k in range(0, len(items), per_batch):
                by_hand.setdefault(hand, []).append((validator, (folder, scale), items[k : k + per_batch]))
        for hand, parts in by_hand.items():
            current: list[tuple[GraspValidator, tuple[str, float], list[Item]]] = []
            n = 0
            for part in parts:
                if current and n + len(part[2]) > per_batch:
                    out.append((hand, current))
                    current, n = [], 0
                current.append(part)
                n += len(part[2])
            if current:
                out.append((hand, current))
        return out
