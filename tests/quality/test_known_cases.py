"""Every solver against the derived answers of dexonomy_core.quality.problems."""

from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core.errors import ConfigError
from dexonomy_core.quality import grasp_quality, grasp_quality_batched
from dexonomy_core.quality.problems import KnownCase, known_cases

CASES = known_cases()
SINGLE = ["daqp", "wolfe", "clarabel"]
BATCHED = ["numpy", "warp"]


def _check(case: KnownCase, error: float) -> None:
    if case.expected is not None:
        assert error == pytest.approx(case.expected, abs=1e-7), case.name
    assert error >= case.lower_bound - 1e-9, case.name
    if case.positive:
        assert error > 1e-6, case.name


@pytest.mark.parametrize("solver", SINGLE)
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_single_solver_known_case(case: KnownCase, solver: str) -> None:
    pr = case.problem
    if solver == "wolfe" and pr.g is not None:
        with pytest.raises(ConfigError):
            grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, g=pr.g, solver=solver)
        return
    res = grasp_quality(
        pr.points, pr.normals, pr.centre, pr.mu, g=pr.g, torque_length=pr.torque_length, solver=solver
    )
    _check(case, res.error)
    assert res.constraint_violation() <= 1e-6
    assert res.x.shape == (pr.m, 6)


@pytest.mark.parametrize("backend", BATCHED)
def test_batched_known_cases(backend: str) -> None:
    metric = [c for c in CASES if c.problem.g is None]
    for case in metric:
        pr = case.problem
        res = grasp_quality_batched(
            pr.points[None],
            pr.normals[None],
            pr.centre,
            pr.mu,
            torque_length=pr.torque_length,
            backend=backend,
        )
        _check(case, float(res.error[0]))
        assert res.converged[0]


def test_twist_uses_the_per_contact_cap() -> None:
    case = next(c for c in CASES if c.name == "antipodal_twist_tau0.05_mur0.01_L1.0")
    pr = case.problem
    res = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, g=pr.g)
    # both contacts at their 1 N cap, all of it on the torsional edge that twists the right way
    np.testing.assert_allclose(res.x.sum(axis=1), [1.0, 1.0], atol=1e-6)
    twist = (res.torsion[:, None] * pr.normals).sum(axis=0)  # N·m about the contact axis
    np.testing.assert_allclose(twist, [2 * pr.mu[1], 0.0, 0.0], atol=1e-6)


def test_antipodal_metric_needs_no_friction_but_twist_needs_torsion() -> None:
    """Under g = 0 an antipodal pair balances itself for any friction; resisting a twist about
    its axis is what torsional friction buys (e shrinks to 0 once 2 mu_r >= tau)."""
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    n = np.array([[-1.0, 0, 0], [1.0, 0, 0]])
    assert grasp_quality(p, n, mu=(0.0, 0.0)).error < 1e-12
    g = np.array([0, 0, 0, 0.01, 0, 0])
    errors = [grasp_quality(p, n, mu=(0.5, mu_r), g=g).error for mu_r in (0.0, 0.002, 0.004, 0.006)]
    assert errors[0] == pytest.approx(1e-4, abs=1e-9)
    assert errors[1] > errors[2] > errors[3]
    assert errors[3] < 1e-9


def test_error_scales_with_lambda_squared_and_torque_length_is_a_unit() -> None:
    case = next(c for c in CASES if c.name == "one_sided_cap")
    pr = case.problem
    base = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu).error
    half = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, lam=0.5).error
    assert half == pytest.approx(0.25 * base, rel=1e-6)
    # scaling the object, the torsional length and the torque length together changes nothing
    k = 3.0
    ref = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, torque_length=0.05).error
    scaled = grasp_quality(
        k * pr.points, pr.normals, k * pr.centre, (pr.mu[0], k * pr.mu[1]), torque_length=k * 0.05
    ).error
    assert scaled == pytest.approx(ref, rel=1e-6)


def test_no_contacts_is_infeasible() -> None:
    res = grasp_quality(np.zeros((0, 3)), np.zeros((0, 3)))
    assert not res.feasible and res.error == float("inf")
    batch = grasp_quality_batched(np.zeros((2, 3, 3)), np.ones((2, 3, 3)), mask=np.zeros((2, 3), bool))
    assert not batch.feasible.any() and np.all(np.isinf(batch.error))
    assert np.all(batch.x == 0)
