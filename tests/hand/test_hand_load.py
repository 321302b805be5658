"""Loading the bundled hands: the MjSpec modifications and the saved MJCF."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from dexonomy_core.hand import HandDescription, LoadedHand, load_hand

EXPECTED = {
    # name: (root body, hand DoF, actuators, equality constraints)
    "allegro": ("palm", 16, 16, 0),
    "shadow": ("rh_palm", 22, 18, 0),
    "inspire": ("hand_base_link", 12, 6, 6),
}

SHADOW_JOINTS = (
    [f"rh_FFJ{i}" for i in (4, 3, 2, 1)]
    + [f"rh_MFJ{i}" for i in (4, 3, 2, 1)]
    + [f"rh_RFJ{i}" for i in (4, 3, 2, 1)]
    + [f"rh_LFJ{i}" for i in (5, 4, 3, 2, 1)]
    + [f"rh_THJ{i}" for i in (5, 4, 3, 2, 1)]
)


@pytest.fixture(scope="module", params=sorted(EXPECTED))
def hand(request: pytest.FixtureRequest) -> LoadedHand:
    return load_hand(request.param)


def test_structure(hand: LoadedHand) -> None:
    root, dof, nu, neq = EXPECTED[hand.name]
    m = hand.model
    assert isinstance(hand.description, HandDescription)
    assert hand.root_body == root
    assert m.nq == 7 + dof and m.nv == 6 + dof
    assert len(hand.joint_names) == dof
    assert m.nu == nu and m.neq == neq
    # The free joint sits on the root body, which hangs from the world.
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert m.body(int(m.jnt_bodyid[0])).name == root
    assert m.body_parentid[m.body(root).id] == 0


def test_free_joint_is_root_frame(hand: LoadedHand) -> None:
    """qpos[:7] is the world pose (position, quaternion wxyz) of the root body's own frame."""
    m, d = hand.model, hand.new_data()
    pos = np.array([0.1, -0.2, 0.3])
    quat = np.array([0.5, 0.5, -0.5, 0.5])
    d.qpos[:3], d.qpos[3:7] = pos, quat
    mujoco.mj_kinematics(m, d)
    bid = m.body(hand.root_body).id
    np.testing.assert_allclose(d.xpos[bid], pos, atol=1e-12)
    np.testing.assert_allclose(d.xquat[bid], quat, atol=1e-12)


def test_position_actuator_gains(hand: LoadedHand) -> None:
    m = hand.model
    for i in range(m.nu):
        assert m.actuator_gainprm[i, 0] == pytest.approx(5.0)
        assert m.actuator_biasprm[i, 1] == pytest.approx(-5.0)
        assert m.actuator_forcelimited[i]
        np.testing.assert_allclose(m.actuator_forcerange[i], [-3.0, 3.0])


def test_saved_mjcf_reloads_identically(hand: LoadedHand) -> None:
    m2 = mujoco.MjModel.from_xml_path(str(hand.mjcf_path))
    m = hand.model
    assert (m2.nq, m2.nv, m2.nu, m2.nbody, m2.ngeom, m2.neq) == (m.nq, m.nv, m.nu, m.nbody, m.ngeom, m.neq)
    np.testing.assert_allclose(m2.body_pos, m.body_pos, atol=1e-9)
    np.testing.assert_allclose(m2.geom_size, m.geom_size, atol=1e-9)


def test_pinocchio_reads_saved_mjcf(hand: LoadedHand) -> None:
    pin = pytest.importorskip("pinocchio")
    pm = pin.buildModelFromMJCF(str(hand.mjcf_path))
    assert pm.nq == hand.model.nq and pm.nv == hand.model.nv


def test_shadow_joint_order_and_actuators() -> None:
    hand = load_hand("shadow")
    assert hand.joint_names == SHADOW_JOINTS
    m = t = hand.model
    # Menagerie's actuation: one tendon actuator on J1 + J2 of each finger, one per other joint
    driven = sorted(
        m.joint(int(m.actuator_trnid[i, 0])).name
        for i in range(m.nu)
        if m.actuator_trntype[i] == mujoco.mjtTrn.mjTRN_JOINT
    )
    assert driven == sorted(
        j for j in SHADOW_JOINTS if not (j[-2:] in ("J1", "J2") and not j.startswith("rh_TH"))
    )
    assert t.nu == 18 and t.ntendon == 4
    tendon_acts = [
        t.actuator(i).name for i in range(t.nu) if t.actuator_trntype[i] == mujoco.mjtTrn.mjTRN_TENDON
    ]
    assert sorted(tendon_acts) == ["rh_A_FFJ0", "rh_A_LFJ0", "rh_A_MFJ0", "rh_A_RFJ0"]
    assert "rh_forearm" not in hand.body_names and "rh_wrist" not in hand.body_names
    assert m.neq == 0  # J1 and J2 are not constrained equal


def test_actuator_overrides_from_yaml(tmp_path: Path) -> None:
    import yaml

    from dexonomy_core.paths import bundled_dir

    d = yaml.safe_load((bundled_dir("hands") / "allegro" / "hand.yaml").read_text())
    d["actuators"] = {"kp": 2.0, "forcerange": [-1.5, 1.5], "overrides": {"ffa0": {"kp": 7.0}}}
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    m = load_hand(path).model
    ff0 = m.actuator("ffa0").id
    assert m.actuator_gainprm[ff0, 0] == pytest.approx(7.0) and m.actuator_biasprm[ff0, 1] == pytest.approx(
        -7.0
    )
    others = [i for i in range(m.nu) if i != ff0]
    np.testing.assert_allclose(m.actuator_gainprm[others, 0], 2.0)
    np.testing.assert_allclose(m.actuator_forcerange, np.tile([-1.5, 1.5], (m.nu, 1)))


def test_joint_dynamics_from_yaml_set_every_hand_joint(tmp_path: Path) -> None:
    import yaml

    from dexonomy_core.errors import HandDescriptionError
    from dexonomy_core.paths import bundled_dir

    d = yaml.safe_load((bundled_dir("hands") / "allegro" / "hand.yaml").read_text())
    d["joint_dynamics"] = {"armature": 0.003, "damping": 0.2}
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    h = load_hand(path)
    dofs = [h.model.jnt_dofadr[h.model.joint(n).id] for n in h.joint_names]
    np.testing.assert_allclose(h.model.dof_armature[dofs], 0.003)
    np.testing.assert_allclose(h.model.dof_damping[dofs], 0.2)
    free = h.model.jnt_dofadr[0]
    assert h.model.dof_armature[free] == 0.0  # the root's free joint is left alone
    d["joint_dynamics"] = {"armature": -1.0}
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    with pytest.raises(HandDescriptionError, match="armature"):
        load_hand(path)


def test_inspire_position_control_is_stable_at_the_validation_step() -> None:
    """The Inspire URDF's links weigh grams; without the description's rotor inertia a kp = 5
    position actuator diverges at MuJoCo's 4 ms validation step (NaN accelerations, objects
    flung). Step every actuator to the middle of its range and back: finite and settled."""
    h = load_hand("inspire")
    m = h.model
    m.opt.timestep = 0.004
    m.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    lo, hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
    for target in (0.5 * (lo + hi), lo + 0.1 * (hi - lo)):
        d.ctrl[:] = target
        for _ in range(250):  # 1 s
            mujoco.mj_step(m, d)
        assert np.all(np.isfinite(d.qacc)) and np.all(np.isfinite(d.qpos))
        np.testing.assert_allclose(d.actuator_length, target, atol=0.05)
