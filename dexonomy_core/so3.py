"""Rotations and rigid poses: the one SO(3) / SE(3) module of dexonomy (NumPy, batched).

Conventions: quaternions are ``(..., 4)`` w, x, y, z (files, records, the public API; MuJoCo's
order); :func:`wxyz_to_xyzw` / :func:`xyzw_to_wxyz` convert at the boundary to Pinocchio and
Warp (x, y, z, w). A pose is a ``(..., 7)`` array: position (metres) then a unit quaternion.
``T_a_b`` is the pose of frame ``b`` expressed in frame ``a``; composing ``T_a_b`` with
``T_b_c`` gives ``T_a_c``. Every function broadcasts over leading axes.
"""

from __future__ import annotations

import numpy as np

IDENTITY_POSE = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
"""(7,) float64: the identity pose (origin, quaternion w=1)."""

# ------------------------------------------------------------------------------ quaternions


def wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    """Reorder ``(..., 4)`` quaternions from w, x, y, z to x, y, z, w (Pinocchio, Warp)."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def xyzw_to_wxyz(q: np.ndarray) -> np.ndarray:
    """Reorder ``(..., 4)`` quaternions from x, y, z, w (Pinocchio, Warp) to w, x, y, z."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)


def quat_normalize(q: np.ndarray) -> np.ndarray:
    """Unit quaternions with w >= 0 (one of the two signs of each rotation), ``(..., 4)``."""
    q = np.asarray(q, dtype=np.float64)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)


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
    return np.asarray(q, dtype=np.float64) * np.array([1.0, -1.0, -1.0, -1.0])


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors by ``(..., 4)`` unit quaternions (w,x,y,z)."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    w = q[..., :1]
    u = q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def quat_angle(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Rotation angle (radians, in [0, π]) between ``(..., 4)`` unit quaternions."""
    dot = np.abs(np.sum(np.asarray(q1, dtype=np.float64) * np.asarray(q2, dtype=np.float64), axis=-1))
    return 2.0 * np.arccos(np.clip(dot, 0.0, 1.0))


def quat_from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """``(..., 3)`` unit axes and ``(...,)`` angles in radians -> ``(..., 4)`` w,x,y,z."""
    half = 0.5 * np.asarray(angle, dtype=np.float64)[..., None]
    return np.concatenate([np.cos(half), np.sin(half) * np.asarray(axis, dtype=np.float64)], axis=-1)


def quat_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Shortest-arc rotation taking unit vectors ``a`` to ``b``, ``(..., 3)`` -> ``(..., 4)``.

    Antiparallel pairs get a half turn about an axis perpendicular to ``a``.
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    dot = np.sum(a * b, axis=-1)
    cross = np.cross(a, b)
    q = np.concatenate([(1.0 + dot)[..., None], cross], axis=-1)
    anti = dot < -1.0 + 1e-9
    if np.any(anti):
        aa = a[anti]
        helper = np.where(np.abs(aa[:, :1]) < 0.9, np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]))
        perp = np.cross(aa, helper)
        perp /= np.linalg.norm(perp, axis=-1, keepdims=True)
        q[anti] = np.concatenate([np.zeros((len(aa), 1)), perp], axis=-1)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` of ``(..., 4)`` w,x,y,z quaternions (normalised here).

    Raises:
        ValueError: a quaternion has zero norm.
    """
    q = np.asarray(q, dtype=np.float64)
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError("a quaternion has zero norm; give unit quaternions w, x, y, z")
    w, x, y, z = np.moveaxis(q / norm, -1, 0)
    rot = np.empty((*q.shape[:-1], 3, 3))
    rot[..., 0, 0] = 1 - 2 * (y * y + z * z)
    rot[..., 0, 1] = 2 * (x * y - w * z)
    rot[..., 0, 2] = 2 * (x * z + w * y)
    rot[..., 1, 0] = 2 * (x * y + w * z)
    rot[..., 1, 1] = 1 - 2 * (x * x + z * z)
    rot[..., 1, 2] = 2 * (y * z - w * x)
    rot[..., 2, 0] = 2 * (x * z - w * y)
    rot[..., 2, 1] = 2 * (y * z + w * x)
    rot[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return rot


def matrix_to_quat(rot: np.ndarray) -> np.ndarray:
    """Unit quaternions ``(..., 4)`` w,x,y,z (w >= 0) of rotation matrices ``(..., 3, 3)``."""
    rot = np.asarray(rot, dtype=np.float64)
    flat = rot.reshape(-1, 3, 3)
    out = np.empty((flat.shape[0], 4))
    for i, m in enumerate(flat):
        trace = m[0, 0] + m[1, 1] + m[2, 2]
        if trace > 0:
            s = 2.0 * np.sqrt(1.0 + trace)
            out[i] = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
        elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
            s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
            out[i] = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
        elif m[1, 1] > m[2, 2]:
            s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
            out[i] = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
        else:
            s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
            out[i] = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    out /= np.linalg.norm(out, axis=-1, keepdims=True)
    out[out[:, 0] < 0] *= -1.0
    return out.reshape(*rot.shape[:-2], 4)


# ------------------------------------------------------------------------------ poses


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


def pose_to_matrix(pose: np.ndarray) -> np.ndarray:
    """Homogeneous transforms ``(..., 4, 4)`` of ``(..., 7)`` poses.

    Raises:
        ValueError: the last axis is not 7 long, or a quaternion has zero norm.
    """
    pose = np.asarray(pose, dtype=np.float64)
    if pose.shape[-1] != 7:
        raise ValueError(f"a pose has shape {pose.shape}; give (..., 7): position + quaternion w, x, y, z")
    out = np.zeros((*pose.shape[:-1], 4, 4))
    out[..., :3, :3] = quat_to_matrix(pose[..., 3:7])
    out[..., :3, 3] = pose[..., :3]
    out[..., 3, 3] = 1.0
    return out


def qpos_in_object_frame(T_world_obj: np.ndarray, qpos: np.ndarray) -> np.ndarray:
    """A hand configuration ``(..., 7 + n)`` (root pose in the world, then the n joints) with
    its root pose re-expressed in the object's frame: the same grasp with the object at the
    origin in its own orientation (:data:`IDENTITY_POSE`)."""
    qpos = np.asarray(qpos, dtype=np.float64)
    root = pose_multiply(pose_inverse(T_world_obj), qpos[..., :7])
    return np.concatenate([root, qpos[..., 7:]], axis=-1)
