"""Simulation-based local refinement of one hand pose in MuJoCo (METHOD.md §4, paper §IV-C).

The object is fixed (a mocap body); the hand starts at the template joints with its root where
the alignment put it. How one attempt runs:

1. **Targets.** Each template contact ``i`` is a hand point ``p_h`` fixed in its link. Its target
   ``p_o`` is the nearest point of the object's convex pieces (coal), computed once at the start
   and then **fixed in the world** (``recompute_targets=False``, the paper's choice: the hand
   cannot drift along the surface); ``recompute_targets=True`` recomputes it every outer step.
2. **Virtual forces.** ``f_i = k_n ((p_o - p_h)·n) n + k_t (the rest of p_o - p_h)`` with ``n``
   the object's outward normal at ``p_o`` (3000 N/m and 600 N/m by default), mapped to generalised
   forces ``τ = Σ J_i^T f_i`` with ``J_i`` the (3, nv) point Jacobian of ``p_h`` on its link
   (``mj_jac``), written to ``qfrc_applied`` before every step (``mj_step1`` / ``mj_step2``, so
   the Jacobians are those of the current pose). The root's six free-joint columns take their
   share too: **the root is free but held** by a soft weld (``root_weld_solref``) to a mocap
   body at its start pose, so it yields to the forces by about a millimetre and a few degrees
   (enough for a finger whose joints cannot close its gap alone) and no more.
3. **Quasi-static.** ``outer_steps`` (20) × ``substeps`` (10) steps of ``timestep`` (2 ms);
   before each outer step the velocities are zeroed and the position actuators' targets are set
   to the current joints (they damp, they do not pull back). Gravity off, frictionless contacts
   (condim 1), pyramidal cone.
4. **Margin.** Hand–object contacts have a ≈1 mm margin with gap 0 (``contact_margin_m`` on the
   object plus the hand geoms' ``self_contact_margin_m``: MuJoCo adds a pair's margins), so a
   contact is *active* before touch: MuJoCo repels the hand before it penetrates and the contact
   distances end in about [0, 2 mm]. Hand–hand pairs get twice the hand geoms' margin.
5. **Early stop** once no contact got closer to its target by more than ``early_stop_m`` (0.1 mm)
   in an outer step and nothing penetrates; then, while a link is inside the object or another
   link, up to ``relax_outer_steps`` outer steps with the springs off let the contacts push it
   back out.

Filters (in order, each with a one-line reason): joint limits (clipped within ``joint_limit_tol``,
rejected beyond), hand–object penetration (MuJoCo ``mj_geomDistance`` between every hand
collision geom and every object piece), hand–hand penetration (coal, the hand's collision
exclusions), required-contact groups (a link of each within 2 mm), grasp-quality QP below 0.001 at
μ (0.6, 0.02) over the contacts found.

Outputs:

* **contacts found**: hand–object contacts within ``contact_distance_m`` (MuJoCo's collision
  routines with a detection-only margin: robust normals even when touching), with the QP's
  normal force at each.
* **pre-grasp**: the object's margin is raised to ``pregrasp_margin_m + pregrasp_push_m``
  (gap 0) and MuJoCo pushes the hand away — fingers open and, since the weld target now follows
  the root every outer step, the root backs off — until every hand geom is at least
  ``pregrasp_margin_m`` from the object; the clearance reached is measured with
  ``mj_geomDistance`` and must be ``>= pregrasp_margin_m - pregrasp_tolerance_m``. Short of
  it, the root backs out kinematically along the palm normal or a tilted line
  (``pregrasp_retreat_tilts_deg``). A template with a palm contact instead keeps the root at
  the grasp pose and opens only the fingers (``pregrasp_palm_stays``; the other links must
  clear ``pregrasp_palm_clearance_m``): the validator then closes the fingers round an object
  already at the palm instead of sweeping them into it on the way in. Where the fingers cannot
  open that clear (proximal phalanges over a flat face), the whole hand backs out as above
  (``pregrasp_palm_fallback``).
* **squeeze** (contact-aware, METHOD §4): the QP contact forces (×``squeeze_gain``) on the object
  become hand joint torques ``τ = Σ J_i^T F_i`` at the hand-side contact points; the actuator
  forces ``u`` that produce them solve ``Mᵀ u ≈ τ`` in least squares (``M`` = actuator moment
  matrix, nu × hand dofs: Shadow's tendons and Inspire's couplings have fewer actuators than
  joints); position targets are ``ctrl = length + u / kp`` (clipped to the control range); the
  squeeze pose stored is the joint configuration those targets reach with contacts off, root
  held, after ``squeeze_steps`` quasi-static steps.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from collections.abc import Hashable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from dexonomy_plugins.refine_mujoco.config import MujocoRefineConfig

from dexonomy_core.errors import ConfigError
from dexonomy_core.records.grasp import HandPose, MeasuredContact
from dexonomy_core.so3 import IDENTITY_POSE, pose_inverse, pose_to_matrix, quat_normalize, quat_rotate

if TYPE_CHECKING:
    import mujoco

    from dexonomy_core.hand.collision import ConvexObject, HandCollision
    from dexonomy_core.records.template import GraspTemplate
    from dexonomy_core.sim.scene import Scene

FILTERS = ("joint_limits", "penetration", "self_penetration", "contact", "quality", "pregrasp")
"""Filter names in the order they run (``StageVerdict.filter`` / ``Drop.filter``)."""

ROOT_TARGET = "refine_root_target"
"""Name of the mocap body the hand root is welded to."""
ROOT_WELD = "dexonomy_root_weld"
"""Name of the weld equality that holds the hand root to :data:`ROOT_TARGET`."""


@dataclass
class RefineOutcome:
    """What the refinement of one attempt produced.

    Attributes:
        passed: every filter passed and the three poses exist.
        reason: why it failed, one line (``""`` when it passed).
        filter: the filter that failed (one of :data:`FILTERS`, ``""`` when it passed).
        checks: filter name -> passed, for the filters that ran, in order.
        joint_names: hand joints, MuJoCo order (the order of every ``qpos``).
        start: the pose refinement started from.
        grasp: the refined grasp pose (also set for a failed attempt).
        pregrasp: the pre-grasp pose (None if not reached).
        squeeze: the squeeze pose (None if not reached).
        contacts: contacts found at the grasp pose.
        link_distances: link -> signed distance to the object at the grasp pose, metres
            (links farther than 5 cm are left out).
        target_distances: (m,) metres, each template contact's hand point to its target at the end.
        start_penetration: deepest hand–object penetration at the start pose, metres (>= 0).
        penetration: deepest hand–object penetration at the grasp pose, metres (>= 0).
        self_penetration: deepest hand–hand penetration at the grasp pose, metres (>= 0).
        quality: grasp-quality QP residual at the grasp pose (NaN if not solved).
        pregrasp_clearance: smallest hand–object distance at the pre-grasp pose, metres (NaN
            if not computed).
        squeeze_ctrl: (nu,) actuator targets of the squeeze (None if not computed).
        steps: MuJoCo steps of the refinement itself.
        seconds: wall time, s.
    """

    passed: bool
    reason: str = ""
    filter: str = ""
    checks: dict[str, bool] = field(default_factory=dict)
    joint_names: tuple[str, ...] = ()
    start: HandPose | None = None
    grasp: HandPose | None = None
    pregrasp: HandPose | None = None
    squeeze: HandPose | None = None
    contacts: tuple[MeasuredContact, ...] = ()
    link_distances: dict[str, float] = field(default_factory=dict)
    target_distances: np.ndarray = field(default_factory=lambda: np.zeros(0))
    start_penetration: float = float("nan")
    penetration: float = float("nan")
    self_penetration: float = float("nan")
    quality: float = float("nan")
    pregrasp_clearance: float = float("nan")
    squeeze_ctrl: np.ndarray | None = None
    steps: int = 0
    seconds: float = 0.0

    def metrics(self) -> dict[str, float]:
        """Scalar metrics (SI units in the names) for records and logs."""
        out = {
            "start_penetration_m": self.start_penetration,
            "penetration_m": self.penetration,
            "self_penetration_m": self.self_penetration,
            "quality": self.quality,
            "pregrasp_clearance_m": self.pregrasp_clearance,
            "steps": float(self.steps),
            "contacts_found": float(len(self.contacts)),
            "seconds": self.seconds,
        }
        if self.start is not None and self.grasp is not None:
            out["root_shift_m"] = float(np.linalg.norm(self.grasp.root_pose[:3] - self.start.root_pose[:3]))
        if len(self.target_distances):
            out["max_target_distance_m"] = float(np.max(self.target_distances))
        for link, d in self.link_distances.items():
            out[f"link_distance_m/{link}"] = d
        return out


@dataclass
class _SceneBundle:
    """A compiled refinement scene with everything per object-scale that the loop needs."""

    scene: Scene
    data: mujoco.MjData
    convex: ConvexObject
    target_mocap: int
    object_margin: np.ndarray
    object_gap: np.ndarray
    geom_link: dict[int, str]
    body_ids: dict[str, int]
    root_dofs: np.ndarray
    limited: np.ndarray
    ranges: np.ndarray


@dataclass(frozen=True)
class _TemplateContacts:
    """A template's contacts on the hand: body ids, points and normals in the link frames,
    spring gains, and whether one is on the palm."""

    bodies: np.ndarray
    p_link: np.ndarray
    n_link: np.ndarray
    gain: np.ndarray
    has_palm: bool


class Refiner:
    """Refines hand poses of one hand against objects given as convex pieces.

    Scenes are compiled once per object-scale key and cached (``config.scene_cache``).

    Args:
        hand: a ``LoadedHand`` (``dexonomy_core.hand.load_hand``).
        config: a :class:`MujocoRefineConfig` (or a mapping of its values).
    """

    def __init__(self, hand: Any, config: MujocoRefineConfig | dict[str, Any] | None = None) -> None:
        self.config: MujocoRefineConfig = (
            config
            if isinstance(config, MujocoRefineConfig)
            else MujocoRefineConfig.model_validate(dict(config or {}))
        )
        self.hand = hand
        self._scenes: OrderedDict[Hashable, _SceneBundle] = OrderedDict()
        self._collision: HandCollision | None = None
        desc = hand.description
        self.fingers = {f.name: tuple(f.links) for f in desc.fingers}
        self.palm_links = tuple(desc.palm_links)
        # the contacts found at the grasp pose of the attempt being refined, and their QP forces
        self._found: list[tuple[Any, ...]] = []
        self._forces: np.ndarray | None = None

    # ------------------------------------------------------------------ scenes

    def _spec_with_weld(self) -> mujoco.MjSpec:
        import mujoco

        spec = self.hand.spec.copy()
        target = spec.worldbody.add_body(name=ROOT_TARGET)
        target.mocap = True
        eq = spec.add_equality()
        eq.name = ROOT_WELD
        eq.type = mujoco.mjtEq.mjEQ_WELD
        eq.objtype = mujoco.mjtObj.mjOBJ_BODY
        eq.name1 = self.hand.root_body
        eq.name2 = ROOT_TARGET
        data = np.zeros(len(eq.data))
        data[6] = 1.0  # relative pose: identity (anchor 0, relpos 0, relquat 1 0 0 0)
        data[10] = 1.0  # torque scale
        eq.data = data.tolist()
        eq.solref = list(self.config.root_weld_solref)
        return spec

    def scene_for(self, key: Hashable, pieces: Sequence[np.ndarray]) -> _SceneBundle:
        """The compiled scene of one object-scale (built on first use, then cached).

        Args:
            key: any hashable naming the object-scale (``(object_id, scale)``).
            pieces: (V_k, 3) vertices per convex piece, metres, object frame (at scale).
        """
        if key in self._scenes:
            self._scenes.move_to_end(key)
            return self._scenes[key]
        import mujoco

        from dexonomy_core.hand.collision import ConvexObject
        from dexonomy_core.sim.scene import ContactOptions, SolverOptions, build_scene

        cfg = self.config
        scene = build_scene(
            self._spec_with_weld(),
            pieces,
            root_body=self.hand.root_body,
            root_mode="free",
            object_free=False,
            contact=ContactOptions(
                friction=cfg.quality_friction,
                condim=1,
                margin=cfg.contact_margin_m,
                gap=0.0,
                hand_self_collision=cfg.hand_self_collision,
            ),
            solver=SolverOptions(
                timestep=cfg.timestep,
                integrator="euler",
                cone="pyramidal",
                impratio=1.0,
                noslip_iterations=0,
                gravity=(0.0, 0.0, 0.0),
            ),
        )
        model = scene.model
        obj = scene.object_geom_ids
        model.geom_solref[obj] = cfg.contact_solref
        model.geom_solimp[obj, :3] = cfg.contact_solimp
        hand_geoms = np.asarray(scene.hand_geom_ids, dtype=int)
        if cfg.self_contact_solref is not None:
            # hand–hand pairs mix two hand geoms (this solref); hand–object pairs take the
            # object geoms' parameters (they have the higher priority, see dexonomy_core.sim
            # .scene), so they keep contact_solref/solimp. (MuJoCo 4.1 removed geom_solmix.)
            model.geom_solref[hand_geoms] = cfg.self_contact_solref
        if cfg.self_contact_margin_m > 0:
            # MuJoCo adds a pair's two geom margins: hand–hand pairs get 2x this, hand–object
            # pairs contact_margin_m + this
            model.geom_margin[hand_geoms] = np.maximum(
                model.geom_margin[hand_geoms], cfg.self_contact_margin_m
            )
        if cfg.joint_limit_solref is not None:
            # stiff joint limits: the virtual springs must not drag a joint far past its range
            model.jnt_solref[:] = cfg.joint_limit_solref
        if not cfg.hold_actuators:
            model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
        geom_link = {int(g): model.body(int(model.geom_bodyid[g])).name for g in scene.hand_geom_ids}
        body_ids = {model.body(b).name: b for b in range(model.nbody)}
        hand_jnt = [model.joint(n).id for n in scene.joint_names]
        root_dof0 = int(
            model.jnt_dofadr[next(j for j in range(model.njnt) if model.jnt_bodyid[j] == scene.root_body_id)]
        )
        bundle = _SceneBundle(
            scene=scene,
            data=mujoco.MjData(model),
            convex=ConvexObject.from_pieces(list(pieces)),
            target_mocap=int(model.body_mocapid[model.body(ROOT_TARGET).id]),
            object_margin=np.array(model.geom_margin[scene.object_geom_ids]),
            object_gap=np.array(model.geom_gap[scene.object_geom_ids]),
            geom_link=geom_link,
            body_ids=body_ids,
            root_dofs=np.arange(root_dof0, root_dof0 + 6),
            limited=np.array([bool(model.jnt_limited[j]) for j in hand_jnt]),
            ranges=np.array([model.jnt_range[j] for j in hand_jnt], dtype=np.float64),
        )
        self._scenes[key] = bundle
        while len(self._scenes) > cfg.scene_cache:
            self._scenes.popitem(last=False)
        return bundle

    @property
    def collision(self) -> HandCollision:
        """coal collision geometry of the hand (self-penetration), built on first use."""
        if self._collision is None:
            from dexonomy_core.hand.collision import HandCollision

            self._collision = HandCollision.from_loaded_hand(self.hand)
        return self._collision

    # ------------------------------------------------------------------ state helpers

    @staticmethod
    def _root_pose(b: _SceneBundle) -> np.ndarray:
        a = b.scene.root_qpos_adr
        pose = np.array(b.data.qpos[a : a + 7])
        pose[3:] = quat_normalize(pose[3:])
        return pose

    def _hand_pose(self, b: _SceneBundle) -> HandPose:
        return HandPose(root_pose=self._root_pose(b), qpos=np.array(b.data.qpos[b.scene.hand_qpos_adr]))

    def _hold_root_here(self, b: _SceneBundle) -> None:
        pose = self._root_pose(b)
        b.data.mocap_pos[b.target_mocap] = pose[:3]
        b.data.mocap_quat[b.target_mocap] = pose[3:]

    def _reset_outer(self, b: _SceneBundle) -> None:
        """Quasi-static outer step start: zero velocities, actuator targets at the current joints."""
        import mujoco

        m, d = b.scene.model, b.data
        d.qvel[:] = 0.0
        d.qacc_warmstart[:] = 0.0
        if m.nu:
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            mujoco.mj_tendon(m, d)
            mujoco.mj_transmission(m, d)
            ctrl = np.array(d.actuator_length)
            limited = m.actuator_ctrllimited.astype(bool)
            rng = m.actuator_ctrlrange
            ctrl[limited] = np.clip(ctrl[limited], rng[limited, 0], rng[limited, 1])
            d.ctrl[:] = ctrl

    def _contact_world(self, b: _SceneBundle, bodies: np.ndarray, p_link: np.ndarray) -> np.ndarray:
        d = b.data
        rot = d.xmat[bodies].reshape(-1, 3, 3)
        return d.xpos[bodies] + np.einsum("kij,kj->ki", rot, p_link)

    def _targets(
        self, b: _SceneBundle, p_h: np.ndarray, n_h_world: np.ndarray, T_world_obj: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nearest object points (m, 3) world, outward normals (m, 3), signed distances (m,)."""
        from dexonomy_core.hand.collision import signed_distance_segments_object

        seg = np.stack([p_h, p_h], axis=1)
        res = signed_distance_segments_object(seg, 0.0, b.convex, pose_to_matrix(T_world_obj))
        p_o = res.point_object
        dist = res.distance
        delta = p_h - p_o
        norm = np.linalg.norm(delta, axis=1)
        normal = -n_h_world.copy()
        ok = norm > 1e-7
        normal[ok] = delta[ok] / norm[ok, None] * np.sign(dist[ok])[:, None]
        return p_o, normal, dist

    def _min_contact_dist(self, b: _SceneBundle, hand_hand: bool = False) -> float:
        """Smallest signed distance over the active hand–object contacts, and the hand–hand ones
        too with ``hand_hand`` (inf if none)."""
        d = b.data
        if d.ncon == 0:
            return math.inf
        dist = d.contact.dist[: d.ncon]
        if not hand_hand:
            is_obj = np.isin(d.contact.geom[: d.ncon], b.scene.object_geom_ids)
            dist = dist[is_obj[:, 0] ^ is_obj[:, 1]]
        return float(dist.min()) if len(dist) else math.inf

    # ------------------------------------------------------------------ measurements

    def link_distances(self, b: _SceneBundle, distmax: float = 0.05) -> dict[str, tuple[float, np.ndarray]]:
        """Per hand link within ``distmax``: (signed distance m, fromto (6,) world hand→object)."""
        import mujoco

        m, d = b.scene.model, b.data
        mujoco.mj_kinematics(m, d)
        out: dict[str, tuple[float, np.ndarray]] = {}
        fromto = np.zeros(6)
        for g in b.scene.hand_geom_ids:
            link = b.geom_link[int(g)]
            for o in b.scene.object_geom_ids:
                dist = mujoco.mj_geomDistance(m, d, int(g), int(o), distmax, fromto)
                if dist < distmax and (link not in out or dist < out[link][0]):
                    out[link] = (float(dist), fromto.copy())
        return out

    def self_penetration(self, b: _SceneBundle) -> tuple[float, str]:
        """Deepest hand–hand penetration (m, >= 0) and the pair that has it (``""`` if none)."""
        coll = self.collision
        d = b.data
        poses = np.tile(np.eye(4), (len(coll.link_names), 1, 1))
        for i, name in enumerate(coll.link_names):
            bid = b.body_ids[name]
            poses[i, :3, :3] = d.xmat[bid].reshape(3, 3)
            poses[i, :3, 3] = d.xpos[bid]
        res = coll.self_collision(poses, cutoff=0.0)
        if not len(res.pairs):
            return 0.0, ""
        k = int(np.argmax(res.depth))
        depth = float(res.depth[k])
        return depth, (f"{res.pairs[k][0]}–{res.pairs[k][1]}" if depth > 0 else "")

    def found_contacts(
        self, b: _SceneBundle, T_world_obj: np.ndarray
    ) -> list[tuple[str, int, np.ndarray, np.ndarray, np.ndarray, float]]:
        """Hand–object contacts within ``contact_distance_m`` at the current pose.

        Returns:
            One ``(link, body id, hand point world (3,), object point world (3,), inward
            normal world (3,), signed distance m)`` per contact, ordered by link then position.
        """
        import mujoco

        m, d = b.scene.model, b.data
        cd = self.config.contact_distance_m
        obj = b.scene.object_geom_ids
        m.geom_margin[obj] = cd
        m.geom_gap[obj] = cd
        try:
            mujoco.mj_kinematics(m, d)
            mujoco.mj_collision(m, d)
            rows = []
            for k in range(d.ncon):
                c = d.contact[k]
                g1, g2 = int(c.geom[0]), int(c.geom[1])
                o1, o2 = g1 in set(obj.tolist()), g2 in set(obj.tolist())
                if o1 == o2 or c.dist >= cd:
                    continue
                n = np.array(c.frame[:3])  # from geom1 to geom2
                hand_g = g2 if o1 else g1
                inward = n if o2 else -n  # hand -> object
                pos = np.array(c.pos)
                p_hand = pos - 0.5 * c.dist * inward
                p_obj = pos + 0.5 * c.dist * inward
                link = b.geom_link.get(hand_g)
                if link is None:
                    continue
                rows.append((link, b.body_ids[link], p_hand, p_obj, inward, float(c.dist)))
        finally:
            m.geom_margin[obj] = b.object_margin
            m.geom_gap[obj] = b.object_gap
            mujoco.mj_collision(m, d)
        rows.sort(key=lambda r: (r[0], tuple(np.round(r[3], 9))))
        return rows

    # ------------------------------------------------------------------ the refinement

    def refine(
        self,
        template: GraspTemplate,
        T_world_obj: np.ndarray,
        pieces: Sequence[np.ndarray],
        *,
        key: Hashable = None,
        root_pose: np.ndarray = IDENTITY_POSE,
        q_start: np.ndarray | None = None,
        torque_length: float = 1.0,
    ) -> RefineOutcome:
        """Refine one attempt: pull the template's contacts onto the object, check the grasp
        (joint limits, penetration, contacts, quality), then make its squeeze and pre-grasp.

        Args:
            template: the template (joints, contacts in link frames, required groups).
            T_world_obj: (7,) object pose in the world (m, quat w,x,y,z); fixed.
            pieces: the object's convex pieces, (V_k, 3) metres in the object frame.
            key: cache key of the object-scale (default: ``id(pieces)``).
            root_pose: (7,) start pose of the hand root in the world.
            q_start: (n,) start joints in MuJoCo order (default: the template's joints).
            torque_length: metres the QP's torques are divided by (the object scale).

        Returns:
            A :class:`RefineOutcome` (its ``reason`` says why a failed attempt failed).
        """
        t0 = time.perf_counter()
        b = self.scene_for(id(pieces) if key is None else key, pieces)
        T_world_obj = np.asarray(T_world_obj, dtype=np.float64)
        out = RefineOutcome(passed=False, joint_names=tuple(b.scene.joint_names))
        q0 = template.qpos(b.scene.joint_names) if q_start is None else np.asarray(q_start, dtype=np.float64)
        failed = self._start(b, out, T_world_obj, np.asarray(root_pose, dtype=np.float64), q0)
        if failed is None:
            contacts = self._template_contacts(b, template)
            self._pull_onto_object(b, out, contacts, T_world_obj)
            failed = (
                self._check_joint_limits(b, out)
                or self._check_penetration(b, out)
                or self._check_contacts(template, out)
                or self._check_quality(b, out, T_world_obj, torque_length)
            )
        if failed is None:
            failed = self._squeeze_and_pregrasp(b, out, T_world_obj, contacts.has_palm)
        if failed is not None:
            return self._fail(out, *failed, t0)
        out.passed = True
        out.seconds = time.perf_counter() - t0
        return out

    # ------------------------------------------------------------------ the phases of refine()

    def _start(
        self,
        b: _SceneBundle,
        out: RefineOutcome,
        T_world_obj: np.ndarray,
        root_pose: np.ndarray,
        q0: np.ndarray,
    ) -> tuple[str, str] | None:
        """Put hand and object at the start; refuse a hand that starts deep inside the object."""
        import mujoco

        cfg, scene, m, d = self.config, b.scene, b.scene.model, b.data
        mujoco.mj_resetData(m, d)
        scene.set_object_pose(d, T_world_obj)
        scene.set_hand(d, root_pose, q0)
        mujoco.mj_forward(m, d)
        self._hold_root_here(b)
        out.start = self._hand_pose(b)
        start = self.link_distances(b)
        if start:
            link, (dist, _) = min(start.items(), key=lambda kv: kv[1][0])
            out.start_penetration = max(0.0, -dist)
            if out.start_penetration > cfg.max_start_penetration_m:
                out.grasp = out.start
                return (
                    "penetration",
                    f"{link} starts {out.start_penetration * 1e3:.1f} mm inside the object (limit "
                    f"{cfg.max_start_penetration_m * 1e3:g} mm: refinement fixes shallow penetration only)",
                )
        return None

    def _template_contacts(self, b: _SceneBundle, template: GraspTemplate) -> _TemplateContacts:
        """The template's contacts on the hand's bodies, their spring gains, and the root weld
        set for a template with or without a palm contact."""
        import mujoco

        cfg, m = self.config, b.scene.model
        links, p_link, n_link = template.contact_points()
        if not links:
            raise ConfigError(f"template {template.name!r} has no contacts", "annotate at least one contact")
        missing = [ln for ln in links if ln not in b.body_ids]
        if missing:
            raise ConfigError(
                f"template {template.name!r} has contacts on {missing}, not links of the hand",
                f"use links of {self.hand.name}",
            )
        palm = set(self.palm_links)
        has_palm = bool(palm.intersection(links))
        weld = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, ROOT_WELD)
        m.eq_solref[weld] = cfg.palm_root_weld_solref if has_palm else cfg.root_weld_solref
        return _TemplateContacts(
            bodies=np.array([b.body_ids[ln] for ln in links]),
            p_link=p_link,
            n_link=n_link,
            gain=np.array([cfg.palm_contact_gain if ln in palm else 1.0 for ln in links]),
            has_palm=has_palm,
        )

    def _pull_onto_object(
        self, b: _SceneBundle, out: RefineOutcome, c: _TemplateContacts, T_world_obj: np.ndarray
    ) -> None:
        """The quasi-static loop: virtual springs pull each contact onto its object point, then
        (springs off) the contacts push out any link pressed into the object or a neighbour."""
        import mujoco

        cfg, m, d = self.config, b.scene.model, b.data
        jacp = np.zeros((3, m.nv))

        def n_h_world() -> np.ndarray:
            rot = d.xmat[c.bodies].reshape(-1, 3, 3)
            return np.einsum("kij,kj->ki", rot, c.n_link)

        p_h = self._contact_world(b, c.bodies, c.p_link)
        p_o, n_o, _ = self._targets(b, p_h, n_h_world(), T_world_obj)
        prev = np.linalg.norm(p_o - p_h, axis=1)
        steps = 0
        for _outer in range(cfg.outer_steps):
            if cfg.recompute_targets and _outer:
                mujoco.mj_kinematics(m, d)
                p_h = self._contact_world(b, c.bodies, c.p_link)
                p_o, n_o, _ = self._targets(b, p_h, n_h_world(), T_world_obj)
            self._reset_outer(b)
            for _ in range(cfg.substeps):
                mujoco.mj_step1(m, d)
                p_h = self._contact_world(b, c.bodies, c.p_link)
                e = p_o - p_h
                en = np.sum(e * n_o, axis=1, keepdims=True) * n_o
                f = cfg.k_normal * en + cfg.k_tangent * (e - en)
                f *= c.gain[:, None]
                qfrc = np.zeros(m.nv)
                for k in range(len(c.bodies)):
                    mujoco.mj_jac(m, d, jacp, None, p_h[k], int(c.bodies[k]))
                    qfrc += jacp.T @ f[k]
                d.qfrc_applied[:] = qfrc
                mujoco.mj_step2(m, d)
                steps += 1
            mujoco.mj_forward(m, d)
            p_h = self._contact_world(b, c.bodies, c.p_link)
            now = np.linalg.norm(p_o - p_h, axis=1)
            improved = float(np.max(prev - now))
            prev = now
            if improved <= cfg.early_stop_m and self._min_contact_dist(b) >= -cfg.max_penetration_m:
                break
        d.qfrc_applied[:] = 0.0
        for _relax in range(cfg.relax_outer_steps):
            if self._min_contact_dist(b, hand_hand=True) >= 0.0:
                break
            self._reset_outer(b)
            for _ in range(cfg.substeps):
                mujoco.mj_step(m, d)
                steps += 1
            mujoco.mj_forward(m, d)
        d.qvel[:] = 0.0
        out.steps = steps
        out.target_distances = prev

    def _check_joint_limits(self, b: _SceneBundle, out: RefineOutcome) -> tuple[str, str] | None:
        """Clip joints within the tolerance into their range; beyond it the attempt fails."""
        import mujoco

        cfg, scene, d = self.config, b.scene, b.data
        q = np.array(d.qpos[scene.hand_qpos_adr])
        lo, hi = b.ranges[:, 0], b.ranges[:, 1]
        excess = np.where(b.limited, np.maximum(lo - q, q - hi), -np.inf)
        worst = int(np.argmax(excess)) if len(q) else 0
        if len(q) and excess[worst] > cfg.joint_limit_tol:
            out.grasp = self._hand_pose(b)
            return (
                "joint_limits",
                f"joint {scene.joint_names[worst]} is {excess[worst]:.4f} beyond its range (tolerance {cfg.joint_limit_tol:g})",
            )
        d.qpos[scene.hand_qpos_adr] = np.where(b.limited, np.clip(q, lo, hi), q)
        mujoco.mj_forward(scene.model, d)
        out.checks["joint_limits"] = True
        out.grasp = self._hand_pose(b)
        return None

    def _check_penetration(self, b: _SceneBundle, out: RefineOutcome) -> tuple[str, str] | None:
        """Hand–object penetration, then hand–hand, at the grasp pose."""
        cfg = self.config
        dists = self.link_distances(b)
        out.link_distances = {ln: v[0] for ln, v in sorted(dists.items())}
        min_link = min(dists.items(), key=lambda kv: kv[1][0]) if dists else None
        out.penetration = max(0.0, -min_link[1][0]) if min_link else 0.0
        if out.penetration > cfg.max_penetration_m:
            assert min_link is not None
            return (
                "penetration",
                f"{min_link[0]} penetrates the object by {out.penetration * 1e3:.2f} mm (limit {cfg.max_penetration_m * 1e3:g} mm)",
            )
        out.checks["penetration"] = True
        depth, pair = self.self_penetration(b)
        out.self_penetration = depth
        if depth > cfg.max_self_penetration_m:
            return (
                "self_penetration",
                f"hand links {pair} penetrate each other by {depth * 1e3:.2f} mm (limit {cfg.max_self_penetration_m * 1e3:g} mm)",
            )
        out.checks["self_penetration"] = True
        return None

    def _check_contacts(self, template: GraspTemplate, out: RefineOutcome) -> tuple[str, str] | None:
        """Every required-contact group has a link touching the object."""
        cfg = self.config
        for g in template.required_groups or self._default_groups(template):
            best = min((out.link_distances.get(ln, math.inf), ln) for ln in g.links)
            if not best[0] < cfg.contact_distance_m:
                far = (
                    "no link within 5 cm"
                    if math.isinf(best[0])
                    else f"nearest link {best[1]} at {best[0] * 1e3:.2f} mm"
                )
                return (
                    "contact",
                    f"{g.name} does not touch the object: {far} (limit {cfg.contact_distance_m * 1e3:g} mm)",
                )
        out.checks["contact"] = True
        return None

    def _check_quality(
        self, b: _SceneBundle, out: RefineOutcome, T_world_obj: np.ndarray, torque_length: float
    ) -> tuple[str, str] | None:
        """Grasp quality over the contacts found; records the contacts and their QP forces."""
        cfg = self.config
        found = self.found_contacts(b, T_world_obj)
        T_obj_world = pose_inverse(T_world_obj)
        quality, forces = self._quality(found, T_obj_world, torque_length)
        out.quality = quality
        out.contacts = tuple(self._measured(b, found, T_obj_world, forces))
        self._found, self._forces = found, forces
        if not quality < cfg.quality_threshold:
            return (
                "quality",
                f"grasp-quality residual {quality:.3g} over {len(found)} contacts is not below {cfg.quality_threshold:g}",
            )
        out.checks["quality"] = True
        return None

    def _squeeze_and_pregrasp(
        self, b: _SceneBundle, out: RefineOutcome, T_world_obj: np.ndarray, has_palm: bool
    ) -> tuple[str, str] | None:
        """The squeeze pose (from the grasp state and the QP forces), then the pre-grasp."""
        import mujoco

        cfg, m, d = self.config, b.scene.model, b.data
        grasp_qpos = np.array(d.qpos)
        found, forces = self._found, self._forces
        assert forces is not None
        out.squeeze, out.squeeze_ctrl = self._squeeze(b, found, forces, T_world_obj)
        d.qpos[:] = grasp_qpos
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        palm_stays = cfg.pregrasp_palm_stays and has_palm
        out.pregrasp, out.pregrasp_clearance = self._pregrasp(b, palm_stays)
        stayed = out.pregrasp_clearance if palm_stays else None  # clearance with the palm staying
        if stayed is not None and not stayed >= cfg.pregrasp_palm_clearance_m and cfg.pregrasp_palm_fallback:
            # the links next to the palm could not open clear of the object (a flat face or a
            # long object over the proximal phalanges): back the whole hand out instead
            d.qpos[:] = grasp_qpos
            d.qvel[:] = 0.0
            mujoco.mj_forward(m, d)
            out.pregrasp, out.pregrasp_clearance = self._pregrasp(b, False)
            palm_stays = False
        if palm_stays:
            need, what = (
                cfg.pregrasp_palm_clearance_m,
                f"{cfg.pregrasp_palm_clearance_m * 1e3:g} mm (the palm stays)",
            )
        else:
            need = cfg.pregrasp_margin_m - cfg.pregrasp_tolerance_m
            what = f"{cfg.pregrasp_margin_m * 1e3:g} mm (tolerance {cfg.pregrasp_tolerance_m * 1e3:g} mm)"
            if stayed is not None:
                what += f"; with the palm staying it was {stayed * 1e3:.1f} mm"
        if not out.pregrasp_clearance >= need:
            return ("pregrasp", f"pre-grasp clearance {out.pregrasp_clearance * 1e3:.1f} mm is below {what}")
        out.checks["pregrasp"] = True
        return None

    # ------------------------------------------------------------------ pieces of refine()

    def _default_groups(self, template: GraspTemplate) -> tuple[Any, ...]:
        from dexonomy_core.records.template import required_groups_from_contacts

        return required_groups_from_contacts(template.contacts, self.fingers, self.palm_links)

    @staticmethod
    def _fail(out: RefineOutcome, name: str, reason: str, t0: float) -> RefineOutcome:
        out.checks[name] = False
        out.filter = name
        out.reason = reason
        out.passed = False
        out.seconds = time.perf_counter() - t0
        return out

    def _quality(
        self, found: Sequence[tuple[Any, ...]], T_obj_world: np.ndarray, torque_length: float
    ) -> tuple[float, np.ndarray | None]:
        """QP residual and (m, 3) contact forces on the object (object frame), or (inf, None)."""
        from dexonomy_core.quality import grasp_quality

        if not found:
            return math.inf, None
        p_world = np.array([r[3] for r in found])
        n_world = np.array([r[4] for r in found])
        p_obj = T_obj_world[:3] + quat_rotate(T_obj_world[3:], p_world)
        n_obj = quat_rotate(np.broadcast_to(T_obj_world[3:], (len(found), 4)), n_world)
        res = grasp_quality(p_obj, n_obj, mu=self.config.quality_friction, torque_length=torque_length)
        if not res.feasible:
            return math.inf, None
        return float(res.error), res.force

    def _measured(
        self,
        b: _SceneBundle,
        found: Sequence[tuple[Any, ...]],
        T_obj_world: np.ndarray,
        forces: np.ndarray | None,
    ) -> list[MeasuredContact]:
        d = b.data
        out = []
        for k, (link, body, p_hand, p_obj_w, inward, dist) in enumerate(found):
            rot = d.xmat[body].reshape(3, 3)
            p_link = rot.T @ (p_hand - d.xpos[body])
            n_link = rot.T @ inward
            p_obj = T_obj_world[:3] + quat_rotate(T_obj_world[3:], p_obj_w)
            normal_force = (
                float(np.dot(forces[k], quat_rotate(T_obj_world[3:], inward)))
                if forces is not None
                else float("nan")
            )
            out.append(
                MeasuredContact(
                    link=link,
                    point_link=p_link,
                    normal_link=n_link / np.linalg.norm(n_link),
                    point_obj=p_obj,
                    distance=dist,
                    normal_force=normal_force,
                )
            )
        return out

    def _squeeze(
        self, b: _SceneBundle, found: Sequence[tuple[Any, ...]], forces: np.ndarray, T_world_obj: np.ndarray
    ) -> tuple[HandPose, np.ndarray]:
        """The squeeze pose and its (nu,) actuator targets (METHOD.md §4)."""
        import mujoco

        cfg = self.config
        scene, m, d = b.scene, b.scene.model, b.data
        mujoco.mj_forward(m, d)
        jacs = np.zeros((len(found), 3, m.nv))  # positional Jacobian of each contact point
        for k, (_link, body, p_hand, _po, _n, _dist) in enumerate(found):
            mujoco.mj_jac(m, d, jacs[k], None, p_hand, int(body))
        f_world = quat_rotate(np.broadcast_to(T_world_obj[3:], (len(found), 4)), forces) * cfg.squeeze_gain
        tau = np.einsum("kin,ki->n", jacs, f_world)
        dofs = scene.hand_dof_adr
        if m.nu == 0:
            return self._hand_pose(b), np.zeros(0)
        moment = np.zeros((m.nu, m.nv))
        mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        u, *_ = np.linalg.lstsq(moment[:, dofs].T, tau[dofs], rcond=None)
        kp = np.array(m.actuator_gainprm[:, 0])
        kp[kp == 0] = 1.0
        ctrl = np.array(d.actuator_length) + u / kp
        if cfg.squeeze_close_gaps and found:
            inward = np.array([r[4] for r in found], dtype=np.float64)
            gaps = np.array([max(float(r[5]), 0.0) for r in found])
            closing = _gap_closing_motion(jacs[:, :, dofs], inward, gaps, cfg.squeeze_close_damping_m)
            ctrl += moment[:, dofs] @ closing
        limited = m.actuator_ctrllimited.astype(bool)
        rng = m.actuator_ctrlrange
        ctrl[limited] = np.clip(ctrl[limited], rng[limited, 0], rng[limited, 1])

        self._hold_root_here(b)
        saved = m.opt.disableflags
        m.opt.disableflags = saved | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        was_act = saved & int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
        if was_act:
            m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
        try:
            d.ctrl[:] = ctrl
            d.qfrc_applied[:] = 0.0
            for k in range(cfg.squeeze_steps):
                if k % cfg.substeps == 0:
                    d.qvel[:] = 0.0
                mujoco.mj_step(m, d)
        finally:
            m.opt.disableflags = saved
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        return self._hand_pose(b), ctrl

    def _pregrasp(self, b: _SceneBundle, palm_stays: bool = False) -> tuple[HandPose, float]:
        """Push the hand back with an enlarged margin; the pose and its clearance (m).

        With ``palm_stays`` (a grasp whose palm touches the object) the root is pinned at the
        grasp pose and the palm links neither collide nor count: only the fingers open, until
        every other link clears the margin."""
        import mujoco

        cfg = self.config
        scene, m, d = b.scene, b.scene.model, b.data
        obj = scene.object_geom_ids
        push = cfg.pregrasp_margin_m + cfg.pregrasp_push_m
        a = scene.root_qpos_adr
        root0 = np.array(d.qpos[a : a + 7]) if a >= 0 else None
        palm_geoms = self._palm_geoms(b) if palm_stays and root0 is not None else np.zeros(0, dtype=int)
        saved = (m.geom_contype[palm_geoms].copy(), m.geom_conaffinity[palm_geoms].copy())
        m.geom_margin[obj] = push
        m.geom_gap[obj] = 0.0
        m.geom_contype[palm_geoms] = 0
        m.geom_conaffinity[palm_geoms] = 0
        skip = set(self.palm_links) if len(palm_geoms) else set()
        try:
            for _ in range(cfg.pregrasp_outer_steps):
                if not len(palm_geoms):
                    self._hold_root_here(b)
                self._reset_outer(b)
                for _ in range(cfg.substeps):
                    mujoco.mj_step(m, d)
                    if len(palm_geoms):
                        d.qpos[a : a + 7] = root0
                        d.qvel[b.root_dofs] = 0.0
                mujoco.mj_forward(m, d)
                if self._min_contact_dist(b) >= cfg.pregrasp_margin_m:
                    break
        finally:
            m.geom_margin[obj] = b.object_margin
            m.geom_gap[obj] = b.object_gap
            m.geom_contype[palm_geoms], m.geom_conaffinity[palm_geoms] = saved
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        dists = self.link_distances(b, distmax=max(0.05, 2 * push))
        clearance = min((v[0] for ln, v in dists.items() if ln not in skip), default=math.inf)
        if clearance < cfg.pregrasp_margin_m and cfg.pregrasp_retreat_m > 0 and not skip:
            clearance = self._retreat(b, clearance)
        return self._hand_pose(b), float(clearance)

    def _palm_geoms(self, b: _SceneBundle) -> np.ndarray:
        """Hand collision geoms on the palm links."""
        m = b.scene.model
        palm_bodies = [b.body_ids[ln] for ln in self.palm_links if ln in b.body_ids]
        ids = [int(g) for g in b.scene.hand_geom_ids if int(m.geom_bodyid[g]) in palm_bodies]
        return np.array(ids, dtype=int)

    def _retreat(self, b: _SceneBundle, clearance: float) -> float:
        """Where the margin push left the hand short of the clearance (fingers round the object,
        or a long object reaching into the palm), back the root out in a straight line,
        kinematically, in 2 mm steps up to ``pregrasp_retreat_m``: the validator's pre-grasp →
        grasp segment then follows this straight approach line. The palm normal is tried
        first, then ``pregrasp_retreat_tilts_deg`` cones of 8 directions tilted from it; a line
        on which a hand link comes within the object is skipped. The first line that reaches
        ``pregrasp_margin_m`` is kept, else the one of the largest clearance. Returns the
        clearance reached (m)."""
        import mujoco

        cfg = self.config
        m, d = b.scene.model, b.data
        a = b.scene.root_qpos_adr
        quat = quat_normalize(np.array(d.qpos[a + 3 : a + 7]))
        flat = np.zeros(9)
        mujoco.mju_quat2Mat(flat, quat)
        R = flat.reshape(3, 3)
        palm = np.asarray(self.hand.description.palm_normal, float)
        start = np.array(d.qpos[a : a + 3])
        best = (clearance, start)
        for back in _retreat_directions(R @ palm, cfg.pregrasp_retreat_tilts_deg):
            moved, c, blocked = 0.0, clearance, False
            while c < cfg.pregrasp_margin_m and moved < cfg.pregrasp_retreat_m:
                moved += _RETREAT_STEP_M
                d.qpos[a : a + 3] = start + moved * back
                dists = self.link_distances(b, distmax=max(0.05, 2 * cfg.pregrasp_margin_m))
                c = min((v[0] for v in dists.values()), default=math.inf)
                if c < 0.0:
                    blocked = True
                    break
            if not blocked and c > best[0]:
                best = (c, start + moved * back)
            if best[0] >= cfg.pregrasp_margin_m:
                break
        d.qpos[a : a + 3] = best[1]
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        return float(best[0])


