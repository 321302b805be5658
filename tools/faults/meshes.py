"""Hypothesis strategies for broken meshes, written as files ``dexonomy objects prepare`` reads.

Each generated case is a base solid (box, sphere, cylinder, torus, capsule) at some size, with
zero or more defects applied, written in one of the supported formats. ``KINDS`` names every
defect and size; a case records the kinds it carries. The campaign (``fuzz.py``) only asks that
every case is prepared or refused with a reason: never a traceback or an internal error.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from hypothesis import strategies as st

BASES = ("box", "sphere", "cylinder", "torus", "capsule")
DEFECTS = (
    "nan_vertices",
    "inf_vertices",
    "duplicate_faces",
    "opposite_duplicates",
    "degenerate_faces",
    "flipped_normals",
    "flipped_some_faces",
    "holes",
    "open_sheet",
    "nested_shell",
    "overlapping_shells",
    "separate_shells",
    "self_intersection",
    "nonmanifold_edges",
    "thin",
    "noise",
    "unreferenced_vertices",
)
SIZES = {"1e-6 m": 1e-6, "1 mm": 1e-3, "10 cm": 0.1, "100 m": 100.0}
FORMATS = ("obj", "stl", "ply", "off")
KINDS = DEFECTS + tuple(f"size {s}" for s in SIZES) + tuple(f"format {f}" for f in FORMATS)


@dataclass
class Case:
    """One generated mesh: arrays and what was done to them."""

    vertices: np.ndarray
    faces: np.ndarray
    kinds: list[str] = field(default_factory=list)
    fmt: str = "obj"


def base_mesh(name: str, rng: np.random.Generator) -> trimesh.Trimesh:
    """A closed outward solid about 1 across (aspect ratios drawn from ``rng``)."""
    ext = rng.uniform(0.3, 1.0, 3)
    if name == "box":
        return trimesh.creation.box(ext)
    if name == "sphere":
        m = trimesh.creation.icosphere(int(rng.integers(1, 4)), 0.5)
        m.apply_scale(ext)
        return m
    if name == "cylinder":
        return trimesh.creation.cylinder(radius=ext[0] / 2, height=ext[2], sections=int(rng.integers(6, 48)))
    if name == "torus":
        return trimesh.creation.torus(
            major_radius=0.35,
            minor_radius=float(rng.uniform(0.05, 0.15)),
            major_sections=24,
            minor_sections=12,
        )
    return trimesh.creation.capsule(height=ext[2], radius=ext[0] / 3, count=[12, 12])


def apply_defect(case: Case, defect: str, rng: np.random.Generator) -> None:
    """Change ``case`` in place; record the defect."""
    v, f = case.vertices, case.faces
    n_v, n_f = len(v), len(f)
    some = max(1, int(rng.integers(1, max(2, n_f // 10))))
    if defect in ("nan_vertices", "inf_vertices"):
        k = int(rng.integers(1, max(2, n_v // 3)))
        idx = rng.choice(n_v, size=min(k, n_v), replace=False)
        v = v.copy()
        v[idx, int(rng.integers(0, 3))] = np.nan if defect == "nan_vertices" else np.inf * rng.choice([-1, 1])
    elif defect == "duplicate_faces":
        f = np.concatenate([f, f[rng.choice(n_f, some)]])
    elif defect == "opposite_duplicates":
        f = np.concatenate([f, f[rng.choice(n_f, some)][:, ::-1]])
    elif defect == "degenerate_faces":
        i = rng.choice(n_v, some)
        j = rng.choice(n_v, some)
        f = np.concatenate([f, np.stack([i, i, j], 1), np.stack([i, j, j], 1)])
    elif defect == "flipped_normals":
        f = f[:, ::-1].copy()
    elif defect == "flipped_some_faces":
        f = f.copy()
        idx = rng.choice(n_f, some, replace=False)
        f[idx] = f[idx][:, ::-1]
    elif defect == "holes":
        f = np.delete(f, rng.choice(n_f, some, replace=False), axis=0)
    elif defect == "open_sheet":  # keep the faces on one side of a plane: a shell cut open
        centre = v[f].mean(axis=1)
        axis = int(rng.integers(0, 3))
        f = f[centre[:, axis] > np.nanmedian(centre[:, axis])]
        if len(f) == 0:
            f = case.faces[:1]
    elif defect in ("nested_shell", "overlapping_shells", "separate_shells"):
        w = v.copy()
        finite = np.isfinite(w).all(axis=1)
        c = w[finite].mean(axis=0) if finite.any() else np.zeros(3)
        span = float(np.ptp(w[finite], axis=0).max()) if finite.any() else 1.0
        if defect == "nested_shell":
            w = c + (w - c) * rng.uniform(0.3, 0.8)
            g = f[:, ::-1] if rng.random() < 0.5 else f  # a cavity or an inner solid
        else:
            shift = rng.normal(size=3)
            shift *= (0.4 if defect == "overlapping_shells" else 1.5) * span / np.linalg.norm(shift)
            w = w + shift
            g = f
        v, f = np.concatenate([v, w]), np.concatenate([f, g + n_v])
    elif defect == "self_intersection":
        v = v.copy()
        idx = rng.choice(n_v, max(1, n_v // 5), replace=False)
        v[idx] += rng.normal(0, 0.3, (len(idx), 3))
    elif defect == "nonmanifold_edges":  # fins: extra triangles on existing edges
        e = f[rng.choice(n_f, some)][:, :2]
        tips = v[e].mean(axis=1) + rng.normal(0, 0.2, (len(e), 3))
        v = np.concatenate([v, tips])
        f = np.concatenate([f, np.stack([e[:, 0], e[:, 1], n_v + np.arange(len(e))], 1)])
    elif defect == "thin":
        v = v * np.where(np.arange(3) == int(rng.integers(0, 3)), float(rng.choice([1e-2, 1e-3, 1e-5])), 1.0)
    elif defect == "noise":
        v = v + rng.normal(0, 0.01, v.shape)
    elif defect == "unreferenced_vertices":
        v = np.concatenate([v, rng.normal(0, 5.0, (int(rng.integers(1, 50)), 3))])
    case.vertices, case.faces = v, np.asarray(f, dtype=np.int64)
    case.kinds.append(defect)


@st.composite
def broken_meshes(draw: st.DrawFn) -> Case:
    """A base solid, 0 to 3 defects, a size and a file format."""
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    base = draw(st.sampled_from(BASES))
    mesh = base_mesh(base, rng)
    case = Case(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64), [])
    for defect in draw(st.lists(st.sampled_from(DEFECTS), min_size=0, max_size=3, unique=True)):
        apply_defect(case, defect, rng)
    size_name = draw(st.sampled_from(list(SIZES)))
    case.vertices = case.vertices * SIZES[size_name]
    case.kinds.append(f"size {size_name}")
    case.fmt = draw(st.sampled_from(FORMATS))
    case.kinds.append(f"format {case.fmt}")
    case.kinds.insert(0, f"base {base}")
    return case


def write_case(case: Case, path: Path) -> Path:
    """Write the case as ``path`` with the case's suffix (OBJ by hand so that NaN/inf survive)."""
    path = path.with_suffix("." + case.fmt)
    path.parent.mkdir(parents=True, exist_ok=True)
    if case.fmt == "obj":
        lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in case.vertices.tolist()]
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in case.faces.tolist()]
        path.write_text("\n".join(lines) + "\n")
    else:
        mesh = trimesh.Trimesh(case.vertices, case.faces, process=False, validate=False)
        mesh.export(path)
    return path


def big_sphere(faces: int) -> trimesh.Trimesh:
    """An icosphere (10 cm) with at least ``faces`` triangles (20 * 4**k: 5.24 M for 5 M).

    (trimesh's uv_sphere returns no faces at all at this size.)"""
    k = int(np.ceil(np.log(faces / 20) / np.log(4)))
    return trimesh.creation.icosphere(k, radius=0.05)
