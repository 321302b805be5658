"""Targeted synthesis (``dexonomy grasp-at``) from random clicks: per hand and type, the time
from the call to the first validated grasp (median, p90), the share of clicks that get one
within the budget, and how far the nearest contact of the best grasp lies from the click.

    python tools/bench/grasp_at.py --objects out/objects/ycb [--cases shadow:11 shadow:14 \\
        shadow:16 allegro:fingertip] [--clicks 50] [--scales 0.08 0.11 0.14] [--budget-s 5] \\
        [--radius 0.01] [--seed 0] [--json docs/bench/grasp_at_ycb_cpu.json]

Each case keeps one session (hand, templates and stages warm, as an annotation UI does); one
warm-up click per case (kernel compilation, worker start) is timed apart. A click is an
area-uniform random point of a random object's ``mesh/simplified.obj`` at a random scale of
``--scales``; clicks, objects and scales are the same for every case (one seed).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def clicks(objects_dir: Path, n: int, scales: list[float], seed: int) -> list[tuple[str, np.ndarray, float]]:
    """(object id, surface point in its normalised frame, scale) per click."""
    import trimesh

    from dexonomy_core.objects.folder import prepared_object_records

    ids = sorted(o.id for o in prepared_object_records(objects_dir))
    meshes: dict[str, Any] = {}
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        oid = ids[int(rng.integers(len(ids)))]
        if oid not in meshes:
            meshes[oid] = trimesh.load(objects_dir / oid / "mesh" / "simplified.obj", force="mesh")
        point, _ = trimesh.sample.sample_surface(meshes[oid], 1, seed=int(rng.integers(2**31)))
        out.append(
            (oid, np.asarray(point[0], dtype=np.float64), float(scales[int(rng.integers(len(scales)))]))
        )
    return out


def run_case(hand: str, grasp_type: str, objects_dir: Path, points: list[Any], args: Any) -> dict[str, Any]:
    from dexonomy_core.grasp_at import GraspAtSession

    t0 = time.perf_counter()
    session = GraspAtSession(hand, objects_dir, nearest_first=not args.aligner_order)
    oid, p, s = points[0]
    session.grasp_at(oid, p, grasp_type, scale=s, radius_m=args.radius, budget_s=args.budget_s)
    warmup = time.perf_counter() - t0
    per_click = []
    for oid, p, s in points:
        r = session.grasp_at(
            oid, p, grasp_type, scale=s, radius_m=args.radius, budget_s=args.budget_s, seed=args.seed
        )
        per_click.append(
            {
                "object": oid,
                "scale": s,
                "first_s": r.seconds_to_first,
                "seconds": r.seconds,
                "rounds": r.rounds,
                "attempts": len(r.attempts),
                "distance_m": r.distances_m[0] if r.distances_m else None,
            }
        )
        print(f"  {hand} {grasp_type} {oid} @ {s:g}: first {r.seconds_to_first}, {r.distances_m}", flush=True)
    session.close()
    firsts = [c["first_s"] for c in per_click if c["first_s"] is not None]
    dists = [c["distance_m"] for c in per_click if c["distance_m"] is not None]
    return {
        "hand": hand,
        "type": grasp_type,
        "clicks": len(per_click),
        "warmup_s": warmup,
        "found_share": len(firsts) / len(per_click),
        "first_median_s": float(np.median(firsts)) if firsts else None,
        "first_p90_s": float(np.percentile(firsts, 90)) if firsts else None,
        "distance_median_m": float(np.median(dists)) if dists else None,
        "within_1_5cm_share": sum(d <= 0.015 for d in dists) / len(per_click),
        "per_click": per_click,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--objects", required=True, type=Path)
    ap.add_argument(
        "--cases", nargs="+", default=["shadow:11", "shadow:14", "shadow:16", "allegro:fingertip"]
    )
    ap.add_argument("--clicks", type=int, default=50)
    ap.add_argument("--scales", nargs="+", type=float, default=[0.08, 0.11, 0.14])
    ap.add_argument("--budget-s", type=float, default=5.0)
    ap.add_argument("--radius", type=float, default=0.01, help="metres around the click")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--aligner-order", action="store_true", help="refine candidates in the aligner's order (A/B)"
    )
    ap.add_argument("--json", default="out/bench/grasp_at.json")
    args = ap.parse_args()

    points = clicks(args.objects, args.clicks, args.scales, args.seed)
    results = []
    rows = []
    for case in args.cases:
        hand, grasp_type = case.split(":")
        r = run_case(hand, grasp_type, args.objects, points, args)
        results.append(r)
        rows.append(
            [hand, grasp_type, r["clicks"], f"{100 * r['found_share']:.0f} %", r["first_median_s"], r["first_p90_s"],
             None if r["distance_median_m"] is None else 1000 * r["distance_median_m"],
             f"{100 * r['within_1_5cm_share']:.0f} %", r["warmup_s"]]
        )  # fmt: skip
        write_json(args.json, {"bench": "grasp_at", "objects": str(args.objects.resolve()), "scales": args.scales,
                               "budget_s": args.budget_s, "radius_m": args.radius, "seed": args.seed,
                               "nearest_first": not args.aligner_order, "results": results})  # fmt: skip
    print_table(
        f"grasp-at, {args.clicks} random clicks per case, budget {args.budget_s:g} s",
        ["hand", "type", "clicks", "found", "first median s", "first p90 s", "nearest contact mm",
         "within 1.5 cm", "warm-up s"],
        rows,
    )  # fmt: skip
    print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
