"""Forward kinematics and point Jacobians of a hand with Pinocchio, batched over configurations.

Frames and conventions
----------------------
* The **root frame** is the frame of the hand's root body (``LoadedHand.root_body``). Every
  ``*_root`` result is expressed in it and depends only on the hand joint vector ``q``.
* The Pinocchio model has a **fixed base**: its universe frame *is* the root frame. The root
  body's free joint (and its own ``pos``/``quat`` in the MJCF, which Pinocchio's MJCF parser
  drops anyway) are stripped before parsing; the pose of the root in the world is applied
  separately as an SE(3) given per configuration as ``root_pose`` (N, 7): position (metres,
  world frame) + quaternion **w, x, y, z** (root frame -> world frame). This is exactly the
  MuJoCo free joint's ``qpos[:7]`` of a hand from ``load_hand``.
* ``q`` (N, n) holds the hand joints in **MuJoCo order** (``joint_names``), radians for hinges,
  metres for slides; the free joint is never part of ``q``.
* Jacobians with the root DoF use MuJoCo's free-joint velocity convention, so they match
  ``mj_jac`` column for column: ``[v_root (3, world axes), omega_root (3, root axes), qdot (n)]``.

Pinocchio has no batched API: every batched call loops over N in Python, calling Pinocchio and
copying only; the algebra (lever arms, cross products, frame changes) is vectorised afterwards.
Measured on the 2-core dev machine (loaded): 5 point Jacobians 15-22 µs per configuration,
5 points 9-14 µs, all link poses 33-57 µs (Shadow / Allegro / Inspire).

Placements: when built with a compiled MuJoCo model (``from_loaded_hand``), Pinocchio's numbers
are replaced by the compiled model's (:meth:`HandKinematics.sync_placements_from_mujoco`),
because ``MjSpec.to_xml`` rounds to ~6 digits and the in-memory model differs from its saved
MJCF by up to ~1e-6 m (Inspire, whose URDF angles become quaternions).
"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import HandDescriptionError, UnknownNameError
from dexonomy_core.so3 import pose_to_matrix

if TYPE_CHECKING:  # pragma: no cover
    import mujoco

__all__ = ["HandKinematics", "skew"]


def skew(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices (..., 3, 3) of vectors (..., 3): ``skew(a) @ b == cross(a, b)``."""
    v = np.asarray(v, dtype=np.float64)
    out = np.zeros((*v.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


# ---------------------------------------------------------------------------------------------
# MJCF preparation for Pinocchio
# ---------------------------------------------------------------------------------------------

_ORIENTATION_ATTRS = ("quat", "euler", "axisangle", "xyaxes", "zaxis")


def _fixed_base_mjcf(mjcf_path: Path, root_body: str, out_path: Path) -> None:
    """Write a copy of ``mjcf_path`` whose root body is the world origin, without its free joint.

    Asset folders are made absolute so the copy can live anywhere. Raises HandDescriptionError
    when the root body is not a direct child of ``<worldbody>``.
    """
    try:
        tree = ET.parse(mjcf_path)
    except (ET.ParseError, OSError) as exc:
        raise HandDescriptionError(
            f"{mjcf_path}: cannot read the MJCF for Pinocchio ({exc})", "give a readable MJCF file"
        ) from exc
    top = tree.getroot()
    base = mjcf_path.parent
    for compiler in top.iter("compiler"):
        for attr in ("meshdir", "texturedir", "assetdir"):
            value = compiler.get(attr)
            if value is not None and not Path(value).is_absolute():
                compiler.set(attr, str((base / value).resolve()))
    for include in top.iter("include"):
        value = include.get("file")
        if value is not None and not Path(value).is_absolute():
            include.set("file", str((base / value).resolve()))
    worldbodies = top.findall("worldbody")
    root = None
    for wb in worldbodies:
        for body in wb.findall("body"):
            if body.get("name") == root_body:
                root = body
    if root is None:
        raise HandDescriptionError(
            f"{mjcf_path}: root body {root_body!r} is not a direct child of <worldbody>",
            "move the root subtree to the world (load_hand does) or name the top body as root",
        )
    for child in list(root):
        if child.tag == "freejoint" or (child.tag == "joint" and child.get("type") == "free"):
            root.remove(child)
    for attr in ("pos", *_ORIENTATION_ATTRS):
        root.attrib.pop(attr, None)
    tree.write(out_path)


def _default_root_body(model: mujoco.MjModel) -> str:
    """The body carrying the free joint, else the only child of the world."""
    import mujoco

    for j in range(model.njnt):
        if int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_FREE):
            return str(model.body(int(model.jnt_bodyid[j])).name)
    tops = [b for b in range(1, model.nbody) if model.body_parentid[b] == 0]
    if len(tops) != 1:
        names = [model.body(b).name for b in tops]
        raise HandDescriptionError(
            f"cannot tell the hand's root body: the world has {len(tops)} child bodies {names}",
            "pass root_body=...",
        )
    return str(model.body(tops[0]).name)


# ---------------------------------------------------------------------------------------------
# HandKinematics
# ---------------------------------------------------------------------------------------------


class HandKinematics:
    """Pinocchio kinematics of one hand, in the root frame, batched over configurations.

    Args:
        mjcf_path: MJCF readable by MuJoCo and Pinocchio (e.g. ``LoadedHand.mjcf_path``).
        root_body: the hand's root body; default: the body with the free joint, else the
            world's only child body. It must be a direct child of ``<worldbody>``.
        model: the compiled MuJoCo model of ``mjcf_path`` if already at hand (saves a compile).
        sync: take every placement and joint axis from the compiled MuJoCo model
            (:meth:`sync_placements_from_mujoco`); default: when ``model`` is given, because an
            in-memory model and its saved MJCF text differ by the text's rounding.
        verify: compare Pinocchio with MuJoCo at one random configuration on construction and
            raise HandDescriptionError on a disagreement above 1e-9 (catches MJCF features the
            Pinocchio parser reads differently).

    Attributes:
        joint_names: hand joints in MuJoCo order (no free joint), length n.
        link_names: bodies of the hand subtree in MuJoCo order, root first, length L.
        lower, upper: (n,) float64 joint limits (radians / metres); ±inf where unlimited.
        root_body: name of the root body.
    """

    def __init__(
        self,
        mjcf_path: str | Path,
        root_body: str | None = None,
        *,
        model: mujoco.MjModel | None = None,
        sync: bool | None = None,
        verify: bool = True,
    ) -> None:
        import mujoco
        import pinocchio as pin

        self.mjcf_path = Path(mjcf_path)
        if not self.mjcf_path.is_file():
            raise HandDescriptionError(
                f"MJCF {self.mjcf_path} does not exist", "give the path of an MJCF file"
            )
        if sync is None:
            sync = model is not None
        if model is None:
            try:
                model = mujoco.MjModel.from_xml_path(str(self.mjcf_path))
            except ValueError as exc:
                raise HandDescriptionError(
                    f"{self.mjcf_path}: MuJoCo cannot compile it ({str(exc).splitlines()[0]})",
                    "fix the MJCF",
                ) from exc
        self.mj_model = model
        self.root_body = root_body or _default_root_body(model)
        root_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, self.root_body)
        if root_id < 0:
            valid = [model.body(b).name for b in range(1, model.nbody)]
            raise UnknownNameError("body", self.root_body, valid)
        self._root_id = root_id
        if int(model.body_parentid[root_id]) != 0:
            raise HandDescriptionError(
                f"{self.mjcf_path}: root body {self.root_body!r} is not a direct child of <worldbody>",
                "move the root subtree to the world (load_hand does) or name the top body as root",
            )

        # Hand subtree: bodies and joints below the root (MuJoCo order).
        subtree = [b for b in range(model.nbody) if self._in_subtree(b)]
        self.link_names: list[str] = [str(model.body(b).name) for b in subtree]
        joints = [
            j
            for j in range(model.njnt)
            if self._in_subtree(int(model.jnt_bodyid[j]))
            and int(model.jnt_type[j]) != int(mujoco.mjtJoint.mjJNT_FREE)
        ]
        bad = [
            model.joint(j).name
            for j in joints
            if int(model.jnt_type[j])
            not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        ]
        if bad:
            raise HandDescriptionError(
                f"{self.mjcf_path}: joints {bad} are ball/free joints inside the hand",
                "use hinge or slide joints for the fingers",
            )
        on_root = [model.joint(j).name for j in joints if int(model.jnt_bodyid[j]) == root_id]
        if on_root:
            raise HandDescriptionError(
                f"{self.mjcf_path}: the root body {self.root_body!r} has joints {on_root} besides a free joint",
                "the root (palm) moves only with its free joint: lock those joints or choose the body below",
            )
        self.joint_names: list[str] = [str(model.joint(j).name) for j in joints]
        self._mj_qadr = np.array([model.jnt_qposadr[j] for j in joints], dtype=int)
        self._mj_dofadr = np.array([model.jnt_dofadr[j] for j in joints], dtype=int)
        limited = np.array([bool(model.jnt_limited[j]) for j in joints], dtype=bool)
        ranges = np.array([model.jnt_range[j] for j in joints], dtype=np.float64).reshape(-1, 2)
        self.lower = np.where(limited, ranges[:, 0], -np.inf)
        self.upper = np.where(limited, ranges[:, 1], np.inf)
        self._qpos0 = np.array([model.qpos0[a] for a in self._mj_qadr], dtype=np.float64)

        # Pinocchio model with a fixed base = the root frame.
        with tempfile.TemporaryDirectory(prefix="dexonomy-pin-") as tmp:
            fixed = Path(tmp) / "fixed_base.xml"
            _fixed_base_mjcf(self.mjcf_path, self.root_body, fixed)
            try:
                self.pin_model = pin.buildModelFromMJCF(str(fixed))
            except Exception as exc:  # pinocchio raises plain C++ errors (IndexError, ValueError...)
                raise HandDescriptionError(
                    f"{self.mjcf_path}: Pinocchio cannot read the MJCF ({type(exc).__name__}: {exc})",
                    "save the model with MuJoCo (spec.to_xml) without class='main' on joints/bodies",
                ) from exc
        self.pin_data = self.pin_model.createData()
        pm = self.pin_model
        pin_joint_names = [str(pm.names[i]) for i in range(1, pm.njoints)]
        if sorted(pin_joint_names) != sorted(self.joint_names) or pm.nq != len(self.joint_names):
            raise HandDescriptionError(
                f"{self.mjcf_path}: Pinocchio reads joints {pin_joint_names} (nq={pm.nq}) but MuJoCo "
                f"has {self.joint_names}",
                "give every hand joint a unique name and use hinge/slide joints only",
            )
        self._pin_idx_q = np.array([pm.idx_qs[pm.getJointId(name)] for name in self.joint_names], dtype=int)
        self._pin_idx_v = np.array([pm.idx_vs[pm.getJointId(name)] for name in self.joint_names], dtype=int)
        self._frame_ids: dict[str, int] = {}
        for name in self.link_names:
            if not pm.existFrame(name, pin.FrameType.BODY):
                raise HandDescriptionError(
                    f"{self.mjcf_path}: Pinocchio has no body frame {name!r}", "give every body a unique name"
                )
            self._frame_ids[name] = int(pm.getFrameId(name, pin.FrameType.BODY))
        self._link_index = {name: i for i, name in enumerate(self.link_names)}
        # Pinocchio's universe should coincide with the root body; keep the constant offset anyway.
        pin.framesForwardKinematics(pm, self.pin_data, pin.neutral(pm))
        T_univ_root = self.pin_data.oMf[self._frame_ids[self.root_body]].homogeneous.copy()
        self._T_root_univ = np.linalg.inv(T_univ_root)
        if sync:
            self.sync_placements_from_mujoco()
        if verify:
            self._verify_against_mujoco()

    # -- construction helpers -----------------------------------------------------------------

    @classmethod
    def from_loaded_hand(cls, hand: Any, *, verify: bool = True) -> HandKinematics:
        """Kinematics of a ``LoadedHand`` (uses its ``mjcf_path``, ``root_body`` and ``model``)."""
        kin = cls(hand.mjcf_path, hand.root_body, model=hand.model, verify=verify)
        expected = list(hand.joint_names)
        if kin.joint_names != expected:
            raise HandDescriptionError(
                f"hand {hand.description.name!r}: kinematics joints {kin.joint_names} differ from {expected}",
                "report this: the saved MJCF and the compiled model disagree",
            )
        return kin

    def _in_subtree(self, body: int) -> bool:
        model = self.mj_model
        while body > 0:
            if body == self._root_id:
                return True
            body = int(model.body_parentid[body])
        return False

    def sync_placements_from_mujoco(self) -> None:
        """Overwrite Pinocchio's body/joint placements and joint axes with the compiled MuJoCo values.

        The MJCF that MuJoCo writes (``MjSpec.to_xml``) rounds numbers to about 6 significant
        digits, so a model compiled in memory (``LoadedHand.model``) and Pinocchio reading the
        saved text may differ by ~1e-6 m. Keeping Pinocchio's tree (joints, their order and
        types, and where each body frame sits on its joint) and taking every number from the
        compiled model makes the two agree to machine precision.
        """
        import pinocchio as pin

        model, pm = self.mj_model, self.pin_model
        fid_of = self._frame_ids
        for b in range(self._root_id + 1, model.nbody):
            if not self._in_subtree(b):
                continue
            name = str(model.body(b).name)
            parent = str(model.body(int(model.body_parentid[b])).name)
            T_pb_b = pose_to_matrix(np.concatenate([model.body_pos[b], model.body_quat[b]]))
            parent_frame = pm.frames[fid_of[parent]]
            T_pj_pb = parent_frame.placement.homogeneous  # parent body in its joint's frame
            body_frame = pm.frames[fid_of[name]]
            T_pj_b = T_pj_pb @ T_pb_b
            n_jnt = int(model.body_jntnum[b])
            if n_jnt == 0:
                body_frame.placement = pin.SE3(T_pj_b)
                pm.frames[fid_of[name]] = body_frame
                continue
            if n_jnt > 1:
                raise HandDescriptionError(
                    f"body {name!r} has {n_jnt} joints", "give every finger body at most one joint"
                )
            jid = int(body_frame.parentJoint)
            if int(pm.parents[jid]) != int(parent_frame.parentJoint):
                raise HandDescriptionError(
                    f"{self.mjcf_path}: Pinocchio's joint tree differs from MuJoCo's at body {name!r}",
                    "report this model",
                )
            T_J_b = body_frame.placement.homogeneous
            pm.jointPlacements[jid] = pin.SE3(T_pj_b @ np.linalg.inv(T_J_b))
            axis = T_J_b[:3, :3] @ model.jnt_axis[int(model.body_jntadr[b])]
            joint = pm.joints[jid]
            short = joint.shortname()
            if short.endswith("Unaligned"):
                new = (
                    pin.JointModelRevoluteUnaligned(axis)
                    if "Revolute" in short
                    else pin.JointModelPrismaticUnaligned(axis)
                )
                new.setIndexes(joint.id, joint.idx_q, joint.idx_v)
                pm.joints[jid] = pin.JointModel(new)
            else:
                expected = np.eye(3)["XYZ".index(short[-1])]
                if np.abs(axis - expected).max() > 1e-12:
                    raise HandDescriptionError(
                        f"{self.mjcf_path}: joint {pm.names[jid]!r} axis {axis} does not match Pinocchio's {short}",
                        "report this model",
                    )
        self.pin_data = pm.createData()

    def _verify_against_mujoco(self) -> None:
        import mujoco

        rng = np.random.default_rng(0)
        q = self.sample_q(1, rng)
        data = mujoco.MjData(self.mj_model)
        self.fill_mujoco_qpos(data.qpos, q[0])
        mujoco.mj_kinematics(self.mj_model, data)
        T_world_root = np.eye(4)
        T_world_root[:3, :3] = data.xmat[self._root_id].reshape(3, 3)
        T_world_root[:3, 3] = data.xpos[self._root_id]
        poses = T_world_root @ self.link_poses(q)[0]
        ids = [mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_BODY, n) for n in self.link_names]
        err = max(
            float(np.abs(poses[:, :3, 3] - data.xpos[ids]).max()),
            float(np.abs(poses[:, :3, :3] - data.xmat[ids].reshape(-1, 3, 3)).max()),
        )
        if err > 1e-9:
            raise HandDescriptionError(
                f"{self.mjcf_path}: Pinocchio and MuJoCo disagree by {err:.3g} on link poses",
                "the MJCF uses a feature Pinocchio reads differently (joint ref, euler sequence...): simplify it",
            )

    # -- basic properties ---------------------------------------------------------------------

    @property
    def n_joints(self) -> int:
        """Number n of hand joints (the length of ``q``)."""
        return len(self.joint_names)

    @property
    def n_links(self) -> int:
        """Number L of links (bodies of the hand subtree, root included)."""
        return len(self.link_names)

    def link_index(self, names: Sequence[str]) -> np.ndarray:
        """Indices (K,) into ``link_names`` of ``names``; UnknownNameError lists the valid links."""
        out = np.empty(len(names), dtype=int)
        for i, name in enumerate(names):
            try:
                out[i] = self._link_index[name]
            except KeyError:
                raise UnknownNameError("link", name, self.link_names) from None
        return out

    def sample_q(self, n: int, rng: np.random.Generator | int | None = 0) -> np.ndarray:
        """(n, n_joints) configurations uniform within the joint limits (±π where unlimited)."""
        rng = np.random.default_rng(rng)
        lo = np.where(np.isfinite(self.lower), self.lower, -np.pi)
        hi = np.where(np.isfinite(self.upper), self.upper, np.pi)
        return lo + (hi - lo) * rng.random((n, self.n_joints))

    def fill_mujoco_qpos(self, qpos: np.ndarray, q: np.ndarray, root_pose: np.ndarray | None = None) -> None:
        """Write a hand configuration (n,) (and root pose (7,), wxyz) into a MuJoCo ``qpos`` in place."""
        qpos[self._mj_qadr] = q
        if root_pose is not None:
            import mujoco

            jnt = int(self.mj_model.body_jntadr[self._root_id])
            if jnt < 0 or int(self.mj_model.jnt_type[jnt]) != int(mujoco.mjtJoint.mjJNT_FREE):
                raise HandDescriptionError(
                    f"root body {self.root_body!r} has no free joint", "load the hand with load_hand"
                )
            adr = int(self.mj_model.jnt_qposadr[jnt])
            qpos[adr : adr + 7] = root_pose

    def mujoco_dof_indices(self) -> np.ndarray:
        """(n,) indices of the hand joints in MuJoCo's ``qvel`` (columns of ``mj_jac``)."""
        return self._mj_dofadr.copy()

    # -- batched kinematics -------------------------------------------------------------------

    def _check_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        if q.ndim == 1:
            q = q[None]
        if q.ndim != 2 or q.shape[1] != self.n_joints:
            raise ValueError(
                f"q has shape {q.shape}; give (N, {self.n_joints}) joint values in the order {self.joint_names}"
            )
        return q

    @staticmethod
    def _check_root(root_pose: np.ndarray, n: int) -> np.ndarray:
        root = np.asarray(root_pose, dtype=np.float64)
        if root.ndim == 1:
            root = np.broadcast_to(root, (n, 7))
        if root.shape != (n, 7):
            raise ValueError(
                f"root_pose has shape {root.shape}; give ({n}, 7): position + quaternion w, x, y, z"
            )
        return pose_to_matrix(root)

    def link_poses(self, q: np.ndarray, root_pose: np.ndarray | None = None) -> np.ndarray:
        """Poses of every link.

        Args:
            q: (N, n) float64 hand joint values, MuJoCo order.
            root_pose: optional (N, 7) or (7,) root poses in the world (metres + quaternion wxyz).

        Returns:
            (N, L, 4, 4) float64 ``T_root_link`` (or ``T_world_link`` when ``root_pose`` is given),
            links in ``link_names`` order.
        """
        q = self._check_q(q)
        rot, trans, _ = self._collect(q, [self._frame_ids[n] for n in self.link_names], jacobians=False)
        out = np.zeros((q.shape[0], self.n_links, 4, 4))
        out[..., :3, :3] = rot
        out[..., :3, 3] = trans
        out[..., 3, 3] = 1.0
        out = self._T_root_univ @ out
        if root_pose is not None:
            out = self._check_root(root_pose, q.shape[0])[:, None] @ out
        return out

    def _check_points(self, link_names: Sequence[str], p_link: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if isinstance(link_names, str):
            raise ValueError("link_names must be a sequence of link names, one per point (K,)")
        p_link = np.asarray(p_link, dtype=np.float64).reshape(-1, 3)
        if len(link_names) != p_link.shape[0]:
            raise ValueError(
                f"{len(link_names)} link names for {p_link.shape[0]} points; give one link per point"
            )
        return self.link_index(link_names), p_link

    def points(
        self,
        q: np.ndarray,
        link_names: Sequence[str],
        p_link: np.ndarray,
        root_pose: np.ndarray | None = None,
    ) -> np.ndarray:
        """Positions of points fixed to links (contact points, keypoints, skeleton ends).

        Args:
            q: (N, n) hand joint values.
            link_names: (K,) the link each point is fixed to.
            p_link: (K, 3) float64 points, metres, each in its link's frame.
            root_pose: optional (N, 7) / (7,) root poses in the world (wxyz).

        Returns:
            (N, K, 3) float64 points in the root frame (world frame with ``root_pose``).
        """
        idx, p_link = self._check_points(link_names, p_link)
        q = self._check_q(q)
        unique, inverse = np.unique(idx, return_inverse=True)
        rot, trans, _ = self._collect(
            q, [self._frame_ids[self.link_names[u]] for u in unique], jacobians=False
        )
        out = np.einsum("nkij,kj->nki", rot[:, inverse], p_link) + trans[:, inverse]
        out = out @ self._T_root_univ[:3, :3].T + self._T_root_univ[:3, 3]
        if root_pose is not None:
            T_world_root = self._check_root(root_pose, q.shape[0])
            out = np.einsum("nij,nkj->nki", T_world_root[:, :3, :3], out) + T_world_root[:, None, :3, 3]
        return out

    def _collect(
        self, q: np.ndarray, fids: Sequence[int], *, jacobians: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Run Pinocchio per configuration; return universe-frame data of frames ``fids``.

        Returns rotations (N, U, 3, 3), translations (N, U, 3) and, with ``jacobians``, frame
        Jacobians (N, U, 6, nv) (LOCAL_WORLD_ALIGNED: origin velocity, angular velocity).
        The Python loop only calls Pinocchio and copies; all algebra is vectorised by callers.
        """
        import pinocchio as pin

        pm, pd = self.pin_model, self.pin_data
        n_cfg, n_frames = q.shape[0], len(fids)
        rot = np.empty((n_cfg, n_frames, 3, 3))
        trans = np.empty((n_cfg, n_frames, 3))
        jac = np.empty((n_cfg, n_frames, 6, pm.nv)) if jacobians else None
        q_pin = np.zeros((n_cfg, pm.nq))
        q_pin[:, self._pin_idx_q] = q
        rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        for i in range(n_cfg):
            if jac is None:
                pin.framesForwardKinematics(pm, pd, q_pin[i])
            else:
                pin.computeJointJacobians(pm, pd, q_pin[i])
                pin.updateFramePlacements(pm, pd)
            for k, fid in enumerate(fids):
                placement = pd.oMf[fid]
                rot[i, k] = placement.rotation
                trans[i, k] = placement.translation
                if jac is not None:
                    jac[i, k] = pin.getFrameJacobian(pm, pd, fid, rf)
        return rot, trans, jac

    def _jacobians(
        self, q: np.ndarray, idx: np.ndarray, p_link: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Root-frame point positions (N,K,3), linear (N,K,3,n) and angular (N,K,3,n) Jacobians."""
        unique, inverse = np.unique(idx, return_inverse=True)
        rot, trans, jac = self._collect(
            q, [self._frame_ids[self.link_names[u]] for u in unique], jacobians=True
        )
        assert jac is not None
        jac = jac[:, inverse][..., self._pin_idx_v]  # (N, K, 6, n), MuJoCo joint order
        r = np.einsum("nkij,kj->nki", rot[:, inverse], p_link)  # lever arms, universe axes
        pos = r + trans[:, inverse]
        jv, jw = jac[:, :, :3], jac[:, :, 3:]
        # v_point = v_origin + omega x r, column by column
        rx, ry, rz = (r[..., i, None] for i in range(3))
        jac_v = np.empty_like(jv)
        jac_v[:, :, 0] = jv[:, :, 0] + jw[:, :, 1] * rz - jw[:, :, 2] * ry
        jac_v[:, :, 1] = jv[:, :, 1] + jw[:, :, 2] * rx - jw[:, :, 0] * rz
        jac_v[:, :, 2] = jv[:, :, 2] + jw[:, :, 0] * ry - jw[:, :, 1] * rx
        R = self._T_root_univ[:3, :3]
        pos = pos @ R.T + self._T_root_univ[:3, 3]
        return pos, R @ jac_v, R @ jw

    def point_jacobians(
        self,
        q: np.ndarray,
        link_names: Sequence[str],
        p_link: np.ndarray,
        root_pose: np.ndarray | None = None,
        *,
        with_root: bool = False,
    ) -> np.ndarray:
        """Positional Jacobians of points fixed to links.

        Args:
            q: (N, n) hand joint values.
            link_names: (K,) the link each point is fixed to.
            p_link: (K, 3) points, metres, link frames.
            root_pose: optional (N, 7) / (7,) root poses (wxyz). Without it the Jacobian is
                ``d p_root / d q`` in root axes; with it, ``d p_world / d q`` in world axes.
            with_root: prepend the 6 root DoF columns (requires ``root_pose``), MuJoCo's free
                joint convention: linear velocity of the root (world axes), then its angular
                velocity (root axes).

        Returns:
            (N, K, 3, n) float64, or (N, K, 3, 6 + n) with ``with_root``; metres per radian /
            metre.
        """
        idx, p_link = self._check_points(link_names, p_link)
        q = self._check_q(q)
        pos, jac_v, _ = self._jacobians(q, idx, p_link)
        if root_pose is None:
            if with_root:
                raise ValueError("with_root=True needs root_pose (N, 7)")
            return jac_v
        T_world_root = self._check_root(root_pose, q.shape[0])
        R = T_world_root[:, None, :3, :3]  # (N, 1, 3, 3)
        jac = R @ jac_v
        if not with_root:
            return jac
        eye = np.broadcast_to(np.eye(3), (*pos.shape[:2], 3, 3))
        jac_rot = -R @ skew(pos)  # d p_world / d omega_root(root axes)
        return np.concatenate([eye, jac_rot, jac], axis=-1)

    def frame_jacobians(self, q: np.ndarray, link_names: Sequence[str]) -> np.ndarray:
        """Spatial Jacobians of link origins in root axes.

        Args:
            q: (N, n) hand joint values.
            link_names: (M,) links.

        Returns:
            (N, M, 6, n) float64: rows 0-2 the linear velocity of the link origin, rows 3-5 the
            angular velocity of the link, both in root-frame axes, per unit joint velocity.
        """
        idx = self.link_index(link_names)
        q = self._check_q(q)
        _, jac_v, jac_w = self._jacobians(q, idx, np.zeros((len(idx), 3)))
        return np.concatenate([jac_v, jac_w], axis=-2)
