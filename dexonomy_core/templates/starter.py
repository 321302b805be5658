"""A starter fingertip template for a hand that has none: every fingertip pad on one virtual
sphere in front of the palm, the thumb turned to oppose the fingers.

It lets a newly onboarded hand run ``dexonomy synth --type fingertip`` at once (``dexonomy
add-hand`` writes it); template evolution then grows the library from the grasps it validates.
The bundled sphere templates (``tools/author_templates.py``) are shaped the same way.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from dexonomy_core.errors import TemplateError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import GraspTemplate


def tip_pad_keypoints(hand: LoadedHand) -> dict[str, str]:
    """Finger name -> the keypoint of its tip link's pad (``<tip_link>_pad``, else the tip
    link's first keypoint)."""
    by_link: dict[str, list[str]] = {}
    for k in hand.description.keypoints:
        by_link.setdefault(k.link, []).append(k.name)
    out = {}
    for finger in hand.description.fingers:
        names = by_link.get(finger.tip_link, [])
        pad = f"{finger.tip_link}_pad"
        if pad in names or names:
            out[finger.name] = pad if pad in names else names[0]
    return out


def sphere_targets(
    pads: dict[str, np.ndarray],
    centre: np.ndarray,
    radius: float,
    *,
    thumb: str | None = None,
    opposition: float = 0.0,
    spread: float = 1.0,
    lateral: Sequence[float] | np.ndarray = (0.0, 1.0, 0.0),
) -> dict[str, np.ndarray]:
    """IK targets (root frame) that put pads on a sphere: each pad's position projected on it.

    Args:
        pads: keypoint name -> its current position (root frame, metres).
        centre: (3,) sphere centre; ``radius`` metres.
        thumb: the thumb's keypoint; with ``opposition`` in [0, 1] its direction is blended
            towards the antipode of the other pads' mean direction (on a large sphere the plain
            projection leaves every pad on one cap, which no low-friction contact set holds).
        spread: > 1 pushes the pads apart along ``lateral`` (root frame) before projecting, so
            that neighbouring fingertips keep clear of each other.
    """
    axis = np.asarray(lateral, float) / np.linalg.norm(lateral)
    unit = {}
    for k, p in pads.items():
        p = p + (spread - 1.0) * float((p - centre) @ axis) * axis
        unit[k] = (p - centre) / np.linalg.norm(p - centre)
    if thumb is not None and opposition > 0 and len(unit) > 1:
        fingers = sum(u for k, u in unit.items() if k != thumb)
        fingers = fingers / np.linalg.norm(fingers)
        blended = (1.0 - opposition) * unit[thumb] - opposition * fingers
        unit[thumb] = blended / np.linalg.norm(blended)
    return {k: centre + radius * u for k, u in unit.items()}


STARTER_SIZES = {"fingertip_small": 0.8, "fingertip": 1.1, "fingertip_large": 1.4}
"""Starter template names and their sphere sizes (times the hand's mid-range pad distance)."""


def starter_fingertip_templates(hand: LoadedHand) -> tuple[list[GraspTemplate], list[str]]:
    """The starter templates of :data:`STARTER_SIZES` that pass their checks, and why the
    others were not made."""
    made, skipped = [], []
    for name, size in STARTER_SIZES.items():
        try:
            made.append(starter_fingertip_template(hand, size=size, name=name))
        except TemplateError as exc:
            skipped.append(f"{name}: {exc.what}")
    return made, skipped


