"""The orchestrator: opens registered stages with the run's context, chains them, times each,
sends every result to every sink, closes them (above :mod:`dexonomy_core.stages` and
:mod:`dexonomy_core.logging`)."""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from types import TracebackType
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field

from dexonomy_core.errors import ConfigError, StageError
from dexonomy_core.records.alignment import AlignmentBatch
from dexonomy_core.registries import STAGE_KINDS
from dexonomy_core.stages.base import Stage, StageResult

if TYPE_CHECKING:
    from dexonomy_core.logging.run import RunInfo
    from dexonomy_core.logging.sink import Sink
    from dexonomy_core.stages.context import RunContext


class StageSpec(BaseModel):
    """One step of a pipeline as written in a run config.

    Attributes:
        kind: stage kind (``align``, ``refine``, ``validate``, ``evolve``).
        name: registered implementation name.
        config: the stage's config values (validated by the stage itself).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: str
    name: str
    config: dict[str, Any] = Field(default_factory=dict)


def _spec(value: StageSpec | Mapping[str, Any]) -> StageSpec:
    if isinstance(value, StageSpec):
        return value
    from pydantic import ValidationError

    try:
        return StageSpec.model_validate(dict(value))
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise ConfigError(
            f"pipeline step {dict(value)!r}: {where}: {first['msg']}",
            "write {kind: ..., name: ..., config: {...}}",
        ) from None


def build_stage(spec: StageSpec | Mapping[str, Any], registries: Any = None) -> Stage:
    """Look up ``spec.kind:spec.name`` in the stage registry and build it with ``spec.config``.

    Raises:
        UnknownNameError: no such stage (the message lists the registered ones of that kind).
        ConfigError: the config is invalid.
        StageError: the factory returned something that is not a Stage.
    """
    spec = _spec(spec)
    if spec.kind not in STAGE_KINDS:
        raise ConfigError(
            f"stage kind {spec.kind!r} is not one of {', '.join(STAGE_KINDS)}", "use a known kind"
        )
    from dexonomy_core.plugins import or_installed

    factory = or_installed(registries).stages.get_stage(spec.kind, spec.name)
    stage = factory(dict(spec.config))
    if not isinstance(stage, Stage):
        raise StageError(
            f"factory of stage {spec.kind}:{spec.name} returned a {type(stage).__name__}, not a Stage",
            "return an object with kind, name, config, open(context), run(batch) and close()",
        )
    if stage.kind != spec.kind:
        raise StageError(
            f"stage {spec.kind}:{spec.name} says its kind is {stage.kind!r}", "register it under its own kind"
        )
    return stage


def adapt(output: Any, next_kind: str, take: int | None = None) -> Any:
    """Turn one stage's output into the next stage's input.

    The only conversion: an :class:`AlignmentBatch` feeds a per-item stage as the list of its
    kept candidates (the first ``take`` of them, if given). Everything else is passed on
    unchanged.
    """
    if isinstance(output, AlignmentBatch) and next_kind != "align":
        candidates = output.candidates()
        return candidates if take is None else candidates[:take]
    return output


@dataclass
class PipelineResult:
    """What one pipeline run produced.

    Attributes:
        results: one StageResult per stage, in order.
        output: the last stage's output.
        epoch: the epoch number the run was given.
    """

    results: list[StageResult[Any]] = field(default_factory=list)
    output: Any = None
    epoch: int = 0

    @property
    def seconds_by_stage(self) -> dict[str, float]:
        """``"kind:name"`` -> wall seconds."""
        return {f"{r.kind}:{r.name}": r.seconds for r in self.results}

    @property
    def stage_counts(self) -> dict[str, dict[str, int]]:
        """``"kind:name"`` -> ``{"in": n, "out": n}``."""
        return {f"{r.kind}:{r.name}": {"in": r.n_in, "out": r.n_out} for r in self.results}

    def result(self, kind: str) -> StageResult[Any]:
        """The result of the (first) stage of ``kind``."""
        for r in self.results:
            if r.kind == kind:
                return r
        raise StageError(
            f"this pipeline ran no {kind} stage", f"stages: {', '.join(r.kind for r in self.results)}"
        )

    def summary(self) -> dict[str, Any]:
        return {
            "epoch": self.epoch,
            "stage_counts": self.stage_counts,
            "seconds_by_stage": self.seconds_by_stage,
            "stages": [r.summary() for r in self.results],
        }


class Pipeline:
    """The orchestrator: stages opened with the run's context, run in order, each timed, every
    result sent to every sink; stages and sinks closed at the end, also after an error.

    ``synthesize()``, ``dexonomy align``, ``dexonomy validate`` and the conformance suite run
    stages through it. Use as a context manager around the batches of one run::

        context = RunContext(hand=hand, templates=library, objects=objects, seed=0)
        with Pipeline(stages, sinks=["mcap"], run=run, context=context) as pipeline:
            for epoch in range(3):
                chain = pipeline.run(request, epoch=epoch, kinds=("align", "refine", "validate"))
                pipeline.run_stage("evolve", successes, epoch=epoch)

    Args:
        stages: built stages, or specs (``{"kind", "name", "config"}``) looked up by kind and
            name in the stage registry.
        sinks: sink objects, or names looked up in the sink registry (``"mcap"``) and built with
            ``factory(run)`` when the pipeline opens.
        run: the run the sinks record; required when there are sinks.
        registries: registries to look names up in (default: the process-wide plugin registries).
        context: the run's context, given to every stage's ``open`` (none: stages run as built).
    """

    def __init__(
        self,
        stages: Sequence[Stage | StageSpec | Mapping[str, Any]],
        *,
        sinks: Sequence[Sink | str] = (),
        run: RunInfo | None = None,
        registries: Any = None,
        context: RunContext | None = None,
    ) -> None:
        self.stages: list[Stage] = [
            build_stage(s, registries) if isinstance(s, (StageSpec, Mapping)) else _as_stage(s)
            for s in stages
        ]
        if not self.stages:
            raise ConfigError("the pipeline has no stages", "give at least one {kind, name, config}")
        from dexonomy_core.logging.sink import RunSinks

        if sinks and run is None:
            raise ConfigError("the pipeline has sinks but no run", "pass run=RunInfo.create(run_dir, ...)")
        from dexonomy_core.plugins import or_installed

        named = any(isinstance(s, str) for s in sinks)
        # an unknown sink name is an error now
        self._sinks = RunSinks(list(sinks), or_installed(registries).sinks if named else None)
        self.run_info = run
        self.context = context
        self._open = False

    # ------------------------------------------------------------------ life cycle

    @property
    def sinks(self) -> list[Sink]:
        """The opened sinks (empty before :meth:`open`)."""
        return self._sinks.sinks

    def open(self) -> Pipeline:
        """Open every sink, then every stage with the context (its ``sinks`` the pipeline's;
        idempotent); a failure closes what was opened."""
        if self._open:
            return self
        try:
            if self._sinks:
                assert self.run_info is not None
                self._sinks.open(self.run_info)
            if self.context is not None:
                if self.context.sinks is None and self._sinks:
                    self.context = replace(self.context, sinks=self._sinks)
                for stage in self.stages:
                    stage.open(self.context)
        except BaseException:
            self._close(quiet=True)
            raise
        self._open = True
        return self

    def close(self) -> None:
        """Close every stage and sink (a failure in one does not stop the others; the first is
        raised)."""
        self._close(quiet=False)

    def _close(self, *, quiet: bool) -> None:
        self._open = False
        first: BaseException | None = None
        for stage in self.stages:
            try:
                stage.close()
            except Exception as exc:
                first = first or exc
        try:
            self._sinks.close(quiet=quiet)
        except Exception as exc:
            first = first or exc
        if first is not None and not quiet:
            raise first

    def __enter__(self) -> Pipeline:
        return self.open()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._close(quiet=exc_type is not None)  # the run's own error matters more

    # ------------------------------------------------------------------ running

    def stage(self, kind: str) -> Stage:
        """The (first) stage of ``kind``."""
        for stage in self.stages:
            if stage.kind == kind:
                return stage
        raise StageError(
            f"this pipeline has no {kind} stage", f"stages: {', '.join(s.kind for s in self.stages)}"
        )

    def run_stage(self, stage: Stage | str, batch: Any, *, epoch: int = 0) -> StageResult[Any]:
        """Run one stage (or the stage of a kind) on ``batch``: timed (wall seconds into
        ``StageResult.seconds``), checked, and sent to every sink as a
        :class:`~dexonomy_core.logging.StageLog`."""
        from dexonomy_core.logging.sink import make_stage_log

        if not self._open:
            self.open()
        if isinstance(stage, str):
            stage = self.stage(stage)
        t0 = time.perf_counter()
        result = stage.run(batch)
        elapsed = time.perf_counter() - t0
        if not isinstance(result, StageResult):
            raise StageError(
                f"stage {stage.kind}:{stage.name} returned a {type(result).__name__}, not a StageResult",
                "return StageResult.from_items(...) or StageResult.from_alignment(...)",
            )
        result.seconds = elapsed
        if self.sinks:
            sample_size = self.run_info.log_sample_size if self.run_info is not None else 256
            self._sinks.write(make_stage_log(result, epoch=epoch, sample_size=sample_size))
        return result

    def run(
        self,
        batch: Any,
        *,
        epoch: int = 0,
        kinds: Sequence[str] | None = None,
        take: int | None = None,
    ) -> PipelineResult:
        """Run the stages in order on ``batch`` (only those of ``kinds``, if given), each
        through :meth:`run_stage`; an empty output still flows on, so every stage logs its
        (zero) counts.

        Args:
            batch: the first stage's input.
            epoch: recorded with every stage's log.
            kinds: the stage kinds to chain (default: every stage).
            take: at most this many alignment candidates go on from the align stage (the
                attempts of a unit); None passes them all.
        """
        out = PipelineResult(epoch=epoch)
        current = batch
        for stage in self.stages:
            if kinds is not None and stage.kind not in kinds:
                continue
            current = adapt(current, stage.kind, take)
            result = self.run_stage(stage, current, epoch=epoch)
            out.results.append(result)
            current = result.output
        out.output = current
        return out


def _as_stage(stage: Any) -> Stage:
    if not isinstance(stage, Stage):
        missing = [m for m in ("kind", "name", "config", "open", "run", "close") if not hasattr(stage, m)]
        raise StageError(
            f"a {type(stage).__name__} is not a stage (it lacks {', '.join(missing)})",
            "give it kind, name, config, open(context), run(batch) and close() (or subclass BaseStage)",
        )
    return stage
