"""The stage contract: a configured, named step that maps a batch to a :class:`StageResult`.

Two kinds of batch flow through the pipeline:

* an **array batch** (:class:`~dexonomy_core.records.AlignmentBatch`, ~100k rows): the result
  says, per filter and in filter order, how many rows it removed and why
  (:class:`FilterReport`);
* **per-item batches** (sequences of records with an ``id``: candidates, refined grasps,
  grasps): every dropped item gets a :class:`Drop` with its id and a human-readable reason.

Ids are preserved: every kept or dropped item carries the id of the input item it came from, so
an attempt can be followed from alignment to validation.

Stage kinds and what they take and give (what the pipeline passes on):

========== ====================================== =========================================
kind       input                                  output (kept)
========== ====================================== =========================================
align      :class:`AlignmentRequest`              :class:`AlignmentBatch` (kept rows)
refine     ``Sequence[AlignmentCandidate]``       ``list[RefinedGrasp]``
validate   ``Sequence[RefinedGrasp]``             ``list[Grasp]`` (successes; failures are
                                                  drops whose ``record`` is the failed Grasp)
evolve     ``Sequence[Grasp]``                    ``list[GraspTemplate]`` (new templates)
========== ====================================== =========================================
"""

from __future__ import annotations

import abc
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, Generic, Protocol, TypeVar, runtime_checkable

from pydantic import BaseModel, ConfigDict, ValidationError

from dexonomy_core.errors import ConfigError, StageError
from dexonomy_core.records.alignment import AlignmentBatch

if TYPE_CHECKING:
    from dexonomy_core.records import AlignmentCandidate, AlignmentRequest, Grasp, GraspTemplate, RefinedGrasp
    from dexonomy_core.stages.context import RunContext

In = TypeVar("In")
Out = TypeVar("Out")


