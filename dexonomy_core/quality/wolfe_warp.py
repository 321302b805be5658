# mypy: ignore-errors
# ruff: noqa: UP018, RUF046
# (Warp kernels: ``int(0)`` declares a mutable loop variable, literals would be constants.)
"""Warp kernel: the batched grasp-quality QP, one thread per grasp (CPU or CUDA device).

Same algorithm and tolerances as :mod:`dexonomy_core.quality.wolfe` (Wolfe's minimum-norm point
over the primitive wrenches, which is the g = 0 QP exactly, see there), in float64. Each thread
builds its contact frames and primitive wrenches on the fly from points and normals (the edge
table of :mod:`dexonomy_core.quality.wrench`, the same tangent rule), keeps at most 7 active
wrenches in registers and solves the 8 × 8 bordered KKT system by Gaussian elimination with
partial pivoting.

This module imports Warp at import time; import it only where Warp is wanted. Nothing else is
imported (no MuJoCo, no Pinocchio): only ``warp`` and ``numpy`` need to be present.
"""

from __future__ import annotations

import warp as wp

from dexonomy_core.warp_support import import_warp

import_warp()  # quiet unless DEXONOMY_WARP_VERBOSE=1


wp.set_module_options({"enable_backward": False})

vec6d = wp.types.vector(length=6, dtype=wp.float64)
vec7d = wp.types.vector(length=7, dtype=wp.float64)
vec8d = wp.types.vector(length=8, dtype=wp.float64)
vec7i = wp.types.vector(length=7, dtype=wp.int32)
mat76d = wp.types.matrix(shape=(7, 6), dtype=wp.float64)
mat88d = wp.types.matrix(shape=(8, 8), dtype=wp.float64)

ALPHA_EPS = 1e-13
DROP_EPS = 1e-15


@wp.func
def _tangent_d(n: wp.vec3d) -> wp.vec3d:
    ax = wp.abs(n[0])
    ay = wp.abs(n[1])
    az = wp.abs(n[2])
    h = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(1.0))
    if ax <= ay and ax <= az:
        h = wp.vec3d(wp.float64(1.0), wp.float64(0.0), wp.float64(0.0))
    elif ay <= az:
        h = wp.vec3d(wp.float64(0.0), wp.float64(1.0), wp.float64(0.0))
    return wp.normalize(wp.cross(n, h))


@wp.func
def _primitive(
    r: wp.vec3d,
    n: wp.vec3d,
    d: wp.vec3d,
    c: wp.vec3d,
    edge: int,
    mu_t: wp.float64,
    mu_r: wp.float64,
    inv_l: wp.float64,
) -> vec6d:
    f = n
    if edge == 0:
        f = n + mu_t * d
    elif edge == 1:
        f = n - mu_t * d
    elif edge == 2:
        f = n + mu_t * c
    elif edge == 3:
        f = n - mu_t * c
    tau = wp.cross(r, f)
    if edge == 4:
        tau = tau + mu_r * n
    elif edge == 5:
        tau = tau - mu_r * n
    return vec6d(f[0], f[1], f[2], tau[0] * inv_l, tau[1] * inv_l, tau[2] * inv_l)


@wp.func
def _row(p: mat76d, k: int) -> vec6d:
    return vec6d(p[k, 0], p[k, 1], p[k, 2], p[k, 3], p[k, 4], p[k, 5])


@wp.func
def _affine(p: mat76d, s: int, ridge: wp.float64) -> vec8d:
    """Affine weights over the s active rows of p (entries >= s are 0)."""
    a = mat88d()
    b = vec8d()
    for i in range(8):
        for j in range(8):
            val = wp.float64(0.0)
            if i < s and j < s:
                val = wp.dot(_row(p, i), _row(p, j))
                if i == j:
                    val = val + ridge
            elif (i < s and j == s) or (i == s and j < s) or (i > s and i == j):
                val = wp.float64(1.0)
            a[i, j] = val
    b[s] = wp.float64(1.0)
    # Gaussian elimination with partial pivoting.
    for col in range(8):
        piv = col
        best = wp.abs(a[col, col])
        for i in range(col + 1, 8):
            v = wp.abs(a[i, col])
            if v > best:
                best = v
                piv = i
        if piv != col:
            for j in range(8):
                t = a[col, j]
                a[col, j] = a[piv, j]
                a[piv, j] = t
            tb = b[col]
            b[col] = b[piv]
            b[piv] = tb
        diag = a[col, col]
        if wp.abs(diag) < wp.float64(1e-300):
            diag = wp.float64(1e-300)
        for i in range(col + 1, 8):
            fac = a[i, col] / diag
            if fac != wp.float64(0.0):
                for j in range(col, 8):
                    a[i, j] = a[i, j] - fac * a[col, j]
                b[i] = b[i] - fac * b[col]
    x = vec8d()
    for ii in range(8):
        i = 7 - ii
        acc = b[i]
        for j in range(i + 1, 8):
            acc = acc - a[i, j] * x[j]
        diag = a[i, i]
        if wp.abs(diag) < wp.float64(1e-300):
            diag = wp.float64(1e-300)
        x[i] = acc / diag
    out = vec8d()
    for i in range(s):
        out[i] = x[i]
    return out


