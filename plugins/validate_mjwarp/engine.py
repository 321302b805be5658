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
import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig
from dexonomy_plugins.validate_mjwarp.host import PER_WORLD, GraspStart, UnitFacts
from dexonomy_plugins.validate_mujoco.engine import _UNIT, direction_failure

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import DIRECTIONS

_log = logging.getLogger(__name__)

_CHECK_ACTIVE_EVERY = 25
"""Steps between two reads of which worlds still run (a device sync each; the point where
finished worlds can be compacted away)."""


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


@dataclass
class BatchUnit:
    """One object-scale's part of a batch: its object folder and scale, the facts of its own
    scene and its grasps (each passed the prechecks)."""

    folder: str
    scale: float
    facts: UnitFacts
    grasps: list[GraspStart]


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


@dataclass
class PreparedBatch:
    """The host-side part of a batch (numpy and CPU MuJoCo only, so it can be made on another
    thread while the device simulates the previous batch).

    Attributes:
        model: the batch's MuJoCo model with the config's solver options.
        scene: its scene (ids, addresses, object mass).
        fields: per-grasp values (G rows) of model fields that differ between the worlds of
            several object-scales (``PER_WORLD`` and ``geom_pos``); empty for one.
        obj_pose: (G, 7) object pose at the start of each grasp.
        qpos, mocap_pos, mocap_quat, ctrl: (G, ...) starting state of each grasp.
        waypoint_of_step: (T,) the waypoint whose targets hold at each trajectory step.
        pos, quat, targets: (N, G, 3 / 4 / nu) root target position, quaternion (w, x, y, z)
            and actuator targets of each waypoint and grasp.
        seconds: wall time it took.
    """

    model: Any
    scene: Any
    fields: dict[str, np.ndarray]
    obj_pose: np.ndarray
    qpos: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    ctrl: np.ndarray
    waypoint_of_step: np.ndarray
    pos: np.ndarray
    quat: np.ndarray
    targets: np.ndarray
    seconds: float = 0.0


@dataclass
class BatchTimings:
    """Where a batch's time went (seconds, and the work the device did)."""

    prepare: float = 0.0
    upload: float = 0.0
    trajectory: float = 0.0
    forces: float = 0.0
    capture: float = 0.0
    compactions: int = 0
    world_steps: int = 0
    """Simulated world-steps, finished worlds included until compacted away."""
    worlds: list[int] = field(default_factory=list)
    """Worlds simulated after each compaction (the first: six per grasp)."""
    graphs: bool = False
    """Whether its steps were replayed as CUDA graphs."""


class _StepLoop:
    """One step's launches, repeated: replayed as a captured CUDA graph on a CUDA device
    (a step of MuJoCo Warp is hundreds of kernels, the solver's iterations a conditional loop
    inside the graph), launched one by one on Warp's CPU device or with ``graphs`` off. The
    first step always runs launched, so that its kernels are compiled before a capture."""

    def __init__(
        self, wp: Any, device: str, launch: Callable[[], None], timings: BatchTimings, graphs: bool
    ) -> None:
        self.wp, self.device, self.launch, self.timings = wp, device, launch, timings
        self.graphs = graphs and wp.get_device(device).is_cuda
        self.graph: Any = None
        self.done = 0

    def _capture(self) -> None:
        t0 = time.perf_counter()
        try:
            with self.wp.ScopedCapture(device=self.device) as capture:
                self.launch()  # recorded, not run
            self.graph = capture.graph
            self.timings.graphs = True
        except Exception as exc:  # a driver without graph support: launch as on the CPU
            _log.warning("validate:mjwarp: no CUDA graph (%s); launching kernels one by one", exc)
            self.graphs = False
        self.timings.capture += time.perf_counter() - t0

    def run(self, n: int) -> None:
        for _ in range(n):
            if self.done > 0 and self.graphs and self.graph is None:
                self._capture()
            if self.graph is None:
                self.launch()
            else:
                self.wp.capture_launch(self.graph)
            self.done += 1


