"""MuJoCo Warp validator against the CPU validator on the same grasps: per-grasp verdict
agreement (2x2 tables) at both frictions, validated grasps/s of each, worlds per batch, GPU memory.

    python tools/bench/validate_mjwarp.py RUN [RUN ...] [--per-run 100] [--seed 0]
        [--device cuda] [--jobs 16] [--frictions normal hard] [--worlds 6144]
        [--variants '[{}, {"iterations": 50}]'] [--json docs/bench/validate_mjwarp_<machine>.json]

RUN: run folders of ``dexonomy synth`` (read only; their prepared objects are read from the
run's ``config.json``). Every attempt that reached the run's validation is a grasp here;
``--per-run N`` keeps seeded random object-scales of each run until they hold N grasps
(0: all), so that batches are as large as in a run. Each friction: the CPU validator
(``validate:mujoco``, ``--jobs`` processes, its default settings) once, then the MuJoCo Warp
validator (``validate:mjwarp``) once per variant (a JSON object of its settings over the
defaults; calibration compares several). The first MuJoCo Warp batch compiles Warp's kernels
(tens of seconds on a CPU, minutes on a fresh GPU machine): a one-grasp warm-up runs first
and is timed apart. Rates are grasps over wall time, penetration failures (no simulation)
included, as a run sees them.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def load_grasps(runs: list[str], per_run: int, seed: int) -> list[tuple[str, str, list[Any]]]:
    """(run name, objects folder, refined-grasp records) per run."""
    from dexonomy_core.validation import _run_records

    out = []
    for run in runs:
        records, synth, _ = _run_records(Path(run), False)
        if per_run and per_run < len(records):  # whole object-scales: a batch is one's grasps
            units: dict[tuple[str, float], list[Any]] = defaultdict(list)
            for r in records:
                units[(r.object_id, r.scale)].append(r)
            keys = sorted(units)
            random.Random(seed).shuffle(keys)
            records = []
            for k in keys:
                if len(records) >= per_run:
                    break
                records += units[k]
        out.append((Path(run).name, str(synth["objects_dir"]), records))
    return out


def judge(
    name: str, config: dict[str, Any], objects_dir: str, records: list[Any]
) -> tuple[dict[str, Any], float]:
    """Id -> validation record of every grasp, and the wall time, of one stage over ``records``."""
    from dexonomy_core.plugins import registries

    stage = registries().stages.get_stage("validate", name)({**config, "objects_dir": objects_dir})
    try:
        t0 = time.perf_counter()
        result = stage.run(records)
        wall = time.perf_counter() - t0
    finally:
        stage.close()
    out = {g.id: g.validation for g in result.output}
    out.update({d.id: d.record.validation for d in result.drops})
    return out, wall


def gpu_memory(device: str) -> dict[str, float] | None:
    if not device.startswith("cuda"):
        return None
    import warp as wp

    dev = wp.get_device(device)
    out = {"total_gib": dev.total_memory / 2**30, "free_gib_now": dev.free_memory / 2**30}
    if wp.is_mempool_enabled(dev):
        out["mempool_high_gib"] = wp.get_mempool_used_mem_high(dev) / 2**30
    return out


def table(cpu: dict[str, Any], warp: dict[str, Any]) -> dict[str, int]:
    """2x2 counts: cpu_ok/warp_ok, cpu_ok/warp_fail, cpu_fail/warp_ok, cpu_fail/warp_fail."""
    t = {"both_succeed": 0, "cpu_only": 0, "warp_only": 0, "both_fail": 0}
    for i, c in cpu.items():
        a, b = bool(c.success), bool(warp[i].success)
        t["both_succeed" if a and b else "cpu_only" if a else "warp_only" if b else "both_fail"] += 1
    return t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--per-run", type=int, default=100, help="random grasps kept per run (0: all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--jobs", type=int, default=2, help="processes of the CPU validator")
    ap.add_argument("--frictions", nargs="+", default=["normal", "hard"])
    ap.add_argument("--worlds", type=int, default=6144, help="most worlds in one MuJoCo Warp batch")
    ap.add_argument("--variants", default="[{}]", help="JSON list of validate:mjwarp settings to compare")
    ap.add_argument("--no-cpu", action="store_true", help="skip the CPU validator (rates only)")
    ap.add_argument("--json", default="out/bench/validate_mjwarp.json")
    args = ap.parse_args()
    variants: list[dict[str, Any]] = json.loads(args.variants)

    from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig

    t0 = time.perf_counter()
    sources = load_grasps(args.runs, args.per_run, args.seed)
    n_all = sum(len(r) for _, _, r in sources)
    print(
        f"grasps: {n_all} from {', '.join(f'{n} ({len(r)})' for n, _, r in sources)}, read in {time.perf_counter() - t0:.1f} s"
    )
    base = {"device": args.device, "worlds": args.worlds}
    warmup: dict[str, float] = {}
    for _, objects_dir, records in sources:  # each hand's kernels compile on its first batch
        if records and records[0].hand not in warmup:
            t0 = time.perf_counter()
            judge("mjwarp", {**base, **variants[0]}, objects_dir, records[:1])
            warmup[records[0].hand] = time.perf_counter() - t0
    print(f"MuJoCo Warp warm-up (kernel compile + one grasp) per hand, s: {warmup}")

    results: dict[str, Any] = {}
    rows = []
    for friction in args.frictions:
        cpu: dict[str, Any] = {}
        cpu_wall = 0.0
        if not args.no_cpu:
            for _, objects_dir, records in sources:
                v, wall = judge("mujoco", {"friction": friction, "jobs": args.jobs}, objects_dir, records)
                cpu.update(v)
                cpu_wall += wall
            rows.append(
                [
                    friction,
                    f"CPU validate:mujoco --jobs {args.jobs}",
                    n_all,
                    sum(v.success for v in cpu.values()),
                    "",
                    "",
                    cpu_wall,
                    n_all / cpu_wall,
                ]
            )
        per_variant = []
        for variant in variants:
            cfg = {**base, **variant, "friction": friction}
            warp: dict[str, Any] = {}
            wall_all = 0.0
            per_run: dict[str, Any] = {}
            for run_name, objects_dir, records in sources:
                v, wall = judge("mjwarp", cfg, objects_dir, records)
                warp.update(v)
                wall_all += wall
                per_run[run_name] = {"grasps": len(records), "wall_s": wall}
                if cpu:
                    sub = {r.id: cpu[r.id] for r in records}
                    per_run[run_name]["table"] = table(sub, {i: v[i] for i in sub})
            units: dict[tuple[str, float], int] = defaultdict(int)
            for _, _, records in sources:
                for r in records:
                    units[(r.object_id, r.scale)] += 1
            worlds = min(args.worlds // 6, max(units.values())) * 6
            entry: dict[str, Any] = {
                "settings": MjwarpValidateConfig(**cfg).protocol(),
                "grasps": n_all,
                "successes": sum(bool(x.success) for x in warp.values()),
                "wall_s": wall_all,
                "grasps_per_s": n_all / wall_all,
                "largest_batch_worlds": worlds,
                "per_run": per_run,
                "gpu_memory": gpu_memory(args.device),
            }
            agree = ""
            if cpu:
                t = table(cpu, warp)
                entry["table"] = t
                entry["agreement"] = (t["both_succeed"] + t["both_fail"]) / n_all
                agree = f"{100 * entry['agreement']:.1f} %"
                disagree = [i for i in cpu if bool(cpu[i].success) != bool(warp[i].success)]
                entry["disagreements"] = [
                    {"id": i, "cpu": cpu[i].reason or "held", "mjwarp": warp[i].reason or "held"}
                    for i in disagree[:50]
                ]
            per_variant.append(entry)
            t = entry.get("table", {})
            rows.append([friction, f"MuJoCo Warp {args.device} {json.dumps(variant)}", n_all, entry["successes"],
                         agree, f"{t.get('cpu_only', '')}/{t.get('warp_only', '')}", wall_all, n_all / wall_all])  # fmt: skip
        results[friction] = {
            "cpu": {"jobs": args.jobs, "successes": sum(bool(v.success) for v in cpu.values()), "wall_s": cpu_wall,
                    "grasps_per_s": n_all / cpu_wall if cpu_wall else None} if cpu else None,
            "mjwarp": per_variant,
        }  # fmt: skip
    print_table(
        f"validate:mjwarp vs validate:mujoco, {n_all} grasps",
        [
            "friction",
            "validator",
            "grasps",
            "successes",
            "agreement",
            "cpu-only/warp-only",
            "wall s",
            "grasps/s",
        ],
        rows,
    )
    import mujoco
    import mujoco_warp
    import warp

    path = write_json(
        args.json,
        {
            "bench": "validate_mjwarp",
            "runs": [str(Path(r).resolve()) for r in args.runs],
            "per_run": args.per_run,
            "seed": args.seed,
            "device": args.device,
            "warmup_s": warmup,
            "results": results,
            "versions": {
                "mujoco": mujoco.__version__,
                "mujoco_warp": mujoco_warp.__version__,
                "warp": warp.__version__,
            },
        },
    )
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