@wp.kernel
def wolfe_kernel(
    points: wp.array2d(dtype=wp.vec3d),
    normals: wp.array2d(dtype=wp.vec3d),
    centre: wp.array(dtype=wp.vec3d),
    mask: wp.array2d(dtype=wp.int32),
    mu_t_arr: wp.array(dtype=wp.float64),
    mu_r_arr: wp.array(dtype=wp.float64),
    inv_l_arr: wp.array(dtype=wp.float64),
    lam_total: wp.float64,
    tol: wp.float64,
    max_iter: int,
    weights: wp.array2d(dtype=wp.float64),
    sq_norm: wp.array(dtype=wp.float64),
    gap: wp.array(dtype=wp.float64),
    iterations: wp.array(dtype=wp.int32),
    converged: wp.array(dtype=wp.int32),
):
    tid = wp.tid()
    m = points.shape[1]
    mu_t = mu_t_arr[tid]
    mu_r = mu_r_arr[tid]
    inv_l = inv_l_arr[tid]
    inf = wp.float64(1e300)
    # Initial point: the primitive of least norm; scale = the largest squared norm.
    best = inf
    best_j = int(-1)
    scale = wp.float64(0.0)
    w_best = vec6d()
    for i in range(m):
        if mask[tid, i] != 0:
            n = wp.normalize(normals[tid, i])
            r = points[tid, i] - centre[tid]
            d = _tangent_d(n)
            c = wp.cross(n, d)
            for e in range(6):
                w = _primitive(r, n, d, c, e, mu_t, mu_r, inv_l)
                v = wp.dot(w, w)
                scale = wp.max(scale, v)
                if v < best:
                    best = v
                    best_j = i * 6 + e
                    w_best = w
    if best_j < 0:
        sq_norm[tid] = inf
        gap[tid] = inf
        iterations[tid] = 0
        converged[tid] = 0
        return
    ridge = wp.float64(1e-14) * scale
    pts = mat76d()
    idx = vec7i()
    lam = vec7d()
    for j in range(6):
        pts[0, j] = w_best[j]
    idx[0] = best_j
    lam[0] = wp.float64(1.0)
    s = int(1)
    y = w_best
    g = inf
    conv = int(0)
    it = int(0)
    while it < max_iter:
        yy = wp.dot(y, y)
        # Frank-Wolfe vertex: the primitive minimising <w, y>.
        best = inf
        best_j = int(-1)
        for i in range(m):
            if mask[tid, i] != 0:
                n = wp.normalize(normals[tid, i])
                r = points[tid, i] - centre[tid]
                d = _tangent_d(n)
                c = wp.cross(n, d)
                for e in range(6):
                    w = _primitive(r, n, d, c, e, mu_t, mu_r, inv_l)
                    v = wp.dot(w, y)
                    if v < best:
                        best = v
                        best_j = i * 6 + e
                        w_best = w
        fw = yy - best
        g = wp.float64(2.0) * wp.max(fw, wp.float64(0.0))
        if fw <= tol * scale:
            conv = 1
            break
        in_set = int(0)
        for k in range(s):
            if idx[k] == best_j:
                in_set = 1
        if in_set == 1 or s == 7:
            break
        it += 1
        for j in range(6):
            pts[s, j] = w_best[j]
        idx[s] = best_j
        lam[s] = wp.float64(0.0)
        s += 1
        # Minor cycles.
        for _minor in range(8):
            alpha = _affine(pts, s, ridge)
            inside = int(1)
            for k in range(s):
                if alpha[k] <= wp.float64(ALPHA_EPS):
                    inside = 0
            if inside == 1:
                for k in range(s):
                    lam[k] = alpha[k]
                break
            theta = wp.float64(1.0)
            k_min = int(0)
            for k in range(s):
                if alpha[k] <= wp.float64(ALPHA_EPS):
                    ratio = lam[k] / wp.max(lam[k] - alpha[k], wp.float64(1e-300))
                    if ratio < theta:
                        theta = ratio
                        k_min = k
            theta = wp.max(theta, wp.float64(0.0))
            total = wp.float64(0.0)
            keep = int(0)
            for k in range(s):
                lk = lam[k] + theta * (alpha[k] - lam[k])
                if k != k_min and lk > wp.float64(DROP_EPS):
                    lam[keep] = lk
                    idx[keep] = idx[k]
                    for j in range(6):
                        pts[keep, j] = pts[k, j]
                    total = total + lk
                    keep += 1
            s = keep
            for k in range(s):
                lam[k] = lam[k] / wp.max(total, wp.float64(1e-300))
            if s == 0:
                break
        if s == 0:
            break
        y_new = vec6d()
        for k in range(s):
            y_new = y_new + lam[k] * _row(pts, k)
        y = y_new
        if wp.dot(y_new, y_new) >= yy - wp.float64(1e-15) * scale:
            break  # no progress: numerically converged or degenerate; the gap says which
    for k in range(s):
        weights[tid, idx[k]] = weights[tid, idx[k]] + lam_total * lam[k]
    sq_norm[tid] = wp.dot(y, y)
    gap[tid] = g
    iterations[tid] = it
    converged[tid] = conv
