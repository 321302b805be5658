"""Dataset writer/reader: exact round trip, schema, resume, and crash safety under SIGKILL."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from factory import JOINTS, make_grasp

from dexonomy_core.dataset import (
    COLUMNS,
    SCHEMA_VERSION,
    DatasetError,
    DatasetWriter,
    UnitKey,
    load_run,
)
from dexonomy_core.dataset.writer import being_written
from dexonomy_core.records import Grasp, GraspTemplate

HERE = Path(__file__).resolve().parent
DOC = HERE.parents[1] / "docs" / "dataset.md"


def unit_grasps(u: int, n: int = 4) -> list[Grasp]:
    """The deterministic records of unit ``u`` (also built by the child writer process)."""
    return [
        make_grasp(
            100 * u + i,
            object_id=f"obj{u % 3}",
            scale=0.05 + 0.03 * (u % 2),
            reach=1 + (i % 3),
            success=i % 2 == 0,
        )
        for i in range(n)
    ]


def test_round_trip_every_field(tmp_path: Path) -> None:
    grasps = [make_grasp(i, reach=1 + i % 3, success=i % 4 == 0) for i in range(12)]
    grasps.append(make_grasp(99, metrics={"cln": 3.0, "extra_metric": float("nan")}))
    tpl = GraspTemplate(
        hand="allegro",
        grasp_type="fingertip",
        name="fingertip_wide~e1",
        joints={"j0": 0.1},
        n_evo=1,
        parent="fingertip_wide",
    )
    with DatasetWriter(tmp_path, meta={"hand": "allegro", "seed": 3}, flush_units=2) as w:
        w.add_unit(UnitKey("box", 0.08, 0, 0), grasps[:5], stats={"seconds_by_stage": {"align:warp": 1.5}})
        w.add_unit(UnitKey("box", 0.08, 0, 1), [], stats={})  # nothing handed on: still an object tried
        w.add_unit(UnitKey("mug", 0.11, 1, 0), grasps[5:], templates=[tpl])
    ds = load_run(tmp_path, verify=True)
    assert len(ds) == len(grasps)
    assert ds.grasps() == grasps  # Record equality: every array by value, NaN == NaN
    assert ds.joint_names == JOINTS and ds.hand == "allegro" and ds.meta["seed"] == 3
    assert [u.key for u in ds.units] == [
        UnitKey("box", 0.08, 0, 0),
        UnitKey("box", 0.08, 0, 1),
        UnitKey("mug", 0.11, 1, 0),
    ]
    assert [u.records for u in ds.units] == [5, 0, 8]
    assert ds.units[0].stats == {"seconds_by_stage": {"align:warp": 1.5}}
    assert ds.templates() == [tpl]
    # the columnar view agrees with the records
    cols = ds.columns
    assert cols["success"].tolist() == [g.success for g in grasps]
    assert cols["grasp.qpos"].shape == (len(grasps), len(JOINTS))
    ok = cols["grasp.present"]
    np.testing.assert_array_equal(
        cols["grasp.qpos"][ok], np.array([g.grasp.qpos for g in grasps if g.grasp is not None])
    )
    assert cols["contact.offset"][-1] == sum(len(g.contacts) for g in grasps) == len(cols["contact.link"])
    assert cols["unit"].tolist() == [0] * 5 + [2] * 8
    # masks select records
    assert ds.grasps(cols["success"]) == [g for g in grasps if g.success] == ds.successes()


def test_shards_hold_no_pickles_and_match_the_schema(tmp_path: Path) -> None:
    with DatasetWriter(tmp_path) as w:
        w.add_unit(UnitKey("box", 0.08), [make_grasp(i, reach=1 + i % 3) for i in range(6)])
    (shard,) = sorted((tmp_path / "dataset").glob("shard-*.npz"))
    with np.load(shard, allow_pickle=False) as z:  # would raise on an object array
        assert set(z.files) == set(COLUMNS)
        for name in z.files:
            dtype = COLUMNS[name][0]
            assert z[name].dtype.kind == {"str": "U", "float64": "f", "int64": "i", "bool": "b"}[dtype], name
    manifest = json.loads((tmp_path / "dataset" / "manifest.json").read_text())
    assert manifest["format"] == "dexonomy.dataset" and manifest["schema_version"] == SCHEMA_VERSION
    assert manifest["shards"][0]["units"] == [["box", 0.08, 0, 0]] and manifest["shards"][0]["records"] == 6


def test_docs_list_every_column_and_the_version() -> None:
    text = DOC.read_text()
    assert f"schema version {SCHEMA_VERSION}" in text.lower()
    documented = set(re.findall(r"^\| `([^`]+)` \|", text, flags=re.M))
    assert set(COLUMNS) <= documented, sorted(set(COLUMNS) - documented)


def test_resume_skips_done_units_and_refuses_duplicates(tmp_path: Path) -> None:
    with DatasetWriter(tmp_path, flush_units=1) as w:
        w.add_unit(UnitKey("box", 0.08, 0, 0), unit_grasps(0))
        with pytest.raises(DatasetError, match="already in the dataset"):
            w.add_unit(UnitKey("box", 0.080000000001, 0, 0), unit_grasps(0))
    with DatasetWriter(tmp_path, flush_units=1) as w:
        assert w.done_keys == {UnitKey("box", 0.08, 0, 0)}
        assert w.is_done(UnitKey("box", 0.08, 0, 0)) and not w.is_done(UnitKey("box", 0.08, 1, 0))
        with pytest.raises(DatasetError, match="already in the dataset"):
            w.add_unit(UnitKey("box", 0.08, 0, 0), unit_grasps(0))
        w.add_unit(UnitKey("box", 0.08, 1, 0), unit_grasps(1))
    assert len(load_run(tmp_path)) == 8


def test_one_writer_at_a_time(tmp_path: Path) -> None:
    with DatasetWriter(tmp_path), pytest.raises(DatasetError, match="another process"):
        DatasetWriter(tmp_path)
    DatasetWriter(tmp_path).close()  # released on close


def test_being_written_tells_a_run_in_progress_from_a_finished_or_killed_one(tmp_path: Path) -> None:
    assert not being_written(tmp_path)  # no dataset yet
    with DatasetWriter(tmp_path):
        assert being_written(tmp_path)
    assert not being_written(tmp_path)  # the lock file stays, nobody holds it


def test_buffered_units_are_committed_together(tmp_path: Path) -> None:
    w = DatasetWriter(tmp_path, flush_units=3)
    assert not w.add_unit(UnitKey("a", 0.1), unit_grasps(0))
    assert not w.add_unit(UnitKey("b", 0.1), unit_grasps(1))
    assert load_run(tmp_path).shards == []  # nothing visible before the commit
    assert w.add_unit(UnitKey("c", 0.1), unit_grasps(2))
    assert len(load_run(tmp_path).shards) == 1 and len(load_run(tmp_path)) == 12
    w.close()


def test_bad_records_never_reach_a_shard(tmp_path: Path) -> None:
    with DatasetWriter(tmp_path, flush_units=10) as w:
        other = make_grasp(1, joints=tuple(f"k{i}" for i in range(16)))
        w.add_unit(UnitKey("a", 0.1), unit_grasps(0))
        with pytest.raises(DatasetError, match="pass Grasp records"):
            w.add_unit(UnitKey("b", 0.1), ["not a grasp"])
        with pytest.raises(DatasetError, match="different joint lists"):
            w.add_unit(UnitKey("c", 0.1), [make_grasp(0), other])
    assert len(load_run(tmp_path)) == 4
    with DatasetWriter(tmp_path) as w, pytest.raises(DatasetError, match="one hand per run"):
        w.add_unit(UnitKey("d", 0.1), [other])
        w.flush()


def test_a_folder_of_runs_or_a_missing_folder_is_named_as_such(tmp_path: Path) -> None:
    for name in ("run_a", "run_b"):
        with DatasetWriter(tmp_path / name) as w:
            w.add_unit(UnitKey("a", 0.1), unit_grasps(0))
    with pytest.raises(
        DatasetError, match=r"is a folder of runs, not a run — give one of them: .*\{run_a, run_b\}"
    ):
        load_run(tmp_path)
    with pytest.raises(DatasetError, match="no such folder"):
        load_run(tmp_path / "missing")


def test_reader_errors_are_one_line(tmp_path: Path) -> None:
    with pytest.raises(DatasetError, match="no dataset") as err:
        load_run(tmp_path)
    assert "\n" not in str(err.value)
    with DatasetWriter(tmp_path) as w:
        w.add_unit(UnitKey("a", 0.1), unit_grasps(0))
    shard = next((tmp_path / "dataset").glob("shard-*.npz"))
    shard.write_bytes(shard.read_bytes()[:-10] + b"0123456789")
    with pytest.raises(DatasetError, match="damaged"):
        load_run(tmp_path, verify=True)


# ---------------------------------------------------------------------- crash safety

CHILD = textwrap.dedent(
    """
    import os, signal, sys
    sys.path.insert(0, {here!r})
    from test_dataset import unit_grasps
    from dexonomy_core.dataset import DatasetWriter, UnitKey
    import dexonomy_core.dataset.writer as W

    run_dir, n_units, die_at = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    if die_at == "before_manifest":      # shard renamed into place, manifest not yet rewritten
        real = W.DatasetWriter._write_manifest
        calls = [0]
        def dying(self, manifest):
            calls[0] += 1
            if calls[0] > 2:
                os.kill(os.getpid(), signal.SIGKILL)
            real(self, manifest)
        W.DatasetWriter._write_manifest = dying
    if die_at == "before_rename":        # shard bytes in a temp file, not yet renamed
        real_replace = os.replace
        def dying_replace(src, dst):
            if str(dst).endswith(".npz") and "00000001" in str(dst):
                os.kill(os.getpid(), signal.SIGKILL)
            real_replace(src, dst)
        W.os.replace = dying_replace
    with DatasetWriter(run_dir, flush_units=1) as w:
        for u in range(n_units):
            key = UnitKey(f"obj{{u % 3}}", 0.05 + 0.03 * (u % 2), 0, u)
            if w.is_done(key):
                continue
            w.add_unit(key, unit_grasps(u))
            print("committed", u, flush=True)
    """
)


def _child(tmp_path: Path, run_dir: Path, n_units: int, die_at: str = "") -> subprocess.Popen[str]:
    script = tmp_path / "child.py"
    script.write_text(CHILD.format(here=str(HERE)))
    return subprocess.Popen(
        [sys.executable, str(script), str(run_dir), str(n_units), die_at],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _check_complete(run_dir: Path, committed: set[int], n_units: int | None = None) -> None:
    ds = load_run(run_dir, verify=True)
    ids = ds.columns["id"].tolist()
    assert len(ids) == len(set(ids)), "a record was written twice"
    got = {u.key.attempt for u in ds.units}
    assert len(got) == len(ds.units), "a unit was written twice"
    assert committed <= got, f"committed units lost: {sorted(committed - got)}"
    for u in ds.units:
        start = sum(x.records for x in ds.units[: ds.units.index(u)])
        assert ds.grasps(list(range(start, start + u.records))) == unit_grasps(u.key.attempt)
    if n_units is not None:
        assert got == set(range(n_units))
    assert not list((run_dir / "dataset").glob(".tmp-*")) or n_units is None


def test_sigkill_at_random_moments_loses_and_duplicates_nothing(tmp_path: Path) -> None:
    run_dir = tmp_path / "run"
    n_units = 120
    rng = np.random.default_rng(0)
    committed: set[int] = set()
    for _round in range(3):
        proc = _child(tmp_path, run_dir, n_units)
        assert proc.stdout is not None
        line = proc.stdout.readline()  # wait until it writes, then kill at a random moment
        assert line.startswith("committed"), proc.stderr.read() if proc.stderr else line
        time.sleep(float(rng.uniform(0.0, 0.25)))
        os.kill(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        assert proc.returncode == -signal.SIGKILL
        committed |= {int(x.split()[1]) for x in [line, *out.splitlines()] if x.startswith("committed")}
        _check_complete(run_dir, committed)
    proc = _child(tmp_path, run_dir, n_units)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    _check_complete(run_dir, committed, n_units)


@pytest.mark.parametrize("die_at", ["before_manifest", "before_rename"])
def test_sigkill_between_the_two_renames(tmp_path: Path, die_at: str) -> None:
    run_dir = tmp_path / "run"
    proc = _child(tmp_path, run_dir, 5, die_at)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    committed = {int(x.split()[1]) for x in out.splitlines()}
    assert committed == {0}
    folder = run_dir / "dataset"
    if die_at == "before_manifest":  # unit 1's shard is on disk but not in the manifest: still visible, once
        assert len(json.loads((folder / "manifest.json").read_text())["shards"]) == 1
        assert {u.key.attempt for u in load_run(run_dir).units} == {0, 1}
    else:  # unit 1's bytes sit in a temp file that no reader sees
        assert list(folder.glob(".tmp-*"))
        assert {u.key.attempt for u in load_run(run_dir).units} == {0}
    proc = _child(tmp_path, run_dir, 5)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err
    resumed = {int(x.split()[1]) for x in out.splitlines()}
    assert resumed == ({2, 3, 4} if die_at == "before_manifest" else {1, 2, 3, 4})
    _check_complete(run_dir, committed, 5)
    assert len(json.loads((folder / "manifest.json").read_text())["shards"]) == 5


def test_the_same_units_write_the_same_shard_bytes_whatever_their_timings(tmp_path) -> None:
    """A unit's timings differ from run to run: they go to the manifest, so that the same
    seed gives byte-identical shards (and readers still see them in the unit's stats)."""
    from factory import make_grasp

    from dexonomy_core.dataset import DatasetWriter, UnitKey, load_run

    grasps = [make_grasp(i, object_id="box", scale=0.05, success=i % 2 == 0) for i in range(3)]
    for run, seconds in (("a", 1.5), ("b", 7.25)):
        with DatasetWriter(tmp_path / run, meta={"hand": "allegro"}, flush_units=1) as writer:
            stats = {"stage_counts": {"align": {"in": 9, "out": 3}}, "seconds_by_stage": {"align": seconds}}
            writer.add_unit(UnitKey("box", 0.05, 0), grasps, stats=stats)
    (a,) = (tmp_path / "a" / "dataset").glob("shard-*.npz")
    b = tmp_path / "b" / "dataset" / a.name
    assert a.read_bytes() == b.read_bytes()
    (unit,) = load_run(tmp_path / "b").units
    assert unit.stats == {"stage_counts": {"align": {"in": 9, "out": 3}}, "seconds_by_stage": {"align": 7.25}}
