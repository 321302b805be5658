"""The alignment energy: value in real units and Tape gradient vs finite differences."""

from __future__ import annotations

import numpy as np
from dexonomy_plugins.align_warp.arrays import AlignmentInputs
from dexonomy_plugins.align_warp.stage import WarpScene, energy_and_gradient, pack_params
from dexonomy_plugins.align_warp.synthetic import CENTRE, box, box_template

from dexonomy_core.so3 import quat_from_axis_angle

K_P, K_N = 1000.0, 1.0


def _box_poses(n: int, seed: int) -> tuple[WarpScene, np.ndarray, float]:
    """Box poses near the template's exact fit: ≤ 6° rotation, ≤ 4 mm shift, ≤ 5 % scale, so
    every contact's nearest point stays inside its face (the energy is smooth there)."""
    rng = np.random.default_rng(seed)
    obj, scale = box()
    inputs = AlignmentInputs([box_template()], [obj], [scale], samples=n)
    scene = WarpScene(inputs, np.zeros(n, dtype=int), np.zeros(n, dtype=int), "cpu")
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    quat = quat_from_axis_angle(axis, np.radians(rng.uniform(0.5, 6.0, n)))
    quat *= rng.uniform(0.7, 1.3, (n, 1))  # the optimised quaternion is unnormalised
    pos = CENTRE + rng.uniform(-0.004, 0.004, (n, 3))
    s = scale * rng.uniform(0.95, 1.05, n)
    return scene, pack_params(quat, pos, s), scale


def test_energy_is_zero_at_the_exact_fit_and_in_real_units() -> None:
    obj, scale = box()
    inputs = AlignmentInputs([box_template()], [obj], [scale], samples=2)
    scene = WarpScene(inputs, np.zeros(2, dtype=int), np.zeros(2, dtype=int), "cpu")
    ident = np.array([[1.0, 0.0, 0.0, 0.0]] * 2)
    # sample 1: the box pushed 5 mm along +x: all four contacts 5 mm off their faces, normals matched
    pos = np.stack([CENTRE, CENTRE + np.array([0.005, 0.0, 0.0])])
    energy, grad = energy_and_gradient(scene, pack_params(ident, pos, np.full(2, scale)), K_P, K_N)
    assert energy[0] < 1e-9
    assert abs(energy[1] - K_P * 4 * 0.005**2) < 1e-6  # Σ k_p d², d in metres
    # dL/dt_x = 2 k_p Σ d = 40 per metre; pushing it back (−x) lowers the energy
    assert abs(grad[1, 4] - 2 * K_P * 4 * 0.005) < 1e-3
    assert abs(grad[1, 5]) < 1e-4 and abs(grad[1, 6]) < 1e-4


def test_tape_gradient_matches_finite_differences() -> None:
    scene, params, _ = _box_poses(6, seed=3)
    _, grad = energy_and_gradient(scene, params, K_P, K_N)
    eps = np.array([1e-3] * 4 + [1e-4] * 3 + [1e-3])
    fd = np.zeros_like(grad)
    for k in range(8):
        dp = np.zeros(8)
        dp[k] = eps[k]
        e_plus, _ = energy_and_gradient(scene, params + dp, K_P, K_N)
        e_minus, _ = energy_and_gradient(scene, params - dp, K_P, K_N)
        fd[:, k] = (e_plus - e_minus) / (2 * eps[k])
    scale = np.abs(grad).max(axis=1, keepdims=True)
    assert np.all(scale > 1e-3)  # a real, non-zero gradient
    err = np.abs(grad - fd) / scale
    assert err.max() < 1e-3, err


def test_contact_weights_scale_their_share_of_the_energy() -> None:
    """A contact of weight w counts w times (the palm's weight, ``palm_contact_weight``)."""
    import pytest
    from dexonomy_plugins.align_warp.arrays import TemplateArrays

    from dexonomy_core.errors import StageError

    obj, scale = box()
    plain = box_template()
    weighted = TemplateArrays(
        name="w", points=plain.points, normals=plain.normals, weights=[3.0, 1.0, 1.0, 1.0]
    )
    inputs = AlignmentInputs([plain, weighted], [obj], [scale], samples=2)
    scene = WarpScene(inputs, np.array([0, 1]), np.zeros(2, dtype=int), "cpu")
    ident = np.array([[1.0, 0.0, 0.0, 0.0]] * 2)
    pos = np.tile(CENTRE + np.array([0.005, 0.0, 0.0]), (2, 1))
    energy, _ = energy_and_gradient(scene, pack_params(ident, pos, np.full(2, scale)), K_P, K_N)
    assert abs(energy[0] - K_P * 4 * 0.005**2) < 1e-6
    assert abs(energy[1] - K_P * 6 * 0.005**2) < 1e-6
    with pytest.raises(StageError, match="weights"):
        TemplateArrays(name="bad", points=plain.points, normals=plain.normals, weights=[1.0, 0.0, 1.0, 1.0])
