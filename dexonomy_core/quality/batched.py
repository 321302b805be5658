"""Batched grasp-quality QP: many grasps of up to m contacts each, in one call.

Solves, for every grasp b of the batch, the g = 0 metric of :func:`~dexonomy_core.quality.qp.grasp_quality`
exactly (not approximately): the optimum is ``λ² · min ||y||²`` over the convex hull of that
grasp's primitive wrenches, whenever ``λ ≤ max_normal`` (the proof is in
:mod:`dexonomy_core.quality.wolfe`), and Wolfe's active-set method finds it to a certified gap.

Backends:

* ``"numpy"``: vectorised NumPy over the batch (:mod:`~dexonomy_core.quality.wolfe`).
* ``"warp"``: a Warp kernel, one thread per grasp, on ``device="cpu"`` or ``"cuda"``
  (:mod:`~dexonomy_core.quality.wolfe_warp`). Only ``warp`` and ``numpy`` are needed.

* ``"auto"`` (default): Warp when it is installed, else NumPy.

Mixed contact counts: pad every grasp to the same m and pass ``mask`` (False = no contact);
masked contacts take no force, their points and normals may hold anything.

A GPU stage whose contacts already live on the device calls :func:`launch_warp` on Warp arrays
laid out as :func:`warp_inputs` makes them (no host round trip).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dexonomy_core.errors import ConfigError
from dexonomy_core.quality.wrench import (
    EDGES_PER_CONTACT,
    friction_arrays,
    primitive_wrenches,
    unit_normals,
)

BACKENDS = ("auto", "numpy", "warp")
CONVERGED_GAP = 1e-10
"""A stopped grasp whose certified gap (in e units) is below this counts as converged."""


@dataclass(frozen=True)
class BatchQualityResult:
    """The solved metric QP of N grasps.

    Attributes:
        error: ``(N,)`` float64, e per grasp (N² + (N·m / torque_length)²); ``inf`` for a grasp
            without a valid contact.
        x: ``(N, m, 6)`` float64, optimal edge weights (N of normal force each; 0 on masked
            contacts). Each grasp's total is λ.
        gap: ``(N,)`` float64, certified bound on ``error − optimum`` (Frank–Wolfe gap · λ²).
        iterations: ``(N,)`` int, major iterations.
        converged: ``(N,)`` bool, the gap met the tolerance or is below 1e-10 (a stalled
            step at the optimum).
        feasible: ``(N,)`` bool, the grasp has at least one valid contact.
        backend: backend used; ``device`` the Warp device (or ``"cpu"`` for NumPy).
        seconds: wall time of the solve, s (for Warp: kernel + copies, compile excluded once cached).
    """

    error: np.ndarray
    x: np.ndarray
    gap: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray
    feasible: np.ndarray
    backend: str
    device: str
    seconds: float = field(default=0.0)

    def passes(self, threshold: float) -> np.ndarray:
        """``(N,)`` bool: feasible grasps whose e is below ``threshold``."""
        return self.feasible & (self.error < threshold)


def grasp_quality_batched(
    points: np.ndarray,
    normals: np.ndarray,
    centre: np.ndarray | tuple[float, float, float] = (0.0, 0.0, 0.0),
    mu: tuple[float, float] | np.ndarray = (0.2, 0.001),
    *,
    mask: np.ndarray | None = None,
    lam: float = 1.0,
    max_normal: float = 1.0,
    torque_length: float | np.ndarray = 1.0,
    backend: str = "auto",
    device: str = "cpu",
    tol: float = 1e-13,
    max_iterations: int | None = None,
    chunk: int = 16384,
) -> BatchQualityResult:
    """Grasp-quality metric (g = 0) of many grasps at once.

    Args:
        points: ``(N, m, 3)`` float, contact points, metres, object frame of each grasp.
        normals: ``(N, m, 3)`` float, inward normals, object frame.
        centre: ``(N, 3)`` or ``(3,)`` float, torque reference per grasp, metres, object frame.
        mu: ``(2,)`` or ``(N, 2)``: ``(mu_tangential, mu_torsional)``; dimensionless and metres.
        mask: ``(N, m)`` bool, real contacts (default all).
        lam: λ, total normal force, N; must not exceed ``max_normal``.
        max_normal: per-contact normal cap, N (inactive at the optimum when ``lam ≤ max_normal``).
        torque_length: scalar or ``(N,)``, metres; torques are divided by it (e.g. each
            object's scale; see :mod:`~dexonomy_core.quality.wrench`).
        backend: ``"warp"``, ``"numpy"`` or ``"auto"`` (Warp when it imports, else NumPy; on the
            CPU the Warp kernel measured 4–7× the NumPy rate, see ``tools/bench/qp.py``).
        device: Warp device for ``backend="warp"`` (``"cpu"``, ``"cuda"``, ``"cuda:0"`` …).
        tol: relative Frank–Wolfe gap at which a grasp stops.
        max_iterations: cap on major iterations per grasp (default ``10 · 6m + 50``).
        chunk: grasps per NumPy pass (bounds memory: ≈ chunk · m · 300 bytes).

    Returns:
        A :class:`BatchQualityResult`.

    Raises:
        ConfigError: on malformed input, ``lam > max_normal`` or an unknown backend.
    """
    if backend not in BACKENDS:
        raise ConfigError(f"unknown batched QP backend {backend!r}", f"use one of {', '.join(BACKENDS)}")
    if not (0 <= lam <= max_normal):
        raise ConfigError(
            f"lam={lam} exceeds max_normal={max_normal} (or is negative)",
            "the batched solver needs 0 <= lam <= max_normal; use grasp_quality(solver='daqp') otherwise",
        )
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 3 or p.shape[-1] != 3:
        raise ConfigError(f"points have shape {p.shape}", "pass (N, m, 3) arrays (pad and mask mixed counts)")
    n_grasps, m, _ = p.shape
    keep = np.ones((n_grasps, m), dtype=bool) if mask is None else np.asarray(mask, dtype=bool)
    if keep.shape != (n_grasps, m):
        raise ConfigError(
            f"mask has shape {keep.shape}, expected {(n_grasps, m)}", "pass an (N, m) bool array"
        )
    n = unit_normals(normals, keep)
    if n.shape != p.shape:
        raise ConfigError(f"normals {n.shape} do not match points {p.shape}", "pass (N, m, 3) arrays")
    ctr = np.broadcast_to(np.asarray(centre, dtype=np.float64), (n_grasps, 3))
    mu_t, mu_r, length = friction_arrays(mu, torque_length, (n_grasps,))
    mu_b = np.stack([mu_t, mu_r], axis=-1)
    cap = 10 * EDGES_PER_CONTACT * m + 50 if max_iterations is None else int(max_iterations)

    if backend == "auto":
        backend = "warp" if _warp_available() else "numpy"
    if backend == "warp":
        return _solve_warp(p, n, ctr, keep, mu_b, length, lam, device, tol, cap)

    start = time.perf_counter()
    error = np.empty(n_grasps)
    gap = np.empty(n_grasps)
    iterations = np.empty(n_grasps, dtype=np.int64)
    converged = np.empty(n_grasps, dtype=bool)
    x = np.empty((n_grasps, m, EDGES_PER_CONTACT))
    from dexonomy_core.quality.wolfe import min_norm_point

    for lo in range(0, n_grasps, max(1, chunk)):
        hi = min(n_grasps, lo + max(1, chunk))
        prim = primitive_wrenches(p[lo:hi], n[lo:hi], ctr[lo:hi], mu_b[lo:hi], length[lo:hi], keep[lo:hi])
        valid = np.repeat(keep[lo:hi], EDGES_PER_CONTACT, axis=1)
        sol = min_norm_point(
            prim.reshape(hi - lo, m * EDGES_PER_CONTACT, 6), valid, tol=tol, max_iterations=cap
        )
        error[lo:hi] = lam**2 * sol.sq_norm
        gap[lo:hi] = lam**2 * sol.gap
        iterations[lo:hi] = sol.iterations
        converged[lo:hi] = sol.converged | (gap[lo:hi] <= CONVERGED_GAP)
        x[lo:hi] = lam * sol.weights.reshape(hi - lo, m, EDGES_PER_CONTACT)
    feasible: np.ndarray = np.asarray(keep.any(axis=1))
    return BatchQualityResult(
        error=error,
        x=x,
        gap=gap,
        iterations=iterations,
        converged=converged,
        feasible=feasible,
        backend="numpy",
        device="cpu",
        seconds=time.perf_counter() - start,
    )


def _warp_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("warp") is not None


def _solve_warp(
    p: np.ndarray,
    n: np.ndarray,
    ctr: np.ndarray,
    keep: np.ndarray,
    mu: np.ndarray,
    torque_length: np.ndarray,
    lam: float,
    device: str,
    tol: float,
    cap: int,
) -> BatchQualityResult:
    """Run the Warp kernel; inputs are host arrays, outputs come back to the host."""
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    from dexonomy_core.quality import wolfe_warp

    wp.init()
    n_grasps, m, _ = p.shape
    start = time.perf_counter()
    arrays = warp_inputs(p, n, ctr, keep, mu, torque_length, device)
    out = launch_warp(arrays, lam, tol, cap, device, wolfe_warp=wolfe_warp)
    weights = out["weights"].numpy()
    error = out["sq_norm"].numpy() * lam**2
    gap = out["gap"].numpy() * lam**2
    iterations = out["iterations"].numpy().astype(np.int64)
    converged = out["converged"].numpy().astype(bool) | (gap <= CONVERGED_GAP)
    seconds = time.perf_counter() - start
    feasible: np.ndarray = np.asarray(keep.any(axis=1))
    error = np.where(feasible, error, np.inf)
    return BatchQualityResult(
        error=error,
        x=weights.reshape(n_grasps, m, EDGES_PER_CONTACT),
        gap=gap,
        iterations=iterations,
        converged=converged,
        feasible=feasible,
        backend="warp",
        device=str(device),
        seconds=seconds,
    )


def warp_inputs(
    p: np.ndarray,
    n: np.ndarray,
    ctr: np.ndarray,
    keep: np.ndarray,
    mu: np.ndarray,
    torque_length: np.ndarray,
    device: str,
) -> dict[str, Any]:
    """Copy a batch to Warp arrays on ``device``.

    Args:
        p: ``(N, m, 3)`` contact points, metres; ``n``: ``(N, m, 3)`` unit inward normals.
        ctr: ``(N, 3)`` torque reference points, metres.
        keep: ``(N, m)`` bool validity mask.
        mu: ``(N, 2)`` friction pairs; ``torque_length``: ``(N,)`` metres.
        device: Warp device.

    Returns:
        The kernel's input arrays by name (float64 vectors, int32 mask).
    """
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    return {
        "points": wp.array(np.ascontiguousarray(p), dtype=wp.vec3d, device=device),
        "normals": wp.array(np.ascontiguousarray(n), dtype=wp.vec3d, device=device),
        "centre": wp.array(np.ascontiguousarray(ctr), dtype=wp.vec3d, device=device),
        "mask": wp.array(keep.astype(np.int32), dtype=wp.int32, device=device),
        "mu_t": wp.array(np.ascontiguousarray(mu[:, 0]), dtype=wp.float64, device=device),
        "mu_r": wp.array(np.ascontiguousarray(mu[:, 1]), dtype=wp.float64, device=device),
        "inv_length": wp.array(
            1.0 / np.asarray(torque_length, dtype=np.float64), dtype=wp.float64, device=device
        ),
    }


def launch_warp(
    arrays: dict[str, Any],
    lam: float,
    tol: float,
    cap: int,
    device: str,
    *,
    wolfe_warp: Any = None,
) -> dict[str, Any]:
    """Launch the kernel on arrays already on ``device`` (see :func:`warp_inputs`); returns
    Warp arrays ``weights (N, 6m)``, ``sq_norm``, ``gap``, ``iterations``, ``converged``."""
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    if wolfe_warp is None:
        from dexonomy_core.quality import wolfe_warp
    n_grasps, m = arrays["mask"].shape
    out = {
        "weights": wp.zeros((n_grasps, m * EDGES_PER_CONTACT), dtype=wp.float64, device=device),
        "sq_norm": wp.zeros(n_grasps, dtype=wp.float64, device=device),
        "gap": wp.zeros(n_grasps, dtype=wp.float64, device=device),
        "iterations": wp.zeros(n_grasps, dtype=wp.int32, device=device),
        "converged": wp.zeros(n_grasps, dtype=wp.int32, device=device),
    }
    wp.launch(
        wolfe_warp.wolfe_kernel,
        dim=n_grasps,
        inputs=[
            arrays["points"],
            arrays["normals"],
            arrays["centre"],
            arrays["mask"],
            arrays["mu_t"],
            arrays["mu_r"],
            arrays["inv_length"],
            wp.float64(lam),
            wp.float64(tol),
            int(cap),
        ],
        outputs=[out["weights"], out["sq_norm"], out["gap"], out["iterations"], out["converged"]],
        device=device,
    )
    wp.synchronize_device(device)
    return out
