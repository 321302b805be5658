"""Distance and generalised-winding-number queries on a triangle soup (Warp, CPU device).

The soup need not be closed, manifold or single-shelled: the winding number (fast dipole
approximation, Barill et al. 2018, as implemented by Warp) tells inside from outside anyway.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def _warp() -> Any:
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()

    if not getattr(_warp, "_initialised", False):
        wp.config.log_level = getattr(wp, "LOG_ERROR", 40)  # no start-up banner per worker
        wp.init()
        _warp._initialised = True  # type: ignore[attr-defined]
    return wp


class SoupQuery:
    """Closest-point distance and inside/outside test against one triangle soup.

    Args:
        vertices: (N, 3) float, any frame (queries use the same frame and units).
        faces: (M, 3) int.
        device: Warp device (``"cpu"`` everywhere; ``"cuda"`` where present).
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, device: str = "cpu") -> None:
        wp = _warp()
        from dexonomy_core.objects import _warp_kernels

        self._wp = wp
        self._kernels = _warp_kernels
        self.device = device
        self._points = wp.array(
            np.ascontiguousarray(vertices, dtype=np.float32), dtype=wp.vec3, device=device
        )
        self._indices = wp.array(
            np.ascontiguousarray(faces, dtype=np.int32).reshape(-1), dtype=wp.int32, device=device
        )
        self.mesh = wp.Mesh(points=self._points, indices=self._indices, support_winding_number=True)

    def query(
        self, points: np.ndarray, max_dist: float = 1.0e6, chunk: int = 2_000_000
    ) -> tuple[np.ndarray, np.ndarray]:
        """Distance to the soup and winding-number sign for each point.

        Args:
            points: (K, 3) float, the soup's frame.
            max_dist: only triangles closer than this are searched (same units); the sign is
                returned only for points that have one.
            chunk: points per kernel launch (bounds memory).

        Returns:
            ``(dist, sign)``: (K,) float32 each; ``dist`` is -1 where no triangle lies within
            ``max_dist``; ``sign`` is -1 inside (winding number >= 0.5), +1 outside, 0 where
            ``dist`` is -1.
        """
        wp = self._wp
        points = np.ascontiguousarray(points, dtype=np.float32).reshape(-1, 3)
        dist = np.empty(len(points), dtype=np.float32)
        sign = np.empty(len(points), dtype=np.float32)
        for start in range(0, len(points), chunk):
            part = points[start : start + chunk]
            n = len(part)
            p = wp.array(part, dtype=wp.vec3, device=self.device)
            d = wp.empty(n, dtype=float, device=self.device)
            s = wp.empty(n, dtype=float, device=self.device)
            wp.launch(
                self._kernels.closest_and_sign,
                dim=n,
                inputs=[self.mesh.id, p, float(max_dist), d, s],
                device=self.device,
            )
            dist[start : start + n] = d.numpy()
            sign[start : start + n] = s.numpy()
        return dist, sign

    def inside(self, points: np.ndarray) -> np.ndarray:
        """(K,) bool: winding number >= 0.5 at each (K, 3) point."""
        _, sign = self.query(points)
        return sign < 0

    def distance(self, points: np.ndarray) -> np.ndarray:
        """(K,) float32 unsigned distance from each (K, 3) point to the soup."""
        dist, _ = self.query(points)
        return dist


def monte_carlo_volume(
    query: SoupQuery, lo: np.ndarray, hi: np.ndarray, samples: int, seed: int
) -> tuple[float, float]:
    """Volume where the winding number is >= 0.5, by uniform sampling of the box ``[lo, hi]``.

    Args:
        query: the soup.
        lo, hi: (3,) box corners, the soup's frame.
        samples: number of uniform points.
        seed: random seed.

    Returns:
        ``(volume, standard_error)`` in cubed units of the soup.
    """
    rng = np.random.default_rng(seed)
    points = rng.uniform(lo, hi, size=(samples, 3))
    fraction = float(query.inside(points).mean())
    box = float(np.prod(np.asarray(hi) - np.asarray(lo)))
    return fraction * box, box * float(np.sqrt(max(fraction * (1 - fraction), 1e-12) / samples))
