"""``--protocol dexgraspbench`` against DexGraspBench's evaluation as its paper and code describe it.

The known answer is a scene built here the way DexGraspBench (commit 1e7a5a6) builds its own,
with MjSpec from the Menagerie Allegro file (kp 5, as DexGraspBench ships it): the hand file's
worldbody attached to a free body welded to a mocap target, every hand geom at solimp
(0.5, 0.99, 1e-4) and solref (0.005, 1), friction (0.6, 0.02) and condim 4 on every geom, targets
stepped through 10 waypoints of 10 steps per stage, then 1.0 N for 500 steps. Our validator with
the preset must end each push with the object where that scene leaves it.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from dexonomy_plugins.dexgraspbench.format import RootConvention
from dexonomy_plugins.validate_mujoco.config import PROTOCOLS, MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.engine import GraspValidator, scene_for
from validate_helpers import allegro_box_grasp

from dexonomy_core.errors import ConfigError
from dexonomy_core.hand import load_hand
from dexonomy_core.so3 import pose_multiply

EDGE = 0.04
FORCES = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
"""The six pushes in our order (:data:`dexonomy_core.records.grasp.DIRECTIONS`)."""


def _slerp_path(p0, p1, n):
    from scipy.spatial.transform import Rotation, Slerp

    slerp = Slerp([0, 1], Rotation.from_quat([p0[3:], p1[3:]], scalar_first=True))
    t = np.linspace(0, 1, n + 1)[1:]
    return np.linspace(p0[:3], p1[:3], n + 1)[1:], slerp(t).as_quat(scalar_first=True)


def _dexgraspbench_final_object_poses(allegro, box, obj_pose, file_qpos):
    """The object pose after each of DexGraspBench's six pushes, in its scene (see the module doc)."""
    spec = mujoco.MjSpec()
    spec.option.timestep = 0.004
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.disableflags = mujoco.mjtDisableBit.mjDSBL_GRAVITY
    hand = mujoco.MjSpec.from_file(str(allegro.source_path))
    for act in hand.actuators:  # DexGraspBench's Allegro: Menagerie's with kp 5
        gain, bias = list(act.gainprm), list(act.biasprm)
        gain[0], bias[1] = 5.0, -5.0
        act.gainprm, act.biasprm = gain, bias
    for g in hand.geoms:
        g.solimp[:3] = [0.5, 0.99, 0.0001]
        g.solref[:2] = [0.005, 1]
    child = spec.worldbody.add_frame().attach_body(hand.worldbody, "child-", "")
    child.add_freejoint(name="hand_freejoint")
    spec.worldbody.add_body(name="mocap_body", mocap=True)
    spec.add_equality(
        type=mujoco.mjtEq.mjEQ_WELD,
        name1="mocap_body",
        name2="child-world",
        objtype=mujoco.mjtObj.mjOBJ_BODY,
        solimp=[0.9, 0.95, 0.001, 0.5, 2],
    )
    weld = spec.equalities[0]
    data = np.zeros(len(weld.data))  # relative pose: from qpos0 (quat 0), torque scale 1
    data[10] = 1.0
    weld.data = data.tolist()
    obj = spec.worldbody.add_body(name="object")
    obj.add_freejoint()
    mesh = spec.add_mesh(name="box")
    mesh.uservert = box.ravel().tolist()
    obj.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="box", density=0.1 / EDGE**3)
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.noslip_iterations = 2
    spec.option.impratio = 10
    for g in spec.geoms:
        g.friction[:2] = [0.6, 0.02]
        g.condim = 4
    spec.add_key()
    m = spec.compile()
    d = mujoco.MjData(m)
    moment = np.zeros((m.nu, m.nv))
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_forward(m, d)
    mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
    to_ctrl = moment[:, 6:-6]
    pre, grasp, squeeze = file_qpos
    finals = []
    for k in range(6):
        m.key_qpos[0] = np.r_[pre, obj_pose]
        m.key_ctrl[0] = to_ctrl @ pre[7:]
        m.key_mpos[0], m.key_mquat[0] = pre[:3], pre[3:7]
        mujoco.mj_resetDataKeyframe(m, d, 0)
        mujoco.mj_forward(m, d)
        for a, b in ((pre, grasp), (grasp, squeeze)):
            pos, quat = _slerp_path(a[:7], b[:7], 10)
            ctrl = np.linspace(to_ctrl @ a[7:], to_ctrl @ b[7:], 11)[1:]
            for j in range(10):
                d.mocap_pos[0], d.mocap_quat[0], d.ctrl[:] = pos[j], quat[j], ctrl[j]
                mujoco.mj_forward(m, d)
                for _ in range(10):
                    mujoco.mj_step(m, d)
        d.xfrc_applied[-1, :3] = 10 * 0.1 * FORCES[k]
        for _ in range(500):
            mujoco.mj_step(m, d)
        finals.append(d.qpos[-7:].copy())
    return np.array(finals)


