"""Geometry and naming checks shared by the template-library tests."""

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


def assert_named_by_their_types(templates, names) -> None:  # type: ignore[no-untyped-def]
    """Each template is its type's main one, named by the type's slug, or a variant
    ``<slug>_<what>``; and every type that has templates has its main one among ``names``."""
    from dexonomy_core.taxonomy import resolve_grasp_type

    for t in templates:
        slug = resolve_grasp_type(t.grasp_type).slug
        assert t.name == slug or t.name.startswith(slug + "_"), t.name
    assert {t.grasp_type for t in templates} <= set(names)
