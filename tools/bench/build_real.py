"""A real `dexonomy build`: a plan run to the end (resumable), its summary per grasp-type group,
and its report with the contact sheet of each type's best grasp.

    python tools/bench/build_real.py --objects-dir out/objects/ycb --out out/build_shadow_all
        [--hand shadow] [--types all] [--scales 0.05,0.08] [--attempts 2] [--jobs 2]
        [--report out/report_shadow_all] [--json docs/bench/build_shadow_all_ycb_cpu.json]

Running it again on the same --out resumes the build (the seconds then cover the last run only).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--objects-dir", default="out/objects/ycb")
    ap.add_argument("--out", required=True)
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--types", default="all")
    ap.add_argument("--scales", default="0.05,0.08")
    ap.add_argument("--attempts", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--report", default=None, help="also write `dexonomy report` here")
    ap.add_argument("--json", default="out/bench/build_real.json")
    args = ap.parse_args()

    from dexonomy_core.build import BuildPlan, ExecutorOptions, build
    from dexonomy_core.taxonomy import resolve_grasp_type

    plan = BuildPlan(
        hands=[args.hand],
        types=[args.types],
        objects=[str(Path(args.objects_dir).resolve())],
        scales=[float(s) for s in args.scales.split(",")],
        attempts=args.attempts,
        seeds=[0],
    )
    t = time.perf_counter()
    summary = build(plan, args.out, options=ExecutorOptions(jobs=args.jobs))
    seconds = time.perf_counter() - t
    groups: dict[str, list[int]] = {}
    typed_ok = 0
    for slug, r in summary["per_type"].items():
        group = resolve_grasp_type(slug).group or "fingertip"
        acc = groups.setdefault(str(group), [0, 0])
        acc[0] += r["attempts"]
        acc[1] += r["successes"]
        typed_ok += r["successes"] > 0
    by_group = {
        g: {"attempts": a, "successes": s, "gsr": s / a if a else None} for g, (a, s) in groups.items()
    }
    rows = [[g, v["attempts"], v["successes"], f"{100 * (v['gsr'] or 0):.1f} %"] for g, v in by_group.items()]
    print_table(
        f"build {args.hand} {args.types} ({summary['units_finished']} units)",
        ["group", "attempts", "successes", "GSR"],
        rows,
    )
    report = None
    if args.report:
        from dexonomy_core.report import write_report

        written = write_report(args.out, args.report)
        report = {
            "page": str(written.page),
            "figures": {k: str(v) for k, v in written.figures.items()},
            "notes": written.notes,
        }
    write_json(
        args.json,
        {
            "bench": "build_real",
            "plan": {"hands": plan.hands, "types": plan.types, "objects": args.objects_dir, "scales": plan.scales,
                     "attempts": plan.attempts, "seeds": plan.seeds, "jobs": args.jobs},
            "seconds": seconds,
            "units_planned": summary["units_planned"],
            "units_finished": summary["units_finished"],
            "attempts": summary["attempts"],
            "successes": summary["successes"],
            "gsr": summary["gsr"],
            "osr": summary["osr"],
            "cln_mean": summary["cln_mean"],
            "pd_max_mm": summary["pd_max_mm"],
            "types": len(summary["per_type"]),
            "types_with_a_success": typed_ok,
            "by_group": by_group,
            "per_type": summary["per_type"],
            "report": report,
        },
    )  # fmt: skip


if __name__ == "__main__":
    main()
