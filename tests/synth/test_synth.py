"""`dexonomy synth` end to end on real hands, real MuJoCo and prepared meshes: outputs, summary
keys, resume after kill -9, configuration guard."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.dataset import SUMMARY_KEYS, load_run
from dexonomy_core.errors import ConfigError
from dexonomy_core.synth import SynthConfig, synthesize

BASE = dict(hand="allegro", types="fingertip", scales=[0.04], attempts=4, epochs=2, jobs=1, seed=3)


def _ids(run: Path) -> list[str]:
    return sorted(str(i) for i in load_run(run).columns["id"])


def test_synth_end_to_end(tmp_path: Path, demo_objects: Path) -> None:
    out = tmp_path / "run"
    summary = synthesize(SynthConfig(**BASE, objects_dir=str(demo_objects), out=str(out)))
    for key in SUMMARY_KEYS:
        assert key in summary, key
    assert summary["attempts_requested"] == 2 * 1 * 4
    assert summary["units_finished"] == summary["units_planned"] == 2 * 1 * 2, "objects x scales x epochs"
    assert 0 < summary["attempts"] <= 8
    assert summary["successes"] >= 1, "a fingertip grasp of a sphere or a cylinder must validate"
    assert 0 <= summary["gsr"] <= 1 and summary["pd_max_mm"] == 0.0
    assert set(summary["stage_counts"]) >= {"align", "refine", "validate"}
    assert json.loads((out / "summary.json").read_text())["successes"] == summary["successes"]
    config = json.loads((out / "config.json").read_text())
    assert config["synth"]["hand"] == "allegro" and "mujoco" in config["versions"]
    ds = load_run(out)
    assert len(ds.columns["id"]) == summary["attempts"]
    for g in ds.grasps():
        assert g.verdicts[0].stage == "align"
        if not g.success:
            assert any(not v.passed and v.reason for v in g.verdicts), "every failure carries a reason"
    assert list(out.glob("*.mcap")), "the MCAP sink writes one file per run"


@pytest.mark.parametrize("validate_batch", [0, 100])
def test_resume_after_kill_loses_and_duplicates_nothing(
    tmp_path: Path, demo_objects: Path, validate_batch: int
) -> None:
    """Also when units are validated (and templates evolved) in groups: a group cut off by the
    kill is redone whole, its finished units not written twice."""
    reference = tmp_path / "reference"
    synthesize(
        SynthConfig(
            **BASE, objects_dir=str(demo_objects), out=str(reference), sinks=[], validate_batch=validate_batch
        )
    )
    killed = tmp_path / "killed"
    cmd = [
        sys.executable, "-m", "dexonomy_core", "synth", "--hand", "allegro", "--type", "fingertip",
        "--objects", str(demo_objects), "--scales", "0.04", "--attempts", "4", "--epochs", "2",
        "--jobs", "1", "--seed", "3", "--log", "", "--out", str(killed), "--validate-batch", str(validate_batch),
    ]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=os.environ.copy())
    manifest = killed / "dataset" / "manifest.json"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if manifest.is_file() and json.loads(manifest.read_text()).get("shards"):
            break
        if proc.poll() is not None:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    partial = len(load_run(killed).columns["id"]) if manifest.is_file() else 0
    again = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy())
    assert again.returncode == 0, again.stderr
    assert _ids(killed) == _ids(reference), f"resumed after {partial} records"
    a = {g.id: g.success for g in load_run(killed).grasps()}
    b = {g.id: g.success for g in load_run(reference).grasps()}
    assert a == b, "a resumed run reproduces the uninterrupted one"


def test_units_validated_together_get_the_verdicts_they_get_alone(tmp_path: Path, demo_objects: Path) -> None:
    """``validate_batch`` hands the refined grasps of an epoch's units to the validator in one
    call; without evolution nothing else changes, so every attempt's record is the same."""
    from dexonomy_core.synth import unit_groups

    runs = {}
    for batch in (0, 1000):
        out = tmp_path / f"batch{batch}"
        synthesize(
            SynthConfig(
                **BASE,
                objects_dir=str(demo_objects),
                out=str(out),
                sinks=[],
                evolve=False,
                validate_batch=batch,
            )
        )
        runs[batch] = {g.id: g for g in load_run(out).grasps()}
    assert runs[0].keys() == runs[1000].keys() and len(runs[0]) >= 4
    for gid, alone in runs[0].items():
        together = runs[1000][gid]
        assert together.success == alone.success, gid
        assert together.verdicts == alone.verdicts, gid
        if alone.validation is not None:
            np.testing.assert_array_equal(together.validation.displacement, alone.validation.displacement)
    units = [(e, o, 0.04) for e in range(2) for o in ("a", "b", "c")]
    grouped = unit_groups(units, SynthConfig(**BASE, objects_dir=".", out=".", validate_batch=4))
    assert [len(g) for g in grouped] == [2, 1, 2, 1], "2 attempts per unit and epoch: two units make a group"
    assert all(len({u[0] for u in g}) == 1 for g in grouped), "a group never spans epochs"


