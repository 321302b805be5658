"""Adapter from the stage's quality filter to the batched QP of :mod:`dexonomy_core.quality`."""

from __future__ import annotations

import numpy as np


class CoreQuality:
    """Batched grasp-quality metric (g = 0) through ``dexonomy_core.quality.grasp_quality_batched``.

    Args:
        backend: ``"warp"`` (one thread per grasp, on ``device``) or ``"numpy"``.
        device: Warp device for the ``"warp"`` backend.
        torque_length: metres that torques are divided by; None uses each grasp's object scale
            (half diagonal), so the metric is scale-invariant and a torque residual counts like a
            force residual at lever s.

    Called as a :class:`~dexonomy_plugins.align_warp.stage.QualityFn`: points (K, M, 3) metres and
    inward normals (K, M, 3) in the object frame (torques about the object centre, the origin),
    ``n_contacts`` (K,), ``mu`` (tangential, torsional), ``scale`` (K,) metres.
    """

    def __init__(
        self, backend: str = "warp", device: str = "cpu", torque_length: float | None = None
    ) -> None:
        self.backend = backend
        self.device = device
        self.torque_length = torque_length

    def __call__(
        self,
        points: np.ndarray,
        normals: np.ndarray,
        n_contacts: np.ndarray,
        mu: tuple[float, float],
        scale: np.ndarray,
    ) -> np.ndarray:
        from dexonomy_core.quality import grasp_quality_batched

        mask = np.arange(points.shape[1])[None, :] < np.asarray(n_contacts)[:, None]
        length = np.asarray(scale, dtype=np.float64) if self.torque_length is None else self.torque_length
        res = grasp_quality_batched(
            points,
            normals,
            (0.0, 0.0, 0.0),
            mu,
            mask=mask,
            torque_length=length,
            backend=self.backend,
            device=self.device,
        )
        return np.where(res.feasible, res.error, np.inf)
