"""The query surface: closed, outward, one shell, follows the outer surface (real Warp, real meshes)."""

from __future__ import annotations

import re

import numpy as np
import pytest
import trimesh
from objects_meshes import FAST, mug, torus

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects.prepare import shape_changes
from dexonomy_core.objects.repair import repair_mesh
from dexonomy_core.objects.surface import build_query_surface


def normalise(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    r = repair_mesh(mesh.vertices, mesh.faces)
    lo, hi = r.vertices.min(0), r.vertices.max(0)
    centre, scale = 0.5 * (lo + hi), 2.0 / np.linalg.norm(hi - lo)
    return (r.vertices - centre) * scale, r.faces, scale, centre


def surface_of(mesh: trimesh.Trimesh, params=FAST):
    v, f, scale, centre = normalise(mesh)
    qs = build_query_surface(v, f, params)
    out = trimesh.Trimesh(qs.vertices, qs.faces, process=False)
    return qs, out, scale, centre


def assert_closed_outward_single(out: trimesh.Trimesh) -> None:
    assert out.is_watertight and out.is_winding_consistent
    assert out.volume > 0
    assert len(out.split(only_watertight=False)) == 1


def test_torus_keeps_its_hole():
    source = torus()
    qs, out, scale, _ = surface_of(source)
    assert_closed_outward_single(out)
    assert qs.genus == 1
    assert not out.contains([[0.0, 0.0, 0.0]])[0]  # the hole is not filled (a convex hull would be)
    assert out.contains([[0.05 * scale, 0.0, 0.0]])[0]  # the tube is solid
    exact = 2 * np.pi**2 * 0.05 * 0.015**2 * scale**3
    assert out.volume == pytest.approx(exact, rel=0.05)
    assert qs.quality["dist_p95"] < 0.02


def test_mug_keeps_its_cavity_and_handle():
    source = mug()
    qs, out, scale, centre = surface_of(source)
    assert_closed_outward_single(out)
    assert qs.genus == 1  # the handle
    inside_cavity = (np.array([0.0, 0.0, 0.02]) - centre) * scale
    in_wall = (np.array([0.037, 0.0, 0.0]) - centre) * scale
    assert not out.contains([inside_cavity])[0]
    assert out.contains([in_wall])[0]
    assert out.volume == pytest.approx(source.volume * scale**3, rel=0.06)


def test_open_surface_is_closed():
    sphere = trimesh.creation.icosphere(4, radius=0.05)
    keep = ~(sphere.vertices[sphere.faces][:, :, 2] > 0.045).all(axis=1)  # a cap-shaped hole at the top
    holed = trimesh.Trimesh(sphere.vertices, sphere.faces[keep], process=False)
    assert not holed.is_watertight
    qs, out, scale, _ = surface_of(holed)
    assert_closed_outward_single(out)
    assert out.volume == pytest.approx(sphere.volume * scale**3, rel=0.05)
    assert 0 < qs.quality["invented_fraction"] < 0.1  # the cap over the hole


def test_half_open_shell_is_refused():
    sphere = trimesh.creation.icosphere(4, radius=0.05)
    keep = ~(sphere.vertices[sphere.faces][:, :, 2] > 0.0).all(axis=1)  # the upper half is missing
    v, f, _, _ = normalise(trimesh.Trimesh(sphere.vertices, sphere.faces[keep], process=False))
    with pytest.raises(ObjectError, match="too open"):
        build_query_surface(v, f, FAST)


def test_internal_faces_are_removed():
    box = trimesh.creation.box([0.1, 0.1, 0.1])
    wall = trimesh.creation.box([0.1, 0.1, 1e-9]).vertices  # an internal square at z = 0 (two triangles)
    quad_v = np.array([[-0.05, -0.05, 0], [0.05, -0.05, 0], [0.05, 0.05, 0], [-0.05, 0.05, 0]])
    v = np.vstack([box.vertices, quad_v])
    f = np.vstack([box.faces, [[8, 9, 10], [8, 10, 11]]])
    assert len(wall)
    _, out, scale, _ = surface_of(trimesh.Trimesh(v, f, process=False))
    assert_closed_outward_single(out)
    assert out.volume == pytest.approx(0.001 * scale**3, rel=0.03)
    # no vertex of the query surface lies deep inside the box (near the internal square)
    half = 0.05 * scale
    depth = half - np.abs(out.vertices).max(axis=1)
    assert depth.max() < 0.03


def test_internal_closed_shell_is_filled():
    outer = trimesh.creation.icosphere(3, radius=0.05)
    cavity = trimesh.creation.icosphere(2, radius=0.02)
    cavity.invert()  # an inward-facing inner shell: a hollow ball
    mesh = trimesh.util.concatenate([outer, cavity])
    _, out, scale, _ = surface_of(mesh)
    assert_closed_outward_single(out)
    assert out.volume == pytest.approx(outer.volume * scale**3, rel=0.03)


def test_loose_fragment_is_dropped_and_recorded():
    big = trimesh.creation.icosphere(3, radius=0.05)
    crumb = trimesh.creation.icosphere(1, radius=0.004).apply_translation([0.09, 0, 0])
    qs, out, _, _ = surface_of(trimesh.util.concatenate([big, crumb]))
    assert_closed_outward_single(out)
    assert "dropped_fragments" in {r.kind for r in qs.repairs}
    assert qs.dropped_volume_fraction < 0.01


def test_separate_bodies_of_similar_size_are_refused():
    a = trimesh.creation.icosphere(3, radius=0.05)
    b = trimesh.creation.icosphere(3, radius=0.05).apply_translation([0.2, 0, 0])
    v, f, _, _ = normalise(trimesh.util.concatenate([a, b]))
    with pytest.raises(ObjectError, match="separate bodies"):
        build_query_surface(v, f, FAST)


def test_overlapping_shells_are_united():
    a = trimesh.creation.box([0.1, 0.02, 0.02])
    b = trimesh.creation.box([0.02, 0.1, 0.02])  # a plus sign made of two intersecting boxes
    _, out, scale, _ = surface_of(trimesh.util.concatenate([a, b]))
    assert_closed_outward_single(out)
    union = a.union(b)
    assert out.volume == pytest.approx(union.volume * scale**3, rel=0.06)


def test_open_sheet_is_thickened_and_that_is_a_shape_change():
    n = 20
    x, y = np.meshgrid(np.linspace(-0.05, 0.05, n), np.linspace(-0.05, 0.05, n), indexing="ij")
    v = np.stack([x, y, 0.01 * np.sin(60 * x)], axis=-1).reshape(-1, 3)  # a wavy open sheet
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    f = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    v_n, f_n, _, _ = normalise(trimesh.Trimesh(v, f, process=False))
    # A sheet has no thickness: the remesh gives it one (recorded), which prepare refuses
    # unless --accept-repairs (test_thin.py), since the volume is invented.
    try:
        qs = build_query_surface(v_n, f_n, FAST)
    except ObjectError as exc:
        assert re.search(r"does not bound a solid|encloses no volume|too open", str(exc))
        return
    assert "thickened" in [r.kind for r in qs.repairs]
    assert shape_changes(qs.repairs, qs.quality, len(v_n))


def test_same_seed_same_surface():
    source = torus()
    a, _, _, _ = surface_of(source)
    b, _, _, _ = surface_of(source)
    np.testing.assert_array_equal(a.faces, b.faces)
    np.testing.assert_allclose(a.vertices, b.vertices)