def starter_fingertip_template(
    hand: LoadedHand,
    *,
    radius: float | None = None,
    size: float = 1.0,
    opposition: float | None = None,
    name: str = "fingertip",
) -> GraspTemplate:
    """Every fingertip pad on a virtual sphere in front of the palm; checked.

    The sphere sits on the grasp centre's side of the palm, its radius (default) ``size`` times
    the mean distance from the grasp centre to the pads at the joints' mid-range. The thumb's
    opposition (default: 0.5, 0.7 and 0.9 tried), the IK start and the fingertips' spread are
    varied; of the shapings that pass :func:`~dexonomy_core.templates.check_template` and hold
    the sphere (grasp-quality error below :data:`HOLD_LIMIT` at mu 0.6), the one that holds it
    best at mu 0.2 is returned.

    Raises:
        TemplateError: the hand has no thumb or fewer than two fingertip keypoints, or no
            shaping passes its checks and holds the sphere (the last reason is given).
    """
    from dexonomy_core.records import Contact
    from dexonomy_core.templates.authoring import build_template
    from dexonomy_core.templates.geometry import check_template, link_frames_root, place_contact_on_pad
    from dexonomy_core.templates.ik import solve_keypoint_ik

    pads = tip_pad_keypoints(hand)
    if "thumb" not in pads or len(pads) < 2:
        raise TemplateError(
            f"hand {hand.name} has no thumb pad keypoint and another fingertip's",
            "name the opposing finger 'thumb' in hand.yaml and give its tip link a pad keypoint",
        )
    model = hand.model
    mid = {j: float(np.mean(model.jnt_range[model.joint(j).id])) for j in hand.joint_names}
    frames = link_frames_root(hand, mid)
    kp = {k.name: k for k in hand.description.keypoints}
    at_mid = {}
    for key in pads.values():
        R, p = frames[kp[key].link]
        at_mid[key] = R @ np.asarray(kp[key].point) + p
    normal = np.asarray(hand.description.palm_normal, float)
    centre0 = np.asarray(hand.description.grasp_centre, float)
    r = (
        radius
        if radius is not None
        else size * float(np.mean([np.linalg.norm(p - centre0) for p in at_mid.values()]))
    )
    centre = centre0 + normal * 0.5 * r  # in front of the palm, clear of it
    others = np.array([p for k, p in at_mid.items() if k != pads["thumb"]])
    lateral = (
        np.linalg.svd(others - others.mean(axis=0))[2][0] if len(others) > 1 else np.array([0.0, 1.0, 0.0])
    )
    lo, hi = model.jnt_range[[model.joint(j).id for j in hand.joint_names]].T
    rest = np.clip([model.qpos0[model.jnt_qposadr[model.joint(j).id]] for j in hand.joint_names], lo, hi)
    nearer_rest = {j: 0.5 * (float(q) + mid[j]) for j, q in zip(hand.joint_names, rest, strict=True)}
    oppositions = (opposition,) if opposition is not None else (0.5, 0.7, 0.9)
    best: tuple[float, GraspTemplate] | None = None
    failure = "no shaping passed"
    # neighbouring fingertips may collide: start nearer the model's rest pose, spread them apart;
    # of the templates that pass their checks and hold a virtual sphere (mu 0.6), keep the one
    # that holds it best at low friction (mu 0.2, the alignment's quality filter)
    for start in (mid, nearer_rest):
        for spread in (1.0, 1.3, 1.6):
            for opp in oppositions:
                targets = sphere_targets(
                    at_mid,
                    centre,
                    r * 0.9,
                    thumb=pads["thumb"],
                    opposition=opp,
                    spread=spread,
                    lateral=lateral,
                )
                joints, _residual = solve_keypoint_ik(hand, targets, start, iterations=400)
                contacts = []
                for key in pads.values():
                    point, n = place_contact_on_pad(hand, joints, kp[key].link, centre)
                    contacts.append(Contact(link=kp[key].link, point=np.asarray(point), normal=np.asarray(n)))
                template = build_template(hand, "fingertip", name, joints, contacts)
                bad = [c for c in check_template(hand, template) if not c.ok]
                if bad:
                    failure = f"fails {bad[0].check} {bad[0].subject}: {bad[0].detail}"
                    continue
                holds, low = _holding_errors(template, hand, centre, r)
                if holds >= HOLD_LIMIT:
                    failure = f"cannot hold a virtual sphere (e = {holds:.3g} at mu 0.6)"
                    continue
                if best is None or low < best[0]:
                    best = (low, template)
    if best is None:
        raise TemplateError(
            f"the starter fingertip template {name} of {hand.name} {failure}",
            "author one with `dexonomy templates new` instead",
        )
    return best[1]


HOLD_LIMIT = 1e-3
"""Largest grasp-quality error at mu 0.6 of a starter template's contacts on its virtual sphere."""


def _holding_errors(
    template: GraspTemplate, hand: LoadedHand, centre: np.ndarray, radius: float
) -> tuple[float, float]:
    """Grasp-quality errors of the template's contacts around the sphere centre at mu 0.6 and
    at mu 0.2 (torque length: the radius)."""
    from dexonomy_core.quality import grasp_quality
    from dexonomy_core.templates import template_geometry

    geo = template_geometry(hand, template)
    errors = [
        float(
            grasp_quality(geo.contact_points, geo.contact_normals, centre, mu=mu, torque_length=radius).error
        )
        for mu in ((0.6, 0.02), (0.2, 0.001))
    ]
    return errors[0], errors[1]
