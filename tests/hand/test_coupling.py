"""Coupled joints read from the real models: Shadow's tendon pairs, the Inspire's mimic
equalities (judged by MuJoCo's own constraint residual), none on Allegro."""

from __future__ import annotations

import numpy as np


def test_shadow_couples_j1_to_j2_of_each_tendon_finger() -> None:
    from dexonomy_core.hand import load_hand
    from dexonomy_core.hand.coupling import coupled, driving_joints, joint_couplings

    hand = load_hand("shadow")
    pairs = {(c.driver, c.follower) for c in joint_couplings(hand)}
    assert pairs == {(f"rh_{f}J2", f"rh_{f}J1") for f in ("FF", "MF", "RF", "LF")}
    assert len(driving_joints(hand)) == len(hand.joint_names) - 4 and "rh_THJ1" in driving_joints(hand)
    assert coupled(hand, {"rh_FFJ2": 0.7, "rh_FFJ1": 0.1})["rh_FFJ1"] == 0.7


def test_inspire_followers_satisfy_the_models_equality_constraints() -> None:
    import mujoco

    from dexonomy_core.hand import load_hand
    from dexonomy_core.hand.coupling import coupled, driving_joints, joint_couplings

    hand = load_hand("inspire")
    assert len(driving_joints(hand)) == 6 and all(c.kind == "equality" for c in joint_couplings(hand))
    m = hand.model
    rng = np.random.default_rng(0)
    drivers = {j: float(rng.uniform(*m.jnt_range[m.joint(j).id])) for j in driving_joints(hand)}
    d = mujoco.MjData(m)
    d.qpos[3] = 1.0
    for j, q in coupled(hand, drivers).items():
        d.qpos[m.jnt_qposadr[m.joint(j).id]] = q
    mujoco.mj_forward(m, d)
    rows = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    assert rows.sum() == m.neq and np.abs(d.efc_pos[rows]).max() < 1e-9


def test_allegro_has_no_coupling() -> None:
    from dexonomy_core.hand import load_hand
    from dexonomy_core.hand.coupling import driving_joints, joint_couplings

    hand = load_hand("allegro")
    assert joint_couplings(hand) == [] and driving_joints(hand) == hand.joint_names
