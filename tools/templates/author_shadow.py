"""Author the Shadow hand's template library: one template per GRASP type (issue 6).

Maintenance script (not imported by the package). Each type below names a virtual object the
human grasp holds (a sphere, a cylinder, a thin plate), the hand sites brought onto its surface
by keypoint IK (mink), and the links that touch it. The script solves the IK (reprojecting the
targets onto the surface a few rounds, so pads settle where they land), places each contact at
its link's closest point to the object's core (centre / axis / mid-plane: the normal then faces
the object), and keeps a template only if

- ``check_template`` passes (contacts within 2 mm, normals outward, joint limits, no
  self-collision), and
- its contacts can hold the virtual object: ``grasp_quality(points, normals, centre,
  mu=(0.6, 0.02), torque_length=size)`` error < 1e-3 (force closure).

It also reports, per template, the IK residual, how far contacts lie off the virtual surface and
how deep any link dips into the virtual object (``dip``).

    python tools/templates/author_shadow.py [--only 9_palmar_pinch] [--dry-run]

Frames: everything is in the hand root frame (rh_palm): palm normal -y, fingers along +z,
index finger at +x, little finger at -x; metres.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from author_templates import _mid

from dexonomy_core.hand import load_hand
from dexonomy_core.records import Contact, GraspTemplate, required_groups_from_contacts
from dexonomy_core.templates import check_template, place_contact_on_pad, template_to_yaml
from dexonomy_core.templates.geometry import link_frames_root

ROOT = Path(__file__).resolve().parents[2] / "taxonomy" / "templates" / "shadow"
HAND = "shadow"
QUALITY_LIMIT = 1e-3
MU = (0.6, 0.02)
ALIGN_DEPTH = 0.01
MAX_MISALIGNMENT_DEG = 30.0
DIP_LIMIT_MM = 5.0
"""Kept templates: no link more than 5 mm inside the virtual object, no contact more than 5 mm
off its surface (so the contacts describe an object the hand can really hold)."""


# ----------------------------------------------------------------------------- virtual objects


@dataclass(frozen=True)
class Sphere:
    """A ball: ``centre`` (3,) metres, root frame; ``radius`` metres."""

    centre: tuple[float, float, float]
    radius: float

    def sdf(self, p: np.ndarray) -> np.ndarray:
        return np.linalg.norm(np.atleast_2d(p) - self.c, axis=1) - self.radius

    @property
    def c(self) -> np.ndarray:
        return np.asarray(self.centre, float)

    def core(self, p: np.ndarray) -> np.ndarray:
        """The point a contact near ``p`` faces (the centre)."""
        return self.c

    def project(self, p: np.ndarray) -> np.ndarray:
        d = p - self.c
        return self.c + self.radius * d / np.linalg.norm(d)

    def size(self) -> float:
        return self.radius

    def centre_of(self, points: np.ndarray) -> np.ndarray:
        return self.c

    def samples(self) -> np.ndarray:
        n = 3000
        i = np.arange(n) + 0.5
        phi = np.arccos(1 - 2 * i / n)
        th = np.pi * (1 + 5**0.5) * i
        u = np.stack([np.cos(th) * np.sin(phi), np.sin(th) * np.sin(phi), np.cos(phi)], 1)
        return self.c + self.radius * u


@dataclass(frozen=True)
class Cylinder:
    """An infinite round bar (a handle): a point of its axis, the axis direction, radius (m)."""

    point: tuple[float, float, float]
    axis: tuple[float, float, float]
    radius: float
    half_length: float = 0.1

    @property
    def a0(self) -> np.ndarray:
        return np.asarray(self.point, float)

    @property
    def u(self) -> np.ndarray:
        a = np.asarray(self.axis, float)
        return a / np.linalg.norm(a)

    def core(self, p: np.ndarray) -> np.ndarray:
        return self.a0 + self.u * ((p - self.a0) @ self.u)

    def sdf(self, p: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(p)
        d = p - self.a0
        radial = d - np.outer(d @ self.u, self.u)
        return np.linalg.norm(radial, axis=1) - self.radius

    def project(self, p: np.ndarray) -> np.ndarray:
        c = self.core(p)
        d = p - c
        return c + self.radius * d / np.linalg.norm(d)

    def size(self) -> float:
        return self.radius

    def centre_of(self, points: np.ndarray) -> np.ndarray:
        return self.core(points.mean(0))

    def samples(self) -> np.ndarray:
        u = self.u
        e1 = np.cross(u, [1.0, 0, 0] if abs(u[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(u, e1)
        t = np.linspace(-self.half_length, self.half_length, 101)
        a = np.linspace(0, 2 * np.pi, 72, endpoint=False)
        T, A = np.meshgrid(t, a)
        r = self.radius
        return (
            self.a0
            + T.reshape(-1, 1) * u
            + r * (np.cos(A).reshape(-1, 1) * e1 + np.sin(A).reshape(-1, 1) * e2)
        )


@dataclass(frozen=True)
class Plate:
    """A thin flat object (a key, a card, a book): mid-plane point, unit normal, half thickness,
    half extent in the plane (m)."""

    point: tuple[float, float, float]
    normal: tuple[float, float, float]
    half_thickness: float
    half_extent: float = 0.06

    @property
    def p0(self) -> np.ndarray:
        return np.asarray(self.point, float)

    @property
    def n(self) -> np.ndarray:
        a = np.asarray(self.normal, float)
        return a / np.linalg.norm(a)

    def core(self, p: np.ndarray) -> np.ndarray:
        return p - self.n * ((p - self.p0) @ self.n)

    def sdf(self, p: np.ndarray) -> np.ndarray:
        p = np.atleast_2d(p)
        return np.abs((p - self.p0) @ self.n) - self.half_thickness

    def project(self, p: np.ndarray) -> np.ndarray:
        h = (p - self.p0) @ self.n
        return p - self.n * (h - np.sign(h) * self.half_thickness)

    def size(self) -> float:
        return max(self.half_thickness, 0.02)

    def centre_of(self, points: np.ndarray) -> np.ndarray:
        return self.core(points.mean(0))

    def samples(self) -> np.ndarray:
        n = self.n
        e1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        s = np.linspace(-self.half_extent, self.half_extent, 61)
        S, T = np.meshgrid(s, s)
        flat = self.p0 + S.reshape(-1, 1) * e1 + T.reshape(-1, 1) * e2
        return np.concatenate([flat + self.half_thickness * n, flat - self.half_thickness * n])


@dataclass(frozen=True)
class Disk:
    """A short solid cylinder (a lid, a puck, a plate): centre of its mid-plane, axis, radius,
    half thickness (m). Contacts on its rim face the axis; contacts on a face face the
    mid-plane."""

    point: tuple[float, float, float]
    axis: tuple[float, float, float]
    radius: float
    half_length: float

    @property
    def a0(self) -> np.ndarray:
        return np.asarray(self.point, float)

    @property
    def u(self) -> np.ndarray:
        a = np.asarray(self.axis, float)
        return a / np.linalg.norm(a)

    def _hr(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        p = np.atleast_2d(p)
        d = p - self.a0
        h = d @ self.u
        radial = d - np.outer(h, self.u)
        return h, np.linalg.norm(radial, axis=1), radial

    def core(self, p: np.ndarray) -> np.ndarray:
        h, r, _ = self._hr(p)
        if abs(h[0]) - self.half_length > r[0] - self.radius:
            return p - self.u * h[0]  # nearer a face: face the mid-plane
        return self.a0 + self.u * h[0]  # nearer the rim: face the axis

    def sdf(self, p: np.ndarray) -> np.ndarray:
        h, r, _ = self._hr(p)
        dr, dh = r - self.radius, np.abs(h) - self.half_length
        outside = np.linalg.norm(np.stack([np.maximum(dr, 0), np.maximum(dh, 0)], 1), axis=1)
        return outside + np.minimum(np.maximum(dr, dh), 0)

    def project(self, p: np.ndarray) -> np.ndarray:
        h, r, radial = self._hr(p)
        h0, r0 = float(h[0]), float(r[0])
        e = radial[0] / max(r0, 1e-12)
        if abs(h0) - self.half_length > r0 - self.radius:
            return self.a0 + e * min(r0, self.radius) + self.u * np.sign(h0) * self.half_length
        return self.a0 + e * self.radius + self.u * float(np.clip(h0, -self.half_length, self.half_length))

    def size(self) -> float:
        return self.radius

    def centre_of(self, points: np.ndarray) -> np.ndarray:
        return self.a0


Shape = Sphere | Cylinder | Plate | Disk


@dataclass(frozen=True)
class Radial:
    """An IK target given as a direction out of the object's core (root frame): the site goes to
    the surface point of a sphere / cylinder / disk rim in that direction (for a cylinder, at the
    site's own position along the axis)."""

    direction: tuple[float, float, float]
    along: float | None = None
    """For a cylinder: the target's place along the axis (m from the shape's point), instead of
    the site's own."""

    def target(self, shape: Shape, here: np.ndarray) -> np.ndarray:
        d = np.asarray(self.direction, float)
        core = shape.core(here)
        if isinstance(shape, Cylinder | Disk):
            d = d - shape.u * (d @ shape.u)
            if self.along is not None or isinstance(shape, Disk):
                core = shape.a0 + (self.along or 0.0) * shape.u
        d /= np.linalg.norm(d)
        return core + shape.size() * d


# ----------------------------------------------------------------------------- one type


@dataclass
class Spec:
    """How to shape one template.

    Attributes:
        slug: the grasp type's slug (file name, unless ``name`` is given).
        shape: the virtual object.
        ik: hand keypoint names (``hands/shadow/hand.yaml``) or ``link@x,y,z`` sites (link
            frame, metres) brought onto the shape's surface; a value overrides the target (root
            frame, metres) instead of projecting the site onto the surface.
        contacts: links that carry a contact (placed facing the shape's core).
        q_init: joint angles (rad) to start from; fingers without IK targets stay there.
        notes: one line for the file.
    """

    slug: str
    shape: Shape
    ik: Mapping[str, Any]
    contacts: Sequence[str]
    q_init: Mapping[str, float] = field(default_factory=dict)
    notes: str = ""
    name: str | None = None
    rounds: int = 3
    align: bool = True
    limits: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    """Narrower joint ranges (rad) for the IK (e.g. keep two fingers from spreading into each other)."""


@dataclass(frozen=True)
class Opposite:
    """An IK target facing another link's contact across a plate: that contact point mirrored
    through the plate's mid-plane (a pinch of a card)."""

    link: str

    def target(self, hand: Any, q: Mapping[str, float], shape: Shape) -> np.ndarray:
        R, t = link_frames_root(hand, q)[self.link]
        point, _n = place_contact_on_pad(hand, q, self.link, shape.core(t))
        c = R @ np.asarray(point) + t
        assert isinstance(shape, Plate), "Opposite targets are for plates"
        return c - 2 * shape.n * ((c - shape.p0) @ shape.n)


def _site(hand: Any, name: str) -> tuple[str, np.ndarray]:
    if "@" in name:
        link, xyz = name.split("@")
        return link, np.array([float(v) for v in xyz.split(",")])
    kp = {k.name: k for k in hand.description.keypoints}[name]
    return kp.link, np.asarray(kp.point, float)


def _site_root(hand: Any, q: Mapping[str, float], name: str) -> np.ndarray:
    link, p = _site(hand, name)
    R, t = link_frames_root(hand, q)[link]
    return R @ p + t


def tendon_coupled_joints(hand: Any) -> list[tuple[str, str]]:
    """Joint pairs that one actuator drives through a fixed tendon (Shadow's J1 + J2 of each
    finger), driver first (:mod:`dexonomy_core.hand.coupling`)."""
    from dexonomy_core.hand.coupling import joint_couplings

    return [(c.driver, c.follower) for c in joint_couplings(hand) if c.kind == "tendon"]


def solve_sites_ik(
    hand: Any,
    targets: Mapping[str, np.ndarray],
    q0: Mapping[str, float],
    iterations: int = 500,
    soft: frozenset[str] = frozenset(),
    limits: Mapping[str, tuple[float, float]] | None = None,
) -> tuple[dict[str, float], dict[str, float]]:
    """Keypoint IK (mink) on arbitrary link sites; the posture task keeps untargeted joints at
    ``q0``. Returns (joints by name, residual metres by site)."""
    import mink
    import mujoco

    spec = hand.spec.copy()
    for j in list(spec.body(hand.root_body).joints):
        if j.type == mujoco.mjtJoint.mjJNT_FREE:
            spec.delete(j)
    sites = {}
    for i, name in enumerate(targets):
        link, p = _site(hand, name)
        sites[name] = f"ik_{i}"
        spec.body(link).add_site(name=f"ik_{i}", pos=list(p))
    for joint, (lo, hi) in (limits or {}).items():
        spec.joint(joint).range = [lo, hi]
    for a, b in tendon_coupled_joints(hand):  # one actuator drives both: author them equal
        eq = spec.add_equality()
        eq.type = mujoco.mjtEq.mjEQ_JOINT
        eq.name1, eq.name2 = a, b
        eq.data[:5] = [0, 1, 0, 0, 0]
    model = spec.compile()
    names = [model.joint(j).name for j in range(model.njnt)]
    qv = np.array(model.qpos0)
    for j, name in enumerate(names):
        qv[model.jnt_qposadr[j]] = q0[name]
    config = mink.Configuration(model, qv)
    tasks = []
    for name, target in targets.items():
        task = mink.FrameTask(
            sites[name], "site", position_cost=0.3 if name in soft else 1.0, orientation_cost=0.0
        )
        task.set_target(mink.SE3.from_translation(np.asarray(target, float)))
        tasks.append(task)
    if model.neq:
        tasks.append(mink.EqualityConstraintTask(model, cost=100.0))
    posture = mink.PostureTask(model, cost=1e-3)
    posture.set_target(qv)
    limits = [mink.ConfigurationLimit(model)]
    data = config.data
    for _ in range(iterations):
        vel = mink.solve_ik(config, [*tasks, posture], 0.05, solver="daqp", damping=1e-3, limits=limits)
        config.integrate_inplace(vel, 0.05)
        if (
            max(np.linalg.norm(data.site(sites[n]).xpos - t) for n, t in targets.items() if n not in soft)
            < 3e-4
        ):
            break
    joints = {name: float(config.q[model.jnt_qposadr[j]]) for j, name in enumerate(names)}
    # clip the tiny limit overshoot of velocity IK
    for j, name in enumerate(names):
        lo, hi = model.jnt_range[j]
        joints[name] = float(np.clip(joints[name], lo, hi))
    residual = {n: float(np.linalg.norm(data.site(sites[n]).xpos - t)) for n, t in targets.items()}
    return joints, residual


def _misalignment(shape: Shape, point: np.ndarray, normal: np.ndarray) -> float:
    """Angle (deg) between a contact normal (root frame) and the object's inward normal there
    (minus the gradient of its signed distance: at a disk's edge, between rim and face)."""
    eps = 1e-4
    grad = np.array([(shape.sdf(point + eps * e) - shape.sdf(point - eps * e))[0] for e in np.eye(3)])
    inward = -grad / np.linalg.norm(grad)
    return float(np.degrees(np.arccos(np.clip(normal @ inward, -1.0, 1.0))))


def dip_depth(hand: Any, q: Mapping[str, float], shape: Shape) -> tuple[float, str]:
    """How deep (m) the hand's collision geometry reaches into the virtual object (0 = not at
    all), from MuJoCo's own collision of the hand against a geom of the object's shape."""
    import mujoco

    spec = hand.spec.copy()
    world = spec.worldbody
    kw: dict[str, Any] = {"contype": 0xFFFF, "conaffinity": 0xFFFF, "margin": 0.0}
    if isinstance(shape, Sphere):
        g = world.add_geom(
            type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[shape.radius, 0, 0], pos=list(shape.centre), **kw
        )
    else:
        z = shape.n if isinstance(shape, Plate) else shape.u
        quat = np.zeros(4)
        mujoco.mju_quatZ2Vec(quat, np.asarray(z, float))
        if isinstance(shape, Cylinder | Disk):
            size = [shape.radius, shape.half_length, 0]
            kind, pos = mujoco.mjtGeom.mjGEOM_CYLINDER, shape.point
        else:
            size = [shape.half_extent, shape.half_extent, shape.half_thickness]
            kind, pos = mujoco.mjtGeom.mjGEOM_BOX, shape.point
        g = world.add_geom(type=kind, size=size, pos=list(pos), quat=list(quat), **kw)
    g.name = "virtual_object"
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
    for name, value in q.items():
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = value
    mujoco.mj_forward(model, data)
    obj = model.geom("virtual_object").id
    worst, where = 0.0, ""
    for k in range(data.ncon):
        c = data.contact[k]
        if obj in (c.geom1, c.geom2) and -c.dist > worst:
            other = c.geom2 if c.geom1 == obj else c.geom1
            worst, where = -float(c.dist), model.body(model.geom_bodyid[other]).name
    return worst, where


@dataclass
class Result:
    template: GraspTemplate
    ok: bool
    quality: float
    residual_mm: float
    gap_mm: float
    dip_mm: float
    dip_link: str
    failed: list[str]
    notes: str


def build(spec: Spec, hand: Any = None) -> Result:
    """Shape, place, check and score one template."""
    from dexonomy_core.quality import grasp_quality

    hand = hand or load_hand(HAND)
    q = {**_mid(hand), **BASE, **spec.q_init}
    residual: dict[str, float] = {}
    fixed = {
        k: np.asarray(v, float)
        for k, v in spec.ik.items()
        if v is not None and not isinstance(v, Radial | Opposite)
    }
    radial = {k: v for k, v in spec.ik.items() if isinstance(v, Radial)}
    kps = {k.name: k for k in hand.description.keypoints}
    for _ in range(spec.rounds):
        targets: dict[str, np.ndarray] = {}
        soft = set()
        for k in spec.ik:
            here = _site_root(hand, q, k)
            surface = fixed[k] if k in fixed else spec.shape.project(here)
            if k in radial:
                surface = radial[k].target(spec.shape, here)
            if isinstance(spec.ik[k], Opposite):
                surface = spec.ik[k].target(hand, q, spec.shape)
            elif k not in fixed and residual:
                # after the first round: move the link so that its point nearest the object's
                # core (where its contact goes) lies on the surface, not the keypoint itself
                link = _site(hand, k)[0]
                R, t = link_frames_root(hand, q)[link]
                point, _n = place_contact_on_pad(hand, q, link, spec.shape.core(here))
                c = R @ np.asarray(point) + t
                want = radial[k].target(spec.shape, c) if k in radial else spec.shape.project(c)
                surface = here + want - c
            targets[k] = surface
            if k in kps and spec.align:
                # a second site 1 cm inside the link along the pad normal, placed 1 cm out along
                # the object's surface normal: the pad then faces the object (no tip dipping in)
                kp = kps[k]
                inner = np.asarray(kp.point) - ALIGN_DEPTH * np.asarray(kp.normal)
                out = surface - spec.shape.core(surface)
                out /= np.linalg.norm(out)
                key = f"{kp.link}@{inner[0]},{inner[1]},{inner[2]}"
                targets[key] = surface + ALIGN_DEPTH * out
                soft.add(key)
        q, residual = solve_sites_ik(hand, targets, q, soft=frozenset(soft), limits=spec.limits)
        residual = {k: v for k, v in residual.items() if k not in soft}
    frames = link_frames_root(hand, q)
    contacts, pts, nrm = [], [], []
    for link in spec.contacts:
        _R, t = frames[link]
        # face the core point nearest the link's own contact region (its IK site, else its
        # origin), then refine once from the placed point
        sites = [k for k in spec.ik if _site(hand, k)[0] == link]
        towards = spec.shape.core(_site_root(hand, q, sites[0]) if sites else t)
        point, normal = place_contact_on_pad(hand, q, link, towards)
        R, t = frames[link]
        towards = spec.shape.core(R @ np.asarray(point) + t)
        point, normal = place_contact_on_pad(hand, q, link, towards)
        c = R @ np.asarray(point) + t
        if _misalignment(spec.shape, c, R @ np.asarray(normal)) > 15:
            # a corner of the link (the palm's boxes meet in edges) was nearest: try points
            # beside it and keep the flattest one that still touches the object
            inward = spec.shape.core(c) - c
            inward /= np.linalg.norm(inward)
            e1 = np.cross(inward, [1.0, 0, 0] if abs(inward[0]) < 0.9 else [0, 1.0, 0])
            e1 /= np.linalg.norm(e1)
            e2 = np.cross(inward, e1)

            def score(pn: tuple[list[float], list[float]], R: np.ndarray = R, t: np.ndarray = t) -> float:
                pc = R @ np.asarray(pn[0]) + t
                gap_mm = 1000 * abs(float(spec.shape.sdf(pc)[0]))
                return _misalignment(spec.shape, pc, R @ np.asarray(pn[1])) + 5 * gap_mm

            best = (score((point, normal)), point, normal)
            for d1, d2 in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)):
                for step in (0.004, 0.008):
                    far = c + 0.05 * inward + step * (d1 * e1 + d2 * e2)
                    cand = place_contact_on_pad(hand, q, link, far)
                    sc = score(cand)
                    if sc < best[0]:
                        best = (sc, cand[0], cand[1])
            point, normal = best[1], best[2]
        contacts.append(Contact(link=link, point=np.asarray(point), normal=np.asarray(normal)))
        pts.append(R @ np.asarray(point) + t)
        nrm.append(R @ np.asarray(normal))
    P, N = np.asarray(pts), np.asarray(nrm)
    fingers = {f.name: list(f.links) for f in hand.description.fingers}
    template = GraspTemplate(
        hand=hand.name,
        grasp_type=spec.slug,
        name=spec.name or spec.slug,
        joints=q,
        contacts=tuple(contacts),
        required_groups=required_groups_from_contacts(contacts, fingers, list(hand.description.palm_links)),
    )
    failed = [f"{r.check} {r.subject}: {r.detail}" for r in check_template(hand, template) if not r.ok]
    centre = spec.shape.centre_of(P)
    size = spec.shape.size()
    quality = grasp_quality(P, N, centre, mu=MU, torque_length=size).error
    holds = quality < QUALITY_LIMIT
    gap = float(np.max(np.abs(spec.shape.sdf(P)))) * 1000
    misaligned = max(_misalignment(spec.shape, p, n) for p, n in zip(P, N, strict=True))
    if misaligned > MAX_MISALIGNMENT_DEG:
        failed.append(f"a contact normal is {misaligned:.0f} deg off the object's normal")
    dip, dip_link = dip_depth(hand, q, spec.shape)
    return Result(
        template,
        ok=not failed and holds and dip * 1000 <= DIP_LIMIT_MM and gap <= DIP_LIMIT_MM,
        quality=quality,
        residual_mm=max(residual.values()) * 1000,
        gap_mm=gap,
        dip_mm=dip * 1000,
        dip_link=dip_link,
        failed=failed,
        notes=spec.notes,
    )


