"""Author the Allegro templates of the GRASP types its four fingers can form.

Maintenance script (not imported by the package). Each template is shaped around a virtual
object (sphere, cylinder, or plate): a bounded least-squares solve brings the chosen keypoint
pads onto the object's surface with their pads facing it, then every contact is placed at its
link's closest point to the object (``place_contact_on_pad``), the template is checked
(``check_template``) and its contacts must hold the virtual object (``grasp_quality`` error
below 1e-3 with mu = (0.6, 0.02), or under a gravity-like wrench for the types noted). Only
templates that pass are written, to ``taxonomy/templates/allegro/<slug>.yaml``.

The shaping engine (:class:`VirtualObject`, :func:`shape`) is shared with
``tools/templates/author_inspire.py``.

    python tools/templates/author_allegro.py [--only 2_small_diameter] [--dry-run]
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from tools.author_templates import PALM_X, _finish  # noqa: E402

OUT_ROOT = REPO / "taxonomy" / "templates"
MU = (0.6, 0.02)
"""Friction of the holding test: (tangential, torsional metres)."""
QUALITY_LIMIT = 1e-3
GAP_LIMIT_M = 0.003
"""A placed contact must lie this close to the virtual object's surface."""


@dataclass
class VirtualObject:
    """The object a template is shaped around (root frame, metres).

    Attributes:
        kind: ``sphere``, ``cylinder`` or ``plate``.
        centre: (3,) centre (a point on the axis for a cylinder, the mid-plane for a plate).
        axis: (3,) unit axis (cylinder) or plate normal; unused for a sphere.
        radius: sphere / cylinder radius, or half the plate thickness.
        size: torque length of the holding test (the object's half size), metres.
        gravity: optional (6,) wrench (N, N·m) the contacts must resist instead of the
            force-closure metric (hooks, lateral grasps).
    """

    kind: str
    centre: np.ndarray
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    radius: float = 0.03
    size: float = 0.03
    gravity: np.ndarray | None = None
    half_length: float = 0.15
    """Cylinder half length (a disk when small), metres."""
    extent: float = 0.03
    """Plate radius (a plate is a thin disk of thickness 2 · ``radius``), metres."""

    def __post_init__(self) -> None:
        self.centre = np.asarray(self.centre, float)
        self.axis = np.asarray(self.axis, float) / np.linalg.norm(self.axis)

    def moved(self, offset: np.ndarray) -> VirtualObject:
        return VirtualObject(
            self.kind,
            self.centre + offset,
            self.axis,
            self.radius,
            self.size,
            self.gravity,
            self.half_length,
            self.extent,
        )

    def distance(self, p: np.ndarray) -> float:
        """Signed distance of ``p`` (3,) to the surface, metres (negative inside)."""
        d = p - self.centre
        if self.kind == "sphere":
            return float(np.linalg.norm(d) - self.radius)
        # capped cylinder; a plate is a thin one
        rad, half = (self.radius, self.half_length) if self.kind == "cylinder" else (self.extent, self.radius)
        radial = float(np.linalg.norm(d - self.axis * (d @ self.axis)) - rad)
        along = abs(float(d @ self.axis)) - half
        return float(np.linalg.norm(np.maximum([radial, along], 0.0)) + min(max(radial, along), 0.0))

    def towards(self, p: np.ndarray) -> np.ndarray:
        """The point a contact at ``p`` faces: the centre, the axis foot, or far across the plate."""
        d = p - self.centre
        if self.kind == "sphere":
            return self.centre.copy()
        if self.kind == "cylinder":
            return self.centre + self.axis * (d @ self.axis)
        side = 1.0 if d @ self.axis >= 0 else -1.0
        return p - side * self.axis * 1.0


@dataclass
class Shaping:
    """How to vary a hand's joints: ``expand(x) -> joints``, bounds of ``x`` and its start."""

    expand: Callable[[np.ndarray], dict[str, float]]
    lower: np.ndarray
    upper: np.ndarray
    x0: np.ndarray


