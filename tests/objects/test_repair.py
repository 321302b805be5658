"""repair_mesh and load_source_mesh on each kind of bad input (no Warp needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects.mesh_io import load_source_mesh, read_obj, write_obj
from dexonomy_core.objects.repair import guess_units, repair_mesh


def kinds(repaired) -> set[str]:
    return {r.kind for r in repaired.repairs}


def signed_volume(v: np.ndarray, f: np.ndarray) -> float:
    return trimesh.Trimesh(v, f, process=False).volume


def test_clean_box_needs_no_repair():
    box = trimesh.creation.box([1, 2, 3])
    r = repair_mesh(box.vertices, box.faces)
    assert r.repairs == []
    assert r.stats["shells"] == 1 and r.stats["boundary_edges"] == 0
    assert signed_volume(r.vertices, r.faces) == pytest.approx(6.0)


def test_nan_and_inf_vertices_are_dropped_with_their_faces():
    sphere = trimesh.creation.icosphere(2)
    v = sphere.vertices.copy()
    v[0] = np.nan
    v[1, 2] = np.inf
    r = repair_mesh(v, sphere.faces)
    assert "nonfinite_vertices" in kinds(r)
    assert np.isfinite(r.vertices).all()
    touching = np.isin(sphere.faces, [0, 1]).any(axis=1).sum()
    assert len(r.faces) == len(sphere.faces) - touching


def test_all_nan_is_refused():
    with pytest.raises(ObjectError, match="NaN/inf"):
        repair_mesh(np.full((3, 3), np.nan), np.array([[0, 1, 2]]))


def test_degenerate_faces_are_dropped():
    box = trimesh.creation.box()
    faces = np.vstack([box.faces, [[0, 0, 1], [0, 1, 1]]])
    v = np.vstack([box.vertices, box.vertices[0] + [0.5, 0, 0], box.vertices[0] + [1.0, 0, 0]])
    collinear = [[0, 8, 9]]  # three collinear points: zero area
    r = repair_mesh(v, np.vstack([faces, collinear]))
    assert "degenerate_faces" in kinds(r)
    assert len(r.faces) == 12


def test_duplicate_faces_same_orientation_keep_one_opposite_pairs_cancel():
    box = trimesh.creation.box()
    same = np.vstack([box.faces, box.faces[:2]])
    r = repair_mesh(box.vertices, same)
    assert len(r.faces) == 12 and "duplicate_faces" in kinds(r)
    internal = np.array([[0, 3, 5], [0, 5, 3]])  # a two-sided internal triangle
    r = repair_mesh(box.vertices, np.vstack([box.faces, internal]))
    assert len(r.faces) == 12


def test_inverted_normals_are_flipped():
    sphere = trimesh.creation.icosphere(2)
    r = repair_mesh(sphere.vertices, sphere.faces[:, ::-1])
    assert "inverted_normals" in kinds(r)
    assert signed_volume(r.vertices, r.faces) == pytest.approx(sphere.volume)


def test_inconsistent_winding_is_made_consistent_and_outward():
    sphere = trimesh.creation.icosphere(2)
    faces = sphere.faces.copy()
    rng = np.random.default_rng(0)
    flip = rng.random(len(faces)) < 0.3
    faces[flip] = faces[flip][:, ::-1]
    r = repair_mesh(sphere.vertices, faces)
    assert "inconsistent_winding" in kinds(r)
    mesh = trimesh.Trimesh(r.vertices, r.faces, process=False)
    assert mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(sphere.volume)


def test_texture_seams_are_merged():
    box = trimesh.creation.box()
    tri = box.vertices[box.faces].reshape(-1, 3)  # every triangle its own vertices
    r = repair_mesh(tri, np.arange(len(tri)).reshape(-1, 3))
    assert "merged_vertices" in kinds(r)
    assert len(r.vertices) == 8 and r.stats["shells"] == 1


def test_open_nonmanifold_and_shells_are_counted():
    sphere = trimesh.creation.icosphere(2)
    open_faces = sphere.faces[~(sphere.faces == 0).any(axis=1)]  # a hole around vertex 0
    other = trimesh.creation.box().apply_translation([5, 0, 0])
    v = np.vstack([sphere.vertices, other.vertices])
    f = np.vstack([open_faces, other.faces + len(sphere.vertices)])
    r = repair_mesh(v, f)
    assert {"open_surface", "several_shells"} <= kinds(r)
    assert r.stats["shells"] == 2 and r.stats["boundary_edges"] > 0
    a, b = trimesh.creation.box(), trimesh.creation.box().apply_translation([1, 1, 0])  # share one edge
    v = np.vstack([a.vertices, b.vertices])
    f = np.vstack([a.faces, b.faces + 8])
    r = repair_mesh(v, f)
    assert r.stats["nonmanifold_edges"] == 1 and "nonmanifold_edges" in kinds(r)


def test_flat_mesh_is_refused():
    plane = trimesh.creation.box([1, 1, 1])
    v = plane.vertices.copy()
    v[:, 2] = 0.0
    with pytest.raises(ObjectError, match="flat"):
        repair_mesh(v, plane.faces)


def test_units_guess():
    assert guess_units(0.2) == "m"
    assert guess_units(10.0) == "mm"
    assert guess_units(173.0) == "mm"


@pytest.mark.parametrize(
    ("name", "content", "match"),
    [
        ("empty.obj", b"", "empty"),
        ("text.obj", b"this is not a mesh\n", "not a mesh"),
        ("garbage.ply", b"garbage bytes", "not a readable ply"),
        ("points.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\n", "not a mesh"),
        ("notes.txt", b"v 0 0 0\n", "unsupported file type"),
    ],
)
def test_bad_files_are_refused_with_a_reason(tmp_path: Path, name: str, content: bytes, match: str):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(ObjectError, match=match):
        load_source_mesh(path)


def test_missing_file_is_refused(tmp_path: Path):
    with pytest.raises(ObjectError, match="no such file"):
        load_source_mesh(tmp_path / "nope.obj")


def test_obj_round_trip(tmp_path: Path):
    box = trimesh.creation.box([1, 2, 3])
    write_obj(tmp_path / "b.obj", box.vertices, box.faces, header="box")
    v, f = read_obj(tmp_path / "b.obj")
    np.testing.assert_allclose(v, box.vertices)
    np.testing.assert_array_equal(f, box.faces)
    v2, f2 = load_source_mesh(tmp_path / "b.obj")
    assert len(f2) == 12 and np.isfinite(v2).all()


def test_ycb_mug_with_nan_normals_loads(ycb_dir: Path):
    v, f = load_source_mesh(ycb_dir / "025_mug" / "textured.obj")
    r = repair_mesh(v, f)
    assert np.isfinite(r.vertices).all() and len(r.faces) > 16000