class StageConfig(BaseModel):
    """Base of every stage's configuration: validated, immutable, unknown keys rejected.

    Attributes:
        seed: seed of every random choice the stage makes; the same seed and input give the
            same result.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    seed: int = 0


def validate_config(
    config_cls: type[StageConfig], values: Mapping[str, Any] | BaseModel | None, label: str
) -> Any:
    """Build ``config_cls`` from ``values``; a bad key or value becomes one-line ConfigError.

    Args:
        config_cls: the stage's config model (``extra="forbid"``).
        values: a mapping (from YAML/CLI), an instance of ``config_cls``, or None for defaults.
        label: ``"kind:name"`` of the stage, named in the error.
    """
    if isinstance(values, config_cls):
        return values
    if isinstance(values, BaseModel):
        values = values.model_dump()
    try:
        return config_cls.model_validate(dict(values or {}))
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            where = ".".join(str(p) for p in err["loc"]) or "(config)"
            if err["type"] == "extra_forbidden":
                problems.append(f"unknown key {where!r}")
            else:
                problems.append(f"{where}: {err['msg']}")
        valid = ", ".join(config_cls.model_fields)
        raise ConfigError(f"stage {label} config: {'; '.join(problems)}", f"valid keys: {valid}") from None


@dataclass(frozen=True)
class Drop:
    """One item a stage dropped.

    Attributes:
        id: the dropped item's id (as given in the input).
        reason: why, in words a person understands (``"index finger 3.1 mm from the object
            (limit 2 mm)"``).
        filter: the stage's filter that dropped it (``"contact"``), for counting.
        record: the item's record at the time it was dropped (e.g. the failed Grasp), or None.
    """

    id: str
    reason: str
    filter: str = ""
    record: Any = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"id": self.id, "reason": self.reason, "filter": self.filter}
        if self.record is not None and hasattr(self.record, "to_dict"):
            out["record"] = self.record.to_dict()
        return out


@dataclass(frozen=True)
class FilterReport:
    """What one filter of an array stage removed.

    Attributes:
        name: filter name.
        reason: the criterion, said as what failed.
        n_in: rows that reached the filter.
        removed: rows it removed.
    """

    name: str
    reason: str
    n_in: int
    removed: int

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "reason": self.reason, "n_in": self.n_in, "removed": self.removed}


def item_id(item: Any) -> str:
    """The id of a per-item record (its ``id`` attribute)."""
    value = getattr(item, "id", None)
    if not isinstance(value, str):
        raise StageError(
            f"a {type(item).__name__} in a per-item batch has no string id", "give every record an id"
        )
    return value


@dataclass
class StageResult(Generic[Out]):
    """What one run of a stage produced.

    Attributes:
        kind: stage kind.
        name: stage implementation name.
        output: the surviving batch (passed to the next stage).
        n_in: items (rows) the stage received (for ``align``: samples drawn).
        drops: per-item batches: one entry per dropped item.
        filters: array batches: per-filter counts and reasons, in filter order.
        seconds: wall time of ``run`` (set by the pipeline when it times the stage).
        timings: optional finer timings, name -> seconds (``"optimise"``, ``"filters"``).
        detail: optional extra output, e.g. the full AlignmentBatch including removed rows.
    """

    kind: str
    name: str
    output: Out
    n_in: int
    drops: list[Drop] = field(default_factory=list)
    filters: list[FilterReport] = field(default_factory=list)
    seconds: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)
    detail: Any = None

    @property
    def n_out(self) -> int:
        return len(self.output)  # type: ignore[arg-type]

    @property
    def is_array(self) -> bool:
        return isinstance(self.output, AlignmentBatch)

    def removed_by(self) -> dict[str, int]:
        """Filter name -> items removed, in filter order (from filters, else from drops)."""
        if self.filters:
            return {f.name: f.removed for f in self.filters}
        counts: Counter[str] = Counter()
        for d in self.drops:
            counts[d.filter or "(unspecified)"] += 1
        return dict(counts)

    def summary(self) -> dict[str, Any]:
        """Counts and timings as plain JSON (no records)."""
        return {
            "kind": self.kind,
            "name": self.name,
            "n_in": self.n_in,
            "n_out": self.n_out,
            "removed_by": self.removed_by(),
            "filters": [f.to_dict() for f in self.filters],
            "seconds": self.seconds,
            "timings": dict(self.timings),
        }

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_alignment(
        cls, kind: str, name: str, full: AlignmentBatch, *, timings: Mapping[str, float] | None = None
    ) -> StageResult[AlignmentBatch]:
        """Result of an array stage from its full batch (every row, ``rejected_by`` set)."""
        counts = full.filter_counts()
        reports = []
        remaining = len(full)
        for fname, reason in zip(full.filter_names, full.filter_reasons, strict=True):
            reports.append(FilterReport(fname, reason, remaining, counts[fname]))
            remaining -= counts[fname]
        return StageResult(
            kind=kind,
            name=name,
            output=full.kept(),
            n_in=len(full),
            filters=reports,
            timings=dict(timings or {}),
            detail=full,
        )

    @classmethod
    def from_items(
        cls,
        kind: str,
        name: str,
        inputs: Sequence[Any],
        kept: list[Any],
        drops: list[Drop],
        *,
        timings: Mapping[str, float] | None = None,
        one_to_one: bool = True,
    ) -> StageResult[list[Any]]:
        """Result of a per-item stage; checks every input id is either kept or dropped, once.

        ``one_to_one=False`` (evolve: kept items are new templates, not inputs) checks only
        that drops name input ids and carry reasons.
        """
        result: StageResult[list[Any]] = StageResult(
            kind=kind,
            name=name,
            output=list(kept),
            n_in=len(inputs),
            drops=list(drops),
            timings=dict(timings or {}),
        )
        problems = id_accounting_problems([item_id(i) for i in inputs], result, one_to_one=one_to_one)
        if problems:
            raise StageError(
                f"stage {kind}:{name} lost track of ids: {problems[0]}", "keep or drop every input item once"
            )
        return result


def id_accounting_problems(
    input_ids: Sequence[str], result: StageResult[Any], *, one_to_one: bool = True
) -> list[str]:
    """Ways a per-item result fails to account for its inputs (empty list: all accounted for).

    With ``one_to_one`` every input id must be either kept or dropped exactly once (refine,
    validate); without it (evolve) kept items need not carry input ids but drops must.
    """
    problems: list[str] = []
    inputs = list(input_ids)
    in_set = set(inputs)
    dropped = [d.id for d in result.drops]
    for d in result.drops:
        if not d.reason.strip():
            problems.append(f"dropped item {d.id!r} has no reason")
    unknown_drops = sorted(set(dropped) - in_set)
    if unknown_drops:
        problems.append(f"dropped ids not in the input: {unknown_drops[:5]}")
    if not one_to_one:
        return problems
    kept = [item_id(i) for i in result.output]
    unknown_kept = sorted(set(kept) - in_set)
    if unknown_kept:
        problems.append(f"kept ids not in the input: {unknown_kept[:5]}")
    seen = Counter(kept + dropped)
    twice = sorted(k for k, n in seen.items() if n > 1)
    if twice:
        problems.append(f"ids kept or dropped more than once: {twice[:5]}")
    missing = sorted(in_set - set(seen))
    if missing:
        problems.append(f"input ids neither kept nor dropped: {missing[:5]}")
    return problems


# ---------------------------------------------------------------------- the protocol


@runtime_checkable
class Stage(Protocol):
    """What the orchestrator needs of a stage (plugins may implement it without subclassing).

    Life cycle: built from its config by the registered factory; :meth:`open` once with the
    run's :class:`~dexonomy_core.stages.context.RunContext` (when there is a run); :meth:`run`
    once per batch; :meth:`close` once at the end, also after an error.

    Attributes:
        kind: one of ``align``, ``refine``, ``validate``, ``evolve``.
        name: the implementation's registered name (``"warp"``, ``"mujoco"``).
        config: the validated configuration (a :class:`StageConfig`, ``extra="forbid"``).
    """

    kind: str
    name: str
    config: StageConfig

    def open(self, context: RunContext) -> None:
        """Take the run's hand, templates, objects, seed and device before the first batch."""
        ...

    def run(self, batch: Any) -> StageResult[Any]:
        """Process one batch; every dropped item carries its id and a reason."""
        ...

    def close(self) -> None:
        """Release what the stage holds (worker processes, devices); called once per run."""
        ...


@runtime_checkable
class Aligner(Stage, Protocol):
    """``align``: an :class:`AlignmentRequest` in; a result over the full
    :class:`AlignmentBatch` out (``output``: kept rows; ``detail``: every row with the filter
    that removed it). The request carries its unit's seed."""

    def run(self, batch: AlignmentRequest) -> StageResult[AlignmentBatch]: ...


@runtime_checkable
class Refiner(Stage, Protocol):
    """``refine``: alignment candidates in, refined grasps (pre-grasp, grasp, squeeze) out."""

    def run(self, batch: Sequence[AlignmentCandidate]) -> StageResult[list[RefinedGrasp]]: ...


@runtime_checkable
class Validator(Stage, Protocol):
    """``validate``: refined grasps in, successful grasps out; each failure is a drop whose
    ``record`` is the failed :class:`Grasp`."""

    def run(self, batch: Sequence[RefinedGrasp]) -> StageResult[list[Grasp]]: ...


@runtime_checkable
class Evolver(Stage, Protocol):
    """``evolve``: validated grasps in, new templates out (the orchestrator adds them to the
    run's library)."""

    def run(self, batch: Sequence[Grasp]) -> StageResult[list[GraspTemplate]]: ...


STAGE_PROTOCOLS: dict[str, type] = {
    "align": Aligner,
    "refine": Refiner,
    "validate": Validator,
    "evolve": Evolver,
}
"""Stage kind -> its protocol."""


class BaseStage(abc.ABC, Generic[In, Out]):
    """Convenience base: validates the config on construction; the class is its own factory.

    Subclass, set ``kind``, ``name`` and ``Config`` (a :class:`StageConfig` subclass), implement
    :meth:`run`, and register the class itself::

        registry.add(MyStage.kind, MyStage.name, MyStage)

    Args:
        config: mapping of config values (unknown keys raise ConfigError), a ``Config``
            instance, or None for the defaults.
    """

    kind: ClassVar[str]
    name: ClassVar[str]
    Config: ClassVar[type[StageConfig]] = StageConfig

    def __init__(self, config: Mapping[str, Any] | StageConfig | None = None) -> None:
        self.config = validate_config(self.Config, config, f"{self.kind}:{self.name}")
        self.context: RunContext | None = None

    def open(self, context: RunContext) -> None:
        """Keep the run's context as ``self.context``; override to prepare more (and call
        ``super().open(context)``)."""
        self.context = context

    @abc.abstractmethod
    def run(self, batch: In) -> StageResult[Out]:
        """Process one batch."""

    def close(self) -> None:
        """Release what the stage keeps between batches (worker processes, devices); the
        orchestrator calls it once at the end of a run. Default: nothing to release."""

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.kind}:{self.name}, {self.config!r})"