def test_a_different_configuration_is_refused(tmp_path: Path, demo_objects: Path) -> None:
    out = tmp_path / "run"
    synthesize(
        SynthConfig(
            **{**BASE, "attempts": 1, "epochs": 1}, objects_dir=str(demo_objects), out=str(out), sinks=[]
        )
    )
    with pytest.raises(ConfigError, match=r"another configuration.*attempts"):
        synthesize(
            SynthConfig(
                **{**BASE, "attempts": 2, "epochs": 1}, objects_dir=str(demo_objects), out=str(out), sinks=[]
            )
        )


def test_unknown_type_and_missing_templates_say_what_to_do(tmp_path: Path, demo_objects: Path) -> None:
    from dexonomy_core.errors import DexonomyError

    with pytest.raises(DexonomyError, match="did you mean"):
        synthesize(
            SynthConfig(
                **{**BASE, "types": "fingertipp"}, objects_dir=str(demo_objects), out=str(tmp_path / "a")
            )
        )
    with pytest.raises(ConfigError, match="no template of 19_distal_type"):
        synthesize(
            SynthConfig(**{**BASE, "types": "19"}, objects_dir=str(demo_objects), out=str(tmp_path / "b"))
        )


def test_out_that_is_a_file_or_a_folder_of_other_things_is_refused_in_one_line(
    tmp_path: Path, demo_objects: Path
) -> None:
    """`--out` naming a file, or a folder holding other files and no run, is refused before any
    work; nothing is written there."""
    a_file = tmp_path / "notes.txt"
    a_file.write_text("mine")
    with pytest.raises(ConfigError, match="is a file, not a folder"):
        synthesize(SynthConfig(**BASE, objects_dir=str(demo_objects), out=str(a_file)))
    busy = tmp_path / "papers"
    busy.mkdir()
    (busy / "draft.tex").write_text("x")
    with pytest.raises(ConfigError, match="holds 1 other entries"):
        synthesize(SynthConfig(**BASE, objects_dir=str(demo_objects), out=str(busy)))
    assert sorted(p.name for p in busy.iterdir()) == ["draft.tex"] and a_file.read_text() == "mine"
    # 5 m is not a scale any hand grasps: refused with the hand's span, nothing written
    with pytest.raises(ConfigError, match=r"objects 10.00 m across, but hand allegro spans 0\.\d\d m"):
        synthesize(
            SynthConfig(
                **{**BASE, "scales": [0.05, 5.0]}, objects_dir=str(demo_objects), out=str(tmp_path / "s")
            )
        )
    assert not (tmp_path / "s" / "config.json").exists()
    # a CUDA device this machine lacks: one error, no half-made run folder
    from dexonomy_core.errors import DexonomyError
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()
    missing = f"cuda:{wp.get_cuda_device_count() if wp.is_cuda_available() else 0}"
    with pytest.raises(DexonomyError, match="is not available: this machine has"):
        synthesize(
            SynthConfig(**{**BASE, "device": missing}, objects_dir=str(demo_objects), out=str(tmp_path / "g"))
        )
    assert not (tmp_path / "g").exists()
    args = [
        "synth",
        "--hand",
        "allegro",
        "--type",
        "fingertip",
        "--objects",
        str(demo_objects),
        "--out",
        str(a_file),
    ]
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core.cli.app", *args], capture_output=True, text=True
    )
    assert (
        proc.returncode != 0 and "Traceback" not in proc.stderr and "is a file" in proc.stderr + proc.stdout
    )


