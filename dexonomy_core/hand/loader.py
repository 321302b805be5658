"""Loading a hand: read + validate the YAML, build the MuJoCo model, cross-check every name.

What :func:`load_hand` does to the upstream model (all with :class:`mujoco.MjSpec`):

1. **Root.** Bodies *above* ``root_body`` (e.g. Shadow's forearm and wrist) are dropped with
   their geoms, sites and joints and every actuator / exclusion / equality that refers to them;
   the root subtree hangs from the world. The root body's own pose is reset to the identity and
   it gets a free joint ``<root>_freejoint``: ``qpos[:7]`` = position + quaternion (w, x, y, z)
   of the root body's frame in the world; ``qpos[7:]`` are the hand joints (``joint_names``) in
   MuJoCo order.
2. **Locked joints** are deleted (their bodies become rigid at the joint's zero), together with
   the actuators and equality constraints acting on them.
3. **Actuators.** New position actuators on ``actuators.add``; every position actuator gets
   ``kp`` and a force limit ``forcerange`` (per-actuator ``overrides`` last). Tendon actuators
   (Shadow's J1 + J2 couplings) are kept; the coupled joints are not constrained equal.
4. **Joint dynamics** (``joint_dynamics``): armature and damping on every hand joint.
5. **Collision exclusions** of the description are added as ``<contact><exclude>``.
6. Keyframes are dropped (their qpos no longer fits).

The result is saved as MJCF in the user cache (``cache_dir()/hands/<name>-<digest>/``) with
absolute mesh paths, readable by ``pinocchio.buildModelFromMJCF``.
"""

from __future__ import annotations

import difflib
import hashlib
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dexonomy_core.errors import AssetError, DexonomyError, HandDescriptionError
from dexonomy_core.hand.schema import MODEL_FRAME, SCHEMA_VERSION, HandDescription
from dexonomy_core.paths import cache_dir

if TYPE_CHECKING:
    import mujoco
    import numpy as np

    from dexonomy_core.registries import HandRegistry

LOADER_VERSION = "2"  # bump when the modifications change (part of the MJCF cache key)


