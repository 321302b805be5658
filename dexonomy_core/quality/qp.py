"""Grasp-quality QP for one grasp (paper §III, METHOD.md §3), solved densely.

    e = min_x ||W x − g||²   s.t.  x ≥ 0,  Σ_{k} x_{i,k} ≤ max_normal  (each contact i),
                                   Σ_{i,k} x_{i,k} ≥ λ

``W`` is the ``6 × 6m`` matrix of primitive wrenches (:mod:`dexonomy_core.quality.wrench`), ``x``
the edge weights (N of normal force each). Lower ``e`` is better; ``g = 0`` gives the metric.

Solvers: ``"daqp"`` (default, any ``g``, ``λ``, cap), ``"wolfe"`` (the batched exact
minimum-norm-point solver on one problem; ``g = 0`` and ``λ ≤ max_normal`` only) and
``"clarabel"`` (an interior-point reference; needs the ``test`` extra).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dexonomy_core.errors import ConfigError
from dexonomy_core.quality.wrench import (
    EDGES_PER_CONTACT,
    check_friction,
    contact_forces,
    primitive_wrenches,
)

SOLVERS = ("daqp", "wolfe", "clarabel")


@dataclass(frozen=True)
class QualityResult:
    """The solved grasp-quality QP of one grasp.

    Attributes:
        error: e, the optimal ``||W x − g||²`` (N² + (N·m / torque_length)²); ``inf`` when
            infeasible (no contacts, or ``λ`` above the sum of the caps).
        x: ``(m, 6)`` float64, optimal edge weights per contact (N of normal force each; edge
            order of :mod:`~dexonomy_core.quality.wrench`).
        force: ``(m, 3)`` float64, contact force applied to the object, N, object frame.
        torsion: ``(m,)`` float64, moment about each inward normal, N·m.
        wrench: ``(6,)`` float64, ``W x`` (force N, torque N·m / torque_length).
        total_normal: total normal force ``Σ x``, N.
        solver: the solver that produced it.
        feasible: whether the constraints can be met at all.
    """

    error: float
    x: np.ndarray
    force: np.ndarray
    torsion: np.ndarray
    wrench: np.ndarray
    total_normal: float
    solver: str
    feasible: bool = True

    def constraint_violation(self, lam: float = 1.0, max_normal: float = 1.0) -> float:
        """Largest violation of ``x ≥ 0``, the per-contact caps and the total-normal bound (N)."""
        if not self.feasible or self.x.size == 0:
            return 0.0
        per_contact = self.x.sum(axis=1)
        return float(
            max(
                0.0,
                -float(self.x.min()),
                float(per_contact.max()) - max_normal,
                lam - float(per_contact.sum()),
            )
        )


def wrench_matrix(
    points: np.ndarray,
    normals: np.ndarray,
    centre: np.ndarray | tuple[float, float, float] = (0.0, 0.0, 0.0),
    mu: tuple[float, float] = (0.2, 0.001),
    torque_length: float = 1.0,
) -> np.ndarray:
    """The QP's ``6 × 6m`` wrench matrix W (columns: contact-major, then edge).

    Args:
        points: ``(m, 3)`` contact points, metres, object frame.
        normals: ``(m, 3)`` inward normals, object frame.
        centre: ``(3,)`` torque reference point, metres, object frame.
        mu: ``(mu_tangential, mu_torsional)``, dimensionless and metres.
        torque_length: metres; torque rows are divided by it.

    Returns:
        ``(6, 6m)`` float64.
    """
    prim = primitive_wrenches(points, normals, centre, mu, torque_length)
    return prim.reshape(-1, 6).T.copy()


def grasp_quality(
    points: np.ndarray,
    normals: np.ndarray,
    centre: np.ndarray | tuple[float, float, float] = (0.0, 0.0, 0.0),
    mu: tuple[float, float] = (0.2, 0.001),
    *,
    g: np.ndarray | None = None,
    lam: float = 1.0,
    max_normal: float = 1.0,
    torque_length: float = 1.0,
    solver: str = "daqp",
) -> QualityResult:
    """Solve the grasp-quality QP of one grasp.

    Args:
        points: ``(m, 3)`` float, contact points, metres, object frame.
        normals: ``(m, 3)`` float, inward (into the object) normals, object frame.
        centre: ``(3,)`` float, torque reference (the object centre), metres, object frame.
        mu: ``(mu_tangential, mu_torsional)``; dimensionless and metres (MuJoCo's convention).
        g: ``(6,)`` float, the wrench the contacts must apply to the object (force N, torque
            N·m, unscaled: it is divided by ``torque_length`` here); default 0 (the metric).
        lam: λ, minimum total normal force, N.
        max_normal: per-contact normal-force cap, N.
        torque_length: metres; torques are divided by it (1.0 = unnormalised, see
            :mod:`~dexonomy_core.quality.wrench`).
        solver: ``"daqp"``, ``"wolfe"`` or ``"clarabel"``.

    Returns:
        A :class:`QualityResult`.

    Raises:
        ConfigError: on malformed input or an unknown solver.
    """
    if solver not in SOLVERS:
        raise ConfigError(f"unknown QP solver {solver!r}", f"use one of {', '.join(SOLVERS)}")
    mu = check_friction(mu)
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    m = p.shape[0]
    target = np.zeros(6) if g is None else np.asarray(g, dtype=np.float64).reshape(6).copy()
    target[3:] /= torque_length
    if not (lam >= 0 and max_normal > 0):
        raise ConfigError(f"lam={lam} / max_normal={max_normal} invalid", "need lam >= 0 and max_normal > 0")
    if m == 0 or lam > m * max_normal:
        return QualityResult(
            error=float("inf"),
            x=np.zeros((m, EDGES_PER_CONTACT)),
            force=np.zeros((m, 3)),
            torsion=np.zeros(m),
            wrench=np.zeros(6),
            total_normal=0.0,
            solver=solver,
            feasible=False,
        )
    w = wrench_matrix(p, n, centre, mu, torque_length)
    if solver == "wolfe":
        if np.any(target != 0) or lam > max_normal:
            raise ConfigError(
                "solver 'wolfe' needs g = 0 and lam <= max_normal",
                "use solver='daqp' for a non-zero g or a total normal force above the cap",
            )
        from dexonomy_core.quality.wolfe import min_norm_point

        sol = min_norm_point(w.T[None])
        x = lam * sol.weights[0]
    elif solver == "daqp":
        x = _solve_daqp(w, target, m, lam, max_normal)
    else:
        x = _solve_clarabel(w, target, m, lam, max_normal)
    x = np.maximum(x, 0.0).reshape(m, EDGES_PER_CONTACT)
    wrench = w @ x.reshape(-1)
    force, torsion = contact_forces(x, n, mu)
    return QualityResult(
        error=float(np.sum((wrench - target) ** 2)),
        x=x,
        force=force,
        torsion=torsion,
        wrench=wrench,
        total_normal=float(x.sum()),
        solver=solver,
    )


def _solve_daqp(w: np.ndarray, target: np.ndarray, m: int, lam: float, max_normal: float) -> np.ndarray:
    """DAQP (dual active set) on the dense problem; its proximal mode handles the singular Hessian."""
    from ctypes import c_int

    import daqp

    nv = w.shape[1]
    hess = 2.0 * (w.T @ w)
    lin = -2.0 * (w.T @ target)
    rows = np.zeros((m + 1, nv))
    for i in range(m):
        rows[i, EDGES_PER_CONTACT * i : EDGES_PER_CONTACT * (i + 1)] = 1.0
    rows[m, :] = 1.0
    big = 1e30
    upper = np.concatenate([np.full(nv, big), np.full(m, max_normal), [big]])
    lower = np.concatenate([np.zeros(nv), np.full(m, -big), [lam]])
    sense = np.zeros(nv + m + 1, dtype=c_int)
    x, _fval, flag, _info = daqp.solve(hess, lin, rows, upper, lower, sense)
    if flag < 0:
        raise ConfigError(f"daqp failed on the grasp QP (exit flag {flag})", "try solver='clarabel'")
    return np.asarray(x, dtype=np.float64)


def _solve_clarabel(w: np.ndarray, target: np.ndarray, m: int, lam: float, max_normal: float) -> np.ndarray:
    """Clarabel (interior point) on the same problem, tight tolerances: the reference solver."""
    try:
        import clarabel
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ConfigError("clarabel is not installed", "pip install 'dexonomy[test]'") from exc
    from scipy import sparse

    nv = w.shape[1]
    hess = sparse.csc_matrix(np.triu(2.0 * (w.T @ w)))
    lin = -2.0 * (w.T @ target)
    per_contact = np.kron(np.eye(m), np.ones((1, EDGES_PER_CONTACT)))
    a = np.vstack([-np.eye(nv), per_contact, -np.ones((1, nv))])
    b = np.concatenate([np.zeros(nv), np.full(m, max_normal), [-lam]])
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = 1e-12
    settings.tol_gap_rel = 1e-12
    settings.tol_feas = 1e-12
    solver = clarabel.DefaultSolver(
        hess, lin, sparse.csc_matrix(a), b, [clarabel.NonnegativeConeT(a.shape[0])], settings
    )
    sol = solver.solve()
    return np.asarray(sol.x, dtype=np.float64)
