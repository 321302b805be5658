"""Mesh fuzzing through ``dexonomy objects prepare`` (issue 25's fault campaign, part 1).

Hypothesis generates ``--cases`` broken meshes (``meshes.py``: NaN/inf vertices, duplicate and
degenerate faces, flipped normals, holes and open sheets, nested/overlapping/separate shells,
self-intersections, non-manifold fins, thin and noisy solids, sizes 1e-6 m to 100 m, four file
formats) plus a few files that are not meshes and one ``--big-faces`` (5 M) mesh. One real
``dexonomy objects prepare`` batch runs over them. The campaign passes when every case is
prepared (its folder loads and MuJoCo compiles it) or refused with a reason, with no traceback,
no "internal error" and no crashed worker. Prints a table per kind and writes JSON::

    python tools/faults/fuzz.py [--cases 1000] [--jobs 2] [--big-faces 5000000] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "bench"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from _common import print_table, write_json  # noqa: E402


def generate(folder: Path, n: int, seed: int) -> dict[str, list[str]]:
    """Write ``n`` hypothesis cases into ``folder``; returns file name -> kinds."""
    from hypothesis import HealthCheck, Phase, given, settings
    from meshes import broken_meshes, write_case

    kinds: dict[str, list[str]] = {}

    @settings(
        max_examples=n,
        database=None,
        deadline=None,
        derandomize=True,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )
    @given(broken_meshes())
    def collect(case) -> None:  # type: ignore[no-untyped-def]
        if len(kinds) >= n:
            return
        path = write_case(case, folder / f"case_{seed}_{len(kinds):05d}")
        kinds[path.name] = case.kinds

    collect()
    # files that are not meshes at all
    extra = {
        "garbage.obj": b"this is not a mesh\n",
        "empty.stl": b"",
        "points_only.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n",
        "bad_index.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
        "binary_noise.ply": bytes(range(256)) * 8,
    }
    for name, data in extra.items():
        (folder / name).write_bytes(data)
        kinds[name] = ["not a mesh"]
    return kinds


def classify(reason: str) -> str:
    """A short label of a refusal reason (the text after the path, numbers removed)."""
    text = reason.split(": ", 1)[-1].split(" — ")[0]
    text = re.sub(r"[-+]?\d[\d.e+-]*%?", "#", text)
    return text[:90]


def check_prepared(out: Path, ids: list[str]) -> dict[str, str]:
    """Load every prepared object and compile its MJCF in MuJoCo; id -> problem (empty if fine)."""
    import mujoco
    import trimesh

    from dexonomy_core.objects.folder import load_prepared_object

    problems = {}
    for oid in ids:
        try:
            obj = load_prepared_object(out / oid)
            v, f = obj.query_surface()
            mesh = trimesh.Trimesh(v, f, process=False)
            if not (mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0):
                problems[oid] = "query surface not closed and outward"
                continue
            mujoco.MjModel.from_xml_string(obj.mjcf(scale=0.05))
            problems[oid] = ""
        except Exception as exc:  # the campaign reports, it does not stop
            problems[oid] = f"{type(exc).__name__}: {exc}"
    return problems


#: The tests' coarse grid (tests/objects/objects_meshes.py) and a minimal CoACD search, so that
#: a thousand cases fit a 2-core machine (CoACD took up to 2 min on one 600-face case with the
#: tests' budget); ``--params default`` runs the CLI with its defaults.
FAST = {
    "target_vertices": 600,
    "grid_h_max": 0.025,
    "grid_h_min": 0.012,
    "volume_samples": 20_000,
    "quality_samples": 4_000,
    "coacd_threshold": 0.2,
    "coacd_max_hulls": 4,
    "coacd_resolution": 200,
    "coacd_mcts_iterations": 5,
    "coacd_mcts_nodes": 3,
    "coacd_mcts_max_depth": 1,
}


def run_batch_api(inputs: list[Path], out: Path, jobs: int) -> dict:
    """``prepare_batch`` (what the CLI calls) with :data:`FAST` parameters, worker processes."""
    import traceback

    from dexonomy_core.objects.batch import prepare_batch
    from dexonomy_core.objects.prepare import PrepareParams

    t0 = time.perf_counter()
    stderr, rc = "", 0
    try:
        result = prepare_batch(inputs, out, params=PrepareParams(**FAST), jobs=jobs)
        rc = 1 if result.failed else 0
    except Exception:
        stderr, rc = traceback.format_exc(), 3
    return {"rc": rc, "seconds": time.perf_counter() - t0, "stderr": stderr, "stdout": ""}


def run_prepare(inputs: list[Path], out: Path, jobs: int) -> dict:
    """The real ``dexonomy objects prepare`` command, default parameters."""
    cmd = [sys.executable, "-m", "dexonomy_core", "objects", "prepare", *map(str, inputs), "--out", str(out)]
    cmd += ["--jobs", str(jobs), "--quiet"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return {
        "rc": proc.returncode,
        "seconds": time.perf_counter() - t0,
        "stderr": proc.stderr,
        "stdout": proc.stdout,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0, help="names the files; hypothesis is derandomised")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument(
        "--params",
        choices=("fast", "default"),
        default="fast",
        help="fast: the batch API with the tests' coarse parameters; default: the CLI",
    )
    ap.add_argument("--big-faces", type=int, default=5_000_000, help="0: no big mesh")
    ap.add_argument("--work", type=Path, default=None, help="keep the meshes and objects here")
    ap.add_argument("--json", type=Path, default=REPO / "docs" / "bench" / "faults_fuzz.json")
    args = ap.parse_args()

    work = args.work or Path(tempfile.mkdtemp(prefix="dexonomy-fuzz-"))
    src, out = work / "meshes", work / "objects"
    src.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    kinds = generate(src, args.cases, args.seed)
    gen_s = time.perf_counter() - t0
    print(f"generated {len(kinds)} files in {gen_s:.0f} s under {src}", flush=True)
    batch = (run_batch_api if args.params == "fast" else run_prepare)([src], out, args.jobs)
    print(f"prepare: exit {batch['rc']} in {batch['seconds']:.0f} s", flush=True)

    big = None
    if args.big_faces:
        from meshes import big_sphere

        big_src = work / "big" / f"sphere_{args.big_faces}.ply"
        big_src.parent.mkdir(parents=True, exist_ok=True)
        mesh = big_sphere(args.big_faces)
        mesh.export(big_src)
        big_run = run_prepare([big_src], work / "big_objects", 1)
        info_path = work / "big_objects" / big_src.stem / "info" / "prepared.json"
        big_info = json.loads(info_path.read_text()) if info_path.is_file() else None
        big = {
            "faces": len(mesh.faces),
            "rc": big_run["rc"],
            "seconds": round(big_run["seconds"], 1),
            "prepared": big_info is not None,
            "peak_rss_mb": big_info and big_info["peak_rss_mb"],
            "repairs": big_info and [r["kind"] for r in big_info["repairs"]],
            "traceback": "Traceback" in big_run["stderr"],
            "stderr_tail": big_run["stderr"][-500:],
        }
        print(f"big mesh: {big}", flush=True)

    from dexonomy_core.objects.folder import read_failures

    failures = {Path(r["source"]).name: r["reason"] for r in read_failures(out)}
    prepared_ids = sorted(p.name for p in out.iterdir() if p.is_dir() and not p.name.startswith("."))
    problems = check_prepared(out, prepared_ids)
    by_file: dict[str, dict] = {}
    for name in kinds:
        stem = Path(name).stem
        if name in failures:
            by_file[name] = {"status": "refused", "reason": failures[name]}
        elif stem in prepared_ids:
            by_file[name] = {"status": "prepared" if not problems[stem] else "bad", "problem": problems[stem]}
        else:
            by_file[name] = {"status": "lost"}
    internal = {n: r["reason"] for n, r in by_file.items() if "internal error" in r.get("reason", "")}
    crashed = {n: r["reason"] for n, r in by_file.items() if "crashed" in r.get("reason", "")}
    tracebacks = batch["stderr"].count("Traceback") + (1 if big and big["traceback"] else 0)

    per_kind: dict[str, Counter] = defaultdict(Counter)
    for name, ks in kinds.items():
        for k in ks:
            per_kind[k][by_file[name]["status"]] += 1
    rows = [
        [k, sum(c.values()), c["prepared"], c["refused"], c["bad"] + c["lost"]]
        for k, c in sorted(per_kind.items())
    ]
    print_table("cases per kind", ["kind", "cases", "prepared", "refused", "bad/lost"], rows)
    reasons = Counter(classify(r["reason"]) for r in by_file.values() if r["status"] == "refused")
    print_table("refusal reasons", ["reason", "cases"], [[r, n] for r, n in reasons.most_common()])
    totals = Counter(r["status"] for r in by_file.values())
    summary = {
        "cases": len(kinds),
        "prepared": totals["prepared"],
        "refused": totals["refused"],
        "bad_prepared": totals["bad"],
        "lost": totals["lost"],
        "internal_errors": len(internal),
        "crashed_workers": len(crashed),
        "tracebacks": tracebacks,
        "prepare_exit_code": batch["rc"],
        "prepare_seconds": round(batch["seconds"], 1),
        "jobs": args.jobs,
        "params": args.params,
        "big_mesh": big,
        "passed": not internal
        and not crashed
        and not tracebacks
        and not totals["bad"]
        and not totals["lost"]
        and batch["rc"] in (0, 1),
    }
    print(json.dumps({k: v for k, v in summary.items() if k != "big_mesh"}))
    write_json(
        args.json,
        {
            "bench": "faults_fuzz",
            "summary": summary,
            "per_kind": {k: dict(c) for k, c in sorted(per_kind.items())},
            "refusal_reasons": dict(reasons.most_common()),
            "internal_errors": internal,
            "crashed": crashed,
            "bad": {n: r for n, r in by_file.items() if r["status"] in ("bad", "lost")},
            "stderr_tail": batch["stderr"][-2000:],
            "command": " ".join(sys.argv),
        },
    )
    print(f"wrote {args.json}")
    sys.exit(0 if summary["passed"] else 1)


if __name__ == "__main__":
    main()
