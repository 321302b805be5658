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
        self.timings.prepare = prep.seconds
        with self.wp.ScopedDevice(self.device):
            t0 = time.perf_counter()
            device = _OnDevice(self, prep)
            self.timings.upload = time.perf_counter() - t0
            t0 = time.perf_counter()
            state, after = device.trajectory()
            self.timings.trajectory = time.perf_counter() - t0
            t0 = time.perf_counter()
            pushes = device.forces(state)
            self.timings.forces = time.perf_counter() - t0
        self._record(prep, after, pushes)

    def _record(self, prep: PreparedBatch, after: np.ndarray, pushes: _Pushes) -> None:
        """Each grasp's outcome from the trajectory's end and its six pushes, as on the CPU."""
        from dexonomy_plugins.validate_mjwarp import kernels as kern

        cfg = self.config
        for g, start in enumerate(self.starts):
            out = start.outcome
            out.approach_displacement = float(np.linalg.norm(after[g, :3] - prep.obj_pose[g, :3]))
            out.steps = len(prep.waypoint_of_step)
            for k, name in enumerate(DIRECTIONS):
                if pushes.status[g, k] == kern.STOPPED:
                    break
                stable = pushes.status[g, k] in (kern.HELD, kern.EXCEEDED)
                if stable:
                    disp = math.sqrt(pushes.worst_d2[g, k])
                    rot = 2.0 * math.acos(min(1.0, pushes.worst_dot[g, k]))
                    out.displacement[k], out.rotation[k] = disp, rot
                    out.final_displacement[k] = math.sqrt(pushes.last_d2[g, k])
                    out.early_exit[k] = pushes.early[g, k]
                else:
                    disp = rot = math.nan
                out.steps += int(pushes.steps[g, k])
                failure, text = direction_failure(cfg, name, disp, rot, stable)
                if failure and out.success:
                    out.success, out.filter, out.failed_direction, out.reason = False, failure, name, text
                if failure and cfg.stop_on_failure:
                    break


@dataclass
class _Pushes:
    """Per grasp and direction (G, 6): world status, largest squared displacement, smallest
    quaternion dot (rotation), last squared displacement, steps, early exit."""

    status: np.ndarray
    worst_d2: np.ndarray
    worst_dot: np.ndarray
    last_d2: np.ndarray
    steps: np.ndarray
    early: np.ndarray


