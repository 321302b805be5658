"""Reading source meshes and writing the prepared object's OBJ files.

Every function here works on plain arrays: ``vertices`` (N, 3) float64 and ``faces`` (M, 3) int64,
counter-clockwise seen from outside. trimesh is imported inside the functions (it is heavy).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from dexonomy_core.errors import ObjectError

#: File types ``dexonomy objects prepare`` reads (lower-case suffix without the dot).
MESH_SUFFIXES = ("obj", "stl", "ply", "off", "glb", "gltf")


def load_source_mesh(path: str | os.PathLike[str]) -> tuple[np.ndarray, np.ndarray]:
    """Load every triangle of a mesh file as one triangle soup (scene graphs are flattened).

    Args:
        path: a mesh file of one of :data:`MESH_SUFFIXES`.

    Returns:
        ``(vertices, faces)``: (N, 3) float64 in the file's units and (M, 3) int64 indices, exactly
        as stored (no vertex merging, no repair: :func:`dexonomy_core.objects.repair.repair_mesh`
        does that and records what it changed).

    Raises:
        ObjectError: the file is missing, empty, of an unsupported type, not a mesh, or has no
            triangles.
    """
    import trimesh

    path = Path(path)
    suffix = path.suffix.lower().lstrip(".")
    if not path.is_file():
        raise ObjectError(f"{path}: no such file", "check the path")
    if suffix not in MESH_SUFFIXES:
        raise ObjectError(
            f"{path}: unsupported file type {path.suffix or '(none)'!r}",
            f"convert it to one of {', '.join(MESH_SUFFIXES)}",
        )
    if path.stat().st_size == 0:
        raise ObjectError(f"{path}: the file is empty", "re-export the mesh")
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False, skip_materials=True)
    except Exception as exc:  # trimesh raises many types for garbage input
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ObjectError(f"{path}: not a readable {suffix} mesh ({reason})", "re-export the mesh") from None
    faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    vertices = np.asarray(getattr(loaded, "vertices", np.zeros((0, 3))), dtype=np.float64).reshape(-1, 3)
    if len(faces) == 0:
        what = "no vertices" if len(vertices) == 0 else f"{len(vertices)} vertices but no triangles"
        raise ObjectError(
            f"{path}: not a mesh ({what})", "give a triangle mesh, not a point cloud or text file"
        )
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise ObjectError(f"{path}: faces index vertices that do not exist", "re-export the mesh")
    return vertices, faces


def write_obj(
    path: str | os.PathLike[str], vertices: np.ndarray, faces: np.ndarray, header: str = ""
) -> None:
    """Write a triangle mesh as a plain OBJ (``v`` and ``f`` lines only, 1-based indices).

    Args:
        path: output file.
        vertices: (N, 3) float, any units.
        faces: (M, 3) int, 0-based.
        header: optional comment put on the first line.
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    lines = []
    if header:
        lines.append(f"# {header}")
    lines.extend(f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in vertices)
    lines.extend(f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces)
    Path(path).write_text("\n".join(lines) + "\n")


def read_obj(path: str | os.PathLike[str]) -> tuple[np.ndarray, np.ndarray]:
    """Read an OBJ written by :func:`write_obj` (or any triangle OBJ), keeping vertex order.

    Returns:
        ``(vertices, faces)``: (N, 3) float64 and (M, 3) int64, 0-based.
    """
    vertices: list[list[float]] = []
    faces: list[list[int]] = []
    with open(path) as handle:
        for line in handle:
            if line.startswith("v "):
                vertices.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = [int(tok.split("/")[0]) for tok in line.split()[1:]]
                idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
                faces.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
    return np.asarray(vertices, dtype=np.float64).reshape(-1, 3), np.asarray(faces, dtype=np.int64).reshape(
        -1, 3
    )