class WarpBatch:
    """Grasps of one hand and one or more object-scales, as the worlds of one MuJoCo Warp batch.

    The model is the validation scene (:func:`scene_for`) of the hand with the convex pieces
    of every object-scale of the batch on the one object body; with several, in each world the
    pieces of the other object-scales are moved :data:`FAR` away, and the object's inertia and
    the inverse weights derived from it are those of the world's own object-scale compiled
    alone (:data:`~dexonomy_plugins.validate_mjwarp.host.PER_WORLD`).

    :meth:`prepare` is the host's part, :meth:`simulate` the device's; :meth:`run` does both.
    While the forces act, the worlds whose verdict is known are compacted away once they are
    at least ``compact_below`` of the batch (their state copied into a smaller batch).

    Args:
        hand: the loaded hand (``load_hand(name, variant=config.hand_variant)``).
        units: per object-scale: its object folder and scale, the facts of its own scene and
            its grasps that passed the prechecks (:mod:`~dexonomy_plugins.validate_mjwarp.host`).
        config: protocol, solver and batch settings.
    """

    def __init__(self, hand: Any, units: list[BatchUnit], config: MjwarpValidateConfig) -> None:
        self.wp, self.mjw = import_mjwarp()
        self.hand, self.units, self.config = hand, units, config
        self.device = config.device
        self.starts: list[GraspStart] = [g for u in units for g in u.grasps]
        self.timings = BatchTimings()

    # ------------------------------------------------------------------ host-side preparation

    def _model(self) -> tuple[Any, Any, dict[str, np.ndarray]]:
        """The batch's model (options set), its scene and the per-grasp model fields."""
        from dexonomy_plugins.validate_mujoco.engine import scene_for

        from dexonomy_core.sim.scene import load_convex_pieces

        units, G = self.units, len(self.starts)
        pieces: list[np.ndarray] = []
        spans = []
        for u in units:
            own = load_convex_pieces(u.folder, u.scale)
            spans.append((len(pieces), len(pieces) + len(own)))
            pieces += own
        pack = scene_for(self.hand, pieces, self.config)
        fields: dict[str, np.ndarray] = {}
        if len(units) > 1:
            obj = pack.object_geom_ids
            geom_pos = np.repeat(pack.model.geom_pos[None], G, axis=0)
            g = 0
            for u, (lo, hi) in zip(units, spans, strict=True):
                if not np.allclose(u.facts.object_geom_pos, pack.model.geom_pos[obj[lo:hi]]):
                    raise ConfigError(
                        "validate:mjwarp: an object's pieces compiled differently in a batch of several",
                        "set worlds to 6 x the largest number of grasps of one object-scale",
                    )
                n = len(u.grasps)
                geom_pos[g : g + n, np.concatenate([obj[:lo], obj[hi:]]), 0] += FAR
                for name in PER_WORLD:
                    value = u.facts.fields[name]
                    fields.setdefault(name, np.empty((G, *value.shape)))[g : g + n] = value
                g += n
            fields["geom_pos"] = geom_pos
        m = copy.copy(pack.model)
        _set_options(m, self.config)
        return m, pack, fields

    def prepare(self) -> PreparedBatch:
        """The model and the grasps' starting states and waypoints as (G, ...) arrays."""
        t0 = time.perf_counter()
        m, pack, fields = self._model()
        holds = self.starts[0].holds
        if any(g.holds != holds for g in self.starts):
            raise ConfigError(
                "validate:mjwarp: the grasps of a batch have trajectories of different lengths",
                "validate them with one config",
            )
        sub, settle = self.config.substeps, self.config.settle_steps
        steps = np.array(holds) * sub
        steps[-1] += settle * sub  # the last targets also hold while settling

        def stack(name: str, axis: int = 0) -> np.ndarray:
            return np.stack([getattr(g, name) for g in self.starts], axis=axis).astype(np.float32)

        return PreparedBatch(
            model=m,
            scene=pack,
            fields=fields,
            obj_pose=np.stack([g.obj_pose for g in self.starts]),
            qpos=stack("qpos"),
            mocap_pos=stack("mocap_pos"),
            mocap_quat=stack("mocap_quat"),
            ctrl=stack("ctrl"),
            waypoint_of_step=np.repeat(np.arange(len(holds)), steps).astype(np.int32),
            pos=stack("pos", 1),
            quat=stack("quat", 1),
            targets=stack("targets", 1),
            seconds=time.perf_counter() - t0,
        )

    # ------------------------------------------------------------------ the batch

    def _data(self, mjm: Any, nworld: int) -> Any:
        return self.mjw.make_data(
            mjm, nworld=nworld, naconmax=self.config.nconmax * nworld, njmax=self.config.njmax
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
        """Prepare and simulate the batch, completing each grasp's outcome in place."""
        self.simulate(self.prepare())

    def simulate(self, prep: PreparedBatch) -> None:
        """Simulate every grasp of the batch (worlds: its grasps, then six per grasp, direction
        by direction), completing each outcome in place."""
        wp, mjw, cfg, scene = self.wp, self.mjw, self.config, prep.scene
        import mujoco
        from dexonomy_plugins.validate_mjwarp import kernels as kern

        tm = self.timings
        tm.prepare = prep.seconds
        mjm = prep.model
        G, T = len(self.starts), len(prep.waypoint_of_step)
        a, v = scene.object_qpos_adr, scene.object_dof_adr
        sig = int(mujoco.mjtState.mjSTATE_INTEGRATION)
        state_size = mujoco.mj_stateSize(mjm, sig)
        with wp.ScopedDevice(self.device):
            t0 = time.perf_counter()
            m = self.mjw.put_model(mjm)
            m.opt.warn_overflow = int(mjw.OverflowType.BADQACC)  # detect it, print nothing else

            def per_world(rows: np.ndarray) -> None:  # simulated world s reads row s % len(rows)
                for name, value in prep.fields.items():
                    dtype = getattr(m, name).dtype
                    setattr(m, name, wp.array(value[rows].astype(np.float32), dtype=dtype))

            per_world(np.arange(G))
            d = self._data(mjm, G)
            d.qpos.assign(prep.qpos)
            d.mocap_pos.assign(prep.mocap_pos)
            d.mocap_quat.assign(prep.mocap_quat)
            d.ctrl.assign(prep.ctrl)
            sched = [wp.array(x, dtype=float) for x in (prep.pos, prep.quat, prep.targets)]
            of_step = wp.array(prep.waypoint_of_step, dtype=int)
            tick = wp.zeros(1, dtype=int)
            tm.upload = time.perf_counter() - t0

            t0 = time.perf_counter()

            def trajectory_step() -> None:
                wp.launch(
                    kern.set_targets,
                    dim=G,
                    inputs=[tick, scene.root_mocap_id, of_step, *sched],
                    outputs=[d.mocap_pos, d.mocap_quat, d.ctrl],
                )
                mjw.step(m, d)
                wp.launch(kern.advance, dim=1, inputs=[tick])

            _StepLoop(wp, self.device, trajectory_step, tm, cfg.cuda_graphs).run(T)
            tm.world_steps += G * T
            self._check_overflow(d, "trajectory")
            state = wp.zeros((G, state_size), dtype=float)
            mjw.get_state(m, d, state, sig)
            after = d.qpos.numpy()[:, a : a + 7].astype(np.float64)
            start_pose = prep.obj_pose
            del d
            tm.trajectory = time.perf_counter() - t0

            t0 = time.perf_counter()
            W = 6 * G
            d = self._data(mjm, W)
            mjw.set_state(m, d, wp.array(np.tile(state.numpy(), (6, 1)), dtype=float), sig)
            xfrc = np.zeros((W, mjm.nbody, 6), dtype=np.float32)
            xfrc[:, scene.object_body_id, :3] = np.repeat(
                _UNIT * scene.object_mass * cfg.force_per_kg, G, axis=0
            )
            d.xfrc_applied.assign(xfrc)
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
            tick.zero_()
            world_np = np.arange(W, dtype=np.int32)
            world = wp.array(world_np, dtype=int)
            sim = {"d": d, "world": world}

            def force_step() -> None:
                dd = sim["d"]
                mjw.step(m, dd)
                wp.launch(kern.advance, dim=1, inputs=[tick])
                wp.launch(
                    kern.check,
                    dim=dd.nworld,
                    inputs=[
                        tick,
                        G,
                        sim["world"],
                        dd.qpos,
                        dd.qvel,
                        dd.overflow,
                        badqacc,
                        a,
                        v,
                        start,
                        lim,
                        ints,
                    ],
                    outputs=[status, worst_d2, worst_dot, last_d2, rest_since, steps, early],
                )

            loop = _StepLoop(wp, self.device, force_step, tm, cfg.cuda_graphs)
            tm.worlds.append(W)
            done = 0
            while done < total:
                n = min(_CHECK_ACTIVE_EVERY, total - done)
                loop.run(n)
                done += n
                tm.world_steps += n * len(world_np)
                running = status.numpy()[world_np] == kern.RUNNING
                if not running.any():
                    break
                finished = len(world_np) - int(running.sum())
                if cfg.compact_below > 0 and finished >= max(1.0, cfg.compact_below * len(world_np)):
                    self._check_overflow(sim["d"], "forces")
                    full = wp.zeros((len(world_np), state_size), dtype=float)
                    mjw.get_state(m, sim["d"], full, sig)
                    keep = np.flatnonzero(running)
                    world_np = world_np[keep]
                    per_world(world_np % G)
                    small = self._data(mjm, len(world_np))
                    mjw.set_state(m, small, wp.array(full.numpy()[keep], dtype=float), sig)
                    sim["d"], sim["world"] = small, wp.array(world_np, dtype=int)
                    loop = _StepLoop(wp, self.device, force_step, tm, cfg.cuda_graphs)
                    tm.compactions += 1
                    tm.worlds.append(len(world_np))
            self._check_overflow(sim["d"], "forces")
            st = status.numpy().reshape(6, G).T
            wd2 = worst_d2.numpy().astype(np.float64).reshape(6, G).T
            wdot = worst_dot.numpy().astype(np.float64).reshape(6, G).T
            ld2 = last_d2.numpy().astype(np.float64).reshape(6, G).T
            n_steps = steps.numpy().reshape(6, G).T
            ex = early.numpy().reshape(6, G).T.astype(bool)
            tm.forces = time.perf_counter() - t0
        for g, start_of in enumerate(self.starts):
            out = start_of.outcome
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
