"""The conformance suite passes on conforming stages of every kind and catches broken ones."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import pytest
from pydantic import ConfigDict
from stage_toys import (
    ToyAligner,
    ToyEvolver,
    ToyRefiner,
    ToyValidator,
    make_candidates,
    make_request,
)

from dexonomy_core.conformance import StageConformance, check_stage
from dexonomy_core.errors import StageError
from dexonomy_core.records import AlignmentCandidate, RefinedGrasp
from dexonomy_core.stages import Drop, StageConfig, StageResult


class TestToyAligner(StageConformance):
    config: ClassVar[dict[str, Any]] = {"max_distance": 0.12}

    def make_stage(self, config):
        return ToyAligner(config)

    def make_input(self):
        return make_request(50)


class TestToyRefiner(StageConformance):
    config: ClassVar[dict[str, Any]] = {"max_energy": 0.004}

    def make_stage(self, config):
        return ToyRefiner(config)

    def make_input(self):
        return make_candidates()


def _refined() -> list[RefinedGrasp]:
    return ToyRefiner({"max_energy": 1.0}).run(make_candidates()).output


class TestToyValidator(StageConformance):
    def make_stage(self, config):
        return ToyValidator(config)

    def make_input(self):
        return _refined()


class TestToyEvolver(StageConformance):
    config: ClassVar[dict[str, Any]] = {"max_n_evo": 1}

    def make_stage(self, config):
        return ToyEvolver(config)

    def make_input(self):
        return ToyValidator({"limit_m": 1.0}).run(_refined()).output


def test_toy_inputs_exercise_both_outcomes() -> None:
    """The inputs above make every toy stage both keep and drop (so the suite checks drops)."""
    result = ToyRefiner({"max_energy": 0.004}).run(make_candidates())
    assert result.n_out > 0 and result.drops
    full = ToyAligner({"max_distance": 0.12}).run(make_request(50))
    assert full.n_out > 0 and all(f.removed > 0 for f in full.filters)
    val = ToyValidator().run(_refined())
    assert val.n_out > 0 and val.drops


# ------------------------------------------------------------------ broken stages are caught


class _NoReason(ToyRefiner):
    def run(self, batch: Sequence[AlignmentCandidate]) -> StageResult[Any]:
        r = super().run(batch)
        r.drops = [Drop(d.id, "", d.filter) for d in r.drops]
        return r


class _LosesIds(ToyRefiner):
    def run(self, batch: Sequence[AlignmentCandidate]) -> StageResult[Any]:
        r = super().run(batch)
        r.drops = r.drops[1:]
        return r


class _Unseeded(ToyAligner):
    counter = 0

    def run(self, batch):  # type: ignore[no-untyped-def]
        type(self).counter += 1
        self.config = self.config.model_copy(update={"seed": self.config.seed + type(self).counter})
        return super().run(batch)


class _LaxConfig(ToyRefiner):
    class Config(StageConfig):
        model_config = ConfigDict(extra="ignore", frozen=True)
        max_energy: float = 0.004
        pregrasp_margin: float = 0.02


class _MiscountedFilters(ToyAligner):
    def run(self, batch):  # type: ignore[no-untyped-def]
        r = super().run(batch)
        r.filters = r.filters[:1]
        return r


@pytest.mark.parametrize(
    ("cls", "make_input", "message"),
    [
        (_NoReason, make_candidates, "has no reason"),
        (_LosesIds, make_candidates, "neither kept nor dropped"),
        (_Unseeded, lambda: make_request(20), "same seed"),
        (_LaxConfig, make_candidates, "extra='forbid'"),
        (_MiscountedFilters, lambda: make_request(20), "not accounted for"),
    ],
)
def test_conformance_catches_broken_stages(cls, make_input, message) -> None:
    with pytest.raises(AssertionError, match=message):
        check_stage(cls, make_input)


def test_unknown_key_check_catches_lax_configs() -> None:
    from dexonomy_core.conformance import check_rejects_unknown_keys

    with pytest.raises(AssertionError, match="was accepted"):
        check_rejects_unknown_keys(_LaxConfig, {})
    check_rejects_unknown_keys(ToyRefiner, {})


def test_from_items_refuses_lost_ids() -> None:
    cands = make_candidates()
    with pytest.raises(StageError, match="lost track of ids"):
        StageResult.from_items("refine", "toy", cands, [], [Drop(cands[0].id, "x")])
