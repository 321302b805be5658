"""Geometric checks of a hand description against the real collision geometry.

Each link's collision geometry is the hand's one geometry model
(:mod:`dexonomy_core.hand.geometry`): a union of convex shapes in the link frame with an exact
signed distance.

The checks (each returns :class:`~dexonomy_core.registries.CheckResult` rows):

- :func:`check_skeleton_inside`: every skeleton segment inside or within ``tol`` of its link;
- :func:`check_skeleton_coverage`: every finger link and palm link with geometry has segments;
- :func:`check_keypoints`: every keypoint within ``tol`` of its link's surface, normal outward;
- :func:`check_simulation`: the model steps ``n`` MuJoCo steps without warnings.

The ``suggest_*`` helpers derive a skeleton, keypoints, palm normal and grasp centre from the
same geometry; they produced the numbers in the bundled ``hands/*/hand.yaml``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.hand.geometry import LinkGeometry, link_geometries
from dexonomy_core.registries import CheckResult

if TYPE_CHECKING:
    from dexonomy_core.hand.loader import LoadedHand
    from dexonomy_core.hand.schema import HandDescription

TOL_M = 0.002  # 2 mm, the tolerance of ``hands check``
MAX_NORMAL_ANGLE_DEG = 60.0


# ------------------------------------------------------------------------------------ checks


def _segment_points(seg: Sequence[Sequence[float]], n: int = 21) -> np.ndarray:
    a, b = np.asarray(seg[0], float), np.asarray(seg[1], float)
    t = np.linspace(0.0, 1.0, n)[:, None]
    result: np.ndarray = a + t * (b - a)
    return result


def check_skeleton_inside(
    desc: HandDescription, geoms: dict[str, LinkGeometry], tol: float = TOL_M
) -> list[CheckResult]:
    """Every skeleton segment lies inside its link's collision geometry or within ``tol``.

    One row per link; ``detail`` gives the worst point's distance outside (mm, 21 samples per
    segment).
    """
    rows = []
    for link, segments in desc.skeleton.items():
        geom = geoms.get(link)
        if geom is None or not geom.shapes:
            rows.append(CheckResult("skeleton inside links", False, "link has no collision geometry", link))
            continue
        worst = max(float(geom.sdf(_segment_points(s)).max()) for s in segments)
        ok = worst <= tol
        where = "outside" if worst > 0 else "inside"
        rows.append(
            CheckResult(
                "skeleton inside links",
                ok,
                f"{len(segments)} segment(s), worst point {abs(worst) * 1e3:.1f} mm {where} (limit {tol * 1e3:.0f} mm outside)",
                link,
            )
        )
    return rows


def check_skeleton_coverage(desc: HandDescription, geoms: dict[str, LinkGeometry]) -> list[CheckResult]:
    """Every finger link and palm link that has collision geometry has skeleton segments."""
    missing = []
    for link in dict.fromkeys(desc.finger_links() + desc.palm_links):
        geom = geoms.get(link)
        if geom is not None and geom.shapes and link not in desc.skeleton:
            missing.append(link)
    palm_covered = any(link in desc.skeleton for link in desc.palm_links)
    ok = not missing and palm_covered
    if missing:
        detail = f"no segments for {', '.join(missing)}"
    elif not palm_covered:
        detail = "no palm link has segments"
    else:
        detail = f"{sum(len(s) for s in desc.skeleton.values())} segments on {len(desc.skeleton)} links"
    return [CheckResult("skeleton covers fingers and palm", ok, detail)]


def check_keypoints(
    desc: HandDescription,
    geoms: dict[str, LinkGeometry],
    tol: float = TOL_M,
    max_angle_deg: float = MAX_NORMAL_ANGLE_DEG,
) -> list[CheckResult]:
    """Each keypoint lies within ``tol`` of its link's surface with an outward normal.

    Outward: the angle between the keypoint normal and the surface's outward direction (the SDF
    gradient at the point) is below ``max_angle_deg``.
    """
    rows = []
    if not desc.keypoints:
        return [CheckResult("keypoints on surface", False, "the description has no keypoints")]
    for kp in desc.keypoints:
        geom = geoms.get(kp.link)
        if geom is None or not geom.shapes:
            rows.append(
                CheckResult(
                    "keypoints on surface", False, f"link {kp.link} has no collision geometry", kp.name
                )
            )
            continue
        p = np.asarray(kp.point, float)[None]
        d = float(geom.sdf(p)[0])
        grad = geom.gradient(p)[0]
        cos = float(np.clip(np.dot(grad, np.asarray(kp.normal, float)), -1, 1))
        angle = float(np.degrees(np.arccos(cos)))
        ok = abs(d) <= tol and angle < max_angle_deg
        rows.append(
            CheckResult(
                "keypoints on surface",
                ok,
                f"{d * 1e3:+.1f} mm from surface (limit ±{tol * 1e3:.0f}), normal {angle:.0f}° from outward"
                f" (limit {max_angle_deg:.0f}°)",
                kp.name,
            )
        )
    return rows


def check_simulation(hand: LoadedHand, steps: int = 1000) -> list[CheckResult]:
    """Step the model ``steps`` times with the actuators at the middle of their ranges.

    Passes when MuJoCo raised no warning (``data.warning``) and the state stays finite.
    """
    import mujoco

    m = hand.model
    d = mujoco.MjData(m)
    mujoco.mj_resetData(m, d)
    if m.nu:
        lo, hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
        d.ctrl[:] = np.where(m.actuator_ctrllimited.astype(bool), 0.5 * (lo + hi), 0.0)
    for _ in range(steps):
        mujoco.mj_step(m, d)
    warnings = {
        mujoco.mjtWarning(i).name: int(d.warning[i].number)
        for i in range(len(d.warning))
        if d.warning[i].number
    }
    finite = bool(np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all())
    ok = not warnings and finite
    detail = f"{steps} steps, dt {m.opt.timestep * 1e3:g} ms, " + (
        "no warnings" if not warnings else "warnings: " + ", ".join(f"{k}×{v}" for k, v in warnings.items())
    )
    if not finite:
        detail += ", state not finite"
    return [CheckResult("steps without warnings", ok, detail)]


def geometric_checks(hand: LoadedHand) -> list[CheckResult]:
    """All geometric checks of ``hands check`` (skeleton, coverage, keypoints)."""
    geoms = link_geometries(hand.model)
    desc = hand.description
    return (
        check_skeleton_coverage(desc, geoms)
        + check_skeleton_inside(desc, geoms)
        + check_keypoints(desc, geoms)
    )


# ------------------------------------------------------------------------------- authoring


def _march(fn: Any, start: np.ndarray, direction: np.ndarray, level: float, t_max: float = 0.3) -> float:
    """Largest t in [0, t_max] along start + t*direction where fn crosses ``level`` from below."""
    lo, hi = 0.0, 1e-3
    while hi < t_max and float(fn(start + hi * direction)[0]) < level:
        lo, hi = hi, hi * 1.5
    hi = min(hi, t_max)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if float(fn(start + mid * direction)[0]) < level:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def suggest_segments(geom: LinkGeometry, tip: bool = False, tip_keep: float = 0.5) -> list[list[list[float]]]:
    """Skeleton segments for a link: each shape's long axis, inset to half its inradius.

    Args:
        geom: the link's collision geometry.
        tip: shorten the segment's distal end (the end farther from the link origin), keeping
            ``tip_keep`` of its length, so fingertip penetration is left to refinement.
        tip_keep: fraction of the fitted length kept at a fingertip.

    Returns:
        ``[[p0, p1], ...]`` metres, link frame, rounded to 0.1 mm.
    """
    segs = []
    for shape in geom.shapes:
        c, u = shape.centre_and_axis()
        depth = -float(shape.sdf(c[None])[0])
        if depth <= 0:
            continue
        level = -0.5 * depth
        t_pos = _march(shape.sdf, c[None], u, level)
        t_neg = _march(shape.sdf, c[None], -u, level)
        a, b = c - t_neg * u, c + t_pos * u
        if tip:
            if np.linalg.norm(a) > np.linalg.norm(b):
                a, b = b, a
            b = a + tip_keep * (b - a)
        segs.append([np.round(a, 4).tolist(), np.round(b, 4).tolist()])
    return segs


def surface_point(
    geom: LinkGeometry, inside: np.ndarray, direction: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Where a ray from an interior point leaves the link, and the outward normal there."""
    u = direction / np.linalg.norm(direction)
    t = _march(geom.sdf, inside[None], u, 0.0)
    p = inside + t * u
    return p, geom.gradient(p[None])[0]