class _OnDevice:
    """One batch's model and data on the Warp device (inside its ``ScopedDevice``), and the two
    phases of the protocol on them."""

    def __init__(self, batch: WarpBatch, prep: PreparedBatch) -> None:
        import mujoco

        self.wp, self.mjw, self.cfg, self.tm = batch.wp, batch.mjw, batch.config, batch.timings
        self.batch, self.prep, self.scene, self.mjm = batch, prep, prep.scene, prep.model
        self.G = len(batch.starts)
        self.sig = int(mujoco.mjtState.mjSTATE_INTEGRATION)
        self.state_size = mujoco.mj_stateSize(self.mjm, self.sig)
        self.m = self.mjw.put_model(self.mjm)
        self.m.opt.warn_overflow = int(self.mjw.OverflowType.BADQACC)  # detect it, print nothing else
        self.per_world(np.arange(self.G))
        self.tick = self.wp.zeros(1, dtype=int)

    def per_world(self, rows: np.ndarray) -> None:
        """Set the per-world model fields: simulated world s reads ``fields[rows[s]]``."""
        for name, value in self.prep.fields.items():
            dtype = getattr(self.m, name).dtype
            setattr(self.m, name, self.wp.array(value[rows].astype(np.float32), dtype=dtype))

    def _loop(self, step: Callable[[], None]) -> _StepLoop:
        return _StepLoop(self.wp, self.batch.device, step, self.tm, self.cfg.cuda_graphs)

    def trajectory(self) -> tuple[Any, np.ndarray]:
        """Pre-grasp → grasp → squeeze in G worlds; the end state (G, S) on the device and the
        object poses (G, 7) there."""
        from dexonomy_plugins.validate_mjwarp import kernels as kern

        wp, mjw, m, prep, G = self.wp, self.mjw, self.m, self.prep, self.G
        d = self.batch._data(self.mjm, G)
        d.qpos.assign(prep.qpos)
        d.mocap_pos.assign(prep.mocap_pos)
        d.mocap_quat.assign(prep.mocap_quat)
        d.ctrl.assign(prep.ctrl)
        sched = [wp.array(x, dtype=float) for x in (prep.pos, prep.quat, prep.targets)]
        of_step = wp.array(prep.waypoint_of_step, dtype=int)

        def step() -> None:
            wp.launch(
                kern.set_targets,
                dim=G,
                inputs=[self.tick, self.scene.root_mocap_id, of_step, *sched],
                outputs=[d.mocap_pos, d.mocap_quat, d.ctrl],
            )
            mjw.step(m, d)
            wp.launch(kern.advance, dim=1, inputs=[self.tick])

        T = len(prep.waypoint_of_step)
        self._loop(step).run(T)
        self.tm.world_steps += G * T
        self.batch._check_overflow(d, "trajectory")
        state = wp.zeros((G, self.state_size), dtype=float)
        mjw.get_state(m, d, state, self.sig)
        a = self.scene.object_qpos_adr
        return state, d.qpos.numpy()[:, a : a + 7].astype(np.float64)

    def _limits(self) -> tuple[Any, Any, int]:
        """The check kernel's float and int settings, and the steps of a push."""
        cfg, dt = self.cfg, self.cfg.timestep
        window = max(1, round(cfg.rest_window_s / dt))
        floats = [
            cfg.max_displacement_m**2,
            math.cos(cfg.max_rotation_rad / 2),
            cfg.rest_linear_speed**2,
            cfg.rest_angular_speed**2,
            cfg.rest_safety * cfg.max_displacement_m,
            cfg.rest_safety * cfg.max_rotation_rad,
            dt,
        ]
        total = round(cfg.duration_s / dt)
        ints = [
            total,
            cfg.check_every * cfg.substeps,
            round(cfg.rest_min_s / dt),
            max(1, window // 4),
            window,
            int(cfg.early_exit),
            int(cfg.stop_on_failure),
        ]
        return self.wp.array(floats, dtype=float), self.wp.array(ints, dtype=int), total

    def forces(self, state: Any) -> _Pushes:
        """The six pushes of every grasp from its trajectory's end state, 6 G worlds; finished
        worlds compacted away once they are ``compact_below`` of those still simulated."""
        from dexonomy_plugins.validate_mjwarp import kernels as kern

        wp, mjw, m, cfg, scene, G = self.wp, self.mjw, self.m, self.cfg, self.scene, self.G
        W = 6 * G
        d = self.batch._data(self.mjm, W)
        mjw.set_state(m, d, wp.array(np.tile(state.numpy(), (6, 1)), dtype=float), self.sig)
        xfrc = np.zeros((W, self.mjm.nbody, 6), dtype=np.float32)
        xfrc[:, scene.object_body_id, :3] = np.repeat(_UNIT * scene.object_mass * cfg.force_per_kg, G, axis=0)
        d.xfrc_applied.assign(xfrc)
        lim, ints, total = self._limits()
        start = wp.array(np.tile(self.prep.obj_pose, (6, 1)).astype(np.float32), dtype=float)
        status, steps, early = (wp.zeros(W, dtype=int) for _ in range(3))
        worst_d2, last_d2, worst_dot = (
            wp.zeros(W, dtype=float),
            wp.zeros(W, dtype=float),
            wp.ones(W, dtype=float),
        )
        rest_since = wp.full(W, -1, dtype=int)
        badqacc = int(mjw.OverflowType.BADQACC)
        a, v = scene.object_qpos_adr, scene.object_dof_adr
        self.tick.zero_()
        world_np = np.arange(W, dtype=np.int32)
        sim = {"d": d, "world": wp.array(world_np, dtype=int)}

        def step() -> None:
            dd = sim["d"]
            mjw.step(m, dd)
            wp.launch(kern.advance, dim=1, inputs=[self.tick])
            wp.launch(
                kern.check,
                dim=dd.nworld,
                inputs=[
                    self.tick,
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

        loop = self._loop(step)
        self.tm.worlds.append(W)
        done = 0
        while done < total:
            n = min(_CHECK_ACTIVE_EVERY, total - done)
            loop.run(n)
            done += n
            self.tm.world_steps += n * len(world_np)
            running = status.numpy()[world_np] == kern.RUNNING
            if not running.any():
                break
            finished = len(world_np) - int(running.sum())
            if cfg.compact_below > 0 and finished >= max(1.0, cfg.compact_below * len(world_np)):
                world_np = self._compact(sim, world_np, np.flatnonzero(running))
                loop = self._loop(step)
        self.batch._check_overflow(sim["d"], "forces")

        def per_grasp(x: Any, dtype: Any = np.float64) -> np.ndarray:
            return x.numpy().astype(dtype).reshape(6, G).T

        return _Pushes(
            status=per_grasp(status, np.int64),
            worst_d2=per_grasp(worst_d2),
            worst_dot=per_grasp(worst_dot),
            last_d2=per_grasp(last_d2),
            steps=per_grasp(steps, np.int64),
            early=per_grasp(early, bool),
        )

    def _compact(self, sim: dict[str, Any], world_np: np.ndarray, keep: np.ndarray) -> np.ndarray:
        """Move the simulated worlds ``keep`` into a smaller batch (``sim`` updated); returns
        the batch worlds they are."""
        wp, mjw, m = self.wp, self.mjw, self.m
        self.batch._check_overflow(sim["d"], "forces")
        full = wp.zeros((len(world_np), self.state_size), dtype=float)
        mjw.get_state(m, sim["d"], full, self.sig)
        world_np = world_np[keep]
        self.per_world(world_np % self.G)
        small = self.batch._data(self.mjm, len(world_np))
        mjw.set_state(m, small, wp.array(full.numpy()[keep], dtype=float), self.sig)
        sim["d"], sim["world"] = small, wp.array(world_np, dtype=int)
        self.tm.compactions += 1
        self.tm.worlds.append(len(world_np))
        return world_np
