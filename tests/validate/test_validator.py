"""The validation protocol on a real Allegro grasp of a cube, built in simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.engine import GraspValidator, scene_for
from validate_helpers import allegro_box_grasp

from dexonomy_core.errors import ConfigError


@pytest.fixture(scope="module")
def grasp(allegro):
    return allegro_box_grasp(allegro)


@pytest.fixture(scope="module")
def validators(allegro, grasp):
    out = {}
    for friction in ("normal", "hard"):
        cfg = MujocoValidateConfig(friction=friction)
        out[friction] = GraspValidator(scene_for(allegro, grasp["pieces"], cfg), cfg)
    return out


def run(validator, g, **overrides):
    args = {k: g[k] for k in ("obj_pose", "pregrasp", "grasp", "squeeze")}
    args.update(overrides)
    return validator.validate(args["obj_pose"], args["pregrasp"], args["grasp"], args["squeeze"])


def test_holding_grasp_passes_in_every_direction(validators, grasp):
    for friction, validator in validators.items():
        out = run(validator, grasp)
        assert out.success, (friction, out.reason)
        assert out.reason == "" and out.filter == ""
        assert np.all(out.displacement < 0.05) and np.all(out.rotation < math.radians(15))
        assert np.isfinite(out.displacement).all()
        assert out.penetration.max() < 0.01
        record = out.to_record("g0", friction)
        assert record.success and record.friction == friction


def test_squeeze_equal_to_grasp_fails(validators, grasp):
    """Without squeezing, the fingers press nothing and friction cannot hold the cube."""
    out = run(validators["normal"], grasp, squeeze=grasp["grasp"])
    assert not out.success
    assert out.filter in ("rotation", "displacement")
    k = ["+x", "-x", "+y", "-y", "+z", "-z"].index(out.failed_direction)
    assert out.displacement[k] > 0.05 or out.rotation[k] > math.radians(15)
    assert out.failed_direction in out.reason
    # Stopped at the failed direction: later directions were not simulated.
    assert np.isnan(out.displacement[k + 1 :]).all()


def test_object_moved_out_of_the_hand_fails(validators, grasp):
    away = grasp["obj_pose"].copy()
    away[0] += 0.15  # 15 cm in front of the palm: nothing touches it
    out = run(validators["normal"], grasp, obj_pose=away)
    assert not out.success
    assert out.filter == "displacement" and out.failed_direction == "+x"
    assert out.reason.startswith("moved") and "limit 5 cm" in out.reason
    assert out.penetration.max() == 0.0


def test_deep_penetration_fails_before_simulating(validators, grasp):
    inside = grasp["obj_pose"].copy()
    inside[0] -= 0.025  # pushes the cube 2.5 cm into the palm
    out = run(validators["normal"], grasp, obj_pose=inside)
    assert not out.success and out.filter == "penetration"
    assert out.penetration.max() > 0.01
    assert out.steps == 0 and np.isnan(out.displacement).all()
    assert "penetrates" in out.reason and "limit 1 cm" in out.reason


def test_hard_friction_is_not_easier_than_normal(allegro):
    """Over several grasps, every grasp that holds with friction 0.3 also holds with 0.6."""
    cases = [allegro_box_grasp(allegro, squeeze=s) for s in (0.0, 0.02, 0.04)] + [
        allegro_box_grasp(allegro, edge=0.05, centre=(0.035, 0.01, -0.02), squeeze=s) for s in (0.01, 0.03)
    ]
    verdicts = {}
    for friction in ("normal", "hard"):
        cfg = MujocoValidateConfig(friction=friction)
        verdicts[friction] = []
        for g in cases:
            v = GraspValidator(scene_for(allegro, g["pieces"], cfg), cfg)
            verdicts[friction].append(run(v, g).success)
    normal, hard = np.array(verdicts["normal"]), np.array(verdicts["hard"])
    assert not np.any(hard & ~normal), verdicts
    assert normal.sum() > hard.sum(), verdicts  # the off-centre cube holds only with normal friction


def test_same_result_twice_and_fast_path_matches_naive(validators, grasp):
    v = validators["hard"]
    a = run(v, grasp).to_dict()
    b = run(v, grasp).to_dict()
    for key in ("seconds", "cpu_seconds"):
        a.pop(key), b.pop(key)
    assert a == b
    # Restoring the shared trajectory's state is bit-for-bit a re-simulation.
    full = MujocoValidateConfig(friction="hard", early_exit=False, stop_on_failure=False)

    def over_limit(out):  # per direction: the displacement or the rotation limit exceeded
        return (out.displacement > full.max_displacement_m) | (out.rotation > full.max_rotation_rad)

    exact = GraspValidator(v.scene, full)
    for squeeze in (grasp["squeeze"], grasp["grasp"]):
        fast = run(exact, grasp, squeeze=squeeze)
        naive = exact.validate(grasp["obj_pose"], grasp["pregrasp"], grasp["grasp"], squeeze, naive=True)
        assert fast.success == naive.success and fast.failed_direction == naive.failed_direction
        done = np.isfinite(fast.displacement)  # naive runs every direction for the full 2 s
        # The fast path stops a direction once a limit is exceeded; the naive one runs it on.
        exceeded = over_limit(fast)
        whole = done & ~exceeded  # directions that ran to the end on both paths
        np.testing.assert_array_equal(fast.displacement[whole], naive.displacement[whole])
        np.testing.assert_array_equal(fast.rotation[whole], naive.rotation[whole])
        assert np.all(fast.displacement[done] <= naive.displacement[done])
        assert np.all(fast.rotation[done] <= naive.rotation[done])
        # A limit the fast path saw exceeded, the naive one sees exceeded too.
        assert np.all(over_limit(naive)[exceeded])
        early = run(v, grasp, squeeze=squeeze)
        assert early.success == naive.success and early.filter == naive.filter
        assert early.steps <= naive.steps


def test_bad_inputs_are_one_line_errors(validators, grasp):
    v = validators["normal"]
    with pytest.raises(ConfigError, match="expected \\(23,\\)"):
        v.validate(grasp["obj_pose"], grasp["pregrasp"][:-1], grasp["grasp"], grasp["squeeze"])
    with pytest.raises(ConfigError, match="unknown friction preset"):
        MujocoValidateConfig(friction="icy")
    from dexonomy_core.stages.base import validate_config

    with pytest.raises(ConfigError, match="unknown key"):
        validate_config(MujocoValidateConfig, {"no_such": 1}, "validate:mujoco")
