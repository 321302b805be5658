"""The evaluation metrics of the paper, defined once (docs/protocol.md "Metrics").

Rates are fractions in [0, 1]; lengths are millimetres in the outputs (inputs in metres, as
everywhere else in the framework). Contact metrics are computed per grasp and aggregated over
*successful* grasps by the callers (``summarise_contact_metrics``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

CONTACT_DISTANCE_M = 0.002
"""A hand link "touches" the object when its signed distance is below 2 mm."""


def grasp_success_rate(successes: int, attempts: int) -> float:
    """GSR: successes / attempts, one attempt = one candidate handed on by the alignment stage.

    Returns 0.0 when there were no attempts.
    """
    return successes / attempts if attempts else 0.0


def grasp_success_rate_per_request(
    successes: int, object_scales: int, attempts_per_object_scale: int
) -> float:
    """GSR per request: successes / (object-scales x attempts asked for)."""
    requested = object_scales * attempts_per_object_scale
    return successes / requested if requested else 0.0


def object_success_rate(success_by_object: dict[str, bool] | Iterable[tuple[str, bool]]) -> float:
    """OSR: objects with at least one success / objects tried; one object = one (mesh, scale).

    Args:
        success_by_object: ``(object_key, success)`` pairs for every attempt (keys repeat), or
            a mapping object_key -> any success.
    """
    items = success_by_object.items() if isinstance(success_by_object, dict) else success_by_object
    tried: dict[str, bool] = {}
    for key, ok in items:
        tried[key] = tried.get(key, False) or bool(ok)
    return sum(tried.values()) / len(tried) if tried else 0.0


def contact_link_number(link_distances_m: Sequence[float] | np.ndarray) -> int:
    """CLN: the number of hand links within 2 mm of the object (signed distance < 2 mm)."""
    d = np.asarray(link_distances_m, dtype=float)
    return int(np.count_nonzero(d < CONTACT_DISTANCE_M))


def contact_distance_consistency_mm(finger_min_distances_m: Sequence[float] | np.ndarray) -> float:
    """CDC (mm): max − min over fingers of each finger's minimum signed distance to the object.

    Args:
        finger_min_distances_m: (F,) for every finger, the minimum signed distance (metres) of
            its links to the object (negative = penetration).
    """
    d = np.asarray(finger_min_distances_m, dtype=float)
    if d.size == 0:
        return 0.0
    return float((d.max() - d.min()) * 1000.0)


def penetration_depth_mm(link_distances_m: Sequence[float] | np.ndarray) -> float:
    """PD (mm): the maximum hand–object penetration depth, 0 when nothing penetrates."""
    d = np.asarray(link_distances_m, dtype=float)
    return float(max(0.0, -d.min()) * 1000.0) if d.size else 0.0


def self_penetration_depth_mm(pair_distances_m: Sequence[float] | np.ndarray) -> float:
    """SPD (mm): the maximum penetration between two different hand links, 0 when none."""
    return penetration_depth_mm(pair_distances_m)


def diversity(features: np.ndarray) -> float:
    """D: first PCA eigenvalue / sum of eigenvalues of the grasp features (lower = more diverse).

    Args:
        features: (N, k) per successful grasp ``[root translation in the object frame (3),
            root rotation as axis-angle (3), joint angles (n)]`` — see ``diversity_features``.

    Returns:
        The ratio in (0, 1]; NaN for fewer than two grasps.
    """
    x = np.asarray(features, dtype=float)
    if x.ndim != 2 or x.shape[0] < 2:
        return float("nan")
    eig = np.linalg.eigvalsh(np.cov(x, rowvar=False))
    total = float(eig.sum())
    return float(eig.max() / total) if total > 0 else float("nan")


def diversity_features(
    root_pos_obj: np.ndarray, root_quat_wxyz_obj: np.ndarray, joints: np.ndarray
) -> np.ndarray:
    """Stack the features of :func:`diversity`.

    Args:
        root_pos_obj: (N, 3) hand-root position in the object frame, metres.
        root_quat_wxyz_obj: (N, 4) hand-root orientation in the object frame, w,x,y,z.
        joints: (N, n) joint angles, radians.
    """
    q = np.asarray(root_quat_wxyz_obj, dtype=float)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    q = np.where(q[:, :1] < 0, -q, q)  # w >= 0: one representative per rotation
    angle = 2.0 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), q[:, 0])
    s = np.sin(angle / 2.0)
    axis = np.divide(q[:, 1:], s[:, None], out=np.zeros_like(q[:, 1:]), where=s[:, None] > 1e-12)
    return np.concatenate(
        [np.asarray(root_pos_obj, float), axis * angle[:, None], np.asarray(joints, float)], axis=1
    )


@dataclass(frozen=True)
class ContactMetricsSummary:
    """Contact metrics aggregated over successful grasps (docs/protocol.md: PD/SPD max and mean,
    CDC median and mean, CLN mean)."""

    count: int
    cln_mean: float
    cdc_median_mm: float
    cdc_mean_mm: float
    pd_max_mm: float
    pd_mean_mm: float
    spd_max_mm: float
    spd_mean_mm: float


def summarise_contact_metrics(
    cln: Sequence[float], cdc_mm: Sequence[float], pd_mm: Sequence[float], spd_mm: Sequence[float]
) -> ContactMetricsSummary:
    """Aggregate per-grasp metrics of the successful grasps; NaN where there are none."""
    n = len(cln)

    def agg(values: Sequence[float], fn) -> float:
        return float(fn(np.asarray(values, float))) if len(values) else float("nan")

    return ContactMetricsSummary(
        count=n,
        cln_mean=agg(cln, np.mean),
        cdc_median_mm=agg(cdc_mm, np.median),
        cdc_mean_mm=agg(cdc_mm, np.mean),
        pd_max_mm=agg(pd_mm, np.max),
        pd_mean_mm=agg(pd_mm, np.mean),
        spd_max_mm=agg(spd_mm, np.max),
        spd_mean_mm=agg(spd_mm, np.mean),
    )