@pytest.fixture(scope="module")
def allegro_dgb():
    return load_hand("allegro", variant="dexgraspbench")


def test_the_preset_fixes_its_settings_over_given_values() -> None:
    cfg = MujocoValidateConfig(preset="dexgraspbench", force_per_kg=9.8, penetration_poses=("grasp",))
    for key, value in PROTOCOLS["dexgraspbench"].items():
        assert getattr(cfg, key) == value, key
    default = MujocoValidateConfig()  # shares DexGraspBench's physics, keeps stricter checks
    assert (default.root, default.hand_variant, default.object_priority) == ("weld", "dexgraspbench", False)
    assert (default.waypoints, default.force_per_kg) == (10, 10.0)  # its motion and force
    assert (default.check_every, default.penetration_poses) == (1, ("pregrasp", "grasp"))  # our checks
    with pytest.raises(ConfigError, match="preset"):
        from dexonomy_core.plugins import registries

        registries().stages.get_stage("validate", "mujoco")({"preset": "dexgrasbench"})


def test_the_dexgraspbench_variant_is_the_hand_as_dexgraspbench_models_it(allegro_dgb) -> None:
    ours = load_hand("allegro")
    assert np.all(ours.model.dof_armature[6:] == 2e-4) and np.all(allegro_dgb.model.dof_armature[6:] == 0)
    assert ours.model.actuator_forcelimited.all() and not allegro_dgb.model.actuator_forcelimited.any()
    shadow, shadow_dgb = load_hand("shadow"), load_hand("shadow", variant="dexgraspbench")
    assert shadow.model.nu == shadow_dgb.model.nu == 18  # J1 + J2 on one tendon actuator
    assert shadow_dgb.joint_names == shadow.joint_names


def test_a_welded_shadow_root_holds_the_pose_it_is_given() -> None:
    """The weld holds DexGraspBench's frame origin (3.4 cm off the palm) where the target puts it."""
    shadow = load_hand("shadow", variant="dexgraspbench")
    cfg = MujocoValidateConfig(preset="dexgraspbench")
    far = [np.array([[1.0, 1, 1], [1.01, 1, 1], [1, 1.01, 1], [1, 1, 1.01]])]
    scene = scene_for(shadow, far, cfg)
    d = scene.make_data()
    root = np.array([0.1, -0.05, 0.2, math.cos(0.6), math.sin(0.6), 0.0, 0.0])
    scene.set_hand(d, root, np.zeros(scene.n_joints))
    d.ctrl[:] = scene.actuator_targets(np.zeros(scene.n_joints))
    for _ in range(200):
        mujoco.mj_step(scene.model, d)
    palm = d.qpos[scene.root_qpos_adr : scene.root_qpos_adr + 7]
    assert np.linalg.norm(palm[:3] - root[:3]) < 1e-4
    assert abs(abs(float(palm[3:] @ root[3:])) - 1) < 1e-6


def test_each_push_ends_where_dexgraspbenchs_scene_leaves_the_object(allegro_dgb) -> None:
    from validate_helpers import box_vertices

    g = allegro_box_grasp(load_hand("allegro"), edge=EDGE)
    box = box_vertices(EDGE)
    # a world where neither the object nor the hand sits at the origin
    T = np.array([0.05, -0.02, 0.03, math.cos(0.3), 0.0, math.sin(0.3), 0.0])
    obj_pose = pose_multiply(T, g["obj_pose"])
    poses = [np.r_[pose_multiply(T, g[k][:7]), g[k][7:]] for k in ("pregrasp", "grasp", "squeeze")]
    file_qpos = [RootConvention.of_hand(allegro_dgb).to_file(p) for p in poses]
    expected = _dexgraspbench_final_object_poses(allegro_dgb, box, obj_pose, file_qpos)

    cfg = MujocoValidateConfig(preset="dexgraspbench", stop_on_failure=False)
    validator = GraspValidator(scene_for(allegro_dgb, [box], cfg), cfg)
    out = validator.validate(obj_pose, *poses)
    assert out.success, out.reason
    moved = np.linalg.norm(expected[:, :3] - obj_pose[:3], axis=1)
    assert moved.max() > 1e-4  # the pushes move the object: the comparison means something
    # within 0.5 mm of 4.5-9.7 mm (constraint order differs between the two scenes)
    np.testing.assert_allclose(out.final_displacement, moved, atol=5e-4)
    # the test can fail: a kinematic root with object-priority contacts ends 1-5 mm elsewhere
    kinematic = MujocoValidateConfig(
        stop_on_failure=False, early_exit=False, force_per_kg=10.0, root="mocap", root_frame=None,
        object_priority=True, hand_solref=None, hand_solimp=None, hand_self_collision=False, hand_variant=None,
    )  # fmt: skip
    plain = GraspValidator(scene_for(load_hand("allegro"), [box], kinematic), kinematic).validate(
        obj_pose, *poses
    )
    assert np.abs(plain.final_displacement - moved).max() > 1e-3
