"""Rigid poses as ``(..., 7)`` arrays: position (metres) then unit quaternion w, x, y, z.

Small, vectorised NumPy helpers so that records can move between frames without a heavy
dependency. Naming: ``T_a_b`` is the pose of frame ``b`` expressed in frame ``a``; composing
``T_a_b`` with ``T_b_c`` gives ``T_a_c``.
"""

from __future__ import annotations

import numpy as np

IDENTITY_POSE = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
"""(7,) float64: the identity pose (origin, quaternion w=1)."""


def quat_multiply(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Hamilton product ``q1 ⊗ q2`` of ``(..., 4)`` w,x,y,z quaternions."""
    w1, x1, y1, z1 = np.moveaxis(np.asarray(q1, dtype=np.float64), -1, 0)
    w2, x2, y2, z2 = np.moveaxis(np.asarray(q2, dtype=np.float64), -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    """Conjugate (the inverse of a unit quaternion), ``(..., 4)`` w,x,y,z."""
    q = np.asarray(q, dtype=np.float64)
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors by ``(..., 4)`` unit quaternions (w,x,y,z)."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    w = q[..., :1]
    u = q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def normalise_quat(q: np.ndarray) -> np.ndarray:
    """Unit quaternions with w >= 0 (one of the two signs of each rotation), ``(..., 4)``."""
    q = np.asarray(q, dtype=np.float64)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)


def pose_multiply(T_a_b: np.ndarray, T_b_c: np.ndarray) -> np.ndarray:
    """Compose ``(..., 7)`` poses: ``T_a_c = T_a_b · T_b_c``."""
    T_a_b = np.asarray(T_a_b, dtype=np.float64)
    T_b_c = np.asarray(T_b_c, dtype=np.float64)
    p = T_a_b[..., :3] + quat_rotate(T_a_b[..., 3:], T_b_c[..., :3])
    q = quat_multiply(T_a_b[..., 3:], T_b_c[..., 3:])
    return np.concatenate([p, q], axis=-1)


def pose_inverse(T_a_b: np.ndarray) -> np.ndarray:
    """Invert ``(..., 7)`` poses: ``T_b_a``."""
    T_a_b = np.asarray(T_a_b, dtype=np.float64)
    q_inv = quat_conjugate(T_a_b[..., 3:])
    p = -quat_rotate(q_inv, T_a_b[..., :3])
    return np.concatenate([p, q_inv], axis=-1)


def transform_points(T_a_b: np.ndarray, p_b: np.ndarray) -> np.ndarray:
    """Points ``(..., 3)`` given in frame b, expressed in frame a."""
    T_a_b = np.asarray(T_a_b, dtype=np.float64)
    return T_a_b[..., :3] + quat_rotate(T_a_b[..., 3:], p_b)


def quat_angle(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Rotation angle (radians, in [0, π]) between ``(..., 4)`` unit quaternions."""
    dot = np.abs(np.sum(np.asarray(q1, dtype=np.float64) * np.asarray(q2, dtype=np.float64), axis=-1))
    return 2.0 * np.arccos(np.clip(dot, 0.0, 1.0))


def qpos_in_object_frame(T_world_obj: np.ndarray, qpos: np.ndarray) -> np.ndarray:
    """A hand configuration ``(..., 7 + n)`` (root pose in the world, then the n joints) with
    its root pose re-expressed in the object's frame: the same grasp with the object at the
    origin in its own orientation (:data:`IDENTITY_POSE`)."""
    qpos = np.asarray(qpos, dtype=np.float64)
    root = pose_multiply(pose_inverse(T_world_obj), qpos[..., :7])
    return np.concatenate([root, qpos[..., 7:]], axis=-1)
