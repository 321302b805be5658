# mypy: ignore-errors
# (Warp kernel DSL: signatures are Warp types, not Python ones)
"""Warp kernels of the alignment stage (same code on device "cpu" and "cuda").

This module imports warp at import time: import it only inside functions.

Per-sample parameters live in one ``(N, 8)`` float32 array ``params``:
``[qx, qy, qz, qw, tx, ty, tz, log_s]`` — an *unnormalised* quaternion (x,y,z,w, Warp's order;
normalised inside every kernel), the translation of T_root_obj in metres and the log of the
scale (metres, half the object diagonal). Contact arrays are padded to M = the largest contact
count over the templates; ``contact_w[t, j]`` is 1 for a real contact and 0 for padding.
"""

from __future__ import annotations

import warp as wp

from dexonomy_core.warp_support import import_warp

import_warp()  # quiet unless DEXONOMY_WARP_VERBOSE=1


@wp.func
def _pose(params: wp.array2d(dtype=float), i: int):
    q = wp.normalize(wp.quat(params[i, 0], params[i, 1], params[i, 2], params[i, 3]))
    t = wp.vec3(params[i, 4], params[i, 5], params[i, 6])
    return q, t, wp.exp(params[i, 7])


@wp.kernel
def closest_points_kernel(
    params: wp.array2d(dtype=float),
    tpl_idx: wp.array(dtype=int),
    obj_idx: wp.array(dtype=int),
    mesh_ids: wp.array(dtype=wp.uint64),
    hand_p: wp.array2d(dtype=wp.vec3),
    contact_w: wp.array2d(dtype=float),
    out_y: wp.array2d(dtype=wp.vec3),
    out_nf: wp.array2d(dtype=wp.vec3),
):
    """Nearest surface point (normalised object frame) and its outward face normal per contact."""
    i, j = wp.tid()
    tp = tpl_idx[i]
    if contact_w[tp, j] == 0.0:
        return
    q, t, s = _pose(params, i)
    x = wp.quat_rotate_inv(q, hand_p[tp, j] - t) / s
    mesh = mesh_ids[obj_idx[i]]
    # every surface point lies within 1 of the origin (AABB half-diagonal 1): this bound always finds one
    res = wp.mesh_query_point_no_sign(mesh, x, wp.length(x) + 1.01)
    if res.result:
        out_y[i, j] = wp.mesh_eval_position(mesh, res.face, res.u, res.v)
        out_nf[i, j] = wp.mesh_eval_face_normal(mesh, res.face)


@wp.kernel
def energy_kernel(
    params: wp.array2d(dtype=float),
    tpl_idx: wp.array(dtype=int),
    hand_p: wp.array2d(dtype=wp.vec3),
    hand_n: wp.array2d(dtype=wp.vec3),
    contact_w: wp.array2d(dtype=float),
    y: wp.array2d(dtype=wp.vec3),
    nf: wp.array2d(dtype=wp.vec3),
    n_max: int,
    k_p: float,
    k_n: float,
    energy: wp.array(dtype=float),
):
    """L_i = Σ_j k_p ||p_h − p_o||² + k_n ||n_h − n_o||² with the nearest points held fixed.

    Holding the nearest point fixed gives the exact gradient of the closest-point distance
    (Danskin's theorem: d/dx min_y ||x − y||² = 2 (x − y*)), and the face normal is piecewise
    constant in x; so the differentiable part needs no second mesh query. One thread per sample
    sums its contacts in a fixed order, so energies and gradients are bitwise reproducible on
    the GPU too (no cross-thread float atomics).
    """
    i = wp.tid()
    tp = tpl_idx[i]
    q, t, s = _pose(params, i)
    for j in range(n_max):
        w = contact_w[tp, j]
        p_o = t + s * wp.quat_rotate(q, y[i, j])
        n_o = -wp.quat_rotate(q, nf[i, j])  # inward normal
        dp = hand_p[tp, j] - p_o
        dn = hand_n[tp, j] - n_o
        energy[i] += w * (k_p * wp.dot(dp, dp) + k_n * wp.dot(dn, dn))


@wp.kernel
def keep_best_kernel(
    energy: wp.array(dtype=float),
    params: wp.array2d(dtype=float),
    best_energy: wp.array(dtype=float),
    best_params: wp.array2d(dtype=float),
):
    """Remember each sample's lowest-energy parameters so far (one thread per sample)."""
    i = wp.tid()
    if energy[i] < best_energy[i]:
        best_energy[i] = energy[i]
        for k in range(8):
            best_params[i, k] = params[i, k]


@wp.kernel
def adam_kernel(
    params: wp.array2d(dtype=float),
    grad: wp.array2d(dtype=float),
    m1: wp.array2d(dtype=float),
    m2: wp.array2d(dtype=float),
    lr: wp.array(dtype=float),
    lr_factor: float,
    beta1: float,
    beta2: float,
    bias1: float,
    bias2: float,
    eps: float,
    log_s_min: float,
    log_s_max: float,
):
    """One Adam step per parameter; ``bias1/2`` = 1 / (1 − beta^k); log-scale clamped."""
    i, k = wp.tid()
    g = grad[i, k]
    a = beta1 * m1[i, k] + (1.0 - beta1) * g
    b = beta2 * m2[i, k] + (1.0 - beta2) * g * g
    m1[i, k] = a
    m2[i, k] = b
    p = params[i, k] - lr[k] * lr_factor * (a * bias1) / (wp.sqrt(b * bias2) + eps)
    if k == 7:
        p = wp.clamp(p, log_s_min, log_s_max)
    params[i, k] = p


@wp.kernel
def skeleton_kernel(
    params: wp.array2d(dtype=float),
    sample: wp.array(dtype=int),
    tpl_idx: wp.array(dtype=int),
    obj_idx: wp.array(dtype=int),
    mesh_ids: wp.array(dtype=wp.uint64),
    seg_a: wp.array2d(dtype=wp.vec3),
    seg_b: wp.array2d(dtype=wp.vec3),
    n_segments: wp.array(dtype=int),
    inside_test: int,
    accuracy: float,
    hit: wp.array(dtype=int),
):
    """hit[k] += 1 for every skeleton segment of sample ``sample[k]`` that crosses the surface
    (ray a → b, ``mesh_query_ray``) or, when ``inside_test``, lies inside it (winding number at
    the midpoint: a segment that crosses no face is entirely on one side)."""
    k, j = wp.tid()
    i = sample[k]
    tp = tpl_idx[i]
    if j >= n_segments[tp]:
        return
    q, t, s = _pose(params, i)
    a = wp.quat_rotate_inv(q, seg_a[tp, j] - t) / s
    b = wp.quat_rotate_inv(q, seg_b[tp, j] - t) / s
    mesh = mesh_ids[obj_idx[i]]
    d = b - a
    length = wp.length(d)
    crossed = 0
    if length > 1.0e-9:
        ray = wp.mesh_query_ray(mesh, a, d / length, length)
        if ray.result:
            crossed = 1
    if crossed == 0 and inside_test != 0:
        mid = 0.5 * (a + b)
        res = wp.mesh_query_point_sign_winding_number(mesh, mid, wp.length(mid) + 1.01, accuracy, 0.5)
        if res.result and res.sign < 0.0:
            crossed = 1
    if crossed != 0:
        wp.atomic_add(hit, k, 1)