@dataclass
class LoadedHand:
    """A hand ready to use: its description and the modified, compiled MuJoCo model.

    Attributes:
        description: the validated hand.yaml.
        spec: the modified :class:`mujoco.MjSpec` (compiled once).
        model: the :class:`mujoco.MjModel` compiled from ``spec``; ``qpos[:7]`` is the free
            joint of the root body (position, metres, + quaternion w,x,y,z, world frame).
        mjcf_path: the modified model saved as MJCF (absolute mesh paths; Pinocchio-readable).
        yaml_path: the hand.yaml it was loaded from.
        source_path: the upstream model file (MJCF or URDF).
    """

    description: HandDescription
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    mjcf_path: Path
    yaml_path: Path
    source_path: Path
    _cache: dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return self.description.name

    @property
    def root_body(self) -> str:
        """Name of the root body (carries the free joint)."""
        return self.description.root_body

    @cached_property
    def joint_names(self) -> list[str]:
        """The hand's joints in MuJoCo order, without the root free joint."""
        import mujoco

        m = self.model
        return [m.joint(j).name for j in range(m.njnt) if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE]

    @cached_property
    def actuator_names(self) -> list[str]:
        """Actuator names in MuJoCo order."""
        return [self.model.actuator(i).name for i in range(self.model.nu)]

    @cached_property
    def body_names(self) -> list[str]:
        """Every body name (index = MuJoCo body id; 0 is the world)."""
        return [self.model.body(i).name for i in range(self.model.nbody)]

    @property
    def link_names(self) -> list[str]:
        """The hand's bodies: every body but the world (MuJoCo body 0)."""
        return self.body_names[1:]

    @property
    def dof(self) -> int:
        """Number of hand joints (excluding the free joint)."""
        return len(self.joint_names)

    def new_data(self) -> mujoco.MjData:
        """A fresh :class:`mujoco.MjData` for ``model``."""
        import mujoco

        return mujoco.MjData(self.model)

    @property
    def kinematics(self) -> Any:
        """The hand's forward kinematics and Jacobians outside the simulator (Pinocchio,
        :class:`~dexonomy_core.hand.kinematics.HandKinematics`), built on first use."""
        if "kinematics" not in self._cache:
            from dexonomy_core.hand.kinematics import HandKinematics

            self._cache["kinematics"] = HandKinematics.from_loaded_hand(self)
        return self._cache["kinematics"]

    @property
    def span_m(self) -> float:
        """Metres across the hand at its reference pose: the diagonal of the box around its
        collision geoms (their bounding spheres)."""
        import mujoco
        import numpy as np

        if "span_m" not in self._cache:
            d = mujoco.MjData(self.model)
            mujoco.mj_kinematics(self.model, d)
            solid = (self.model.geom_contype != 0) | (self.model.geom_conaffinity != 0)
            if not solid.any():
                solid[:] = True
            r = self.model.geom_rbound[solid][:, None]
            lo = (d.geom_xpos[solid] - r).min(axis=0)
            hi = (d.geom_xpos[solid] + r).max(axis=0)
            self._cache["span_m"] = float(np.linalg.norm(hi - lo))
        return float(self._cache["span_m"])

    def root_frame(self, name: str = MODEL_FRAME) -> np.ndarray:
        """The root body's pose in frame ``name`` (7,: m + quat wxyz): ``T_frame_root``.

        ``name`` is a key of the description's ``root_frames`` (the frame another tool puts
        the hand's free joint on); a name not declared there falls back to ``model``, the
        model file's world frame, which is read from the upstream file (all joints at zero)
        unless declared.
        """
        import numpy as np

        frames = self.description.root_frames
        frame = frames.get(name) or frames.get(MODEL_FRAME)
        if frame is not None:
            return np.array([*frame.pos, *frame.quat], dtype=np.float64)
        if "model_frame" not in self._cache:
            self._cache["model_frame"] = _root_in_source_frame(self)
        return np.array(self._cache["model_frame"], dtype=np.float64)


# ------------------------------------------------------------------------------- reading


def _looks_like_path(name_or_path: str | os.PathLike[str]) -> bool:
    """A hand argument is a path (not a registered name): a PathLike, a ``.yaml`` name, a path
    with a separator, or an existing file or folder."""
    text = os.fspath(name_or_path)
    p = Path(text).expanduser()
    return (
        isinstance(name_or_path, os.PathLike) or p.suffix in (".yaml", ".yml") or os.sep in text or p.exists()
    )


def resolve_hand_path(name_or_path: str | os.PathLike[str], hands: HandRegistry | None = None) -> Path:
    """The hand.yaml of a hand name registered in ``hands`` (default: the installed plugins'
    registry), or the given path.

    A string that names an existing file, or ends in ``.yaml``/``.yml``, or contains a path
    separator is a path; anything else is looked up in the hand registry.

    Raises:
        UnknownNameError: no hand of that name is registered (lists the registered ones).
        HandDescriptionError: the path does not exist.
    """
    text = os.fspath(name_or_path)
    p = Path(text).expanduser()
    if _looks_like_path(name_or_path):
        if p.is_dir():
            p = p / "hand.yaml"
        if not p.is_file():
            raise HandDescriptionError(f"hand description {p} does not exist", "check the path")
        return p.resolve()
    from dexonomy_core.plugins import or_installed

    return (hands if hands is not None else or_installed(None).hands).get(text)


