"""Importing Warp the way the framework wants it: quiet (no banner or per-module load lines
in CLI output) unless ``DEXONOMY_WARP_VERBOSE=1``."""

from __future__ import annotations

import os
from typing import Any


def import_warp() -> Any:
    """The ``warp`` module, configured before its first initialisation."""
    import warp as wp

    if not os.environ.get("DEXONOMY_WARP_VERBOSE"):
        # warp >= 1.10 gates the start-up banner and module-load lines by log level
        wp.config.log_level = max(
            int(getattr(wp.config, "log_level", 0)), int(getattr(wp, "LOG_WARNING", 30))
        )
    return wp
