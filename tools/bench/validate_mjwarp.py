"""MuJoCo Warp validator against the CPU validator on the same grasps: per-grasp verdict
agreement (2x2 tables) at both frictions, validated grasps/s of each, worlds per batch, GPU memory.

    python tools/bench/validate_mjwarp.py RUN [RUN ...] [--per-run 100] [--seed 0]
        [--device cuda] [--jobs 16] [--frictions normal hard] [--worlds 32768]
        [--variants '[{}, {"iterations": 50}]'] [--json docs/bench/validate_mjwarp_<machine>.json]

RUN: run folders of ``dexonomy synth`` (read only; their prepared objects are read from the
run's ``config.json``). Every attempt that reached the run's validation is a grasp here;
``--per-run N`` keeps seeded random object-scales of each run until they hold N grasps
(0: all), so that batches are as large as in a run. Each friction: the CPU validator
(``validate:mujoco``, ``--jobs`` processes, its default settings) once, then the MuJoCo Warp
validator (``validate:mjwarp``, ``--jobs`` host processes, one call per hand) once per
variant (a JSON object of its settings over the defaults; calibration compares several). The first MuJoCo Warp batch compiles Warp's kernels
(tens of seconds on a CPU, minutes on a fresh GPU machine): a warm-up batch per hand runs
first and is timed apart. Rates are grasps over wall time, penetration failures (no simulation)
included, as a run sees them.

For a machine without the runs (the GPU machine), ``--export-records FILE`` writes the chosen
grasps (poses only) to one file that replaces the RUN arguments there, with ``--objects-dir``
naming the prepared objects; ``--save-cpu FILE`` / ``--load-cpu FILE`` keep the CPU
validator's verdicts and times between calls, and ``--warmup-only`` just compiles the kernels.
How docs/bench/validate_mjwarp_h100_*.json were made (one H100, Python 3.12, warp-lang without
its CPU compiler, xz-compressed, in two ~50 MB parts with the other wheels and the data):

    # here: the grasps of five runs, and one 600-grasp warm-up file per hand
    python tools/bench/validate_mjwarp.py out/dgb_runs*/... --per-run 0 --export-records records.pkl
    # there, call 1: install, then in parallel: each hand's kernels (setsid, 271-480 s) and the CPU pool
    validate_mjwarp.py allegro_warm.pkl --objects-dir OBJ --device cuda --warmup-only --warmup-grasps 600
    validate_mjwarp.py records.pkl --objects-dir OBJ --cpu-only --jobs 13 --save-cpu cpu.json
    # call 2 (warm machine, kernels cached):
    validate_mjwarp.py records.pkl --objects-dir OBJ --device cuda --load-cpu cpu.json --jobs 14 \
        --warmup-grasps 600 --worlds 49152 [--variants '[{"impratio": 10}]']

Warp's kernel cache (``WARP_CACHE_PATH``, 3 MB once xz-compressed) carried to a fresh machine
of the same kind spares the compile; so do the saved CPU verdicts the CPU pool.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from collections import defaultdict
from pathlib import Path
from types import SimpleNamespace
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def load_grasps(
    runs: list[str], per_run: int, seed: int, objects_dir: str | None = None
) -> list[tuple[str, str, list[Any]]]:
    """(run name, objects folder, refined-grasp records) per run (a ``.pkl`` of
    ``--export-records`` stands for the runs it was made from)."""
    import dataclasses
    import pickle

    from dexonomy_core.validation import _run_records

    out = []
    for run in runs:
        if run.endswith(".pkl"):
            for name, folder, records in pickle.loads(Path(run).read_bytes()):
                out.append((name, objects_dir or folder, records))
            continue
        records, synth, _ = _run_records(Path(run), False)
        if per_run and per_run < len(records):  # whole object-scales: a batch is one's grasps
            units: dict[tuple[str, float], list[Any]] = defaultdict(list)
            for r in records:
                units[(r.object_id, r.object_scale)].append(r)
            keys = sorted(units)
            random.Random(seed).shuffle(keys)
            records = []
            for k in keys:
                if len(records) >= per_run:
                    break
                records += units[k]
        name = f"{Path(run).parent.name}/{Path(run).name}"  # ids are unique within a run only
        records = [dataclasses.replace(r, id=f"{name}/{r.id}") for r in records]
        out.append((name, objects_dir or str(synth["objects_dir"]), records))
    return out


def judge(
    name: str, config: dict[str, Any], objects_dir: str, records: list[Any]
) -> tuple[dict[str, Any], float, list[int], list[Any], float]:
    """Id -> validation record of every grasp, the wall time, the worlds of each batch,
    where each batch's time went and the seconds of the host's part before the batches
    (MuJoCo Warp), of one stage over ``records``."""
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
    worlds, timings = list(getattr(stage, "batch_worlds", [])), list(getattr(stage, "batch_timings", []))
    return out, wall, worlds, timings, getattr(stage, "host_seconds", 0.0)


def timing_totals(timings: list[Any], host: float) -> dict[str, Any]:
    """Seconds per part summed over batches (``host``: before them), compactions and
    simulated world-steps."""
    import dataclasses

    out: dict[str, Any] = {"host": host}
    for t in timings:
        for k, v in dataclasses.asdict(t).items():
            if k != "worlds":
                out[k] = out.get(k, 0) + v
    return out


def gpu_memory(device: str) -> dict[str, Any] | None:
    if not device.startswith("cuda"):
        return None
    import warp as wp

    dev = wp.get_device(device)
    out = {"name": dev.name, "total_gib": dev.total_memory / 2**30, "free_gib_now": dev.free_memory / 2**30}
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


def write(args: Any, results: dict[str, Any], warmup: dict[str, float]) -> Path:
    import mujoco
    import mujoco_warp
    import warp

    return write_json(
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--per-run", type=int, default=100, help="random grasps kept per run (0: all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--jobs", type=int, default=2, help="processes of the CPU validator")
    ap.add_argument("--frictions", nargs="+", default=["normal", "hard"])
    ap.add_argument("--worlds", type=int, default=32768, help="most worlds in one MuJoCo Warp batch")
    ap.add_argument("--variants", default="[{}]", help="JSON list of validate:mjwarp settings to compare")
    ap.add_argument("--no-cpu", action="store_true", help="skip the CPU validator (rates only)")
    ap.add_argument("--objects-dir", default=None, help="prepared objects (default: each run's own)")
    ap.add_argument("--export-records", default=None, help="write the chosen grasps to this .pkl and stop")
    ap.add_argument("--save-cpu", default=None, help="write the CPU validator's verdicts and times here")
    ap.add_argument("--load-cpu", default=None, help="read them from here instead of running it")
    ap.add_argument("--warmup-only", action="store_true", help="compile MuJoCo Warp's kernels and stop")
    ap.add_argument("--cpu-only", action="store_true", help="run the CPU validator alone (with --save-cpu)")
    ap.add_argument("--warmup-grasps", type=int, default=200, help="grasps of each hand's warm-up batch")
    ap.add_argument("--per-call", choices=["hand", "run"], default="hand",
                    help="MuJoCo Warp validates all grasps of a hand in one call (as a dataset) or each run apart")  # fmt: skip
    ap.add_argument("--json", default="out/bench/validate_mjwarp.json")
    args = ap.parse_args()
    variants: list[dict[str, Any]] = json.loads(args.variants)

    from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig

    t0 = time.perf_counter()
    sources = load_grasps(args.runs, args.per_run, args.seed, args.objects_dir)
    if args.export_records:
        import dataclasses
        import pickle

        slim = [(n, d, [dataclasses.replace(r, contacts=()) for r in recs]) for n, d, recs in sources]
        Path(args.export_records).write_bytes(pickle.dumps(slim))
        print(f"wrote {sum(len(r) for _, _, r in slim)} grasps to {args.export_records}")
        return
    cpu_file = json.loads(Path(args.load_cpu).read_text()) if args.load_cpu else None
    n_all = sum(len(r) for _, _, r in sources)
    print(
        f"grasps: {n_all} from {', '.join(f'{n} ({len(r)})' for n, _, r in sources)}, read in {time.perf_counter() - t0:.1f} s"
    )
    base = {"device": args.device, "worlds": args.worlds, "jobs": args.jobs}
    warmup: dict[str, float] = {}
    if args.cpu_only:
        variants = []
    for _, objects_dir, records in (
        [] if args.cpu_only else sources
    ):  # each hand's kernels compile on its first batch
        if records and records[0].hand not in warmup:
            t0 = time.perf_counter()
            # a real batch (its size picks MuJoCo Warp's kernel variants, as the measured ones will)
            judge("mjwarp", {**base, **variants[0]}, objects_dir, records[: args.warmup_grasps])
            warmup[records[0].hand] = time.perf_counter() - t0
    print(f"MuJoCo Warp warm-up (kernel compile + one batch) per hand, s: {warmup}")
    if args.warmup_only:
        return

    results: dict[str, Any] = {}
    rows = []
    for friction in args.frictions:
        cpu: dict[str, Any] = {}
        cpu_wall = 0.0
        cpu_jobs = args.jobs
        if cpu_file is not None:
            saved = cpu_file[friction]
            cpu = {i: SimpleNamespace(**v) for i, v in saved["verdicts"].items()}
            cpu_wall, cpu_jobs = saved["wall_s"], saved["jobs"]
        elif not args.no_cpu:
            for _, objects_dir, records in sources:
                v, wall, *_ = judge("mujoco", {"friction": friction, "jobs": args.jobs}, objects_dir, records)
                cpu.update(v)
                cpu_wall += wall
            if args.save_cpu:
                saved_all = (
                    json.loads(Path(args.save_cpu).read_text()) if Path(args.save_cpu).is_file() else {}
                )
                saved_all[friction] = {
                    "jobs": args.jobs,
                    "wall_s": cpu_wall,
                    "verdicts": {i: {"success": bool(v.success), "reason": v.reason} for i, v in cpu.items()},
                }
                Path(args.save_cpu).write_text(json.dumps(saved_all))
        if cpu:
            ok = sum(bool(v.success) for v in cpu.values())
            rows.append(
                [
                    friction,
                    f"CPU validate:mujoco --jobs {cpu_jobs}",
                    n_all,
                    ok,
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
            worlds_seen: list[int] = []
            timings: list[Any] = []
            host_all = 0.0
            calls: dict[tuple[str, str], tuple[str, list[Any]]] = {}  # (objects, grasps) per call
            for run_name, objects_dir, records in sources:
                hand = records[0].hand if records else ""
                key = (objects_dir, hand) if args.per_call == "hand" else (run_name, "")
                calls.setdefault(key, (objects_dir, []))[1].extend(records)
            for objects_dir, records in calls.values():
                v, wall, batches, batch_timings, host = judge("mjwarp", cfg, objects_dir, records)
                host_all += host
                worlds_seen += batches
                timings += batch_timings
                warp.update(v)
                wall_all += wall
            for run_name, _, records in sources:
                per_run[run_name] = {"grasps": len(records)}
                if cpu:
                    sub = {r.id: cpu[r.id] for r in records}
                    per_run[run_name]["table"] = table(sub, {i: warp[i] for i in sub})
            entry: dict[str, Any] = {
                "variant": variant,
                "settings": MjwarpValidateConfig(**cfg).protocol(),
                "grasps": n_all,
                "successes": sum(bool(x.success) for x in warp.values()),
                "wall_s": wall_all,
                "grasps_per_s": n_all / wall_all,
                "batch_worlds": worlds_seen,
                "timings": timing_totals(timings, host_all),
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
            results[friction] = {"cpu": None, "mjwarp": per_variant}  # completed below
            write(args, results, warmup)  # a cut-off call keeps what it measured
            print(f"{friction} {json.dumps(variant)}: agreement {entry.get('agreement')}, {entry.get('table')},"
                  f" {n_all / wall_all:.1f} grasps/s, batches {worlds_seen} worlds, {entry['timings']}", flush=True)  # fmt: skip
            t = entry.get("table", {})
            rows.append([friction, f"MuJoCo Warp {args.device} {json.dumps(variant)}", n_all, entry["successes"],
                         agree, f"{t.get('cpu_only', '')}/{t.get('warp_only', '')}", wall_all, n_all / wall_all])  # fmt: skip
        results[friction] = {
            "cpu": {"jobs": cpu_jobs, "successes": sum(bool(v.success) for v in cpu.values()), "wall_s": cpu_wall,
                    "grasps_per_s": n_all / cpu_wall if cpu_wall else None} if cpu else None,
            "mjwarp": per_variant,
        }  # fmt: skip
        write(args, results, warmup)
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
    path = write(args, results, warmup)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
