"""The conformance suite every stage implementation must pass.

Two ways to use it. In a test module, subclass :class:`StageConformance` (pytest collects the
subclass because its name starts with ``Test``)::

    from dexonomy_core.conformance import StageConformance

    class TestWarpAligner(StageConformance):
        config = {"iterations": 10}

        def make_stage(self, config):
            return WarpAligner(config)

        def make_input(self):
            return AlignmentRequest(...)        # small, fast, built fresh on every call

or call :func:`check_stage` anywhere (a plugin's own CI, a notebook): it raises
``AssertionError`` naming the first rule that is broken. ``dexonomy stages check KIND:NAME``
runs every rule on any registered stage, on inputs made by the built-in stages upstream of it
(:func:`standard_input`). A test class may also define ``make_context()`` (a
:class:`~dexonomy_core.stages.RunContext`): the stage is then opened with it before each run.

The rules:

1. the stage has a ``kind`` among the registered kinds, a ``name``, ``open(context)``,
   ``run(batch)`` and ``close()`` (its kind's protocol), and a ``config`` that is a
   pydantic :class:`~dexonomy_core.stages.StageConfig` with ``extra="forbid"`` and a ``seed``;
2. an unknown config key is a one-line :class:`~dexonomy_core.errors.ConfigError`;
3. ``run`` returns a :class:`~dexonomy_core.stages.StageResult` of the stage's kind and name;
4. every dropped item carries an input id and a non-empty reason, and ids are preserved: per-item
   stages keep or drop each input id exactly once (``evolve``: drops name input ids);
   array stages account for every row (kept + removed per filter = rows in), every filter has a
   reason, and the output holds only kept rows;
5. the same seed and the same input give the same result (outputs and drops);
6. the stage's log (the logging rule) is JSON-serialisable;
7. per-item stages accept an empty batch and return an empty result;
8. ``close()`` after a run returns, and a second ``close()`` too.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from typing import Any

from pydantic import BaseModel

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.alignment import KEPT, AlignmentBatch
from dexonomy_core.registries import STAGE_KINDS
from dexonomy_core.stages.base import (
    STAGE_PROTOCOLS,
    Stage,
    StageConfig,
    StageResult,
    id_accounting_problems,
    item_id,
)
from dexonomy_core.stages.context import RunContext

StageFactory = Callable[[Mapping[str, Any]], Stage]
UNKNOWN_KEY = "no_such_option_for_conformance"


def check_attributes(stage: Any) -> None:
    """Rule 1: kind, name, the kind's protocol and a strict, seeded pydantic config."""
    missing = [m for m in ("kind", "name", "config", "open", "run", "close") if not hasattr(stage, m)]
    assert not missing, f"{type(stage).__name__} lacks {', '.join(missing)}"
    assert isinstance(stage, Stage), f"{type(stage).__name__} is not a Stage"
    assert stage.kind in STAGE_KINDS, f"stage kind {stage.kind!r} is not one of {STAGE_KINDS}"
    protocol = STAGE_PROTOCOLS[stage.kind]
    assert isinstance(stage, protocol), f"{type(stage).__name__} does not implement {protocol.__name__}"
    for method in ("open", "run", "close"):
        assert callable(getattr(stage, method)), f"{type(stage).__name__}.{method} is not callable"
    assert isinstance(stage.name, str) and stage.name, "stage name must be a non-empty string"
    assert isinstance(stage.config, BaseModel), "stage.config must be a pydantic model"
    assert stage.config.model_config.get("extra") == "forbid", "stage config must set extra='forbid'"
    assert "seed" in type(stage.config).model_fields, "stage config must have a seed (subclass StageConfig)"
    if not isinstance(stage.config, StageConfig):  # allowed, but then it must behave the same
        assert isinstance(stage.config.seed, int), "config.seed must be an int"


def check_rejects_unknown_keys(factory: StageFactory, config: Mapping[str, Any]) -> None:
    """Rule 2: an unknown key is a one-line ConfigError that names the key."""
    try:
        factory({**config, UNKNOWN_KEY: 1})
    except ConfigError as exc:
        text = str(exc)
        assert UNKNOWN_KEY in text, f"the error does not name the unknown key: {text}"
        assert "\n" not in text, f"the error is not one line: {text!r}"
        return
    raise AssertionError(f"config with unknown key {UNKNOWN_KEY!r} was accepted (need extra='forbid')")