# ----------------------------------------------------------------------------- the library

FINGERS = ("ff", "mf", "rf", "lf")
BASE = {"rh_LFJ5": 0.0, "rh_FFJ4": 0.0, "rh_MFJ4": 0.0, "rh_RFJ4": 0.0, "rh_LFJ4": 0.0}
"""Start pose on top of mid-range: the mid-range little-finger cup hits the ring finger."""


def _pads(fingers: str, phalanges: str) -> list[str]:
    """``_pads("ff mf", "distal middle")`` -> keypoint names."""
    return [f"rh_{f}{ph}_pad" for f in fingers.split() for ph in phalanges.split()]


def _links(fingers: str, phalanges: str) -> list[str]:
    return [f"rh_{f}{ph}" for f in fingers.split() for ph in phalanges.split()]


def _curl(fingers: str, j3: float = 1.4, j2: float = 1.2, j1: float = 1.2) -> dict[str, float]:
    """Joint angles that fold fingers away (not in contact)."""
    out: dict[str, float] = {}
    for f in fingers.split():
        F = f.upper()
        out.update({f"rh_{F}J3": j3, f"rh_{F}J2": j2, f"rh_{F}J1": j1, f"rh_{F}J4": 0.0})
    if "lf" in fingers.split():
        out["rh_LFJ5"] = 0.0
    return out


