"""Farthest-point de-duplication of object transforms (paper appendix, numpy)."""

from __future__ import annotations

import numpy as np

from dexonomy_core.so3 import quat_angle


def transform_distance(
    quat: np.ndarray,
    pos: np.ndarray,
    scale: np.ndarray,
    j: int,
    w_rot: float,
    w_trans: float,
    w_scale: float,
) -> np.ndarray:
    """Weighted distance from every transform to transform ``j``.

    Args:
        quat: (K, 4) unit w,x,y,z. pos: (K, 3) metres. scale: (K,) metres.
        j: index of the reference transform.
        w_rot: per radian of rotation angle; w_trans: per metre; w_scale: per metre of scale.

    Returns:
        (K,) float64: ``w_rot·angle + w_trans·||Δt|| + w_scale·|Δs|``.
    """
    return (
        w_rot * quat_angle(quat, quat[j])
        + w_trans * np.linalg.norm(pos - pos[j], axis=1)
        + w_scale * np.abs(scale - scale[j])
    )


def farthest_point_select(
    quat: np.ndarray,
    pos: np.ndarray,
    scale: np.ndarray,
    order: np.ndarray,
    *,
    max_count: int | None,
    min_distance: float,
    w_rot: float,
    w_trans: float,
    w_scale: float,
) -> np.ndarray:
    """Pick spread-out transforms: start at ``order[0]`` (e.g. the lowest energy), then
    repeatedly add the transform farthest from all picked ones, until ``max_count`` are picked
    or the farthest is closer than ``min_distance``.

    Args:
        quat, pos, scale: (K, 4), (K, 3), (K,) as in :func:`transform_distance`.
        order: (K,) permutation; ``order[0]`` is picked first, ties broken by this order.
        max_count: most picks (None: no limit).
        min_distance: stop threshold on the weighted distance.

    Returns:
        (k,) int indices into the inputs, in pick order.
    """
    k = len(quat)
    if k == 0:
        return np.zeros(0, dtype=np.int64)
    quat, pos, scale = quat[order], pos[order], scale[order]
    picked = [0]
    mind = transform_distance(quat, pos, scale, 0, w_rot, w_trans, w_scale)
    limit = k if max_count is None else min(max_count, k)
    while len(picked) < limit:
        j = int(np.argmax(mind))  # first maximum: ties follow ``order``
        if not mind[j] >= min_distance or mind[j] == 0.0:
            break
        picked.append(j)
        mind = np.minimum(mind, transform_distance(quat, pos, scale, j, w_rot, w_trans, w_scale))
    return order[np.asarray(picked, dtype=np.int64)]
