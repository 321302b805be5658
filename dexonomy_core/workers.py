"""Helpers for the process pools of long jobs (object preparation, validation, per-type runs).

A worker of a ``ProcessPoolExecutor`` only notices that its parent is gone when it asks for the
next job; a worker in the middle of a long one (a CoACD decomposition, a chunk of validations, a
whole synthesis run) carries on, orphaned, holding a core, after the parent was killed. Every
stage writes its results atomically and the runs resume, so a worker may end at any moment:
:func:`exit_with_parent` ends it as soon as its parent is gone.
"""

from __future__ import annotations

import os
import threading
import time

#: seconds between two looks at the parent process
POLL_SECONDS = 1.0


def exit_with_parent(poll_seconds: float = POLL_SECONDS) -> threading.Thread:
    """Start a daemon thread that ends this process (``os._exit(1)``) once its parent has died.

    Call it from a pool's ``initializer``. The parent is the process that started this one; when
    it dies, this process is re-parented (its parent pid changes), which the thread notices within
    ``poll_seconds``.
    """
    parent = os.getppid()

    def watch() -> None:
        while True:
            time.sleep(poll_seconds)
            if os.getppid() != parent:
                os._exit(1)

    thread = threading.Thread(target=watch, name="exit-with-parent", daemon=True)
    thread.start()
    return thread
