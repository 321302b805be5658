"""The validation protocol on one compiled scene: trajectory, six external forces, verdict.

Protocol (docs/protocol.md, paper §IV-D): a free 0.1 kg object, the hand root following a mocap
target (welded to it by default, or kinematic) and its joints driven by position actuators along
pre-grasp → grasp → squeeze;
then, from that state, an external force of ``mass × force_per_kg`` N (1 N by default) along each of the world's ±x, ±y,
±z for 2 s (the stage and ``dexonomy validate RUN`` pose each grasp in its object's frame first,
as the reference does: :meth:`~dexonomy_plugins.validate_mujoco.batch.ValidationJob.in_object_frame`).
The grasp succeeds iff, in every direction and at every step while the force acts, the object
origin stays within 5 cm of its initial position and its orientation within 15° of the
initial one. A penetration deeper than 1 cm (hand–object, or hand–hand) at a checked pose fails
the grasp before any simulation.

Speed: the scene is compiled once (:func:`dexonomy_core.sim.build_scene`) and reused; the
trajectory, shared by the six directions, is simulated once and its full integration state is
restored (``mj_setState``) for each direction, which is bit-for-bit the same as re-simulating
it; the first failed direction ends the test; a direction whose object is at rest with a safe
projected motion ends early (configurable; :meth:`GraspValidator.validate_naive` is the plain
reference the benchmark compares against).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import DIRECTIONS, ValidationResult
from dexonomy_core.so3 import quat_normalize

if TYPE_CHECKING:
    from dexonomy_core.sim.scene import Scene

POSES = ("pregrasp", "grasp", "squeeze")

_UNIT = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64)
"""(6, 3) unit force directions in :data:`DIRECTIONS` order, world frame."""


@dataclass
class ValidationOutcome:
    """What the validator measured for one grasp.

    Attributes:
        success: the object stayed within the limits in every direction.
        reason: one line saying why it failed (``""`` on success).
        filter: the failed criterion: ``"penetration"``, ``"displacement"``, ``"rotation"``,
            ``"unstable"`` (``""`` on success).
        failed_direction: the direction that failed (``""`` if none or penetration).
        displacement: (6,) float64, metres: largest object displacement from its initial
            position under each force, over the simulated part (NaN: not simulated).
        rotation: (6,) float64, radians: largest rotation from the initial orientation (NaN as above).
        final_displacement: (6,) float64, metres: displacement at the end of the simulated part.
        early_exit: (6,) bool: the direction ended early at rest.
        penetration: (3,) float64, metres: deepest hand–object penetration at the pre-grasp,
            grasp and squeeze poses.
        approach_displacement: metres the object moved during the trajectory (before any force).
        steps: simulation steps run (trajectory once + every direction).
        seconds: wall time, s.
        cpu_seconds: CPU time of this process, s.
    """

    success: bool
    reason: str = ""
    filter: str = ""
    failed_direction: str = ""
    displacement: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    rotation: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    final_displacement: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    early_exit: np.ndarray = field(default_factory=lambda: np.zeros(6, dtype=bool))
    penetration: np.ndarray = field(default_factory=lambda: np.full(3, np.nan))
    approach_displacement: float = float("nan")
    steps: int = 0
    seconds: float = 0.0
    cpu_seconds: float = 0.0

    def to_record(self, grasp_id: str, friction: str, *, timing: bool = True) -> ValidationResult:
        """The project's :class:`~dexonomy_core.records.ValidationResult`.

        Args:
            grasp_id: the grasp's id.
            friction: friction setting name.
            timing: record the wall time (``False``: NaN, so that equal inputs give equal records).
        """
        pen = self.penetration[np.isfinite(self.penetration)]
        return ValidationResult(
            id=grasp_id,
            success=self.success,
            displacement=self.displacement,
            rotation=self.rotation,
            reason=self.reason,
            friction=friction,
            penetration=float(pen.max()) if pen.size else float("nan"),
            sim_steps=self.steps,
            seconds=self.seconds if timing else float("nan"),
        )

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON types."""
        return {
            "success": self.success,
            "reason": self.reason,
            "filter": self.filter,
            "failed_direction": self.failed_direction,
            "displacement": self.displacement.tolist(),
            "rotation": self.rotation.tolist(),
            "final_displacement": self.final_displacement.tolist(),
            "early_exit": self.early_exit.tolist(),
            "penetration": self.penetration.tolist(),
            "approach_displacement": self.approach_displacement,
            "steps": self.steps,
            "seconds": self.seconds,
            "cpu_seconds": self.cpu_seconds,
        }


