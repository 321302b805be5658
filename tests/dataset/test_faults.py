"""Damaged shards and a full disk (issue 25): named in one line, nothing half-written trusted,
the run resumes once space is there."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from test_dataset import unit_grasps

from dexonomy_core.dataset import DatasetError, DatasetWriter, UnitKey, load_run, summarise_run


def _key(u: int) -> UnitKey:
    return UnitKey(f"obj{u % 3}", 0.05 + 0.03 * (u % 2), 0, u)


def _write(run: Path, units: range, **kw) -> None:
    with DatasetWriter(run, flush_units=1, **kw) as w:
        for u in units:
            if not w.is_done(_key(u)):
                w.add_unit(_key(u), unit_grasps(u))


def test_a_flipped_byte_anywhere_in_a_shard_is_detected_naming_it(tmp_path: Path) -> None:
    """200 bytes spread over a shard, each flipped in turn: the plain reader (no verify)
    refuses it, naming the shard. Zip CRCs alone miss flips in the zip headers."""
    run = tmp_path / "run"
    _write(run, range(3))
    shard = sorted((run / "dataset").glob("shard-*.npz"))[1]
    good = shard.read_bytes()
    missed = []
    for pos in range(0, len(good), max(1, len(good) // 200)):
        bad = bytearray(good)
        bad[pos] ^= 0x01
        shard.write_bytes(bytes(bad))
        try:
            _ = load_run(run).columns
            missed.append(pos)
        except DatasetError as exc:
            assert shard.name in str(exc) and "\n" not in str(exc)
    shard.write_bytes(good)
    assert not missed, f"flips at {missed[:10]} went unnoticed"
    assert len(load_run(run).columns["id"]) == 12


def test_stats_names_a_damaged_shard_in_one_line(tmp_path: Path) -> None:
    run = tmp_path / "run"
    _write(run, range(2))
    shard = sorted((run / "dataset").glob("shard-*.npz"))[0]
    data = bytearray(shard.read_bytes())
    data[len(data) // 2] ^= 0x40
    shard.write_bytes(bytes(data))
    with pytest.raises(DatasetError, match=shard.name):
        summarise_run(run)
    res = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "stats", str(run)], capture_output=True, text=True
    )
    assert res.returncode == 2
    assert shard.name in res.stderr and "damaged" in res.stderr and "Traceback" not in res.stderr


def test_a_full_disk_is_one_error_and_the_run_resumes(small_disk) -> None:
    mnt, grow = small_disk
    run = mnt / "run"
    with pytest.raises(DatasetError) as err:
        _write(run, range(40), meta={"units_planned": 40})
    text = str(err.value)
    assert "no space left" in text and str(run / "dataset") in text and "MB needed" in text
    assert "remaining" in text and "\n" not in text
    folder = run / "dataset"
    assert not list(folder.glob(".tmp-*")), "a half-written file was left behind"
    committed = load_run(run, verify=True)  # what is there is whole
    n_done = len(committed.units)
    assert 0 < n_done < 40
    grow("4m")
    _write(run, range(40))
    ds = load_run(run, verify=True)
    assert sorted(u.key.attempt for u in ds.units) == list(range(40))
    assert ds.columns["id"].tolist() == [g.id for u in range(40) for g in unit_grasps(u)]


def test_seconds_total_sums_every_process_like_seconds_by_stage(tmp_path: Path) -> None:
    """A resumed run: seconds_by_stage sums the units of both processes, and so must
    seconds_total (it was the last process's alone); a killed process counts to its last commit."""
    run = tmp_path / "run"
    child = (
        "import os, signal, sys, time\n"
        f"sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "from test_dataset import unit_grasps\n"
        "from dexonomy_core.dataset import DatasetWriter, UnitKey\n"
        f"w = DatasetWriter({str(run)!r}, flush_units=1)\n"
        "time.sleep(0.6)\n"
        "w.add_unit(UnitKey('obj0', 0.05, 0, 0), unit_grasps(0), stats={'seconds_by_stage': {'align:warp': 0.6}})\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n"
    )
    res = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True)
    assert res.returncode == -9, res.stderr
    with DatasetWriter(run, flush_units=1) as w:  # the resume
        import time

        time.sleep(0.4)
        w.add_unit(
            UnitKey("obj1", 0.08, 0, 1), unit_grasps(1), stats={"seconds_by_stage": {"align:warp": 0.4}}
        )
    summary = summarise_run(run)
    assert summary["processes"] == 2
    assert summary["seconds_by_stage"]["align:warp"] == pytest.approx(1.0)
    assert 1.0 <= summary["seconds_total"] < 5.0
