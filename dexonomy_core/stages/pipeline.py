"""The pipeline runner: chains registered stages, times each, sends every output to every sink."""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import TracebackType
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field

from dexonomy_core.errors import ConfigError, StageError
from dexonomy_core.records.alignment import AlignmentBatch
from dexonomy_core.registries import STAGE_KINDS
from dexonomy_core.stages.base import Stage, StageResult

if TYPE_CHECKING:  # dexonomy_core.logging imports dexonomy_core.stages.base: no import cycle at run time
    from dexonomy_core.logging.run import RunInfo
    from dexonomy_core.logging.sink import Sink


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
    if registries is None:
        from dexonomy_core.plugins import registries as _registries

        registries = _registries()
    factory = registries.stages.get_stage(spec.kind, spec.name)
    stage = factory(dict(spec.config))
    if not isinstance(stage, Stage):
        raise StageError(
            f"factory of stage {spec.kind}:{spec.name} returned a {type(stage).__name__}, not a Stage",
            "return an object with kind, name, config and run(batch)",
        )
    if stage.kind != spec.kind:
        raise StageError(
            f"stage {spec.kind}:{spec.name} says its kind is {stage.kind!r}", "register it under its own kind"
        )
    return stage


def adapt(output: Any, next_kind: str) -> Any:
    """Turn one stage's output into the next stage's input.

    The only conversion: an :class:`AlignmentBatch` feeds a per-item stage as the list of its
    kept candidates. Everything else is passed on unchanged.
    """
    if isinstance(output, AlignmentBatch) and next_kind != "align":
        return output.candidates()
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
    """Stages chained in order, with sinks that see every stage's output.

    Use as a context manager around one or more runs (epochs) of one run folder::

        run = RunInfo.create("runs/demo", seed=0, config=config)
        with Pipeline(config["stages"], sinks=["mcap"], run=run) as pipeline:
            for epoch in range(3):
                result = pipeline.run(request, epoch=epoch)

    Args:
        stages: built stages, or specs (``{"kind", "name", "config"}``) looked up by kind and
            name in the stage registry.
        sinks: sink objects, or names looked up in the sink registry (``"mcap"``) and built with
            ``factory(run)`` when the pipeline opens.
        run: the run the sinks record; required when there are sinks.
        registries: registries to look names up in (default: the process-wide plugin registries).
    """

    def __init__(
        self,
        stages: Sequence[Stage | StageSpec | Mapping[str, Any]],
        *,
        sinks: Sequence[Sink | str] = (),
        run: RunInfo | None = None,
        registries: Any = None,
    ) -> None:
        self.stages: list[Stage] = [s if isinstance(s, Stage) else build_stage(s, registries) for s in stages]
        if not self.stages:
            raise ConfigError("the pipeline has no stages", "give at least one {kind, name, config}")
        from dexonomy_core.logging.sink import RunSinks

        if sinks and run is None:
            raise ConfigError("the pipeline has sinks but no run", "pass run=RunInfo.create(run_dir, ...)")
        self._sinks = RunSinks(
            list(sinks), registries.sinks if registries is not None else None
        )  # an unknown sink name is an error now
        self.run_info = run
        self._open = False

    # ------------------------------------------------------------------ sinks

    @property
    def sinks(self) -> list[Sink]:
        """The opened sinks (empty before :meth:`open`)."""
        return self._sinks.sinks

    def open(self) -> Pipeline:
        """Build and open every sink (idempotent); a sink that fails to open closes the others."""
        if not self._open:
            if self._sinks:
                assert self.run_info is not None
                self._sinks.open(self.run_info)
            self._open = True
        return self

    def close(self) -> None:
        """Close every opened sink (a failure in one does not stop the others; the first is raised)."""
        self._open = False
        self._sinks.close()

    def __enter__(self) -> Pipeline:
        return self.open()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._open = False
        self._sinks.close(quiet=exc_type is not None)  # the run's own error matters more

    # ------------------------------------------------------------------ running

    def run(self, batch: Any, *, epoch: int = 0) -> PipelineResult:
        """Run every stage in order on ``batch``; returns every stage's result.

        Each stage is timed (wall seconds into ``StageResult.seconds``) and its result goes, as a
        :class:`~dexonomy_core.logging.StageLog`, to every sink. An empty output still flows on,
        so every stage logs its (zero) counts.
        """
        from dexonomy_core.logging.sink import make_stage_log

        if self._sinks and not self._open:
            self.open()
        out = PipelineResult(epoch=epoch)
        current = batch
        sample_size = self.run_info.log_sample_size if self.run_info is not None else 256
        for stage in self.stages:
            current = adapt(current, stage.kind)
            t0 = time.perf_counter()
            result = stage.run(current)
            elapsed = time.perf_counter() - t0
            if not isinstance(result, StageResult):
                raise StageError(
                    f"stage {stage.kind}:{stage.name} returned a {type(result).__name__}, not a StageResult",
                    "return StageResult.from_items(...) or StageResult.from_alignment(...)",
                )
            result.seconds = elapsed
            out.results.append(result)
            if self.sinks:
                self._sinks.write(make_stage_log(result, epoch=epoch, sample_size=sample_size))
            current = result.output
        out.output = current
        return out
