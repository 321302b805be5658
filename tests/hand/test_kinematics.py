"""Pinocchio kinematics against MuJoCo on every registered hand (and a raw Menagerie model).

The reference is MuJoCo itself: ``mj_kinematics`` for link poses, ``mj_jac`` for point Jacobians,
on 100 seeded random configurations and root poses per hand; agreement within 1e-9.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.errors import HandDescriptionError, UnknownNameError

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("pinocchio")

from dexonomy_core.hand.kinematics import HandKinematics  # noqa: E402
from dexonomy_core.so3 import (  # noqa: E402
    matrix_to_quat,
    pose_to_matrix,
    quat_to_matrix,
    wxyz_to_xyzw,
    xyzw_to_wxyz,
)

TOL = 1e-9
N_CONFIGS = 100


def _registered_hands() -> list[str]:
    try:
        from dexonomy_core.plugins import registries

        return list(registries().hands.names())
    except Exception:  # the hand registry is not there yet: only the raw Menagerie case runs
        return []


HAND_CASES = [*_registered_hands(), "menagerie:leap_hand"]


def menagerie_with_freejoint(robot: str, out_dir: Path) -> Path:
    """Menagerie ``robot`` right hand with a free joint on its top body, saved as MJCF."""
    mujoco_menagerie = pytest.importorskip("mujoco_menagerie")
    try:
        source = Path(mujoco_menagerie.get(robot).xml("right_hand"))
    except Exception as exc:  # no offline copy and no network
        pytest.skip(f"Menagerie {robot} not available: {exc}")
    spec = mujoco.MjSpec.from_file(str(source))
    spec.meshdir = str((source.parent / spec.meshdir).resolve())
    spec.worldbody.bodies[0].add_freejoint()
    spec.compile()
    path = out_dir / f"{robot}.xml"
    path.write_text(spec.to_xml())
    return path


@pytest.fixture(scope="module", params=HAND_CASES)
def case(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> tuple[HandKinematics, object]:
    """(kinematics, MuJoCo model it must agree with)."""
    name = request.param
    if name.startswith("menagerie:"):
        path = menagerie_with_freejoint(name.split(":", 1)[1], tmp_path_factory.mktemp("mjcf"))
        kin = HandKinematics(path)
        return kin, kin.mj_model
    from dexonomy_core.hand import load_hand

    hand = load_hand(name)
    return HandKinematics.from_loaded_hand(hand), hand.model


def _random_root_poses(n: int, rng: np.random.Generator) -> np.ndarray:
    quat = rng.normal(size=(n, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return np.concatenate([rng.uniform(-0.5, 0.5, size=(n, 3)), quat], axis=1)


def test_joint_names_and_limits_follow_mujoco(case: tuple[HandKinematics, object]) -> None:
    kin, model = case
    hinge_or_slide = [
        j
        for j in range(model.njnt)  # type: ignore[attr-defined]
        if int(model.jnt_type[j]) != int(mujoco.mjtJoint.mjJNT_FREE)  # type: ignore[attr-defined]
    ]
    assert kin.joint_names == [model.joint(j).name for j in hinge_or_slide]  # type: ignore[attr-defined]
    for i, j in enumerate(hinge_or_slide):
        if model.jnt_limited[j]:  # type: ignore[attr-defined]
            np.testing.assert_array_equal([kin.lower[i], kin.upper[i]], model.jnt_range[j])  # type: ignore[attr-defined]
        else:
            assert kin.lower[i] == -np.inf and kin.upper[i] == np.inf
    assert kin.link_names[0] == kin.root_body
    assert len(kin.link_names) == kin.n_links and kin.n_joints == len(kin.joint_names)


def test_matches_mujoco_on_100_random_configurations(case: tuple[HandKinematics, object]) -> None:
    kin, model = case
    rng = np.random.default_rng(1234)
    q = kin.sample_q(N_CONFIGS, rng)
    root = _random_root_poses(N_CONFIGS, rng)
    body_ids = [model.body(n).id for n in kin.link_names]  # type: ignore[attr-defined]
    p_link = rng.uniform(-0.02, 0.02, size=(len(body_ids), 3))  # one point on every link

    poses = kin.link_poses(q, root)
    poses_root = kin.link_poses(q)
    pts = kin.points(q, kin.link_names, p_link, root)
    pts_root = kin.points(q, kin.link_names, p_link)
    jac = kin.point_jacobians(q, kin.link_names, p_link, root, with_root=True)
    jac_world = kin.point_jacobians(q, kin.link_names, p_link, root)
    jac_root = kin.point_jacobians(q, kin.link_names, p_link)
    spatial = kin.frame_jacobians(q, kin.link_names)
    assert poses.shape == (N_CONFIGS, kin.n_links, 4, 4)
    assert pts.shape == (N_CONFIGS, kin.n_links, 3)
    assert jac.shape == (N_CONFIGS, kin.n_links, 3, 6 + kin.n_joints)
    assert jac_root.shape == (N_CONFIGS, kin.n_links, 3, kin.n_joints)

    data = mujoco.MjData(model)
    dofs = np.r_[np.arange(6), kin.mujoco_dof_indices()]
    jacp = np.zeros((3, model.nv))  # type: ignore[attr-defined]
    jacr = np.zeros((3, model.nv))  # type: ignore[attr-defined]
    worst = {"pose": 0.0, "point": 0.0, "jac": 0.0, "jac_rot": 0.0, "root": 0.0}
    for i in range(N_CONFIGS):
        kin.fill_mujoco_qpos(data.qpos, q[i], root[i])
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        xmat = data.xmat[body_ids].reshape(-1, 3, 3)
        worst["pose"] = max(
            worst["pose"],
            np.abs(poses[i, :, :3, 3] - data.xpos[body_ids]).max(),
            np.abs(poses[i, :, :3, :3] - xmat).max(),
        )
        R_wr = quat_to_matrix(root[i, 3:])
        for k, b in enumerate(body_ids):
            p_world = data.xpos[b] + xmat[k] @ p_link[k]
            worst["point"] = max(worst["point"], np.abs(pts[i, k] - p_world).max())
            mujoco.mj_jac(model, data, jacp, jacr, p_world, b)
            worst["jac"] = max(worst["jac"], np.abs(jac[i, k] - jacp[:, dofs]).max())
            worst["jac"] = max(worst["jac"], np.abs(jac_world[i, k] - jacp[:, dofs[6:]]).max())
            # Root-frame results are the world ones seen from the root.
            worst["root"] = max(
                worst["root"],
                np.abs(R_wr @ jac_root[i, k] - jacp[:, dofs[6:]]).max(),
                np.abs(R_wr @ pts_root[i, k] + root[i, :3] - p_world).max(),
                np.abs(
                    R_wr @ spatial[i, k, :3]
                    - kin.point_jacobians(q[i], [kin.link_names[k]], [[0, 0, 0]], root[i])[0, 0]
                ).max(),
            )
            worst["jac_rot"] = max(
                worst["jac_rot"], np.abs(R_wr @ spatial[i, k, 3:] - jacr[:, dofs[6:]]).max()
            )
        T_world_root = pose_to_matrix(root[i])
        worst["root"] = max(worst["root"], np.abs(T_world_root @ poses_root[i] - poses[i]).max())
    assert max(worst.values()) < TOL, worst


def test_point_jacobian_matches_finite_differences(case: tuple[HandKinematics, object]) -> None:
    kin, _ = case
    rng = np.random.default_rng(7)
    q = kin.sample_q(1, rng)[0]
    links = [kin.link_names[-1], kin.link_names[len(kin.link_names) // 2]]
    p_link = rng.uniform(-0.01, 0.01, size=(2, 3))
    jac = kin.point_jacobians(q, links, p_link)[0]
    eps = 1e-6
    fd = np.empty_like(jac)
    for j in range(kin.n_joints):
        dq = np.zeros(kin.n_joints)
        dq[j] = eps
        fd[:, :, j] = (kin.points(q + dq, links, p_link)[0] - kin.points(q - dq, links, p_link)[0]) / (
            2 * eps
        )
    np.testing.assert_allclose(jac, fd, atol=1e-8)


def test_quaternion_helpers_round_trip() -> None:
    rng = np.random.default_rng(3)
    quat = rng.normal(size=(50, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    quat[quat[:, 0] < 0] *= -1
    np.testing.assert_allclose(xyzw_to_wxyz(wxyz_to_xyzw(quat)), quat)
    assert wxyz_to_xyzw(np.array([1.0, 2, 3, 4])).tolist() == [2, 3, 4, 1]
    rot = quat_to_matrix(quat)
    np.testing.assert_allclose(matrix_to_quat(rot), quat, atol=1e-12)
    for qi, Ri in zip(quat[:5], rot[:5], strict=True):
        ref = np.zeros(9)
        mujoco.mju_quat2Mat(ref, qi)
        np.testing.assert_allclose(Ri, ref.reshape(3, 3), atol=1e-15)
    np.testing.assert_allclose(
        rot @ rot.transpose(0, 2, 1), np.broadcast_to(np.eye(3), rot.shape), atol=1e-12
    )
    # Pinocchio takes x, y, z, w: the same rotation after the boundary conversion.
    import pinocchio as pin

    xyzw = wxyz_to_xyzw(quat[0])
    pin_rot = pin.Quaternion(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).toRotationMatrix()
    np.testing.assert_allclose(pin_rot, rot[0], atol=1e-15)


def test_bad_input_is_reported(case: tuple[HandKinematics, object], tmp_path: Path) -> None:
    kin, _ = case
    with pytest.raises(ValueError, match=r"give \(N, "):
        kin.link_poses(np.zeros((2, kin.n_joints + 1)))
    with pytest.raises(UnknownNameError, match="valid links"):
        kin.points(np.zeros(kin.n_joints), ["no_such_link"], [[0, 0, 0]])
    with pytest.raises(ValueError, match="one link per point"):
        kin.points(np.zeros(kin.n_joints), [kin.root_body], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="needs root_pose"):
        kin.point_jacobians(np.zeros(kin.n_joints), [kin.root_body], [[0, 0, 0]], with_root=True)
    with pytest.raises(HandDescriptionError, match="does not exist"):
        HandKinematics(tmp_path / "missing.xml")


def test_unsupported_roots_are_rejected(tmp_path: Path) -> None:
    xml = """<mujoco><worldbody><body name="arm" pos="0 0 .3" quat="0 1 0 0"><joint name="j0" type="hinge"/>
    <geom size=".01"/><body name="hand" pos="0 0 .1"><joint name="j1" type="hinge" axis="0 1 0"/>
    <geom size=".01"/><body name="tip" pos="0 0 .05"><geom size=".01"/></body></body>
    </body></worldbody></mujoco>"""
    path = tmp_path / "arm.xml"
    path.write_text(xml)
    with pytest.raises(HandDescriptionError, match="not a direct child of <worldbody>"):
        HandKinematics(path, root_body="hand")
    with pytest.raises(HandDescriptionError, match="has joints \\['j0'\\] besides a free joint"):
        HandKinematics(path)
    # Without the root's hinge the fixed root is fine: poses are in its frame, its own pose dropped.
    path.write_text(xml.replace('<joint name="j0" type="hinge"/>', ""))
    kin = HandKinematics(path)
    assert kin.root_body == "arm" and kin.joint_names == ["j1"] and kin.link_names == ["arm", "hand", "tip"]
    tip = kin.points(np.array([[np.pi / 2]]), ["tip"], [[0.0, 0.0, 0.0]])[0, 0]
    np.testing.assert_allclose(tip, [0.05, 0.0, 0.1], atol=1e-15)
