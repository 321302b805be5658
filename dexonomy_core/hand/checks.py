"""Geometric checks of a hand description against the real collision geometry.

Each link's collision geometry (MuJoCo geoms with a non-zero ``contype`` or ``conaffinity``) is
treated as a union of convex shapes in the link frame, with an exact signed distance function
(metres; negative inside): analytic for spheres, capsules, cylinders and boxes, the convex hull
of the vertices for meshes (what MuJoCo collides), a scaled sphere for ellipsoids (approximate).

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
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.registries import CheckResult
from dexonomy_core.so3 import quat_to_matrix

if TYPE_CHECKING:
    from dexonomy_core.hand.loader import LoadedHand
    from dexonomy_core.hand.schema import HandDescription

TOL_M = 0.002  # 2 mm, the tolerance of ``hands check``
MAX_NORMAL_ANGLE_DEG = 60.0


# ------------------------------------------------------------------------------ signed distance


def _closest_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Distances (K, T) from points p (K,3) to triangles (T,3) each (Ericson's region tests)."""
    p = p[:, None, :]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp = p - b
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    cp = p - c
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
        q = a + ab * v[..., None] + ac * w[..., None]  # interior
        # Edge regions.
        t_ab = np.clip(d1 / np.where(d1 - d3 != 0, d1 - d3, 1), 0, 1)
        t_ac = np.clip(d2 / np.where(d2 - d6 != 0, d2 - d6, 1), 0, 1)
        t_bc = np.clip((d4 - d3) / np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) + (d5 - d6), 1), 0, 1)
    q = np.where(((vc <= 0) & (d1 >= 0) & (d3 <= 0))[..., None], a + ab * t_ab[..., None], q)
    q = np.where(((vb <= 0) & (d2 >= 0) & (d6 <= 0))[..., None], a + ac * t_ac[..., None], q)
    q = np.where(((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0))[..., None], b + (c - b) * t_bc[..., None], q)
    q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], np.broadcast_to(a, q.shape), q)
    q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], np.broadcast_to(b, q.shape), q)
    q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], np.broadcast_to(c, q.shape), q)
    dist: np.ndarray = np.linalg.norm(p - q, axis=-1)
    return dist


@dataclass
class ConvexShape:
    """One collision geom: its type, size and pose in the link frame.

    Attributes:
        name: geom name (or ``geom<id>``).
        kind: ``sphere`` | ``capsule`` | ``cylinder`` | ``box`` | ``ellipsoid`` | ``mesh``.
        size: MuJoCo geom size (3,).
        rot: (3, 3) rotation geom -> link.
        pos: (3,) geom origin in the link frame, metres.
        hull_eq: for meshes, (F, 4) outward hull planes ``n . x + d`` in the geom frame.
        hull_tri: for meshes, (F, 3, 3) hull triangles in the geom frame.
    """

    name: str
    kind: str
    size: np.ndarray
    rot: np.ndarray
    pos: np.ndarray
    hull_eq: np.ndarray | None = None
    hull_tri: np.ndarray | None = None
    hull_volume: float = 0.0

    def to_local(self, p_link: np.ndarray) -> np.ndarray:
        return (np.asarray(p_link, float) - self.pos) @ self.rot

    def sdf(self, p_link: np.ndarray) -> np.ndarray:
        """Signed distance (K,) metres of points (K, 3) given in the link frame."""
        p = self.to_local(np.atleast_2d(p_link))
        s = self.size
        if self.kind == "sphere":
            out = np.linalg.norm(p, axis=1) - s[0]
        elif self.kind == "capsule":
            z = np.clip(p[:, 2], -s[1], s[1])
            out = np.linalg.norm(p - np.stack([0 * z, 0 * z, z], 1), axis=1) - s[0]
        elif self.kind == "cylinder":
            d = np.stack([np.linalg.norm(p[:, :2], axis=1) - s[0], np.abs(p[:, 2]) - s[1]], 1)
            out = np.minimum(d.max(1), 0) + np.linalg.norm(np.maximum(d, 0), axis=1)
        elif self.kind == "box":
            q = np.abs(p) - s
            out = np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(1), 0)
        elif self.kind == "ellipsoid":
            out = (np.linalg.norm(p / s, axis=1) - 1.0) * s.min()
        elif self.kind == "mesh":
            assert self.hull_eq is not None and self.hull_tri is not None
            plane = p @ self.hull_eq[:, :3].T + self.hull_eq[:, 3]
            inside = plane.max(1)
            out = inside.copy()
            outside = inside > 0
            if outside.any():
                tri = self.hull_tri
                dist = _closest_on_triangles(p[outside], tri[:, 0], tri[:, 1], tri[:, 2])
                out[outside] = dist.min(1)
        else:  # plane, hfield, sdf plugins: not part of a hand's convex geometry
            out = np.full(len(p), np.inf)
        return np.asarray(out, dtype=float)

    def volume(self) -> float:
        """Volume, m^3 (the hull's for meshes)."""
        s = self.size
        if self.kind == "sphere":
            return float(4 / 3 * np.pi * s[0] ** 3)
        if self.kind == "capsule":
            return float(np.pi * s[0] ** 2 * 2 * s[1] + 4 / 3 * np.pi * s[0] ** 3)
        if self.kind == "cylinder":
            return float(np.pi * s[0] ** 2 * 2 * s[1])
        if self.kind == "box":
            return float(8 * s[0] * s[1] * s[2])
        if self.kind == "ellipsoid":
            return float(4 / 3 * np.pi * s[0] * s[1] * s[2])
        return self.hull_volume

    def centre_and_axis(self) -> tuple[np.ndarray, np.ndarray]:
        """A central point and the long axis, both in the link frame."""
        if self.kind in ("capsule", "cylinder", "sphere"):
            axis_local = np.array([0.0, 0.0, 1.0])
            centre_local = np.zeros(3)
        elif self.kind in ("box", "ellipsoid"):
            axis_local = np.eye(3)[int(np.argmax(self.size))]
            centre_local = np.zeros(3)
        else:
            assert self.hull_tri is not None
            verts = self.hull_tri.reshape(-1, 3)
            centre_local = verts.mean(0)
            _, _, vt = np.linalg.svd(verts - centre_local, full_matrices=False)
            axis_local = vt[0]
        return self.pos + self.rot @ centre_local, self.rot @ axis_local