def joint_shaping(hand, q0: dict[str, float], free: Sequence[str] | None = None) -> Shaping:  # type: ignore[no-untyped-def]
    """Independent joints (every joint, or ``free``) within their limits; others fixed at ``q0``."""
    m = hand.model
    names = list(free) if free is not None else list(hand.joint_names)
    lo = np.array([m.jnt_range[m.joint(j).id][0] for j in names])
    hi = np.array([m.jnt_range[m.joint(j).id][1] for j in names])
    base = dict(q0)

    def expand(x: np.ndarray) -> dict[str, float]:
        q = dict(base)
        q.update({j: float(v) for j, v in zip(names, x, strict=True)})
        return q

    x0 = np.clip(np.array([q0[j] for j in names]), lo + 1e-4, hi - 1e-4)
    return Shaping(expand, lo, hi, x0)


def _keypoints_root(hand, q):  # type: ignore[no-untyped-def]
    """Keypoint name -> (link, point (3,), normal (3,)), root frame; and the link frames."""
    from dexonomy_core.templates.geometry import link_frames_root

    frames = link_frames_root(hand, q)
    out = {}
    for k in hand.description.keypoints:
        R, p = frames[k.link]
        out[k.name] = (R @ np.asarray(k.point) + p, R @ np.asarray(k.normal))
    return out, frames


