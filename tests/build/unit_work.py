"""Unit work functions for the executor tests (importable by spawned workers and Ray)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any


def dies_once(unit: dict[str, Any], dataset_dir: str) -> dict[str, Any]:
    """Kills its own worker process the first time it runs a unit, then succeeds."""
    marker = Path(dataset_dir) / f"died_{unit['object_id']}"
    if not marker.exists():
        marker.write_text("x")
        os._exit(1)
    return {"key": unit["object_id"], "attempts": 1, "successes": 1}


def fails(unit: dict[str, Any], dataset_dir: str) -> dict[str, Any]:
    """A unit's own error."""
    raise ValueError(f"bad unit {unit['object_id']}")
