"""`dexonomy learn prepare` on a real build: the grasps as arrays, the depth views judged by
MuJoCo's own ray casting, and a split by object."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory, demo_objects: Path) -> Path:
    from dexonomy_core.build import BuildPlan, build

    out = tmp_path_factory.mktemp("learn") / "ds"
    plan = BuildPlan(
        hands=["allegro"], types=["fingertip"], objects=[str(demo_objects)], scales=[0.04], attempts=4
    )
    build(plan, out)
    return out


def _mujoco_distance(
    vertices: np.ndarray, faces: np.ndarray, origin: np.ndarray, direction: np.ndarray
) -> float:
    """How far along a ray MuJoCo's mj_ray meets the mesh (a geom of a model of its own)."""
    import mujoco

    spec = mujoco.MjSpec()
    mesh = spec.add_mesh()
    mesh.name = "obj"
    mesh.uservert = vertices.reshape(-1).tolist()
    mesh.userface = faces.reshape(-1).tolist()
    geom = spec.worldbody.add_geom()
    geom.type = mujoco.mjtGeom.mjGEOM_MESH
    geom.meshname = "obj"
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    geomid = np.array([-1], np.int32)
    return float(
        mujoco.mj_ray(model, data, origin, direction / np.linalg.norm(direction), None, 1, -1, geomid)
    )


def test_a_build_becomes_grasp_arrays_depth_views_and_an_object_split(
    build_dir: Path, demo_objects: Path, tmp_path: Path
) -> None:
    from dexonomy_core.build import iter_grasps
    from dexonomy_core.objects.mesh_io import read_obj
    from dexonomy_core.so3 import qpos_in_object_frame, quat_to_matrix

    out = tmp_path / "learnset"
    done = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "learn", "prepare", str(build_dir), "--out", str(out), "--views", "4", "--points", "256"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    meta = json.loads((out / "meta.json").read_text())
    ok = [g for g in iter_grasps(build_dir) if g.success]
    assert ok and meta["grasps"] == len(ok) and meta["hand"] == "allegro"
    arrays = np.load(out / "grasps.npz")
    by_id = {g.id: g for g in ok}
    assert sorted(arrays["id"].tolist()) == sorted(by_id)
    for row, gid in enumerate(arrays["id"]):
        g = by_id[str(gid)]
        assert list(g.joint_names) == meta["joint_names"]
        np.testing.assert_allclose(
            arrays["grasp"][row], qpos_in_object_frame(g.T_world_obj, g.grasp.as_qpos())
        )
        assert arrays["scale"][row] == g.object_scale and arrays["grasp_type"][row] == g.grasp_type

    split = json.loads((out / "split.json").read_text())
    objects = sorted({g.object_id for g in ok})
    assert sorted(split["train"] + split["test"]) == objects and not set(split["train"]) & set(split["test"])

    for oid in objects:
        views = np.load(out / "views" / f"{oid}.npz")
        assert views["points"].shape == (4, 256, 3) and (views["seen"] > 50).all()
        vertices, faces = read_obj(demo_objects / oid / "mesh" / "simplified.obj")
        for points, pose in zip(views["points"], views["T_obj_cam"], strict=True):
            eye, R = pose[:3], quat_to_matrix(pose[3:])
            np.testing.assert_allclose(R[:, 2], -eye / np.linalg.norm(eye), atol=1e-9)  # looks at the centre
            for p in points[:5]:  # each point is the first surface MuJoCo's ray meets
                assert _mujoco_distance(vertices, faces, eye, p - eye) == pytest.approx(
                    np.linalg.norm(p - eye), abs=2e-3
                )
    sphere = np.load(out / "views" / "sphere.npz")["points"]
    assert np.abs(np.linalg.norm(sphere, axis=-1) - 1 / np.sqrt(3)).max() < 0.01  # on the normalised sphere

    before = (out / "views" / "sphere.npz").stat().st_mtime_ns
    again = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "learn", "prepare", str(build_dir), "--out", str(out), "--views", "4", "--points", "256"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert again.returncode == 0 and (out / "views" / "sphere.npz").stat().st_mtime_ns == before  # reused


def test_sources_without_successes_are_one_clear_error(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "learn", "prepare", str(tmp_path), "--out", str(tmp_path / "o")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert (
        done.returncode != 0 and "not a run or build folder" in done.stderr and "Traceback" not in done.stderr
    )