THUMB_AWAY = {"rh_THJ5": 0.0, "rh_THJ4": 0.0, "rh_THJ3": 0.0, "rh_THJ2": 0.0, "rh_THJ1": 0.0}
"""Thumb flat beside the palm, out of the way of the fingers' object."""


def _straight(fingers: str, j3: float = 0.0) -> dict[str, float]:
    out: dict[str, float] = {}
    for f in fingers.split():
        F = f.upper()
        out.update({f"rh_{F}J3": j3, f"rh_{F}J2": 0.0, f"rh_{F}J1": 0.0, f"rh_{F}J4": 0.0})
    return out


SPECS: list[Spec] = []


def _spec(**kw: Any) -> None:
    SPECS.append(Spec(**kw))


# -- pad (precision) grasps on spheres -----------------------------------------------------------

_spec(
    slug="9_palmar_pinch",
    shape=Sphere((0.045, -0.065, 0.115), 0.015),
    ik=dict.fromkeys(["rh_ffdistal_pad", "rh_thdistal_pad"]),
    contacts=["rh_ffdistal", "rh_thdistal"],
    q_init=_curl("mf rf lf"),
    notes="index and thumb pads on a virtual 1.5 cm-radius ball",
)

_spec(
    slug="24_tip_pinch",
    shape=Sphere((0.035, -0.07, 0.11), 0.008),
    ik=dict.fromkeys(["rh_ffdistal_tip", "rh_thdistal_tip"]),
    contacts=["rh_ffdistal", "rh_thdistal"],
    q_init=_curl("mf rf lf"),
    notes="index and thumb tips on a virtual 8 mm-radius bead",
)
_spec(
    slug="14_tripod",
    shape=Sphere((0.03, -0.07, 0.115), 0.02),
    ik=dict.fromkeys(_pads("ff mf th", "distal")),
    contacts=_links("ff mf th", "distal"),
    q_init=_curl("rf lf"),
    notes="index, middle and thumb pads on a virtual 2 cm-radius ball",
)
_spec(
    slug="27_quadpod",
    shape=Sphere((0.015, -0.07, 0.115), 0.025),
    ik=dict.fromkeys(_pads("ff mf rf th", "distal")),
    contacts=_links("ff mf rf th", "distal"),
    q_init=_curl("lf"),
    notes="index, middle, ring and thumb pads on a virtual 2.5 cm-radius ball",
)
_spec(
    slug="13_precision_sphere",
    shape=Sphere((0.0, -0.08, 0.105), 0.045),
    ik=dict.fromkeys(_pads("ff mf rf lf th", "distal")),
    contacts=_links("ff mf rf lf th", "distal"),
    notes="the five distal pads on a virtual 4.5 cm-radius ball",
)
_spec(
    slug="8_prismatic_2_finger",
    shape=Cylinder((0.02, -0.07, 0.11), (1, 0, 0), 0.015),
    ik={
        **dict.fromkeys(_pads("ff mf", "distal"), Radial((0, 0.5, 1))),
        "rh_thdistal_pad": Radial((0, -0.5, -1), 0.0),
    },
    contacts=_links("ff mf th", "distal"),
    q_init=_curl("rf lf"),
    notes="index and middle pads side by side on a virtual 1.5 cm-radius bar across the fingers, thumb opposite",
)
_spec(
    slug="7_prismatic_3_finger",
    shape=Cylinder((0.01, -0.07, 0.11), (1, 0, 0), 0.015),
    ik={
        **dict.fromkeys(_pads("ff mf rf", "distal"), Radial((0, 0.5, 1))),
        "rh_thdistal_pad": Radial((0, -0.5, -1), 0.0),
    },
    contacts=_links("ff mf rf th", "distal"),
    q_init=_curl("lf"),
    notes="index, middle and ring pads side by side on a virtual 1.5 cm-radius bar, thumb opposite",
)
_spec(
    slug="33_inferior_pincer",
    shape=Sphere((0.05, -0.06, 0.09), 0.02),
    ik=dict.fromkeys(_pads("ff th", "distal middle")),
    contacts=_links("ff th", "distal middle"),
    q_init=_curl("mf rf lf"),
    notes="index and thumb, distal and middle phalanges, round a virtual 2 cm-radius ball",
)