def _slerp(q0: np.ndarray, q1: np.ndarray, t: float) -> np.ndarray:
    """Spherical interpolation of unit w,x,y,z quaternions (shortest arc)."""
    dot = float(q0 @ q1)
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        q = q0 + t * (q1 - q0)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    s = math.sin(theta)
    return (math.sin((1 - t) * theta) * q0 + math.sin(t * theta) * q1) / s


def trajectory_waypoints(
    poses: list[tuple[np.ndarray, np.ndarray]], targets: np.ndarray, config: MujocoValidateConfig
) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, int]]:
    """The pre-grasp → grasp → squeeze trajectory as waypoints, in order: (root target position
    (3,), root target quaternion (4,), actuator targets (nu,), steps it is held).

    Args:
        poses: the three (root pose (7,), joints (n,)) hand poses.
        targets: (3, nu) actuator targets of the three poses (``Scene.actuator_targets``).
        config: ``segment_steps`` and ``waypoints`` (0: a new target every step).
    """
    n = config.segment_steps
    waypoints = config.waypoints or n
    hold = n // waypoints
    out = []
    for seg in range(len(poses) - 1):
        (r0, _), (r1, _) = poses[seg], poses[seg + 1]
        t0, t1 = targets[seg], targets[seg + 1]
        for j in range(1, waypoints + 1):
            a = j / waypoints
            out.append(
                ((1 - a) * r0[:3] + a * r1[:3], _slerp(r0[3:], r1[3:], a), (1 - a) * t0 + a * t1, hold)
            )
    return out


