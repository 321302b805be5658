"""Targeted synthesis (`dexonomy grasp-at`) on real hands, real MuJoCo and prepared meshes:
validated grasps whose contact lies at the clicked point, their dataset, and one-line errors
for clicks and types that cannot work."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.errors import ConfigError

SCALE = 0.04


def _surface_point(demo_objects: Path, object_id: str, direction: tuple[float, float, float]) -> np.ndarray:
    """The vertex of the object's simplified mesh farthest along ``direction`` (on its surface)."""
    from dexonomy_core.objects.mesh_io import read_obj

    vertices, _ = read_obj(demo_objects / object_id / "mesh" / "simplified.obj")
    return vertices[int(np.argmax(vertices @ np.asarray(direction)))]


@pytest.fixture(scope="module")
def session(demo_objects: Path):
    from dexonomy_core.grasp_at import GraspAtSession

    with GraspAtSession("allegro", demo_objects) as s:
        yield s


def test_a_click_gets_validated_grasps_touching_it(session, demo_objects: Path) -> None:
    point = _surface_point(demo_objects, "sphere", (0.2, 1.0, 0.3))
    found = session.grasp_at("sphere", point, "fingertip", scale=SCALE, budget_s=20, count=2)
    assert found.grasps and found.seconds_to_first is not None and found.seconds_to_first <= found.seconds
    for g, d in zip(found.grasps, found.distances_m, strict=True):
        assert g.success and g.validation is not None and g.validation.success
        near = min(np.linalg.norm(np.asarray(c.point_obj) - point * SCALE) for c in g.contacts)
        assert d == pytest.approx(near) and d <= 0.015, "a contact within 1.5 cm of the click"
    assert found.distances_m == sorted(found.distances_m)
    assert len(found.attempts) >= len(found.grasps) and {g.id for g in found.grasps} <= {
        g.id for g in found.attempts
    }


def test_clicks_elsewhere_move_the_contacts_there(session, demo_objects: Path) -> None:
    """Two opposite clicks: each call's best contact lies near its own click, far from the other."""
    up, down = (_surface_point(demo_objects, "sphere", d) for d in ((0, 0, 1.0), (0, 0, -1.0)))
    for here, there in ((up, down), (down, up)):
        g = session.grasp_at("sphere", here, "fingertip", scale=SCALE, budget_s=20).grasps[0]
        near_here = min(np.linalg.norm(np.asarray(c.point_obj) - here * SCALE) for c in g.contacts)
        near_there = min(np.linalg.norm(np.asarray(c.point_obj) - there * SCALE) for c in g.contacts)
        assert near_here < near_there


def test_bad_clicks_and_types_are_one_line_errors(session, demo_objects: Path) -> None:
    point = _surface_point(demo_objects, "sphere", (1.0, 0, 0))
    with pytest.raises(ConfigError, match="no surface of sphere") as err:
        session.grasp_at("sphere", point * 3, "fingertip", scale=SCALE)
    assert "\n" not in str(err.value)
    with pytest.raises(ConfigError, match="has no template of 24") as err:
        session.grasp_at("sphere", point, "24", scale=SCALE)
    assert "fingertip" in str(err.value) or "pick a type" in str(err.value)
    with pytest.raises(ConfigError, match="no prepared object 'mug'"):
        session.grasp_at("mug", point, "fingertip", scale=SCALE)


def test_the_command_writes_a_dataset_of_synths_schema(tmp_path: Path, demo_objects: Path) -> None:
    from dexonomy_core.dataset import load_run

    point = _surface_point(demo_objects, "cylinder", (1.0, 0.2, 0.0))
    out = tmp_path / "at"
    cmd = [
        sys.executable, "-m", "dexonomy_core", "grasp-at", "--hand", "allegro", "--object",
        str(demo_objects / "cylinder"), "--point", ",".join(f"{x:.6f}" for x in point), "--type", "fingertip",
        "--scale", str(SCALE), "--budget-s", "20", "--out", str(out),
    ]  # fmt: skip
    done = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    assert "validated grasp(s)" in done.stdout
    run = load_run(out)
    run_meta = json.loads((out / "dataset" / "manifest.json").read_text())["meta"]
    assert run_meta["objects_dir"] == str(demo_objects.resolve())
    meta = run_meta["grasp_at"]
    assert meta["object_id"] == "cylinder" and np.allclose(meta["point"], point)
    ids = {g.id for g in run.grasps()}
    assert meta["best"] and set(meta["best"]) <= ids
    assert all(g.object_id == "cylinder" and g.object_scale == SCALE for g in run.grasps())
    bad = subprocess.run(
        [*cmd[:-2], "--point", "1,2", "--out", str(tmp_path / "bad")], capture_output=True, text=True
    )
    assert (
        bad.returncode != 0 and "--point '1,2' is not x,y,z" in bad.stderr and "Traceback" not in bad.stderr
    )


def test_alignment_draws_contact_points_only_near_the_focus(demo_objects: Path) -> None:
    from dexonomy_plugins.align_warp.request import object_arrays
    from dexonomy_plugins.align_warp.sampling import sample_surface_near

    from dexonomy_core.objects.folder import prepared_object_records
    from dexonomy_core.records import AlignmentRequest, RecordError, SurfaceFocus

    (obj,) = prepared_object_records(demo_objects, "sphere")
    arrays = object_arrays(obj)
    centre = _surface_point(demo_objects, "sphere", (0, 1.0, 0))
    pts, normals = sample_surface_near(arrays, 500, np.random.default_rng(0), centre, 0.2)
    assert pts.shape == (500, 3) and np.linalg.norm(pts - centre, axis=1).max() <= 0.2
    assert (normals @ centre > 0).all(), "outward normals of the surface around the focus"
    with pytest.raises(RecordError, match="one object"):
        AlignmentRequest(
            batch_id="x", hand="allegro", objects=(obj, obj), focus=SurfaceFocus(point=centre, radius=0.2)
        )
    with pytest.raises(RecordError, match="not a region"):
        SurfaceFocus(point=centre, radius=0.0)