def link_gap(hand, frames, link: str, obj: VirtualObject, ref: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    """Gap (metres, negative = penetration) between ``link`` and ``obj`` where the contact placed
    towards ``obj.towards(ref)`` lies (the link's exact signed distance)."""
    from dexonomy_core.templates.geometry import _geometries

    geom = _geometries(hand)[link]
    R, p = frames[link]
    t = obj.towards(ref)
    d = float(geom.sdf((R.T @ (t - p))[None])[0])
    if obj.kind != "plate":
        return d - obj.radius
    s = 1.0 if (ref - obj.centre) @ obj.axis >= 0 else -1.0
    far = float(t @ obj.axis)
    face = float(obj.centre @ obj.axis) + s * obj.radius
    return s * (far + s * d - face)


@dataclass
class Result:
    template: object
    notes: str
    gaps_mm: dict[str, float]
    quality: float
    failed: list[str]
    obj: VirtualObject


def shape(
    hand,  # type: ignore[no-untyped-def]
    grasp_type: str,
    name: str,
    obj: VirtualObject,
    touch: Sequence[str],
    shaping: Shaping,
    *,
    contacts: Sequence[str] | None = None,
    clear: Sequence[str] = (),
    sides: Sequence[str] = (),
    oppose: Sequence[tuple[str, str]] = (),
    move: Sequence[Sequence[float]] = (),
    posture_weight: float = 0.3,
    normal_weight: float = 5.0,
    collision_weight: float = 3.0,
    balance_weight: float = 20.0,
    limit_margin: float = 0.0,
    limit_weight: float = 30.0,
    notes: str = "",
) -> Result:
    """Shape a hand around ``obj`` and build the template.

    Args:
        hand: the loaded hand.
        grasp_type: the type slug; ``name`` the template name (file stem).
        obj: the virtual object.
        touch: keypoints brought onto the surface (pads facing the object).
        shaping: the joint parametrisation.
        contacts: keypoints whose links carry contacts (default ``touch``).
        clear: keypoints kept at least 3 mm outside the object.
        sides: keypoints of ``touch`` whose link touches with its side, not the pad (no pull
            of the pad normal).
        oppose: pairs of keypoints pinching a plate from its two faces: kept in line across it
            (within the friction cone).
        move: directions (root frame) along which the object may slide while solving.
        posture_weight: pull towards ``shaping.x0`` (per radian, against mm of distance).
        normal_weight: pull of pad normals towards the object.
        collision_weight: push out of the object and apart from other links.
        balance_weight: pull of the mean contact direction (towards the centre or axis) to
            zero, so that the contacts surround the object (spheres and cylinders).
        limit_margin: radians each shaped joint is pushed to keep from its limits (0: none).
            The first Allegro 7/8/14 templates had the thumb on three limits at once and lost
            most attempts to "thumb does not touch"; with 0.15 rad, 8 went from 0/18 to 2/18
            validated on six objects, 14 stayed at 3-4 of ~28 and 7 at 0 (its thumb still stops
            short for a reason not found yet).
        limit_weight: weight of that push (per radian, against mm of distance).
        notes: the template's notes.
    """
    from scipy.optimize import least_squares

    dirs = np.asarray(move, float).reshape(-1, 3)
    links = {k.name: k.link for k in hand.description.keypoints}
    collisions = _Collisions(hand, obj)
    n_q = len(shaping.x0)

    def split(z: np.ndarray) -> tuple[dict[str, float], VirtualObject]:
        return shaping.expand(z[:n_q]), obj.moved(dirs.T @ z[n_q:]) if len(dirs) else obj

    def residuals(z: np.ndarray) -> np.ndarray:
        q, o = split(z)
        kps, frames = _keypoints_root(hand, q)
        r = []
        pull = np.zeros(3)
        for k in touch:
            p, n = kps[k]
            r.append(link_gap(hand, frames, links[k], o, p) * 1000.0)
            t = o.towards(p) - p
            w = 0.0 if k in sides else normal_weight
            r.append(w * (1.0 - float(n @ t) / (np.linalg.norm(t) + 1e-12)))
            pull += t / (np.linalg.norm(t) + 1e-12)
        if o.kind != "plate" and o.gravity is None:
            r.extend(balance_weight * pull / len(touch))
        for k1, k2 in oppose:
            d = kps[k1][0] - kps[k2][0]
            r.extend(1000.0 * (d - o.axis * (d @ o.axis)))
        for k in clear:
            r.append(max(0.0, 3.0 - link_gap(hand, frames, links[k], o, kps[k][0]) * 1000.0))
        r.extend(posture_weight * (z[:n_q] - shaping.x0))
        if limit_margin > 0:
            x = z[:n_q]
            r.extend(limit_weight * np.maximum(0.0, limit_margin - (x - shaping.lower)))
            r.extend(limit_weight * np.maximum(0.0, limit_margin - (shaping.upper - x)))
        return np.concatenate([np.asarray(r), collisions.residuals(q, o, collision_weight)])

    z0 = np.concatenate([shaping.x0, np.zeros(len(dirs))])
    lo = np.concatenate([shaping.lower, -0.05 * np.ones(len(dirs))])
    hi = np.concatenate([shaping.upper, 0.05 * np.ones(len(dirs))])
    sol = least_squares(residuals, z0, bounds=(lo, hi), diff_step=1e-4, max_nfev=400)
    q, o = split(sol.x)
    kps, frames = _keypoints_root(hand, q)
    placed = list(contacts) if contacts is not None else list(touch)
    towards = {k: o.towards(kps[k][0]) for k in placed}
    residual = {k: abs(link_gap(hand, frames, links[k], o, kps[k][0])) for k in placed}
    template, notes = _finish(hand, grasp_type, name, q, placed, towards, residual, notes)
    return evaluate(hand, template, o, notes)


PENETRATION_LIMIT_M = 0.002


def object_penetration(hand, joints: dict[str, float], obj: VirtualObject) -> tuple[float, str]:  # type: ignore[no-untyped-def]
    """Deepest penetration (metres) of any hand collision geom into the virtual object, from
    MuJoCo's collision detection with the object added as a static geom, and its link."""
    import mujoco

    model, g_obj = _model_with_object(hand, obj)
    data = mujoco.MjData(model)
    data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
    for name, value in joints.items():
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
    mujoco.mj_forward(model, data)
    depth, link = 0.0, ""
    for k in range(data.ncon):
        c = data.contact[k]
        if g_obj in (c.geom1, c.geom2) and -c.dist > depth:
            depth = -float(c.dist)
            other = c.geom2 if c.geom1 == g_obj else c.geom1
            link = model.body(model.geom_bodyid[other]).name
    return depth, link


def _model_with_object(hand, obj: VirtualObject):  # type: ignore[no-untyped-def]
    """The hand's MuJoCo model with ``obj`` added as a static geom, and that geom's id."""
    import mujoco

    spec = hand.spec.copy()
    z = np.array([0.0, 0.0, 1.0])
    quat = np.zeros(4)
    v = np.cross(z, obj.axis)
    if np.linalg.norm(v) < 1e-9:
        quat[:] = [1, 0, 0, 0] if obj.axis @ z > 0 else [0, 1, 0, 0]
    else:
        mujoco.mju_axisAngle2Quat(quat, v / np.linalg.norm(v), float(np.arccos(np.clip(obj.axis @ z, -1, 1))))
    kind = {"sphere": mujoco.mjtGeom.mjGEOM_SPHERE}
    size = {
        "sphere": [obj.radius, 0, 0],
        "cylinder": [obj.radius, obj.half_length, 0],
        "plate": [obj.extent, obj.radius, 0],
    }
    spec.worldbody.add_geom(
        name="virtual_object",
        type=kind.get(obj.kind, mujoco.mjtGeom.mjGEOM_CYLINDER),
        size=size[obj.kind],
        pos=list(obj.centre),
        quat=list(quat),
        contype=1,
        conaffinity=1,
    )
    model = spec.compile()
    return model, model.geom("virtual_object").id


class _Collisions:
    """Per-body penetration residuals (object and self) for the shaping solve."""

    SELF_CLEARANCE_M = 0.001

    def __init__(self, hand, obj: VirtualObject) -> None:  # type: ignore[no-untyped-def]
        import mujoco

        self.model, self.g_obj = _model_with_object(hand, obj)
        self.model.geom_margin[:] = 0.002
        self.data = mujoco.MjData(self.model)
        self.adr = {self.model.joint(j).name: self.model.jnt_qposadr[j] for j in range(self.model.njnt)}
        self.centre0 = np.array(self.model.geom_pos[self.g_obj])

    def residuals(self, joints: dict[str, float], obj: VirtualObject, weight: float) -> np.ndarray:
        """(2 · nbody,) mm: each body's depth into the object, and its self-collision depth
        beyond a 1 mm clearance."""
        import mujoco

        m, d = self.model, self.data
        m.geom_pos[self.g_obj] = obj.centre
        d.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
        for name, value in joints.items():
            d.qpos[self.adr[name]] = value
        mujoco.mj_kinematics(m, d)
        mujoco.mj_collision(m, d)
        into_obj = np.zeros(m.nbody)
        selfc = np.zeros(m.nbody)
        for k in range(d.ncon):
            c = d.contact[k]
            b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            if self.g_obj in (c.geom1, c.geom2):
                b = b2 if c.geom1 == self.g_obj else b1
                into_obj[b] = max(into_obj[b], -c.dist)
            else:
                pen = self.SELF_CLEARANCE_M - c.dist
                selfc[b1] = max(selfc[b1], pen)
                selfc[b2] = max(selfc[b2], pen)
        return weight * 1000.0 * np.concatenate([into_obj, selfc])


def evaluate(hand, template, obj: VirtualObject, notes: str) -> Result:  # type: ignore[no-untyped-def]
    """Gaps of the contacts to the object, the holding test and ``check_template``."""
    from dexonomy_core.quality import grasp_quality
    from dexonomy_core.templates import check_template, template_geometry

    geo = template_geometry(hand, template)
    gaps = {
        f"{i}:{link}": round(obj.distance(p) * 1000.0, 2)
        for i, (link, p) in enumerate(zip(geo.contact_links, geo.contact_points, strict=True))
    }
    centre = obj.centre.copy()
    if obj.kind == "cylinder":  # the axis point level with the contacts
        centre = obj.centre + obj.axis * float(np.mean((geo.contact_points - obj.centre) @ obj.axis))
    q = grasp_quality(
        geo.contact_points,
        geo.contact_normals,
        centre,
        mu=MU,
        g=obj.gravity,
        torque_length=obj.size,
    )
    failed = [f"{r.check} {r.subject}: {r.detail}" for r in check_template(hand, template) if not r.ok]
    if max(abs(v) for v in gaps.values()) > GAP_LIMIT_M * 1000:  # before "penetration" is added
        failed.append(f"contact off the virtual object: {gaps}")
    depth, link = object_penetration(hand, template.joints, obj)
    gaps["penetration"] = round(-depth * 1000.0, 2)
    if depth > PENETRATION_LIMIT_M:
        failed.append(f"{link} is {depth * 1000:.1f} mm inside the virtual object")
    if not q.error < QUALITY_LIMIT:
        failed.append(f"cannot hold the object: e = {q.error:.3g}")
    return Result(template, notes, gaps, float(q.error), failed, obj)


def write(result: Result, script: str) -> Path:
    from dexonomy_core.templates import template_to_yaml

    t = result.template
    out = OUT_ROOT / t.hand / f"{t.name}.yaml"  # type: ignore[attr-defined]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        f"# Authored by {script}; review with `dexonomy templates check`.\n"
        + template_to_yaml(t, notes=result.notes)  # type: ignore[arg-type]
    )
    return out


