"""Our verdicts against DexGraspBench's on the same exported grasps.

    dexonomy export dexgraspbench RUN --out EXPORT --all
    # DexGraspBench, set up outside this repository (docs/protocol.md):
    #   python src/main.py task=eval hand=H setting=fc skip=False save_dir=DGB grasp_dir=EXPORT/graspdata
    python tools/bench/dexgraspbench.py --run RUN --export EXPORT --dgb-eval DGB [--dgb-wall-s S]
        [--jobs 2] [--json docs/bench/dexgraspbench_<hand>_<type>.json]

For every exported grasp that our run validated: our default verdict (the run's), the verdict of
``dexonomy validate EXPORT --protocol dexgraspbench`` (run here, timed) and DexGraspBench's
(``DGB/evaluation/<file>.npy``: ``succ_flag``). Prints a 2x2 table and the agreement of each of
ours with DexGraspBench, both directions, the disagreements per object, the share of the run's
successes DexGraspBench accepts, and seconds per grasp of both validators (DexGraspBench's from
``--dgb-wall-s``, the wall time of its eval on the same machine).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def dgb_verdicts(dgb_dir: Path, files: list[str]) -> dict[str, dict[str, Any]]:
    """file (relative to the export root) -> DexGraspBench's result; absent: not evaluated."""
    out = {}
    for rel in files:
        path = dgb_dir / "evaluation" / Path(rel).relative_to("graspdata")
        if path.is_file():
            d = np.load(path, allow_pickle=True).item()
            out[rel] = {
                "success": bool(d["succ_flag"]),
                "delta_pos_m": float(d["delta_pos"]),
                "delta_angle_deg": float(d["delta_angle"]),
                "ho_pene_m": float(d.get("ho_pene", float("nan"))),
            }
    return out


def table(ours: list[bool], theirs: list[bool]) -> dict[str, Any]:
    """The 2x2 table of two verdict lists and their agreement, both directions."""
    a, b = np.array(ours, dtype=bool), np.array(theirs, dtype=bool)
    both, only_ours, only_theirs, neither = (
        int((a & b).sum()),
        int((a & ~b).sum()),
        int((~a & b).sum()),
        int((~a & ~b).sum()),
    )
    n = len(a)
    return {
        "n": n,
        "both_succeed": both,
        "ours_only": only_ours,
        "dexgraspbench_only": only_theirs,
        "both_fail": neither,
        "agreement": (both + neither) / n if n else float("nan"),
        "our_successes_accepted": both / (both + only_ours) if both + only_ours else float("nan"),
        "our_failures_rejected": neither / (neither + only_theirs) if neither + only_theirs else float("nan"),
    }


GROUPS = {
    "welded root": ("root", "root_frame"),
    "hand variant (armature, actuators)": ("hand_variant",),
    "contact parameters": ("object_priority", "hand_solref", "hand_solimp"),
    "hand self-collision and self-penetration": ("hand_self_collision", "max_self_penetration_m"),
    "10 waypoints": ("waypoints",),
    "1.0 N": ("force_per_kg",),
    "pose checked every 50 steps": ("check_every",),
    "penetration at pre-grasp only": ("penetration_poses",),
}
"""The differences of the dexgraspbench preset from our default, as the ablation reverts them."""


def judge_files(export: Path, files: list[str], hand: str, jobs: int, **options: Any) -> list[Any]:
    """Our judged grasp for each export file, in ``files`` order (``options``: of ``validate``)."""
    from dexonomy_core.validation import validate

    report = validate([export / f for f in files], hand=hand, jobs=jobs, **options)
    by_path = {Path(report.paths[g.id]).resolve(): g for g in report.grasps}
    return [by_path[(export / f).resolve()] for f in files]


