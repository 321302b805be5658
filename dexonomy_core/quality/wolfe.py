"""Minimum-norm point of a convex hull, batched (Wolfe's algorithm), in vectorised NumPy.

Why this solves the grasp QP exactly: with g = 0 the objective ``||W x||²`` is homogeneous of
degree 2, so any feasible ``x`` with total normal force ``t > λ`` is beaten by ``x λ / t`` (still
feasible, since scaling down keeps ``x ≥ 0`` and every per-contact sum ≤ its cap). Hence an
optimum has total normal force exactly ``λ``; at that level every per-contact cap ``≤ 1`` holds
automatically whenever ``λ ≤ 1``, and the QP is ``λ² · min ||y||²`` over ``y`` in the convex hull
of the primitive wrenches (the columns of W). That is the classic minimum-norm-point problem,
solved here by Wolfe's active-set method (P. Wolfe, "Finding the nearest point in a polytope",
Math. Programming 11, 1976): at most ``D + 1`` hull points are active, each step solves a tiny
``(D+2) × (D+2)`` system, and termination is certified by the Frank–Wolfe gap:
``||y||² − e* ≤ 2 (||y||² − min_j y·p_j)``.

Every problem of the batch runs the same steps on fixed-size arrays (active slots ``D + 1``,
masks for free slots and finished problems), so N problems cost a few dozen NumPy calls per
iteration, not N Python loops.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class HullSolution:
    """Result of :func:`min_norm_point` for a batch.

    Attributes:
        weights: ``(N, K)`` float64, convex weights of the hull points (sum 1 where feasible,
            0 elsewhere).
        point: ``(N, D)`` float64, the nearest hull point to the origin ``Σ_k weights_k p_k``.
        sq_norm: ``(N,)`` float64, ``||point||²`` (``inf`` where no point is valid).
        gap: ``(N,)`` float64, certified upper bound on ``sq_norm − optimum`` (``inf`` when
            infeasible).
        iterations: ``(N,)`` int, major iterations (points added).
        converged: ``(N,)`` bool, the gap met the tolerance.
    """

    weights: np.ndarray
    point: np.ndarray
    sq_norm: np.ndarray
    gap: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray


def min_norm_point(
    points: np.ndarray,
    valid: np.ndarray | None = None,
    *,
    tol: float = 1e-13,
    max_iterations: int | None = None,
) -> HullSolution:
    """Nearest point to the origin in the convex hull of each problem's points.

    Args:
        points: ``(N, K, D)`` float, K candidate points per problem (any units).
        valid: ``(N, K)`` bool, which points take part (default all).
        tol: stop when ``||y||² − min_j y·p_j ≤ tol · max_j ||p_j||²`` (relative Frank–Wolfe gap).
        max_iterations: cap on major iterations (default ``10 K + 50``).

    Returns:
        A :class:`HullSolution`; problems with no valid point have ``sq_norm = inf``.
    """
    p_all = np.ascontiguousarray(points, dtype=np.float64)
    n_prob, n_pts, dim = p_all.shape
    ok = np.ones((n_prob, n_pts), dtype=bool) if valid is None else np.asarray(valid, dtype=bool)
    slots = dim + 1
    cap = 10 * n_pts + 50 if max_iterations is None else int(max_iterations)

    sq = np.einsum("nkd,nkd->nk", p_all, p_all)
    sq_masked = np.where(ok, sq, np.inf)
    feasible: np.ndarray = np.asarray(ok.any(axis=1))
    scale = np.where(feasible, np.max(np.where(ok, sq, 0.0), axis=1), 1.0)
    scale = np.maximum(scale, 1e-300)
    ridge = 1e-14 * scale

    idx = np.zeros((n_prob, slots), dtype=np.int64)
    on = np.zeros((n_prob, slots), dtype=bool)
    lam = np.zeros((n_prob, slots), dtype=np.float64)
    idx[:, 0] = np.argmin(sq_masked, axis=1)
    on[:, 0] = feasible
    lam[:, 0] = feasible.astype(np.float64)
    rows_all = np.arange(n_prob)
    y = p_all[rows_all, idx[:, 0]] * feasible[:, None]

    gap = np.full(n_prob, np.inf)
    iterations = np.zeros(n_prob, dtype=np.int64)
    converged = np.zeros(n_prob, dtype=bool)
    running = feasible.copy()

    for _ in range(cap + 1):
        rows = np.flatnonzero(running)
        if rows.size == 0:
            break
        p_rows = p_all[rows]
        y_rows = y[rows]
        dots = np.einsum("nkd,nd->nk", p_rows, y_rows)
        dots = np.where(ok[rows], dots, np.inf)
        j = np.argmin(dots, axis=1)
        yy = np.einsum("nd,nd->n", y_rows, y_rows)
        fw = yy - dots[np.arange(rows.size), j]
        gap[rows] = 2.0 * np.maximum(fw, 0.0)
        done = fw <= tol * scale[rows]
        in_set = np.any((idx[rows] == j[:, None]) & on[rows], axis=1)
        full = on[rows].all(axis=1)
        stop = done | in_set | full
        converged[rows[done]] = True
        running[rows[stop]] = False
        keep = ~stop
        rows, j, yy_old = rows[keep], j[keep], yy[keep]
        if rows.size == 0:
            break
        iterations[rows] += 1
        free = np.argmin(on[rows], axis=1)
        idx[rows, free] = j
        on[rows, free] = True
        lam[rows, free] = 0.0
        _minor_cycles(p_all, idx, on, lam, rows, ridge)
        y[rows] = np.einsum("nsd,ns->nd", p_all[rows[:, None], idx[rows]], lam[rows])
        yy_new = np.einsum("nd,nd->n", y[rows], y[rows])
        stalled = yy_new >= yy_old - 1e-15 * scale[rows]
        running[rows[stalled]] = False

    weights = np.zeros((n_prob, n_pts), dtype=np.float64)
    np.add.at(weights, (np.repeat(rows_all, slots), idx.reshape(-1)), (lam * on).reshape(-1))
    y = np.einsum("nkd,nk->nd", p_all, weights)
    sq_norm = np.where(feasible, np.einsum("nd,nd->n", y, y), np.inf)
    return HullSolution(weights, y, sq_norm, gap, iterations, converged)


def _minor_cycles(
    p_all: np.ndarray,
    idx: np.ndarray,
    on: np.ndarray,
    lam: np.ndarray,
    rows: np.ndarray,
    ridge: np.ndarray,
) -> None:
    """Wolfe's minor cycles for ``rows`` (in place): move to the affine minimiser of the active
    set, or as far toward it as convexity allows, dropping the points whose weight reaches 0."""
    slots = idx.shape[1]
    pending = rows
    for _ in range(slots + 1):
        if pending.size == 0:
            return
        alpha = _affine_minimiser(p_all, idx, on, pending, ridge)
        act = on[pending]
        inside = np.all(np.where(act, alpha > 1e-13, True), axis=1)
        acc = pending[inside]
        lam[acc] = np.where(on[acc], alpha[inside], 0.0)
        rej = pending[~inside]
        if rej.size == 0:
            return
        a = alpha[~inside]
        lam_r = lam[rej]
        act = on[rej]
        neg = act & (a <= 1e-13)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(neg, lam_r / np.maximum(lam_r - a, 1e-300), np.inf)
        k_min = np.argmin(ratio, axis=1)
        theta = np.clip(ratio[np.arange(rej.size), k_min], 0.0, 1.0)
        lam_r = lam_r + theta[:, None] * (a - lam_r)
        drop = act & (lam_r <= 1e-15)
        drop[np.arange(rej.size), k_min] = True
        act = act & ~drop
        lam_r = np.where(act, np.maximum(lam_r, 0.0), 0.0)
        lam_r /= np.maximum(lam_r.sum(axis=1, keepdims=True), 1e-300)
        on[rej] = act
        lam[rej] = lam_r
        pending = rej
    # Out of cycles (numerically degenerate): keep the last convex weights.


def _affine_minimiser(
    p_all: np.ndarray, idx: np.ndarray, on: np.ndarray, rows: np.ndarray, ridge: np.ndarray
) -> np.ndarray:
    """Affine weights (sum 1) minimising ``||Σ α_k p_k||²`` over each row's active slots;
    inactive slots get 0. Solves the bordered KKT system ``[[G, 1], [1ᵀ, 0]]``."""
    slots = idx.shape[1]
    act = on[rows]
    p_s = p_all[rows[:, None], idx[rows]] * act[..., None]
    gram = np.einsum("nsd,ntd->nst", p_s, p_s)
    kkt = np.zeros((rows.size, slots + 1, slots + 1))
    diag = np.where(act, ridge[rows, None], 1.0)
    kkt[:, :slots, :slots] = gram + diag[:, :, None] * np.eye(slots)
    kkt[:, :slots, slots] = act
    kkt[:, slots, :slots] = act
    rhs = np.zeros((rows.size, slots + 1, 1))
    rhs[:, slots, 0] = 1.0
    sol = np.linalg.solve(kkt, rhs)[:, :slots, 0]
    return np.where(act, sol, 0.0)
