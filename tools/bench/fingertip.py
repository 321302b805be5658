"""The paper's headline experiment: Allegro fingertip grasps on an object set x scales.

    python tools/bench/fingertip.py [--objects-src ../shared/objects/ycb] [--objects-dir out/objects/ycb]
        [--scales 0.05,0.08,0.11,0.14,0.17,0.20] [--attempts 20] [--epochs 2] [--friction normal,hard]
        [--only ID,...] [--jobs N] [--seed S] [--json out/bench/fingertip.json] [--align JSON] [--refine JSON]
        [--tag T]

Prepares the objects once (cached), runs ``dexonomy synth`` per friction setting in a run folder
of its own (resumable), and prints the metrics next to the paper's (GSR 60.5 %, OSR 96.5 %,
CDC 0.21 mm, PD 0, SPD 0, CLN 4.38). The full protocol is 18 objects x 6 scales x 20 attempts;
pass smaller ``--scales/--attempts/--only`` for a routine run: the protocol that ran is printed
and written to the JSON.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import add_override_args, overrides_of, print_table, write_json

REPO = Path(__file__).resolve().parents[2]
PAPER = {
    "gsr": 0.605,
    "osr": 0.9653,
    "cdc_median_mm": 0.21,
    "pd_max_mm": 0.0,
    "spd_max_mm": 0.0,
    "cln_mean": 4.38,
}
GOALS = {
    "gsr": (">=", 0.605),
    "osr": (">=", 0.96),
    "cdc_median_mm": ("<=", 0.21),
    "pd_max_mm": ("<=", 0.0),
    "spd_max_mm": ("<=", 0.0),
    "cln_mean": (">=", 4.0),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--objects-src",
        default=str(REPO.parent / "shared" / "objects" / "ycb"),
        help="raw meshes to prepare into --objects-dir (cached); '' uses --objects-dir as prepared",
    )
    ap.add_argument("--objects-dir", default="out/objects/ycb")
    ap.add_argument("--runs-dir", default="out/bench/fingertip_runs")
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--type", default="fingertip")
    ap.add_argument("--scales", default="0.05,0.08,0.11,0.14,0.17,0.20")
    ap.add_argument("--attempts", type=int, default=20)
    ap.add_argument("--epochs", type=int, default=2)
    ap.add_argument("--friction", default="normal,hard")
    ap.add_argument("--only", default=None)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--no-evolve", action="store_true")
    ap.add_argument("--seed", type=int, default=0, help="root seed of the run (its run folder says it)")
    ap.add_argument("--json", default="out/bench/fingertip.json")
    add_override_args(ap)
    args = ap.parse_args()
    overrides = overrides_of(args)

    from dexonomy_core.cli.align import parse_scales
    from dexonomy_core.objects.batch import prepare_batch
    from dexonomy_core.synth import SynthConfig, synthesize

    t0 = time.perf_counter()
    if args.objects_src:
        prepare_batch([args.objects_src], args.objects_dir, jobs=args.jobs)
    prep_s = time.perf_counter() - t0
    scales = parse_scales(args.scales)
    only = [x for x in args.only.split(",")] if args.only else None
    rows, results = [], {}
    for friction in args.friction.split(","):
        tag = (
            f"{args.hand}_{args.type}_{friction}_a{args.attempts}_e{args.epochs}_s{len(scales)}"
            + ("_noevo" if args.no_evolve else "")
            + (f"_seed{args.seed}" if args.seed else "")
            + args.tag
        )
        values = dict(
            hand=args.hand, types=args.type, objects_dir=args.objects_dir, out=str(Path(args.runs_dir) / tag),
            scales=scales, attempts=args.attempts, epochs=args.epochs, friction=friction, device=args.device,
            objects=only, evolve=not args.no_evolve, seed=args.seed, sinks=[], **overrides,
        )  # fmt: skip
        if args.jobs:
            values["jobs"] = args.jobs
        summary = synthesize(SynthConfig(**values))
        results[friction] = summary
        for key, paper in PAPER.items():
            ours = summary.get(key)
            op, goal = GOALS[key]
            met = ours is not None and (ours >= goal if op == ">=" else ours <= goal)
            rows.append(
                [
                    friction,
                    key,
                    ours,
                    paper if friction == "normal" else "-",
                    f"{op} {goal}",
                    "yes" if met else "no",
                ]
            )
        rows.append([friction, "attempts", summary["attempts"], "-", "-", ""])
        rows.append([friction, "attempts_per_second", summary.get("attempts_per_second"), 323.4, "-", ""])
        rows.append([friction, "validated_per_second", summary.get("validated_per_second"), "-", "-", ""])
    protocol = f"{args.hand} {args.type}, objects {only or 'all'} of {args.objects_src or args.objects_dir}, scales {scales}, {args.attempts} attempts, {args.epochs} epochs, seed {args.seed}, alignment on {args.device}, overrides {overrides}"
    print_table(
        f"fingertip benchmark ({protocol})", ["friction", "metric", "ours", "paper", "goal", "met"], rows
    )
    out = write_json(
        args.json,
        {
            "bench": "fingertip",
            "protocol": protocol,
            "overrides": overrides,
            "prepare_seconds": prep_s,
            "results": results,
            "paper": PAPER,
        },
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
