"""The sink contract and the one rule of what a sink receives from each stage run.

The rule (:func:`make_stage_log`):

* **array batches** (alignment, ~100k rows): the per-filter counts and reasons, and a bounded
  sample of rows (``RunInfo.log_sample_size``, default 256) drawn deterministically and
  stratified over the outcomes (kept, and each filter), never every row;
* **per-item batches** (refined and validated grasps, templates): every kept record and every
  drop with its reason.

Every sink sees the same :class:`StageLog`, so the MCAP file, a dataset writer and a progress
printer can never disagree about what a stage did.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from dexonomy_core.errors import ConfigError
from dexonomy_core.logging.run import RunInfo
from dexonomy_core.records.alignment import KEPT, AlignmentBatch
from dexonomy_core.stages.base import Drop, FilterReport, StageResult


@dataclass(frozen=True)
class StageLog:
    """What sinks receive for one run of one stage.

    Attributes:
        kind: stage kind.
        name: stage implementation name.
        epoch: the pipeline run this belongs to (0, 1, ... for epochs).
        n_in: items (rows) the stage received.
        n_out: items it kept.
        seconds: wall time, s.
        removed_by: filter name -> items removed, in filter order.
        filters: array stages: per-filter reports.
        records: kept records logged (a bounded sample for array batches, all otherwise).
        drops: drops logged (sampled for array batches, all otherwise).
        sampled: True when ``records``/``drops`` are a sample.
        sample_size: the bound applied (None for per-item batches).
        timings: finer timings of the stage, name -> s.
    """

    kind: str
    name: str
    epoch: int
    n_in: int
    n_out: int
    seconds: float
    removed_by: dict[str, int]
    filters: list[FilterReport] = field(default_factory=list)
    records: list[Any] = field(default_factory=list)
    drops: list[Drop] = field(default_factory=list)
    sampled: bool = False
    sample_size: int | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def stage(self) -> str:
        """``"kind:name"``."""
        return f"{self.kind}:{self.name}"

    def summary(self) -> dict[str, Any]:
        """Everything but the records, as plain JSON."""
        return {
            "stage": self.stage,
            "kind": self.kind,
            "name": self.name,
            "epoch": self.epoch,
            "n_in": self.n_in,
            "n_out": self.n_out,
            "seconds": self.seconds,
            "removed_by": dict(self.removed_by),
            "filters": [f.to_dict() for f in self.filters],
            "sampled": self.sampled,
            "sample_size": self.sample_size,
            "logged_records": len(self.records),
            "logged_drops": len(self.drops),
            "timings": dict(self.timings),
        }

    def to_dict(self) -> dict[str, Any]:
        """Summary plus every logged record and drop, as plain JSON."""
        out = self.summary()
        out["records"] = [r.to_dict() if hasattr(r, "to_dict") else r for r in self.records]
        out["drops"] = [d.to_dict() for d in self.drops]
        return out


def sample_rows(rejected_by: np.ndarray, n_filters: int, sample_size: int) -> np.ndarray:
    """Row indices of a bounded, deterministic sample stratified over outcomes.

    Each non-empty outcome (kept, then each filter in order) gets an equal share of
    ``sample_size`` (a smaller group gives its unused share to the others); rows are taken
    evenly spaced within a group, so the same batch always gives the same sample.

    Args:
        rejected_by: (N,) int, filter index or -1 for kept rows.
        n_filters: number of filters.
        sample_size: maximum rows returned.

    Returns:
        (k,) int64 sorted row indices, k <= sample_size.
    """
    groups = [np.flatnonzero(rejected_by == g) for g in range(KEPT, n_filters)]
    groups = [g for g in groups if len(g)]
    if not groups or sample_size <= 0:
        return np.zeros(0, dtype=np.int64)
    quota = {i: 0 for i in range(len(groups))}
    left = sample_size
    open_groups = sorted(range(len(groups)), key=lambda i: len(groups[i]))
    while open_groups and left > 0:
        share = max(left // len(open_groups), 1)
        i = open_groups.pop(0)
        take = min(share, len(groups[i]), left)
        quota[i] = take
        left -= take
    picks = []
    for i, rows in enumerate(groups):
        k = quota[i]
        if k:
            picks.append(rows[np.linspace(0, len(rows) - 1, k).round().astype(np.int64)])
    return np.sort(np.concatenate(picks)) if picks else np.zeros(0, dtype=np.int64)


def make_stage_log(result: StageResult[Any], *, epoch: int = 0, sample_size: int = 256) -> StageLog:
    """Apply the logging rule to one stage result (see the module docstring)."""
    common: dict[str, Any] = {
        "kind": result.kind,
        "name": result.name,
        "epoch": epoch,
        "n_in": result.n_in,
        "n_out": result.n_out,
        "seconds": result.seconds,
        "removed_by": result.removed_by(),
        "filters": list(result.filters),
        "timings": dict(result.timings),
    }
    if isinstance(result.output, AlignmentBatch):
        full = result.detail if isinstance(result.detail, AlignmentBatch) else result.output
        rows = sample_rows(full.rejected_by, len(full.filter_names), sample_size)
        kept, drops = [], []
        for i in rows:
            cand = full.candidate(int(i))
            if full.rejected_by[i] == KEPT:
                kept.append(cand)
            else:
                k = int(full.rejected_by[i])
                drops.append(Drop(cand.id, full.reason_of(int(i)), full.filter_names[k], cand))
        return StageLog(
            **common, records=kept, drops=drops, sampled=len(rows) < len(full), sample_size=sample_size
        )
    return StageLog(**common, records=list(result.output), drops=list(result.drops))


@runtime_checkable
class Sink(Protocol):
    """A destination for stage outputs (MCAP file, dataset writer, progress printer...).

    Lifecycle: the registered factory builds the sink for a run (``factory(run: RunInfo)``),
    the pipeline calls :meth:`open` once, :meth:`write_stage` after every stage run, and
    :meth:`close` once at the end, also when the run fails.
    """

    name: str

    def open(self, run: RunInfo) -> None:
        """Start recording ``run`` (create files in ``run.run_dir``, write run metadata)."""
        ...

    def write_stage(self, log: StageLog) -> None:
        """Record what one stage run produced (already reduced by :func:`make_stage_log`)."""
        ...

    def close(self) -> None:
        """Flush and close; safe to call twice."""
        ...


class MemorySink:
    """A sink that keeps every StageLog in memory (tests, notebooks, progress displays)."""

    name = "memory"

    def __init__(self, run: RunInfo | None = None) -> None:
        self.run: RunInfo | None = run
        self.logs: list[StageLog] = []
        self.opened = False
        self.closed = False

    def open(self, run: RunInfo) -> None:
        self.run = run
        self.opened = True

    def write_stage(self, log: StageLog) -> None:
        self.logs.append(log)

    def close(self) -> None:
        self.closed = True


class RunSinks:
    """The sinks of one command's run: every name is checked when this is made (before any
    work), each sink is built and opened by :meth:`open`, written to by :meth:`write`, and closed
    by :meth:`close` — also when the run fails. An exception a sink raises becomes one
    :class:`~dexonomy_core.errors.StageError` that names the sink.

    Args:
        sinks: registered sink names (``--log``), built with ``factory(run)`` on :meth:`open`,
            or sink objects (opened as they are).
        registry: the sink registry (``Registries.sinks``) that names are looked up in.
    """

    def __init__(self, sinks: Sequence[Sink | str], registry: Any = None) -> None:
        self._run_dir: Any = None  # named by a "no space left" error
        self._factories: list[tuple[str, Any]] = []
        for spec in sinks:
            if isinstance(spec, str):
                if registry is None:
                    raise ConfigError(
                        f"sink {spec!r} is a name but no sink registry was given",
                        "pass registry=registries.sinks, or a sink object",
                    )
                self._factories.append((spec, registry.get(spec)))  # unknown name: error now
            else:
                self._factories.append((getattr(spec, "name", type(spec).__name__), lambda run, s=spec: s))
        self.sinks: list[Any] = []

    def __bool__(self) -> bool:
        return bool(self._factories)

    def open(self, run: RunInfo) -> RunSinks:
        """Build and open every sink; if one fails, those already opened are closed first."""
        self._run_dir = run.run_dir
        try:
            for name, factory in self._factories:
                sink = self._call(name, "open", lambda f=factory: f(run))
                self._call(name, "open", lambda s=sink: s.open(run))
                self.sinks.append(sink)
        except BaseException:
            self.close(quiet=True)
            raise
        return self

    def write(self, log: StageLog) -> None:
        for sink in self.sinks:
            self._call(getattr(sink, "name", "?"), "write", lambda s=sink: s.write_stage(log))

    def close(self, *, quiet: bool = False) -> None:
        """Close every opened sink; the first failure is raised after all were tried (unless
        ``quiet``: when the run already failed, its own error matters more)."""
        first: Exception | None = None
        for sink in self.sinks:
            try:
                self._call(getattr(sink, "name", "?"), "close", sink.close)
            except Exception as exc:
                first = first or exc
        self.sinks = []
        if first is not None and not quiet:
            raise first

    def __enter__(self) -> RunSinks:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close(quiet=exc[0] is not None)

    def _call(self, name: str, what: str, fn: Any) -> Any:
        from dexonomy_core.errors import DexonomyError, StageError

        try:
            return fn()
        except DexonomyError:
            raise
        except Exception as exc:
            from dexonomy_core.errors import disk_full_error, is_disk_full

            if is_disk_full(exc):
                raise disk_full_error(getattr(self, "_run_dir", None) or ".") from exc
            raise StageError(
                f"sink {name!r} failed to {what}: {exc}", "fix the sink, or leave it out of --log"
            ) from exc
