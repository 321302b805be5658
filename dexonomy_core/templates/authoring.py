"""Authoring a template from the command line (``dexonomy templates new`` and ``edit``).

Three small languages, each parsed here once with an error that says what is wrong:

* **joints** — a YAML/JSON file of joint angles by name, or ``name=value,...``; radians, or
  degrees with ``degrees=True``. Unknown names are an error listing the valid ones.
* **contacts** — comma-separated items, each one of::

      LINK                      on the link's pad, facing the grasp centre (``towards``)
      LINK:KEYPOINT             a keypoint of the hand description on that link
      LINK@x,y,z                an explicit point, link frame, metres; normal from the link's surface
      LINK@x,y,z/nx,ny,nz       an explicit point and normal (out of the hand), link frame

* **IK targets** — ``NAME=x,y,z;NAME=x,y,z`` with NAME a keypoint (or a link: its frame's
  origin) and the target in the hand's root frame, metres: the joints are solved with mink
  (:func:`dexonomy_core.templates.ik.solve_keypoint_ik`) from the given joints, so that a grasp
  can be shaped around a virtual object.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import ConfigError, TemplateError, UnknownNameError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import Contact, GraspTemplate

#: how far (metres) an explicit contact point may lie from its link's surface
EXPLICIT_POINT_TOLERANCE_M = 0.002
#: how far (metres) an IK target may stay from its keypoint before the authoring fails
IK_TOLERANCE_M = 0.002

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_VEC = rf"{_NUM},{_NUM},{_NUM}"
_CONTACT = re.compile(
    rf"(?P<link>[A-Za-z_][\w.\-]*)(?::(?P<kp>[A-Za-z_][\w.\-]*)|@(?P<p>{_VEC})(?:/(?P<n>{_VEC}))?)?"
)


@dataclass(frozen=True)
class ContactSpec:
    """One parsed contact item: a link and at most one of a keypoint or an explicit point."""

    link: str
    keypoint: str = ""
    point: tuple[float, float, float] | None = None
    normal: tuple[float, float, float] | None = None


def parse_joint_values(text: str, hand: LoadedHand, degrees: bool = False) -> dict[str, float]:
    """Joint angles (radians) by name from a file or ``name=value,...``."""
    import yaml

    path = Path(text)
    if path.is_file():
        try:
            raw: Any = yaml.safe_load(path.read_text())
        except yaml.YAMLError as exc:
            raise ConfigError(f"{path}: not valid YAML ({exc})", "give joint: angle lines") from None
    else:
        try:
            raw = {
                k.strip(): float(v) for k, v in (item.split("=") for item in text.split(",") if item.strip())
            }
        except ValueError:
            raise ConfigError(
                f"joints {text!r} are neither a file nor name=value pairs", "e.g. ffj1=0.5,ffj2=0.4"
            ) from None
    if not isinstance(raw, dict):
        raise ConfigError("joint angles must be given by name", "a mapping joint: angle")
    unknown = [j for j in raw if j not in hand.joint_names]
    if unknown:
        raise UnknownNameError("joint", unknown[0], hand.joint_names)
    scale = math.pi / 180 if degrees else 1.0
    out = {}
    for name, value in raw.items():
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ConfigError(f"joint {name}: {value!r} is not a number", "give an angle") from None
        if not math.isfinite(v):
            raise ConfigError(f"joint {name}: {value!r} is not finite", "give a finite angle")
        if not degrees and abs(v) > 2 * math.pi:
            raise ConfigError(
                f"joint {name}: {v:g} rad is more than a full turn", "were these degrees? pass --degrees"
            )
        out[str(name)] = v * scale
    return out


def full_joints(hand: LoadedHand, given: Mapping[str, float]) -> dict[str, float]:
    """Every joint of the hand: the given ones, the rest at 0 moved into its range."""
    model = hand.model
    joints = {}
    for j in hand.joint_names:
        jid = model.joint(j).id
        if j in given:
            joints[j] = float(given[j])
        else:
            joints[j] = float(np.clip(0.0, *model.jnt_range[jid])) if model.jnt_limited[jid] else 0.0
    return joints


def _vec3(text: str) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in text.split(","))
    return x, y, z


def parse_contacts(text: str) -> list[ContactSpec]:
    """Contact items (see the module docstring); the whole text must parse."""
    specs: list[ContactSpec] = []
    pos = 0
    text = re.sub(r"\s+", "", text)  # names and numbers hold no spaces: "ff_tip, mf_tip" is fine
    while pos < len(text):
        m = _CONTACT.match(text, pos)
        end = m.end() if m else pos
        if m is None or (end < len(text) and text[end] != ","):
            raise ConfigError(
                f"contacts: cannot read {text[pos:]!r}",
                "give LINK, LINK:KEYPOINT, LINK@x,y,z or LINK@x,y,z/nx,ny,nz, separated by commas",
            )
        specs.append(
            ContactSpec(
                link=m["link"],
                keypoint=m["kp"] or "",
                point=_vec3(m["p"]) if m["p"] else None,
                normal=_vec3(m["n"]) if m["n"] else None,
            )
        )
        pos = end + 1
    if not specs:
        raise ConfigError("no contacts given", "name at least one link")
    return specs


def parse_point(text: str, what: str) -> np.ndarray:
    """``x,y,z`` -> (3,) finite floats; ``what`` names the input in the error."""
    try:
        vec = np.array([float(x) for x in text.split(",")])
    except ValueError:
        vec = np.array([])
    if vec.shape != (3,) or not np.all(np.isfinite(vec)):
        raise ConfigError(f"{what} {text!r} is not x,y,z", "three numbers in metres, e.g. 0.1,0,0.02")
    return vec


def parse_ik_targets(text: str) -> dict[str, np.ndarray]:
    """``NAME=x,y,z;NAME=x,y,z`` -> name -> (3,) metres, root frame."""
    targets = {}
    for item in (s.strip() for s in text.split(";") if s.strip()):
        name, sep, value = item.partition("=")
        if not sep:
            raise ConfigError(
                f"IK target {item!r} is not NAME=x,y,z", "e.g. th_tip_pad=0.09,0.02,0.06 (root frame, metres)"
            )
        targets[name.strip()] = parse_point(value, f"IK target {name.strip()}:")
    if not targets:
        raise ConfigError("no IK target given", "e.g. th_tip_pad=0.09,0.02,0.06 (root frame, metres)")
    return targets


def solve_ik(
    hand: LoadedHand, joints: Mapping[str, float], targets: Mapping[str, np.ndarray]
) -> tuple[dict[str, float], dict[str, float]]:
    """Joints that bring the targets' keypoints to their points, from ``joints``; fails if one
    stays farther than :data:`IK_TOLERANCE_M` (returns joints and residuals in metres)."""
    from dexonomy_core.templates.ik import solve_keypoint_ik

    solved, residual = solve_keypoint_ik(hand, targets, joints, iterations=400)
    far = {k: v for k, v in residual.items() if v > IK_TOLERANCE_M}
    if far:
        shown = ", ".join(f"{k} {v * 1e3:.1f} mm" for k, v in far.items())
        raise TemplateError(
            f"the IK could not reach every target: {shown} away",
            "move the targets within reach, or start from joints closer to the grasp (--qpos)",
        )
    return {k: float(v) for k, v in solved.items() if k in hand.joint_names}, residual


def make_contacts(
    hand: LoadedHand,
    joints: Mapping[str, float],
    specs: Sequence[ContactSpec],
    towards_root: np.ndarray | None = None,
) -> list[Contact]:
    """Contacts of the parsed items at the given joints (radians)."""
    from dexonomy_core.records import Contact
    from dexonomy_core.templates.geometry import place_contact_on_pad, surface_normal_at

    keypoints = {k.name: k for k in hand.description.keypoints}
    links = hand.link_names
    made = []
    for spec in specs:
        if spec.link not in links:
            raise UnknownNameError("link", spec.link, links)
        if spec.keypoint:
            kp = keypoints.get(spec.keypoint)
            if kp is None or kp.link != spec.link:
                raise ConfigError(
                    f"contacts: no keypoint {spec.keypoint!r} on {spec.link}",
                    "valid: " + (", ".join(k for k, v in keypoints.items() if v.link == spec.link) or "none"),
                )
            made.append(
                Contact(
                    link=spec.link, point=np.asarray(kp.point), normal=np.asarray(kp.normal), keypoint=kp.name
                )
            )
        elif spec.point is not None:
            point = np.asarray(spec.point, float)
            surface_normal, distance = surface_normal_at(hand, spec.link, point)
            if distance > EXPLICIT_POINT_TOLERANCE_M:
                raise TemplateError(
                    f"contact point {spec.point} is {distance * 1e3:.1f} mm from the surface of {spec.link}",
                    f"give a point within {EXPLICIT_POINT_TOLERANCE_M * 1e3:g} mm of the link (its frame, metres)",
                )
            normal = np.asarray(spec.normal if spec.normal is not None else surface_normal, float)
            length = float(np.linalg.norm(normal))
            if length < 1e-9:
                raise ConfigError(
                    f"contact on {spec.link}: the normal is zero", "give a direction out of the hand"
                )
            made.append(Contact(link=spec.link, point=point, normal=normal / length))
        else:
            point_l, normal_l = place_contact_on_pad(hand, joints, spec.link, towards_root)
            made.append(Contact(link=spec.link, point=np.asarray(point_l), normal=np.asarray(normal_l)))
    return made


def build_template(
    hand: LoadedHand,
    grasp_type: str,
    name: str,
    joints: Mapping[str, float],
    contacts: Sequence[Contact],
    *,
    n_evo: int = 0,
    parent: str | None = None,
) -> GraspTemplate:
    """A template with its required-contact groups derived from the contacting fingers."""
    from dexonomy_core.records import GraspTemplate, required_groups_from_contacts
    from dexonomy_core.taxonomy import resolve_grasp_type

    fingers = {f.name: list(f.links) for f in hand.description.fingers}
    return GraspTemplate(
        hand=hand.name,
        grasp_type=resolve_grasp_type(grasp_type).slug,
        name=name,
        joints=dict(joints),
        contacts=tuple(contacts),
        required_groups=required_groups_from_contacts(contacts, fingers, list(hand.description.palm_links)),
        n_evo=n_evo,
        parent=parent,
    )
