"""Geometry shared by the template-library tests."""

from __future__ import annotations

import numpy as np


def aim_point(points: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """The point closest to every contact's normal line (regularised towards the contacts'
    centroid along directions no normal constrains, e.g. a cylinder's axis)."""
    A = 1e-6 * np.eye(3)
    b = 1e-6 * points.mean(axis=0)
    for p, n in zip(points, normals, strict=True):
        P = np.eye(3) - np.outer(n, n)
        A += P
        b += P @ p
    return np.linalg.solve(A, b)
