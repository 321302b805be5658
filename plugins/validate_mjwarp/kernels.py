# mypy: ignore-errors
"""Warp kernels of the MuJoCo Warp validator (same code on device "cpu" and "cuda").

This module imports warp at import time: import it only inside functions.
"""

from __future__ import annotations

import warp as wp

from dexonomy_core.warp_support import import_warp

import_warp()  # quiet unless DEXONOMY_WARP_VERBOSE=1

RUNNING = wp.constant(0)
"""World status: still simulated."""
HELD = wp.constant(1)
"""World status: the push ended (or stopped at rest) within the limits."""
EXCEEDED = wp.constant(2)
"""World status: the object moved or turned past a limit."""
UNSTABLE = wp.constant(3)
"""World status: the simulation blew up (NaN, or MuJoCo Warp's bad-qacc flag at a failure)."""
STOPPED = wp.constant(4)
"""World status: stopped because an earlier direction of its grasp failed (not in the record)."""


@wp.kernel
def set_targets(
    t: int,
    mocap: int,
    pos: wp.array3d(dtype=float),  # (T, G, 3)
    quat: wp.array3d(dtype=float),  # (T, G, 4)
    ctrl: wp.array3d(dtype=float),  # (T, G, nu)
    mocap_pos: wp.array2d(dtype=wp.vec3),
    mocap_quat: wp.array2d(dtype=wp.quat),
    ctrl_out: wp.array2d(dtype=float),
):
    g = wp.tid()
    mocap_pos[g, mocap] = wp.vec3(pos[t, g, 0], pos[t, g, 1], pos[t, g, 2])
    # MuJoCo Warp stores quaternions w, x, y, z in a wp.quat's four slots, as MuJoCo does
    mocap_quat[g, mocap] = wp.quat(quat[t, g, 0], quat[t, g, 1], quat[t, g, 2], quat[t, g, 3])
    for j in range(ctrl.shape[2]):
        ctrl_out[g, j] = ctrl[t, g, j]


@wp.kernel
def check(
    i: int,
    G: int,
    qpos: wp.array2d(dtype=float),
    qvel: wp.array2d(dtype=float),
    overflow: wp.array(dtype=int),
    badqacc: int,
    adr: int,
    vadr: int,
    start: wp.array2d(dtype=float),  # (W, 7) object pose at the start of the push
    lim: wp.array(dtype=float),  # max_d2, cos_half, lin2, ang2, safe_d, safe_r, dt
    ints: wp.array(dtype=int),  # total, every, min_steps, check, window, early, stop_next
    status: wp.array(dtype=int),
    worst_d2: wp.array(dtype=float),
    worst_dot: wp.array(dtype=float),
    last_d2: wp.array(dtype=float),
    rest_since: wp.array(dtype=int),
    steps: wp.array(dtype=int),
    early_exit: wp.array(dtype=int),
):
    w = wp.tid()
    if status[w] != RUNNING:
        return
    total = ints[0]
    every = ints[1]
    steps[w] = i
    bad = (overflow[w] & badqacc) != 0
    x = qpos[w, adr]
    if every > 1 and i % every != 0 and i != total:
        if not wp.isfinite(x):
            status[w] = UNSTABLE
        return
    dx = x - start[w, 0]
    dy = qpos[w, adr + 1] - start[w, 1]
    dz = qpos[w, adr + 2] - start[w, 2]
    d2 = dx * dx + dy * dy + dz * dz
    dot = wp.abs(
        qpos[w, adr + 3] * start[w, 3]
        + qpos[w, adr + 4] * start[w, 4]
        + qpos[w, adr + 5] * start[w, 5]
        + qpos[w, adr + 6] * start[w, 6]
    )
    if not (wp.isfinite(d2) and wp.isfinite(dot)):
        status[w] = UNSTABLE
        return
    worst_d2[w] = wp.max(worst_d2[w], d2)
    worst_dot[w] = wp.min(worst_dot[w], dot)
    last_d2[w] = d2
    if d2 > lim[0] or dot < lim[1]:
        if bad:
            status[w] = UNSTABLE
        else:
            status[w] = EXCEEDED
        if ints[6] != 0:  # stop_on_failure: the later directions of this grasp never run
            k = w // G  # worlds are direction-major: w = k * G + grasp
            for j in range(k + 1, 6):
                wp.atomic_max(status, w + (j - k) * G, STOPPED)
        return
    if i >= total:
        if bad:
            status[w] = UNSTABLE
        else:
            status[w] = HELD
        return
    if ints[5] != 0 and i >= ints[2] and i % ints[3] == 0:
        vl2 = qvel[w, vadr] * qvel[w, vadr] + qvel[w, vadr + 1] * qvel[w, vadr + 1]
        vl2 = vl2 + qvel[w, vadr + 2] * qvel[w, vadr + 2]
        va2 = qvel[w, vadr + 3] * qvel[w, vadr + 3] + qvel[w, vadr + 4] * qvel[w, vadr + 4]
        va2 = va2 + qvel[w, vadr + 5] * qvel[w, vadr + 5]
        if vl2 < lim[2] and va2 < lim[3]:
            if rest_since[w] < 0:
                rest_since[w] = i
            if i - rest_since[w] >= ints[4]:
                remaining = float(total - i) * lim[6]
                rot = 2.0 * wp.acos(wp.min(1.0, worst_dot[w]))
                safe_d = wp.sqrt(worst_d2[w]) + wp.sqrt(vl2) * remaining <= lim[4]
                if safe_d and rot + wp.sqrt(va2) * remaining <= lim[5]:
                    status[w] = HELD  # as on the CPU: no bad-qacc check here
                    early_exit[w] = 1
        else:
            rest_since[w] = -1
