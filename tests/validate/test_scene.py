"""The shared scene builder (dexonomy_core.sim) with real hands and real MuJoCo."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from validate_helpers import box_vertices, write_object_folder

from dexonomy_core.errors import ConfigError, ObjectError
from dexonomy_core.sim import ContactOptions, build_scene, friction_preset, load_convex_pieces

ROOT_POSE = np.array([0.01, -0.02, 0.03, 0.9238795, 0.0, 0.3826834, 0.0])  # 45° about y


def test_object_mass_and_inertia_come_from_the_pieces(allegro):
    edge = 0.05
    scene = build_scene(allegro, [box_vertices(edge)])
    m = scene.model
    assert scene.object_mass == pytest.approx(0.1, rel=1e-6)
    assert m.body_inertia[scene.object_body_id] == pytest.approx(np.full(3, 0.1 * edge**2 / 6), rel=1e-5)
    # Two pieces: the mass is still 0.1 kg, split by volume.
    half = box_vertices(edge) * np.array([0.5, 1.0, 1.0])
    shift = np.array([edge / 4, 0.0, 0.0])
    two = build_scene(allegro, [half - shift, half + shift])
    assert two.object_mass == pytest.approx(0.1, rel=1e-6)
    assert len(two.object_geom_ids) == 2


def test_root_pose_is_the_root_body_frame_as_in_the_free_joint_model(allegro):
    """Mocap root and LoadedHand's free joint put every link at the same place."""
    scene = build_scene(allegro, [box_vertices(0.04)])
    assert scene.root_mode == "mocap" and scene.root_mocap_id >= 0
    assert list(scene.joint_names) == list(allegro.joint_names)
    q = np.linspace(0.1, 0.5, scene.n_joints)
    d = scene.make_data()
    scene.set_hand(d, ROOT_POSE, q)
    mujoco.mj_kinematics(scene.model, d)

    ref = allegro.new_data()
    ref.qpos[:7] = ROOT_POSE
    ref.qpos[7:] = q
    mujoco.mj_kinematics(allegro.model, ref)
    for name in ("palm", "ff_tip", "th_tip"):
        np.testing.assert_allclose(d.body(name).xpos, ref.body(name).xpos, atol=1e-9)
        np.testing.assert_allclose(d.body(name).xquat, ref.body(name).xquat, atol=1e-9)


def test_free_root_mode_keeps_a_free_joint(allegro):
    scene = build_scene(allegro, [box_vertices(0.04)], root_mode="free", object_free=False)
    assert scene.root_qpos_adr >= 0 and scene.object_mocap_id >= 0
    d = scene.make_data()
    scene.set_hand(d, ROOT_POSE, np.zeros(scene.n_joints))
    mujoco.mj_kinematics(scene.model, d)
    np.testing.assert_allclose(d.body("palm").xpos, ROOT_POSE[:3], atol=1e-12)


def test_actuator_targets_hold_tendon_driven_joints(shadow_tendon):
    """Menagerie's Shadow couples J1+J2 through tendons: targets = actuator lengths hold the hand at q."""
    scene = build_scene(shadow_tendon, [box_vertices(0.04)])
    assert scene.model.ntendon > 0
    lo, hi = scene.model.jnt_range[scene.hand_qpos_adr].T
    q = lo + 0.4 * (hi - lo)
    # Tendon-coupled J1/J2 joints must be equal-ish for the tendon to hold both: use J1 = J2.
    d = scene.make_data()
    scene.set_hand(d, np.array([0, 0, 0, 1.0, 0, 0, 0]), q)
    scene.set_object_pose(d, np.array([1.0, 1.0, 1.0, 1, 0, 0, 0]))  # far away
    d.ctrl[:] = scene.actuator_targets(q)
    mujoco.mj_forward(scene.model, d)
    np.testing.assert_allclose(d.actuator_length, d.ctrl, atol=1e-12)
    for _ in range(250):
        mujoco.mj_step(scene.model, d)
    assert np.abs(d.actuator_force).max() < 0.05  # at rest near its targets (kp 5)


def test_penetration_and_collision_filtering(allegro):
    scene = build_scene(allegro, [box_vertices(0.04)])
    d = scene.make_data()
    q = np.zeros(scene.n_joints)
    scene.set_hand(d, np.array([0, 0, 0, 1.0, 0, 0, 0]), q)
    scene.set_object_pose(d, np.array([0.5, 0.0, 0.0, 1, 0, 0, 0]))
    assert scene.hand_object_penetration(d) == 0.0
    # Palm box spans x in [-0.0297, 0.0111]: a 4 cm cube centred at x = 0.02 overlaps it ~2.9 cm.
    scene.set_object_pose(d, np.array([0.02, 0.0, -0.05, 1, 0, 0, 0]))
    assert scene.hand_object_penetration(d) == pytest.approx(0.0111 + 0.02 - 0.02, abs=2e-3)
    # Hand geoms never collide with each other by default.
    hg = scene.hand_geom_ids
    m = scene.model
    assert not np.any(m.geom_contype[hg][:, None] & m.geom_conaffinity[hg][None, :])
    selfc = build_scene(allegro, [box_vertices(0.04)], contact=ContactOptions(hand_self_collision=True))
    hg = selfc.hand_geom_ids
    assert np.all(selfc.model.geom_contype[hg][:, None] & selfc.model.geom_conaffinity[hg][None, :])


def test_object_geoms_carry_the_contact_settings(allegro):
    contact = ContactOptions(friction=friction_preset("hard"), condim=4, margin=0.001, gap=0.001)
    scene = build_scene(allegro, [box_vertices(0.04)], contact=contact)
    g = scene.object_geom_ids[0]
    m = scene.model
    assert m.geom_friction[g][:2] == pytest.approx([0.3, 0.002])
    assert m.geom_condim[g] == 4 and m.geom_margin[g] == pytest.approx(0.001)
    assert m.geom_priority[g] > m.geom_priority[scene.hand_geom_ids].max()
    assert m.opt.timestep == pytest.approx(0.004) and m.opt.noslip_iterations == 2
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert np.all(m.opt.gravity == 0)


def test_load_convex_pieces_from_an_object_folder(tmp_path):
    folder = write_object_folder(tmp_path, "cube", [box_vertices(2.0) * 0.5, box_vertices(2.0) * 0.5 + 1.0])
    pieces = load_convex_pieces(folder, scale=0.05)
    assert len(pieces) == 2
    assert np.abs(pieces[0]).max() == pytest.approx(0.025)
    with pytest.raises(ObjectError, match="no convex pieces"):
        load_convex_pieces(tmp_path / "missing", 0.05)
    with pytest.raises(ConfigError, match="scale"):
        load_convex_pieces(folder, -1.0)
    with pytest.raises(ConfigError, match="unknown friction preset"):
        friction_preset("icy")
