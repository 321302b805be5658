"""A hand supplied by a plugin outside the package (issue 2, point 2): onboarding LEAP.

The test builds a throwaway distribution in tmp_path — ``<name>-0.0.1.dist-info`` with METADATA
and an ``entry_points.txt`` declaring the group ``dexonomy`` — whose module registers a hand
YAML for Menagerie's ``leap_hand``. The YAML is onboarded the way a user would: the minimal
fields by hand, then :func:`suggest_geometry` derives the skeleton, keypoints and palm frame.
The real console script then runs in a subprocess with the distribution on PYTHONPATH.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dexonomy_core.hand import load_hand
from dexonomy_core.hand.checks import suggest_geometry

DIST = "dexonomy_leap_demo"
ENTRY = "leap_demo"

MINIMAL = {
    "schema_version": 1,
    "name": "leap",
    "description": "LEAP hand (right), MuJoCo Menagerie leap_hand, onboarded by a test plugin.",
    "model": {"menagerie": "leap_hand", "entry": "right_hand"},
    "root_body": "palm",
    "palm_normal": [0, 0, 1],  # placeholders, replaced by suggest_geometry
    "grasp_centre": [0, 0, 0],
    "fingers": [
        {"name": "index", "links": ["if_ds", "if_md", "if_px", "if_bs"], "tip_link": "if_ds"},
        {"name": "middle", "links": ["mf_ds", "mf_md", "mf_px", "mf_bs"], "tip_link": "mf_ds"},
        {"name": "ring", "links": ["rf_ds", "rf_md", "rf_px", "rf_bs"], "tip_link": "rf_ds"},
        {"name": "thumb", "links": ["th_ds", "th_px", "th_bs", "th_mp"], "tip_link": "th_ds"},
    ],
    "palm_links": ["palm"],
}

PLUGIN = '''"""Test plugin: registers the LEAP hand written next to this module."""
from pathlib import Path

from dexonomy_core.hookspecs import hookimpl


@hookimpl
def dexonomy_register_hands(registry):
    registry.add("leap", Path(__file__).with_name("leap_hand.yaml"))
'''


@pytest.fixture(scope="module")
def plugin_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not os.environ.get("MENAGERIE_ROOT"):
        pytest.skip("needs an offline Menagerie (MENAGERIE_ROOT)")
    root = tmp_path_factory.mktemp("site")
    pkg = root / "leap_demo_plugin"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(PLUGIN)
    minimal = pkg / "leap_hand.yaml"
    minimal.write_text(yaml.safe_dump(MINIMAL, sort_keys=False))
    full = {**MINIMAL, **suggest_geometry(load_hand(minimal))}
    minimal.write_text(yaml.safe_dump(full, sort_keys=False))
    info = root / f"{DIST}-0.0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {DIST}\nVersion: 0.0.1\n")
    (info / "entry_points.txt").write_text(f"[dexonomy]\n{ENTRY} = leap_demo_plugin\n")
    return root


def _run(plugin_root: Path, *args: str, **env: str) -> subprocess.CompletedProcess[str]:
    environ = dict(os.environ, **env)
    environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(plugin_root), environ.get("PYTHONPATH", "")]))
    environ["COLUMNS"] = "200"
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args],
        capture_output=True,
        text=True,
        env=environ,
        timeout=300,
    )


def test_external_hand_is_listed_and_passes_check(plugin_root: Path) -> None:
    listed = _run(plugin_root, "hands", "list")
    assert listed.returncode == 0, listed.stderr
    rows = {line.split("│")[1].strip(): line for line in listed.stdout.splitlines() if line.count("│") > 3}
    assert "leap" in rows and ENTRY in rows["leap"] and "16" in rows["leap"], listed.stdout
    assert {"allegro", "inspire", "shadow"} <= set(rows)

    checked = _run(plugin_root, "hands", "check", "leap")
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert "leap:" in checked.stdout and "passed" in checked.stdout


def test_disabled_external_plugin_is_hidden(plugin_root: Path) -> None:
    listed = _run(plugin_root, "hands", "list", DEXONOMY_DISABLE_PLUGINS=ENTRY)
    assert listed.returncode == 0, listed.stderr
    assert "leap" not in listed.stdout and "allegro" in listed.stdout
    checked = _run(plugin_root, "hands", "check", "leap", DEXONOMY_DISABLE_PLUGINS=ENTRY)
    assert checked.returncode == 2 and "unknown hand 'leap'" in checked.stderr