_RETREAT_STEP_M = 0.002


def _retreat_directions(out_of_palm: np.ndarray, tilts_deg: Sequence[float]) -> list[np.ndarray]:
    """Unit directions that back the hand away: ``-out_of_palm`` first, then for each tilt a
    cone of 8 directions at that angle from it (world frame)."""
    back = -np.asarray(out_of_palm, float) / np.linalg.norm(out_of_palm)
    helper = np.array([1.0, 0.0, 0.0]) if abs(back[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(back, helper)
    u /= np.linalg.norm(u)
    v = np.cross(back, u)
    dirs = [back]
    for tilt in tilts_deg:
        t = math.radians(tilt)
        for k in range(8):
            phi = 2 * math.pi * k / 8
            dirs.append(math.cos(t) * back + math.sin(t) * (math.cos(phi) * u + math.sin(phi) * v))
    return dirs


def _gap_closing_motion(
    jacs: np.ndarray, inward: np.ndarray, gaps: np.ndarray, damping_m: float
) -> np.ndarray:
    """Joint motion (rad) that brings every contact point onto the object: each moves its
    measured gap along its inward normal (damped least squares over the normal rows of the
    contact Jacobians). The refined grasp keeps a margin (≈1 mm) off the object; without this
    the squeeze torques must first travel that gap before they press, and with many contacts
    (power grasps) each one's share of the QP force is too small to do so.

    Args:
        jacs: (K, 3, n) positional Jacobians of the K contact points over the n hand joints.
        inward: (K, 3) unit directions from each hand point into the object (world).
        gaps: (K,) metres each point must travel.
        damping_m: damping of the solve (metres).
    """
    rows = np.einsum("ki,kin->kn", inward, jacs)
    lhs = rows @ rows.T + damping_m**2 * np.eye(len(gaps))
    return rows.T @ np.linalg.solve(lhs, gaps)
