"""`dexonomy demo`, the README's main job, end to end (slow: a real synthesis)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest


@pytest.mark.slow
def test_demo_runs_and_summarises(tmp_path: Path) -> None:
    out = tmp_path / "demo"
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "demo", "--out", str(out), "--attempts", "2", "--jobs", "1"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert "GSR" in proc.stdout and "OSR" in proc.stdout
    summary = json.loads((out / "run" / "summary.json").read_text())
    assert summary["attempts_requested"] == 4 * 2 * 2
    assert sorted(p.name for p in (out / "objects").iterdir() if (p / "info").is_dir()) == [
        "box",
        "cylinder",
        "mug",
        "sphere",
    ]
