"""Contact frames and the primitive wrench basis of the grasp-quality QP (paper §III, METHOD.md §3).

Every contact i has a point ``p_i`` and an *inward* unit normal ``n_i`` (pointing into the
object), both in the object frame. Its friction cone is approximated by a 4-edge pyramid plus
two torsional edges, giving 6 primitive wrenches per contact. Each primitive carries exactly one
unit of normal force, so the sum of a contact's 6 non-negative weights is its normal force:

======  =================================  ===========================================
edge    force (N)                          torque about ``centre`` (N·m), before scaling
======  =================================  ===========================================
0       ``n + mu_t d``                     ``r × (n + mu_t d)``
1       ``n − mu_t d``                     ``r × (n − mu_t d)``
2       ``n + mu_t c``                     ``r × (n + mu_t c)``
3       ``n − mu_t c``                     ``r × (n − mu_t c)``
4       ``n``                              ``r × n + mu_r n``   (twist about +n)
5       ``n``                              ``r × n − mu_r n``   (twist about −n)
======  =================================  ===========================================

with ``r = p − centre``, ``mu_t`` the tangential (Coulomb) coefficient (dimensionless) and
``mu_r`` the torsional coefficient, a *length* in metres as in MuJoCo (torsional moment =
``mu_r`` × normal force). The tangents satisfy ``n = d × c`` as in the paper.

Torque scaling: every torque row is divided by ``torque_length`` (metres). The default 1.0
keeps the paper's unnormalised form (forces in N, torques in N·m, e in N² + (N·m)²), the units
in which the reference thresholds (0.01 at μ = 0.2/0.001, 0.001 at μ = 0.6/0.02) are quoted.
Because object-frame lever arms are 5–20 cm, torque imbalance then weighs ~25–400× less than
force imbalance; pass ``torque_length = s`` (the object's half-diagonal in metres) for a
scale-invariant metric in which a torque residual counts like a force residual at lever ``s``.

Only NumPy is imported here: this module runs wherever the batched solver runs.
"""

from __future__ import annotations

import numpy as np

from dexonomy_core.errors import ConfigError

EDGES_PER_CONTACT = 6
"""Primitive wrenches per contact: 4 pyramid edges and 2 torsional edges."""


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis, broadcasting (much faster than ``np.cross`` on small
    arrays)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def check_friction(mu: tuple[float, float] | list[float] | np.ndarray) -> tuple[float, float]:
    """Validate a friction pair.

    Args:
        mu: ``(mu_tangential, mu_torsional)``; dimensionless and metres, both ≥ 0.

    Returns:
        The pair as two Python floats.

    Raises:
        ConfigError: when the pair is malformed or negative.
    """
    values = np.asarray(mu, dtype=np.float64).reshape(-1)
    if values.shape != (2,) or not np.all(np.isfinite(values)) or np.any(values < 0):
        raise ConfigError(
            f"friction {mu!r} is not a pair of non-negative numbers",
            "pass mu=(mu_tangential, mu_torsional), e.g. (0.2, 0.001)",
        )
    return float(values[0]), float(values[1])