def _input_ids(batch: Any) -> list[str] | None:
    if isinstance(batch, (list, tuple)):
        return [item_id(i) for i in batch]
    return None


def check_result(stage: Stage, batch: Any, result: Any) -> None:
    """Rules 3 and 4 for one run: result type, reasons, id accounting."""
    assert isinstance(result, StageResult), f"run returned {type(result).__name__}, not a StageResult"
    assert result.kind == stage.kind, f"result kind {result.kind!r} != stage kind {stage.kind!r}"
    assert result.name == stage.name, f"result name {result.name!r} != stage name {stage.name!r}"
    for d in result.drops:
        assert isinstance(d.id, str) and d.id, f"a drop has no id: {d!r}"
        assert isinstance(d.reason, str) and d.reason.strip(), f"drop {d.id!r} has no reason"
    if isinstance(result.output, AlignmentBatch):
        _check_array_result(result)
        return
    ids = _input_ids(batch)
    assert ids is not None, (
        f"per-item stage {stage.kind}:{stage.name} got a {type(batch).__name__}, not a sequence"
    )
    assert result.n_in == len(ids), f"n_in = {result.n_in} but the batch had {len(ids)} items"
    problems = id_accounting_problems(ids, result, one_to_one=stage.kind != "evolve")
    assert not problems, f"stage {stage.kind}:{stage.name}: {'; '.join(problems)}"


def _check_array_result(result: StageResult[Any]) -> None:
    out: AlignmentBatch = result.output
    assert bool((out.rejected_by == KEPT).all()), "the output batch holds rows that a filter removed"
    removed = sum(f.removed for f in result.filters)
    assert removed + len(out) == result.n_in, (
        f"rows not accounted for: {result.n_in} in, {len(out)} kept, {removed} removed by filters"
    )
    expected_in = result.n_in
    for f in result.filters:
        assert f.reason.strip(), f"filter {f.name!r} has no reason"
        assert f.n_in == expected_in, (
            f"filter {f.name!r} says {f.n_in} rows reached it, expected {expected_in}"
        )
        assert 0 <= f.removed <= f.n_in, f"filter {f.name!r} removed {f.removed} of {f.n_in}"
        expected_in -= f.removed
    if isinstance(result.detail, AlignmentBatch):
        full = result.detail
        assert len(full) == result.n_in, f"the full batch has {len(full)} rows, n_in is {result.n_in}"
        assert full.kept() == out, "the output is not the kept rows of the full batch"
        assert full.filter_counts() == {f.name: f.removed for f in result.filters}, "filter counts disagree"
        assert all(r.strip() for r in full.filter_reasons), "a filter of the batch has no reason"


