"""Convex decomposition of the query surface with CoACD (pip ``coacd``).

CoACD runs on the query surface (already a closed 2-manifold, so its own manifold pre-processing
is switched off). Each returned piece is replaced by the convex hull of its vertices (CoACD's
pieces are hulls already; this makes them exactly convex, as MuJoCo will treat them).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from dexonomy_core.errors import ObjectError

if TYPE_CHECKING:
    from dexonomy_core.objects.prepare import PrepareParams


def convex_decomposition(
    vertices: np.ndarray, faces: np.ndarray, params: PrepareParams
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Split a closed surface into convex pieces.

    Args:
        vertices: (N, 3) float64, normalised frame.
        faces: (M, 3) int64, a closed 2-manifold.
        params: ``coacd_*`` fields and ``seed``.

    Returns:
        A list of ``(vertices (K, 3) float64, faces (L, 3) int64)`` convex hulls, normalised
        frame, largest volume first.

    Raises:
        ObjectError: CoACD returned nothing usable.
    """
    import coacd
    import trimesh

    coacd.set_log_level("error")
    mesh = coacd.Mesh(np.ascontiguousarray(vertices, np.float64), np.ascontiguousarray(faces, np.int32))
    parts = coacd.run_coacd(
        mesh,
        threshold=params.coacd_threshold,
        max_convex_hull=params.coacd_max_hulls,
        preprocess_mode="off",
        resolution=params.coacd_resolution,
        mcts_nodes=params.coacd_mcts_nodes,
        mcts_iterations=params.coacd_mcts_iterations,
        mcts_max_depth=params.coacd_mcts_max_depth,
        merge=True,
        decimate=True,
        max_ch_vertex=params.coacd_max_hull_vertices,
        seed=params.seed,
    )
    pieces: list[tuple[np.ndarray, np.ndarray, float]] = []
    for part_vertices, _part_faces in parts:
        pts = np.asarray(part_vertices, dtype=np.float64)
        if len(pts) < 4:
            continue
        try:
            hull = trimesh.convex.convex_hull(pts, qhull_options="QbB Pp Qt")
        except Exception:
            continue
        if hull.volume <= 1e-9:
            continue
        pieces.append((np.asarray(hull.vertices), np.asarray(hull.faces, dtype=np.int64), float(hull.volume)))
    if not pieces:
        raise ObjectError(
            "CoACD returned no convex piece with volume", "check the query surface (mesh/simplified.obj)"
        )
    pieces.sort(key=lambda p: -p[2])
    return [(v, f) for v, f, _ in pieces]
