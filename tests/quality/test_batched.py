"""Batched solver: masks, per-grasp parameters, backends agree, errors, import hygiene."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from dexonomy_core.errors import ConfigError
from dexonomy_core.quality import grasp_quality, grasp_quality_batched
from dexonomy_core.quality.problems import pad, random_problems


def test_mask_equals_dropping_the_contacts() -> None:
    rng = np.random.default_rng(5)
    problems = random_problems(40, 3, 12, seed=11)
    batch = pad(problems, m=12)
    # scramble padding into the middle: masks need not be a prefix
    perm = np.stack([rng.permutation(12) for _ in problems])
    for key in ("points", "normals", "mask"):
        batch[key] = np.take_along_axis(batch[key], perm[..., None] if batch[key].ndim == 3 else perm, axis=1)
    res = grasp_quality_batched(
        batch["points"],
        batch["normals"],
        batch["centre"],
        batch["mu"],
        mask=batch["mask"],
        torque_length=batch["torque_length"],
    )
    for b, pr in enumerate(problems):
        ref = grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, torque_length=pr.torque_length).error
        assert res.error[b] == pytest.approx(ref, abs=1e-6)
    assert np.all(res.x[~batch["mask"]] == 0)


def test_chunking_does_not_change_the_answer() -> None:
    batch = pad(random_problems(50, 2, 8, seed=3), m=8)
    kw = {"mask": batch["mask"], "torque_length": batch["torque_length"]}
    whole = grasp_quality_batched(batch["points"], batch["normals"], batch["centre"], batch["mu"], **kw)
    parts = grasp_quality_batched(
        batch["points"], batch["normals"], batch["centre"], batch["mu"], chunk=7, **kw
    )
    np.testing.assert_array_equal(whole.error, parts.error)
    np.testing.assert_array_equal(whole.x, parts.x)


def test_warp_cpu_matches_numpy() -> None:
    batch = pad(random_problems(300, 2, 20, seed=21), m=20)
    kw = {"mask": batch["mask"], "torque_length": batch["torque_length"]}
    args = (batch["points"], batch["normals"], batch["centre"], batch["mu"])
    a = grasp_quality_batched(*args, backend="numpy", **kw)
    b = grasp_quality_batched(*args, backend="warp", device="cpu", **kw)
    np.testing.assert_allclose(a.error, b.error, atol=1e-9)
    assert b.backend == "warp" and b.device == "cpu"
    assert a.converged.all() and b.converged.all()
    np.testing.assert_allclose(b.x.sum(axis=(1, 2)), 1.0, atol=1e-9)


def test_passes_threshold() -> None:
    p = np.array([[[0.05, 0, 0], [-0.05, 0, 0]], [[0.05, 0, 0], [0.05, 0.001, 0]]])
    n = np.array([[[-1.0, 0, 0], [1.0, 0, 0]], [[-1.0, 0, 0], [-1.0, 0, 0]]])
    res = grasp_quality_batched(p, n, mu=(0.2, 0.001))
    assert res.passes(0.01).tolist() == [True, False]


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"backend": "torch"}, "backend"),
        ({"lam": 2.0}, "max_normal"),
        ({"mu": np.ones((3, 2))}, "batch"),
        ({"mask": np.ones((2, 2), bool)}, "mask"),
        ({"torque_length": -1.0}, "torque_length"),
    ],
)
def test_bad_batched_input(kwargs: dict, words: str) -> None:
    with pytest.raises(ConfigError, match=words):
        grasp_quality_batched(np.zeros((2, 3, 3)), np.tile([0.0, 0, 1], (2, 3, 1)), **kwargs)


def test_unknown_single_solver() -> None:
    with pytest.raises(ConfigError, match="daqp"):
        grasp_quality(np.zeros((1, 3)), np.array([[0, 0, 1.0]]), solver="osqp")


@pytest.mark.parametrize(("backend", "allowed"), [("numpy", ()), ("warp", ("warp",))])
def test_hot_path_imports_only_numpy_and_warp(backend: str, allowed: tuple[str, ...]) -> None:
    code = (
        "import sys, numpy as np\n"
        "from dexonomy_core.quality import grasp_quality_batched\n"
        f"grasp_quality_batched(np.zeros((1, 2, 3)), np.tile([0.0, 0, 1], (1, 2, 1)), backend={backend!r})\n"
        "heavy = ('mujoco', 'pinocchio', 'coal', 'warp', 'trimesh', 'daqp', 'pydantic', 'scipy')\n"
        f"bad = [m for m in heavy if m in sys.modules and m not in {allowed!r}]\n"
        "print(bad); sys.exit(1 if bad else 0)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr


@pytest.mark.gpu
def test_warp_cuda_matches_numpy() -> None:
    wp = pytest.importorskip("warp")
    wp.config.quiet = True
    wp.init()
    if not wp.is_cuda_available():
        pytest.skip("no CUDA device")
    batch = pad(random_problems(500, 2, 20, seed=22), m=20)
    kw = {"mask": batch["mask"], "torque_length": batch["torque_length"]}
    args = (batch["points"], batch["normals"], batch["centre"], batch["mu"])
    a = grasp_quality_batched(*args, backend="numpy", **kw)
    b = grasp_quality_batched(*args, backend="warp", device="cuda", **kw)
    np.testing.assert_allclose(a.error, b.error, atol=1e-9)
    assert b.converged.all()
