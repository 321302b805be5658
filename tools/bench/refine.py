"""Throughput of the MuJoCo refinement stage (attempts per second), serial and over --jobs processes.

Attempts are the primitive cases of ``dexonomy_plugins.refine_mujoco.cases`` (Allegro tripod on a
sphere, Allegro pinch on a box, Shadow tripod on a sphere) with a seeded random start gap (1-6 mm)
and a seeded jitter of the object pose (±2 mm, ±3°), so that each attempt is a different
refinement. Every attempt runs the whole stage work: refinement, filters, squeeze and pre-grasp
for those that pass. Scene compilation is paid once per object-scale and reported apart.

    python tools/bench/refine.py [--attempts 60] [--jobs 2] [--seed 0] [--json out/bench/refine.json]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json

CASE_NAMES = ("allegro_tripod_sphere", "allegro_pinch_box", "shadow_tripod_sphere")


def _attempts(hand: Any, case_name: str, n: int, seed: int) -> list[tuple[Any, np.ndarray, float]]:
    """n (case, jittered object pose, gap) triples; one object-scale per distinct gap bucket."""
    from dexonomy_plugins.refine_mujoco.cases import make_case

    from dexonomy_core.so3 import quat_multiply, quat_normalize

    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        gap = float(np.round(rng.uniform(0.001, 0.006), 3))
        case = make_case(case_name, hand, gap_m=gap)
        pose = case.T_world_obj.copy()
        pose[:3] += rng.uniform(-0.002, 0.002, 3)
        axis = rng.normal(size=3)
        angle = np.radians(rng.uniform(-3.0, 3.0))
        dq = np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis / np.linalg.norm(axis)]
        pose[3:] = quat_normalize(quat_multiply(dq, pose[3:]))
        out.append((case, pose, gap))
    return out


def _run(job: tuple[str, int, int]) -> dict[str, Any]:
    case_name, n, seed = job
    from dexonomy_plugins.refine_mujoco.cases import CASES
    from dexonomy_plugins.refine_mujoco.engine import Refiner

    from dexonomy_core.hand import load_hand

    hand = load_hand(CASES[case_name].hand)
    refiner = Refiner(hand)
    attempts = _attempts(hand, case_name, n, seed)
    t0 = time.perf_counter()
    for case, _pose, _gap in attempts:  # compile every scene first (reported apart)
        refiner.scene_for(case.object_id, case.pieces)
    compile_s = time.perf_counter() - t0
    filters: Counter[str] = Counter()
    steps = []
    t0 = time.perf_counter()
    for case, pose, _gap in attempts:
        out = refiner.refine(case.template, pose, case.pieces, key=case.object_id, torque_length=case.scale)
        filters[out.filter or "passed"] += 1
        steps.append(out.steps)
    seconds = time.perf_counter() - t0
    return {
        "case": case_name,
        "attempts": n,
        "seconds": seconds,
        "compile_seconds": compile_s,
        "scenes": len({a[0].object_id for a in attempts}),
        "outcomes": dict(filters),
        "mean_steps": float(np.mean(steps)) if steps else 0.0,
    }


def _worker(jobs: list[tuple[str, int, int]]) -> list[dict[str, Any]]:
    return [_run(j) for j in jobs]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--attempts", type=int, default=60, help="attempts per case")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes for the parallel run")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", default="out/bench/refine.json")
    args = ap.parse_args()
    print(
        f"protocol: {len(CASE_NAMES)} cases x {args.attempts} attempts, gap U(1, 6) mm, pose jitter "
        f"±2 mm / ±3°, seed {args.seed}, default MujocoRefineConfig"
    )

    serial = [_run((name, args.attempts, args.seed + i)) for i, name in enumerate(CASE_NAMES)]
    rows = []
    for r in serial:
        rows.append(
            [
                r["case"],
                r["attempts"],
                r["attempts"] / r["seconds"],
                1e3 * r["seconds"] / r["attempts"],
                r["mean_steps"],
                r["outcomes"].get("passed", 0),
                ", ".join(f"{k} {v}" for k, v in sorted(r["outcomes"].items()) if k != "passed"),
                r["compile_seconds"],
            ]
        )
    print_table(
        "serial (one process)",
        ["case", "attempts", "attempts/s", "ms/attempt", "mean steps", "passed", "dropped by", "compile s"],
        rows,
    )

    # Parallel: every case split into --jobs equal chunks (other seeds), one chunk per process
    # task; throughput = attempts / the busiest worker's refine time, and / the wall time.
    per = max(1, args.attempts // args.jobs)
    jobs = [
        (name, per, 1000 + args.seed + 10 * i + k)
        for i, name in enumerate(CASE_NAMES)
        for k in range(args.jobs)
    ]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        parallel = list(pool.map(_worker, [jobs[k :: args.jobs] for k in range(args.jobs)]))
    wall = time.perf_counter() - t0
    total = sum(r["attempts"] for w in parallel for r in w)
    busiest = max(sum(r["seconds"] for r in w) for w in parallel)
    serial_total = sum(r["attempts"] for r in serial)
    serial_busy = sum(r["seconds"] for r in serial)
    print_table(
        f"all cases, serial vs {args.jobs} processes",
        ["mode", "attempts", "refine s", "attempts/s"],
        [
            ["serial", serial_total, serial_busy, serial_total / serial_busy],
            [f"{args.jobs} processes (busiest worker)", total, busiest, total / busiest],
            [f"{args.jobs} processes (wall: start-up, hand load, compile)", total, wall, total / wall],
        ],
    )
    path = write_json(
        args.json,
        {
            "bench": "refine",
            "protocol": {"cases": list(CASE_NAMES), "attempts_per_case": args.attempts, "seed": args.seed},
            "serial": serial,
            "parallel": {
                "jobs": args.jobs,
                "wall_seconds": wall,
                "busiest_worker_seconds": busiest,
                "workers": parallel,
            },
            "attempts_per_second_serial": serial_total / serial_busy,
            "attempts_per_second_parallel": total / busiest,
            "attempts_per_second_parallel_wall": total / wall,
        },
    )
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
