"""The ``local`` build executor: units in worker processes of this machine."""

from __future__ import annotations

import multiprocessing
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, ThreadPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from dexonomy_core.build.executor import ExecutorOptions, UnitOutcome, UnitWork


class LocalExecutor:
    """``jobs`` worker processes (spawned: no state leaks from the driver). A worker that dies
    takes the pool's running units with it; those are run again each in a process of its own
    (so a death is charged to the unit that caused it), up to ``retries`` times."""

    def __init__(self, options: ExecutorOptions) -> None:
        self.options = options
        self._ctx = multiprocessing.get_context("spawn")

    def run(self, work: UnitWork, units: Sequence[dict[str, Any]], dataset_dir: str) -> Iterator[UnitOutcome]:
        casualties: list[dict[str, Any]] = []
        with ProcessPoolExecutor(max_workers=max(1, self.options.jobs), mp_context=self._ctx) as pool:
            futures: dict[Future[dict[str, Any]], dict[str, Any]] = {
                pool.submit(work, u, dataset_dir): u for u in units
            }
            while futures:
                done, _ = wait(futures, return_when=FIRST_COMPLETED)
                for f in done:
                    unit = futures.pop(f)
                    outcome = _outcome(unit, f)
                    if outcome is None:
                        casualties.append(unit)
                    else:
                        yield outcome
        if casualties:
            with ThreadPoolExecutor(max_workers=max(1, self.options.jobs)) as threads:
                for outcome in threads.map(lambda u: self._isolated(work, u, dataset_dir), casualties):
                    yield outcome

    def _isolated(self, work: UnitWork, unit: dict[str, Any], dataset_dir: str) -> UnitOutcome:
        for _attempt in range(self.options.retries):
            with ProcessPoolExecutor(max_workers=1, mp_context=self._ctx) as pool:
                outcome = _outcome(unit, pool.submit(work, unit, dataset_dir))
            if outcome is not None:
                return outcome
        return UnitOutcome(unit, error=f"its worker process died {self.options.retries + 1} times")

    def close(self) -> None:
        pass


def _outcome(unit: dict[str, Any], future: Future[dict[str, Any]]) -> UnitOutcome | None:
    """The unit's outcome, or None when its worker process died."""
    try:
        return UnitOutcome(unit, result=future.result())
    except BrokenProcessPool:
        return None
    except Exception as exc:  # the unit's own error: recorded, the build goes on
        return UnitOutcome(unit, error=f"{type(exc).__name__}: {exc}")
