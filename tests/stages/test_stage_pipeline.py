"""The pipeline chains registered stages, times them, and feeds every sink."""

from __future__ import annotations

import numpy as np
import pytest
from stage_toys import TOY_STAGES, ToyAligner, ToyRefiner, make_request

from dexonomy_core.errors import ConfigError, StageError, UnknownNameError
from dexonomy_core.logging import MemorySink, RunInfo
from dexonomy_core.pipeline import Pipeline, build_stage
from dexonomy_core.plugins import Registries
from dexonomy_core.records import AlignmentBatch, Grasp, GraspTemplate
from dexonomy_core.stages import BaseStage

SPECS = [
    {"kind": "align", "name": "toy", "config": {"seed": 1, "max_distance": 0.12}},
    {"kind": "refine", "name": "toy", "config": {"max_energy": 0.006}},
    {"kind": "validate", "name": "toy", "config": {"seed": 2}},
    {"kind": "evolve", "name": "toy"},
]


@pytest.fixture
def regs() -> Registries:
    regs = Registries()
    regs.stages.current_source = "tests"
    for cls in TOY_STAGES:
        regs.stages.add(cls.kind, cls.name, cls)
    return regs


def test_pipeline_chains_stages_by_kind_and_name(regs: Registries, tmp_path) -> None:
    sink = MemorySink()
    run = RunInfo.create(tmp_path / "run", seed=1, config={"stages": SPECS})
    with Pipeline(SPECS, sinks=[sink], run=run, registries=regs) as pipeline:
        result = pipeline.run(make_request(300))
    assert sink.opened and sink.closed
    kinds = [r.kind for r in result.results]
    assert kinds == ["align", "refine", "validate", "evolve"]
    counts = result.stage_counts
    # Each stage's input is the previous stage's output.
    assert counts["refine:toy"]["in"] == counts["align:toy"]["out"]
    assert counts["validate:toy"]["in"] == counts["refine:toy"]["out"]
    assert counts["evolve:toy"]["in"] == counts["validate:toy"]["out"]
    assert counts["align:toy"]["in"] == 300 * 2 * 2 * 2
    assert all(n["out"] <= n["in"] for n in counts.values())
    assert all(s >= 0.0 for s in result.seconds_by_stage.values())
    assert isinstance(result.results[0].output, AlignmentBatch)
    assert all(isinstance(g, Grasp) and g.success for g in result.results[2].output)
    assert all(isinstance(t, GraspTemplate) and t.n_evo == 1 for t in result.output)
    # Ids are preserved from alignment to validation.
    align_ids = set(result.results[0].output.ids())
    assert {g.id for g in result.results[2].output} <= align_ids
    # Every stage reached the sink; the array batch was bounded, per-item batches were not.
    assert [log.stage for log in sink.logs] == list(counts)
    align_log, refine_log = sink.logs[0], sink.logs[1]
    assert align_log.sampled and len(align_log.records) + len(align_log.drops) <= run.log_sample_size
    assert len(refine_log.records) == counts["refine:toy"]["out"]
    assert len(refine_log.drops) == counts["refine:toy"]["in"] - counts["refine:toy"]["out"]


def test_pipeline_times_each_stage(regs: Registries) -> None:
    class Slow(BaseStage):
        kind = "refine"
        name = "slow"

        def run(self, batch):
            import time

            time.sleep(0.05)
            return ToyRefiner().run(batch)

    result = Pipeline([ToyAligner(), Slow()]).run(make_request(10))
    assert result.results[1].seconds >= 0.05
    assert result.results[0].seconds < result.results[1].seconds


def test_same_seed_same_pipeline_result(regs: Registries) -> None:
    a = Pipeline(SPECS, registries=regs).run(make_request(100))
    b = Pipeline(SPECS, registries=regs).run(make_request(100))
    assert a.results[0].detail == b.results[0].detail
    assert [g.id for g in a.results[2].output] == [g.id for g in b.results[2].output]
    other = [dict(SPECS[0], config={"seed": 9, "max_distance": 0.12}), *SPECS[1:]]
    c = Pipeline(other, registries=regs).run(make_request(100))
    assert not np.array_equal(a.results[0].detail.T_hand_obj, c.results[0].detail.T_hand_obj)