def read_description(path: Path) -> HandDescription:
    """Parse and validate a hand.yaml.

    Raises:
        HandDescriptionError: YAML syntax error, unknown key, missing or invalid field — one
            line naming the file, the field and what to do.
    """
    from pydantic import ValidationError

    from dexonomy_core.yamlfile import read_yaml_mapping

    raw = read_yaml_mapping(
        path, HandDescriptionError, what="hand description", mapping_fix="start from hands/allegro/hand.yaml"
    )
    try:
        return HandDescription.model_validate(raw)
    except ValidationError as exc:
        raise _validation_error(path, exc) from exc


def _loc_str(loc: Iterable[Any]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part in ("MenagerieSource", "AssetSource", "FileSource") or "[" in str(part):
            continue  # pydantic's union-branch tags
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def _allowed_keys(loc: tuple[Any, ...]) -> list[str] | None:
    """Field names allowed at the mapping that holds ``loc[-1]`` (None if not a plain model)."""
    from pydantic import BaseModel

    from dexonomy_core.hand import schema

    branch = {"MenagerieSource": schema.MenagerieSource, "AssetSource": schema.AssetSource}
    branch["FileSource"] = schema.FileSource
    cls: Any = HandDescription
    for part in loc[:-1]:
        if isinstance(part, int):
            continue
        if part in branch:
            cls = branch[part]
            continue
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)) or part not in cls.model_fields:
            return None
        ann = cls.model_fields[part].annotation
        cls = _model_in(ann)
        if cls is None:
            return None
    if isinstance(cls, type) and issubclass(cls, BaseModel):
        return list(cls.model_fields)
    return None


def _model_in(ann: Any) -> Any:
    from typing import get_args

    from pydantic import BaseModel

    if isinstance(ann, type) and issubclass(ann, BaseModel):
        return ann
    for arg in get_args(ann):
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def _validation_error(path: Path, exc: Any) -> HandDescriptionError:
    errors = exc.errors()
    # An unknown key first (usually a misspelling, which also causes a "missing"); a union
    # (model:) reports one error per branch: show the most specific one.
    errors.sort(
        key=lambda e: (e["type"] != "extra_forbidden", e["type"] == "union_tag_invalid", -len(e["loc"]))
    )
    err = errors[0]
    loc = tuple(err["loc"])
    field_name = _loc_str(loc)
    kind = err["type"]
    if kind == "extra_forbidden":
        allowed = _allowed_keys(loc)
        close = difflib.get_close_matches(str(loc[-1]), allowed or [], n=1, cutoff=0.6)
        hint = f"did you mean {close[0]!r}? " if close else ""
        fix = f"{hint}remove or rename it" + (f"; allowed keys: {', '.join(allowed)}" if allowed else "")
        what = f"{path}: unknown key {field_name!r}"
    elif kind == "missing":
        what = f"{path}: missing field {field_name!r}"
        fix = "add it (see dexonomy_core/hand/schema.py for every field)"
    elif kind == "literal_error" and loc == ("schema_version",):
        what = f"{path}: field 'schema_version': {err['msg']}"
        fix = f"this dexonomy reads schema_version {SCHEMA_VERSION}"
    else:
        what = f"{path}: field {field_name!r}: {err['msg']}"
        fix = "correct the value (see dexonomy_core/hand/schema.py)"
    more = len(errors) - 1
    if more and not str(loc).startswith("('model'"):
        fix += f" ({more} more problem{'s' if more > 1 else ''} after this one)"
    return HandDescriptionError(what, fix)


# ------------------------------------------------------------------------------- loading


