"""The paper's modular ablation on an object set: the full pipeline against the pipeline
without alignment optimisation, without alignment filters, without refinement, and without
template evolution (paper Table "Modular ablation": evolution helps, refinement is crucial).

    python tools/bench/ablate.py [--objects-dir out/objects/ycb] [--only ID,...]
        [--scales 0.08,0.14] [--attempts 6] [--epochs 2] [--friction normal] [--jobs N]
        [--json out/bench/ablate.json]

How each row is made (configuration of the same stages, nothing else changes):
- ``no_align_opt``: alignment with 1 Adam step of step size ~0 (the sampled pose as it is);
- ``no_align_filters``: contact-match thresholds opened (10 m, 180°), skeleton and quality
  filters off (pose sanity and de-duplication, the selection, stay);
- ``no_refine``: refinement reduced to one MuJoCo step (its filters and the pre-grasp /
  squeeze poses still run, so this row is "the aligned hand pose as the grasp");
- ``no_evolve``: no template evolution between epochs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json

VARIANTS = {
    "full": {},
    "no_align_opt": {"align": {"steps": 1, "lr_rot": 1e-12, "lr_trans": 1e-12, "lr_scale": 1e-12}},
    "no_align_filters": {
        "align": {
            "max_contact_dist": 10.0,
            "max_contact_angle_deg": 180.0,
            "max_contact_dist_loose": 10.0,
            "max_contact_angle_loose_deg": 180.0,
            "skeleton_filter": False,
            "quality": False,
        }
    },
    "no_refine": {"refine": {"outer_steps": 1, "substeps": 1}},
    "no_evolve": {"evolve": False},
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--objects-dir", default="out/objects/ycb")
    ap.add_argument("--runs-dir", default="out/bench/ablate_runs")
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--type", default="fingertip")
    ap.add_argument("--only", default=None)
    ap.add_argument("--scales", default="0.08,0.14")
    ap.add_argument("--attempts", type=int, default=6)
    ap.add_argument("--epochs", type=int, default=2)
    ap.add_argument("--friction", default="normal")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--json", default="out/bench/ablate.json")
    args = ap.parse_args()

    from dexonomy_core.cli.align import parse_scales
    from dexonomy_core.synth import SynthConfig, synthesize

    scales = parse_scales(args.scales)
    only = args.only.split(",") if args.only else None
    rows, results = [], {}
    for name in args.variants.split(","):
        tag = f"{name}_{args.hand}_{args.type}_{args.friction}_a{args.attempts}_e{args.epochs}_s{len(scales)}"
        values = dict(
            hand=args.hand, types=args.type, objects_dir=args.objects_dir, out=str(Path(args.runs_dir) / tag),
            scales=scales, attempts=args.attempts, epochs=args.epochs, friction=args.friction, objects=only, sinks=[],
        )  # fmt: skip
        values.update(VARIANTS[name])
        if args.jobs:
            values["jobs"] = args.jobs
        s = synthesize(SynthConfig(**values))
        results[name] = s
        rows.append(
            [
                name,
                s["attempts"],
                s["successes"],
                s["gsr"],
                s["gsr_requested"],
                s["osr"],
                s.get("pd_max_mm"),
                s.get("cln_mean"),
            ]
        )
    protocol = f"{args.hand} {args.type}, {args.objects_dir} objects {only or 'all'}, scales {scales}, {args.attempts} attempts, {args.epochs} epochs, {args.friction}"
    print_table(
        f"ablation ({protocol})",
        ["variant", "attempts", "successes", "GSR", "GSR/request", "OSR", "PD max mm", "CLN"],
        rows,
    )
    out = write_json(
        args.json,
        {
            "bench": "ablate",
            "protocol": protocol,
            "variants": {k: VARIANTS[k] for k in results},
            "results": results,
        },
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
