"""The ``validate:mjwarp`` stage on Warp's CPU device: the conformance suite, the CPU validator's
verdicts and records on real Allegro grasps, and its one-line errors.

MuJoCo Warp compiles its kernels on the first step (about a minute on 2 cores, then cached in
``WARP_CACHE_PATH``); the grasps are simulated once per module and shared by the tests.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from validate_helpers import allegro_box_grasp, box_vertices, refined_grasp, write_object_folder

from dexonomy_core.conformance import StageConformance
from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import DIRECTIONS, RefinedGrasp

pytest.importorskip("mujoco_warp", reason="validate:mjwarp needs mujoco-warp (pip install 'dexonomy[gpu]')")

EDGE = 0.04
SCALE = EDGE / 2 * math.sqrt(3)  # the normalised cube has an AABB diagonal of 2
CPU = {"device": "cpu"}


def refined(gid: str, g: dict, object_id: str = "cube") -> RefinedGrasp:
    return refined_grasp(gid, g, scale=SCALE, object_id=object_id)


_WORLD: dict = {}


def _world() -> dict:
    """A cube object folder and real Allegro grasps of it (closed on it in simulation), once."""
    if not _WORLD:
        import atexit
        import shutil
        import tempfile
        from pathlib import Path

        from dexonomy_core.hand import load_hand

        root = Path(tempfile.mkdtemp(prefix="dexonomy-mjwarp-"))
        atexit.register(shutil.rmtree, root, True)
        for name in ("cube", "cube2"):  # the same cube under two ids: two object-scales
            write_object_folder(root, name, [box_vertices(EDGE) / SCALE])
        hand = load_hand("allegro")
        g = allegro_box_grasp(hand, edge=EDGE)
        loose = allegro_box_grasp(hand, edge=EDGE, squeeze=0.0, gap=0.06)
        away = g["obj_pose"].copy()
        away[0] += 0.15
        deep = g["obj_pose"].copy()
        deep[0] -= 0.025  # the cube pushed 2.5 cm into the palm
        grasps = {
            "holds": g,
            "no_squeeze": {**g, "squeeze": g["grasp"]},
            "loose": loose,
            "away": {**g, "obj_pose": away},
            "deep": {**g, "obj_pose": deep},
        }
        _WORLD.update(root=root, grasps=grasps)
    return _WORLD


def _batch(names=None) -> list[RefinedGrasp]:
    grasps = _world()["grasps"]
    if names:
        return [refined(n, grasps[n]) for n in names]
    twins = [refined(f"{n}@cube2", grasps[n], "cube2") for n in ("holds", "no_squeeze")]
    return [refined(n, grasps[n]) for n in grasps] + twins + [refined("ghost", grasps["holds"], "nope")]


def _stage(name: str, **config):
    from dexonomy_core.plugins import registries

    factory = registries().stages.get_stage("validate", name)
    return factory({"objects_dir": str(_world()["root"]), **config})


@pytest.fixture(scope="module")
def judged() -> dict:
    """friction -> validator -> id -> (kept?, the Grasp record), for the CPU and MuJoCo Warp stages."""
    out: dict = {}
    for friction in ("normal", "hard"):
        for name, extra in (("mujoco", {}), ("mjwarp", CPU)):
            result = _stage(name, friction=friction, **extra).run(_batch())
            records = {g.id: (True, g) for g in result.output}
            records.update({d.id: (False, d.record) for d in result.drops})
            out.setdefault(friction, {})[name] = (result, records)
    return out


@pytest.mark.parametrize("friction", ["normal", "hard"])
def test_verdicts_and_records_match_the_cpu_validator(judged, friction):
    """Same kept/dropped grasps, filters, failed directions and record layout as validate:mujoco
    on real grasps that hold, slip out without a squeeze, start out of the hand or too deep."""
    (cpu_result, cpu), (warp_result, warp) = judged[friction]["mujoco"], judged[friction]["mjwarp"]
    assert set(cpu) == set(warp) and len(cpu) == 8
    assert warp["holds"][0] and cpu["holds"][0]
    assert not warp["away"][0] and not warp["deep"][0] and not warp["ghost"][0]
    for gid in cpu:
        (ok_c, c), (ok_w, w) = cpu[gid], warp[gid]
        assert ok_c == ok_w, f"{gid}: CPU {c.validation.reason!r}, MuJoCo Warp {w.validation.reason!r}"
        fc, fw = c.failed_stage, w.failed_stage
        assert (fc.filter if fc else "") == (fw.filter if fw else ""), gid
        assert w.validation is not None and w.validation.friction == friction
        assert w.verdicts[0].stage == "validate" and w.verdicts[0].name == "mjwarp"
        # the record as on the CPU: directions after the failed one not simulated (NaN)
        simulated = ~np.isnan(w.validation.displacement)
        if fw is None or fw.filter == "displacement" or fw.filter == "rotation":
            failed = DIRECTIONS.index(w.validation.reason.split(" under ")[1].split()[0]) if fw else 5
            assert simulated[: failed + 1].all() and not simulated[failed + 1 :].any(), gid
        else:
            assert not simulated.any(), gid
    assert warp["deep"][1].failed_stage.reason == cpu["deep"][1].failed_stage.reason  # same precheck
    assert "no convex pieces" in warp["ghost"][1].failed_stage.reason
    held = warp["holds"][1].validation
    assert np.all(held.displacement < 0.05) and held.sim_steps > 200
    assert warp_result.removed_by() == cpu_result.removed_by()


def test_object_scales_batched_together_do_not_touch_each_other(judged):
    """Two object-scales in one batch (the same cube under two ids, so any piece of the other
    one left in reach would double the contacts): each grasp moves as its twin does."""
    for friction in ("normal", "hard"):
        _, warp = judged[friction]["mjwarp"]
        for name in ("holds", "no_squeeze"):
            a, b = warp[name][1].validation, warp[f"{name}@cube2"][1].validation
            assert a.success == b.success and a.reason == b.reason
            np.testing.assert_allclose(a.displacement, b.displacement, atol=1e-6)


def test_compacting_finished_worlds_changes_no_verdict(judged):
    """The force phase drops its finished worlds from the batch (their verdicts are known):
    with and without that compaction the same grasps hold, moved the same."""
    stage = _stage("mjwarp", friction="normal", compact_below=0.0, **CPU)
    whole = stage.run(_batch())
    assert all(t.compactions == 0 and len(t.worlds) == 1 for t in stage.batch_timings)
    _, compacted = judged["normal"]["mjwarp"]
    kept = {g.id for g in whole.output}
    assert kept == {gid for gid, (ok, _) in compacted.items() if ok}
    for g in whole.output:
        np.testing.assert_allclose(
            g.validation.displacement, compacted[g.id][1].validation.displacement, atol=2e-4
        )


def test_the_default_batch_compacts_and_records_where_its_time_went():
    """Six grasps simulated (the deep one fails its precheck, the ghost has no object)."""
    stage = _stage("mjwarp", friction="normal", **CPU)
    stage.run(_batch())
    (t,) = stage.batch_timings
    assert t.compactions >= 1 and t.worlds[0] == 6 * 6 and t.worlds == sorted(t.worlds, reverse=True)
    assert t.world_steps > 0 and t.trajectory > 0 and t.forces > 0 and t.prepare > 0


class TestMjwarpValidateConformance(StageConformance):
    config = CPU

    def make_stage(self, config):
        return _stage("mjwarp", **config)

    def make_input(self):
        return _batch(["holds", "no_squeeze"])


def test_an_overflow_of_the_contact_buffer_is_an_error_not_a_warning():
    with pytest.raises(ConfigError, match="ran out of contacts") as err:
        _stage("mjwarp", nconmax=1, **CPU).run(_batch(["holds"]))
    assert "\n" not in str(err.value) and "nconmax" in str(err.value)


def test_bad_settings_are_one_line_errors(monkeypatch):
    import sys

    with pytest.raises(ConfigError, match="device") as err:
        _stage("mjwarp", device="gpu")
    assert "\n" not in str(err.value)
    with pytest.raises(ConfigError, match="timestep"):
        _stage("mjwarp", timestep=0.003, **CPU)
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()
    if not wp.is_cuda_available():
        with pytest.raises(ConfigError, match="no CUDA device") as err:
            _stage("mjwarp", device="cuda")
        assert "\n" not in str(err.value)
    monkeypatch.setitem(sys.modules, "mujoco_warp", None)  # as if not installed
    with pytest.raises(ConfigError, match=r"pip install 'dexonomy\[gpu\]'") as err:
        _stage("mjwarp", **CPU)
    assert "\n" not in str(err.value)


@pytest.mark.gpu
def test_cuda_gives_the_cpu_validators_verdicts():
    from dexonomy_core.warp_support import import_warp

    if not import_warp().is_cuda_available():
        pytest.skip("no CUDA device")
    for friction in ("normal", "hard"):
        cpu = _stage("mujoco", friction=friction).run(_batch())
        gpu = _stage("mjwarp", friction=friction, device="cuda").run(_batch())
        assert [g.id for g in gpu.output] == [g.id for g in cpu.output]


def test_host_processes_prepare_the_grasps_as_this_process_does():
    """Prechecks, starting states and waypoints from worker processes equal those made here."""
    from dexonomy_plugins.validate_mjwarp.host import prepare_all
    from dexonomy_plugins.validate_mujoco.batch import ValidationPool, ValidatorCache

    stage = _stage("mjwarp", jobs=2, **CPU)
    jobs = [stage._job(r) for r in _batch()]
    here, facts_here = prepare_all(ValidatorCache(stage.config), jobs, None)
    with ValidationPool(stage.config, 2) as pool:
        there, facts_there = prepare_all(ValidatorCache(stage.config), jobs, pool)
    assert [s.outcome.success for s in here] == [s.outcome.success for s in there]
    assert [s.outcome.reason for s in here] == [s.outcome.reason for s in there]
    assert sum(s.outcome.success for s in here) == 6 and set(facts_here) == set(facts_there)
    for a, b in zip(here, there, strict=True):
        if a.outcome.success:
            for name in ("qpos", "mocap_pos", "mocap_quat", "ctrl", "pos", "quat", "targets"):
                np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
            assert a.holds == b.holds and len(a.holds) == len(a.pos)


def test_synth_validates_on_mujoco_warp_in_groups(tmp_path, demo_objects):
    """`synth --validator mjwarp --validate-batch N` on Warp's CPU device: the units of an
    epoch are validated together, every attempt that reached validation judged by mjwarp."""
    from dexonomy_core.dataset import load_run
    from dexonomy_core.synth import SynthConfig, synthesize

    out = tmp_path / "run"
    summary = synthesize(
        SynthConfig(
            hand="allegro", types="fingertip", objects_dir=str(demo_objects), out=str(out), scales=[0.04],
            attempts=3, epochs=1, jobs=1, seed=3, sinks=[], validator="mjwarp", validate={"device": "cpu"},
            validate_batch=100,
        )
    )  # fmt: skip
    grasps = load_run(out).grasps()
    judged = [v for g in grasps for v in g.verdicts if v.stage == "validate"]
    assert judged and all(v.name == "mjwarp" for v in judged)
    assert summary["successes"] >= 1 and summary["units_finished"] == 2