def load_hand(
    name_or_path: str | os.PathLike[str], variant: str | None = None, *, hands: HandRegistry | None = None
) -> LoadedHand:
    """Load a hand by registered name (``"allegro"``, looked up in ``hands``, default: the
    installed plugins' registry) or by path to its hand.yaml.

    ``variant`` names one of the description's ``variants`` (the hand as another tool models
    it); a hand without that variant loads as described.

    Returns:
        The :class:`LoadedHand` (description, modified spec, compiled model, saved MJCF).

    Raises:
        UnknownNameError: no hand of that name is registered.
        HandDescriptionError: the description is invalid or disagrees with the model.
        AssetError: the model files cannot be found or fetched.
    """
    yaml_path = resolve_hand_path(name_or_path, hands)
    desc = read_description(yaml_path)
    if not _looks_like_path(name_or_path):
        from dexonomy_core.registries import normalise_name

        registered = normalise_name(os.fspath(name_or_path))
        if normalise_name(desc.name) != registered:
            raise HandDescriptionError(
                f"{yaml_path}: field 'name': {desc.name!r}, but its plugin registered this file as {registered!r}",
                "make the registered name and the file's name: agree (templates and runs go by name:)",
            )
    return build_hand(desc.with_variant(variant), yaml_path)


def build_hand(desc: HandDescription, yaml_path: Path) -> LoadedHand:
    """Build the LoadedHand of an already validated description (see :func:`load_hand`)."""
    import mujoco

    from dexonomy_core.hand.assets import resolve_model_file

    try:
        source = resolve_model_file(desc.model, yaml_path.parent)
    except AssetError as exc:
        raise AssetError(f"{yaml_path}: field 'model': {exc.what}", exc.fix) from exc
    if not source.is_file():
        raise HandDescriptionError(
            f"{yaml_path}: field 'model': model file {source} does not exist",
            "fix model.file (relative paths are relative to the hand.yaml's folder)",
        )
    try:
        spec = mujoco.MjSpec.from_file(str(source))
    except Exception as exc:
        raise HandDescriptionError(
            f"{yaml_path}: field 'model': {source} does not load in MuJoCo: {_one_line(exc)}",
            "fix the model file or point model at a valid MJCF/URDF",
        ) from exc
    fusestatic = desc.model.fusestatic
    if fusestatic is not None:
        spec.compiler.fusestatic = fusestatic
    _absolutise_files(spec, source)
    _check_source_names(spec, desc, yaml_path)
    _modify(spec, desc, yaml_path)
    try:
        model = spec.compile()
    except Exception as exc:
        try:  # blame the file or the modifications: compile the unmodified model
            mujoco.MjSpec.from_file(str(source)).compile()
        except Exception as original:
            raise HandDescriptionError(
                f"{yaml_path}: field 'model': {source} does not compile in MuJoCo: {_one_line(original)}",
                "fix the model file or point model at a valid MJCF/URDF",
            ) from exc
        raise HandDescriptionError(
            f"{yaml_path}: field 'model': {source} does not compile after the description's"
            f" modifications: {_one_line(exc)}",
            "fix the description's root_body / locked_joints / actuators",
        ) from exc
    _check_model_names(model, desc, yaml_path)
    mjcf_path = _save_mjcf(spec, desc, yaml_path, source)
    return LoadedHand(
        description=desc,
        spec=spec,
        model=model,
        mjcf_path=mjcf_path,
        yaml_path=yaml_path,
        source_path=source,
    )


def _root_in_source_frame(hand: LoadedHand) -> np.ndarray:
    """The root body's pose in the upstream model file's world frame, joints at zero."""
    import mujoco
    import numpy as np

    spec = mujoco.MjSpec.from_file(str(hand.source_path))
    spec.compiler.fusestatic = False  # the root body must survive as a body
    _absolutise_files(spec, hand.source_path)
    try:
        model = spec.compile()
    except Exception as exc:
        raise HandDescriptionError(
            f"{hand.yaml_path}: the root body's pose in {hand.source_path} cannot be read: {_one_line(exc)}",
            f"declare it: root_frames: {{{MODEL_FRAME}: {{pos: [x, y, z], quat: [w, x, y, z]}}}}",
        ) from exc
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    body = model.body(hand.root_body).id
    return np.concatenate([data.xpos[body], data.xquat[body]])


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