def test_a_type_list_runs_the_types_the_hand_has_and_says_which_it_skipped(
    tmp_path: Path, demo_objects: Path
) -> None:
    """Allegro has no template of 19 (distal type): "fingertip,19" runs fingertip and records
    19 as skipped instead of sharing the budget with an empty type."""
    config = {**BASE, "types": "19,fingertip", "epochs": 1, "attempts": 2}
    summary = synthesize(
        SynthConfig(**config, objects_dir=str(demo_objects), out=str(tmp_path / "r"), sinks=[])
    )
    assert summary["type"]["slugs"] == ["fingertip"]
    assert summary["type"]["skipped_without_templates"] == ["19_distal_type"]
    assert list(summary["per_type"]) == ["fingertip"]


def test_synth_protocol_dexgraspbench_validates_and_rejudges_with_that_protocol(
    tmp_path: Path, demo_objects: Path
) -> None:
    """`synth --protocol dexgraspbench`: the run's validator uses the preset, the run records it,
    and `dexonomy validate RUN` re-judges with it (the same verdicts)."""
    from typer.testing import CliRunner

    from dexonomy_core.cli.app import build_app
    from dexonomy_core.validation import validate

    out = tmp_path / "r"
    args = ["synth", "--hand", "allegro", "--type", "fingertip", "--objects", str(demo_objects),
            "--out", str(out), "--scales", "0.04", "--attempts", "3", "--epochs", "1", "--jobs", "1",
            "--log", "", "--protocol", "dexgraspbench"]  # fmt: skip
    result = CliRunner().invoke(build_app(), args)
    assert result.exit_code == 0, result.output
    assert json.loads((out / "config.json").read_text())["synth"]["validate"] == {"preset": "dexgraspbench"}
    ds = load_run(out)
    ours = {g.id: g.success for g in ds.grasps() if g.validation is not None}
    assert ours and validate(out).verdicts() == ours
    again = CliRunner().invoke(build_app(), args)  # the same command: nothing to redo, and it says so
    assert again.exit_code == 0 and "already complete" in again.output, again.output


def test_a_mistyped_first_command_does_not_block_the_corrected_one(
    tmp_path: Path, demo_objects: Path
) -> None:
    """A run that fails on its inputs writes no config.json; a folder whose run stopped before its
    first unit finished is taken over by a run with other parameters (nothing there to lose)."""
    from dexonomy_core.errors import DexonomyError

    out = tmp_path / "run"
    with pytest.raises(DexonomyError, match="did you mean 'allegro'"):
        synthesize(SynthConfig(**{**BASE, "hand": "alegro"}, objects_dir=str(demo_objects), out=str(out)))
    with pytest.raises(DexonomyError, match="no prepared object"):
        synthesize(SynthConfig(**BASE, objects_dir=str(demo_objects), objects=["sphre"], out=str(out)))
    from dexonomy_core.synth import load_config

    with pytest.raises(ConfigError, match="device 'gpu' is not cpu, cuda or cuda:N"):
        load_config({**BASE, "device": "gpu", "objects_dir": str(demo_objects), "out": str(out)})
    assert (
        load_config({**BASE, "device": "cuda:1", "objects_dir": str(demo_objects), "out": str(out)}).device
        == "cuda:1"
    )
    assert not (out / "config.json").exists(), "a run that never started must not claim the folder"
    # a folder holding another run's config but no finished unit (killed during its first unit)
    out.mkdir(exist_ok=True)
    stale = SynthConfig(**{**BASE, "attempts": 9}, objects_dir=str(demo_objects), out=str(out))
    (out / "config.json").write_text(json.dumps({"synth": stale.repeatable()}))
    config = SynthConfig(**{**BASE, "epochs": 1}, objects_dir=str(demo_objects), out=str(out), sinks=[])
    import fcntl

    (out / "dataset").mkdir()
    held = os.open(out / "dataset" / ".lock", os.O_RDWR | os.O_CREAT)
    fcntl.flock(held, fcntl.LOCK_EX)  # that run is still going: not taken over
    try:
        with pytest.raises(ConfigError, match="holds a run in progress with another configuration"):
            synthesize(config)
    finally:
        os.close(held)
    summary = synthesize(config)
    assert summary["attempts_requested"] == 2 * 4
    from dexonomy_core.plugins import registries

    # config.json records the stages the run used (each kind's registered default here)
    assert (
        json.loads((out / "config.json").read_text())["synth"]
        == config.with_stages(registries()).repeatable()
    )
    # once a unit is finished, another configuration is refused again
    with pytest.raises(ConfigError, match=r"another configuration.*attempts"):
        synthesize(
            SynthConfig(**{**BASE, "epochs": 1, "attempts": 2}, objects_dir=str(demo_objects), out=str(out))
        )