# -- power grasps: wraps round bars (axis across the palm, +x) --------------------------------

ALL4 = "ff mf rf lf"
RIM = (("ff", 0.7), ("mf", 0.25), ("rf", -0.25), ("lf", -0.7))
"""Each finger's direction (x of (x, 0, 1)) round a disk's rim, index to little."""
_spec(
    slug="2_small_diameter",
    shape=Cylinder((0.0, -0.032, 0.068), (1, 0, 0), 0.02, half_length=0.05),
    ik=dict.fromkeys(_pads(ALL4, "proximal middle distal")),
    contacts=[*_links(ALL4, "proximal middle distal"), "rh_palm"],
    q_init={**_curl(ALL4, 1.2, 1.2, 0.8), **THUMB_AWAY},
    notes="palm and every phalanx of the four fingers wrapped round a virtual 2 cm-radius bar; thumb free",
)
_spec(
    slug="3_medium_wrap",
    shape=Cylinder((0.0, -0.042, 0.075), (1, 0, 0), 0.03, half_length=0.05),
    ik={
        **dict.fromkeys(_pads(ALL4, "proximal middle distal")),
        "rh_thdistal_pad": Radial((0, -1, -0.5), 0.04),
    },
    contacts=[*_links(ALL4, "proximal middle distal"), "rh_thdistal", "rh_palm"],
    q_init={**_curl(ALL4, 1.0, 1.0, 0.7), "rh_THJ4": 0.8, "rh_THJ5": 0.3, "rh_THJ1": 0.5},
    notes="palm, the four fingers and the thumb tip wrapped round a virtual 3 cm-radius bar (10 cm long)",
)
_spec(
    slug="4_adducted_thumb",
    shape=Cylinder((0.0, -0.037, 0.075), (1, 0, 0), 0.025, half_length=0.045),
    ik={
        **dict.fromkeys(_pads(ALL4, "proximal middle distal")),
        "rh_thdistal_pad": Radial((0, -1, -0.5), 0.035),
    },
    contacts=[*_links(ALL4, "proximal distal"), "rh_lfmetacarpal", "rh_thdistal", "rh_palm"],
    q_init={**_curl(ALL4, 1.0, 1.0, 0.7), "rh_THJ4": 0.5, "rh_THJ5": 0.3, "rh_THJ1": 0.5},
    notes="palm and fingers round a virtual 2.5 cm-radius bar, the adducted thumb pad on its far side",
)