def _absolutise_files(spec: mujoco.MjSpec, source: Path) -> None:
    """Make mesh / texture / hfield / skin files absolute so the saved MJCF loads anywhere."""
    base = source.parent
    strip = bool(getattr(spec, "strippath", False))
    for items, subdir in (
        (spec.meshes, spec.meshdir),
        (spec.hfields, spec.meshdir),
        (spec.skins, spec.meshdir),
        (spec.textures, spec.texturedir),
    ):
        folder = Path(subdir) if subdir and Path(subdir).is_absolute() else base / (subdir or "")
        for item in items:
            if not item.file:
                continue
            f = Path(item.file)
            if f.is_absolute():
                continue
            candidate = folder / (f.name if strip else f)
            if not candidate.exists() and strip:
                candidate = folder / f
            item.file = str(candidate.resolve())
    spec.meshdir = ""
    spec.texturedir = ""
    spec.strippath = False


def _names(items: Iterable[Any]) -> list[str]:
    return [x.name for x in items if x.name]


def _unknown(path: Path, field_name: str, kind: str, name: str, valid: Iterable[str]) -> HandDescriptionError:
    valid_sorted = sorted(set(valid))
    close = difflib.get_close_matches(name, valid_sorted, n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return HandDescriptionError(
        f"{path}: field {field_name!r}: no {kind} {name!r} in the model",
        f"{hint}valid {kind}s: {', '.join(valid_sorted)}",
    )


def _check_source_names(spec: mujoco.MjSpec, desc: HandDescription, path: Path) -> None:
    """Names that must exist in the *upstream* model: root body, locked joints."""
    bodies = _names(spec.bodies)
    joints = _names(spec.joints)
    if desc.root_body not in bodies:
        raise _unknown(path, "root_body", "link", desc.root_body, bodies)
    for i, j in enumerate(desc.locked_joints):
        if j not in joints:
            raise _unknown(path, f"locked_joints[{i}]", "joint", j, joints)
    locked = set(desc.locked_joints)
    for i, j in enumerate(desc.actuators.add):
        if j not in joints or j in locked:
            raise _unknown(path, f"actuators.add[{i}]", "joint", j, [n for n in joints if n not in locked])


def _subtree_names(body: Any) -> tuple[set[str], set[str], set[str]]:
    """(bodies, joints, sites) in ``body``'s subtree, including itself."""
    bodies, joints, sites = {body.name}, set(_names(body.joints)), set(_names(body.sites))
    for b in body.find_all("body"):
        bodies.add(b.name)
    for j in body.find_all("joint"):
        if j.name:
            joints.add(j.name)
    for s in body.find_all("site"):
        if s.name:
            sites.add(s.name)
    return bodies, joints, sites


def _modify(spec: mujoco.MjSpec, desc: HandDescription, path: Path) -> None:
    import mujoco

    root = spec.body(desc.root_body)
    keep_bodies, keep_joints, keep_sites = _subtree_names(root)
    drop_joints = (set(_names(spec.joints)) - keep_joints) | set(desc.locked_joints)
    drop_bodies = set(_names(spec.bodies)) - keep_bodies - {"world"}
    drop_sites = set(_names(spec.sites)) - keep_sites

    for key in list(spec.keys):
        spec.delete(key)
    # Elements that refer to dropped joints / bodies / sites.
    for act in list(spec.actuators):
        if (act.trntype == mujoco.mjtTrn.mjTRN_JOINT and act.target in drop_joints) or (
            act.trntype == mujoco.mjtTrn.mjTRN_SITE and act.target in drop_sites
        ):
            spec.delete(act)
    for eq in list(spec.equalities):
        if {eq.name1, eq.name2} & (drop_joints | drop_bodies | drop_sites):
            spec.delete(eq)
    for ex in list(spec.excludes):
        if {ex.bodyname1, ex.bodyname2} & drop_bodies:
            spec.delete(ex)
    for sensor in list(spec.sensors):
        if sensor.objname in drop_joints | drop_bodies | drop_sites:
            spec.delete(sensor)
    for j in desc.locked_joints:
        if j in keep_joints:
            spec.delete(spec.joint(j))
    # Drop the bodies above the root: empty them, then turn them into (identity) frames, which
    # the compiler folds away — the root subtree ends up hanging from the world.
    ancestors = []
    b = root.parent
    while b is not None and b.name != "world":
        ancestors.append(b)
        b = b.parent
    for a in ancestors:
        for kind in ("geom", "site", "joint", "camera", "light"):
            for el in list(getattr(a, kind + "s")):
                spec.delete(el)
        for child in list(a.bodies):
            if child.name != root.name and child.name not in {x.name for x in ancestors}:
                spec.delete(child)
    for a in reversed(ancestors):
        frame = a.to_frame()
        frame.pos = [0.0, 0.0, 0.0]
        frame.quat = [1.0, 0.0, 0.0, 0.0]
    for other in list(spec.worldbody.bodies):
        if other.name != root.name and other.name in drop_bodies:
            spec.delete(other)
    root.pos = [0.0, 0.0, 0.0]
    root.quat = [1.0, 0.0, 0.0, 0.0]
    for j in list(root.joints):
        spec.delete(j)  # a root joint not listed as locked would fight the free joint
    free = root.add_freejoint()
    free.name = f"{desc.root_body}_freejoint"
    dyn = desc.joint_dynamics
    for j in spec.joints:
        if j.name == free.name:
            continue
        if dyn.armature is not None:
            j.armature = dyn.armature
        if dyn.damping is not None:
            import numpy as np

            damping = np.atleast_1d(np.array(j.damping, dtype=float))  # MuJoCo 4: (linear, ...) terms
            damping[0] = dyn.damping
            j.damping = damping if damping.size > 1 else float(damping[0])

    # Actuators.
    gains = desc.actuators
    model_acts = {a.name: a for a in spec.actuators}
    for aname in gains.remove:
        if aname not in model_acts:
            raise _unknown(path, "actuators.remove", "actuator", aname, model_acts)
        spec.delete(model_acts[aname])
    for jname in gains.add:
        jnt = spec.joint(jname)
        act = spec.add_actuator()
        act.name = f"{jname}_pos"
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        act.target = jname
        act.set_to_position(kp=gains.kp)
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = list(jnt.range)
    for act in spec.actuators:
        if _is_position(act):
            _set_gains(act, gains.kp, gains.forcerange)
    acts = {a.name: a for a in spec.actuators}
    for aname, g in gains.overrides.items():
        if aname not in acts:
            raise _unknown(path, f"actuators.overrides.{aname}", "actuator", aname, acts)
        act = acts[aname]
        if g.kp is not None and not _is_position(act):
            raise HandDescriptionError(
                f"{path}: field 'actuators.overrides.{aname}': kp set on a non-position actuator",
                "remove kp for this actuator",
            )
        kp = g.kp if g.kp is not None else float(act.gainprm[0])
        _set_gains(act, kp, g.forcerange)

    # Collision exclusions (checked against the kept bodies after compiling).
    existing = {frozenset((e.bodyname1, e.bodyname2)) for e in spec.excludes}
    for a_name, b_name in desc.collision.exclude_pairs:
        if frozenset((a_name, b_name)) in existing or a_name not in keep_bodies or b_name not in keep_bodies:
            continue
        ex = spec.add_exclude()
        ex.bodyname1 = a_name
        ex.bodyname2 = b_name
        existing.add(frozenset((a_name, b_name)))


def _is_position(act: Any) -> bool:
    import mujoco

    return bool(
        act.gaintype == mujoco.mjtGain.mjGAIN_FIXED
        and act.biastype == mujoco.mjtBias.mjBIAS_AFFINE
        and act.biasprm[0] == 0.0
        and abs(act.biasprm[1] + act.gainprm[0]) <= 1e-9 * max(1.0, abs(act.gainprm[0]))
    )


def _set_gains(act: Any, kp: float, forcerange: tuple[float, float] | None) -> None:
    """Set a position actuator's gain and force limit (``None``: keep its limit)."""
    import mujoco

    gain = list(act.gainprm)
    bias = list(act.biasprm)
    gain[0] = kp
    bias[1] = -kp
    act.gainprm = gain
    act.biasprm = bias
    if forcerange is not None:
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = list(forcerange)


def _check_model_names(model: mujoco.MjModel, desc: HandDescription, path: Path) -> None:
    """Every link / joint / actuator name of the description exists in the compiled model."""
    bodies = [model.body(i).name for i in range(1, model.nbody)]
    body_set = set(bodies)

    def link(field_name: str, name: str) -> None:
        if name not in body_set:
            raise _unknown(path, field_name, "link", name, bodies)

    for fi, finger in enumerate(desc.fingers):
        for li, name in enumerate(finger.links):
            link(f"fingers[{fi}].links[{li}]", name)
        link(f"fingers[{fi}].tip_link", finger.tip_link)
    for i, name in enumerate(desc.palm_links):
        link(f"palm_links[{i}]", name)
    for i, kp in enumerate(desc.keypoints):
        link(f"keypoints[{i}].link", kp.link)
    for name in desc.skeleton:
        link(f"skeleton.{name}", name)
    for i, (a, b) in enumerate(desc.collision.exclude_pairs):
        link(f"collision.exclude_pairs[{i}][0]", a)
        link(f"collision.exclude_pairs[{i}][1]", b)


def _mjcf_digest(desc: HandDescription, yaml_path: Path, source: Path) -> str:
    import mujoco

    h = hashlib.sha256()
    for part in (
        desc.model_dump_json(),
        str(yaml_path),
        str(source),
        str(source.stat().st_mtime_ns),
        mujoco.__version__,
        LOADER_VERSION,
    ):
        h.update(part.encode())
        h.update(b"\0")
    return h.hexdigest()[:16]


def _save_mjcf(spec: mujoco.MjSpec, desc: HandDescription, yaml_path: Path, source: Path) -> Path:
    """Write the modified model as MJCF (atomic), readable by MuJoCo and Pinocchio."""
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", desc.name)
    folder = cache_dir() / "hands" / f"{safe}-{_mjcf_digest(desc, yaml_path, source)}"
    target = folder / f"{safe}.xml"
    if target.is_file():
        return target
    try:
        xml = spec.to_xml()
    except Exception as exc:
        raise HandDescriptionError(
            f"{yaml_path}: the modified model cannot be saved as MJCF: {_one_line(exc)}",
            "report this with the hand.yaml",
        ) from exc
    xml = _pinocchio_friendly(xml)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tmp = folder / f".{safe}.{os.getpid()}.tmp"
        tmp.write_text(xml, encoding="utf-8")
        os.replace(tmp, target)
    except OSError as exc:
        raise AssetError(
            f"cannot write the hand's MJCF to {folder}: {exc}",
            "set DEXONOMY_CACHE_DIR to a writable folder",
        ) from exc
    return target


def _pinocchio_friendly(xml: str) -> str:
    """Name the top default class ``main`` explicitly.

    MuJoCo writes elements of the top default class with ``class="main"`` but the top
    ``<default>`` without a name; Pinocchio's MJCF parser then cannot resolve ``main``. Naming
    it changes nothing for MuJoCo (``main`` is the top class's name).
    """
    root = ET.fromstring(xml)
    default = root.find("default")
    if default is None:
        default = ET.Element("default")
        root.insert(1 if root.find("compiler") is not None else 0, default)
    default.set("class", "main")
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


__all__ = [
    "DexonomyError",
    "LoadedHand",
    "build_hand",
    "load_hand",
    "read_description",
    "resolve_hand_path",
]
