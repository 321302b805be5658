"""`dexonomy templates new/check/list/show` end to end (subprocess: the real console script path)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import yaml


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "COLUMNS": "250"}
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args], capture_output=True, text=True, env=env
    )


def test_new_places_contacts_and_the_result_loads(tmp_path: Path) -> None:
    wide = yaml.safe_load(
        Path(__file__)
        .resolve()
        .parents[2]
        .joinpath("taxonomy/templates/allegro/fingertip_wide.yaml")
        .read_text()
    )
    qpos = tmp_path / "q.yaml"
    qpos.write_text(yaml.safe_dump(wide["joints"]))
    out = tmp_path / "fingertip_mine.yaml"
    proc = _run(
        "templates",
        "new",
        "--hand",
        "allegro",
        "--type",
        "fingertip",
        "--qpos",
        str(qpos),
        "--contacts",
        "ff_tip,mf_tip,rf_tip,th_tip",
        "--towards",
        "0.10,0,0.01",
        "--out",
        str(out),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    made = yaml.safe_load(out.read_text())
    assert [c["link"] for c in made["contacts"]] == ["ff_tip", "mf_tip", "rf_tip", "th_tip"]
    for a, b in zip(made["contacts"], wide["contacts"], strict=True):
        assert max(abs(x - y) for x, y in zip(a["point"], b["point"], strict=True)) < 2e-4


def test_new_rejects_a_misspelled_link(tmp_path: Path) -> None:
    proc = _run(
        "templates",
        "new",
        "--hand",
        "allegro",
        "--type",
        "fingertip",
        "--qpos",
        "ffj1=0.5",
        "--contacts",
        "ff_tipp",
        "--out",
        str(tmp_path / "fingertip_x.yaml"),
    )
    assert proc.returncode == 2
    assert (
        "unknown link 'ff_tipp'" in proc.stderr and "ff_tip" in proc.stderr and "Traceback" not in proc.stderr
    )


def test_check_list_show() -> None:
    assert _run("templates", "check", "--hand", "allegro").returncode == 0
    listing = _run("templates", "list", "--hand", "shadow")
    assert listing.returncode == 0 and "1_large_diameter" in listing.stdout
    show = _run("templates", "show", "fingertip_wide", "--hand", "allegro")
    assert show.returncode == 0 and "th_tip" in show.stdout