def run(templates: dict[str, Callable[[], Result]], script: str) -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--only", default=None, help="comma-separated template names")
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args()
    only = set(args.only.split(",")) if args.only else None
    for key, make in templates.items():
        if only and key not in only:
            continue
        r = make()
        gap = max(abs(v) for k, v in r.gaps_mm.items() if k != "penetration")
        status = "OK " if not r.failed else "BAD"
        print(
            f"{status} {key}: e = {r.quality:.2e}, max contact gap {gap:.2f} mm, "
            f"deepest penetration {-r.gaps_mm['penetration']:.2f} mm, {len(r.gaps_mm) - 1} contacts"
        )
        for f in r.failed:
            print("     ", f)
        if not r.failed and not args.dry_run:
            print("     wrote", write(r, script))


# ----------------------------------------------------------------------------------------------
# Allegro


def _allegro():  # type: ignore[no-untyped-def]
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


def _q(**over: float) -> dict[str, float]:
    """An Allegro start pose: fingers slightly flexed, thumb opposed."""
    q = {f"{f}j{i}": 0.0 for f in ("ff", "mf", "rf") for i in range(4)}
    q.update({"ffj1": 0.3, "ffj2": 0.3, "ffj3": 0.3, "mfj1": 0.3, "mfj2": 0.3, "mfj3": 0.3})
    q.update({"rfj1": 0.3, "rfj2": 0.3, "rfj3": 0.3})
    q.update({"thj0": 1.0, "thj1": 0.4, "thj2": 0.4, "thj3": 0.4})
    q.update(over)
    return q