# Light Tool touches the palm (palm opposition, as in the taxonomy), though the reference
# annotation has no palm contact: a handle held off the palm by the fingers alone validated 0 of
# 25 on YCB (it turns 50-80 degrees or slides out under the first pull); with the palm 17 of 28.
def _light_tool(name: str, thumb: Radial, notes: str) -> None:
    """A Light Tool template: palm and the four fingers round a 1.5 cm handle, thumb at ``thumb``."""
    _spec(
        slug="5_light_tool",
        name=name,
        shape=Cylinder((0.0, -0.028, 0.075), (1, 0, 0), 0.015, half_length=0.1),
        ik={**dict.fromkeys(_pads(ALL4, "proximal middle distal")), "rh_thdistal_pad": thumb},
        contacts=[*_links(ALL4, "proximal middle distal"), "rh_thdistal", "rh_palm"],
        q_init={**_curl(ALL4, 1.2, 1.2, 0.8), "rh_THJ4": 0.5, "rh_THJ5": 0.3, "rh_THJ1": 0.5},
        notes=notes,
    )


_light_tool(
    "5_light_tool",
    Radial((0, -1, -1), 0.065),
    "palm and the four fingers round a virtual 1.5 cm-radius handle, the adducted thumb pad on it beyond the index",
)
_light_tool(
    "5_light_tool_thumb_far",
    Radial((0, -1, 0), 0.08),
    "as 5_light_tool, the thumb pad further out along the handle, on its far side",
)
_spec(
    slug="15_fixed_hook",
    shape=Cylinder((0.0, -0.025, 0.072), (1, 0, 0.15), 0.012, half_length=0.065),
    ik={
        **dict.fromkeys(_pads(ALL4, "proximal middle distal")),
        "rh_thmiddle_pad": Radial((0, -1, -0.5), 0.06),
    },
    contacts=[*_links(ALL4, "proximal middle distal"), "rh_thmiddle", "rh_palm"],
    q_init={**_curl(ALL4, 1.2, 1.2, 0.8), "rh_THJ4": 0.5, "rh_THJ5": 0.3, "rh_THJ1": 0.5},
    notes="the four fingers hooked round a virtual 1.2 cm-radius handle against the palm, thumb middle phalanx on it",
)
_spec(
    slug="30_palmar",
    shape=Cylinder((0.0, -0.045, 0.07), (1, 0, 0), 0.03, half_length=0.06),
    ik={
        **dict.fromkeys(_pads(ALL4, "proximal middle distal")),
        "rh_thdistal_pad": Radial((0, -1, -1), 0.055),
        "rh_thmiddle_pad": Radial((0, -0.3, -1), 0.055),
    },
    contacts=[*_links(ALL4, "proximal middle distal"), "rh_thdistal", "rh_thmiddle", "rh_palm"],
    q_init={**_curl(ALL4, 0.8, 0.8, 0.6), "rh_THJ4": 0.4, "rh_THJ5": 0.2, "rh_THJ1": 0.3},
    notes="a virtual 3 cm-radius body pressed into the palm by every phalanx of the four fingers, "
    "the adducted thumb's distal and middle phalanges along the index side",
)
_spec(
    slug="26_sphere_4_finger",
    shape=Sphere((0.0, -0.052, 0.085), 0.04),
    ik=dict.fromkeys([*_pads(ALL4, "proximal middle distal"), "rh_thdistal_pad", "rh_thmiddle_pad"]),
    contacts=[*_links(ALL4, "proximal middle distal"), "rh_thdistal", "rh_thmiddle", "rh_palm"],
    q_init=_curl(ALL4, 0.9, 0.9, 0.6),
    notes="palm, the four fingers and the thumb round a virtual 4 cm-radius ball",
)
_spec(
    slug="28_sphere_3_finger",
    shape=Sphere((0.012, -0.045, 0.08), 0.033),
    ik=dict.fromkeys([*_pads("ff mf rf", "proximal middle distal"), "rh_thdistal_pad", "rh_thmiddle_pad"]),
    contacts=[*_links("ff mf rf", "proximal middle distal"), "rh_thdistal", "rh_thmiddle", "rh_palm"],
    q_init={**_curl("ff mf rf", 0.9, 0.9, 0.6), **_curl("lf", 1.5, 1.5, 1.0)},
    notes="palm, index, middle, ring and thumb round a virtual 3.3 cm-radius ball; little finger folded",
)
_spec(
    slug="11_power_sphere",
    shape=Sphere((0.0, -0.07, 0.085), 0.045),
    ik=dict.fromkeys([*_pads(ALL4, "middle distal"), "rh_thdistal_pad", "rh_thmiddle_pad"]),
    contacts=[*_links(ALL4, "middle distal"), "rh_thdistal", "rh_thmiddle"],
    q_init=_curl(ALL4, 0.7, 0.9, 0.6),
    notes="middle and distal phalanges of every finger and the thumb round a virtual 4.5 cm-radius ball",
)
_spec(
    slug="10_power_disk",
    shape=Disk((0.006, -0.03, 0.096), (0, 1, 0), 0.042, 0.018),
    ik={
        **dict.fromkeys(_pads(ALL4, "middle distal")),
        "rh_thdistal_pad": Radial((1, 0, 0)),
        "rh_thmiddle_pad": None,
    },
    contacts=[*_links(ALL4, "middle distal"), "rh_thdistal", "rh_thmiddle", "rh_palm"],
    q_init={
        **_curl(ALL4, 0.0, 1.5, 0.3),
        "rh_THJ5": 0.75,
        "rh_THJ4": 0.6,
        "rh_THJ3": 0.0,
        "rh_THJ2": -0.35,
        "rh_THJ1": 1.3,
    },
    limits={"rh_FFJ4": (-0.349, 0.0), "rh_LFJ4": (-0.349, 0.0)},
    notes="a virtual puck (4.2 cm radius, 3.6 cm thick) on the palm, fingers hooked over its rim, thumb on its side",
)
_spec(
    slug="12_precision_disk",
    shape=Disk((0.002, -0.06, 0.088), (0, 1, 0), 0.045, 0.02),
    ik=dict.fromkeys([*_pads("ff mf rf lf th", "distal"), "rh_thmiddle_pad"]),
    contacts=[*_links("ff mf rf lf th", "distal"), "rh_thmiddle"],
    q_init=_curl(ALL4, 0.6, 0.9, 0.6),
    notes="five pads and the thumb middle phalanx round the rim of a virtual disk (4.5 cm radius, 4 cm thick)",
)

