"""Conformance: 1000 random problems of 2–20 contacts against Clarabel and DAQP.

Optimal objective within 1e-5 absolute and constraint violation at most 1e-6, for the dense
solver and for both batched backends.
"""

from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core.quality import grasp_quality, grasp_quality_batched, wrench_matrix
from dexonomy_core.quality.problems import Problem, pad, random_problems

COUNT = 1000
OBJ_TOL = 1e-5
VIOLATION_TOL = 1e-6


@pytest.fixture(scope="module")
def problems() -> list[Problem]:
    return random_problems(COUNT, 2, 20, seed=2025)


@pytest.fixture(scope="module")
def reference(problems: list[Problem]) -> dict[str, np.ndarray]:
    out = {}
    for solver in ("clarabel", "daqp"):
        out[solver] = np.array(
            [
                grasp_quality(
                    pr.points, pr.normals, pr.centre, pr.mu, torque_length=pr.torque_length, solver=solver
                ).error
                for pr in problems
            ]
        )
    return out


def test_the_suite_is_not_trivial(reference: dict[str, np.ndarray]) -> None:
    e = reference["clarabel"]
    assert 0.1 < np.mean(e < 1e-8) < 0.9  # both force-closure-like and failing grasps
    assert np.mean(e > 1e-3) > 0.1


def test_daqp_agrees_with_clarabel(problems: list[Problem], reference: dict[str, np.ndarray]) -> None:
    assert np.max(np.abs(reference["daqp"] - reference["clarabel"])) <= OBJ_TOL
    for pr in problems[:200]:
        res = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, torque_length=pr.torque_length)
        assert res.constraint_violation() <= VIOLATION_TOL


@pytest.mark.parametrize("backend", ["numpy", "warp"])
def test_batched_conforms(backend: str, problems: list[Problem], reference: dict[str, np.ndarray]) -> None:
    batch = pad(problems, m=20)
    res = grasp_quality_batched(
        batch["points"],
        batch["normals"],
        batch["centre"],
        batch["mu"],
        mask=batch["mask"],
        torque_length=batch["torque_length"],
        backend=backend,
    )
    for name, ref in reference.items():
        worst = np.max(np.abs(res.error - ref))
        assert worst <= OBJ_TOL, f"{backend} vs {name}: {worst:.3g}"
    # the returned forces are feasible and attain the reported objective
    x = res.x
    assert np.all(x[~batch["mask"]] == 0)
    violation = np.maximum.reduce(
        [
            np.maximum(-x.min(axis=(1, 2)), 0),
            np.maximum(x.sum(axis=2).max(axis=1) - 1.0, 0),
            np.maximum(1.0 - x.sum(axis=(1, 2)), 0),
        ]
    )
    assert violation.max() <= VIOLATION_TOL
    for b, pr in enumerate(problems):
        w = wrench_matrix(pr.points, pr.normals, pr.centre, pr.mu, pr.torque_length)
        wrench = w @ x[b, : pr.m].reshape(-1)
        assert float(wrench @ wrench) == pytest.approx(res.error[b], abs=1e-9)
    assert res.converged.all()
    assert np.all(res.gap <= 1e-9)
