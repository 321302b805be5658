"""Author the bundled grasp templates by shaping each hand around a virtual object.

Maintenance script (not imported by the package). For every template below it solves
keypoint IK (mink) to bring pads onto a virtual sphere or cylinder, places each contact at the
link's closest point to the virtual object's centre (its normal then faces the object exactly),
checks the result and writes ``taxonomy/templates/<hand>/<name>.yaml``.

    python tools/author_templates.py [--only allegro/fingertip_wide]
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

import numpy as np

from dexonomy_core.hand import load_hand
from dexonomy_core.records import Contact, GraspTemplate, required_groups_from_contacts
from dexonomy_core.templates import check_template, place_contact_on_pad, template_to_yaml
from dexonomy_core.templates.geometry import link_frames_root
from dexonomy_core.templates.ik import solve_keypoint_ik
from dexonomy_core.templates.starter import sphere_targets

ROOT = Path(__file__).resolve().parent.parent / "taxonomy" / "templates"


def _kp_root(hand, q, name):  # type: ignore[no-untyped-def]
    kp = {k.name: k for k in hand.description.keypoints}[name]
    R, p = link_frames_root(hand, q)[kp.link]
    return R @ np.asarray(kp.point) + p


def _mid(hand):  # type: ignore[no-untyped-def]
    m = hand.model
    return {j: float(np.mean(m.jnt_range[m.joint(j).id])) for j in hand.joint_names}


def sphere_template(
    hand_name: str,
    grasp_type: str,
    name: str,
    keypoints: list[str],
    centre,
    radius,
    notes="",
    spread=1.0,
    lateral=(0.0, 1.0, 0.0),
    thumb=None,
    opposition=0.0,
):  # type: ignore[no-untyped-def]
    """Pads on a sphere: each pad's IK target is its mid-range position projected on the sphere.
    ``spread`` > 1 pushes the targets apart along the ``lateral`` axis (root frame) first, so that
    neighbouring fingertips keep clear of each other.

    On a sphere larger than ~5 cm the projection leaves every pad on one cap (the thumb's
    normal ~80° from opposing the fingers'), which no low-friction contact set balances:
    ``opposition`` in [0, 1] blends the direction of the ``thumb`` keypoint's target from its
    projection towards the antipode of the other pads' mean direction."""
    hand = load_hand(hand_name)
    c = np.asarray(centre, float)
    q0 = _mid(hand)
    pads = {k: _kp_root(hand, q0, k) for k in keypoints}
    targets = sphere_targets(
        pads, c, radius, thumb=thumb, opposition=opposition, spread=spread, lateral=lateral
    )
    q, residual = solve_keypoint_ik(hand, targets, q0, iterations=400)
    towards = {k: c for k in keypoints}
    return _finish(hand, grasp_type, name, q, keypoints, towards, residual, notes)


def cylinder_template(
    hand_name,
    grasp_type,
    name,
    placements,
    axis_point,
    axis_dir,
    radius,
    palm_keypoint=None,
    q_init=None,
    notes="",
):  # type: ignore[no-untyped-def]
    """Links wrapped around a cylinder: ``placements`` maps keypoint -> angle (deg) around the
    axis, measured from the direction pointing from the axis to the palm."""
    hand = load_hand(hand_name)
    a0 = np.asarray(axis_point, float)
    u = np.asarray(axis_dir, float) / np.linalg.norm(axis_dir)
    to_palm = -np.asarray(hand.description.palm_normal, float)
    to_palm -= u * (to_palm @ u)
    to_palm /= np.linalg.norm(to_palm)
    side = np.cross(u, to_palm)
    q0 = dict(_mid(hand), **(q_init or {}))
    targets, towards = {}, {}
    for k, angle in placements.items():
        p = _kp_root(hand, q0, k)
        along = a0 + u * ((p - a0) @ u)
        th = np.radians(angle)
        targets[k] = along + radius * (np.cos(th) * to_palm + np.sin(th) * side)
        towards[k] = along
    q, residual = solve_keypoint_ik(hand, targets, q0, iterations=600)
    keypoints = list(placements)
    if palm_keypoint:
        keypoints.append(palm_keypoint)
        p = _kp_root(hand, q, palm_keypoint)
        towards[palm_keypoint] = a0 + u * ((p - a0) @ u)
    return _finish(hand, grasp_type, name, q, keypoints, towards, residual, notes)


def _finish(hand, grasp_type, name, q, keypoints, towards, residual, notes):  # type: ignore[no-untyped-def]
    kp = {k.name: k for k in hand.description.keypoints}
    contacts = []
    for k in keypoints:
        point, normal = place_contact_on_pad(hand, q, kp[k].link, np.asarray(towards[k]))
        contacts.append(Contact(link=kp[k].link, point=np.asarray(point), normal=np.asarray(normal)))
    fingers = {f.name: list(f.links) for f in hand.description.fingers}
    t = GraspTemplate(
        hand=hand.name,
        grasp_type=grasp_type,
        name=name,
        joints=q,
        contacts=tuple(contacts),
        required_groups=required_groups_from_contacts(contacts, fingers, list(hand.description.palm_links)),
    )
    print(f"{hand.name}/{name}: IK residual mm", {k: round(v * 1000, 1) for k, v in residual.items()})
    for r in check_template(hand, t):
        if not r.ok or r.check.startswith("taxonomy"):
            print(f"   {'ok ' if r.ok else 'BAD'} {r.check} {r.subject}: {r.detail}")
    return t, notes


ALLEGRO_TIPS = ["ff_tip_pad", "mf_tip_pad", "rf_tip_pad", "th_tip_pad"]
PALM_X = 0.0111
"""x of the Allegro palm surface (root frame; the palm faces +x, fingers point +z, index at +y)."""


def allegro_palm_sphere(name: str, radius: float) -> tuple[GraspTemplate, str]:
    """Allegro fingertip pads spread on a virtual sphere of ``radius`` that touches the palm, the
    thumb turned to oppose the fingers (round objects too large for the hand's other spans)."""
    return sphere_template(
        "allegro",
        "fingertip",
        name,
        ALLEGRO_TIPS,
        (PALM_X + radius, 0.0, 0.0),
        radius,
        f"four fingertip pads spread on a virtual sphere of radius {radius * 100:g} cm that touches the palm, "
        "thumb turned to oppose the fingers",
        thumb="th_tip_pad",
        opposition=0.5,
    )


def quality_sphere_template(
    hand_name: str,
    grasp_type: str,
    name: str,
    links: list[str],
    radius: float,
    notes: str,
    mu: tuple[float, float] = (0.2, 0.001),
    clearance: float = 0.001,
    tolerance: float = 0.002,
    spacing: float = 0.025,
    seed: int = 0,
) -> tuple[GraspTemplate, str]:
    """``links`` on a virtual sphere of ``radius``, placed where their grasp quality is best.

    For spheres the hand can only just span, shaping the pads by IK leaves them on one cap,
    which no low-friction contact set balances. This searches the joints (within their ranges)
    and the sphere's centre (root frame) for the smallest grasp-quality QP residual of the
    links' closest points at friction ``mu`` (the alignment filter's; torques divided by the
    sphere's half-diagonal, as that filter divides by the object scale), with every link of
    ``links`` touching the sphere (within ``tolerance``), no other link of the hand closer than
    ``radius - clearance`` to its centre, and contacts of different links at least ``spacing``
    apart (neighbouring fingertips keep clear of each other). Differential evolution, then
    Powell; deterministic for a ``seed``. Distances come from the links' exact collision
    geometry (:class:`dexonomy_core.hand.checks.LinkGeometry`), so any hand works.
    """
    from scipy.optimize import differential_evolution, minimize

    from dexonomy_core.hand.geometry import link_geometries
    from dexonomy_core.quality import grasp_quality

    hand = load_hand(hand_name)
    model = hand.model
    geoms = {k: g for k, g in link_geometries(model).items() if g.shapes}
    others = [k for k in geoms if k not in links]
    joints = list(hand.joint_names)
    bounds = [tuple(model.jnt_range[model.joint(j).id]) for j in joints]
    centre0 = np.asarray(hand.description.grasp_centre, float) + radius * np.asarray(
        hand.description.palm_normal, float
    )
    bounds += [(c - radius - 0.1, c + radius + 0.1) for c in centre0]
    torque_length = radius * np.sqrt(3.0)

    def contacts(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        q = dict(zip(joints, x[: len(joints)], strict=True))
        c = x[len(joints) :]
        frames = link_frames_root(hand, q)
        points, normals, penalty = [], [], 0.0
        for k in links:
            R, p = frames[k]
            local = R.T @ (c - p)
            d = float(geoms[k].sdf(local[None])[0])
            g = geoms[k].gradient(local[None])[0]
            penalty += max(0.0, abs(d - radius) - tolerance) ** 2
            points.append(R @ (local - d * g) + p)
            normals.append(R @ g)
        for k in others:
            R, p = frames[k]
            d = float(geoms[k].sdf((R.T @ (c - p))[None])[0])
            penalty += max(0.0, radius - clearance - d) ** 2
        pts = np.array(points)
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                penalty += max(0.0, spacing - float(np.linalg.norm(pts[i] - pts[j]))) ** 2
        return pts - c, np.array(normals), penalty

    def cost(x: np.ndarray) -> float:
        pts, normals, penalty = contacts(x)
        return grasp_quality(pts, normals, mu=mu, torque_length=torque_length).error + 1e3 * penalty

    best = differential_evolution(
        cost,
        bounds,
        seed=seed,
        maxiter=400,
        popsize=20,
        tol=1e-10,
        mutation=(0.5, 1.0),
        recombination=0.9,
        polish=False,
    )
    polished = minimize(
        cost, best.x, bounds=bounds, method="Powell", options={"maxiter": 20000, "xtol": 1e-6}
    )
    x = polished.x if polished.fun < best.fun else best.x
    pts, normals, penalty = contacts(x)
    error = grasp_quality(pts, normals, mu=mu, torque_length=torque_length).error
    print(
        f"{hand.name}/{name}: QP residual {error:.4g} at mu {mu}, constraint miss {np.sqrt(penalty) * 1000:.2f} mm"
    )
    q = {j: float(v) for j, v in zip(joints, x[: len(joints)], strict=True)}
    centre = x[len(joints) :]
    kp = {k.link: k.name for k in hand.description.keypoints if k.link in links and k.name.endswith("_pad")}
    keypoints = [kp[k] for k in links]
    return _finish(hand, grasp_type, name, q, keypoints, {k: centre for k in keypoints}, {}, notes)


SHADOW_TIPS = ["rh_ffdistal_pad", "rh_mfdistal_pad", "rh_rfdistal_pad", "rh_lfdistal_pad", "rh_thdistal_pad"]

TEMPLATES: dict[str, Callable[[], tuple[GraspTemplate, str]]] = {
    "allegro/fingertip_wide": lambda: sphere_template(
        "allegro",
        "fingertip",
        "fingertip_wide",
        ALLEGRO_TIPS,
        (0.10, 0.0, 0.01),
        0.045,
        "four fingertip pads on a virtual sphere of radius 4.5 cm",
    ),
    "allegro/fingertip_narrow": lambda: sphere_template(
        "allegro",
        "fingertip",
        "fingertip_narrow",
        ALLEGRO_TIPS,
        (0.095, 0.0, 0.02),
        0.03,
        "four fingertip pads on a virtual sphere of radius 3 cm",
    ),
    "allegro/fingertip_large": lambda: sphere_template(
        "allegro",
        "fingertip",
        "fingertip_large",
        ALLEGRO_TIPS,
        (0.105, 0.0, 0.005),
        0.055,
        "four fingertip pads on a virtual sphere of radius 5.5 cm (larger objects)",
    ),
    # Objects larger than the 5.5 cm sphere (measured: on YCB at half-diagonals >= 0.11 m the three
    # templates above left no alignment candidate, mostly by the low-friction quality filter).
    "allegro/fingertip_xl": lambda: sphere_template(
        "allegro",
        "fingertip",
        "fingertip_xl",
        ALLEGRO_TIPS,
        (0.105, 0.0, 0.0),
        0.065,
        "four fingertip pads on a virtual sphere of radius 6.5 cm, thumb turned to oppose the fingers",
        thumb="th_tip_pad",
        opposition=0.6,
    ),
    "allegro/fingertip_xxl": lambda: sphere_template(
        "allegro",
        "fingertip",
        "fingertip_xxl",
        ALLEGRO_TIPS,
        (0.11, 0.0, 0.0),
        0.08,
        "four fingertip pads on a virtual sphere of radius 8 cm, thumb turned to oppose the fingers",
        thumb="th_tip_pad",
        opposition=0.5,
    ),
    # Round objects at half-diagonals 0.17-0.20 m (spheres of 10-12 cm radius) had no alignment
    # candidate with the 8 cm template: its contacts cannot span them, and a cap grasp fails the
    # low-friction quality filter. These two open the hand to its reach, the sphere touching the palm.
    "allegro/fingertip_xxxl": lambda: allegro_palm_sphere("fingertip_xxxl", 0.105),
    "allegro/fingertip_xxxxl": lambda: allegro_palm_sphere("fingertip_xxxxl", 0.12),
    # Round objects of 11-12 cm radius (YCB fruit, balls and cans at half-diagonal 0.20 m) still had no
    # candidate: the pads of both templates above sit on one cap. The hand can hold such a sphere by
    # its fingertips alone, spread wide with the thumb well down the far side (searched, not shaped).
    "allegro/fingertip_span": lambda: quality_sphere_template(
        "allegro",
        "fingertip",
        "fingertip_span",
        ["ff_tip", "mf_tip", "rf_tip", "th_tip"],
        0.115,
        "four fingertips spread on a virtual sphere of radius 11.5 cm, placed by a search for the best "
        "grasp quality at the alignment's friction (tools/author_templates.py quality_sphere_template)",
    ),
    "shadow/fingertip_large": lambda: sphere_template(
        "shadow",
        "fingertip",
        "fingertip_large",
        SHADOW_TIPS,
        (0.0, -0.075, 0.11),
        0.045,
        "all five distal pads on a virtual sphere of radius 4.5 cm (the type-unaware fingertip grasp)",
    ),
    "shadow/6_prismatic_4_finger": lambda: sphere_template(
        "shadow",
        "6_prismatic_4_finger",
        "6_prismatic_4_finger",
        SHADOW_TIPS,
        (0.0, -0.075, 0.11),
        0.04,
        "four finger pads opposed by the thumb pad, around a virtual 4 cm-radius object",
    ),
    "shadow/1_large_diameter": lambda: cylinder_template(
        "shadow",
        "1_large_diameter",
        "1_large_diameter",
        {
            "rh_ffproximal_pad": 35,
            "rh_ffmiddle_pad": 95,
            "rh_ffdistal_pad": 150,
            "rh_mfproximal_pad": 35,
            "rh_mfmiddle_pad": 95,
            "rh_mfdistal_pad": 150,
            "rh_rfproximal_pad": 35,
            "rh_rfmiddle_pad": 95,
            "rh_rfdistal_pad": 150,
            "rh_lfproximal_pad": 35,
            "rh_lfmiddle_pad": 95,
            "rh_lfdistal_pad": 150,
            "rh_thmiddle_pad": -110,
            "rh_thdistal_pad": -150,
        },
        axis_point=(0.0, -0.052, 0.06),
        axis_dir=(1.0, 0.0, 0.0),
        radius=0.04,
        palm_keypoint="palm_centre",
        q_init={"rh_FFJ4": 0.0, "rh_MFJ4": 0.0, "rh_RFJ4": 0.0, "rh_LFJ4": 0.0, "rh_LFJ5": 0.0},
        notes="palm, every phalanx of the four fingers and the thumb wrapped round a virtual cylinder of radius 4 cm",
    ),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--only", default=None)
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args()
    for key, make in TEMPLATES.items():
        if args.only and key != args.only:
            continue
        template, notes = make()
        out = ROOT / f"{key}.yaml"
        if not args.dry_run:
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(
                "# Authored by tools/author_templates.py; review with `dexonomy templates check`.\n"
                + template_to_yaml(template, notes=notes)
            )
            print("wrote", out)


if __name__ == "__main__":
    main()