def ablate(
    export: Path, files: list[str], hand: str, dgb: list[bool], jobs: int, direction: str
) -> dict[str, Any]:
    """Agreement with DexGraspBench when one group of settings changes: ``"add"``: our default
    with that group of the preset; ``"remove"``: the preset with that group back at our default."""
    from dexonomy_plugins.validate_mujoco.config import PROTOCOLS, MujocoValidateConfig

    preset = dict(PROTOCOLS["dexgraspbench"])
    default = MujocoValidateConfig().model_dump()
    out = {}
    for name, keys in GROUPS.items():
        if direction == "add":
            label = f"default with {name}"
            config = {k: preset[k] for k in keys if k in preset}
            if "root" in keys:
                config["early_exit"] = False
        else:
            label = f"preset without {name}"
            config = {**preset, **{k: default[k] for k in keys}}
        verdicts = [bool(g.success) for g in judge_files(export, files, hand, jobs, config=config)]
        out[label] = table(verdicts, dgb)
        print(f"  {label}: agreement {out[label]['agreement']:.2%}, our ok accepted"
              f" {out[label]['our_successes_accepted']:.2%}, successes {sum(verdicts)}", flush=True)  # fmt: skip
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", required=True, help="our run folder (dexonomy synth --out)")
    ap.add_argument("--export", required=True, help="its export (dexonomy export dexgraspbench --all)")
    ap.add_argument("--dgb-eval", required=True, help="DexGraspBench's save_dir of its eval of the export")
    ap.add_argument("--dgb-wall-s", type=float, default=None, help="wall seconds of DexGraspBench's eval")
    ap.add_argument("--dgb-workers", type=int, default=None, help="its n_worker")
    ap.add_argument("--dgb-command", default="", help="the DexGraspBench command line, for the record")
    ap.add_argument(
        "--dgb-alt-eval",
        default=None,
        help="a second DexGraspBench eval of the same export (e.g. on another MuJoCo), compared with both",
    )
    ap.add_argument("--dgb-alt-label", default="", help="what differs in that second eval, for the record")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument(
        "--ablate",
        choices=("add", "remove"),
        default=None,
        help="also judge with one difference at a time: added to our default, or removed from the preset",
    )
    ap.add_argument(
        "--ablate-sample", type=int, default=0, help="ablate on this many grasps (seeded), 0: all"
    )
    ap.add_argument("--json", default="out/bench/dexgraspbench.json")
    args = ap.parse_args()

    from dexonomy_core.dataset import load_run

    export = Path(args.export)
    index = json.loads((export / "export.json").read_text())
    file_of = {gid: rel for rel, gid in index["files"].items()}
    ds = load_run(args.run)
    grasps = {g.id: g for g in ds.grasps()}
    hand = index["hand"]
    judged = {gid: g for gid, g in grasps.items() if gid in file_of and g.validation is not None}
    theirs = dgb_verdicts(Path(args.dgb_eval), [file_of[i] for i in judged])
    ids = [i for i in judged if file_of[i] in theirs]

    t0 = time.perf_counter()
    ours = dict(
        zip(
            ids,
            judge_files(export, [file_of[i] for i in ids], hand, args.jobs, protocol="dexgraspbench"),
            strict=True,
        )
    )
    our_dgb_s = time.perf_counter() - t0
    mode = {i: bool(g.success) for i, g in ours.items()}

    default = [bool(judged[i].success) for i in ids]
    dgb = [theirs[file_of[i]]["success"] for i in ids]
    results = {
        "default_vs_dexgraspbench": table(default, dgb),
        "dexgraspbench_protocol_vs_dexgraspbench": table([mode[i] for i in ids], dgb),
    }
    if args.dgb_alt_eval:
        alt_of = dgb_verdicts(Path(args.dgb_alt_eval), [file_of[i] for i in ids])
        both = [k for k, i in enumerate(ids) if file_of[i] in alt_of]
        alt = [alt_of[file_of[ids[k]]]["success"] for k in both]
        results["dexgraspbench_alt"] = {
            "label": args.dgb_alt_label,
            "dexgraspbench_vs_dexgraspbench_alt": table([dgb[k] for k in both], alt),
            "dexgraspbench_protocol_vs_dexgraspbench_alt": table([mode[ids[k]] for k in both], alt),
            "default_vs_dexgraspbench_alt": table([default[k] for k in both], alt),
        }
    if args.ablate:
        pick = np.arange(len(ids))
        if 0 < args.ablate_sample < len(ids):
            pick = np.sort(np.random.default_rng(0).choice(len(ids), args.ablate_sample, replace=False))
        sub = [ids[k] for k in pick]
        results["ablation"] = {
            "grasps": len(sub),
            "baseline_default": table([bool(judged[i].success) for i in sub], [dgb[k] for k in pick]),
            **ablate(export, [file_of[i] for i in sub], hand, [dgb[k] for k in pick], args.jobs, args.ablate),
        }
    per_object: dict[str, Counter[str]] = defaultdict(Counter)
    reasons: Counter[str] = Counter()
    for i, d, t in zip(ids, default, dgb, strict=True):
        obj = f"{judged[i].object_id}@{judged[i].object_scale:g}"
        per_object[obj]["n"] += 1
        per_object[obj]["default_disagrees"] += d != t
        per_object[obj]["protocol_disagrees"] += mode[i] != t
        if mode[i] != t:
            failed = ours[i].failed_stage
            why = failed.reason.split(" under ")[0] if failed is not None else "success"
            th = theirs[file_of[i]]
            if t:
                theirs_why = "success"
            elif th["delta_pos_m"] >= 100:  # what it writes for a pre-grasp penetration
                theirs_why = "penetration at the pre-grasp"
            elif th["delta_pos_m"] >= 0.05:
                theirs_why = f"moved {th['delta_pos_m'] * 100:.1f} cm"
            else:
                theirs_why = f"rotated {th['delta_angle_deg']:.1f}°"
            reasons[f"ours: {why.split(' (')[0]} / dexgraspbench: {theirs_why}"] += 1
    seconds = {
        "dexonomy_dexgraspbench_protocol_s_per_grasp": our_dgb_s / len(ids) if ids else None,
        "dexonomy_jobs": args.jobs,
        "dexgraspbench_s_per_grasp": args.dgb_wall_s / len(ids) if args.dgb_wall_s and ids else None,
        "dexgraspbench_workers": args.dgb_workers,
    }
    rows = []
    alt_rows = {
        f"{k} ({results['dexgraspbench_alt']['label']})": v
        for k, v in results.get("dexgraspbench_alt", {}).items()
    }
    for name, t in [*results.items(), *results.get("ablation", {}).items(), *alt_rows.items()]:
        if not isinstance(t, dict) or "agreement" not in t:
            continue
        rows.append(
            [
                name,
                t["n"],
                t["both_succeed"],
                t["ours_only"],
                t["dexgraspbench_only"],
                t["both_fail"],
                f"{t['agreement']:.2%}",
                f"{t['our_successes_accepted']:.2%}",
                f"{t['our_failures_rejected']:.2%}",
            ]
        )
    type_ids = sorted({g.grasp_type for g in judged.values()})
    title = f"verdicts vs DexGraspBench ({hand}, {', '.join(type_ids)}, {len(ids)} grasps)"
    header = [
        "ours",
        "n",
        "both ok",
        "ours only",
        "DGB only",
        "both fail",
        "agree",
        "our ok accepted",
        "our fail rejected",
    ]
    print_table(title, header, rows)
    worst = sorted(per_object.items(), key=lambda kv: -kv[1]["protocol_disagrees"])[:10]
    print_table(
        "object-scales with the most disagreements (--protocol dexgraspbench)",
        ["object", "n", "default disagrees", "protocol disagrees"],
        [[o, c["n"], c["default_disagrees"], c["protocol_disagrees"]] for o, c in worst],
    )
    print_table(
        "why they disagree (--protocol dexgraspbench)",
        ["case", "n"],
        [[k, v] for k, v in reasons.most_common()],
    )
    print_table("seconds per grasp", ["validator", "s/grasp"], [[k, v] for k, v in seconds.items()])
    out = write_json(
        args.json,
        {
            "bench": "dexgraspbench",
            "hand": hand,
            "types": type_ids,
            "run": str(Path(args.run).resolve()),
            "dexgraspbench_commit": "1e7a5a6",
            "dexgraspbench_command": args.dgb_command,
            "exported": len(index["files"]),
            "judged_by_both": len(ids),
            "results": results,
            "seconds": seconds,
            "per_object_scale": {o: dict(c) for o, c in sorted(per_object.items())},
            "disagreements": dict(reasons.most_common()),
            "dexgraspbench_mujoco": "3.3.2",
            "versions": ds.meta.get("versions", {}),
        },
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