# -- side (intermediate) grasps: plates, sticks and pens --------------------------------------

INDEX_SIDE = "rh_ffmiddle@0.009,0,0.0125"  # radial side of the index middle phalanx
_spec(
    slug="16_lateral",
    shape=Plate((0.045, -0.046, 0.103), (1, 0, 0), 0.002, half_extent=0.012),
    # the thumb pad faces -x only in a small part of its workspace (found by sampling its joints):
    # the index middle phalanx is brought there, the pad pinches from the other side
    ik={INDEX_SIDE: (0.043, -0.046, 0.103), "rh_thdistal_pad": (0.047, -0.046, 0.103)},
    contacts=["rh_ffmiddle", "rh_thdistal"],
    q_init={
        **_curl("ff", 1.0, 1.2, 0.6),
        **_curl("mf rf lf", 1.2, 1.4, 1.0),
        "rh_THJ5": 0.75,
        "rh_THJ4": 0.6,
        "rh_THJ3": 0.0,
        "rh_THJ2": -0.35,
        "rh_THJ1": 1.3,
    },
    notes="thumb pad pressing a virtual 4 mm card (a key) on the radial side of the index middle phalanx",
)
_spec(
    slug="23_adduction_grip",
    shape=Cylinder((0.022, -0.005, 0.165), (0, 1, 0), 0.006),
    ik=dict.fromkeys(
        [
            "rh_ffmiddle@-0.009,0,0.0125",
            "rh_ffdistal@-0.008,-0.002,0.012",
            "rh_mfmiddle@0.009,0,0.0125",
            "rh_mfdistal@0.008,-0.002,0.012",
        ]
    ),
    contacts=_links("ff mf", "middle distal"),
    q_init={**_straight("ff mf", 0.1), **_curl("rf lf"), **THUMB_AWAY},
    notes="a virtual 6 mm-radius stick (a cigarette) between the sides of the index and middle fingers",
)
_spec(
    slug="25_lateral_tripod",
    shape=Cylinder((0.034, -0.05, 0.095), (0, 1, 0), 0.01, half_length=0.015),
    ik={
        "rh_mfmiddle@0.009,0,0.0125": Radial((-1, 0, 0)),
        "rh_ffdistal_pad": Radial((0, 0, 1)),
        "rh_thdistal_pad": Radial((1, 0, 0)),
    },
    contacts=["rh_mfmiddle", "rh_ffdistal", "rh_thdistal"],
    q_init={
        **_curl("ff", 0.6, 1.2, 0.6),
        **_curl("mf", 1.0, 1.2, 0.6),
        **_curl("rf lf", 1.2, 1.4, 1.0),
        "rh_THJ5": 0.75,
        "rh_THJ4": 0.6,
        "rh_THJ3": 0.0,
        "rh_THJ2": -0.35,
        "rh_THJ1": 1.3,
    },
    notes="a virtual 1 cm-radius, 3 cm-long peg pressed by the thumb pad on the radial side of the middle finger's "
    "middle phalanx, the index pad on top",
)
_spec(
    slug="20_writing_tripod",
    shape=Cylinder((0.034, -0.05, 0.095), (0.3, 0.8, -0.3), 0.006, half_length=0.08),
    ik={
        "rh_mfmiddle@0.009,0,0.0125": Radial((-1, 0, 0)),
        "rh_ffdistal_pad": Radial((0, 0, 1)),
        "rh_thdistal_pad": Radial((1, 0, 0)),
    },
    contacts=["rh_mfmiddle", "rh_ffdistal", "rh_thdistal", "rh_palm"],
    q_init={
        **_curl("ff", 0.6, 1.2, 0.6),
        **_curl("mf", 1.0, 1.2, 0.6),
        **_curl("rf lf", 1.2, 1.4, 1.0),
        "rh_THJ5": 0.75,
        "rh_THJ4": 0.6,
        "rh_THJ3": 0.0,
        "rh_THJ2": -0.35,
        "rh_THJ1": 1.3,
    },
    notes="a virtual pen (6 mm radius) on the radial side of the middle finger's middle phalanx, index pad "
    "on top, thumb pad opposite, its back resting on the palm by the index knuckle",
)
_spec(
    slug="21_tripod_variation",
    # Feix's chopstick grasp rests the stick on the web of the hand too; on the Shadow the ring
    # pad cannot reach a stick laid through the thumb-index web (it meets the middle finger), so
    # the stick is held by the four pads alone, tilted towards the palm
    shape=Cylinder((0.01, -0.065, 0.115), (1, 0.3, 0), 0.005, half_length=0.1),
    ik={
        **dict.fromkeys(_pads("ff mf rf", "distal"), Radial((0, 0.5, 1))),
        "rh_thdistal_pad": Radial((0, -0.5, -1), 0.0),
    },
    contacts=_links("ff mf rf th", "distal"),
    q_init=_curl("lf"),
    notes="a virtual chopstick (5 mm radius) on the index, middle and ring pads against the thumb pad; no palm contact",
)
_spec(
    slug="29_stick",
    shape=Cylinder((-0.01, -0.025, 0.07), (1, 0, 0.2), 0.013, half_length=0.06),
    ik={
        **dict.fromkeys([*_pads("mf rf lf", "proximal middle distal"), "rh_ffproximal_pad"]),
        "rh_thdistal_pad": Radial((0, -1, -0.5), 0.06),
    },
    contacts=[
        *_links("mf rf lf", "proximal middle distal"),
        "rh_ffproximal",
        "rh_lfmetacarpal",
        "rh_thdistal",
        "rh_palm",
    ],
    q_init={
        **_curl("mf rf lf", 1.2, 1.3, 0.9),
        **_curl("ff", 0.8, 0.3, 0.2),
        "rh_THJ4": 0.5,
        "rh_THJ5": 0.3,
        "rh_THJ1": 0.5,
    },
    notes="a virtual 1.3 cm-radius stick wrapped by middle, ring and little against the palm, index proximal and thumb on it",
)
_spec(
    slug="32_ventral",
    shape=Cylinder((0.0, -0.022, 0.065), (1, 0, 0.3), 0.01, half_length=0.06),
    ik={
        **dict.fromkeys([*_pads("mf rf lf", "distal"), "rh_ffmiddle_pad"]),
        "rh_thdistal_pad": Radial((0, -1, -0.5), 0.06),
    },
    contacts=[*_links("mf rf lf", "distal"), "rh_ffmiddle", "rh_lfmetacarpal", "rh_thdistal", "rh_palm"],
    q_init={**_curl("ff mf rf lf", 1.5, 1.5, 1.2), "rh_THJ4": 0.5, "rh_THJ5": 0.3, "rh_THJ1": 0.5},
    notes="a virtual 1 cm-radius stick pressed on the palm by the fingertips, index middle phalanx and thumb on it",
)
_spec(
    slug="31_ring",
    shape=Cylinder((0.032, -0.032, 0.085), (1, 0, 0), 0.02, half_length=0.035),
    ik=dict.fromkeys(
        [*_pads("ff", "proximal middle distal"), "rh_mfproximal_pad", "rh_thdistal_pad", "rh_thmiddle_pad"]
    ),
    contacts=[
        *_links("ff", "proximal middle distal"),
        "rh_mfproximal",
        "rh_thdistal",
        "rh_thmiddle",
        "rh_palm",
    ],
    q_init={**_curl("ff", 1.0, 1.0, 0.7), **_curl("mf", 0.6, 0.0, 0.0), **_curl("rf lf", 1.5, 1.5, 1.0)},
    notes="index and thumb ringed round a virtual 2 cm-radius bar against the palm, middle proximal phalanx beside",
)
_spec(
    slug="22_parallel_extension",
    shape=Plate((-0.01, -0.085, 0.076), (0, 0, 1), 0.01),
    ik=dict.fromkeys([*_pads(ALL4, "middle distal"), "rh_thdistal_pad", "rh_thmiddle_pad"]),
    contacts=[*_links(ALL4, "middle distal"), "rh_thdistal", "rh_thmiddle"],
    q_init={**_curl(ALL4, 1.5, 0.05, 0.05), "rh_THJ4": 1.2, "rh_THJ5": 0.3, "rh_THJ1": 0.3},
    notes="a virtual 2 cm-thick board under the straight fingers (flexed at the knuckles), thumb beneath; no palm contact (the Shadow thumb pad cannot face the palm)",
)
_spec(
    slug="18_extension_type",
    shape=Plate((-0.01, -0.085, 0.076), (0, 0, 1), 0.01),
    ik=dict.fromkeys([*_pads(ALL4, "distal"), "rh_thdistal_pad", "rh_thmiddle_pad"]),
    contacts=[*_links(ALL4, "distal"), "rh_thdistal", "rh_thmiddle"],
    q_init={**_curl(ALL4, 1.2, 0.4, 0.3), "rh_THJ4": 1.2, "rh_THJ5": 0.3, "rh_THJ1": 0.3},
    notes="a virtual 2 cm-thick plate under the four distal pads (distal joints straight), thumb beneath; "
    "no palm contact (the Shadow thumb pad cannot face the palm)",
)
_spec(
    slug="17_index_finger_extension",
    shape=Cylinder((0.0, -0.032, 0.07), (1, 0, 0), 0.018, half_length=0.08),
    ik={
        **dict.fromkeys([*_pads("mf rf lf", "proximal distal"), "rh_ffdistal_pad"]),
        "rh_thdistal_pad": Radial((0, -1, -0.5), 0.06),
    },
    contacts=[
        *_links("mf rf lf", "proximal distal"),
        "rh_ffdistal",
        "rh_lfmetacarpal",
        "rh_thdistal",
        "rh_palm",
    ],
    q_init={
        **_curl("mf rf lf", 1.1, 1.1, 0.8),
        **_straight("ff", 1.0),
        "rh_THJ4": 0.5,
        "rh_THJ5": 0.3,
        "rh_THJ1": 0.5,
    },
    notes="a virtual 1.8 cm-radius handle wrapped by middle, ring and little against the palm; the index, "
    "kept straight at its middle and distal joints, presses its pad on the handle (Shadow's index cannot lie "
    "along a handle its neighbours wrap, so only its distal phalanx touches)",
)
_spec(
    slug="19_distal_type",
    # scissors: one handle clamped in the crook of the middle and ring fingers (between their
    # proximal and distal phalanges), index middle phalanx on it, the thumb's middle phalanx
    # under its far end; the Shadow little finger is too short to reach the tilted handle
    shape=Cylinder((0.0, -0.022, 0.125), (1, 0, -0.4), 0.007, half_length=0.06),
    ik=dict.fromkeys([*_pads("mf rf", "proximal distal"), "rh_ffmiddle_pad", "rh_thmiddle_pad"]),
    contacts=[*_links("mf rf", "proximal distal"), "rh_ffmiddle", "rh_thmiddle"],
    q_init={
        **_curl("mf rf", 0.3, 1.5, 1.2),
        **_curl("lf", 1.5, 1.5, 1.2),
        **_curl("ff", 0.3, 1.5, 0.3),
        "rh_THJ4": 1.0,
        "rh_THJ5": 0.3,
        "rh_THJ1": 0.0,
    },
    limits={"rh_THJ1": (-0.262, 0.2), "rh_FFJ4": (-0.349, 0.0)},
    notes="a virtual 7 mm-radius scissors handle clamped between the proximal and distal phalanges of the "
    "middle and ring fingers, index and thumb middle phalanges on it; little finger folded",
)