def unit_normals(normals: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
    """Normalise normals, rejecting zero or non-finite ones where the mask is true.

    Args:
        normals: ``(..., 3)`` float, inward contact normals, object frame.
        mask: ``(...)`` bool, which contacts are real; masked-out rows may hold anything and
            come back as ``(0, 0, 1)``.

    Returns:
        ``(..., 3)`` float64 unit normals.

    Raises:
        ConfigError: when a real contact's normal is zero, NaN or infinite.
    """
    n = np.asarray(normals, dtype=np.float64)
    keep = np.ones(n.shape[:-1], dtype=bool) if mask is None else np.asarray(mask, dtype=bool)
    length = np.linalg.norm(n, axis=-1)
    bad = keep & ~(np.isfinite(length) & (length > 1e-12))
    if np.any(bad):
        where = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ConfigError(
            f"contact normal at index {where} is zero or not finite",
            "give every real contact a finite non-zero normal, or mark it invalid in the mask",
        )
    safe = np.where(keep[..., None], n, np.array([0.0, 0.0, 1.0]))
    safe_len = np.where(keep, length, 1.0)
    return safe / safe_len[..., None]


def tangent_frames(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit tangents per normal, with ``n = d × c``.

    ``d`` is ``n × a`` normalised, where ``a`` is the coordinate axis least aligned with ``n``
    (first such axis on ties), so the frame is a deterministic function of ``n``.

    Args:
        normals: ``(..., 3)`` float64 unit normals.

    Returns:
        ``(d, c)``, each ``(..., 3)`` float64 unit vectors orthogonal to ``n`` and each other.
    """
    n = np.asarray(normals, dtype=np.float64)
    axis = np.argmin(np.abs(n), axis=-1)
    helper = np.zeros_like(n)
    np.put_along_axis(helper, axis[..., None], 1.0, axis=-1)
    d = _cross(n, helper)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    c = _cross(n, d)
    return d, c


def friction_arrays(
    mu: tuple[float, float] | np.ndarray, torque_length: float | np.ndarray, batch_shape: tuple[int, ...]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Broadcast friction and torque length to a batch, validating them.

    Args:
        mu: ``(2,)`` or ``(*batch_shape, 2)``: ``(mu_tangential, mu_torsional)``, ≥ 0.
        torque_length: scalar or ``batch_shape`` array, metres, > 0.
        batch_shape: the leading (grasp) dimensions.

    Returns:
        ``(mu_t, mu_r, torque_length)``, each a float64 array of ``batch_shape``.

    Raises:
        ConfigError: on negative, non-finite or mis-shaped values.
    """
    mu_arr = np.asarray(mu, dtype=np.float64)
    length = np.asarray(torque_length, dtype=np.float64)
    try:
        if mu_arr.ndim == 0 or mu_arr.shape[-1] != 2:
            raise ValueError("friction needs a last axis of 2")
        mu_b = np.broadcast_to(mu_arr, (*batch_shape, 2))
        length_b = np.broadcast_to(length, batch_shape)
    except ValueError as exc:
        raise ConfigError(
            f"friction {mu_arr.shape} / torque_length {length.shape} do not fit batch {batch_shape}",
            "pass mu as (2,) or (N, 2) and torque_length as a scalar or (N,)",
        ) from exc
    if not np.all(np.isfinite(mu_b)) or np.any(mu_b < 0):
        raise ConfigError(
            "friction coefficients must be finite and non-negative",
            "pass mu=(mu_tangential, mu_torsional), e.g. (0.2, 0.001)",
        )
    if not np.all(np.isfinite(length_b)) or np.any(length_b <= 0):
        raise ConfigError("torque_length must be a positive length", "pass metres (1.0 = no normalisation)")
    return mu_b[..., 0], mu_b[..., 1], length_b


def primitive_wrenches(
    points: np.ndarray,
    normals: np.ndarray,
    centre: np.ndarray | tuple[float, float, float] = (0.0, 0.0, 0.0),
    mu: tuple[float, float] | np.ndarray = (0.2, 0.001),
    torque_length: float | np.ndarray = 1.0,
    mask: np.ndarray | None = None,
) -> np.ndarray:
    """The 6 primitive wrenches of every contact (see the module table).

    Args:
        points: ``(..., m, 3)`` float, contact points, metres, object frame.
        normals: ``(..., m, 3)`` float, inward normals, object frame (normalised here).
        centre: ``(..., 3)`` or ``(3,)`` float, the torque reference point, metres, object frame.
        mu: ``(2,)`` or ``(..., 2)``: ``(mu_tangential, mu_torsional)``, dimensionless and metres.
        torque_length: scalar or ``(...)``, metres; torque rows are divided by it (1.0 =
            unnormalised).
        mask: ``(..., m)`` bool, real contacts; masked-out contacts get zero wrenches.

    Returns:
        ``(..., m, 6, 6)`` float64: ``[..., contact, edge, (fx, fy, fz, tx, ty, tz)]``, forces in
        N per unit normal force and torques in N·m / ``torque_length``.

    Raises:
        ConfigError: on bad friction, a non-positive torque length or a bad normal.
    """
    p = np.asarray(points, dtype=np.float64)
    n = unit_normals(normals, mask)
    if p.shape != n.shape or p.shape[-1] != 3 or p.ndim < 2:
        raise ConfigError(
            f"points {p.shape} and normals {n.shape} do not match",
            "pass (..., m, 3) arrays of the same shape",
        )
    mu_t, mu_r, length = friction_arrays(mu, torque_length, p.shape[:-2])
    mu_t = mu_t[..., None, None]
    mu_r = mu_r[..., None, None]
    d, c = tangent_frames(n)
    r = p - np.asarray(centre, dtype=np.float64)[..., None, :]
    forces = np.stack([n + mu_t * d, n - mu_t * d, n + mu_t * c, n - mu_t * c, n, n], axis=-2)
    torques = _cross(r[..., None, :], forces)
    torques[..., 4, :] += mu_r * n
    torques[..., 5, :] -= mu_r * n
    wrenches = np.concatenate([forces, torques / length[..., None, None, None]], axis=-1)
    if mask is not None:
        wrenches = np.where(np.asarray(mask, dtype=bool)[..., None, None], wrenches, 0.0)
    return wrenches


def contact_forces(
    x: np.ndarray,
    normals: np.ndarray,
    mu: tuple[float, float] = (0.2, 0.001),
) -> tuple[np.ndarray, np.ndarray]:
    """Contact force vectors and torsional moments from the QP's edge weights.

    Args:
        x: ``(..., m, 6)`` float, non-negative edge weights (N of normal force each).
        normals: ``(..., m, 3)`` float, inward normals, object frame.
        mu: ``(mu_tangential, mu_torsional)`` used to build the edges.

    Returns:
        ``(force, torsion)``: ``(..., m, 3)`` float64 force applied to the object at each
        contact, N, object frame; ``(..., m)`` float64 moment about the inward normal, N·m.
    """
    mu_t, mu_r = check_friction(mu)
    w = np.asarray(x, dtype=np.float64)
    n = unit_normals(normals)
    d, c = tangent_frames(n)
    normal = w.sum(axis=-1)
    force = (
        normal[..., None] * n
        + (mu_t * (w[..., 0] - w[..., 1]))[..., None] * d
        + (mu_t * (w[..., 2] - w[..., 3]))[..., None] * c
    )
    torsion = mu_r * (w[..., 4] - w[..., 5])
    return force, torsion