def _outputs_equal(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_outputs_equal(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


def opened(stage: Stage, context: RunContext | None) -> Stage:
    """``stage``, opened with ``context`` when there is one."""
    if context is not None:
        stage.open(context)
    return stage


def _run_once(stage: Stage, batch: Any, context: RunContext | None) -> StageResult[Any]:
    try:
        return opened(stage, context).run(batch)
    finally:
        stage.close()


def check_deterministic(
    factory: StageFactory,
    config: Mapping[str, Any],
    make_input: Callable[[], Any],
    context: RunContext | None = None,
) -> None:
    """Rule 5: two stages built with the same seed give equal results on equal inputs."""
    seeded = {**config, "seed": int(config.get("seed", 0)) + 7}
    first = _run_once(factory(seeded), make_input(), context)
    second = _run_once(factory(seeded), make_input(), context)
    assert _outputs_equal(first.output, second.output), "same seed and input gave different outputs"
    assert [(d.id, d.reason, d.filter) for d in first.drops] == [
        (d.id, d.reason, d.filter) for d in second.drops
    ], "same seed and input gave different drops"
    assert [f.to_dict() for f in first.filters] == [f.to_dict() for f in second.filters], (
        "same seed and input gave different filter counts"
    )
    if isinstance(first.detail, AlignmentBatch) or isinstance(second.detail, AlignmentBatch):
        assert first.detail == second.detail, "same seed and input gave different full batches"


def check_log_serialisable(result: StageResult[Any]) -> None:
    """Rule 6: the StageLog the sinks receive is JSON-serialisable."""
    from dexonomy_core.logging.sink import make_stage_log

    log = make_stage_log(result, sample_size=32)
    json.dumps(log.to_dict(), allow_nan=True)
    if isinstance(result.output, AlignmentBatch):
        assert len(log.records) + len(log.drops) <= 32, "the log of an array batch is not bounded"


def check_empty_batch(stage: Stage, context: RunContext | None = None) -> None:
    """Rule 7: a per-item stage accepts an empty batch."""
    result = _run_once(stage, [], context)
    assert isinstance(result, StageResult), f"run([]) returned {type(result).__name__}"
    assert result.n_in == 0 and result.n_out == 0 and not result.drops, "run([]) produced items"


def check_close(stage: Stage) -> None:
    """Rule 8: close() after a run returns, twice."""
    stage.close()
    stage.close()


RULES = (
    "attributes and protocol",
    "unknown config key rejected",
    "result, reasons and ids",
    "same seed, same result",
    "log is JSON",
    "empty batch",
    "close",
)


def _rules(
    factory: StageFactory,
    make_input: Callable[[], Any],
    config: dict[str, Any],
    context: RunContext | None,
    seen: dict[str, Any],
) -> tuple[Stage, list[tuple[str, Callable[[], None]]]]:
    """The stage under check and every rule as ``(name, check)`` in order; a check returns or
    raises. The first run's result goes to ``seen["result"]`` once its checks hold."""
    stage = factory(config)
    batch = make_input()

    def first_run() -> None:
        result = opened(stage, context).run(batch)
        check_result(stage, batch, result)
        seen["result"] = result

    def log() -> None:
        assert "result" in seen, "no result to log (the run failed)"
        check_log_serialisable(seen["result"])

    rules: list[tuple[str, Callable[[], None]]] = [
        (RULES[0], lambda: check_attributes(stage)),
        (RULES[1], lambda: check_rejects_unknown_keys(factory, config)),
        (RULES[2], first_run),
        (RULES[3], lambda: check_deterministic(factory, config, make_input, context)),
        (RULES[4], log),
    ]
    if getattr(stage, "kind", None) != "align":
        rules.append((RULES[5], lambda: check_empty_batch(factory(config), context)))
    rules.append((RULES[6], lambda: check_close(stage)))
    return stage, rules


def run_checks(
    factory: StageFactory,
    make_input: Callable[[], Any],
    config: Mapping[str, Any] | None = None,
    context: RunContext | None = None,
) -> list[tuple[str, str]]:
    """Every rule in turn: a list of (rule, ``""`` if it holds else what is wrong).

    A rule whose check raises something other than AssertionError fails with that error's
    message; later rules still run where they can.
    """
    outcome: list[tuple[str, str]] = []
    _stage, rules = _rules(factory, make_input, dict(config or {}), context, {})
    for name, check in rules:
        try:
            check()
        except AssertionError as exc:
            outcome.append((name, str(exc) or "assertion failed"))
        except Exception as exc:
            outcome.append((name, f"{type(exc).__name__}: {exc}"))
        else:
            outcome.append((name, ""))
    return outcome


def check_stage(
    factory: StageFactory,
    make_input: Callable[[], Any],
    config: Mapping[str, Any] | None = None,
    context: RunContext | None = None,
) -> StageResult[Any]:
    """Run every rule once, raising AssertionError at the first that breaks; returns the result
    of the first run (for further checks).

    Args:
        factory: builds the stage from a config mapping (the registered factory).
        make_input: returns a fresh, small input batch (same content on every call).
        config: config values to start from (must be valid).
        context: the run context the stage is opened with (None: not opened).
    """
    seen: dict[str, Any] = {}
    stage, rules = _rules(factory, make_input, dict(config or {}), context, seen)
    try:
        for _name, check in rules:
            check()
    finally:
        stage.close()
    result: StageResult[Any] = seen["result"]
    return result


class StageConformance:
    """Pytest mix-in: subclass it as ``Test<Name>`` and define the three members below.

    Attributes:
        config: config values the stage is built with (must be valid, keep it fast).
    """

    config: Mapping[str, Any] = {}

    def make_stage(self, config: Mapping[str, Any]) -> Stage:
        """Build the stage under test (usually its registered factory)."""
        raise NotImplementedError("define make_stage(self, config) in the test class")

    def make_input(self) -> Any:
        """A fresh, small input batch (same content on every call)."""
        raise NotImplementedError("define make_input(self) in the test class")

    def make_context(self) -> RunContext | None:
        """The run context the stage is opened with before each run (default: none)."""
        return None

    def _stage(self) -> Stage:
        return self.make_stage(dict(self.config))

    def test_conformance_attributes(self) -> None:
        check_attributes(self._stage())

    def test_conformance_rejects_unknown_config_keys(self) -> None:
        check_rejects_unknown_keys(self.make_stage, dict(self.config))

    def test_conformance_drops_have_reasons_and_ids_are_preserved(self) -> None:
        stage = self._stage()
        batch = self.make_input()
        result = _run_once(stage, batch, self.make_context())
        check_result(stage, batch, result)
        check_log_serialisable(result)
        check_close(stage)

    def test_conformance_same_seed_same_result(self) -> None:
        check_deterministic(self.make_stage, dict(self.config), self.make_input, self.make_context())

    def test_conformance_empty_batch(self) -> None:
        stage = self._stage()
        if stage.kind == "align":
            import pytest

            pytest.skip("an alignment request is not an item batch")
        check_empty_batch(stage, self.make_context())


_CHAIN = ("align", "refine", "validate", "evolve")


def standard_input(
    kind: str,
    context: RunContext,
    *,
    upstream: Mapping[str, str] | None = None,
    scale: float = 0.06,
    samples: int = 512,
    attempts: int = 8,
) -> Callable[[], Any]:
    """A ``make_input`` for a stage of ``kind``: an alignment request over the context's first
    object and templates, carried through the registered stages upstream of ``kind``
    (``upstream``: kind -> name, default: each kind's stage registered as the default on the
    context's device) once; every call returns the same batch.

    Raises:
        ConfigError: the context lacks objects, templates or registries, or the upstream stages
            produce nothing to check with (say which).
    """
    from dexonomy_core.pipeline import Pipeline, adapt
    from dexonomy_core.records import AlignmentRequest

    if kind not in _CHAIN:
        raise ConfigError(f"stage kind {kind!r} is not one of {', '.join(_CHAIN)}", "check a known kind")
    if not context.objects or context.registries is None:
        raise ConfigError("the check needs a context with objects and registries", "give both")
    templates = tuple(context.templates)
    if not templates:
        raise ConfigError(f"hand {context.hand.name} has no template to check with", "pick another type")
    request = AlignmentRequest(
        batch_id="check",
        hand=context.hand.name,
        templates=templates,
        objects=context.objects[:1],
        scales=(scale,),
        samples=samples,
        seed=context.seed,
    )
    before = _CHAIN[: _CHAIN.index(kind)]
    names = {k: context.registries.stages.default_name(k, context.device) for k in before}
    names.update(upstream or {})
    batch: Any = request
    if before:
        regs = context.registries
        stages = [regs.stages.get_stage(k, names[k])({}) for k in before]
        with Pipeline(stages, registries=regs, context=context) as pipeline:
            chain = pipeline.run(request, take=attempts)
        batch = adapt(chain.output, kind, attempts)
        if kind == "evolve":  # evolve takes the validated grasps
            batch = list(chain.results[-1].output)
        if not batch:
            made = ", ".join(f"{r.kind}:{r.name} {r.n_out}/{r.n_in}" for r in chain.results)
            raise ConfigError(
                f"the upstream stages made no input for {kind} ({made})",
                "check with another --type, --objects or --hand",
            )
    frozen = batch

    def make_input() -> Any:
        return list(frozen) if isinstance(frozen, list) else frozen

    return make_input