REGISTRY: dict[str, Spec] = {}


def _shift(shape: Shape, d: np.ndarray) -> Shape:
    import dataclasses

    if isinstance(shape, Sphere):
        return dataclasses.replace(shape, centre=tuple(float(x) for x in shape.c + d))
    return dataclasses.replace(shape, point=tuple(float(x) for x in np.asarray(shape.point) + d))


def search(spec: Spec, hand: Any, step: float) -> None:
    """Authoring aid: try the virtual object shifted on a 3x3x3 grid of ``step`` metres and print
    the best shift (the one to write into the spec)."""
    import dataclasses
    import itertools

    best = None
    for d in itertools.product((-step, 0.0, step), repeat=3):
        r = build(dataclasses.replace(spec, shape=_shift(spec.shape, np.asarray(d))), hand)
        score = (0 if r.ok else 1000) + r.dip_mm + r.gap_mm + r.residual_mm + (0 if r.quality < 1e-3 else 100)
        if best is None or score < best[0]:
            best = (score, d, r)
    assert best is not None
    score, d, r = best
    print(
        f"   best shift {d}: ok {r.ok} q_err {r.quality:.1e} dip {r.dip_mm:.1f} gap {r.gap_mm:.1f} {r.failed}"
    )
    print("   shape", _shift(spec.shape, np.asarray(d)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default=None, help="comma-separated slugs / names")
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--search", type=float, default=0.0, help="authoring aid: grid step (m)")
    args = ap.parse_args()
    only = set(args.only.split(",")) if args.only else None
    hand = load_hand(HAND)
    rows = []
    for spec in SPECS:
        name = spec.name or spec.slug
        if only and name not in only and spec.slug not in only:
            continue
        if args.search:
            search(spec, hand, args.search)
            continue
        r = build(spec, hand)
        print(
            f"{'OK ' if r.ok else 'BAD'} {name:28s} q_err {r.quality:.1e} ik {r.residual_mm:.1f} mm"
            f" gap {r.gap_mm:.1f} mm dip {r.dip_mm:.1f} mm ({r.dip_link}) groups"
            f" {','.join(g.name for g in r.template.required_groups)}"
        )
        for f in r.failed:
            print("     ", f)
        rows.append(r)
        if r.ok and not args.dry_run:
            out = ROOT / f"{name}.yaml"
            out.write_text(
                "# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.\n"
                + template_to_yaml(r.template, notes=r.notes)
            )
    print(f"{sum(r.ok for r in rows)}/{len(rows)} kept")


Builder = Callable[[], Result]

if __name__ == "__main__":
    main()
