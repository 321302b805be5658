"""The conformance suite every stage implementation must pass.

Two ways to use it. In a test module, subclass :class:`StageConformance` (pytest collects the
subclass because its name starts with ``Test``)::

    from dexonomy_core.stages.conformance import StageConformance

    class TestWarpAligner(StageConformance):
        config = {"iterations": 10}

        def make_stage(self, config):
            return WarpAligner(config)

        def make_input(self):
            return AlignmentRequest(...)        # small, fast, built fresh on every call

or call :func:`check_stage` anywhere (a plugin's own CI, a notebook): it raises
``AssertionError`` naming the first rule that is broken.

The rules:

1. the stage has a ``kind`` among the registered kinds, a ``name``, and a ``config`` that is a
   pydantic :class:`~dexonomy_core.stages.StageConfig` with ``extra="forbid"`` and a ``seed``;
2. an unknown config key is a one-line :class:`~dexonomy_core.errors.ConfigError`;
3. ``run`` returns a :class:`~dexonomy_core.stages.StageResult` of the stage's kind and name;
4. every dropped item carries an input id and a non-empty reason, and ids are preserved: per-item
   stages keep or drop each input id exactly once (``evolve``: drops name input ids);
   array stages account for every row (kept + removed per filter = rows in), every filter has a
   reason, and the output holds only kept rows;
5. the same seed and the same input give the same result (outputs and drops);
6. the stage's log (the logging rule) is JSON-serialisable;
7. per-item stages accept an empty batch and return an empty result.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from typing import Any

from pydantic import BaseModel

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.alignment import KEPT, AlignmentBatch
from dexonomy_core.registries import STAGE_KINDS
from dexonomy_core.stages.base import Stage, StageConfig, StageResult, id_accounting_problems, item_id

StageFactory = Callable[[Mapping[str, Any]], Stage]
UNKNOWN_KEY = "no_such_option_for_conformance"


def check_attributes(stage: Any) -> None:
    """Rule 1: kind, name and a strict, seeded pydantic config."""
    assert isinstance(stage, Stage), f"{type(stage).__name__} lacks kind/name/config/run"
    assert stage.kind in STAGE_KINDS, f"stage kind {stage.kind!r} is not one of {STAGE_KINDS}"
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


def check_deterministic(
    factory: StageFactory, config: Mapping[str, Any], make_input: Callable[[], Any]
) -> None:
    """Rule 5: two stages built with the same seed give equal results on equal inputs."""
    seeded = {**config, "seed": int(config.get("seed", 0)) + 7}
    first = factory(seeded).run(make_input())
    second = factory(seeded).run(make_input())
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


def check_empty_batch(stage: Stage) -> None:
    """Rule 7: a per-item stage accepts an empty batch."""
    result = stage.run([])
    assert isinstance(result, StageResult), f"run([]) returned {type(result).__name__}"
    assert result.n_in == 0 and result.n_out == 0 and not result.drops, "run([]) produced items"


def check_stage(
    factory: StageFactory, make_input: Callable[[], Any], config: Mapping[str, Any] | None = None
) -> StageResult[Any]:
    """Run every rule once; returns the result of the first run (for further checks).

    Args:
        factory: builds the stage from a config mapping (the registered factory).
        make_input: returns a fresh, small input batch (same content on every call).
        config: config values to start from (must be valid).
    """
    config = dict(config or {})
    stage = factory(config)
    check_attributes(stage)
    check_rejects_unknown_keys(factory, config)
    batch = make_input()
    result = stage.run(batch)
    check_result(stage, batch, result)
    check_deterministic(factory, config, make_input)
    check_log_serialisable(result)
    if stage.kind != "align":
        check_empty_batch(factory(config))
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

    def _stage(self) -> Stage:
        return self.make_stage(dict(self.config))

    def test_conformance_attributes(self) -> None:
        check_attributes(self._stage())

    def test_conformance_rejects_unknown_config_keys(self) -> None:
        check_rejects_unknown_keys(self.make_stage, dict(self.config))

    def test_conformance_drops_have_reasons_and_ids_are_preserved(self) -> None:
        stage = self._stage()
        batch = self.make_input()
        result = stage.run(batch)
        check_result(stage, batch, result)
        check_log_serialisable(result)

    def test_conformance_same_seed_same_result(self) -> None:
        check_deterministic(self.make_stage, dict(self.config), self.make_input)

    def test_conformance_empty_batch(self) -> None:
        stage = self._stage()
        if stage.kind == "align":
            import pytest

            pytest.skip("an alignment request is not an item batch")
        check_empty_batch(stage)
