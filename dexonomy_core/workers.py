"""Helpers for the process pools of long jobs (object preparation, validation, per-type runs).

A worker of a ``ProcessPoolExecutor`` only notices that its parent is gone when it asks for the
next job; a worker in the middle of a long one (a CoACD decomposition, a chunk of validations, a
whole synthesis run) carries on, orphaned, holding a core, after the parent was killed. Every
stage writes its results atomically and the runs resume, so a worker may end at any moment:
:func:`exit_with_parent` ends it as soon as its parent is gone.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from multiprocessing.connection import wait

#: seconds between two looks at the parent pid, where the parent gave no sentinel
POLL_SECONDS = 1.0


def exit_with_parent(poll_seconds: float = POLL_SECONDS) -> threading.Thread:
    """Start a daemon thread that ends this process (``os._exit(1)``) once its parent has died.

    Call it from a pool's ``initializer``. In a process that ``multiprocessing`` started (spawn,
    forkserver or fork) the thread waits on the parent's sentinel, which becomes ready when the
    parent dies, however it dies (``kill -9`` included), even if it died before this call.
    Elsewhere it looks every ``poll_seconds`` whether this process was re-parented.
    """
    parent = multiprocessing.parent_process()
    if parent is not None and parent.sentinel is not None:
        sentinel = parent.sentinel

        def watch() -> None:
            wait([sentinel])
            os._exit(1)

    else:
        parent_pid = os.getppid()

        def watch() -> None:
            while os.getppid() == parent_pid:
                time.sleep(poll_seconds)
            os._exit(1)

    thread = threading.Thread(target=watch, name="exit-with-parent", daemon=True)
    thread.start()
    return thread
