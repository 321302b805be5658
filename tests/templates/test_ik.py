"""Template IK with mink (dexonomy_core.templates.ik): real hands, real kinematics."""

from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core.errors import TemplateError
from dexonomy_core.hand import load_hand
from dexonomy_core.templates import TemplateLibrary
from dexonomy_core.templates.geometry import link_frames_root
from dexonomy_core.templates.ik import solve_keypoint_ik


def _keypoints_root(hand, joints, names):  # type: ignore[no-untyped-def]
    kps = {k.name: k for k in hand.description.keypoints}
    frames = link_frames_root(hand, joints)
    return {n: frames[kps[n].link][0] @ np.asarray(kps[n].point) + frames[kps[n].link][1] for n in names}


def test_ik_reaches_a_template_pose_and_keeps_coupled_joints_coupled() -> None:
    """The Inspire's intermediate joints follow their proximal ones (MuJoCo joint equalities):
    shaping a grasp must not break them (without the equality task they drift by up to 0.1 rad)."""
    import mujoco

    hand = load_hand("inspire")
    template = TemplateLibrary(hand).resolve("11_power_sphere")[0]
    names = ["index_intermediate_pad", "thumb_distal_tip"]
    targets = _keypoints_root(hand, template.joints, names)
    joints, residual = solve_keypoint_ik(hand, targets, None, iterations=400)
    assert max(residual.values()) < 1e-3
    reached = _keypoints_root(hand, joints, names)
    assert all(np.linalg.norm(reached[n] - targets[n]) < 1e-3 for n in names)
    m = hand.model
    eqs = [e for e in range(m.neq) if m.eq_type[e] == mujoco.mjtEq.mjEQ_JOINT]
    assert eqs
    for e in eqs:
        q1, q2 = joints[m.joint(m.eq_obj1id[e]).name], joints[m.joint(m.eq_obj2id[e]).name]
        assert abs(q1 - sum(m.eq_data[e][i] * q2**i for i in range(5))) < 1e-4, m.joint(m.eq_obj1id[e]).name


def test_ik_takes_a_link_origin_and_names_the_valid_targets() -> None:
    hand = load_hand("allegro")
    q = {j: 0.0 for j in hand.joint_names} | {"ffj1": 0.6, "ffj2": 0.5}
    target = link_frames_root(hand, q)["ff_tip"][1]
    joints, residual = solve_keypoint_ik(hand, {"ff_tip": target})
    assert residual["ff_tip"] < 1e-3
    assert np.linalg.norm(link_frames_root(hand, joints)["ff_tip"][1] - target) < 1e-3
    with pytest.raises(TemplateError, match="unknown keypoint or link 'ff_tipp'") as err:
        solve_keypoint_ik(hand, {"ff_tipp": target})
    assert "ff_tip_pad" in err.value.fix and "ff_tip" in err.value.fix
