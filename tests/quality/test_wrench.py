"""Contact frames and the 6-edge wrench basis."""

from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core.errors import ConfigError
from dexonomy_core.quality import contact_forces, primitive_wrenches, tangent_frames, wrench_matrix


def _random_normals(count: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(count, 3))
    # include the axes and their ties, where the helper-axis rule switches
    special = [[1, 0, 0], [0, -1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 1, 1]]
    k = min(count, len(special))
    n[:k] = special[:k]
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def test_tangent_frames_are_right_handed_and_orthonormal() -> None:
    n = _random_normals(500, seed=0)
    d, c = tangent_frames(n)
    for v in (d, c):
        np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, atol=1e-12)
        np.testing.assert_allclose(np.einsum("ij,ij->i", v, n), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", d, c), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.cross(d, c), n, atol=1e-12)  # n = d × c, as the paper


def test_each_edge_carries_one_newton_of_normal_force_and_its_moment() -> None:
    rng = np.random.default_rng(1)
    points = rng.normal(size=(7, 3)) * 0.1
    normals = _random_normals(7, seed=2)
    centre = np.array([0.01, -0.02, 0.03])
    mu_t, mu_r, length = 0.4, 0.02, 0.08
    prim = primitive_wrenches(points, normals, centre, (mu_t, mu_r), length)
    assert prim.shape == (7, 6, 6)
    force, torque = prim[..., :3], prim[..., 3:] * length
    np.testing.assert_allclose(np.einsum("mek,mk->me", force, normals), 1.0, atol=1e-12)
    tangential = force - normals[:, None, :]
    np.testing.assert_allclose(np.linalg.norm(tangential[:, :4], axis=-1), mu_t, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(tangential[:, 4:], axis=-1), 0.0, atol=1e-12)
    r = points - centre
    lever = np.cross(r[:, None, :], force)
    np.testing.assert_allclose(torque[:, :4], lever[:, :4], atol=1e-12)
    np.testing.assert_allclose(torque[:, 4], lever[:, 4] + mu_r * normals, atol=1e-12)
    np.testing.assert_allclose(torque[:, 5], lever[:, 5] - mu_r * normals, atol=1e-12)


def test_contact_forces_reproduce_the_wrench() -> None:
    rng = np.random.default_rng(3)
    points = rng.normal(size=(5, 3)) * 0.05
    normals = _random_normals(5, seed=4)
    mu = (0.6, 0.02)
    x = rng.uniform(0, 1, size=(5, 6))
    w = wrench_matrix(points, normals, (0, 0, 0), mu, 1.0)
    wrench = w @ x.reshape(-1)
    force, torsion = contact_forces(x, normals, mu)
    np.testing.assert_allclose(force.sum(axis=0), wrench[:3], atol=1e-12)
    moment = np.cross(points, force).sum(axis=0) + (torsion[:, None] * normals).sum(axis=0)
    np.testing.assert_allclose(moment, wrench[3:], atol=1e-12)
    # friction stays inside the pyramid: |f_t| <= mu_t * f_n
    f_n = np.einsum("ij,ij->i", force, normals)
    f_t = np.linalg.norm(force - f_n[:, None] * normals, axis=1)
    assert np.all(f_t <= mu[0] * f_n * np.sqrt(2) + 1e-12)
    assert np.all(np.abs(torsion) <= mu[1] * f_n + 1e-12)


def test_masked_contacts_have_no_wrench_and_need_no_valid_normal() -> None:
    points = np.array([[[0.1, 0, 0], [np.nan, np.nan, np.nan]]])
    normals = np.array([[[-1.0, 0, 0], [0, 0, 0]]])
    prim = primitive_wrenches(points, normals, mask=np.array([[True, False]]))
    assert np.all(prim[0, 1] == 0)
    assert np.all(np.isfinite(prim))


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mu": (-0.1, 0.0)},
        {"mu": (0.2,)},
        {"torque_length": 0.0},
        {"normals": np.zeros((2, 3))},
    ],
)
def test_bad_input_is_a_config_error(kwargs: dict) -> None:
    args = {"points": np.zeros((2, 3)), "normals": np.eye(3)[:2], **kwargs}
    with pytest.raises(ConfigError):
        primitive_wrenches(**args)
