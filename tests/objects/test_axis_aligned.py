"""Axis-aligned boxes: grid points exactly on flat faces must not break the remesh."""

from __future__ import annotations

from pathlib import Path

import pytest
import trimesh

from dexonomy_core.objects.folder import load_prepared_object
from dexonomy_core.objects.prepare import prepare_object


@pytest.mark.parametrize("subdivisions", [0, 2])
def test_a_plain_box_prepares(tmp_path: Path, subdivisions: int) -> None:
    box = trimesh.creation.box((0.08, 0.05, 0.05))
    for _ in range(subdivisions):
        box = box.subdivide()
    src = tmp_path / "box.obj"
    box.export(src)
    record = prepare_object(src, tmp_path / "objects", "box")
    assert record["status"] == "ok"
    assert record["quality"]["dist_p95"] < 0.005
    assert abs(record["quality"]["volume_ratio"] - 1.0) < 0.02
    folder = load_prepared_object(tmp_path / "objects" / "box")
    vertices, faces = folder.query_surface()
    assert trimesh.Trimesh(vertices, faces).is_watertight
