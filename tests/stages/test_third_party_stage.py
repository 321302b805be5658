"""A stage from a separate package (examples/dexonomy-example-stage), installed into a
throwaway site folder, found through its entry point, checked and run end to end."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "dexonomy-example-stage"


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The example installed with pip (its own pyproject and entry point), offline; built from
    a copy, so that the build leaves nothing in the checkout."""
    import shutil

    source = tmp_path_factory.mktemp("example") / EXAMPLE.name
    shutil.copytree(EXAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info"))
    target = tmp_path_factory.mktemp("site")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
         "--no-index", "--target", str(target), str(source)],
        capture_output=True, text=True,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return target


def _dexonomy(site: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, COLUMNS="200")
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), env.get("PYTHONPATH", "")]))
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args], capture_output=True, text=True, env=env, cwd=site
    )


def test_the_example_stage_is_found_through_its_entry_point(site: Path) -> None:
    proc = _dexonomy(site, "stages", "list")
    assert proc.returncode == 0, proc.stderr
    assert "validate:gravity_first" in proc.stdout and "gravity_first" in proc.stdout


def test_stages_check_passes_on_the_example_stage(site: Path, demo_objects: Path) -> None:
    proc = _dexonomy(site, "stages", "check", "validate:gravity_first", "--objects", str(demo_objects))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "passes all 7 rules" in proc.stdout


def test_synth_runs_end_to_end_with_the_example_validator(
    site: Path, demo_objects: Path, tmp_path: Path
) -> None:
    out = tmp_path / "run"
    proc = _dexonomy(
        site, "synth", "--hand", "allegro", "--type", "fingertip", "--objects", str(demo_objects),
        "--out", str(out), "--scales", "0.05", "--attempts", "6", "--jobs", "1",
        "--validator", "gravity_first",
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout + proc.stderr
    config = json.loads((out / "config.json").read_text())
    assert config["synth"]["validator"] == "gravity_first"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["successes"] > 0
    from dexonomy_core.dataset import load_run

    verdicts = [v for g in load_run(out).grasps() for v in g.verdicts if v.stage == "validate"]
    assert verdicts and {v.name for v in verdicts} <= {"gravity_first", "mujoco"}
    assert any(v.name == "mujoco" for v in verdicts)  # the survivors were judged by the wrapped validator


def test_a_stage_that_breaks_the_protocol_fails_the_check(site: Path, tmp_path: Path) -> None:
    """`stages check` exits 1 and names the broken rule (a stage registered by a plugin whose
    run loses an item)."""
    pkg = tmp_path / "broken_stage_plugin"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(
        "from dexonomy_core.hookspecs import hookimpl\n"
        "from dexonomy_example_stage.stage import GravityFirstValidator\n"
        "class Forgetful(GravityFirstValidator):\n"
        "    name = 'forgetful'\n"
        "    def run(self, batch):\n"
        "        result = super().run(batch)\n"
        "        if result.output:\n"
        "            result.output = result.output[1:]\n"
        "        else:\n"
        "            result.drops = result.drops[1:]\n"
        "        return result\n"
        "@hookimpl\n"
        "def dexonomy_register_stages(registry):\n"
        "    registry.add('validate', 'forgetful', Forgetful)\n"
    )
    info = tmp_path / "broken_stage_plugin-0.0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-stage-plugin\nVersion: 0.0.1\n")
    (info / "entry_points.txt").write_text("[dexonomy]\nbroken_stage = broken_stage_plugin\n")
    env_site = f"{tmp_path}{os.pathsep}{site}"
    env = dict(os.environ, COLUMNS="200", PYTHONPATH=env_site)
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "stages", "check", "validate:forgetful"],
        capture_output=True, text=True, env=env, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "FAIL result, reasons and ids" in proc.stdout and "neither kept nor dropped" in proc.stdout
