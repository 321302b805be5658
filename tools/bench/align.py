"""Throughput of the Warp global-alignment stage: samples/s through optimisation + all filters.

    python tools/bench/align.py --samples 10000 [--device cpu|cuda] [--objects primitives|ycb|FILE.npz]
        [--steps 100] [--repeat 2] [--json out/bench/align.json] [--save-objects FILE.npz]
        [--align '{"keep_best": false}']

``--samples`` is the total number of initial samples of one run (split evenly over the objects).
Templates: the synthetic 4-fingertip templates of ``dexonomy_plugins.align_warp.synthetic``
(thumb opposite three fingers, apertures 5–6 cm) until real hand templates are wired in, so
pass rates on YCB are indicative of the filters, not of a real hand.
Objects: ``primitives`` (sphere, box, cylinder; numpy only), ``ycb`` (the scans under
``--ycb-dir``, loaded with trimesh, simplified to ``--faces`` faces, at their real size), or an
``.npz`` written by ``--save-objects`` (numpy only: carry it to a GPU machine without trimesh).
The first run of each device pays the Warp compile (cached afterwards); timings exclude it.
``--align`` takes a JSON object of further alignment settings (a comparison on the same machine:
run the bench once with and once without them).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json

REPO = Path(__file__).resolve().parents[2]


def _import_from_checkout() -> None:
    """Make ``dexonomy_core`` / ``dexonomy_plugins`` importable from the checkout when the
    project is not installed (a bare GPU machine that has only numpy and a carried warp)."""
    try:
        import dexonomy_plugins  # noqa: F401
    except ImportError:
        import importlib.util

        sys.path.insert(0, str(REPO))
        spec = importlib.util.spec_from_file_location(
            "dexonomy_plugins",
            REPO / "plugins" / "__init__.py",
            submodule_search_locations=[str(REPO / "plugins")],
        )
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules["dexonomy_plugins"] = module
        spec.loader.exec_module(module)


def load_ycb(ycb_dir: Path, faces: int) -> tuple[list, list[float]]:
    """Normalised query surfaces of the YCB scans (all shells, simplified to about ``faces``
    faces) and their real scales (half the AABB diagonal, metres)."""
    import fast_simplification
    import trimesh
    from dexonomy_plugins.align_warp.synthetic import normalised

    objs, scales = [], []
    for d in sorted(p for p in ycb_dir.iterdir() if (p / "textured.obj").is_file()):
        mesh: Any = trimesh.load(d / "textured.obj", force="mesh", process=True)
        mesh.update_faces(mesh.nondegenerate_faces())
        v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
        if len(f) > faces:
            v, f = fast_simplification.simplify(
                v.astype(np.float32), f.astype(np.int64), 1.0 - faces / len(f)
            )
        obj, s = normalised(d.name, v, f)
        objs.append(obj)
        scales.append(s)
    return objs, scales


def save_objects(path: Path, objs: list, scales: list[float]) -> None:
    payload: dict[str, Any] = {"names": np.array([o.name for o in objs]), "scales": np.array(scales)}
    for k, o in enumerate(objs):
        payload[f"v{k}"] = o.vertices.astype(np.float32)
        payload[f"f{k}"] = o.faces.astype(np.int32)
    np.savez_compressed(path, **payload)


def load_objects(path: Path) -> tuple[list, list[float]]:
    from dexonomy_plugins.align_warp.arrays import ObjectArrays

    with np.load(path) as data:
        names = [str(n) for n in data["names"]]
        objs = [ObjectArrays(n, data[f"v{k}"], data[f"f{k}"]) for k, n in enumerate(names)]
        return objs, [float(s) for s in data["scales"]]


def real_templates(spec: str) -> list:
    """``HAND:NAME_OR_TYPE`` -> the hand's templates as alignment arrays (needs mujoco)."""
    from dexonomy_plugins.align_warp.request import template_arrays

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary

    hand_name, _, which = spec.partition(":")
    hand = load_hand(hand_name)
    return [template_arrays(hand, t) for t in TemplateLibrary(hand).resolve(which or "all")]


def save_templates(path: Path, templates: list) -> None:
    payload: dict[str, Any] = {"names": np.array([t.name for t in templates])}
    for k, t in enumerate(templates):
        payload[f"p{k}"], payload[f"n{k}"], payload[f"s{k}"] = t.points, t.normals, t.segments
        payload[f"pn{k}"], payload[f"po{k}"] = t.palm_normal, t.palm_origin
    np.savez_compressed(path, **payload)


