"""Fixtures of the object tests (mesh builders live in objects_meshes.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
import trimesh
from objects_meshes import FAST, mug, torus, write

from dexonomy_core.objects.prepare import PrepareParams


@pytest.fixture
def fast_params() -> PrepareParams:
    return FAST


@pytest.fixture
def mug_file(tmp_path: Path) -> Path:
    return write(mug(), tmp_path / "src" / "mug.obj")


@pytest.fixture
def torus_file(tmp_path: Path) -> Path:
    return write(torus(), tmp_path / "src" / "torus.stl")


@pytest.fixture
def box_file(tmp_path: Path) -> Path:
    return write(trimesh.creation.box([0.08, 0.05, 0.03]), tmp_path / "src" / "box.ply")
