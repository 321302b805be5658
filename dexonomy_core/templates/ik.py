"""Inverse kinematics for template authoring (mink): bring named keypoints to target points.

Used to shape a grasp around a virtual object (``dexonomy templates new/edit --ik``, and the
maintenance script that authors the bundled templates). The hand root stays at the identity.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import TemplateError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand


def solve_keypoint_ik(
    hand: LoadedHand,
    targets_root: Mapping[str, np.ndarray],
    q_init: Mapping[str, float] | None = None,
    *,
    iterations: int = 200,
    dt: float = 0.05,
    tolerance_m: float = 5e-4,
) -> tuple[dict[str, float], dict[str, float]]:
    """Joint angles that bring keypoints (or link origins) to target points in the root frame.

    Args:
        hand: the loaded hand.
        targets_root: keypoint name, or link name (its frame's origin) -> (3,) target point,
            metres, root frame.
        q_init: start configuration (default: mid-range of every joint: mink sticks at limits).
        iterations: IK iterations at most.
        dt: integration step of the velocity IK (s).
        tolerance_m: stop when every keypoint is this close.

    Returns:
        (joints by name (radians), residual distance (m) by keypoint).
    """
    import mink
    import mujoco

    keypoints = {k.name: k for k in hand.description.keypoints}
    links = hand.link_names
    unknown = [k for k in targets_root if k not in keypoints and k not in links]
    if unknown:
        raise TemplateError(
            f"unknown keypoint or link {', '.join(map(repr, unknown))} for the IK",
            f"valid keypoints: {', '.join(keypoints)}; or a link: {', '.join(links)}",
        )
    bad = [k for k, v in targets_root.items() if np.shape(v) != (3,) or not np.all(np.isfinite(v))]
    if bad:
        raise TemplateError(
            f"IK target of {', '.join(bad)} is not three finite numbers", "give x,y,z in metres"
        )
    spec = hand.spec.copy()
    root = spec.body(hand.root_body)
    for j in list(root.joints):
        if j.type == mujoco.mjtJoint.mjJNT_FREE:
            spec.delete(j)
    for name in targets_root:
        if name in keypoints:
            spec.body(keypoints[name].link).add_site(name=f"ik_{name}", pos=list(keypoints[name].point))
        else:
            spec.body(name).add_site(name=f"ik_{name}", pos=[0.0, 0.0, 0.0])
    model = spec.compile()
    q0 = np.array(model.qpos0)
    names = [model.joint(j).name for j in range(model.njnt)]
    for j, name in enumerate(names):
        adr = model.jnt_qposadr[j]
        if q_init and name in q_init:
            q0[adr] = q_init[name]
        elif model.jnt_limited[j]:
            q0[adr] = float(np.mean(model.jnt_range[j]))
    config = mink.Configuration(model, q0)
    tasks: list[Any] = []
    for name, target in targets_root.items():
        task = mink.FrameTask(f"ik_{name}", "site", position_cost=1.0, orientation_cost=0.0)
        task.set_target(mink.SE3.from_translation(np.asarray(target, float)))
        tasks.append(task)
    posture = mink.PostureTask(model, cost=1e-3)
    posture.set_target(q0)
    if model.neq:  # coupled joints (the Inspire's mimic equalities) stay coupled
        tasks.append(mink.EqualityConstraintTask(model, cost=100.0))
    limits = [mink.ConfigurationLimit(model)]
    data = config.data
    for _ in range(iterations):
        vel = mink.solve_ik(config, [*tasks, posture], dt, solver="daqp", damping=1e-3, limits=limits)
        config.integrate_inplace(vel, dt)
        errs = [np.linalg.norm(data.site(f"ik_{n}").xpos - targets_root[n]) for n in targets_root]
        if max(errs) < tolerance_m:
            break
    joints = {name: float(config.q[model.jnt_qposadr[j]]) for j, name in enumerate(names)}
    residual = {n: float(np.linalg.norm(data.site(f"ik_{n}").xpos - targets_root[n])) for n in targets_root}
    return joints, residual
