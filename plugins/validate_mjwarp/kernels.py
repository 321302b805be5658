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
def advance(tick: wp.array(dtype=int)):
    """One step done: the step counter the other kernels read (a device value, so that a
    captured CUDA graph of a step is the same graph at every step)."""
    tick[0] = tick[0] + 1


@wp.kernel
def set_targets(
    tick: wp.array(dtype=int),
    mocap: int,
    waypoint_of_step: wp.array(dtype=int),  # (T,) waypoint whose targets hold at each step
    pos: wp.array3d(dtype=float),  # (N, G, 3) per waypoint and grasp
    quat: wp.array3d(dtype=float),  # (N, G, 4)
    ctrl: wp.array3d(dtype=float),  # (N, G, nu)
    mocap_pos: wp.array2d(dtype=wp.vec3),
    mocap_quat: wp.array2d(dtype=wp.quat),
    ctrl_out: wp.array2d(dtype=float),
):
    g = wp.tid()
    k = waypoint_of_step[wp.min(tick[0], waypoint_of_step.shape[0] - 1)]
    mocap_pos[g, mocap] = wp.vec3(pos[k, g, 0], pos[k, g, 1], pos[k, g, 2])
    # MuJoCo Warp stores quaternions w, x, y, z in a wp.quat's four slots, as MuJoCo does
    mocap_quat[g, mocap] = wp.quat(quat[k, g, 0], quat[k, g, 1], quat[k, g, 2], quat[k, g, 3])
    for j in range(ctrl.shape[2]):
        ctrl_out[g, j] = ctrl[k, g, j]


@wp.kernel
def check(
    tick: wp.array(dtype=int),
    G: int,
    world: wp.array(dtype=int),  # (W,) the batch world (direction-major, k * G + grasp) simulated as each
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
    s = wp.tid()  # the simulated world; w: the batch world it is (they differ once compacted)
    w = world[s]
    if status[w] != RUNNING:
        return
    i = tick[0]
    total = ints[0]
    every = ints[1]
    steps[w] = i
    bad = (overflow[s] & badqacc) != 0
    x = qpos[s, adr]
    if every > 1 and i % every != 0 and i != total:
        if not wp.isfinite(x):
            status[w] = UNSTABLE
        return
    dx = x - start[w, 0]
    dy = qpos[s, adr + 1] - start[w, 1]
    dz = qpos[s, adr + 2] - start[w, 2]
    d2 = dx * dx + dy * dy + dz * dz
    dot = wp.abs(
        qpos[s, adr + 3] * start[w, 3]
        + qpos[s, adr + 4] * start[w, 4]
        + qpos[s, adr + 5] * start[w, 5]
        + qpos[s, adr + 6] * start[w, 6]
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
        vl2 = qvel[s, vadr] * qvel[s, vadr] + qvel[s, vadr + 1] * qvel[s, vadr + 1]
        vl2 = vl2 + qvel[s, vadr + 2] * qvel[s, vadr + 2]
        va2 = qvel[s, vadr + 3] * qvel[s, vadr + 3] + qvel[s, vadr + 4] * qvel[s, vadr + 4]
        va2 = va2 + qvel[s, vadr + 5] * qvel[s, vadr + 5]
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
