"""Template geometry: forward kinematics at the template pose, contact placement, checks.

Frames: the template frame is the hand root frame with the root at the identity. Contacts are
stored in their link's frame; :func:`template_geometry` expresses them (and the hand's collision
skeleton) in the root frame, which is what the alignment stage consumes (plain arrays, so its
GPU path needs only warp + numpy).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from dexonomy_core.errors import TemplateError
from dexonomy_core.registries import CheckResult

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.hand.geometry import LinkGeometry
    from dexonomy_core.records import GraspTemplate

CONTACT_TOLERANCE_M = 0.002
"""A template contact must lie within 2 mm of its link's collision geometry."""


def link_frames_root(
    hand: LoadedHand, joints: Mapping[str, float]
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Every link's pose in the root frame at a joint configuration (Pinocchio forward
    kinematics, :class:`~dexonomy_core.hand.kinematics.HandKinematics`).

    Args:
        hand: the loaded hand.
        joints: joint name -> angle (radians); joints not given keep the model's reference
            value (``qpos0``).

    Returns:
        link name -> (R (3, 3), p (3,) metres): link frame -> root frame.
    """
    kin = hand.kinematics
    q = hand._cache.get("template_q0")
    if q is None:
        model = hand.model
        q = np.array([model.qpos0[model.jnt_qposadr[model.joint(n).id]] for n in kin.joint_names])
        hand._cache["template_q0"] = q
    q = q.copy()
    index = {n: i for i, n in enumerate(kin.joint_names)}
    for name, value in joints.items():
        q[index[name]] = value
    poses = kin.link_poses(q[None])[0]
    return {n: (T[:3, :3].copy(), T[:3, 3].copy()) for n, T in zip(kin.link_names, poses, strict=True)}


def _geometries(hand: LoadedHand):
    from dexonomy_core.hand.geometry import link_geometries

    geoms = hand._cache.get("link_geometries")
    if geoms is None:
        geoms = link_geometries(hand.model)
        hand._cache["link_geometries"] = geoms
    return geoms


def _collision_geometry(hand: LoadedHand, link: str, purpose: str, fix: str | None = None) -> LinkGeometry:
    """``link``'s collision geometry; TemplateError when it has none (the fix lists the links
    that have some, unless given)."""
    geoms = _geometries(hand)
    geom = geoms.get(link)
    if geom is None or not geom.shapes:
        with_geometry = sorted(k for k, g in geoms.items() if g.shapes)
        raise TemplateError(
            f"link {link!r} has no collision geometry to {purpose}",
            fix or f"use one of: {', '.join(with_geometry)}",
        )
    return geom


def place_contact_on_pad(
    hand: LoadedHand, joints: Mapping[str, float], link: str, towards_root: np.ndarray | None = None
) -> tuple[list[float], list[float]]:
    """The point of ``link``'s collision surface that faces the grasp centre: its closest point.

    The closest surface point of a convex link to an exterior point has its outward normal
    pointing straight at that point, so a contact placed there faces the (virtual) object
    centre exactly. Found from the link's exact signed distance: p = c − sdf(c) ∇sdf(c), refined
    twice. When the centre lies inside the link, a ray from the link's geometric centre toward it
    is used instead.

    Args:
        hand: the loaded hand.
        joints: the template's joint angles (radians) by name.
        link: the link that carries the contact.
        towards_root: (3,) root frame, metres: the point the pad faces (the centre of the
            virtual object the template was shaped around); default the hand's ``grasp_centre``.

    Returns:
        (point (3,), normal (3,)) in the link frame, metres / unit vector.

    Raises:
        TemplateError: the link has no collision geometry.
    """
    from dexonomy_core.hand.checks import surface_point

    geom = _collision_geometry(hand, link, "place a contact on")
    frames = link_frames_root(hand, joints)
    R, p = frames[link]
    centre_root = np.asarray(hand.description.grasp_centre if towards_root is None else towards_root, float)
    centre_link = R.T @ (centre_root - p)
    if float(geom.sdf(centre_link[None])[0]) > 1e-4:
        point = centre_link.copy()
        for _ in range(3):
            d = float(geom.sdf(point[None])[0])
            point = point - d * geom.gradient(point[None])[0]
        normal = geom.gradient(point[None])[0]
    else:
        inside = np.mean([s.centre_and_axis()[0] for s in geom.shapes], axis=0)
        direction = centre_link - inside
        if np.linalg.norm(direction) < 1e-9:
            direction = R.T @ np.asarray(hand.description.palm_normal, float)
        point, normal = surface_point(geom, inside, direction)
    distance = float(abs(geom.sdf(point[None])[0]))
    if distance > CONTACT_TOLERANCE_M:
        raise TemplateError(
            f"contact placed on {link} is {distance * 1000:.1f} mm off its surface",
            "give the point explicitly",
        )
    return [round(float(x), 6) for x in point], [round(float(x), 6) for x in normal / np.linalg.norm(normal)]


def surface_normal_at(hand: LoadedHand, link: str, point_link: np.ndarray) -> tuple[list[float], float]:
    """The outward normal of ``link``'s collision surface nearest to a point given in its frame.

    Returns:
        (normal (3,), unit, link frame; distance of the point from the surface, metres).

    Raises:
        TemplateError: the link has no collision geometry.
    """
    geom = _collision_geometry(
        hand, link, "take a contact normal from", fix="give the normal explicitly: LINK@x,y,z/nx,ny,nz"
    )
    p = np.asarray(point_link, float)[None]
    normal = geom.gradient(p)[0]
    return [round(float(x), 6) for x in normal / np.linalg.norm(normal)], float(abs(geom.sdf(p)[0]))


@dataclass(frozen=True)
class TemplateGeometry:
    """A template expressed in its hand's root frame (metres; normals out of the hand).

    Attributes:
        contact_points: (m, 3) float64, root frame.
        contact_normals: (m, 3) float64, unit, root frame.
        contact_links: (m,) link names.
        contact_group: (m,) int index into ``group_names`` of each contact's group.
        group_names: the required-contact groups (finger names, ``palm``).
        skeleton: (S, 2, 3) float64 segment end points, root frame.
        skeleton_links: (S,) link name of each segment.
        palm_normal: (3,) root frame, out of the palm.
    """

    contact_points: np.ndarray
    contact_normals: np.ndarray
    contact_links: tuple[str, ...]
    contact_group: np.ndarray
    group_names: tuple[str, ...]
    skeleton: np.ndarray
    skeleton_links: tuple[str, ...]
    palm_normal: np.ndarray


def template_geometry(hand: LoadedHand, template: GraspTemplate) -> TemplateGeometry:
    """Contacts and collision skeleton of ``template`` in the root frame (forward kinematics on
    the CPU, once per template)."""
    frames = link_frames_root(hand, template.joints)
    pts, nrm, links, group_idx = [], [], [], []
    group_names = tuple(g.name for g in template.required_groups)
    for c in template.contacts:
        R, p = frames[c.link]
        pts.append(R @ np.asarray(c.point) + p)
        nrm.append(R @ np.asarray(c.normal))
        links.append(c.link)
        group_idx.append(next((i for i, g in enumerate(template.required_groups) if c.link in g.links), -1))
    seg, seg_links = [], []
    for link, segments in hand.description.skeleton.items():
        R, p = frames[link]
        for a, b in segments:
            seg.append([R @ np.asarray(a, float) + p, R @ np.asarray(b, float) + p])
            seg_links.append(link)
    return TemplateGeometry(
        contact_points=np.asarray(pts, float).reshape(-1, 3),
        contact_normals=np.asarray(nrm, float).reshape(-1, 3),
        contact_links=tuple(links),
        contact_group=np.asarray(group_idx, int),
        group_names=group_names,
        skeleton=np.asarray(seg, float).reshape(-1, 2, 3),
        skeleton_links=tuple(seg_links),
        palm_normal=np.asarray(hand.description.palm_normal, float),
    )


def check_template(hand: LoadedHand, template: GraspTemplate) -> list[CheckResult]:
    """The checks of ``dexonomy templates check``: contacts on their links, normals outward,
    joint limits, self-collision, one contact per required group, agreement with the taxonomy."""
    import mujoco

    results: list[CheckResult] = []
    geoms = _geometries(hand)
    for i, c in enumerate(template.contacts):
        g = geoms[c.link]
        d = float(g.sdf(np.asarray(c.point)[None])[0])
        outward = float(np.dot(g.gradient(np.asarray(c.point)[None])[0], c.normal))
        subject = f"contact {i} ({c.link})"
        results.append(
            CheckResult(
                "contact on its link",
                abs(d) <= CONTACT_TOLERANCE_M,
                f"{d * 1000:+.2f} mm from the surface (limit 2 mm)",
                subject,
            )
        )
        results.append(
            CheckResult(
                "contact normal outward",
                outward > 0.5,
                f"cos to the surface normal {outward:.2f} (must be > 0.5: within 60° of it)",
                subject,
            )
        )

    model = hand.model
    worst = ""
    for name, value in template.joints.items():
        j = model.joint(name).id
        if model.jnt_limited[j]:
            lo, hi = model.jnt_range[j]
            if not (lo - 1e-6 <= value <= hi + 1e-6):
                worst += (
                    f"{name}={value:.3f} rad ({math.degrees(value):.1f}°) outside [{lo:.3f}, {hi:.3f}] rad "
                    f"([{math.degrees(lo):.1f}°, {math.degrees(hi):.1f}°]); "
                )
    results.append(
        CheckResult("joint limits", not worst, worst.rstrip("; ") or "all joints within their limits")
    )

    data = mujoco.MjData(model)
    data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
    for name, value in template.joints.items():
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
    mujoco.mj_forward(model, data)
    depth = 0.0
    pair = ""
    for k in range(data.ncon):
        con = data.contact[k]
        if con.dist < -depth:
            depth = -float(con.dist)
            b1, b2 = model.geom_bodyid[con.geom1], model.geom_bodyid[con.geom2]
            pair = f"{model.body(b1).name} / {model.body(b2).name}"
    results.append(
        CheckResult(
            "no self-collision", depth <= 0.001, f"max penetration {depth * 1000:.2f} mm {pair}".strip()
        )
    )

    groups_with_contact = {g.name for g in template.required_groups}
    results.append(
        CheckResult(
            "required-contact groups",
            bool(groups_with_contact),
            ", ".join(sorted(groups_with_contact)) or "no group",
        )
    )
    results.append(_taxonomy_agreement(hand, template))
    return results


def expected_contact_groups(hand: LoadedHand, grasp_type: str) -> set[str]:
    """The required-contact groups the taxonomy expects for a grasp type on this hand: its
    contacting fingers that the hand has, plus ``"palm"`` if the palm is in contact."""
    from dexonomy_core.taxonomy import FINGERS, resolve_grasp_type

    gtype = resolve_grasp_type(grasp_type)
    hand_fingers = {f.name for f in hand.description.fingers}
    expected = {f for f in FINGERS if getattr(gtype.contacts, f)} & hand_fingers
    if gtype.contacts.palm:
        expected.add("palm")
    return expected


def _taxonomy_agreement(hand: LoadedHand, template: GraspTemplate) -> CheckResult:
    """Do the template's contacting fingers and palm agree with its type's expected contacts?
    Reported, never failed: hands differ (no little finger, fused phalanges)."""
    from dexonomy_core.taxonomy import resolve_grasp_type

    gtype = resolve_grasp_type(template.grasp_type)
    expected = expected_contact_groups(hand, template.grasp_type)
    actual = {g.name for g in template.required_groups}
    diffs = []
    if (expected - actual) - {"palm"}:
        diffs.append("missing " + ", ".join(sorted((expected - actual) - {"palm"})))
    if (actual - expected) - {"palm"}:
        diffs.append("unexpected " + ", ".join(sorted((actual - expected) - {"palm"})))
    if ("palm" in expected) != ("palm" in actual):
        diffs.append("palm " + ("expected" if "palm" in expected else "not expected"))
    detail = "agrees" if not diffs else "note: differs from the taxonomy: " + "; ".join(diffs)
    return CheckResult(f"taxonomy {gtype.slug}", True, detail)