def _rest_poses(model: Any, qpos: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    import mujoco

    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return {
        model.body(i).name: (data.xpos[i].copy(), data.xmat[i].reshape(3, 3).copy())
        for i in range(model.nbody)
    }


def _shapes_centre(geom: LinkGeometry) -> np.ndarray:
    if not geom.shapes:
        return np.zeros(3)
    weights = np.array([s.volume() for s in geom.shapes]) + 1e-12
    centres = np.array([s.centre_and_axis()[0] for s in geom.shapes])
    result: np.ndarray = (centres * weights[:, None]).sum(0) / weights.sum()
    return result


def _deepest_on_line(geom: LinkGeometry, centre: np.ndarray, direction: np.ndarray) -> np.ndarray:
    ts = np.linspace(-0.05, 0.05, 201)
    values = geom.sdf(centre + ts[:, None] * direction)
    result: np.ndarray = centre + ts[int(np.argmin(values))] * direction
    return result


def _r(v: np.ndarray, nd: int = 4) -> list[float]:
    return [float(x) + 0.0 for x in np.round(np.asarray(v, float), nd)]


def suggest_geometry(hand: LoadedHand, standoff: float = 0.03) -> dict[str, Any]:
    """Derive palm_normal, grasp_centre, keypoints and skeleton from the collision geometry.

    Works on a description that has only its model, root, fingers and palm links (onboarding a
    new hand): the returned dict holds YAML-ready values for the remaining fields.

    Method, at the model's rest configuration (``qpos0``, root at the identity):

    - palm normal: the outward surface normal of the palm where the line through the palm's
      centre along the fingers' flexion direction leaves it (flexion direction = mean fingertip
      displacement when the non-thumb fingers go to mid-range, minus its along-finger part);
    - grasp centre: ``standoff`` metres in front of that palm surface point;
    - skeleton: :func:`suggest_segments` per link (fingertip links shortened);
    - keypoints: per finger link, a pad point where a ray from inside the link toward the palm
      side (for the thumb: toward the grasp centre) leaves it, with the surface normal; on tip
      links also a tip point (ray at 45° between the finger axis and the pad direction); on the
      palm, the centre and points 2–2.5 cm distal, proximal, radial and ulnar of it.

    Returns:
        ``{"palm_normal", "grasp_centre", "keypoints", "skeleton"}`` (root / link frames, metres).
    """
    model, desc = hand.model, hand.description
    geoms = link_geometries(model)
    rest = _rest_poses(model, model.qpos0)
    fingers = [f for f in desc.fingers if f.name != "thumb"] or list(desc.fingers)
    thumbs = [f for f in desc.fingers if f.name == "thumb"]

    def tip_world(poses: dict[str, tuple[np.ndarray, np.ndarray]], link: str) -> np.ndarray:
        p, rot = poses[link]
        result: np.ndarray = p + rot @ _shapes_centre(geoms[link])
        return result

    disp, along = [], []
    for finger in fingers:
        q = model.qpos0.copy()
        for link in finger.links:
            bid = model.body(link).id
            for j in range(model.njnt):
                if model.jnt_bodyid[j] == bid and model.jnt_type[j] in (2, 3):  # slide, hinge
                    lo, hi = model.jnt_range[j]
                    q[model.jnt_qposadr[j]] = 0.5 * (lo + hi) if model.jnt_limited[j] else 0.5
        flexed = _rest_poses(model, q)
        disp.append(tip_world(flexed, finger.tip_link) - tip_world(rest, finger.tip_link))
        along.append(tip_world(rest, finger.tip_link) - rest[finger.links[-1]][0])
    finger_dir = np.mean(along, axis=0)
    finger_dir /= np.linalg.norm(finger_dir)
    flex = np.mean(disp, axis=0)
    flex -= finger_dir * (flex @ finger_dir)
    flex /= np.linalg.norm(flex)

    palm = geoms[desc.palm_links[0]]
    p_palm, r_palm = rest[desc.palm_links[0]]
    centre_link = _shapes_centre(palm)
    flex_link = r_palm.T @ flex
    start = _deepest_on_line(palm, centre_link, flex_link)
    _, normal_link = surface_point(palm, start, flex_link)
    start = _deepest_on_line(palm, centre_link, normal_link)
    surf_link, normal_link = surface_point(palm, start, normal_link)
    normal = r_palm @ normal_link
    grasp_centre = p_palm + r_palm @ surf_link + standoff * normal

    keypoints: list[dict[str, Any]] = []
    skeleton: dict[str, list[list[list[float]]]] = {}
    tips = {f.tip_link for f in desc.fingers}
    lateral = np.cross(normal, finger_dir)
    if thumbs:
        lateral *= np.sign(lateral @ (rest[thumbs[0].links[-1]][0] - (p_palm + r_palm @ start))) or 1.0
    for link in desc.palm_links:
        geom = geoms[link]
        if not geom.shapes:
            continue
        skeleton[link] = suggest_segments(geom)
        p_link, r_link = rest[link]
        start_world = p_palm + r_palm @ start
        for tag, offset in (
            ("centre", 0.0 * finger_dir),
            ("distal", 0.025 * finger_dir),
            ("proximal", -0.025 * finger_dir),
            ("radial", 0.02 * lateral),
            ("ulnar", -0.02 * lateral),
        ):
            inside = r_link.T @ (start_world + offset - p_link)
            if geom.sdf(inside[None])[0] >= 0:
                continue
            point, n_out = surface_point(geom, inside, r_link.T @ normal)
            prefix = "palm" if len(desc.palm_links) == 1 else link
            keypoints.append(
                {"name": f"{prefix}_{tag}", "link": link, "point": _r(point), "normal": _r(n_out)}
            )
    for finger in desc.fingers:
        for link in finger.links:
            geom = geoms[link]
            if not geom.shapes or link in skeleton:
                continue
            is_tip = link in tips
            segs = suggest_segments(geom, tip=is_tip)
            if segs:
                skeleton[link] = segs
            full = suggest_segments(geom)
            if not full:
                continue
            a, b = np.asarray(full[0][0]), np.asarray(full[0][1])
            if np.linalg.norm(a) > np.linalg.norm(b):
                a, b = b, a
            axis = b - a
            axis = axis / (np.linalg.norm(axis) or 1.0)
            inside = a + (0.6 if is_tip else 0.5) * (b - a)
            p_link, r_link = rest[link]
            target = (
                r_link.T @ (grasp_centre - p_link) - inside if finger.name == "thumb" else r_link.T @ normal
            )
            target = target - axis * (target @ axis)
            if np.linalg.norm(target) < 1e-9:
                continue
            target /= np.linalg.norm(target)
            point, n_out = surface_point(geom, inside, target)
            keypoints.append({"name": f"{link}_pad", "link": link, "point": _r(point), "normal": _r(n_out)})
            if is_tip:
                direction = axis + target
                point, n_out = surface_point(geom, a + 0.5 * (b - a), direction / np.linalg.norm(direction))
                keypoints.append(
                    {"name": f"{link}_tip", "link": link, "point": _r(point), "normal": _r(n_out)}
                )
    return {
        "palm_normal": _r(normal),
        "grasp_centre": _r(grasp_centre),
        "keypoints": keypoints,
        "skeleton": skeleton,
    }
