"""Reference grasp-quality problems: derived known answers and seeded random problems.

Every solver (dense or batched, any backend) must pass the same suite (the qpsolvers habit of
reference problems with known answers). Each :class:`KnownCase` states its derivation; random
problems come from :func:`random_problems` with a seed.

Derivations used below (λ = 1, cap 1, g = 0 unless noted; ``R`` = the sphere radius):

* **Antipodal pair** on a sphere, inward normals ``∓x``: half the unit normal force at each
  contact cancels exactly and the normals pass through the centre, so e = 0 for *every*
  μ ≥ 0, torsional friction included or not. Under the g = 0 metric torsional friction is not
  needed here: the metric asks for a non-trivial self-balanced set of contact forces, not for
  resistance to every disturbance.
* **Antipodal pair under a twist** ``g = (0, 0, 0, τ, 0, 0)`` about the contact axis: only the
  torsional edges make torque about x (tangential forces at ``±R x`` make torque ⟂ x), at most
  ``mu_r`` per newton of normal force, and at most 2 N in total (cap 1 per contact), so
  e = (max(0, |τ| − 2 mu_r) / L)². Here torsional friction decides, and the cap is active.
* **Two contacts φ apart** on a great circle, inward normals: every primitive's force component
  along the bisector is at most ``−(cos(φ/2) − μ sin(φ/2))`` per newton (4-edge pyramid, tangent
  ``d`` in the plane), the symmetric solution reaches that bound with zero torque, so
  e = max(0, cos(φ/2) − μ sin(φ/2))². Frictionless this is (1 + cos φ)/2.
* **Three contacts 120° apart** in a plane, inward normals: unit normals sum to 0, e = 0.
* **One flat face**: every contact has normal +z, so every primitive has f_z = 1 and
  ``F_z`` = total normal = λ: e ≥ λ², reached by equal normal forces at symmetric points: e = 1.
* **Offset pair** (box faces ``x = ±a`` at heights ``±b``, inward normals ``∓x``): the normal
  forces form a couple about z. Per newton of normal force every primitive of either contact
  has torque_z = b ∓ a f_y ≥ b − μ a, so e ≥ ((b − μ a) / L)², reached by half a newton at each
  contact on the edges tilted by ∓μ along y (forces cancel, τ_x = τ_y = 0):
  e = (max(0, b − μ a) / L)², zero iff μ ≥ b/a (Nguyen's two-finger condition).
* **Single contact**, frictionless: e = 1 + |r × n|² / L².
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Problem:
    """One grasp-quality QP.

    Attributes:
        points: ``(m, 3)`` contact points, metres, object frame.
        normals: ``(m, 3)`` inward normals, object frame.
        centre: ``(3,)`` torque reference, metres.
        mu: ``(mu_tangential, mu_torsional)``.
        torque_length: metres.
        g: ``(6,)`` required wrench (N, N·m), or None for the metric.
    """

    points: np.ndarray
    normals: np.ndarray
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))
    mu: tuple[float, float] = (0.2, 0.001)
    torque_length: float = 1.0
    g: np.ndarray | None = None

    @property
    def m(self) -> int:
        """Number of contacts."""
        return int(self.points.shape[0])


@dataclass(frozen=True)
class KnownCase:
    """A problem with a derived answer (see the module docstring).

    Attributes:
        name: short id.
        problem: the QP.
        expected: the exact optimal e, or None when only a bound is known.
        lower_bound: a proven lower bound on e (0 when none).
        positive: the optimum is known to be strictly positive.
    """

    name: str
    problem: Problem
    expected: float | None
    lower_bound: float = 0.0
    positive: bool = False


def _circle(angles_deg: list[float], radius: float) -> tuple[np.ndarray, np.ndarray]:
    a = np.deg2rad(np.asarray(angles_deg, dtype=np.float64))
    p = radius * np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)
    return p, -p / radius


def known_cases() -> list[KnownCase]:
    """The derived cases of the module docstring, with their expected e."""
    cases: list[KnownCase] = []
    radius = 0.05
    p, n = _circle([0.0, 180.0], radius)
    for mu in [(0.0, 0.0), (0.2, 0.0), (0.2, 0.001), (0.6, 0.02)]:
        cases.append(KnownCase(f"antipodal_mu{mu[0]}_{mu[1]}", Problem(p, n, mu=mu), 0.0))
    for tau, mu_r, length in [(0.05, 0.01, 1.0), (0.05, 0.01, 0.1), (0.015, 0.01, 1.0), (0.03, 0.0, 0.05)]:
        g = np.array([0.0, 0.0, 0.0, tau, 0.0, 0.0])
        expected = (max(0.0, abs(tau) - 2 * mu_r) / length) ** 2
        prob = Problem(p, n, mu=(0.5, mu_r), torque_length=length, g=g)
        cases.append(KnownCase(f"antipodal_twist_tau{tau}_mur{mu_r}_L{length}", prob, expected))
    for angle, mu_t in [(90.0, 0.0), (60.0, 0.0), (90.0, 0.5), (120.0, 0.3), (90.0, 1.2)]:
        p2, n2 = _circle([-angle / 2, angle / 2], radius)
        half = math.radians(angle / 2)
        expected = max(0.0, math.cos(half) - mu_t * math.sin(half)) ** 2
        cases.append(KnownCase(f"pair_{angle:g}deg_mu{mu_t}", Problem(p2, n2, mu=(mu_t, 0.001)), expected))
    p3, n3 = _circle([0.0, 120.0, 240.0], radius)
    for mu in [(0.0, 0.0), (0.2, 0.001)]:
        cases.append(KnownCase(f"tripod_120deg_mu{mu[0]}", Problem(p3, n3, mu=mu), 0.0))
    a, h = 0.03, 0.04
    pf = np.array([[a, 0.0, -h], [-a, 0.0, -h], [0.0, a, -h], [0.0, -a, -h]])
    nf = np.tile([0.0, 0.0, 1.0], (4, 1))
    for mu, length in [((0.2, 0.001), 1.0), ((1.0, 0.02), 0.05)]:
        cases.append(
            KnownCase(f"flat_face_mu{mu[0]}_L{length}", Problem(pf, nf, mu=mu, torque_length=length), 1.0)
        )
    a, b = 0.05, 0.01
    po = np.array([[a, b, 0.0], [-a, -b, 0.0]])
    no = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    for mu_t, length in [(0.25, 1.0), (0.21, 0.05), (0.15, 1.0), (0.15, 0.05), (0.0, 0.05), (0.1, 0.01)]:
        expected = (max(0.0, b - mu_t * a) / length) ** 2
        prob = Problem(po, no, mu=(mu_t, 0.01), torque_length=length)
        cases.append(KnownCase(f"offset_pair_mu{mu_t}_L{length}", prob, expected, positive=expected > 0))
    ps = np.array([[0.03, 0.04, 0.0]])
    ns = np.array([[0.0, 0.0, 1.0]])
    for length in [1.0, 0.05]:
        r_cross_n = np.cross(ps[0], ns[0])
        expected = 1.0 + float(r_cross_n @ r_cross_n) / length**2
        cases.append(
            KnownCase(
                f"single_contact_L{length}", Problem(ps, ns, mu=(0.0, 0.0), torque_length=length), expected
            )
        )
    rng = np.random.default_rng(7)
    theta = np.pi - rng.uniform(0.0, 0.6, size=8)
    phi = rng.uniform(0.0, 2 * np.pi, size=8)
    ph = radius * np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=1)
    nh = -ph / radius
    mu_h = 0.2
    nz = nh[:, 2]
    bound = float(max(0.0, np.min(nz - mu_h * np.sqrt(1.0 - nz**2))) ** 2)
    cases.append(
        KnownCase("one_sided_cap", Problem(ph, nh, mu=(mu_h, 0.001)), None, lower_bound=bound, positive=True)
    )
    return cases


def random_problems(
    count: int,
    m_min: int = 2,
    m_max: int = 20,
    seed: int = 0,
) -> list[Problem]:
    """Seeded random metric problems (g = 0) of ``m_min``–``m_max`` contacts.

    A mix, so that both e = 0 and e > 0 occur: contacts on a sphere (radius 2–20 cm) with
    inward normals tilted by noise, some with normals biased to one side, random friction
    ``mu_t`` ∈ [0, 1], ``mu_r`` ∈ [0, 0.03] m, torque length 1 m or the radius, centre offset
    up to 2 cm.

    Args:
        count: number of problems.
        m_min: fewest contacts (≥ 1).
        m_max: most contacts.
        seed: RNG seed; the same seed gives the same problems.

    Returns:
        A list of :class:`Problem`.
    """
    rng = np.random.default_rng(seed)
    out: list[Problem] = []
    for _ in range(count):
        m = int(rng.integers(m_min, m_max + 1))
        radius = float(rng.uniform(0.02, 0.2))
        dirs = rng.normal(size=(m, 3))
        kind = rng.integers(0, 3)
        if kind == 2:  # one-sided: contacts mostly on the lower half
            dirs[:, 2] = -np.abs(dirs[:, 2]) - 0.3
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        points = radius * dirs
        noise = float(rng.choice([0.0, 0.2, 0.6]))
        normals = -dirs + noise * rng.normal(size=(m, 3))
        bad = np.linalg.norm(normals, axis=1) < 1e-3
        normals[bad] = -dirs[bad]
        mu = (float(rng.uniform(0.0, 1.0)), float(rng.uniform(0.0, 0.03)))
        length = 1.0 if rng.random() < 0.5 else radius
        centre = rng.uniform(-0.02, 0.02, size=3)
        out.append(Problem(points, normals, centre, mu, length))
    return out


def pad(problems: list[Problem], m: int | None = None) -> dict[str, np.ndarray]:
    """Stack problems into padded batch arrays for the batched solver.

    Args:
        problems: metric problems (their ``g`` is ignored).
        m: padded contact count (default the largest).

    Returns:
        ``points (N, m, 3)``, ``normals (N, m, 3)``, ``centre (N, 3)``, ``mu (N, 2)``,
        ``torque_length (N,)``, ``mask (N, m)``; padding holds NaN points and zero normals.
    """
    m = max(pr.m for pr in problems) if m is None else m
    count = len(problems)
    points = np.full((count, m, 3), np.nan)
    normals = np.zeros((count, m, 3))
    mask = np.zeros((count, m), dtype=bool)
    for b, pr in enumerate(problems):
        points[b, : pr.m] = pr.points
        normals[b, : pr.m] = pr.normals
        mask[b, : pr.m] = True
    return {
        "points": points,
        "normals": normals,
        "centre": np.stack([pr.centre for pr in problems]),
        "mu": np.array([pr.mu for pr in problems], dtype=np.float64),
        "torque_length": np.array([pr.torque_length for pr in problems], dtype=np.float64),
        "mask": mask,
    }
