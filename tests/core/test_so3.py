"""Pose helpers agree with scipy's rotations (w,x,y,z at our boundary)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from dexonomy_core.so3 import (
    IDENTITY_POSE,
    pose_inverse,
    pose_multiply,
    quat_angle,
    quat_normalize,
    quat_rotate,
    transform_points,
)


def _random_poses(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.normal(size=(n, 3)), quat_normalize(rng.normal(size=(n, 4)))], axis=1)


def _matrix(T: np.ndarray) -> np.ndarray:
    M = np.eye(4)
    M[:3, :3] = Rotation.from_quat(T[[4, 5, 6, 3]]).as_matrix()
    M[:3, 3] = T[:3]
    return M


def test_compose_invert_rotate_match_matrices() -> None:
    A, B = _random_poses(20, 1), _random_poses(20, 2)
    AB = pose_multiply(A, B)
    for i in range(20):
        np.testing.assert_allclose(_matrix(AB[i]), _matrix(A[i]) @ _matrix(B[i]), atol=1e-12)
    np.testing.assert_allclose(pose_multiply(A, pose_inverse(A))[:, :3], 0.0, atol=1e-12)
    assert np.allclose(
        quat_angle(pose_multiply(A, pose_inverse(A))[:, 3:], IDENTITY_POSE[3:]), 0.0, atol=1e-6
    )
    v = np.random.default_rng(3).normal(size=(20, 3))
    expected = Rotation.from_quat(A[:, [4, 5, 6, 3]]).apply(v)
    np.testing.assert_allclose(quat_rotate(A[:, 3:], v), expected, atol=1e-12)
    np.testing.assert_allclose(transform_points(A, v), expected + A[:, :3], atol=1e-12)


def test_quat_angle() -> None:
    q = Rotation.from_rotvec([0.0, 0.0, 0.7]).as_quat()[[3, 0, 1, 2]]
    assert np.isclose(quat_angle(q, IDENTITY_POSE[3:]), 0.7)
    assert np.isclose(quat_angle(-q, IDENTITY_POSE[3:]), 0.7)
