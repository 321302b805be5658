"""The ``validate:mjwarp`` stage: ``validate:mujoco``'s records and protocol, simulated on MuJoCo Warp."""

from __future__ import annotations

import sys
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig
from dexonomy_plugins.validate_mjwarp.engine import (
    BatchTimings,
    BatchUnit,
    WarpBatch,
    check_device,
    import_mjwarp,
)
from dexonomy_plugins.validate_mjwarp.host import GraspStart, UnitFacts, prepare_all
from dexonomy_plugins.validate_mujoco.batch import ValidationJob
from dexonomy_plugins.validate_mujoco.engine import ValidationOutcome
from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage

_POOL_FROM = 64
"""Fewest grasps in a call worth sending to the host processes (``jobs > 1``)."""


class MjwarpValidateStage(MujocoValidateStage):
    """Validate refined grasps on MuJoCo Warp; see :class:`MjwarpValidateConfig`.

    The same inputs, outputs, drops and filters as ``validate:mujoco`` (whose job building,
    record assembly and worker processes it inherits); the prechecks and starting states are
    computed on the host (over ``jobs`` processes), then the grasps of a call are simulated
    together as the worlds of batches of up to ``worlds // 6`` grasps of one hand
    (:class:`WarpBatch`). Building the stage fails with one line when mujoco-warp is missing or
    the device is not there.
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
        self.host_seconds = 0.0
        """Seconds of the last call's prechecks and starting states, before any batch."""

    def _outcomes(self, jobs: list[ValidationJob]) -> list[ValidationOutcome]:
        start, cpu_start = time.perf_counter(), time.process_time()
        pool = self._workers() if len(jobs) >= _POOL_FROM else None
        starts, facts = prepare_all(self._cache, jobs, pool)
        self.host_seconds = time.perf_counter() - start
        units: dict[tuple[str, str, float], list[GraspStart]] = {}
        for job, s in zip(jobs, starts, strict=True):
            if s.outcome.success:
                units.setdefault(job.scene_key, []).append(s)
        batches = [
            WarpBatch(self._cache.hand(hand), parts, self.config)
            for hand, parts in self._batches(units, facts)
        ]
        self.batch_worlds = [6 * len(b.starts) for b in batches]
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
        done = [s.outcome for s in starts]
        for o in done:  # the call's time, shared out over its grasps
            o.seconds, o.cpu_seconds = wall / len(done), cpu / len(done)
        return done

    def _batches(
        self,
        units: dict[tuple[str, str, float], list[GraspStart]],
        facts: dict[tuple[str, str, float], UnitFacts],
    ) -> list[tuple[str, list[BatchUnit]]]:
        """Batches of at most ``worlds // 6`` grasps of one hand, whole object-scales where
        they fit (a larger one is split)."""
        per_batch = max(1, self.config.worlds // 6)
        out: list[tuple[str, list[BatchUnit]]] = []
        by_hand: dict[str, list[BatchUnit]] = {}
        for (hand, folder, scale), grasps in units.items():
            for k in range(0, len(grasps), per_batch):
                part = BatchUnit(folder, scale, facts[(hand, folder, scale)], grasps[k : k + per_batch])
                by_hand.setdefault(hand, []).append(part)
        for hand, parts in by_hand.items():
            current: list[BatchUnit] = []
            n = 0
            for part in parts:
                if current and n + len(part.grasps) > per_batch:
                    out.append((hand, current))
                    current, n = [], 0
                current.append(part)
                n += len(part.grasps)
            if current:
                out.append((hand, current))
        return out
