"""The validation protocol of ``validate:mujoco`` on MuJoCo Warp, many grasps per batch.

A batch (:class:`WarpBatch`) holds G grasps of one hand and one or more object-scales. Its model
is the CPU validator's scene (:func:`~dexonomy_plugins.validate_mujoco.engine.scene_for`) with
the solver options of the config (no no-slip: MuJoCo Warp has none), holding the pieces of every
object-scale of the batch (each world keeps only its own in reach), put on the Warp device. It
runs in two parts:

1. the trajectory (pre-grasp → grasp → squeeze, the CPU validator's waypoints) in G worlds;
2. its final state copied six times (``get_state`` / ``set_state``, the full integration
   state), one world per force direction, 6 G worlds pushed at once.

A kernel after every step applies the CPU validator's checks to every world (limits, the
pose checked every ``check_every`` steps, the steady-state exit) and stops a world once its
verdict is known; with ``stop_on_failure`` a failed direction also stops the directions after
it (the CPU validator never runs them: they are NaN in the record). The batch ends when no
world runs. Penetration checks, actuator targets and the starting state are computed on the
CPU by the CPU validator's scene, so both validators read grasps the same way.

Contacts and constraint rows that overflow ``nconmax`` / ``njmax`` raise (MuJoCo Warp would
only print a warning and drop them); a world whose accelerations blow up (MuJoCo Warp's
``BADQACC``) is an unstable grasp, as MuJoCo's bad-qacc warning is on the CPU.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig
from dexonomy_plugins.validate_mujoco.engine import (
    _UNIT,
    GraspValidator,
    ValidationOutcome,
    direction_failure,
    trajectory_waypoints,
)

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import DIRECTIONS

_CHECK_ACTIVE_EVERY = 25
"""Steps between two reads of how many worlds still run (a device sync each)."""


def import_mjwarp() -> tuple[Any, Any]:
    """``(warp, mujoco_warp)``, initialised; a one-line ConfigError when mujoco-warp is missing
    or is not the version of the installed mujoco (their versions move together)."""
    import mujoco

    try:
        import mujoco_warp as mjw
    except ImportError:
        raise ConfigError(
            "validate:mjwarp needs the mujoco-warp package, which is not installed",
            "pip install 'dexonomy[gpu]'",
        ) from None
    if mjw.__version__ != mujoco.__version__:
        raise ConfigError(
            f"mujoco-warp {mjw.__version__} does not match mujoco {mujoco.__version__}",
            "install the same version of both: pip install 'dexonomy[gpu]'",
        )
    from dexonomy_core.warp_support import import_warp

    return import_warp(), mjw


def check_device(device: str) -> None:
    """Refuse a CUDA device this machine lacks, in one line, before any work."""
    from dexonomy_core.warp_support import missing_cuda_device

    if device.startswith("cuda"):
        import_mjwarp()  # a missing mujoco-warp is said first
    have = missing_cuda_device(device)
    if have is not None:
        raise ConfigError(
            f"validate:mjwarp device {device!r} is not available: this machine has {have}",
            "set device: cpu (Warp's CPU device, slow) or run on a machine with an NVIDIA GPU",
        )


FAR = 100.0
"""Metres along x the pieces of the other object-scales of a batch are moved in each world:
beyond any contact, so they take no part in it."""

Item = tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray]], ValidationOutcome]
"""One grasp to simulate: object pose, the three hand poses, its precheck outcome (completed)."""

_PER_WORLD = (
    "body_mass",
    "body_subtreemass",
    "body_inertia",
    "body_ipos",
    "body_iquat",
    "body_invweight0",
    "dof_invweight0",
)
"""Model fields that depend on the object's pieces (its inertia), set per world in a batch of
several object-scales from each one's own compiled scene."""


def _set_options(m: Any, config: MjwarpValidateConfig) -> None:
    m.opt.timestep = config.timestep
    m.opt.integrator = {"euler": 0, "implicit": 2, "implicitfast": 3}[config.integrator]
    m.opt.cone = {"pyramidal": 0, "elliptic": 1}[config.cone]
    m.opt.impratio = config.impratio
    m.opt.solver = {"cg": 1, "newton": 2}[config.solver]
    m.opt.iterations = config.iterations
    m.opt.ls_iterations = config.ls_iterations
    m.opt.tolerance = config.tolerance
    m.opt.noslip_iterations = 0  # MuJoCo Warp has no no-slip solver


