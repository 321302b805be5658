"""Thin objects (plates, dishes) and non-manifold remesh output: prepared, or refused with a
reason a user can act on, never an internal error (issue 25)."""

from __future__ import annotations

import numpy as np
import trimesh
from objects_meshes import FAST, dish, write
from test_surface import assert_closed_outward_single, surface_of

from dexonomy_core.objects.batch import run_job
from dexonomy_core.objects.prepare import shape_changes
from dexonomy_core.objects.surface import _as_manifold, _largest_component


def test_non_manifold_meshes_are_not_an_internal_error():
    """manifold3d 4 raises ManifoldError from its constructor: that means "not manifold" here."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0]], dtype=np.float64)
    f = np.array([[0, 1, 2], [0, 1, 3], [0, 1, 4]])  # an edge shared by three triangles
    assert _as_manifold(v, f) is None
    _, cf, _, _, n = _largest_component(v, f)  # falls back to trimesh's split
    assert n >= 1 and len(cf) >= 1


def test_a_dish_thinner_than_the_grid_is_thickened():
    """0.5 mm walls across 20 cm (half the finest grid step of FAST) used to fall apart into
    fragments and be refused as "separate bodies"."""
    qs, out, _, _ = surface_of(dish(0.0005))
    assert_closed_outward_single(out)
    kinds = [r.kind for r in qs.repairs]
    assert "thickened" in kinds
    assert qs.quality["volume_ratio"] > 1.2  # thicker than the source: recorded, and a shape change
    assert shape_changes(qs.repairs, qs.quality, 1000)


def test_thickening_is_refused_unless_accepted(tmp_path):
    src = write(dish(0.0005), tmp_path / "dish.obj")
    params = FAST.to_json()
    refused = run_job(str(src), str(tmp_path / "o"), "dish", dict(params), "x")
    assert refused["status"] == "failed"
    assert "thin walls were thickened" in refused["reason"] and "--accept-repairs" in refused["reason"]
    assert "internal error" not in refused["reason"]
    accepted = run_job(str(src), str(tmp_path / "o"), "dish", dict(params), "x", accept_repairs=True)
    assert accepted["status"] == "ok" and "thickened" in accepted["repairs"]


def test_a_nan_vertex_that_flattens_the_mesh_is_named(tmp_path):
    v = np.array([[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, np.nan]])
    f = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    src = tmp_path / "nantet.obj"
    src.write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in v)
        + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f)
    )
    rec = run_job(str(src), str(tmp_path / "o"), "nantet", FAST.to_json(), "x")
    assert rec["status"] == "failed"
    assert "NaN" in rec["reason"], rec["reason"]


def test_a_thick_plate_needs_no_repair(tmp_path):
    src = write(trimesh.creation.box([0.2, 0.15, 0.01]), tmp_path / "plate.obj")
    rec = run_job(str(src), str(tmp_path / "o"), "plate", FAST.to_json(), "x")
    assert rec["status"] == "ok", rec.get("reason")
    assert "thickened" not in rec["repairs"]


def test_a_full_disk_is_a_recorded_failure_and_the_batch_resumes(tmp_path, small_disk):
    """objects prepare on a full disk: each object's failure names the folder and the space
    (no internal error, nothing half-published); with space, the same batch prepares them."""
    from dexonomy_core.objects.batch import prepare_batch
    from dexonomy_core.objects.folder import list_prepared_objects

    mnt, grow = small_disk
    src = tmp_path / "src"
    write(trimesh.creation.box([0.1, 0.06, 0.04]), src / "box.obj")
    write(trimesh.creation.icosphere(2, radius=0.05), src / "ball.ply")
    full = prepare_batch([src], mnt / "objs", params=FAST, in_process=True)
    assert len(full.failed) == 2
    for rec in full.failed:
        assert "no space left" in rec["reason"] and str(mnt / "objs") in rec["reason"], rec["reason"]
        assert "MB" in rec["reason"] and "internal error" not in rec["reason"]
    assert not list_prepared_objects(mnt / "objs")
    assert not (mnt / "objs" / ".tmp").exists()
    grow("8m")
    again = prepare_batch([src], mnt / "objs", params=FAST, in_process=True)
    assert not again.failed and len(again.ok) == 2


def test_a_solid_squashed_thinner_than_the_grid_is_not_an_internal_error(tmp_path):
    """Found by the fuzzer: a sphere squashed to 1e-5 of its width left no grid point inside,
    and marching cubes raised "Surface level must be within volume data range"."""
    mesh = trimesh.creation.icosphere(2, radius=0.05)
    mesh.apply_scale([1.0, 1.0, 1e-5])
    src = write(mesh, tmp_path / "squashed.obj")
    rec = run_job(str(src), str(tmp_path / "o"), "squashed", FAST.to_json(), "x")
    assert "internal error" not in rec.get("reason", ""), rec["reason"]
    assert rec["status"] == "failed" or "thickened" in rec["repairs"]
