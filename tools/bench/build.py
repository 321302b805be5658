"""`dexonomy build` on this machine: scaling of the executors and the driver's cost per unit.

    python tools/bench/build.py [--objects-dir out/objects/ycb] [--only ID,...] [--tiny 100000]
        [--no-scaling] [--json docs/bench/build_cpu.json]

1. Scaling: the same plan (Allegro fingertip, the objects x 2 scales x 2 seeds, 4 attempts) with
   ``--executor local --jobs 1``, ``--jobs 2`` and ``--executor ray`` on 2 CPUs (Ray started by
   the build, and started before it as on a cluster), each into a fresh folder: units/s and
   attempts/s, each as a ratio to ``--jobs 1`` of this run; the grasps of the builds are checked
   equal.
2. Scheduling overhead: ``--tiny`` units that do nothing but the bookkeeping (a no-op unit
   function) through the driver's loop (``units.jsonl`` appended per unit) with the local and
   the ray executor: ms per unit, and the driver's peak memory.
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def noop(unit: dict[str, Any], dataset_dir: str) -> dict[str, Any]:
    """A unit that does nothing (the bookkeeping alone)."""
    return {"key": unit["object_id"], "attempts": 0, "successes": 0}


def scaling(objects_dir: str, only: list[str] | None, root: Path) -> list[dict[str, Any]]:
    from dexonomy_core.build import BuildPlan, ExecutorOptions, build, iter_grasps

    plan = BuildPlan(
        hands=["allegro"], types=["fingertip"], objects=[objects_dir], only=only, scales=[0.05, 0.08],
        attempts=4, seeds=[0, 1],
    )  # fmt: skip
    rows, grasps = [], {}
    for name, executor, jobs in (
        ("local --jobs 1", "local", 1),
        ("local --jobs 2", "local", 2),
        ("ray, 2 CPUs", "ray", 2),
        ("ray, 2 CPUs, started before", "ray", 2),
    ):
        out = root / name.replace(" ", "_").replace(",", "")
        if name.endswith("started before"):
            import ray

            ray.init(num_cpus=jobs, include_dashboard=False, log_to_driver=False)  # the executor joins it
        t = time.perf_counter()
        summary = build(plan, out, executor=executor, options=ExecutorOptions(jobs=jobs))
        seconds = time.perf_counter() - t
        if name.endswith("started before"):
            ray.shutdown()
        grasps[name] = sorted((g.id, g.success) for g in iter_grasps(out))
        rows.append({
            "executor": name, "units": summary["units_finished"], "attempts": summary["attempts"],
            "seconds": seconds, "units_per_s": summary["units_finished"] / seconds,
            "attempts_per_s": summary["attempts"] / seconds,
        })  # fmt: skip
    base = rows[0]
    for r in rows:
        r["speedup_vs_jobs1"] = r["attempts_per_s"] / base["attempts_per_s"]
    same = len({json.dumps(v) for v in grasps.values()}) == 1
    for r in rows:
        r["same_grasps_as_jobs1"] = same
    return rows


def overhead(n: int, root: Path) -> list[dict[str, Any]]:
    from dexonomy_core.build.executor import ExecutorOptions
    from dexonomy_core.build.run import _append
    from dexonomy_core.plugins import registries

    units = [
        {"hand": "allegro", "grasp_type": "fingertip", "objects_dir": "/objects", "object_id": f"o{i}",
         "scale": 0.05, "friction": "normal", "seed": 0}
        for i in range(n)
    ]  # fmt: skip
    rows = []
    for name in ("local", "ray"):
        out = root / f"tiny_{name}"
        out.mkdir(parents=True)
        runner = registries().executors.get(name)(ExecutorOptions(jobs=2))
        t = time.perf_counter()
        done = 0
        for outcome in runner.run(noop, units, str(out)):
            _append(out, outcome)
            done += outcome.result is not None
        seconds = time.perf_counter() - t
        runner.close()
        rows.append({
            "executor": name, "units": n, "done": done, "seconds": seconds, "ms_per_unit": 1000 * seconds / n,
            "driver_peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        })  # fmt: skip
    return rows


def _print(title: str, rows: list[dict[str, Any]]) -> None:
    print_table(title, list(rows[0]), [list(r.values()) for r in rows])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--objects-dir", default="out/objects/ycb")
    ap.add_argument("--only", default="011_banana,025_mug,055_baseball,061_foam_brick")
    ap.add_argument("--tiny", type=int, default=100_000, help="no-op units of the overhead part (0: skip it)")
    ap.add_argument("--no-scaling", action="store_true", help="skip the scaling part (overhead only)")
    ap.add_argument("--json", default="out/bench/build.json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_build_") as tmp:
        root = Path(tmp)
        scale_rows = []
        if not args.no_scaling:
            scale_rows = scaling(
                str(Path(args.objects_dir).resolve()), args.only.split(",") if args.only else None, root
            )
            _print("scaling (same plan)", scale_rows)
        tiny_rows = overhead(args.tiny, root) if args.tiny else []
        if tiny_rows:
            _print(f"scheduling overhead ({args.tiny} no-op units)", tiny_rows)
    write_json(args.json, {"bench": "build", "scaling": scale_rows, "overhead": tiny_rows})


if __name__ == "__main__":
    main()
