"""Seeded fixture factory for the alignment tests: primitive objects of known size and
synthetic 4-fingertip templates that fit them exactly (hand root frame, palm normal +z)."""

from __future__ import annotations

import numpy as np
from dexonomy_plugins.align_warp.arrays import ObjectArrays, TemplateArrays

CENTRE = np.array([0.0, 0.0, 0.08])  # metres, root frame: where the templates hold the object


def normalised(name: str, vertices: np.ndarray, faces: np.ndarray) -> tuple[ObjectArrays, float]:
    """Centre on the AABB and scale to diagonal 2; returns the object and its scale s (metres)."""
    lo, hi = vertices.min(0), vertices.max(0)
    half_diag = 0.5 * float(np.linalg.norm(hi - lo))
    return ObjectArrays(name, (vertices - 0.5 * (lo + hi)) / half_diag, faces), half_diag


def sphere(radius: float = 0.03, subdivisions: int = 4) -> tuple[ObjectArrays, float]:
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    return normalised("sphere", np.asarray(m.vertices), np.asarray(m.faces))


def box(extents: tuple[float, float, float] = (0.06, 0.04, 0.10)) -> tuple[ObjectArrays, float]:
    import trimesh

    m = trimesh.creation.box(extents=extents)
    return normalised("box", np.asarray(m.vertices), np.asarray(m.faces))


def cylinder(radius: float = 0.025, height: float = 0.08, sections: int = 96) -> tuple[ObjectArrays, float]:
    import trimesh

    m = trimesh.creation.cylinder(radius=radius, height=height, sections=sections)
    return normalised("cylinder", np.asarray(m.vertices), np.asarray(m.faces))


def _template(name: str, points: np.ndarray, normals: np.ndarray) -> TemplateArrays:
    """Template with a finger segment behind each contact and a palm segment below."""
    segs = [np.stack([p - 0.012 * n, p - 0.045 * n]) for p, n in zip(points, normals, strict=True)]
    segs.append(np.array([[-0.04, 0.0, 0.0], [0.04, 0.0, 0.0]]))
    return TemplateArrays(name, points, normals, np.array(segs), palm_normal=np.array([0.0, 0.0, 1.0]))


def sphere_template(radius: float = 0.03) -> TemplateArrays:
    """Thumb opposite three fingers on a sphere of ``radius`` centred at CENTRE."""
    u = np.array([[-1.0, 0.1, 0.0], [1.0, 0.45, 0.2], [1.0, 0.0, -0.3], [1.0, -0.45, 0.2]])
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return _template("tip4_sphere", CENTRE + radius * u, -u)


def box_template(extents: tuple[float, float, float] = (0.06, 0.04, 0.10)) -> TemplateArrays:
    """Thumb on the −x face, three fingers on the +x face of a box centred at CENTRE."""
    hx = 0.5 * extents[0]
    pts = CENTRE + np.array([[-hx, 0.0, 0.0], [hx, 0.012, 0.02], [hx, -0.012, 0.02], [hx, 0.0, -0.02]])
    nrm = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    return _template("tip4_box", pts, nrm)


def cylinder_template(radius: float = 0.025) -> TemplateArrays:
    """Four side contacts on a cylinder (axis y in the root frame) centred at CENTRE."""
    ang = np.array([np.pi, -0.6, 0.0, 0.6])
    height = np.array([0.0, 0.015, -0.01, 0.015])
    u = np.stack([np.cos(ang), np.zeros(4), np.sin(ang)], axis=1)
    pts = CENTRE + radius * u + height[:, None] * np.array([0.0, 1.0, 0.0])
    return _template("tip4_cylinder", pts, -u)