def _fingers(prefixes: Sequence[str], links: Sequence[str]) -> list[str]:
    return [f"{p}_{link}_pad" for p in prefixes for link in links]


FINGERS3 = ["ff", "mf", "rf"]


def _make(
    slug: str,
    obj: VirtualObject | Callable[[object, dict[str, float]], VirtualObject],
    touch: Sequence[str],
    notes: str,
    *,
    q: dict[str, float] | None = None,
    free: Sequence[str] | None = None,
    move: Sequence[Sequence[float]] = ((1, 0, 0), (0, 0, 1)),
    clear: Sequence[str] = (),
    sides: Sequence[str] = (),
    oppose: Sequence[tuple[str, str]] = (),
    name: str | None = None,
    posture_weight: float = 0.3,
    limit_margin: float = 0.0,
) -> Callable[[], Result]:
    def make() -> Result:
        hand = _allegro()
        start = q or _q()
        return shape(
            hand,
            slug,
            name or slug,
            obj if isinstance(obj, VirtualObject) else obj(hand, start),
            touch,
            joint_shaping(hand, start, free),
            clear=clear,
            sides=sides,
            oppose=oppose,
            move=move,
            posture_weight=posture_weight,
            limit_margin=limit_margin,
            notes=notes,
        )

    return make


def _cyl(r: float, x: float | None = None, z: float = -0.03, axis=(0, 1, 0), y: float = 0.0) -> VirtualObject:  # type: ignore[no-untyped-def]
    """A cylinder across the palm (touching it unless ``x`` is given)."""
    return VirtualObject("cylinder", (PALM_X + r if x is None else x, y, z), axis, r, r)


