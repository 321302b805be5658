"""Refinement cases with real hands and primitive objects (for tests and ``tools/bench/refine.py``).

Each case is a template of real keypoints of a real hand (Allegro, Shadow) at joints where
those contacts face a primitive object placed a few millimetres away (``gap_m``, default 3 mm
at the closest contact); the other contacts start farther. A negative ``gap_m`` grows the
object into the hand. The joint vectors were found once by a seeded random search for joints
whose contact normals meet at a common point with no link touching the object (they are data,
not results).

Objects come as convex pieces in the normalised frame (AABB centred at 0, diagonal 2) with the
scale (metres per unit) that restores their size, like prepared objects.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from dexonomy_core.records.alignment import AlignmentCandidate
from dexonomy_core.records.template import Contact, GraspTemplate, required_groups_from_contacts


@dataclass(frozen=True)
class CaseSpec:
    """A template posed against a primitive.

    Attributes:
        hand: hand name.
        keypoints: the hand description's keypoints used as the template contacts.
        q: joints, MuJoCo order (radians).
        centre: (3,) metres, hand root frame: the sphere centre (or the box centre for ``box``).
        radius: metres: distance from the centre to the nearest contact point.
        shape: ``"sphere"`` or ``"box"`` (a box between the first two contacts, 2 cm thick).
    """

    hand: str
    keypoints: tuple[str, ...]
    q: tuple[float, ...]
    centre: tuple[float, float, float]
    radius: float
    shape: str = "sphere"


CASES: dict[str, CaseSpec] = {
    "allegro_tripod_sphere": CaseSpec(
        "allegro",
        ("ff_tip_pad", "mf_tip_pad", "th_tip_pad"),
        (-0.288, 0.868, 0.33, 0.858, -0.288, 0.52, 1.118, 0.325, -0.078, 0.677, 0.762, 0.367, 0.786, 0.312, 1.06, 0.126),
        (0.075, 0.007, 0.00174),
        0.04716,
    ),
    "allegro_pinch_box": CaseSpec(
        "allegro",
        ("ff_tip_pad", "th_tip_pad"),
        (-0.342, 1.2, 0.334, -0.211, -0.312, 0.752, 0.59, 0.686, -0.408, 0.899, 0.379, 0.517, 1.134, 0.129, 0.483, 1.032),
        (0.10012, 0.00102, -0.0115),
        0.04542,
        shape="box",
    ),
    "shadow_tripod_sphere": CaseSpec(
        "shadow",
        ("rh_ffdistal_pad", "rh_mfdistal_pad", "rh_thdistal_pad"),
        (
            -0.216, 0.434, 1.116, 0.751, -0.003, 0.67, 0.682, 1.141, -0.124, 0.077, 0.553,
            0.491, 0.29, -0.018, 0.837, 1.248, 1.023, 0.436, 0.539, -0.151, 0.354, 1.011,
        ),
        (0.02243, -0.04607, 0.10177),
        0.02374,
    ),
}  # fmt: skip
"""The cases by name."""
# The tripod with the ring fingertip added: pulled onto the sphere beside the middle fingertip,
# the ring finger presses into the middle one (the hand–hand relax case).
CASES["allegro_quadpod_sphere"] = replace(
    CASES["allegro_tripod_sphere"], keypoints=("ff_tip_pad", "mf_tip_pad", "rf_tip_pad", "th_tip_pad")
)


@dataclass
class Case:
    """A case made concrete for one hand.

    Attributes:
        name: case name.
        template: the template (contacts in link frames, required groups).
        object_id: id of the primitive (``"<case>_<gap>"``).
        pieces_normalised: convex pieces, normalised object frame.
        scale: metres per normalised unit.
        T_world_obj: (7,) object pose with the hand root at the identity (m, quat w,x,y,z).
    """

    name: str
    template: GraspTemplate
    object_id: str
    pieces_normalised: list[np.ndarray]
    scale: float
    T_world_obj: np.ndarray

    @property
    def pieces(self) -> list[np.ndarray]:
        """Convex pieces in metres, object frame."""
        return [p * self.scale for p in self.pieces_normalised]

    def candidate(self, index: int = 0) -> AlignmentCandidate:
        """The case as an alignment candidate (id ``"<case>:<index>"``)."""
        return AlignmentCandidate(
            id=f"{self.name}:{index}",
            hand=self.template.hand,
            object_id=self.object_id,
            object_scale=self.scale,
            template=self.template.name,
            grasp_type=self.template.grasp_type,
            T_hand_obj=self.T_world_obj,
        )


def _contacts(hand: Any, names: tuple[str, ...]) -> tuple[Contact, ...]:
    kp = {k.name: k for k in hand.description.keypoints}
    out = []
    for n in names:
        normal = np.asarray(kp[n].normal, dtype=np.float64)
        out.append(
            Contact(link=kp[n].link, point=kp[n].point, normal=normal / np.linalg.norm(normal), keypoint=n)
        )
    return tuple(out)


def _world_points(hand: Any, q: np.ndarray, contacts: tuple[Contact, ...]) -> np.ndarray:
    import mujoco

    m = hand.model
    d = mujoco.MjData(m)
    d.qpos[3] = 1.0
    for name, value in zip(hand.joint_names, q, strict=True):
        d.qpos[m.joint(name).qposadr[0]] = value
    mujoco.mj_kinematics(m, d)
    pts = []
    for c in contacts:
        b = m.body(c.link).id
        pts.append(d.xpos[b] + d.xmat[b].reshape(3, 3) @ c.point)
    return np.array(pts)


def _sphere_pieces() -> list[np.ndarray]:
    import trimesh

    verts = np.asarray(trimesh.creation.icosphere(subdivisions=3, radius=1.0).vertices)
    return [verts / math.sqrt(3.0)]  # AABB diagonal 2


def make_case(name: str, hand: Any, *, gap_m: float = 0.003) -> Case:
    """Build case ``name`` for ``hand`` (a ``LoadedHand`` of the case's hand).

    Args:
        name: a key of :data:`CASES`.
        hand: the loaded hand.
        gap_m: metres between the nearest contact point and the object surface (negative:
            the object reaches into the hand).
    """
    from dexonomy_core.so3 import matrix_to_quat

    spec = CASES[name]
    q = np.asarray(spec.q, dtype=np.float64)
    contacts = _contacts(hand, spec.keypoints)
    fingers = {f.name: tuple(f.links) for f in hand.description.fingers}
    template = GraspTemplate(
        hand=spec.hand,
        grasp_type="fingertip",
        name=name,
        joints=dict(zip(hand.joint_names, q.tolist(), strict=True)),
        contacts=contacts,
        required_groups=required_groups_from_contacts(contacts, fingers, hand.description.palm_links),
    )
    object_id = f"{name}_{gap_m * 1e3:+.1f}mm"
    if spec.shape == "sphere":
        radius = spec.radius - gap_m
        pieces = _sphere_pieces()
        return Case(
            name, template, object_id, pieces, radius * math.sqrt(3.0), np.r_[spec.centre, 1.0, 0.0, 0.0, 0.0]
        )
    # Box between the first two contacts: x along the line joining them, 2 cm thick.
    p = _world_points(hand, q, contacts)
    axis = p[1] - p[0]
    length = float(np.linalg.norm(axis)) - 2.0 * gap_m
    x = axis / np.linalg.norm(axis)
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    rot = np.column_stack([x, y, np.cross(x, y)])
    half = np.array([0.5 * length, 0.01, 0.01])
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
    scale = float(np.linalg.norm(half))
    pieces = [corners * half / scale]
    centre = 0.5 * (p[0] + p[1])
    return Case(name, template, object_id, pieces, scale, np.r_[centre, matrix_to_quat(rot)])