class WarpBatch:
    """Grasps of one hand and one or more object-scales, as the worlds of one MuJoCo Warp batch.

    With one object-scale the model is the CPU validator's scene. With several, it is the
    validation scene (:func:`scene_for`) of the hand with the convex pieces of all of them on
    the one object body; in each world the pieces of the other object-scales are moved
    :data:`FAR` away, and the object's inertia and the inverse weights derived from it are
    those of the world's own object-scale compiled alone (:data:`_PER_WORLD`).

    Args:
        hand: the loaded hand (``load_hand(name, variant=config.hand_variant)``).
        units: per object-scale: its CPU validator (scene, prechecks, actuator targets), the
            folder and scale of its object, and the grasps to simulate.
        config: protocol, solver and batch settings.
    """

    def __init__(
        self,
        hand: Any,
        units: list[tuple[GraspValidator, tuple[str, float], list[Item]]],
        config: MjwarpValidateConfig,
    ) -> None:
        import mujoco
        from dexonomy_plugins.validate_mujoco.engine import scene_for

        from dexonomy_core.sim.scene import load_convex_pieces

        self.wp, self.mjw = import_mjwarp()
        self.config = config
        self.device = config.device
        self.items: list[Item] = [it for _, _, items in units for it in items]
        self.cpu = [v for v, _, items in units for _ in items]  # the CPU validator of each grasp
        G = len(self.items)
        fields: dict[str, np.ndarray] = {}
        if len(units) == 1:
            pack = units[0][0].scene
        else:
            pieces: list[np.ndarray] = []
            spans = []
            for _, (folder, scale), _ in units:
                own = load_convex_pieces(folder, scale)
                spans.append((len(pieces), len(pieces) + len(own)))
                pieces += own
            pack = scene_for(hand, pieces, config)
            obj = pack.object_geom_ids
            geom_pos = np.repeat(pack.model.geom_pos[None], G, axis=0)
            g = 0
            for (v, _, items), (lo, hi) in zip(units, spans, strict=True):
                own_model = v.model
                if not np.allclose(
                    own_model.geom_pos[v.scene.object_geom_ids], pack.model.geom_pos[obj[lo:hi]]
                ):
                    raise ConfigError(
                        "validate:mjwarp: an object's pieces compiled differently in a batch of several",
                        "set worlds to 6 x the largest number of grasps of one object-scale",
                    )
                geom_pos[g : g + len(items), np.concatenate([obj[:lo], obj[hi:]]), 0] += FAR
                for name in _PER_WORLD:
                    value = getattr(own_model, name)
                    fields.setdefault(name, np.empty((G, *value.shape)))[g : g + len(items)] = value
                g += len(items)
            fields["geom_pos"] = geom_pos
        m = copy.copy(pack.model)  # the CPU validators keep their own options
        _set_options(m, config)
        self.mjm, self.scene = m, pack
        with self.wp.ScopedDevice(self.device):
            self.model = self.mjw.put_model(m)
            self.model.opt.warn_overflow = int(self.mjw.OverflowType.BADQACC)  # detect it, print nothing else
            for name, value in fields.items():  # world w reads row w % G of a batched field
                dtype = getattr(self.model, name).dtype
                setattr(self.model, name, self.wp.array(value.astype(np.float32), dtype=dtype))
        self._state_sig = int(mujoco.mjtState.mjSTATE_INTEGRATION)
        self._state_size = mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_INTEGRATION)
        self._scratch = mujoco.MjData(units[0][0].model)

    # ------------------------------------------------------------------ host-side preparation

    def _start(
        self, cpu: GraspValidator, obj_pose: np.ndarray, poses: list[tuple[np.ndarray, np.ndarray]]
    ) -> tuple[Any, ...]:
        """The CPU validator's starting state of one grasp (qpos, mocap pos, mocap quat, ctrl)
        and its waypoints."""
        import mujoco

        scene, d = cpu.scene, self._scratch
        mujoco.mj_resetData(cpu.model, d)
        targets = scene.actuator_targets(np.stack([q for _, q in poses]))
        scene.set_hand(d, poses[0][0], poses[0][1])
        scene.set_object_pose(d, obj_pose)
        return (
            d.qpos.copy(),
            d.mocap_pos.copy(),
            d.mocap_quat.copy(),
            targets[0],
            trajectory_waypoints(poses, targets, self.config),
        )

    def _schedule(
        self, waypoints: list[list[tuple[np.ndarray, np.ndarray, np.ndarray, int]]]
    ) -> tuple[np.ndarray, ...]:
        """Per step of the trajectory (settle included) and grasp: root target position
        (T, G, 3), quaternion (T, G, 4) and actuator targets (T, G, nu)."""
        sub = self.config.substeps
        pos, quat, ctrl = [], [], []
        for wps in waypoints:
            p = [x for x, _, _, hold in wps for _ in range(hold * sub)]
            q = [x for _, x, _, hold in wps for _ in range(hold * sub)]
            c = [x for _, _, x, hold in wps for _ in range(hold * sub)]
            settle = self.config.settle_steps * sub
            pos.append(np.array(p + [p[-1]] * settle))
            quat.append(np.array(q + [q[-1]] * settle))
            ctrl.append(np.array(c + [c[-1]] * settle))
        return (np.stack(pos, axis=1), np.stack(quat, axis=1), np.stack(ctrl, axis=1))

    # ------------------------------------------------------------------ the batch

    def _data(self, nworld: int) -> Any:
        return self.mjw.make_data(
            self.mjm, nworld=nworld, naconmax=self.config.nconmax * nworld, njmax=self.config.njmax
        )

    def _check_overflow(self, d: Any, phase: str) -> None:
        kinds = self.mjw.OverflowType
        fatal = {
            "contacts (nconmax)": int(kinds.BROADPHASE | kinds.NARROWPHASE | kinds.CCD | kinds.EPA_HORIZON),
            "constraint rows (njmax)": int(kinds.NEFC | kinds.NJMAX_NNZ),
        }
        flags = d.overflow.numpy()
        for what, bits in fatal.items():
            n = int(np.count_nonzero(flags & bits))
            if n:
                raise ConfigError(
                    f"validate:mjwarp: MuJoCo Warp ran out of {what} in {n} of {len(flags)} worlds ({phase})",
                    f"raise nconmax (now {self.config.nconmax}) / njmax (now {self.config.njmax})",
                )

    def run(self) -> None:
        """Simulate every grasp of the batch (worlds: its grasps, then six per grasp, direction
        by direction), completing each outcome in place."""
        wp, mjw, cfg, scene = self.wp, self.mjw, self.config, self.scene
        items = self.items
        from dexonomy_plugins.validate_mjwarp import kernels as kern

        G = len(items)
        starts = [self._start(c, obj, poses) for c, (obj, poses, _) in zip(self.cpu, items, strict=True)]
        pos, quat, ctrl = self._schedule([s[4] for s in starts])
        T = pos.shape[0]
        a, v = scene.object_qpos_adr, scene.object_dof_adr
        with wp.ScopedDevice(self.device):
            m = self.model
            d = self._data(G)
            d.qpos.assign(np.stack([s[0] for s in starts]).astype(np.float32))
            d.mocap_pos.assign(np.stack([s[1] for s in starts]).astype(np.float32))
            d.mocap_quat.assign(np.stack([s[2] for s in starts]).astype(np.float32))
            d.ctrl.assign(np.stack([s[3] for s in starts]).astype(np.float32))
            sched = [wp.array(x.astype(np.float32), dtype=float) for x in (pos, quat, ctrl)]
            for t in range(T):
                wp.launch(
                    kern.set_targets,
                    dim=G,
                    inputs=[t, scene.root_mocap_id, *sched],
                    outputs=[d.mocap_pos, d.mocap_quat, d.ctrl],
                )
                mjw.step(m, d)
            self._check_overflow(d, "trajectory")
            state = wp.zeros((G, self._state_size), dtype=float)
            mjw.get_state(m, d, state, self._state_sig)
            after = d.qpos.numpy()[:, a : a + 7].astype(np.float64)
            start_pose = np.stack([obj for obj, _, _ in items])
            del d

            W = 6 * G
            d6 = self._data(W)
            mjw.set_state(m, d6, wp.array(np.tile(state.numpy(), (6, 1)), dtype=float), self._state_sig)
            xfrc = np.zeros((W, self.mjm.nbody, 6), dtype=np.float32)
            xfrc[:, scene.object_body_id, :3] = np.repeat(
                _UNIT * scene.object_mass * cfg.force_per_kg, G, axis=0
            )
            d6.xfrc_applied.assign(xfrc)
            total = round(cfg.duration_s / cfg.timestep)
            dt = cfg.timestep
            window = max(1, round(cfg.rest_window_s / dt))
            lim = wp.array(
                [
                    cfg.max_displacement_m**2,
                    math.cos(cfg.max_rotation_rad / 2),
                    cfg.rest_linear_speed**2,
                    cfg.rest_angular_speed**2,
                    cfg.rest_safety * cfg.max_displacement_m,
                    cfg.rest_safety * cfg.max_rotation_rad,
                    dt,
                ],
                dtype=float,
            )
            ints = wp.array(
                [
                    total,
                    cfg.check_every * cfg.substeps,
                    round(cfg.rest_min_s / dt),
                    max(1, window // 4),
                    window,
                    int(cfg.early_exit),
                    int(cfg.stop_on_failure),
                ],
                dtype=int,
            )
            start = wp.array(np.tile(start_pose, (6, 1)).astype(np.float32), dtype=float)
            status = wp.zeros(W, dtype=int)
            worst_d2 = wp.zeros(W, dtype=float)
            worst_dot = wp.ones(W, dtype=float)
            last_d2 = wp.zeros(W, dtype=float)
            rest_since = wp.full(W, -1, dtype=int)
            steps = wp.zeros(W, dtype=int)
            early = wp.zeros(W, dtype=int)
            badqacc = int(mjw.OverflowType.BADQACC)
            for i in range(1, total + 1):
                mjw.step(m, d6)
                wp.launch(
                    kern.check,
                    dim=W,
                    inputs=[i, G, d6.qpos, d6.qvel, d6.overflow, badqacc, a, v, start, lim, ints],
                    outputs=[status, worst_d2, worst_dot, last_d2, rest_since, steps, early],
                )
                if i % _CHECK_ACTIVE_EVERY == 0 and not (status.numpy() == kern.RUNNING).any():
                    break
            self._check_overflow(d6, "forces")
            st = status.numpy().reshape(6, G).T
            wd2 = worst_d2.numpy().astype(np.float64).reshape(6, G).T
            wdot = worst_dot.numpy().astype(np.float64).reshape(6, G).T
            ld2 = last_d2.numpy().astype(np.float64).reshape(6, G).T
            n_steps = steps.numpy().reshape(6, G).T
            ex = early.numpy().reshape(6, G).T.astype(bool)
        for g, (_, _, out) in enumerate(items):
            out.approach_displacement = float(np.linalg.norm(after[g, :3] - start_pose[g, :3]))
            out.steps = T
            for k, name in enumerate(DIRECTIONS):
                if st[g, k] == kern.STOPPED:
                    break
                stable = st[g, k] in (kern.HELD, kern.EXCEEDED)
                if stable:
                    disp, rot = math.sqrt(wd2[g, k]), 2.0 * math.acos(min(1.0, wdot[g, k]))
                    out.displacement[k], out.rotation[k] = disp, rot
                    out.final_displacement[k], out.early_exit[k] = math.sqrt(ld2[g, k]), ex[g, k]
                else:
                    disp = rot = math.nan
                out.steps += int(n_steps[g, k])
                failure, text = direction_failure(cfg, name, disp, rot, stable)
                if failure and out.success:
                    out.success, out.filter, out.failed_direction, out.reason = False, failure, name, text
                if failure and cfg.stop_on_failure:
                    break
