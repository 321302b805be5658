"""The ``ray`` build executor: units as Ray tasks, on an embedded Ray or a cluster's nodes."""

from __future__ import annotations

import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from dexonomy_core.build.executor import ExecutorOptions, UnitOutcome, UnitWork
from dexonomy_core.errors import ConfigError

MIN_IN_FLIGHT = 64
IN_FLIGHT_PER_CPU = 4
"""Tasks in flight at once: this many per CPU of the cluster, at least :data:`MIN_IN_FLIGHT`."""


class RayExecutor:
    """One Ray task per unit: one CPU each, and one GPU when the units align on ``cuda``. A task
    whose worker or node died is retried by Ray (``retries`` times); a unit's own error is
    reported, not retried. Without ``address`` an embedded Ray with ``jobs`` CPUs is started
    here, its files under ``temp_dir``, and shut down on :meth:`close`."""

    def __init__(self, options: ExecutorOptions) -> None:
        try:
            import ray
        except ImportError:
            raise ConfigError(
                "the ray executor needs Ray, which is not installed",
                "pip install 'dexonomy[ray]' (or use --executor local)",
            ) from None
        self.options = options
        self._ray = ray
        self._started = False
        if not ray.is_initialized():
            kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if options.address:
                kwargs["address"] = options.address
            else:
                kwargs["num_cpus"] = max(1, options.jobs)
                # Ray's socket paths must stay short: its files go to a short temp folder
                temp = Path(tempfile.mkdtemp(prefix="dexray_"))
                kwargs["_temp_dir"] = str(temp)
                self._temp = temp
            try:
                ray.init(**kwargs)
            except ConnectionError as exc:
                raise ConfigError(
                    f"cannot join the Ray cluster at {options.address}: {exc}",
                    "start it with `ray start --head`, or leave out --ray-address for a local Ray",
                ) from None
            self._started = True

    def run(self, work: UnitWork, units: Sequence[dict[str, Any]], dataset_dir: str) -> Iterator[UnitOutcome]:
        ray = self._ray
        gpu = 1 if self.options.device.startswith("cuda") else 0
        task = ray.remote(num_cpus=1, num_gpus=gpu, max_retries=self.options.retries, retry_exceptions=False)(
            work
        )
        # a bounded window of tasks in flight: the driver waits on a few refs, not on every unit
        # of the build (ray.wait over all pending refs per unit is quadratic in the units)
        window = max(MIN_IN_FLIGHT, IN_FLIGHT_PER_CPU * int(ray.cluster_resources().get("CPU", 1)))
        todo = iter(units)
        refs: dict[Any, dict[str, Any]] = {}
        while True:
            for u in todo:
                refs[task.remote(u, dataset_dir)] = u
                if len(refs) >= window:
                    break
            if not refs:
                return
            done, _ = ray.wait(list(refs), num_returns=1)
            for ref in done:
                unit = refs.pop(ref)
                try:
                    yield UnitOutcome(unit, result=ray.get(ref))
                except ray.exceptions.RayTaskError as exc:  # the unit's own error
                    cause = exc.cause if getattr(exc, "cause", None) is not None else exc
                    yield UnitOutcome(unit, error=f"{type(cause).__name__}: {cause}")
                except (ray.exceptions.WorkerCrashedError, ray.exceptions.NodeDiedError) as exc:
                    yield UnitOutcome(unit, error=f"its worker died {self.options.retries + 1} times: {exc}")

    def close(self) -> None:
        if self._started:
            self._ray.shutdown()
            self._started = False
            temp = getattr(self, "_temp", None)
            if temp is not None:
                import shutil

                shutil.rmtree(temp, ignore_errors=True)
