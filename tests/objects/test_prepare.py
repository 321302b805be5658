"""One object end to end: the folder layout, MuJoCo (one free body of convex geoms) and Warp."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest
import trimesh
from objects_meshes import FAST, write

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects import folder as layout
from dexonomy_core.objects import load_prepared_object, prepare_object
from dexonomy_core.objects.prepare import base_object_id


@pytest.fixture(scope="module")
def prepared_mug(tmp_path_factory: pytest.TempPathFactory):
    from objects_meshes import mug

    root = tmp_path_factory.mktemp("mug")
    source = write(mug(), root / "src" / "mug.obj")
    record = prepare_object(source, root / "objects", "mug", FAST)
    return record, load_prepared_object(root / "objects" / "mug"), source


def test_folder_layout_is_meshprocess_compatible(prepared_mug):
    record, obj, _ = prepared_mug
    for rel in (
        layout.INFO_SIMPLIFIED,
        layout.INFO_PREPARED,
        layout.MESH_SIMPLIFIED,
        layout.MESH_NORMALIZED,
        layout.MESH_COACD,
        layout.URDF,
        layout.MJCF,
    ):
        assert (obj.path / rel).is_file(), rel
    assert len(obj.piece_paths) == record["pieces"] >= 2  # non-convex: several pieces
    assert all(p.name == f"convex_piece_{k}.obj" for k, p in enumerate(obj.piece_paths))
    simplified = json.loads((obj.path / layout.INFO_SIMPLIFIED).read_text())
    assert {"mass", "density", "scale", "gravity_center", "obb"} <= set(simplified)
    assert simplified["density"] == 1.0 and simplified["scale"] == 1.0
    assert simplified["mass"] == pytest.approx(obj.volume)
    assert not (obj.path.parent / layout.TMP_DIR).exists() or not any(
        (obj.path.parent / layout.TMP_DIR).iterdir()
    )


def test_info_records_source_transform_and_tools(prepared_mug):
    _, obj, source = prepared_mug
    info = obj.info
    assert info["source"]["path"] == str(source.resolve())
    assert len(info["source"]["sha256"]) == 64
    assert {"trimesh", "coacd", "manifold3d", "warp-lang", "scikit-image"} <= set(info["tools"])
    assert info["params"]["target_vertices"] == FAST.target_vertices
    # the transform maps the source onto the normalised mesh: AABB centred, diagonal 2
    src = trimesh.load(source, force="mesh")
    centre, scale = np.array(info["normalisation"]["center"]), info["normalisation"]["scale"]
    normalised = (src.vertices - centre) * scale
    lo, hi = normalised.min(0), normalised.max(0)
    np.testing.assert_allclose(0.5 * (lo + hi), 0.0, atol=1e-9)
    assert np.linalg.norm(hi - lo) == pytest.approx(2.0)
    # mass properties match the query surface
    qv, qf = obj.query_surface()
    q = trimesh.Trimesh(qv, qf, process=False)
    assert q.is_watertight and q.is_winding_consistent
    assert obj.volume == pytest.approx(q.volume)
    np.testing.assert_allclose(obj.mass_properties["center_of_mass"], q.center_mass, atol=1e-9)
    assert info["query_surface"]["genus"] == 1


def test_pieces_are_convex_and_cover_the_object(prepared_mug):
    _, obj, _ = prepared_mug
    pieces = [trimesh.Trimesh(v, f, process=False) for v, f in obj.convex_pieces()]
    assert all(p.is_convex for p in pieces)
    qv, qf = obj.query_surface()
    solid = trimesh.Trimesh(qv, qf, process=False)
    rng = np.random.default_rng(0)
    points = rng.uniform(solid.bounds[0], solid.bounds[1], (4000, 3))
    points = points[solid.contains(points)]
    covered = np.zeros(len(points), dtype=bool)
    for p in pieces:
        covered |= p.contains(points)
    assert covered.mean() > 0.95


def test_torus_decomposes_into_several_pieces_keeping_the_hole(tmp_path: Path):
    from objects_meshes import torus

    record = prepare_object(write(torus(), tmp_path / "torus.obj"), tmp_path / "out", "torus", FAST)
    obj = load_prepared_object(tmp_path / "out" / "torus")
    assert record["pieces"] >= 4
    centre = -np.array(obj.info["normalisation"]["center"]) * obj.info["normalisation"]["scale"]
    for v, f in obj.convex_pieces():
        assert not trimesh.Trimesh(v, f, process=False).contains([centre])[0]


def test_loads_in_mujoco_as_one_free_body(prepared_mug):
    _, obj, _ = prepared_mug
    n = len(obj.piece_paths)
    model = mujoco.MjModel.from_xml_path(str(obj.path / layout.MJCF))  # the file written, relative paths
    assert model.nbody == 2 and model.njnt == 1 and model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert model.ngeom == n and (model.geom_type == mujoco.mjtGeom.mjGEOM_MESH).all()
    assert model.body_mass[1] == pytest.approx(obj.volume, rel=1e-6)  # density 1, scale 1

    # at a real scale on a floor: it falls, lands and rests on its convex pieces
    scale = 0.05
    xml = obj.mjcf(scale=scale, mass=0.1)
    spec = mujoco.MjSpec.from_string(xml)
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[1, 1, 0.1])
    model = spec.compile()
    assert model.body_mass[1] == pytest.approx(0.1)
    data = mujoco.MjData(model)
    data.qpos[2] = 0.2
    for _ in range(1500):
        mujoco.mj_step(model, data)
    assert 0.0 < data.qpos[2] < 0.2  # above the floor, no longer where it started
    assert np.linalg.norm(data.qvel) < 0.05  # at rest
    assert data.ncon > 0


def test_loads_as_a_warp_mesh(prepared_mug):
    import warp as wp

    _, obj, _ = prepared_mug
    mesh = obj.warp_mesh(scale=1.0, device="cpu")
    assert mesh.points.shape[0] == obj.info["query_surface"]["vertices"]
    from dexonomy_core.objects.winding import SoupQuery

    qv, qf = obj.query_surface()
    query = SoupQuery(qv, qf)
    centre = np.array(obj.info["normalisation"]["center"])
    scale = obj.info["normalisation"]["scale"]
    cavity = (np.array([0.0, 0.0, 0.02]) - centre) * scale
    wall = (np.array([0.037, 0.0, 0.0]) - centre) * scale
    inside = query.inside(np.array([cavity, wall]))
    assert inside.tolist() == [False, True]
    assert isinstance(mesh, wp.Mesh) and mesh.id != 0


def test_reader_refuses_incomplete_folder(tmp_path: Path):
    (tmp_path / "half" / "info").mkdir(parents=True)
    with pytest.raises(ObjectError, match="not a prepared object"):
        load_prepared_object(tmp_path / "half")
    with pytest.raises(ObjectError, match="no such object folder"):
        load_prepared_object(tmp_path / "absent")


def test_millimetre_mesh_is_recorded_and_normalised_the_same(tmp_path: Path):
    metres = trimesh.creation.box([0.08, 0.05, 0.03])
    millimetres = trimesh.creation.box([80.0, 50.0, 30.0])
    a = prepare_object(write(metres, tmp_path / "m.stl"), tmp_path / "out", "m", FAST)
    b = prepare_object(write(millimetres, tmp_path / "mm.stl"), tmp_path / "out", "mm", FAST)
    info = load_prepared_object(tmp_path / "out" / "mm").info
    assert info["normalisation"]["units_guess"] == "mm"
    assert "units" in {r["kind"] for r in info["repairs"]}
    assert a["volume"] == pytest.approx(b["volume"], rel=2e-3)  # same shape up to rounding


def test_object_ids():
    assert base_object_id(Path("/data/ycb/025_mug/textured.obj")) == "025_mug"
    assert base_object_id(Path("/data/things/model.obj")) == "things"
    assert base_object_id(Path("/data/things/Big Mug (v2).stl")) == "Big_Mug_v2"
