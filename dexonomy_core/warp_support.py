"""Importing Warp the way the framework wants it: quiet (no banner or per-module load lines
in CLI output, and no "could not load the CUDA driver" line on a machine without one) unless
``DEXONOMY_WARP_VERBOSE=1``."""

from __future__ import annotations

import os
from typing import Any

_initialised = False


def _has_cuda_driver() -> bool:
    import ctypes

    for name in ("libcuda.so.1", "libcuda.so", "nvcuda.dll"):
        try:
            ctypes.CDLL(name)
        except OSError:
            continue
        return True
    return False


def _init_quietly(wp: Any) -> None:
    """``wp.init()`` with its native stderr line about a missing CUDA driver silenced (the
    CPU device is all such a machine has; ``--device cuda`` says so in its own error)."""
    import sys

    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no real stderr (e.g. captured): nothing to silence
        wp.init()
        return
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            wp.init()
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def import_warp() -> Any:
    """The ``warp`` module, configured and initialised."""
    global _initialised
    import warp as wp

    verbose = bool(os.environ.get("DEXONOMY_WARP_VERBOSE"))
    if not verbose:
        # warp >= 1.10 gates the start-up banner and module-load lines by log level
        wp.config.log_level = max(
            int(getattr(wp.config, "log_level", 0)), int(getattr(wp, "LOG_WARNING", 30))
        )
    if not _initialised:
        if verbose or _has_cuda_driver():
            wp.init()
        else:
            _init_quietly(wp)
        _initialised = True
    return wp


def missing_cuda_device(device: str) -> str | None:
    """What this machine has, when Warp device ``device`` (``cuda``, ``cuda:N``) is not among
    its CUDA devices (``"no CUDA device (no NVIDIA GPU or driver)"``, ``"1 CUDA device(s)"``);
    None when it is there or ``device`` is not a CUDA one."""
    if not device.startswith("cuda"):
        return None
    wp = import_warp()
    count = int(wp.get_cuda_device_count()) if wp.is_cuda_available() else 0
    index = int(device.split(":", 1)[1]) if ":" in device else 0
    if index < count:
        return None
    return f"{count} CUDA device(s)" if count else "no CUDA device (no NVIDIA GPU or driver)"
