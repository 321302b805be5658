"""Benchmark object pre-processing on real scans (default: the 18 YCB scans of ../shared).

Runs ``dexonomy objects prepare`` (the batch API, worker processes) on every mesh, then measures
each query surface independently of the pipeline:

* distance from 20k points sampled on the query surface to the *source* surface (normalised
  units: object AABB diagonal 2), median and 95th percentile;
* volume against the source's filled volume: the volume where the source's generalised winding
  number is >= 0.5, by 200k uniform samples of its box (a different estimator from the
  pipeline's grid), and against the plain enclosed volume where the merged source is watertight.

Prints a table and writes JSON. Usage::

    python tools/bench/objects.py [INPUT ...] [--jobs 1] [--out DIR] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
DEFAULT_INPUT = REPO.parent / "shared" / "objects" / "ycb"


def measure(obj, samples: int, volume_samples: int, seed: int) -> dict:
    """Independent fidelity figures for one prepared object (see the module docstring)."""
    import trimesh

    from dexonomy_core.objects.mesh_io import load_source_mesh
    from dexonomy_core.objects.surface import _sample_surface
    from dexonomy_core.objects.winding import SoupQuery, monte_carlo_volume

    info = obj.info
    vertices, faces = load_source_mesh(info["source"]["path"])
    finite = np.isfinite(vertices).all(axis=1)
    faces = faces[finite[faces].all(axis=1)]
    centre = np.asarray(info["normalisation"]["center"])
    scale = float(info["normalisation"]["scale"])
    src_v = (np.where(finite[:, None], vertices, 0.0) - centre) * scale
    query = SoupQuery(src_v, faces)
    qv, qf = obj.query_surface()
    points = _sample_surface(qv, qf, samples, seed)
    dist = query.distance(points)
    used = np.unique(faces)
    lo, hi = src_v[used].min(axis=0), src_v[used].max(axis=0)
    filled, filled_se = monte_carlo_volume(query, lo, hi, volume_samples, seed)
    merged = trimesh.Trimesh(src_v, faces, process=True)
    closed_volume = float(abs(merged.volume)) if merged.is_watertight else None
    volume = float(info["mass_properties"]["volume"])
    return {
        "dist_median": float(np.median(dist)),
        "dist_p95": float(np.percentile(dist, 95)),
        "dist_max": float(dist.max()),
        "volume": volume,
        "filled_volume": filled,
        "filled_volume_se": filled_se,
        "volume_error": volume / filled - 1.0,
        "watertight_source_volume": closed_volume,
        "volume_error_vs_watertight": (volume / closed_volume - 1.0) if closed_volume else None,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="*", type=Path, default=[DEFAULT_INPUT])
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--out", type=Path, default=None, help="objects folder (default: a temporary one)")
    parser.add_argument("--json", type=Path, default=REPO / "tools" / "bench" / "results" / "objects.json")
    parser.add_argument(
        "--reuse", action="store_true", help="keep finished objects (cache) instead of --force"
    )
    parser.add_argument("--samples", type=int, default=20_000)
    parser.add_argument("--volume-samples", type=int, default=200_000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    from dexonomy_core.objects.batch import prepare_batch
    from dexonomy_core.objects.folder import load_prepared_object

    out = args.out or Path(tempfile.mkdtemp(prefix="dexonomy-bench-objects-"))
    started = time.perf_counter()
    done = {"n": 0}

    def on_record(record: dict) -> None:
        done["n"] += 1
        tag = record.get("id") or record["source"]
        extra = f" {record['seconds']:.1f}s" if record["status"] == "ok" else f" {record.get('reason', '')}"
        print(f"[{done['n']}] {tag}: {record['status']}{extra}", flush=True)

    result = prepare_batch(args.inputs, out, jobs=args.jobs, force=not args.reuse, on_record=on_record)
    wall = time.perf_counter() - started

    rows = []
    for record in sorted(result.records, key=lambda r: r.get("id") or ""):
        row = {"id": record.get("id"), "status": record["status"], "reason": record.get("reason")}
        if record["status"] in ("ok", "cached"):
            obj = load_prepared_object(out / record["id"])
            row.update(
                seconds=obj.info["seconds"],
                pieces=obj.info["decomposition"]["pieces"],
                vertices=obj.info["query_surface"]["vertices"],
                genus=obj.info["query_surface"]["genus"],
                grid_h=obj.info["query_surface"]["grid_h"],
                peak_rss_mb=obj.info["peak_rss_mb"],
                **measure(obj, args.samples, args.volume_samples, args.seed),
            )
        rows.append(row)
    ok = [r for r in rows if r["status"] in ("ok", "cached")]

    def agg(key: str, fn) -> float | None:
        values = [r[key] for r in ok if r.get(key) is not None]
        return float(fn(values)) if values else None

    summary = {
        "objects": len(rows),
        "succeeded": len(ok),
        "success_rate": len(ok) / len(rows) if rows else 0.0,
        "jobs": args.jobs,
        "wall_s": wall,
        "seconds_per_object_mean": agg("seconds", np.mean),
        "seconds_per_object_median": agg("seconds", np.median),
        "seconds_per_object_max": agg("seconds", np.max),
        "pieces_mean": agg("pieces", np.mean),
        "pieces_max": agg("pieces", np.max),
        "peak_rss_mb_max": agg("peak_rss_mb", np.max),
        "dist_median_median": agg("dist_median", np.median),
        "dist_median_max": agg("dist_median", np.max),
        "dist_p95_median": agg("dist_p95", np.median),
        "dist_p95_max": agg("dist_p95", np.max),
        "volume_error_abs_max": agg("volume_error", lambda v: np.max(np.abs(v))),
        "goals": {"success": "18/18", "dist_median": 0.005, "dist_p95": 0.02, "volume_error": 0.10},
    }
    summary["goals_met"] = bool(
        summary["success_rate"] == 1.0
        and (summary["dist_median_max"] or 1) <= 0.005
        and (summary["dist_p95_max"] or 1) <= 0.02
        and (summary["volume_error_abs_max"] or 1) <= 0.10
    )

    header = f"{'id':28s} {'status':6s} {'s':>6s} {'pieces':>6s} {'verts':>6s} {'genus':>5s} {'h':>6s} {'MB':>6s} {'d_med':>7s} {'d_p95':>7s} {'dV%':>6s} {'dVwt%':>6s}"
    print()
    print(header)
    print("-" * len(header))
    for r in rows:
        if r["status"] == "failed":
            print(f"{r['id']!s:28s} failed {r['reason']}")
            continue
        wt = (
            f"{100 * r['volume_error_vs_watertight']:6.2f}"
            if r["volume_error_vs_watertight"] is not None
            else "     -"
        )
        print(
            f"{r['id']:28s} {r['status']:6s} {r['seconds']:6.1f} {r['pieces']:6d} {r['vertices']:6d} {r['genus']:5d} {r['grid_h']:6.4f} "
            f"{r['peak_rss_mb']:6.0f} {r['dist_median']:7.4f} {r['dist_p95']:7.4f} {100 * r['volume_error']:6.2f} {wt}"
        )
    print("-" * len(header))
    print(
        f"success {summary['succeeded']}/{summary['objects']}; s/object mean {summary['seconds_per_object_mean']:.1f} "
        f"(median {summary['seconds_per_object_median']:.1f}, max {summary['seconds_per_object_max']:.1f}) with --jobs {args.jobs}, "
        f"wall {wall:.0f} s; pieces mean {summary['pieces_mean']:.1f} (max {summary['pieces_max']:.0f}); "
        f"peak RSS {summary['peak_rss_mb_max']:.0f} MB"
    )
    print(
        f"query surface vs source: median distance max {summary['dist_median_max']:.4f} (goal 0.005), "
        f"p95 max {summary['dist_p95_max']:.4f} (goal 0.02), |volume error| max {100 * summary['volume_error_abs_max']:.2f}% (goal 10%) "
        f"-> goals met: {summary['goals_met']}"
    )
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"summary": summary, "objects": rows, "out": str(out)}, indent=2) + "\n")
    print(f"JSON: {args.json}")


if __name__ == "__main__":
    main()
