"""RunSinks: the sink lifecycle every command shares (names checked up front, closed also when
the run fails, a sink's own exception reported as one StageError naming it)."""

from __future__ import annotations

from pathlib import Path

import pytest

from dexonomy_core.errors import StageError, UnknownNameError
from dexonomy_core.logging import MemorySink, RunInfo, RunSinks
from dexonomy_core.plugins import registries
from dexonomy_core.registries import SinkRegistry


class FullDisk:
    name = "full_disk"
    closed = 0

    def __init__(self, run: RunInfo) -> None:
        pass

    def open(self, run: RunInfo) -> None:
        pass

    def write_stage(self, log: object) -> None:
        raise OSError("disk full")

    def close(self) -> None:
        FullDisk.closed += 1


def _registry() -> tuple[SinkRegistry, list[MemorySink]]:
    made: list[MemorySink] = []

    def memory(run: RunInfo) -> MemorySink:
        made.append(MemorySink(run))
        return made[-1]

    reg = SinkRegistry()
    reg.add("memory", memory, source="test")
    reg.add("full_disk", FullDisk, source="test")
    return reg, made


def test_names_are_checked_before_any_work_and_sinks_close_when_the_run_fails(tmp_path: Path) -> None:
    reg, made = _registry()
    with pytest.raises(UnknownNameError, match="did you mean 'memory'"):
        RunSinks(["memroy"], reg)
    run = RunInfo(run_id="t", run_dir=tmp_path, seed=0, config={})
    sinks = RunSinks(["memory", "full_disk"], reg)
    FullDisk.closed = 0
    with pytest.raises(StageError, match="sink 'full_disk' failed to write: disk full"), sinks.open(run):
        sinks.write("a log")  # type: ignore[arg-type]
    assert made[0].opened and made[0].closed and FullDisk.closed == 1, "every sink is closed after a failure"
    assert made[0].logs == ["a log"]


def test_a_failed_run_keeps_its_own_error_over_a_sink_that_cannot_close(tmp_path: Path) -> None:
    class BadClose(FullDisk):
        name = "bad_close"

        def close(self) -> None:
            raise OSError("cannot flush")

    reg = SinkRegistry()
    reg.add("bad_close", BadClose, source="test")
    run = RunInfo(run_id="t", run_dir=tmp_path, seed=0, config={})
    with pytest.raises(ValueError, match="the run's own error"), RunSinks(["bad_close"], reg).open(run):
        raise ValueError("the run's own error")
    sinks = RunSinks(["bad_close"], reg).open(run)
    with pytest.raises(StageError, match="sink 'bad_close' failed to close: cannot flush"):
        sinks.close()


def test_a_log_that_fills_the_disk_names_the_run_folder(small_disk) -> None:
    """Found by tools/faults/diskfull.py: the MCAP sink failing to close on a full disk said "fix
    the sink, or leave it out of --log" without naming the folder."""
    import shutil

    from dexonomy_core.errors import DexonomyError

    mnt, _ = small_disk
    run = RunInfo(run_id="t", run_dir=mnt, seed=0, config={})
    sinks = RunSinks(["mcap"], registries().sinks).open(run)
    (mnt / "filler").write_bytes(b"x" * shutil.disk_usage(mnt).free)
    with pytest.raises(DexonomyError, match="no space left") as err:
        sinks.close()
    assert str(mnt) in str(err.value) and "leave it out" not in str(err.value)