def _sph(r: float, x: float | None = None, y: float = 0.0, z: float = 0.0) -> VirtualObject:
    return VirtualObject("sphere", (PALM_X + r if x is None else x, y, z), (1, 0, 0), r, r)


def pinch_plate(
    k1: str, k2: str, half: float, size: float = 0.02, extent: float = 0.03
) -> Callable[[object, dict[str, float]], VirtualObject]:
    """A plate (a disk of radius ``extent``) between two keypoints of the start pose, normal along
    the line joining them."""

    def build(hand, q: dict[str, float]) -> VirtualObject:  # type: ignore[no-untyped-def]
        kps, _ = _keypoints_root(hand, q)
        a, b = kps[k1][0], kps[k2][0]
        return VirtualObject("plate", (a + b) / 2, b - a, half, size, extent=extent)

    return build


WRAP = _fingers(FINGERS3, ["proximal", "medial", "tip"])
TIPS = _fingers(FINGERS3, ["tip"])
THUMB_AWAY = {"thj0": 0.3, "thj1": 0.0, "thj2": 0.0, "thj3": 0.0}
"""Thumb folded out of the way along the radial side of the palm."""

TEMPLATES: dict[str, Callable[[], Result]] = {
    "1_large_diameter": _make(
        "1_large_diameter",
        _cyl(0.04),
        [*WRAP, "th_tip_pad", "th_distal_pad", "palm_centre"],
        "palm, three phalanges of index, middle and ring and the thumb's distal links round a virtual cylinder of radius 4 cm",
    ),
    # The 4 cm wrap alone got 2 alignment candidates on YCB at 0.05 / 0.08 and none validated;
    # round a 5 cm cylinder, 7 of 14 on 0.05-0.14 (a 6 cm one found no candidate); with the
    # finer Allegro skeleton, 4 of 8 at 0.11 / 0.14.
    "1_large_diameter_r5": _make(
        "1_large_diameter",
        _cyl(0.05),
        [*WRAP, "th_tip_pad", "th_distal_pad", "palm_centre"],
        "palm, three phalanges of index, middle and ring and the thumb's distal links round a virtual cylinder of radius 5 cm",
        name="1_large_diameter_r5",
    ),
    "2_small_diameter": _make(
        "2_small_diameter",
        _cyl(0.015, z=-0.02),
        [*WRAP, "palm_distal"],
        "palm and three phalanges of index, middle and ring round a virtual cylinder of radius 1.5 cm; thumb folded away",
        q=_q(**THUMB_AWAY),
        free=[j for j in _q() if not j.startswith("th")],
        clear=["th_tip_pad", "th_distal_pad", "th_medial_pad"],
    ),
    "3_medium_wrap": _make(
        "3_medium_wrap",
        _cyl(0.03),
        [*WRAP, "th_tip_pad", "palm_centre"],
        "palm, three phalanges of index, middle and ring and the thumb tip round a virtual cylinder of radius 3 cm",
    ),
    "4_adducted_thumb": _make(
        "4_adducted_thumb",
        _cyl(0.025, z=-0.05),
        [*_fingers(FINGERS3, ["proximal", "tip"]), "th_tip_pad", "palm_centre"],
        "palm, proximal and distal phalanges of index, middle and ring round a virtual cylinder of radius 2.5 cm, "
        "the adducted thumb's pad along its side",
        q=_q(thj0=0.4),
        sides=["th_tip_pad"],
    ),
    "5_light_tool": _make(
        "5_light_tool",
        _cyl(0.012, x=PALM_X + 0.02, z=0.0),
        [*WRAP, "th_tip_pad"],
        "three phalanges of index, middle and ring round a virtual handle of radius 1.2 cm held off the palm, "
        "the adducted thumb pressing on it",
        q=_q(thj0=0.5),
        clear=["palm_distal", "palm_centre"],
    ),
    "7_prismatic_3_finger": _make(
        "7_prismatic_3_finger",
        _cyl(0.02, x=0.07, z=0.09),
        [*TIPS, "th_tip_pad"],
        "index, middle and ring tip pads opposed by the thumb tip across a virtual bar of radius 2 cm",
        limit_margin=0.15,
    ),
    "8_prismatic_2_finger": _make(
        "8_prismatic_2_finger",
        _cyl(0.015, x=0.07, z=0.09, y=0.02),
        [*_fingers(["ff", "mf"], ["tip"]), "th_tip_pad"],
        "index and middle tip pads opposed by the thumb tip across a virtual bar of radius 1.5 cm; ring folded",
        q=_q(rfj1=1.2, rfj2=1.2, rfj3=1.0),
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
        limit_margin=0.15,
    ),
    "fingertip_box": _make(
        "fingertip",
        pinch_plate("mf_tip_pad", "th_tip_pad", 0.02, size=0.04, extent=0.08),
        [*TIPS, "th_tip_pad"],
        "index, middle and ring tip pads side by side on one face of a virtual box 4 cm thick, the thumb "
        "tip pad opposite (flat faces: the sphere templates' pad normals diverge by 30-40 degrees there)",
        name="fingertip_box",
        oppose=[("mf_tip_pad", "th_tip_pad")],
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
        limit_margin=0.15,
    ),
    "9_palmar_pinch": _make(
        "9_palmar_pinch",
        pinch_plate("ff_tip_pad", "th_tip_pad", 0.004),
        ["ff_tip_pad", "th_tip_pad"],
        "index and thumb tip pads pinching a virtual plate 8 mm thick",
        oppose=[("ff_tip_pad", "th_tip_pad")],
        q=_q(mfj1=1.2, mfj2=1.2, mfj3=1.0, rfj1=1.2, rfj2=1.2, rfj3=1.0),
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ),
    "11_power_sphere": _make(
        "11_power_sphere",
        _sph(0.045, x=PALM_X + 0.05, z=0.01),
        [*_fingers(FINGERS3, ["medial", "tip"]), "th_tip_pad", "th_distal_pad"],
        "distal and middle phalanges of index, middle and ring and the thumb round a virtual sphere of radius 4.5 cm "
        "close to the palm",
        clear=["palm_centre", "palm_distal"],
    ),
    "12_precision_disk": _make(
        "12_precision_disk",
        VirtualObject("cylinder", (0.07, 0.0, 0.05), (1, 0, 0), 0.05, 0.05, half_length=0.008),
        [*TIPS, "th_tip_pad", "th_distal_pad"],
        "index, middle and ring tips spread on the rim of a virtual disk of radius 5 cm, opposed by the thumb",
        move=((1, 0, 0), (0, 0, 1)),
        sides=["th_distal_pad"],
    ),
    "14_tripod": _make(
        "14_tripod",
        _sph(0.02, x=0.07, y=0.02, z=0.1),
        ["ff_tip_pad", "mf_tip_pad", "th_tip_pad"],
        "index, middle and thumb tips on a virtual sphere of radius 2 cm; ring folded",
        q=_q(rfj1=1.2, rfj2=1.2, rfj3=1.0),
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
        limit_margin=0.15,
    ),
    "16_lateral": _make(
        "16_lateral",
        VirtualObject("plate", (0.045, 0.0735, 0.06), (0, 1, 0), 0.002, 0.02, extent=0.02),
        ["ff_medial_pad", "th_tip_pad"],
        "thumb pad pressing a virtual card (4 mm) against the radial side of the index middle phalanx",
        q=_q(
            ffj1=1.0, ffj2=1.0, ffj3=0.8, mfj1=1.2, mfj2=1.2, mfj3=0.8, rfj1=1.2, rfj2=1.2, rfj3=0.8, thj0=0.5
        ),
        oppose=[("ff_medial_pad", "th_tip_pad")],
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        sides=["ff_medial_pad"],
    ),
    "23_adduction_grip": _make(
        "23_adduction_grip",
        VirtualObject("plate", (0.0, 0.0275, 0.1), (0, 1, 0), 0.004, 0.02, extent=0.025),
        ["ff_medial_pad", "ff_distal_pad", "mf_medial_pad", "mf_distal_pad"],
        "a virtual card (8 mm) held between the sides of the index and middle fingers' distal and middle phalanges",
        q=_q(
            ffj1=0.1,
            ffj2=0.1,
            ffj3=0.1,
            mfj1=0.1,
            mfj2=0.1,
            mfj3=0.1,
            rfj1=1.0,
            rfj2=1.0,
            rfj3=0.8,
            **THUMB_AWAY,
        ),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        sides=["ff_medial_pad", "ff_distal_pad", "mf_medial_pad", "mf_distal_pad"],
    ),
    "24_tip_pinch": _make(
        "24_tip_pinch",
        pinch_plate("ff_tip_tip", "th_tip_tip", 0.002),
        ["ff_tip_tip", "th_tip_tip"],
        "index and thumb tip ends pinching a virtual plate 4 mm thick (a coin, a needle)",
        oppose=[("ff_tip_tip", "th_tip_tip")],
        q=_q(mfj1=1.2, mfj2=1.2, mfj3=1.0, rfj1=1.2, rfj2=1.2, rfj3=1.0),
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ),
    "27_quadpod": _make(
        "27_quadpod",
        _sph(0.025, x=0.08, z=0.1),
        [*TIPS, "th_tip_pad"],
        "index, middle, ring and thumb tips on a virtual sphere of radius 2.5 cm",
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ),
    "28_sphere_3_finger": _make(
        "28_sphere_3_finger",
        _sph(0.04, z=0.0),
        [*WRAP, "th_tip_pad", "th_distal_pad", "palm_distal"],
        "palm, three phalanges of index, middle and ring and the thumb round a virtual sphere of radius 4 cm",
    ),
    "31_ring": _make(
        "31_ring",
        _cyl(0.02, z=0.0),
        [
            *_fingers(["ff"], ["proximal", "medial", "tip"]),
            "mf_proximal_pad",
            "th_tip_pad",
            "th_distal_pad",
            "palm_distal",
        ],
        "index wrapped round a virtual cylinder of radius 2 cm against the thumb, middle proximal and palm support",
        q=_q(rfj1=0.3),
    ),
    "33_inferior_pincer": _make(
        "33_inferior_pincer",
        _sph(0.02, x=0.07, y=0.04, z=0.08),
        ["ff_tip_pad", "ff_medial_pad", "th_tip_pad", "th_distal_pad"],
        "distal and middle phalanges of index against the thumb's distal links round a virtual sphere of radius 2 cm",
        sides=["th_distal_pad"],
        q=_q(mfj1=1.2, mfj2=1.2, mfj3=1.0, rfj1=1.2, rfj2=1.2, rfj3=1.0),
        move=((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ),
}


if __name__ == "__main__":
    run(TEMPLATES, "tools/templates/author_allegro.py")
