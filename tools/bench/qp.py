"""Throughput of the grasp-quality QP: a DAQP per-problem loop vs the batched solvers.

Problems per second at N = 1k, 10k, 100k grasps of m = 4 and 12 contacts (the alignment
filter's setting: μ = 0.2 / 0.001, torque length 1 m, threshold 0.01), for

* ``daqp-loop``: ``grasp_quality(..., solver="daqp")`` per grasp (W built + solved each time),
  timed on the first ``--daqp-max`` grasps of the batch (its rate does not depend on N);
  ``daqp-solve-only``: the same loop with every W prebuilt (DAQP's own cost + its set-up);
* ``numpy``: :func:`grasp_quality_batched` with ``backend="numpy"``;
* ``warp-cpu`` / ``warp-cuda``: the Warp kernel (compile excluded: one warm-up launch first);
  for CUDA also ``warp-cuda-kernel``, inputs already on the device (what a GPU stage pays).

Each batched row also reports the largest |e − e_daqp| over the grasps DAQP solved.

    python tools/bench/qp.py [--sizes 1000,10000,100000] [--contacts 4,12]
        [--backends daqp,numpy,warp-cpu,warp-cuda] [--daqp-max 10000] [--json out/bench/qp.json]

Needs only numpy + daqp (+ warp for the Warp rows): it runs on the GPU machine with the
working tree on PYTHONPATH.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json  # noqa: E402

from dexonomy_core.quality import grasp_quality, grasp_quality_batched  # noqa: E402
from dexonomy_core.quality.batched import launch_warp, warp_inputs  # noqa: E402
from dexonomy_core.quality.problems import pad, random_problems  # noqa: E402
from dexonomy_core.quality.qp import _solve_daqp  # noqa: E402
from dexonomy_core.quality.wrench import primitive_wrenches  # noqa: E402

MU = (0.2, 0.001)
THRESHOLD = 0.01


def make_batch(count: int, m: int, seed: int) -> dict[str, np.ndarray]:
    """Random grasps: contacts on spheres of radius 2–20 cm with noisy inward normals.

    Args:
        count: grasps N.
        m: contacts per grasp.
        seed: RNG seed.

    Returns:
        ``points (N, m, 3)`` metres and ``normals (N, m, 3)``, object frame, centre at 0.
    """
    rng = np.random.default_rng(seed)
    dirs = rng.normal(size=(count, m, 3))
    dirs /= np.linalg.norm(dirs, axis=-1, keepdims=True)
    radius = rng.uniform(0.02, 0.2, size=(count, 1, 1))
    noise = rng.choice([0.0, 0.2, 0.6], size=(count, 1, 1))
    normals = -dirs + noise * rng.normal(size=(count, m, 3))
    return {"points": radius * dirs, "normals": normals}


def time_daqp(batch: dict[str, np.ndarray], limit: int) -> tuple[float, float, np.ndarray]:
    """The DAQP loop over the first ``limit`` grasps.

    Returns:
        ``(seconds per grasp through grasp_quality, seconds per grasp of the DAQP solve alone
        with W prebuilt, e per grasp)``.
    """
    count = min(limit, batch["points"].shape[0])
    errors = np.empty(count)
    start = time.perf_counter()
    for b in range(count):
        errors[b] = grasp_quality(batch["points"][b], batch["normals"][b], mu=MU, solver="daqp").error
    full = (time.perf_counter() - start) / count
    prim = primitive_wrenches(batch["points"][:count], batch["normals"][:count], (0.0, 0.0, 0.0), MU)
    w_all = prim.reshape(count, -1, 6).transpose(0, 2, 1).copy()
    m = batch["points"].shape[1]
    zero = np.zeros(6)
    start = time.perf_counter()
    for b in range(count):
        _solve_daqp(w_all[b], zero, m, 1.0, 1.0)
    solve_only = (time.perf_counter() - start) / count
    return full, solve_only, errors


def run(
    sizes: list[int], contacts: list[int], backends: list[str], daqp_max: int, seed: int
) -> dict[str, Any]:
    """Run every (m, N, backend) cell; returns the JSON payload."""
    rows: list[dict[str, Any]] = []
    warm: set[str] = set()
    for m in contacts:
        biggest = make_batch(max(sizes), m, seed)
        daqp_sec, solve_sec, daqp_err = (
            time_daqp(biggest, daqp_max) if "daqp" in backends else (None, None, None)
        )
        for size in sizes:
            batch = {k: v[:size] for k, v in biggest.items()}
            if daqp_sec is not None:
                measured = min(daqp_max, size)
                rows.append(
                    {
                        "m": m,
                        "N": size,
                        "backend": "daqp-loop",
                        "seconds": daqp_sec * size,
                        "problems_per_s": 1.0 / daqp_sec,
                        "measured_on": measured,
                        "pass_rate": float(np.mean(daqp_err[:measured] < THRESHOLD)),
                    }
                )
                rows.append(
                    {
                        **rows[-1],
                        "backend": "daqp-solve-only",
                        "seconds": solve_sec * size,
                        "problems_per_s": 1.0 / solve_sec,
                    }
                )
            for backend in backends:
                if backend == "daqp":
                    continue
                rows.extend(_batched_rows(backend, batch, m, size, daqp_err, warm))
    return {"mu": MU, "threshold": THRESHOLD, "seed": seed, "rows": rows}


def _batched_rows(
    backend: str, batch: dict[str, np.ndarray], m: int, size: int, daqp_err: np.ndarray | None, warm: set[str]
) -> list[dict[str, Any]]:
    kind, _, device = backend.partition("-")
    device = device or "cpu"
    kw: dict[str, Any] = {"mu": MU, "backend": "numpy" if kind == "numpy" else "warp", "device": device}
    if kind == "warp" and backend not in warm:  # compile + first-launch costs excluded
        grasp_quality_batched(batch["points"][:8], batch["normals"][:8], **kw)
        warm.add(backend)
    start = time.perf_counter()
    res = grasp_quality_batched(batch["points"], batch["normals"], **kw)
    seconds = time.perf_counter() - start
    row: dict[str, Any] = {
        "m": m,
        "N": size,
        "backend": backend,
        "seconds": seconds,
        "problems_per_s": size / seconds,
        "pass_rate": float(np.mean(res.passes(THRESHOLD))),
        "mean_iterations": float(res.iterations.mean()),
        "converged": float(res.converged.mean()),
    }
    if daqp_err is not None:
        k = min(daqp_err.size, size)
        row["max_abs_diff_vs_daqp"] = float(np.max(np.abs(res.error[:k] - daqp_err[:k])))
    out = [row]
    if backend == "warp-cuda":
        import warp as wp

        n = batch["normals"] / np.linalg.norm(batch["normals"], axis=-1, keepdims=True)
        arrays = warp_inputs(
            batch["points"],
            n,
            np.zeros((size, 3)),
            np.ones((size, m), dtype=bool),
            np.tile(np.asarray(MU), (size, 1)),
            np.ones(size),
            device,
        )
        wp.synchronize_device(device)
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            launch_warp(arrays, 1.0, 1e-13, 10 * 6 * m + 50, device)
            best = min(best, time.perf_counter() - start)
        out.append({**row, "backend": "warp-cuda-kernel", "seconds": best, "problems_per_s": size / best})
    return out


def conformance(backends: list[str], count: int, seed: int) -> list[dict[str, Any]]:
    """Each batched backend on ``count`` random problems of 2–20 contacts (mixed counts through
    the mask, per-grasp friction and torque length) against the DAQP loop: largest |Δe| and the
    largest constraint violation of the returned forces."""
    problems = random_problems(count, 2, 20, seed=seed)
    ref = np.array(
        [
            grasp_quality(pr.points, pr.normals, pr.centre, pr.mu, torque_length=pr.torque_length).error
            for pr in problems
        ]
    )
    batch = pad(problems, m=20)
    rows = []
    for backend in backends:
        if backend == "daqp":
            continue
        kind, _, device = backend.partition("-")
        res = grasp_quality_batched(
            batch["points"],
            batch["normals"],
            batch["centre"],
            batch["mu"],
            mask=batch["mask"],
            torque_length=batch["torque_length"],
            backend="numpy" if kind == "numpy" else "warp",
            device=device or "cpu",
        )
        x = res.x
        violation = max(
            float(np.maximum(-x.min(), 0.0)),
            float(np.maximum(x.sum(axis=2).max() - 1.0, 0.0)),
            float(np.maximum(1.0 - x.sum(axis=(1, 2)).min(), 0.0)),
            float(np.abs(x[~batch["mask"]]).max(initial=0.0)),
        )
        rows.append(
            {
                "backend": backend,
                "problems": count,
                "max_abs_diff_vs_daqp": float(np.max(np.abs(res.error - ref))),
                "max_violation": violation,
                "converged": float(res.converged.mean()),
                "fraction_e_zero": float(np.mean(ref < 1e-8)),
            }
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--contacts", default="4,12")
    parser.add_argument("--backends", default="daqp,numpy,warp-cpu")
    parser.add_argument("--daqp-max", type=int, default=10000, help="grasps the DAQP loop is timed on")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", default="out/bench/qp.json")
    parser.add_argument("--check", type=int, default=1000, help="conformance problems (0: skip)")
    args = parser.parse_args()
    payload = run(
        [int(s) for s in args.sizes.split(",")],
        [int(s) for s in args.contacts.split(",")],
        args.backends.split(","),
        args.daqp_max,
        args.seed,
    )
    table = [
        [
            r["m"],
            r["N"],
            r["backend"],
            r["seconds"],
            f"{r['problems_per_s']:,.0f}",
            r.get("measured_on", r["N"]),
            r["pass_rate"],
            r.get("max_abs_diff_vs_daqp", ""),
        ]
        for r in payload["rows"]
    ]
    header = ["m", "N", "backend", "seconds", "problems/s", "timed on", "pass<0.01", "max|Δe| vs daqp"]
    print_table("grasp-quality QP throughput (μ = 0.2/0.001)", header, table)
    if args.check:
        payload["conformance"] = conformance(args.backends.split(","), args.check, args.seed + 1)
        print_table(
            f"conformance on {args.check} random problems of 2–20 contacts, vs the DAQP loop",
            ["backend", "max|Δe|", "max violation", "converged", "share e=0"],
            [
                [
                    c["backend"],
                    c["max_abs_diff_vs_daqp"],
                    c["max_violation"],
                    c["converged"],
                    c["fraction_e_zero"],
                ]
                for c in payload["conformance"]
            ],
        )
    print(f"wrote {write_json(args.json, payload)}")


if __name__ == "__main__":
    main()
