"""Per-type synthesis over the GRASP taxonomy for one hand (issue 6; paper Table "Statistics of
Grasp Synthesis for the GRASP Taxonomy").

    python tools/bench/taxonomy.py --hand shadow [--types all] [--objects-dir out/objects/ycb]
        [--only ID,...] [--scales 0.05,0.08] [--attempts 4] [--epochs 1] [--friction normal,hard]
        [--jobs N] [--parallel N] [--json out/bench/taxonomy.json] [--align JSON] [--refine JSON]
        [--tag NAME]

``--align`` / ``--refine`` take a JSON object of stage settings that override the defaults (an
ablation or a comparison in the same session); they are printed with the protocol and give the
runs a different folder name (``--tag``).

One ``dexonomy synth`` run per grasp type (so every type gets its share of attempts), resumable;
``--parallel N`` runs N types at a time in their own processes (a many-core machine: each run's
alignment and refinement use one core, ``--jobs`` its validation processes).
Prints per-type GSR / OSR / CLN and the group rows (power / intermediate / precision) beside the
paper's (normal 24.2 / 23.0 / 36.0 %, hard 12.8 / 6.6 / 11.4 %, CLN power 9.1). The full protocol
is long on 2 cores: pass a reduced ``--only/--scales/--attempts``; the protocol that ran is
printed and written to the JSON.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import add_override_args, overrides_of, print_table, write_json

from dexonomy_core.report.paper import PAPER_GROUP_GSR as PAPER


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--types", default="all")
    ap.add_argument("--objects-dir", default="out/objects/ycb")
    ap.add_argument("--runs-dir", default="out/bench/taxonomy_runs")
    ap.add_argument("--only", default=None)
    ap.add_argument("--scales", default="0.05,0.08")
    ap.add_argument("--attempts", type=int, default=4)
    ap.add_argument("--epochs", type=int, default=1)
    ap.add_argument("--friction", default="normal")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--parallel", type=int, default=1, help="grasp types synthesised at a time (processes)")
    ap.add_argument("--device", default="cpu", help="Warp device of the alignment (cpu or cuda)")
    ap.add_argument("--json", default="out/bench/taxonomy.json")
    add_override_args(ap)
    args = ap.parse_args()
    overrides = overrides_of(args)

    from dexonomy_core.cli.align import parse_scales
    from dexonomy_core.hand import load_hand
    from dexonomy_core.synth import SynthConfig
    from dexonomy_core.taxonomy import resolve_grasp_types
    from dexonomy_core.templates import TemplateLibrary

    hand = load_hand(args.hand)
    library = TemplateLibrary(hand)
    types = [t for t in resolve_grasp_types(args.types) if library.of_types([t.slug])]
    scales = parse_scales(args.scales)
    only = args.only.split(",") if args.only else None
    results: dict[str, dict[str, dict]] = {}
    rows = []
    for friction in args.friction.split(","):
        results[friction] = {}
        groups: dict[str, list[int]] = {}
        cln_power: list[float] = []
        configs = []
        for t in types:
            tag = f"{args.hand}_{t.slug}_{friction}_a{args.attempts}_e{args.epochs}_s{len(scales)}{args.tag}"
            values = dict(
                hand=args.hand, types=t.slug, objects_dir=args.objects_dir, out=str(Path(args.runs_dir) / tag),
                scales=scales, attempts=args.attempts, epochs=args.epochs, friction=friction, objects=only, sinks=[],
                device=args.device, **overrides,
            )  # fmt: skip
            if args.jobs:
                values["jobs"] = args.jobs
            configs.append(SynthConfig(**values))
        summaries = _run_all(configs, args.parallel)
        for t, s in zip(types, summaries, strict=True):
            results[friction][t.slug] = s
            g = groups.setdefault(t.group or "-", [0, 0])
            g[0] += s["attempts"]
            g[1] += s["successes"]
            if t.group == "power" and s.get("cln_mean") is not None:
                cln_power.append(s["cln_mean"])
            rows.append(
                [
                    friction,
                    t.slug,
                    t.group,
                    s["attempts"],
                    s["successes"],
                    s["gsr"],
                    s["osr"],
                    s.get("cln_mean"),
                ]
            )
        for name, (att, ok) in sorted(groups.items()):
            paper = PAPER.get(friction, {}).get(name, "-")
            rows.append(
                [friction, f"[group] {name}", name, att, ok, ok / att if att else 0.0, "-", "-", paper]
            )
        if cln_power:
            rows.append(
                [
                    friction,
                    "[group] power CLN mean",
                    "power",
                    "-",
                    "-",
                    "-",
                    "-",
                    sum(cln_power) / len(cln_power),
                    9.1,
                ]
            )
    protocol = f"{args.hand}, {len(types)} types, objects {only or 'all'} of {args.objects_dir}, scales {scales}, {args.attempts} attempts, {args.epochs} epochs, alignment on {args.device}, overrides {overrides}"
    print_table(
        f"taxonomy benchmark ({protocol})",
        ["friction", "type", "group", "attempts", "successes", "GSR", "OSR", "CLN", "paper"],
        [r + [""] * (9 - len(r)) for r in rows],
    )
    out = write_json(
        args.json,
        {
            "bench": "taxonomy",
            "protocol": protocol,
            "overrides": overrides,
            "results": results,
            "paper": PAPER,
        },
    )
    print(f"wrote {out}")


def _run_all(configs: list, parallel: int) -> list[dict]:
    """Synthesise every config, ``parallel`` at a time (spawned processes: no state shared with
    this one, Warp's CUDA context included); summaries in the order of ``configs``."""
    from dexonomy_core.synth import synthesize

    if parallel <= 1:
        return [synthesize(c) for c in configs]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from dexonomy_core.workers import exit_with_parent

    with ProcessPoolExecutor(
        max_workers=parallel,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=exit_with_parent,  # a killed bench leaves no run going on
    ) as pool:
        return list(pool.map(synthesize, configs))


if __name__ == "__main__":
    main()
