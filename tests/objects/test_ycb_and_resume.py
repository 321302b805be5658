"""Slow: real YCB scans with default parameters, and killing a run then resuming it."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import trimesh
from objects_meshes import write

from dexonomy_core.objects import folder as layout
from dexonomy_core.objects.batch import prepare_batch


@pytest.mark.slow
@pytest.mark.parametrize("name", ["002_master_chef_can", "024_bowl", "025_mug"])
def test_ycb_scan_meets_the_fidelity_goals(ycb_dir: Path, tmp_path: Path, name: str):
    result = prepare_batch([ycb_dir / name / "textured.obj"], tmp_path, in_process=True)
    assert [r["status"] for r in result.records] == ["ok"], result.records
    info = layout.load_prepared_object(tmp_path / name).info
    assert info["quality"]["dist_median"] <= 0.005
    assert info["quality"]["dist_p95"] <= 0.02
    assert abs(info["quality"]["volume_ratio"] - 1) <= 0.10
    assert info["query_surface"]["watertight"]


@pytest.mark.slow
def test_killed_run_loses_nothing_finished_and_resumes(tmp_path: Path):
    src = tmp_path / "src"
    for k in range(4):
        write(trimesh.creation.torus(0.05, 0.01 + 0.003 * k), src / f"t{k}.obj")
    out = tmp_path / "objects"
    cmd = [
        sys.executable,
        "-m",
        "dexonomy_core",
        "objects",
        "prepare",
        str(src),
        "--out",
        str(out),
        "--jobs",
        "1",
        "--quiet",
    ]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    while time.time() < deadline and len(layout.list_prepared_objects(out)) < 1:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    finished = {o.id for o in layout.list_prepared_objects(out)}
    assert 1 <= len(finished) < 4
    for child in out.iterdir():  # nothing half-written outside .tmp
        if child.is_dir() and not child.name.startswith("."):
            layout.load_prepared_object(child)
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert f"{len(finished)} already up to date" in done.stdout
    assert {o.id for o in layout.list_prepared_objects(out)} == {f"t{k}" for k in range(4)}
    assert not any((out / layout.TMP_DIR).iterdir())
