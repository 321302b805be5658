"""`dexonomy align` on a prepared mesh with the real Allegro fingertip templates."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from dexonomy_core.records import AlignmentBatch


def test_align_cli_writes_candidates_summary_and_mcap(tmp_path: Path, demo_objects: Path) -> None:
    out = tmp_path / "align"
    cmd = [
        sys.executable, "-m", "dexonomy_core", "align", "--hand", "allegro", "--template", "fingertip",
        "--objects", str(demo_objects), "--scales", "0.04,0.05", "--samples", "256", "--seed", "1", "--out", str(out),
    ]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "COLUMNS": "200"})
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    for key in (
        "samples",
        "kept",
        "removed_by",
        "seconds_total",
        "samples_per_second",
        "device",
        "seed",
        "config",
    ):
        assert key in summary, key
    assert summary["samples"] == 2 * 2 * 256
    assert list(summary["removed_by"]) == ["pose_sanity", "contact_match", "skeleton", "quality", "dedup"]
    assert summary["kept"] + sum(summary["removed_by"].values()) == summary["samples"]
    assert summary["kept"] > 0 and summary["templates"] == [
        "fingertip_box",
        "fingertip_large",
        "fingertip_narrow",
        "fingertip_span",
        "fingertip_wide",
        "fingertip_xl",
        "fingertip_xxl",
        "fingertip_xxxl",
        "fingertip_xxxxl",
    ]
    kept = AlignmentBatch.load_npz(out / "candidates.npz")
    assert len(kept) == summary["kept"] and bool(kept.kept_mask.all())
    # four-contact templates: every contact must be tight (ceil(0.8 * 4) = 4)
    assert np.all(kept.values["max_contact_distance_m"] <= 0.015)
    assert np.all(kept.values["max_contact_angle_deg"] <= 30)
    assert {c.template for c in kept.candidates()} <= set(summary["templates"])
    from dexonomy_plugins.log_mcap.reader import read_mcap

    log = read_mcap(next(out.glob("*.mcap")))
    assert "/stages/align/warp/summary" in log.channels
    (counts,) = log.messages["/stages/align/warp/summary"]
    assert counts["n_in"] == summary["samples"] and counts["n_out"] == summary["kept"]
    assert "dexonomy.run" in log.metadata


def test_align_cli_unknown_template_lists_the_valid_ones(tmp_path: Path, demo_objects: Path) -> None:
    cmd = [
        sys.executable, "-m", "dexonomy_core", "align", "--hand", "allegro", "--template", "fingertip_wid",
        "--objects", str(demo_objects), "--out", str(tmp_path / "x"),
    ]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 2 and "fingertip_wide" in proc.stderr and "Traceback" not in proc.stderr