class GraspValidator:
    """Validate grasps in one compiled scene (one hand, one object at one scale).

    Args:
        scene: a scene from :func:`dexonomy_core.sim.build_scene` with a mocap hand root and a
            free object whose mass and friction match ``config`` (:func:`scene_for` builds one).
        config: protocol and speed-up settings.
    """

    def __init__(self, scene: Scene, config: MujocoValidateConfig | None = None) -> None:
        import mujoco

        self.scene = scene
        self.config = config or MujocoValidateConfig()
        if scene.root_mode not in ("mocap", "weld") or not scene.object_free:
            raise ConfigError(
                "the validation scene needs a mocap (or welded) hand root and a free object",
                "build it with build_scene(hand, pieces) (the defaults)",
            )
        self.model = scene.model
        self.data = mujoco.MjData(self.model)
        self._state_kind = mujoco.mjtState.mjSTATE_INTEGRATION
        self._state = np.empty(mujoco.mj_stateSize(self.model, self._state_kind))
        self._force = scene.object_mass * self.config.force_per_kg
        self._force_steps = round(self.config.duration_s / self.model.opt.timestep)

    # ------------------------------------------------------------------ inputs

    def _split(self, qpos: np.ndarray, label: str) -> tuple[np.ndarray, np.ndarray]:
        qpos = np.asarray(qpos, dtype=np.float64)
        n = self.scene.n_joints
        if qpos.shape != (7 + n,) or not np.isfinite(qpos).all():
            raise ConfigError(
                f"{label} has shape {qpos.shape} (or non-finite values), expected ({7 + n},)",
                f"pass the root pose (position + quaternion w,x,y,z) then the {n} joints in MuJoCo order",
            )
        root = qpos[:7].copy()
        root[3:] = quat_normalize(root[3:])
        return root, qpos[7:]

    def penetrations(self, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
        """(3,) deepest hand–object penetration (m) at each pose, object at ``obj_pose``."""
        return self._penetrations(obj_pose, poses)[0]

    def _penetrations(
        self, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Deepest hand–object and hand–hand penetration (m) at each pose, (3,) each."""
        d = self.data
        ho = np.zeros(len(poses))
        hh = np.zeros(len(poses))
        for i, (root, q) in enumerate(poses):
            self.scene.set_hand(d, root, q)
            self.scene.set_object_pose(d, obj_pose)
            ho[i] = self.scene.hand_object_penetration(d)
            hh[i] = self.scene.hand_self_penetration(d)
        return ho, hh

    # ------------------------------------------------------------------ simulation pieces

    def start(self, d: Any, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
        """Reset ``d`` (this scene's data) to the test's start: the hand at the pre-grasp, the
        object at ``obj_pose``; returns the (3, nu) actuator targets of the three poses."""
        import mujoco

        mujoco.mj_resetData(self.model, d)
        targets = self.scene.actuator_targets(np.stack([q for _, q in poses]))
        self.scene.set_hand(d, poses[0][0], poses[0][1])
        self.scene.set_object_pose(d, obj_pose)
        return targets

    def _trajectory(self, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]) -> int:
        """Reset, then pre-grasp → grasp → squeeze (+ settle) without external force; returns steps."""
        import mujoco

        m, d, scene = self.model, self.data, self.scene
        targets = self.start(d, obj_pose, poses)
        d.ctrl[:] = targets[0]
        mujoco.mj_forward(m, d)
        mocap = scene.root_mocap_id
        steps = 0
        for pos, quat, ctrl, hold in trajectory_waypoints(poses, targets, self.config):
            d.mocap_pos[mocap] = pos
            d.mocap_quat[mocap] = quat
            d.ctrl[:] = ctrl
            if self.config.waypoints:
                mujoco.mj_forward(m, d)  # as DexGraspBench does at each waypoint
            for _ in range(hold):
                mujoco.mj_step(m, d)
            steps += hold
        for _ in range(self.config.settle_steps):
            mujoco.mj_step(m, d)
        return steps + self.config.settle_steps

    def _direction(
        self, k: int, p0: np.ndarray, q0: np.ndarray, *, early: bool, stop_exceeded: bool = True
    ) -> tuple[float, float, float, bool, int, bool]:
        """Apply force ``k`` from the current state; returns (max disp, max rot, final disp,
        early exit, steps, stable)."""
        import mujoco

        m, d, cfg = self.model, self.data, self.config
        body = self.scene.object_body_id
        a = self.scene.object_qpos_adr
        v = self.scene.object_dof_adr
        d.xfrc_applied[:] = 0.0
        d.xfrc_applied[body, :3] = _UNIT[k] * self._force
        max_d2 = cfg.max_displacement_m**2
        cos_half = math.cos(cfg.max_rotation_rad / 2)
        qpos, qvel = d.qpos, d.qvel
        dt = m.opt.timestep
        min_steps = round(cfg.rest_min_s / dt)
        window = max(1, round(cfg.rest_window_s / dt))
        check = max(1, window // 4)
        lin2 = cfg.rest_linear_speed**2
        ang2 = cfg.rest_angular_speed**2
        safe_d = cfg.rest_safety * cfg.max_displacement_m
        safe_r = cfg.rest_safety * cfg.max_rotation_rad
        bad_qacc = mujoco.mjtWarning.mjWARN_BADQACC
        warned = d.warning[bad_qacc].number
        worst_d2 = 0.0
        worst_dot = 1.0
        rest_since = -1
        total = self._force_steps
        every = cfg.check_every
        for i in range(1, total + 1):
            mujoco.mj_step(m, d)
            if every > 1 and i % every and i != total:  # the pose is checked every `every` steps
                if qpos[a] != qpos[a]:
                    return math.nan, math.nan, math.nan, False, i, False
                continue
            dx = qpos[a] - p0[0]
            dy = qpos[a + 1] - p0[1]
            dz = qpos[a + 2] - p0[2]
            d2 = dx * dx + dy * dy + dz * dz
            dot = abs(qpos[a + 3] * q0[0] + qpos[a + 4] * q0[1] + qpos[a + 5] * q0[2] + qpos[a + 6] * q0[3])
            if d2 > worst_d2:
                worst_d2 = d2
            if dot < worst_dot:
                worst_dot = dot
            if d2 != d2:  # NaN: the simulation blew up
                return math.nan, math.nan, math.nan, False, i, False
            if stop_exceeded and (d2 > max_d2 or dot < cos_half):
                if d.warning[bad_qacc].number > warned:  # MuJoCo reset the state after a divergence
                    return math.nan, math.nan, math.nan, False, i, False
                return self._finish(worst_d2, worst_dot, d2, False, i)
            if early and i >= min_steps and i % check == 0:
                vel = qvel[v : v + 6]
                vl2 = vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]
                va2 = vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]
                if vl2 < lin2 and va2 < ang2:
                    if rest_since < 0:
                        rest_since = i
                    if i - rest_since >= window:
                        remaining = (total - i) * dt
                        rot = 2.0 * math.acos(min(1.0, worst_dot))
                        if (
                            math.sqrt(worst_d2) + math.sqrt(vl2) * remaining <= safe_d
                            and rot + math.sqrt(va2) * remaining <= safe_r
                        ):
                            return self._finish(worst_d2, worst_dot, d2, True, i)
                else:
                    rest_since = -1
        if d.warning[bad_qacc].number > warned:
            return math.nan, math.nan, math.nan, False, total, False
        return self._finish(worst_d2, worst_dot, d2, False, total)

    def _finish(
        self, worst_d2: float, worst_dot: float, d2: float, early: bool, steps: int
    ) -> tuple[float, float, float, bool, int, bool]:
        rot = 2.0 * math.acos(min(1.0, worst_dot))
        return math.sqrt(worst_d2), rot, math.sqrt(d2), early, steps, True

    # ------------------------------------------------------------------ the protocol

    def inputs(
        self,
        obj_pose: np.ndarray,
        pregrasp_qpos: np.ndarray,
        grasp_qpos: np.ndarray,
        squeeze_qpos: np.ndarray,
    ) -> tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray]]]:
        """The checked, normalised object pose and the three (root, joints) hand poses
        (arguments as :meth:`validate`); raises ConfigError on a wrong shape or a non-finite value."""
        obj_pose = np.asarray(obj_pose, dtype=np.float64)
        if obj_pose.shape != (7,) or not np.isfinite(obj_pose).all():
            raise ConfigError(
                f"obj_pose has shape {obj_pose.shape} (or non-finite values), expected (7,)",
                "pass position + quaternion w,x,y,z",
            )
        obj_pose = obj_pose.copy()
        obj_pose[3:] = quat_normalize(obj_pose[3:])
        poses = [
            self._split(x, label)
            for x, label in zip((pregrasp_qpos, grasp_qpos, squeeze_qpos), POSES, strict=True)
        ]
        return obj_pose, poses

    def precheck(self, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]) -> ValidationOutcome:
        """The checks before any simulation (penetration of the object and of the hand itself):
        a successful outcome (penetrations recorded) or the failed one (``filter == "penetration"``)."""
        cfg = self.config
        out = ValidationOutcome(success=True)
        out.penetration, self_penetration = self._penetrations(obj_pose, poses)
        checked = np.array([label in cfg.penetration_poses for label in POSES])
        worst = int(np.argmax(np.where(checked, out.penetration, -np.inf)))
        worst_self = int(np.argmax(np.where(checked, self_penetration, -np.inf)))
        if out.penetration[worst] > cfg.max_penetration_m:
            out.reason = (
                f"hand penetrates the object {out.penetration[worst] * 100:.1f} cm at the {POSES[worst]} pose "
                f"(limit {cfg.max_penetration_m * 100:g} cm)"
            )
        elif (
            cfg.max_self_penetration_m is not None
            and self_penetration[worst_self] > cfg.max_self_penetration_m
        ):
            out.reason = (
                f"hand penetrates itself {self_penetration[worst_self] * 100:.1f} cm at the"
                f" {POSES[worst_self]} pose (limit {cfg.max_self_penetration_m * 100:g} cm)"
            )
        if out.reason:
            out.success = False
            out.filter = "penetration"
        return out

    def validate(
        self,
        obj_pose: np.ndarray,
        pregrasp_qpos: np.ndarray,
        grasp_qpos: np.ndarray,
        squeeze_qpos: np.ndarray,
        *,
        naive: bool = False,
    ) -> ValidationOutcome:
        """Run the protocol on one grasp.

        Args:
            obj_pose: (7,) object pose in the world (m, quat w,x,y,z).
            pregrasp_qpos, grasp_qpos, squeeze_qpos: (7 + n,) each: the hand root pose in the
                world (the root body's frame, m + quat w,x,y,z) then the n joints in MuJoCo order.
            naive: the plain reference: re-simulate the trajectory for every direction and
                simulate every direction for the full duration (no early exit of any kind);
                same verdicts, slower; for benchmarks and tests.

        Returns:
            The :class:`ValidationOutcome`.
        """
        import mujoco

        start = time.perf_counter()
        cpu_start = time.process_time()
        cfg = self.config
        obj_pose, poses = self.inputs(obj_pose, pregrasp_qpos, grasp_qpos, squeeze_qpos)
        out = self.precheck(obj_pose, poses)
        if not out.success:
            out.seconds = time.perf_counter() - start
            out.cpu_seconds = time.process_time() - cpu_start
            return out

        p0 = obj_pose[:3]
        q0 = obj_pose[3:]
        d = self.data
        steps = 0
        if not naive:
            steps += self._trajectory(obj_pose, poses)
            out.approach_displacement = float(np.linalg.norm(self.scene.object_pose(d)[:3] - p0))
            mujoco.mj_getState(self.model, d, self._state, self._state_kind)
        for k, name in enumerate(DIRECTIONS):
            if naive:
                steps += self._trajectory(obj_pose, poses)
                out.approach_displacement = float(np.linalg.norm(self.scene.object_pose(d)[:3] - p0))
            else:
                mujoco.mj_setState(self.model, d, self._state, self._state_kind)
            disp, rot, final, early, n, stable = self._direction(
                k, p0, q0, early=cfg.early_exit and not naive, stop_exceeded=not naive
            )
            steps += n
            out.displacement[k], out.rotation[k], out.final_displacement[k], out.early_exit[k] = (
                disp,
                rot,
                final,
                early,
            )
            failure, text = direction_failure(cfg, name, disp, rot, stable)
            if failure and out.success:
                out.success, out.filter, out.failed_direction, out.reason = False, failure, name, text
            if failure and cfg.stop_on_failure and not naive:
                break
        out.steps = steps
        out.seconds = time.perf_counter() - start
        out.cpu_seconds = time.process_time() - cpu_start
        return out


def direction_failure(
    config: MujocoValidateConfig, name: str, disp: float, rot: float, stable: bool
) -> tuple[str, str]:
    """(filter, reason) of one direction's result (``("", "")`` when it held): unstable, moved past
    ``max_displacement_m`` or rotated past ``max_rotation_deg``, checked in that order."""
    if not stable:
        return "unstable", f"simulation became unstable under {name}"
    if disp > config.max_displacement_m:
        return (
            "displacement",
            f"moved {disp * 100:.1f} cm under {name} (limit {config.max_displacement_m * 100:g} cm)",
        )
    if rot > config.max_rotation_rad:
        return (
            "rotation",
            f"rotated {math.degrees(rot):.1f}° under {name} (limit {config.max_rotation_deg:g}°)",
        )
    return "", ""


def scene_for(hand: Any, pieces: list[np.ndarray], config: MujocoValidateConfig) -> Scene:
    """The validation scene of ``hand`` and an object made of ``pieces`` (metres, object frame)."""
    from dexonomy_core.sim.scene import ContactOptions, RootWeld, build_scene
    from dexonomy_core.so3 import pose_inverse

    weld = None
    if config.root == "weld":
        anchor: tuple[float, float, float] = (0.0, 0.0, 0.0)
        if config.root_frame:
            x, y, z = (float(v) for v in pose_inverse(hand.root_frame(config.root_frame))[:3])
            anchor = (x, y, z)
        weld = RootWeld(anchor=anchor, solref=config.root_weld_solref, solimp=config.root_weld_solimp)
    return build_scene(
        hand,
        pieces,
        root_mode=config.root,
        object_mass=config.object_mass,
        contact=ContactOptions(
            friction=config.friction_pair,
            condim=4,
            hand_self_collision=config.hand_self_collision,
            object_priority=config.object_priority,
            hand_solref=config.hand_solref,
            hand_solimp=config.hand_solimp,
        ),
        root_weld=weld,
    )