_KINDS = {2: "sphere", 3: "capsule", 4: "ellipsoid", 5: "cylinder", 6: "box", 7: "mesh"}


@dataclass
class LinkGeometry:
    """The collision geometry of one link: a union of convex shapes, link frame."""

    link: str
    shapes: list[ConvexShape]

    def sdf(self, p_link: np.ndarray) -> np.ndarray:
        """Signed distance (K,) metres to the union; +inf for a link without geometry."""
        p = np.atleast_2d(np.asarray(p_link, float))
        if not self.shapes:
            return np.full(len(p), np.inf)
        return np.min([s.sdf(p) for s in self.shapes], axis=0)

    def gradient(self, p_link: np.ndarray, eps: float = 1e-5) -> np.ndarray:
        """Unit outward direction (K, 3) of the SDF at points (K, 3) (central differences)."""
        p = np.atleast_2d(np.asarray(p_link, float))
        g = np.stack([(self.sdf(p + eps * e) - self.sdf(p - eps * e)) / (2 * eps) for e in np.eye(3)], 1)
        n = np.linalg.norm(g, axis=1, keepdims=True)
        result: np.ndarray = g / np.where(n > 0, n, 1)
        return result


def link_geometries(model: Any) -> dict[str, LinkGeometry]:
    """Every body's collision geometry (link frame), keyed by body name.

    Args:
        model: a compiled :class:`mujoco.MjModel`.
    """
    from scipy.spatial import ConvexHull

    out: dict[str, LinkGeometry] = {
        model.body(b).name: LinkGeometry(model.body(b).name, []) for b in range(model.nbody)
    }
    for g in range(model.ngeom):
        if not (model.geom_contype[g] or model.geom_conaffinity[g]):
            continue
        kind = _KINDS.get(int(model.geom_type[g]))
        if kind is None:
            continue
        shape = ConvexShape(
            name=model.geom(g).name or f"geom{g}",
            kind=kind,
            size=np.array(model.geom_size[g], float),
            rot=quat_to_matrix(model.geom_quat[g]),
            pos=np.array(model.geom_pos[g], float),
        )
        if kind == "mesh":
            mid = int(model.geom_dataid[g])
            adr, num = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
            verts = np.array(model.mesh_vert[adr : adr + num], float)
            hull = ConvexHull(verts)
            shape.hull_eq = hull.equations
            shape.hull_tri = verts[hull.simplices]
            shape.hull_volume = float(hull.volume)
        out[model.body(int(model.geom_bodyid[g])).name].shapes.append(shape)
    return out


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