def test_a_run_is_repeated_from_its_config(tmp_path: Path, demo_objects: Path) -> None:
    first = tmp_path / "first"
    synthesize(SynthConfig(**{**BASE, "epochs": 1}, objects_dir=str(demo_objects), out=str(first), sinks=[]))
    second = tmp_path / "second"
    cmd = [
        sys.executable,
        "-m",
        "dexonomy_core",
        "synth",
        "--config",
        str(first / "config.json"),
        "--out",
        str(second),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    a = {g.id: g.success for g in load_run(first).grasps()}
    b = {g.id: g.success for g in load_run(second).grasps()}
    assert a == b


def test_shadow_large_diameter_wrap_validates(tmp_path: Path, demo_objects: Path) -> None:
    """Issue 4's simple test grasp of the Shadow 1_large_diameter template: palm, every phalanx
    and the thumb round a real prepared cylinder (scales 0.06-0.08: a 3.1-4.1 cm radius bar),
    through alignment, refinement and the six-force validation."""
    summary = synthesize(
        SynthConfig(
            hand="shadow",
            types="1",
            objects_dir=str(demo_objects),
            objects=["cylinder"],
            scales=[0.06, 0.07, 0.08],
            attempts=4,
            samples=4096,
            jobs=1,
            seed=0,
            sinks=[],
            out=str(tmp_path / "run"),
        )
    )
    assert summary["attempts"] >= 1
    assert summary["successes"] >= 1, summary["stage_counts"]
    best = load_run(tmp_path / "run").successes()
    assert "rh_palm" in {c.link for c in best[0].contacts}
    # palm grasps keep the palm where it touches in the pre-grasp; only the fingers open
    g = best[0]
    assert g.pregrasp is not None and g.grasp is not None
    np.testing.assert_allclose(g.pregrasp.root_pose, g.grasp.root_pose, atol=1e-9)
    assert np.max(np.abs(np.asarray(g.pregrasp.qpos) - np.asarray(g.grasp.qpos))) > 0.1


def test_rejudging_a_run_judges_the_grasps_the_run_judged(tmp_path: Path, demo_objects: Path) -> None:
    """`dexonomy validate RUN` (the core `validate()`) at the run's own friction repeats the
    run's verdicts, one for each attempt that reached validation; refinement rejects are left out
    unless asked for."""
    from dexonomy_core.validation import validate

    out = tmp_path / "run"
    summary = synthesize(SynthConfig(**BASE, objects_dir=str(demo_objects), out=str(out), sinks=[]))
    grasps = list(load_run(out).grasps())
    reached = {g.id: g.success for g in grasps if g.validation is not None}
    assert len(reached) == summary["stage_counts"]["validate"]["in"] > 0

    again = validate(out, out=tmp_path / "again", friction="normal", jobs=1)
    rows = [json.loads(line) for line in (tmp_path / "again" / "validation.jsonl").read_text().splitlines()]
    assert len(again.grasps) == len(rows) == len(reached)
    assert {r["id"]: r["success"] for r in rows} == reached, "same poses, same friction: same verdicts"
    assert again.verdicts() == reached

    posed = sum(g.pregrasp is not None and g.grasp is not None and g.squeeze is not None for g in grasps)
    every = validate(out, out=tmp_path / "every", friction="normal", jobs=1, include_rejected=True)
    assert len(every.grasps) == posed >= len(again.grasps)
    skipped = json.loads((tmp_path / "again" / "summary.json").read_text())["skipped_rejected_by_refinement"]
    assert skipped == posed - len(reached)
