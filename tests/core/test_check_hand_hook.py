"""dexonomy_check_hand: a third-party plugin's checks appear in `dexonomy hands check` and a
failed one fails the command."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest


def _dist(site: Path, ok: bool) -> None:
    info = site / "palm_checker-0.0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: palm-checker\nVersion: 0.0.1\n")
    (info / "entry_points.txt").write_text("[dexonomy]\npalm_checker = palm_checker_mod\n")
    (site / "palm_checker_mod.py").write_text(
        textwrap.dedent(
            f"""
            from dexonomy_core.hookspecs import hookimpl
            from dexonomy_core.registries import CheckResult

            @hookimpl
            def dexonomy_check_hand(hand):
                n = len(hand.description.palm_links)
                return [CheckResult("palm-checker: palm links", {ok!r} and n >= 1, f"{{n}} palm link(s)")]
            """
        )
    )


@pytest.mark.parametrize("ok", [True, False])
def test_plugin_checks_are_shown_and_decide_the_exit_status(tmp_path: Path, ok: bool) -> None:
    _dist(tmp_path, ok)
    env = {**os.environ, "PYTHONPATH": str(tmp_path), "COLUMNS": "200"}
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "hands", "check", "allegro"],
        env=env,
        capture_output=True,
        text=True,
    )
    assert "palm-checker: palm links" in proc.stdout
    assert "1 palm link(s)" in proc.stdout
    assert proc.returncode == (0 if ok else 1), proc.stdout + proc.stderr
