"""Helpers of the validation tests (plain functions; fixtures live in conftest.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def box_vertices(size: float) -> np.ndarray:
    """(8, 3) corners of a cube of edge ``size`` metres centred at the origin."""
    h = size / 2
    return np.array([[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)], dtype=np.float64)


def write_object_folder(root: Path, name: str, pieces_normalised: list[np.ndarray]) -> Path:
    """Write ``<root>/<name>/urdf/meshes/convex_piece_<k>.obj`` (PROTOCOL.md layout) with trimesh."""
    import trimesh

    folder = root / name
    meshes = folder / "urdf" / "meshes"
    meshes.mkdir(parents=True, exist_ok=True)
    for k, verts in enumerate(pieces_normalised):
        trimesh.convex.convex_hull(verts).export(meshes / f"convex_piece_{k}.obj")
    return folder
