"""docs/results.md and the README's results table are what tools/bench/results.py makes of
docs/bench/*.json: no number in them is typed by hand, so none can go stale unseen."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_results_page_and_readme_table_are_generated_from_the_bench_json() -> None:
    proc = subprocess.run(
        [sys.executable, str(REPO / "tools" / "bench" / "results.py"), "--check"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr


def test_the_readme_stays_short() -> None:
    assert len((REPO / "README.md").read_bytes()) < 12_000
