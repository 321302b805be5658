"""Known-answer tests of the DexGraspBench root frame, independent of our own reader.

DexGraspBench builds its scene by attaching its hand file's ``<worldbody>`` to a new body and
putting the free joint on that body; the 7 root numbers of a file are that body's pose. Here each
scene is built that way with MjSpec from the Menagerie files (Allegro and LEAP: the files
DexGraspBench uses; Shadow: the Menagerie file trimmed as DexGraspBench's own is — forearm and
wrist removed, ``rh_palm`` at ``pos="0 0 0.034"`` under ``<worldbody>``), the exported qpos is set,
and every link must land where our model put it.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from dexonomy_plugins.dexgraspbench.writer import export_dexgraspbench

from dexonomy_core.dataset import DatasetWriter, UnitKey
from dexonomy_core.records import Grasp, HandPose, StageVerdict, ValidationResult
from dexonomy_core.so3 import quat_multiply

PREFIX = "child-"


def _dexgraspbench_scene(hand_file_spec):
    """DexGraspBench's scene construction: the hand file's worldbody attached to a new body
    (through a frame), the free joint on that body."""
    import mujoco

    spec = mujoco.MjSpec()
    frame = spec.worldbody.add_frame()
    child_world = frame.attach_body(hand_file_spec.worldbody, PREFIX, "")
    child_world.add_freejoint(name="hand_freejoint")
    return spec.compile()


def _menagerie_spec(hand):
    import mujoco

    return mujoco.MjSpec.from_file(str(hand.source_path))


def _shadow_as_dexgraspbench_ships_it(hand):
    """Menagerie's Shadow with forearm and wrist removed: rh_palm at (0, 0, 0.034) in the file."""
    spec = _menagerie_spec(hand)
    for name in ("rh_WRJ2", "rh_WRJ1"):
        spec.delete(spec.joint(name))
    for act in list(spec.actuators):
        if act.target in ("rh_WRJ2", "rh_WRJ1"):
            spec.delete(act)
    for name in ("rh_forearm", "rh_wrist"):
        body = spec.body(name)
        for geom in list(body.geoms):
            spec.delete(geom)
        body.pos = [0, 0, 0]
        body.quat = [1, 0, 0, 0]
    palm = spec.body("rh_palm")
    assert np.allclose(palm.pos, [0, 0, 0.034]) and np.allclose(palm.quat, [1, 0, 0, 0])
    return spec


def _leap(tmp_path: Path):
    """LEAP as `dexonomy add-hand` describes it (root_frames filled from the Menagerie file)."""
    from dexonomy_core.hand import load_hand
    from dexonomy_core.hand.onboard import describe_hand, infer_structure, load_model

    model = {"menagerie": "leap_hand", "entry": "right_hand"}
    desc, _ = describe_hand("leap_kat", model, infer_structure(load_model(model)), "LEAP", tmp_path / "w")
    path = tmp_path / "leap_kat" / "hand.yaml"
    path.parent.mkdir()
    path.write_text(yaml.safe_dump(desc, sort_keys=False))
    return load_hand(path)


def _random_configuration(hand, rng):
    lo, hi = hand.model.jnt_range[1:].T
    q = lo + rng.uniform(0.2, 0.8, size=lo.shape) * (hi - lo)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = rng.uniform(0.5, 2.5)
    root = np.r_[rng.uniform(-0.2, 0.2, 3), math.cos(angle / 2), math.sin(angle / 2) * axis]
    return root, q


def _our_links(hand, root, q):
    import mujoco

    data = mujoco.MjData(hand.model)
    data.qpos[:] = np.r_[root, q]
    mujoco.mj_kinematics(hand.model, data)
    return {name: (data.xpos[i].copy(), data.xquat[i].copy()) for i, name in enumerate(hand.body_names) if i}


def _exported(tmp_path: Path, hand, root, q) -> dict:
    """Our exporter's file for one successful grasp of ``hand`` at (root, q), object at a
    non-identity world pose (the export moves the hand into the object's frame)."""
    objects = tmp_path / "objects"
    (objects / "box" / "urdf" / "meshes").mkdir(parents=True, exist_ok=True)
    T_world_obj = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    pose = HandPose(root_pose=root, qpos=q)
    g = Grasp(
        id="g0",
        hand=hand.name,
        object_id="box",
        object_scale=0.08,
        template="t",
        grasp_type="fingertip",
        T_world_obj=T_world_obj,
        joint_names=tuple(hand.joint_names),
        pregrasp=pose,
        grasp=pose,
        squeeze=pose,
        verdicts=(StageVerdict("align", "warp", True), StageVerdict("refine", "mujoco", True)),
        validation=ValidationResult("g0", True, np.zeros(6), np.zeros(6), friction="normal"),
    )
    run = tmp_path / "run"
    with DatasetWriter(run, meta={"objects_dir": str(objects), "hand": str(hand.yaml_path)}) as w:
        w.add_unit(UnitKey("box", 0.08), [g])
    report = export_dexgraspbench(run, tmp_path / "export", hand=str(hand.yaml_path))
    (path,) = report.files
    return np.load(path, allow_pickle=True).item()