def test_unknown_stage_lists_valid_names(regs: Registries) -> None:
    with pytest.raises(UnknownNameError, match="toy"):
        build_stage({"kind": "refine", "name": "tyo"}, regs)


def test_bad_specs_and_configs_are_one_line_errors(regs: Registries) -> None:
    with pytest.raises(ConfigError, match="unknown key 'max_energi'"):
        build_stage({"kind": "refine", "name": "toy", "config": {"max_energi": 1}}, regs)
    with pytest.raises(ConfigError, match="max_energy"):
        build_stage({"kind": "refine", "name": "toy", "config": {"max_energy": "lots"}}, regs)
    with pytest.raises(ConfigError, match="not one of"):
        build_stage({"kind": "polish", "name": "toy"}, regs)
    with pytest.raises(ConfigError):
        build_stage({"kind": "refine", "nme": "toy"}, regs)
    with pytest.raises(ConfigError, match="no stages"):
        Pipeline([], registries=regs)
    with pytest.raises(ConfigError, match="no run"):
        Pipeline(SPECS, sinks=[MemorySink()], registries=regs)


def test_factory_returning_a_non_stage_is_refused(regs: Registries) -> None:
    regs.stages.add("refine", "broken", lambda config: object())
    with pytest.raises(StageError, match="not a Stage"):
        build_stage({"kind": "refine", "name": "broken"}, regs)


def test_sinks_by_name_come_from_the_plugin_registry(tmp_path) -> None:
    """The built-in MCAP sink is found by name through the real entry point."""
    from dexonomy_core.plugins import registries

    run = RunInfo.create(tmp_path, seed=0, config={})
    with Pipeline([ToyAligner(), ToyRefiner()], sinks=["mcap"], run=run) as p:
        p.run(make_request(20))
        assert [s.name for s in p.sinks] == ["mcap"]
    assert "mcap" in registries().sinks
    assert list(tmp_path.glob("*.mcap"))


def test_stages_and_sinks_registered_by_a_plugin_run_in_a_pipeline(tmp_path) -> None:
    """A plugin object implementing dexonomy_register_stages / dexonomy_register_sinks, loaded by pluggy."""
    from dexonomy_core.hookspecs import hookimpl
    from dexonomy_core.plugins import collect_registries, new_plugin_manager

    sinks: list[MemorySink] = []

    class Plugin:
        @hookimpl
        def dexonomy_register_stages(self, registry) -> None:
            for cls in TOY_STAGES:
                registry.add(cls.kind, cls.name, cls)

        @hookimpl
        def dexonomy_register_sinks(self, registry) -> None:
            registry.add("memory", lambda run: sinks.append(MemorySink(run)) or sinks[-1])

    pm = new_plugin_manager(load_entry_points=False)
    pm.register(Plugin(), name="toy_plugin")
    regs = collect_registries(pm)
    assert regs.stages.entry("refine:toy").source == "toy_plugin"
    run = RunInfo.create(tmp_path, seed=3)
    with Pipeline(SPECS[:2], sinks=["memory"], run=run, registries=regs) as pipeline:
        result = pipeline.run(make_request(30))
    assert len(sinks) == 1 and sinks[0].run is run and sinks[0].closed
    assert [log.stage for log in sinks[0].logs] == ["align:toy", "refine:toy"]
    assert sinks[0].logs[1].n_in == result.results[0].n_out


def test_a_sink_that_fails_to_open_is_named_and_the_opened_ones_are_closed(
    regs: Registries, tmp_path
) -> None:
    class NoDisk(MemorySink):
        name = "no_disk"

        def open(self, run) -> None:
            raise OSError("read-only file system")

    good = MemorySink()
    run = RunInfo.create(tmp_path, seed=0)
    pipeline = Pipeline(SPECS[:1], sinks=[good, NoDisk()], run=run, registries=regs)
    with pytest.raises(StageError, match="sink 'no_disk' failed to open: read-only file system"):
        pipeline.open()
    assert good.opened and good.closed and pipeline.sinks == []
    with pytest.raises(UnknownNameError, match="memroy"):
        Pipeline(SPECS[:1], sinks=["memroy"], run=run, registries=regs)  # before any work
