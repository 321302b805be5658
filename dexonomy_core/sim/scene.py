"""Build a MuJoCo scene of one hand and one object made of convex pieces.

The scene is compiled once per (hand, object, scale, options) and reused for many grasps:
every per-grasp quantity (hand root pose, joints, object pose) is state in ``MjData``.

Frames and conventions: poses are ``(7,)`` float64, position in metres then a unit quaternion
w, x, y, z, in the world frame. The hand root pose is the world pose of the root body's own
frame (the same value as the root free joint's ``qpos[:7]`` of a hand from
``dexonomy_core.hand.load_hand``). Object vertices are in the object frame, in metres (already
scaled).

Collision filtering: hand collision geoms only collide with the object (and with each other
when ``ContactOptions.hand_self_collision``); the object's geoms carry the friction, ``condim``,
margin and gap of the scene and have a higher priority, so those values decide every
hand–object contact whatever the hand model sets.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from dexonomy_core.errors import ConfigError, HandDescriptionError, ObjectError

if TYPE_CHECKING:
    import mujoco

HAND_BIT = 1 << 1
"""``contype`` bit of hand collision geoms."""
OBJECT_BIT = 1 << 2
"""``contype`` bit of object geoms."""

FRICTION_PRESETS: dict[str, tuple[float, float]] = {
    "normal": (0.6, 0.02),
    "hard": (0.3, 0.002),
}
"""Friction presets of the validation protocol: (tangential, torsional) coefficients."""

OBJECT_BODY = "object"
ROOT_TARGET_BODY = "hand_root_target"
"""The mocap body a welded hand root follows (``root_mode="weld"``)."""
"""Name of the object body in every scene."""


def friction_preset(friction: str | Sequence[float]) -> tuple[float, float]:
    """(tangential, torsional) friction from a preset name or an explicit pair.

    Args:
        friction: ``"normal"`` (0.6 / 0.02), ``"hard"`` (0.3 / 0.002), or two floats.

    Raises:
        ConfigError: unknown preset name or a pair that is not two non-negative numbers.
    """
    if isinstance(friction, str):
        key = friction.strip().lower()
        if key not in FRICTION_PRESETS:
            raise ConfigError(
                f"unknown friction preset {friction!r}", f"use one of {', '.join(FRICTION_PRESETS)}"
            )
        return FRICTION_PRESETS[key]
    pair = tuple(float(v) for v in friction)
    if len(pair) != 2 or min(pair) < 0:
        raise ConfigError(
            f"friction {friction!r} is not two non-negative numbers", "pass (tangential, torsional)"
        )
    return pair[0], pair[1]


@dataclass(frozen=True)
class SolverOptions:
    """MuJoCo solver settings; defaults are the validation protocol (docs/protocol.md).

    Attributes:
        timestep: seconds per step.
        integrator: ``"implicitfast"``, ``"implicit"``, ``"euler"`` or ``"rk4"``.
        cone: ``"elliptic"`` or ``"pyramidal"``.
        impratio: frictional-to-normal constraint impedance ratio.
        noslip_iterations: no-slip solver iterations (0 disables it).
        gravity: (3,) m/s², world frame.
    """

    timestep: float = 0.004
    integrator: Literal["implicitfast", "implicit", "euler", "rk4"] = "implicitfast"
    cone: Literal["elliptic", "pyramidal"] = "elliptic"
    impratio: float = 10.0
    noslip_iterations: int = 2
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ContactOptions:
    """Hand–object contact settings (applied through the object's geoms, which have priority).

    Attributes:
        friction: (tangential, torsional) coefficients; see :func:`friction_preset`.
        condim: contact dimensionality (1 frictionless, 3 tangential, 4 + torsional, 6 + rolling).
        margin: metres; contacts become active this far before touching (refinement: 0.001).
        gap: metres; contacts within ``margin - gap`` are detected but inactive
            (``gap = margin`` gives distance-only detection).
        hand_self_collision: also collide hand geoms with each other (MJCF exclusions and
            parent–child filtering still apply).
        object_priority: the object's geoms have priority, so a hand–object contact takes the
            object's friction, solref and solimp (default). ``False``: every geom gets
            ``friction`` and ``condim`` and MuJoCo mixes solref/solimp of the two geoms
            (``solmix``), as DexGraspBench's scene does.
        hand_solref: (timeconst, dampratio) set on every hand geom (None keeps the model's).
        hand_solimp: (dmin, dmax, width) set on every hand geom (None keeps the model's).
    """

    friction: tuple[float, float] = FRICTION_PRESETS["normal"]
    condim: int = 4
    margin: float = 0.0
    gap: float = 0.0
    hand_self_collision: bool = False
    object_priority: bool = True
    hand_solref: tuple[float, float] | None = None
    hand_solimp: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class RootWeld:
    """A hand root that is a free body held by a weld to a mocap target (``root_mode="weld"``).

    Attributes:
        anchor: (3,) metres, root-body frame: the point the weld holds (the origin of the frame
            another tool welds, e.g. DexGraspBench's hand-file frame).
        solref: (timeconst s, dampratio) of the weld.
        solimp: (dmin, dmax, width, midpoint, power) of the weld.
    """

    anchor: tuple[float, float, float] = (0.0, 0.0, 0.0)
    solref: tuple[float, float] = (0.02, 1.0)
    solimp: tuple[float, float, float, float, float] = (0.9, 0.95, 0.001, 0.5, 2.0)


@dataclass
class Scene:
    """A compiled hand + object scene and the indices needed to drive it.

    Attributes:
        model: the compiled ``mujoco.MjModel``.
        root_mode: ``"mocap"`` (root moved kinematically through ``data.mocap_*``), ``"weld"``
            (a free root held by a weld to the mocap body ``root_mocap_id``; both are placed
            by :meth:`set_hand`, the mocap moves it) or
            ``"free"`` (root on a free joint, ``qpos[root_qpos_adr : +7]``).
        joint_names: hand joints in MuJoCo order, length n (no free joint).
        hand_qpos_adr: (n,) int, ``qpos`` index of each hand joint.
        hand_dof_adr: (n,) int, ``qvel`` index of each hand joint.
        root_body_id: body id of the hand root.
        root_mocap_id: mocap index of the root (-1 unless ``root_mode == "mocap"``).
        root_qpos_adr: ``qpos`` index of the root free joint (-1 unless ``root_mode == "free"``).
        object_body_id: body id of the object.
        object_free: whether the object has a free joint (else it is a mocap body: fixed
            unless its mocap pose is changed).
        object_qpos_adr: ``qpos`` index of the object free joint (-1 when not free).
        object_dof_adr: ``qvel`` index of the object free joint (-1 when not free).
        object_mocap_id: mocap index of the object (-1 when free).
        object_mass: kg.
        hand_geom_ids: (h,) int, hand geoms that collide with the object.
        object_geom_ids: (k,) int, one geom per convex piece.
        contact: the contact options the scene was built with.
        solver: the solver options the scene was built with.
    """

    model: mujoco.MjModel
    root_mode: str
    joint_names: tuple[str, ...]
    hand_qpos_adr: np.ndarray
    hand_dof_adr: np.ndarray
    root_body_id: int
    root_mocap_id: int
    root_qpos_adr: int
    object_body_id: int
    object_free: bool
    object_qpos_adr: int
    object_dof_adr: int
    object_mocap_id: int
    object_mass: float
    hand_geom_ids: np.ndarray
    object_geom_ids: np.ndarray
    contact: ContactOptions
    solver: SolverOptions
    _scratch: Any = field(default=None, repr=False)

    @property
    def n_joints(self) -> int:
        """Number of hand joints n."""
        return len(self.joint_names)

    def make_data(self) -> mujoco.MjData:
        """A fresh ``MjData`` at the model's default state."""
        import mujoco

        return mujoco.MjData(self.model)

    # ------------------------------------------------------------------ state setters

    def set_hand(self, data: mujoco.MjData, root_pose: np.ndarray, q: np.ndarray) -> None:
        """Place the hand: root pose (7,) world frame, joints q (n,) radians / metres.

        Velocities are left unchanged; call ``mujoco.mj_resetData`` first for a clean state.
        """
        root_pose = np.asarray(root_pose, dtype=np.float64)
        q = np.asarray(q, dtype=np.float64)
        if root_pose.shape != (7,) or q.shape != (self.n_joints,):
            raise ConfigError(
                f"hand pose has shapes {root_pose.shape} + {q.shape}, expected (7,) + ({self.n_joints},)",
                "pass the root pose (position + quaternion w,x,y,z) and the joints in MuJoCo order",
            )
        quat = root_pose[3:] / np.linalg.norm(root_pose[3:])
        if self.root_mode in ("mocap", "weld"):
            data.mocap_pos[self.root_mocap_id] = root_pose[:3]
            data.mocap_quat[self.root_mocap_id] = quat
        if self.root_mode != "mocap":
            data.qpos[self.root_qpos_adr : self.root_qpos_adr + 3] = root_pose[:3]
            data.qpos[self.root_qpos_adr + 3 : self.root_qpos_adr + 7] = quat
        data.qpos[self.hand_qpos_adr] = q

    def set_object_pose(self, data: mujoco.MjData, pose: np.ndarray) -> None:
        """Place the object at ``pose`` (7,) in the world (object frame origin + w,x,y,z)."""
        pose = np.asarray(pose, dtype=np.float64)
        if pose.shape != (7,):
            raise ConfigError(
                f"object pose has shape {pose.shape}, expected (7,)", "pass position + quaternion"
            )
        quat = pose[3:] / np.linalg.norm(pose[3:])
        if self.object_free:
            data.qpos[self.object_qpos_adr : self.object_qpos_adr + 3] = pose[:3]
            data.qpos[self.object_qpos_adr + 3 : self.object_qpos_adr + 7] = quat
        else:
            data.mocap_pos[self.object_mocap_id] = pose[:3]
            data.mocap_quat[self.object_mocap_id] = quat

    def object_pose(self, data: mujoco.MjData) -> np.ndarray:
        """Current object pose (7,) in the world, from ``qpos`` (free) or the mocap pose."""
        if self.object_free:
            return np.array(data.qpos[self.object_qpos_adr : self.object_qpos_adr + 7])
        return np.concatenate([data.mocap_pos[self.object_mocap_id], data.mocap_quat[self.object_mocap_id]])

    # ------------------------------------------------------------------ derived quantities

    def actuator_targets(self, q: np.ndarray) -> np.ndarray:
        """Position-actuator targets that hold the hand at joints ``q``.

        The target of each actuator is its length at ``q`` (joint angle × gear for a joint
        transmission, the tendon length for a tendon transmission), so a position actuator
        ``kp (ctrl - length)`` is at rest exactly at ``q``.

        Args:
            q: (n,) or (k, n) hand joints, MuJoCo order.

        Returns:
            (nu,) or (k, nu) float64 actuator targets.
        """
        import mujoco

        q = np.asarray(q, dtype=np.float64)
        single = q.ndim == 1
        q2 = np.atleast_2d(q)
        if q2.shape[1] != self.n_joints:
            raise ConfigError(
                f"q has {q2.shape[1]} joints, the hand has {self.n_joints}", "pass joints in MuJoCo order"
            )
        if self._scratch is None:
            self._scratch = mujoco.MjData(self.model)
        d = self._scratch
        out = np.empty((len(q2), self.model.nu))
        for i, row in enumerate(q2):
            d.qpos[self.hand_qpos_adr] = row
            mujoco.mj_kinematics(self.model, d)
            mujoco.mj_comPos(self.model, d)
            mujoco.mj_tendon(self.model, d)
            mujoco.mj_transmission(self.model, d)
            out[i] = d.actuator_length
        return out[0] if single else out

    def hand_object_penetration(self, data: mujoco.MjData) -> float:
        """Deepest hand–object penetration (metres, >= 0) at the current positions.

        Runs ``mj_kinematics`` and ``mj_collision`` on ``data`` (overwriting its contacts) and
        reads the signed distance of every hand–object contact.
        """
        import mujoco

        mujoco.mj_kinematics(self.model, data)
        mujoco.mj_collision(self.model, data)
        return _deepest(data, lambda g: np.logical_xor(*np.isin(g, self.object_geom_ids).T))

    def hand_self_penetration(self, data: mujoco.MjData) -> float:
        """Deepest penetration between two hand geoms (m, >= 0) among the contacts of the
        last :meth:`hand_object_penetration` (0 unless the scene has hand self-collision)."""
        return _deepest(data, lambda g: np.logical_and(*np.isin(g, self.hand_geom_ids).T))


def _deepest(data: mujoco.MjData, pairs: Callable[[np.ndarray], np.ndarray]) -> float:
    """Deepest penetration (m, >= 0) among the current contacts whose (ncon, 2) geom ids
    ``pairs`` selects (a function of them returning a mask)."""
    if data.ncon == 0:
        return 0.0
    chosen = pairs(data.contact.geom[: data.ncon])
    if not chosen.any():
        return 0.0
    return float(max(0.0, -data.contact.dist[: data.ncon][chosen].min()))


# ---------------------------------------------------------------------- object pieces

_PIECE_RE = re.compile(r"convex_piece_(\d+)\.obj$")


def _obj_vertices(path: Path) -> np.ndarray:
    """(V, 3) float64 vertices of a Wavefront OBJ file (faces are not needed: pieces are convex)."""
    rows = []
    with path.open() as fh:
        for line in fh:
            if line.startswith("v "):
                parts = line.split()
                rows.append((float(parts[1]), float(parts[2]), float(parts[3])))
    if len(rows) < 4:
        raise ObjectError(
            f"{path} has {len(rows)} vertices, a convex piece needs at least 4", "prepare the object again"
        )
    verts = np.asarray(rows, dtype=np.float64)
    if not np.isfinite(verts).all():
        raise ObjectError(f"{path} has non-finite vertices", "prepare the object again")
    return verts


def load_convex_pieces(obj: Any, scale: float) -> list[np.ndarray]:
    """Vertices of an object's convex pieces, scaled to metres.

    Args:
        obj: an object folder (``<obj>/urdf/meshes/convex_piece_<k>.obj``, docs/protocol.md layout)
            or anything with ``convex_piece_paths`` (a ``PreparedObject``).
        scale: metres per normalised unit (the object's AABB diagonal is ``2 * scale`` m).

    Returns:
        One (V_k, 3) float64 array per piece, metres, object frame, in piece order k.

    Raises:
        ObjectError: no pieces found, or a piece is unreadable.
    """
    if hasattr(obj, "convex_piece_paths"):
        paths = [Path(p) for p in obj.convex_piece_paths]
        where = getattr(obj, "folder", str(obj))
    else:
        folder = Path(obj)
        where = str(folder)
        found = [
            (int(m.group(1)), p)
            for p in (folder / "urdf" / "meshes").glob("convex_piece_*.obj")
            if (m := _PIECE_RE.search(p.name))
        ]
        paths = [p for _, p in sorted(found)]
    if not paths:
        raise ObjectError(
            f"no convex pieces under {where}/urdf/meshes/convex_piece_<k>.obj",
            "prepare the object with `dexonomy objects prepare`",
        )
    if not (np.isfinite(scale) and scale > 0):
        raise ConfigError(
            f"object scale {scale!r} is not a positive number", "pass metres per normalised unit"
        )
    return [_obj_vertices(p) * float(scale) for p in paths]


def _hull_volume(verts: np.ndarray, k: int) -> float:
    from scipy.spatial import ConvexHull, QhullError

    try:
        return float(ConvexHull(verts).volume)
    except QhullError:
        raise ObjectError(
            f"convex piece {k} is degenerate (flat or too few points)", "prepare the object again"
        ) from None


# ---------------------------------------------------------------------- the builder

_INTEGRATORS = {"euler": 0, "rk4": 1, "implicit": 2, "implicitfast": 3}
_CONES = {"pyramidal": 0, "elliptic": 1}


def _subtree(model: mujoco.MjModel, root: int) -> np.ndarray:
    ids = np.arange(model.nbody)
    inside = np.zeros(model.nbody, dtype=bool)
    inside[root] = True
    for b in ids[root + 1 :]:  # bodies are in depth-first order: parents come first
        inside[b] = inside[model.body_parentid[b]]
    return inside


def build_scene(
    hand: Any,
    pieces: Sequence[np.ndarray],
    *,
    root_body: str | None = None,
    root_mode: Literal["mocap", "free", "weld"] = "mocap",
    object_free: bool = True,
    object_mass: float = 0.1,
    contact: ContactOptions | None = None,
    solver: SolverOptions | None = None,
    root_weld: RootWeld | None = None,
) -> Scene:
    """Compile a scene of ``hand`` and one object made of convex ``pieces``.

    Args:
        hand: a ``LoadedHand`` (uses ``.spec`` and ``.root_body``; the spec is copied, never
            changed) or a ``mujoco.MjSpec`` together with ``root_body``.
        pieces: one (V_k, 3) array of vertices per convex piece, metres, object frame; MuJoCo
            uses the convex hull of each.
        root_body: name of the hand's root body (default ``hand.root_body``); it must be a
            child of the world.
        root_mode: ``"mocap"``: the root is a mocap body moved kinematically (validation);
            ``"free"``: the root keeps (or gets) a free joint; ``"weld"``: a free root held
            by ``root_weld`` (default :class:`RootWeld`) to a mocap target.
        object_free: give the object a free joint (validation); otherwise it is a mocap body,
            fixed where :meth:`Scene.set_object_pose` puts it (refinement).
        object_mass: kg; the density of every piece is set so that the pieces sum to this
            mass, and MuJoCo computes the inertia from the pieces.
        contact: hand–object contact options (default: protocol ``normal`` friction, condim 4).
        solver: solver options (default: the validation protocol).

    Returns:
        The compiled :class:`Scene`.

    Raises:
        HandDescriptionError: the root body is missing or not a child of the world.
        ObjectError: no pieces, or a degenerate piece.
    """
    import mujoco

    contact = contact or ContactOptions()
    solver = solver or SolverOptions()
    if isinstance(hand, mujoco.MjSpec):
        base = hand
        root_name = root_body
    else:
        base = hand.spec
        root_name = root_body or hand.root_body
    if not root_name:
        raise HandDescriptionError("no root body given for the hand", "pass root_body= or a LoadedHand")
    if root_mode not in ("mocap", "free", "weld"):
        raise ConfigError(
            f"root_mode {root_mode!r} is not 'mocap', 'free' or 'weld'", "pick one of the three"
        )
    if not pieces:
        raise ObjectError("the object has no convex pieces", "pass at least one (V, 3) vertex array")

    spec = base.copy()
    root = spec.body(root_name)
    if root is None:
        names = sorted(b.name for b in spec.bodies if b.name)
        raise HandDescriptionError(
            f"root body {root_name!r} is not in the hand model", f"valid bodies: {', '.join(names)}"
        )
    _attach_root(spec, root, root_name, root_mode, root_weld or RootWeld())
    _set_hand_contacts(spec, contact)
    _add_object(spec, pieces, object_mass, object_free, contact)
    _set_solver(spec, solver)
    return _index_scene(spec.compile(), root_name, root_mode, object_free, contact, solver)


def _attach_root(spec: Any, root: Any, root_name: str, root_mode: str, weld: RootWeld) -> None:
    """The hand root as a mocap body, a free body, or a free body welded to a mocap target."""
    import mujoco

    free_joints = [j for j in root.joints if j.type == mujoco.mjtJoint.mjJNT_FREE]
    if root_mode == "mocap":
        for j in free_joints:
            spec.delete(j)
        if root.joints:
            raise HandDescriptionError(
                f"root body {root_name!r} has non-free joints {[j.name for j in root.joints]}",
                "lock them in the hand description or use root_mode='free'",
            )
        root.mocap = True
    elif not free_joints:
        root.add_freejoint(name=f"{root_name}_root")
    if root_mode == "weld":
        target = spec.worldbody.add_body(name=ROOT_TARGET_BODY)
        target.mocap = True
        eq = spec.add_equality()
        eq.type = mujoco.mjtEq.mjEQ_WELD
        eq.objtype = mujoco.mjtObj.mjOBJ_BODY
        eq.name1 = ROOT_TARGET_BODY
        eq.name2 = root_name
        data = np.zeros(len(eq.data))
        # MuJoCo holds body2's point `anchor` to body1's point `relpos`: the same point of the
        # root's frame, so the target's pose is the root body's pose; relative rotation identity
        data[:3] = weld.anchor
        data[3:6] = weld.anchor
        data[6] = 1.0
        data[10] = 1.0  # torque scale
        eq.data = data.tolist()
        eq.solref = list(weld.solref)
        eq.solimp = list(weld.solimp)


def _set_hand_contacts(spec: Any, contact: ContactOptions) -> None:
    """Hand geoms collide only with the object (and each other when asked), with its contact
    parameters."""
    mu, mu_t = contact.friction
    for g in spec.geoms:
        if g.contype or g.conaffinity:
            g.contype = HAND_BIT
            g.conaffinity = OBJECT_BIT | (HAND_BIT if contact.hand_self_collision else 0)
            if not contact.object_priority:
                g.friction = [mu, mu_t, float(g.friction[2])]
                g.condim = contact.condim
            if contact.hand_solref is not None:
                g.solref = list(contact.hand_solref)
            if contact.hand_solimp is not None:
                solimp = list(g.solimp)
                solimp[:3] = contact.hand_solimp
                g.solimp = solimp


def _add_object(
    spec: Any, pieces: Sequence[np.ndarray], object_mass: float, object_free: bool, contact: ContactOptions
) -> None:
    """The object: convex mesh pieces of uniform density summing to ``object_mass``."""
    import mujoco

    mu, mu_t = contact.friction
    pieces = [np.asarray(p, dtype=np.float64).reshape(-1, 3) for p in pieces]
    volumes = [_hull_volume(p, k) for k, p in enumerate(pieces)]
    density = object_mass / float(sum(volumes))
    body = spec.worldbody.add_body(name=OBJECT_BODY)
    if object_free:
        body.add_freejoint(name=f"{OBJECT_BODY}_root")
    else:
        body.mocap = True
    for k, verts in enumerate(pieces):
        mesh = spec.add_mesh(name=f"{OBJECT_BODY}_piece_{k}")
        mesh.uservert = verts.ravel().tolist()
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_CONVEX
        geom = body.add_geom(
            name=f"{OBJECT_BODY}_piece_{k}", type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh.name
        )
        geom.density = density
        geom.contype = OBJECT_BIT
        geom.conaffinity = HAND_BIT
        geom.condim = contact.condim
        geom.friction = [mu, mu_t, 0.0001]
        geom.priority = 1 if contact.object_priority else 0
        geom.margin = contact.margin
        geom.gap = contact.gap


def _set_solver(spec: Any, solver: SolverOptions) -> None:
    opt = spec.option
    opt.timestep = solver.timestep
    opt.integrator = _INTEGRATORS[solver.integrator]
    opt.cone = _CONES[solver.cone]
    opt.impratio = solver.impratio
    opt.noslip_iterations = solver.noslip_iterations
    opt.gravity = list(solver.gravity)


def _index_scene(
    model: Any,
    root_name: str,
    root_mode: str,
    object_free: bool,
    contact: ContactOptions,
    solver: SolverOptions,
) -> Scene:
    """The compiled scene with the addresses of its hand joints, root, object and geoms."""
    import mujoco

    root_id = model.body(root_name).id
    if model.body_parentid[root_id] != 0:
        raise HandDescriptionError(
            f"root body {root_name!r} is not a child of the world", "name the hand's top body"
        )
    obj_id = model.body(OBJECT_BODY).id
    in_hand = _subtree(model, root_id)
    hand_joints = [
        j
        for j in range(model.njnt)
        if in_hand[model.jnt_bodyid[j]] and model.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE
    ]
    hand_geoms = np.array(
        [g for g in range(model.ngeom) if in_hand[model.geom_bodyid[g]] and model.geom_contype[g]],
        dtype=np.int64,
    )
    obj_geoms = np.array([g for g in range(model.ngeom) if model.geom_bodyid[g] == obj_id], dtype=np.int64)
    root_qpos = -1
    if root_mode != "mocap":
        jid = next(j for j in range(model.njnt) if model.jnt_bodyid[j] == root_id)
        root_qpos = int(model.jnt_qposadr[jid])
    obj_qpos = obj_dof = -1
    if object_free:
        jid = next(j for j in range(model.njnt) if model.jnt_bodyid[j] == obj_id)
        obj_qpos, obj_dof = int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
    return Scene(
        model=model,
        root_mode=root_mode,
        joint_names=tuple(model.joint(j).name for j in hand_joints),
        hand_qpos_adr=np.array([model.jnt_qposadr[j] for j in hand_joints], dtype=np.int64),
        hand_dof_adr=np.array([model.jnt_dofadr[j] for j in hand_joints], dtype=np.int64),
        root_body_id=int(root_id),
        root_mocap_id=int(
            model.body_mocapid[model.body(ROOT_TARGET_BODY).id if root_mode == "weld" else root_id]
        ),
        root_qpos_adr=root_qpos,
        object_body_id=int(obj_id),
        object_free=object_free,
        object_qpos_adr=obj_qpos,
        object_dof_adr=obj_dof,
        object_mocap_id=int(model.body_mocapid[obj_id]),
        object_mass=float(model.body_mass[obj_id]),
        hand_geom_ids=hand_geoms,
        object_geom_ids=obj_geoms,
        contact=contact,
        solver=solver,
    )
