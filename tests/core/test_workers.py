"""A pool worker ends when its parent is killed (dexonomy_core.workers.exit_with_parent)."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")

PARENT = textwrap.dedent(
    """
    import multiprocessing, sys, time
    from dexonomy_core.workers import exit_with_parent

    def worker(watch, ready):
        if watch:
            exit_with_parent(poll_seconds=0.1)
        ready.set()
        time.sleep(120)  # a long job

    if __name__ == "__main__" and sys.argv[1] == "popen":  # children not made by multiprocessing
        import subprocess
        code = (
            "import sys, time; from dexonomy_core.workers import exit_with_parent; "
            "exit_with_parent(0.1) if sys.argv[1] == '1' else None; print(flush=True); time.sleep(120)"
        )
        procs = [subprocess.Popen([sys.executable, "-c", code, w], stdout=subprocess.PIPE) for w in "10"]
        for p in procs:
            p.stdout.readline()
        print(procs[0].pid, procs[1].pid, flush=True)
        time.sleep(120)
    elif __name__ == "__main__":
        ctx = multiprocessing.get_context(sys.argv[1])
        ready = [ctx.Event(), ctx.Event()]
        procs = [ctx.Process(target=worker, args=(w, r)) for w, r in zip((True, False), ready)]
        for p in procs:
            p.start()
        assert all(r.wait(60) for r in ready)
        print(procs[0].pid, procs[1].pid, flush=True)
        time.sleep(120)
    """
)


def _running(pid: int) -> bool:
    """Alive and not a zombie (a re-parented child may wait unreaped in a container)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state not in ("Z", "X")


@pytest.mark.parametrize(
    "method",
    [m for m in ("spawn", "forkserver") if m in multiprocessing.get_all_start_methods()] + ["popen"],
)
def test_a_worker_that_watches_its_parent_ends_when_the_parent_is_killed(tmp_path: Path, method: str) -> None:
    script = tmp_path / "parent.py"
    script.write_text(PARENT)
    parent = subprocess.Popen([sys.executable, str(script), method], stdout=subprocess.PIPE, text=True)
    assert parent.stdout is not None
    watched, unwatched = (int(x) for x in parent.stdout.readline().split())
    try:
        assert _running(watched) and _running(unwatched)
        parent.send_signal(signal.SIGKILL)  # no clean-up in the parent: a kill -9
        parent.wait(10)
        deadline = time.monotonic() + 10
        while _running(watched) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not _running(watched), "the watched worker outlived its killed parent"
        # the same worker without the watch goes on, orphaned: what the helper is for
        assert _running(unwatched)
    finally:
        for pid in (watched, unwatched):
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