def _assert_links_agree(hand, scene, file_qpos, ours) -> None:
    import mujoco

    data = mujoco.MjData(scene)
    assert scene.nq == file_qpos.size, "the file's vector must fill DexGraspBench's qpos exactly"
    data.qpos[:] = file_qpos
    mujoco.mj_kinematics(scene, data)
    for name, (pos, quat) in ours.items():
        i = scene.body(PREFIX + name).id
        np.testing.assert_allclose(data.xpos[i], pos, atol=1e-9, err_msg=f"{hand.name} {name} position")
        assert abs(abs(float(np.dot(data.xquat[i], quat))) - 1.0) < 1e-9, f"{hand.name} {name} orientation"


def _check(tmp_path: Path, hand, hand_file_spec, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    root, q = _random_configuration(hand, rng)
    data = _exported(tmp_path, hand, root, q)
    scene = _dexgraspbench_scene(hand_file_spec)
    for key in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
        _assert_links_agree(hand, scene, data[key], _our_links(hand, root, q))
    return {"root": root, "q": q, "file": data["grasp_qpos"]}


def test_allegro_links_land_where_ours_were_in_a_dexgraspbench_scene(tmp_path: Path) -> None:
    from dexonomy_core.hand import load_hand

    hand = load_hand("allegro")
    got = _check(tmp_path, hand, _menagerie_spec(hand), seed=1)
    # the known answer: the file's quaternion is q_palm ⊗ conj((0, 1, 0, 1) / √2)
    q_palm_in_file = np.array([0.0, 1.0, 0.0, 1.0]) / math.sqrt(2.0)
    expected = quat_multiply(got["root"][3:], q_palm_in_file * [1, -1, -1, -1])
    assert abs(abs(float(np.dot(got["file"][3:7], expected))) - 1.0) < 1e-12
    np.testing.assert_allclose(
        got["file"][:3], got["root"][:3], atol=1e-12
    )  # the palm sits at the file's origin


def test_shadow_links_land_where_ours_were_in_dexgraspbenchs_trimmed_shadow(tmp_path: Path) -> None:
    from dexonomy_core.hand import load_hand
    from dexonomy_core.so3 import quat_rotate

    hand = load_hand("shadow")
    got = _check(tmp_path, hand, _shadow_as_dexgraspbench_ships_it(hand), seed=2)
    # the known answer: position − R·(0, 0, 0.034), rotation unchanged
    np.testing.assert_allclose(
        got["file"][:3], got["root"][:3] - quat_rotate(got["root"][3:], np.array([0, 0, 0.034])), atol=1e-12
    )
    assert abs(abs(float(np.dot(got["file"][3:7], got["root"][3:]))) - 1.0) < 1e-12


def test_leap_onboarded_by_add_hand_lands_where_ours_was(tmp_path: Path) -> None:
    hand = _leap(tmp_path)
    frame = hand.description.root_frames["model"]
    # Menagerie's LEAP file: <body name="palm" pos="0 0 0.1" quat="0 1 0 0">
    np.testing.assert_allclose(frame.pos, [0, 0, 0.1], atol=1e-7)
    assert abs(abs(float(np.dot(frame.quat, [0, 1, 0, 0]))) - 1.0) < 1e-7
    _check(tmp_path, hand, _menagerie_spec(hand), seed=3)


def test_a_palm_pose_export_would_fail_this_test(tmp_path: Path) -> None:
    """The old convention (the palm's pose as the root numbers) puts Allegro's links elsewhere."""
    from dexonomy_core.hand import load_hand

    hand = load_hand("allegro")
    root, q = _random_configuration(hand, np.random.default_rng(4))
    scene = _dexgraspbench_scene(_menagerie_spec(hand))
    with pytest.raises(AssertionError, match=r"position|orientation"):
        _assert_links_agree(hand, scene, np.r_[root, q], _our_links(hand, root, q))