def load_templates(path: Path) -> list:
    from dexonomy_plugins.align_warp.arrays import TemplateArrays

    with np.load(path) as data:
        return [
            TemplateArrays(
                str(n),
                data[f"p{k}"],
                data[f"n{k}"],
                data[f"s{k}"],
                palm_normal=data[f"pn{k}"],
                palm_origin=data[f"po{k}"],
            )
            for k, n in enumerate(data["names"])
        ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=10000)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--objects", default="primitives")
    ap.add_argument("--ycb-dir", default=str(REPO.parent / "shared" / "objects" / "ycb"))
    ap.add_argument("--faces", type=int, default=4000)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=2, help="timed runs after one warm-up run")
    ap.add_argument("--quality-backend", default="warp", choices=["warp", "numpy"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", default="out/bench/align.json")
    ap.add_argument("--align", default="{}", help="JSON object of alignment settings to override")
    ap.add_argument("--save-objects", default=None, help="write the loaded objects to this .npz and go on")
    ap.add_argument(
        "--templates",
        default="synthetic",
        help="synthetic | HAND:TEMPLATE_OR_TYPE (real templates, needs the hand model) | FILE.npz",
    )
    ap.add_argument("--save-templates", default=None, help="write the template arrays to this .npz and go on")
    ap.add_argument(
        "--one-call",
        action="store_true",
        help="one stage call over every object (the paper's batched setting) instead of one per object",
    )
    args = ap.parse_args()
    os.environ.setdefault("WARP_CACHE_PATH", str(Path.home() / ".cache" / "dexonomy-warp-bench"))
    _import_from_checkout()

    from dexonomy_plugins.align_warp import synthetic as syn
    from dexonomy_plugins.align_warp.arrays import AlignmentInputs
    from dexonomy_plugins.align_warp.stage import FILTERS, WarpAligner

    if args.objects == "primitives":
        made = [syn.sphere(), syn.box(), syn.cylinder()]
        objs, scales = [m[0] for m in made], [m[1] for m in made]
    elif args.objects == "ycb":
        objs, scales = load_ycb(Path(args.ycb_dir), args.faces)
    else:
        objs, scales = load_objects(Path(args.objects))
    if args.save_objects:
        save_objects(Path(args.save_objects), objs, scales)
    if args.templates == "synthetic":
        templates = [syn.sphere_template(), syn.box_template(), syn.cylinder_template()]
    elif args.templates.endswith(".npz"):
        templates = load_templates(Path(args.templates))
    else:
        templates = real_templates(args.templates)
    if args.save_templates:
        save_templates(Path(args.save_templates), templates)
    per_object = max(1, args.samples // len(objs))
    overrides = json.loads(args.align)
    stage = WarpAligner(
        {"steps": args.steps, "quality_backend": args.quality_backend, **overrides}, device=args.device
    )

    def run_all(seed: int):
        """One stage call per object (its own scale), like the CLI's per object-scale runs."""
        results = []
        if args.one_call:
            inputs = AlignmentInputs(
                templates, objs, [float(np.median(scales))], samples=per_object, seed=seed
            )
            return [stage.align_arrays(inputs)]
        for obj, s in zip(objs, scales, strict=True):
            inputs = AlignmentInputs(templates, [obj], [s], samples=per_object, seed=seed)
            results.append(stage.align_arrays(inputs))
        return results

    warm = run_all(args.seed)  # compiles / loads the kernels, warms caches
    runs = [run_all(args.seed + 1 + r) for r in range(args.repeat)]
    rows, timed = [], []
    for r, results in enumerate(runs):
        total = sum(x.timings["total"] for x in results)
        samples = sum(x.samples for x in results)
        phases = {
            k: sum(x.timings.get(k, 0.0) for x in results) for k in ("sampling", "optimisation", *FILTERS)
        }
        removed = {f: sum(x.removed_by[f] for x in results) for f in FILTERS}
        kept = sum(x.kept for x in results)
        timed.append({"run": r, "samples": samples, "seconds": total, "samples_per_second": samples / total,
                      "phases": phases, "removed_by": removed, "kept": kept})  # fmt: skip
        rows.append([r, results[0].device, samples, total, samples / total, phases["optimisation"],
                     phases["skeleton"], phases["quality"], phases["dedup"], kept])  # fmt: skip
    print_table(
        f"align_warp throughput ({args.objects}, {len(objs)} objects, {args.steps} Adam steps, "
        f"overrides {overrides})",
        [
            "run",
            "device",
            "samples",
            "s total",
            "samples/s",
            "s optim",
            "s skeleton",
            "s quality",
            "s dedup",
            "kept",
        ],
        rows,
    )
    # pass rates per object (all timed runs pooled)
    rate_rows: list[list] = []
    rates_json: dict[str, dict[str, float]] = {}
    for k, obj in enumerate(objs if not args.one_call else []):
        res = [run[k] for run in runs]
        n = sum(x.samples for x in res)
        reached = n
        row: list = [obj.name, n]
        rates_json[obj.name] = {}
        for f in FILTERS:
            removed = sum(x.removed_by[f] for x in res)
            rate = (reached - removed) / reached if reached else float("nan")
            rates_json[obj.name][f] = rate
            row.append(rate)
            reached -= removed
        row.append(reached)
        rate_rows.append(row)
    print_table(
        "pass rate of each filter (passed / reached)", ["object", "samples", *FILTERS, "kept"], rate_rows
    )
    out = write_json(
        args.json,
        {
            "bench": "align",
            "device": warm[0].device,
            "objects": args.objects,
            "templates": args.templates,
            "template_names": [t.name for t in templates],
            "one_call": args.one_call,
            "object_names": [o.name for o in objs],
            "scales_m": scales,
            "samples_per_run": per_object * len(objs),
            "overrides": overrides,
            "config": warm[0].config,
            "warmup_kernel_load_s": warm[0].timings["kernel_load"],
            "runs": timed,
            "pass_rates": rates_json,
        },
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
