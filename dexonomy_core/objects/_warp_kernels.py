"""Warp kernels for the object remesh (imported lazily: it imports warp).

Warp needs kernels defined in a real module file, at module level.
"""

from __future__ import annotations

import warp as wp

from dexonomy_core.warp_support import import_warp

import_warp()  # quiet unless DEXONOMY_WARP_VERBOSE=1


@wp.kernel
def closest_and_sign(
    mesh_id: wp.uint64,
    points: wp.array(dtype=wp.vec3),  # type: ignore[valid-type]
    max_dist: float,
    out_dist: wp.array(dtype=float),  # type: ignore[valid-type]
    out_sign: wp.array(dtype=float),  # type: ignore[valid-type]
):
    """Unsigned distance to the closest triangle within ``max_dist`` (else -1) and the winding-number
    sign (-1 inside: winding number >= 0.5, +1 outside, 0 when no triangle is within max_dist)."""
    i = wp.tid()
    p = points[i]
    q = wp.mesh_query_point_sign_winding_number(mesh_id, p, max_dist, 2.0, 0.5)
    if q.result:  # type: ignore[attr-defined]
        c = wp.mesh_eval_position(mesh_id, q.face, q.u, q.v)  # type: ignore[attr-defined]
        out_dist[i] = wp.length(c - p)
        out_sign[i] = q.sign  # type: ignore[attr-defined]
    else:
        out_dist[i] = -1.0
        out_sign[i] = 0.0
