"""Primitive objects and synthetic 4-fingertip templates (numpy only).

A seeded fixture factory for the stage's tests and benchmarks, and a small conformance set any
aligner can be checked against: each template was built from a grasp of its primitive at a known
pose (object centre at :data:`CENTRE`, hand root frame, palm normal +z), so a perfect alignment
exists and its pose is known. Meshes come back normalised (AABB centred at 0, diagonal 2) with the
scale s (metres, half the diagonal) that restores their size.
"""

from __future__ import annotations

import numpy as np
from dexonomy_plugins.align_warp.arrays import ObjectArrays, TemplateArrays

CENTRE = np.array([0.0, 0.0, 0.08])
"""Metres, root frame: where the synthetic templates hold their object's centre."""

BOX_EXTENTS = (0.06, 0.04, 0.10)
SPHERE_RADIUS = 0.03
CYLINDER_RADIUS, CYLINDER_HEIGHT = 0.025, 0.08


def normalised(name: str, vertices: np.ndarray, faces: np.ndarray) -> tuple[ObjectArrays, float]:
    """Centre on the AABB and scale to diagonal 2; returns the object and its scale s (metres)."""
    vertices = np.asarray(vertices, dtype=np.float64)
    lo, hi = vertices.min(0), vertices.max(0)
    half_diag = 0.5 * float(np.linalg.norm(hi - lo))
    return ObjectArrays(name, (vertices - 0.5 * (lo + hi)) / half_diag, np.asarray(faces)), half_diag


def icosphere_mesh(radius: float, subdivisions: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """(V, 3) vertices (metres) and (F, 3) outward faces of a subdivided icosahedron."""
    t = (1.0 + 5**0.5) / 2.0
    v = np.array(
        [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
        dtype=np.float64,
    )  # fmt: skip
    f = np.array(
        [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
         [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
         [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]],
    )  # fmt: skip
    verts = list(v / np.linalg.norm(v, axis=1, keepdims=True))

    def mid(a: int, b: int, cache: dict[tuple[int, int], int]) -> int:
        key = (min(a, b), max(a, b))
        if key not in cache:
            p = verts[a] + verts[b]
            verts.append(p / np.linalg.norm(p))
            cache[key] = len(verts) - 1
        return cache[key]

    for _ in range(subdivisions):
        cache: dict[tuple[int, int], int] = {}
        new = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b, cache), mid(b, c, cache), mid(c, a, cache)
            new += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        f = np.array(new)
    return radius * np.array(verts), f


def box_mesh(extents: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(8, 3) vertices (metres) and (12, 3) outward faces of an axis-aligned box."""
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=np.float64)
    faces = np.array(
        [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
         [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]],
    )  # fmt: skip
    return 0.5 * corners * np.asarray(extents), faces


def cylinder_mesh(radius: float, height: float, sections: int = 96) -> tuple[np.ndarray, np.ndarray]:
    """Closed cylinder along z: vertices (metres) and outward faces."""
    a = 2 * np.pi * np.arange(sections) / sections
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)
    bottom = np.column_stack([ring, np.full(sections, -height / 2)])
    top = np.column_stack([ring, np.full(sections, height / 2)])
    verts = np.vstack([bottom, top, [[0, 0, -height / 2], [0, 0, height / 2]]])
    i = np.arange(sections)
    j = (i + 1) % sections
    cb, ct = 2 * sections, 2 * sections + 1
    side = np.vstack([np.stack([i, j, j + sections], 1), np.stack([i, j + sections, i + sections], 1)])
    caps = np.vstack(
        [
            np.stack([np.full(sections, cb), j, i], 1),
            np.stack([np.full(sections, ct), i + sections, j + sections], 1),
        ]
    )
    return verts, np.vstack([side, caps])


def sphere(radius: float = SPHERE_RADIUS, subdivisions: int = 4) -> tuple[ObjectArrays, float]:
    return normalised("sphere", *icosphere_mesh(radius, subdivisions))


def box(extents: tuple[float, float, float] = BOX_EXTENTS) -> tuple[ObjectArrays, float]:
    return normalised("box", *box_mesh(extents))


def cylinder(radius: float = CYLINDER_RADIUS, height: float = CYLINDER_HEIGHT) -> tuple[ObjectArrays, float]:
    return normalised("cylinder", *cylinder_mesh(radius, height))


def _template(name: str, points: np.ndarray, normals: np.ndarray) -> TemplateArrays:
    """A finger segment behind each contact (1.2–4.5 cm back) and a palm segment x ∈ ±4 cm at z = 0."""
    segs = [np.stack([p - 0.012 * n, p - 0.045 * n]) for p, n in zip(points, normals, strict=True)]
    segs.append(np.array([[-0.04, 0.0, 0.0], [0.04, 0.0, 0.0]]))
    return TemplateArrays(name, points, normals, np.array(segs), palm_normal=np.array([0.0, 0.0, 1.0]))


def sphere_template(radius: float = SPHERE_RADIUS) -> TemplateArrays:
    """Thumb opposite three fingers on a sphere of ``radius`` centred at CENTRE."""
    u = np.array([[-1.0, 0.1, 0.0], [1.0, 0.45, 0.2], [1.0, 0.0, -0.3], [1.0, -0.45, 0.2]])
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return _template("tip4_sphere", CENTRE + radius * u, -u)


def box_template(extents: tuple[float, float, float] = BOX_EXTENTS) -> TemplateArrays:
    """Thumb on the −x face, three fingers on the +x face of a box centred at CENTRE."""
    hx = 0.5 * extents[0]
    pts = CENTRE + np.array([[-hx, 0.0, 0.0], [hx, 0.012, 0.02], [hx, -0.012, 0.02], [hx, 0.0, -0.02]])
    nrm = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    return _template("tip4_box", pts, nrm)


def cylinder_template(radius: float = CYLINDER_RADIUS) -> TemplateArrays:
    """Four side contacts on a cylinder (axis along root y) centred at CENTRE."""
    ang = np.array([np.pi, -0.6, 0.0, 0.6])
    height = np.array([0.0, 0.015, -0.01, 0.015])
    u = np.stack([np.cos(ang), np.zeros(4), np.sin(ang)], axis=1)
    pts = CENTRE + radius * u + height[:, None] * np.array([0.0, 1.0, 0.0])
    return _template("tip4_cylinder", pts, -u)
