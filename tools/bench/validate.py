"""Validation throughput: validated grasps per second and CPU-s per grasp, against a naive
baseline measured in the same run.

    python tools/bench/validate.py [--grasps 48] [--jobs 2] [--friction normal] [--seed 0]
                                   [--json out/bench/validate.json]

Grasps: Allegro grasps of trimesh objects (cubes, a sphere, a cylinder), made here by closing
the fingers compliantly on the fixed object from seeded random placements in front of the palm,
with squeeze amounts from none to firm, so the set mixes successes and every kind of failure.
(The pipeline's own grasps replace these once the refinement stage lands: pass them as
DexGraspBench files with --files DIR --hand NAME.)

Rows (every one validates the same grasps with the same protocol):

* ``naive``: a plain serial loop: the scene compiled for every grasp, the trajectory simulated
  again for each of the six directions, one ``mj_step`` at a time, all directions for the full
  2 s, no early stop.
* ``exact``: one scene per (hand, object, scale), the shared trajectory simulated once and its
  state restored per direction, stop at the first failed direction; no steady-state exit.
* ``fast``: ``exact`` plus the steady-state early exit (the default configuration).
* ``fast --jobs N``: ``fast`` over N worker processes (wall time includes starting them; CPU
  time is what the workers spend validating, without their start-up).

Verdicts of every row are compared with ``naive``; the early exit is only acceptable if they
all agree.
"""

from __future__ import annotations

import argparse
import math
import resource
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json

ROOT = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
OPEN = np.array([0, 0.1, 0.1, 0.1, 0, 0.1, 0.1, 0.1, 0, 0.1, 0.1, 0.1, 1.0, 0.1, 0.1, 0.1])
CLOSED = np.array([0, 1.6, 1.7, 1.6, 0, 1.6, 1.7, 1.6, 0, 1.6, 1.7, 1.6, 1.3, 1.1, 1.6, 1.7])


def _objects() -> dict[str, np.ndarray]:
    """Convex objects (vertices, metres, object frame)."""
    import trimesh

    h = 0.02
    cube = np.array([[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)])
    return {
        "cube40": cube,
        "cube50": cube * 1.25,
        "sphere44": trimesh.creation.icosphere(subdivisions=2, radius=0.022).vertices,
        "cylinder40": trimesh.creation.cylinder(radius=0.02, height=0.07, sections=24).vertices,
    }


def _write_folders(root: Path, objects: dict[str, np.ndarray]) -> dict[str, tuple[Path, float]]:
    """Object folders in the docs/protocol.md layout; returns name -> (folder, scale)."""
    import trimesh

    out = {}
    for name, verts in objects.items():
        lo, hi = verts.min(0), verts.max(0)
        scale = float(np.linalg.norm(hi - lo) / 2)
        meshes = root / name / "urdf" / "meshes"
        meshes.mkdir(parents=True, exist_ok=True)
        trimesh.convex.convex_hull(verts / scale).export(meshes / "convex_piece_0.obj")
        out[name] = (root / name, scale)
    return out


def make_grasps(n: int, seed: int, root: Path) -> list[Any]:
    """``n`` Allegro grasps (ValidationJob) from seeded placements of the objects."""
    import mujoco
    from dexonomy_plugins.validate_mujoco.batch import ValidationJob

    from dexonomy_core.hand import load_hand
    from dexonomy_core.sim import build_scene, load_convex_pieces

    rng = np.random.default_rng(seed)
    hand = load_hand("allegro")
    folders = _write_folders(root, _objects())
    scenes = {}
    for name, (folder, scale) in folders.items():
        scenes[name] = build_scene(hand, load_convex_pieces(folder, scale), object_free=False)
    closing = (CLOSED - OPEN) / np.abs(CLOSED - OPEN).max()
    jobs = []
    names = sorted(folders)
    tries = 0
    while len(jobs) < n and tries < 20 * n:
        tries += 1
        name = names[rng.integers(len(names))]
        scene = scenes[name]
        m = scene.model
        d = scene.make_data()
        angle = rng.uniform(-0.4, 0.4)
        pose = np.array(
            [
                rng.uniform(0.03, 0.05),
                rng.uniform(-0.01, 0.01),
                rng.uniform(-0.035, 0.0),
                math.cos(angle / 2),
                math.sin(angle / 2),
                0.0,
                0.0,
            ]
        )
        scene.set_hand(d, ROOT, OPEN)
        scene.set_object_pose(d, pose)
        if scene.hand_object_penetration(d) > 0:
            continue
        lo, hi = m.jnt_range[scene.hand_qpos_adr].T
        for _ in range(400):
            q_now = d.qpos[scene.hand_qpos_adr]
            d.ctrl[:] = scene.actuator_targets(np.clip(q_now + 0.03 * closing, lo, hi))
            mujoco.mj_step(m, d)
        q = d.qpos[scene.hand_qpos_adr].copy()
        squeeze = float(rng.choice([0.0, 0.03, 0.05]))
        folder, scale = folders[name]
        jobs.append(
            ValidationJob(
                id=f"{name}_{len(jobs):04d}",
                hand="allegro",
                object_folder=str(folder),
                scale=scale,
                obj_pose=pose,
                pregrasp=np.concatenate([ROOT, q - 0.15 * closing]),
                grasp=np.concatenate([ROOT, q]),
                squeeze=np.concatenate([ROOT, q + squeeze * closing]),
            )
        )
    return jobs


def load_files(files: str, hand: str) -> list[Any]:
    """Jobs from DexGraspBench files."""
    from dexonomy_plugins.dexgraspbench.format import RootConvention
    from dexonomy_plugins.dexgraspbench.reader import find_grasp_files, read_grasp_file
    from dexonomy_plugins.validate_mujoco.batch import ValidationJob

    from dexonomy_core.hand import load_hand

    root = RootConvention.of_hand(load_hand(hand)).from_file
    jobs = []
    for i, f in enumerate(find_grasp_files(files)):
        g = read_grasp_file(f)
        jobs.append(
            ValidationJob(
                f"{i:05d}",
                hand,
                str(g.obj_path),
                g.obj_scale,
                g.obj_pose,
                root(g.pregrasp_qpos),
                root(g.grasp_qpos),
                root(g.squeeze_qpos),
            )
        )
    return jobs


def run_naive(jobs: list[Any], friction: str) -> tuple[list[Any], float, float]:
    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
    from dexonomy_plugins.validate_mujoco.engine import GraspValidator, scene_for

    from dexonomy_core.hand import load_hand
    from dexonomy_core.sim import load_convex_pieces

    cfg = MujocoValidateConfig(friction=friction, early_exit=False, stop_on_failure=False)
    hands: dict[str, Any] = {}
    t0, c0 = time.perf_counter(), time.process_time()
    out = []
    for job in jobs:
        hand = hands.setdefault(job.hand, load_hand(job.hand))
        scene = scene_for(hand, load_convex_pieces(job.object_folder, job.scale), cfg)
        out.append(
            GraspValidator(scene, cfg).validate(
                job.obj_pose, job.pregrasp, job.grasp, job.squeeze, naive=True
            )
        )
    return out, time.perf_counter() - t0, time.process_time() - c0


def run_serial(jobs: list[Any], friction: str, early_exit: bool) -> tuple[list[Any], float, float]:
    from dexonomy_plugins.validate_mujoco.batch import ValidatorCache, validate_jobs
    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig

    cfg = MujocoValidateConfig(friction=friction, early_exit=early_exit)
    cache = ValidatorCache(cfg)
    for job in jobs[:1]:
        cache.hand(job.hand)  # the hand is loaded once per process in every row
    t0, c0 = time.perf_counter(), time.process_time()
    out = validate_jobs(jobs, cfg, n_jobs=1, cache=cache)
    return out, time.perf_counter() - t0, time.process_time() - c0


def run_parallel(jobs: list[Any], friction: str, n_jobs: int) -> tuple[list[Any], float, float]:
    from dexonomy_plugins.validate_mujoco.batch import validate_jobs
    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig

    cfg = MujocoValidateConfig(friction=friction)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0, c0 = time.perf_counter(), time.process_time()
    out = validate_jobs(jobs, cfg, n_jobs=n_jobs)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    # Workers fork from a forkserver, so their CPU time is not in RUSAGE_CHILDREN of this
    # process: count what they report per grasp (validation only, without their start-up).
    children = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    cpu = max(children, sum(o.cpu_seconds for o in out)) + (time.process_time() - c0)
    return out, wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grasps", type=int, default=48)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--friction", default="normal")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--files", default=None, help="DexGraspBench grasp files/folder instead of generated grasps"
    )
    ap.add_argument("--hand", default="allegro", help="hand of --files")
    ap.add_argument("--json", default="out/bench/validate.json")
    args = ap.parse_args()

    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig

    with tempfile.TemporaryDirectory(prefix="dexonomy-bench-validate-") as tmp:
        t0 = time.perf_counter()
        jobs = (
            load_files(args.files, args.hand)
            if args.files
            else make_grasps(args.grasps, args.seed, Path(tmp))
        )
        made = time.perf_counter() - t0
        protocol = MujocoValidateConfig(friction=args.friction).protocol()
        print(f"protocol: {protocol}")
        print(
            f"grasps: {len(jobs)} ({'files ' + args.files if args.files else f'generated, seed {args.seed}'}, {made:.1f} s)"
        )

        rows_raw = {
            "naive (serial, no early stop)": run_naive(jobs, args.friction),
            "exact (scene cache, state restore, stop on failure)": run_serial(jobs, args.friction, False),
            "fast (exact + steady-state exit)": run_serial(jobs, args.friction, True),
        }
        if args.jobs > 1:
            rows_raw[f"fast --jobs {args.jobs} (processes)"] = run_parallel(jobs, args.friction, args.jobs)

    naive = rows_raw["naive (serial, no early stop)"][0]
    ref = [o.success for o in naive]
    n = len(jobs)
    rows = []
    results: dict[str, Any] = {}
    for label, (outs, wall, cpu) in rows_raw.items():
        agree = sum(a.success == b for a, b in zip(outs, ref, strict=True))
        steps = sum(o.steps for o in outs)
        rows.append(
            [
                label,
                n,
                sum(o.success for o in outs),
                f"{agree}/{n}",
                steps // max(n, 1),
                wall,
                n / wall,
                cpu / n,
                rows_raw["naive (serial, no early stop)"][2] / cpu,
            ]
        )
        results[label] = {
            "grasps": n,
            "successes": int(sum(o.success for o in outs)),
            "verdicts_agree_with_naive": agree,
            "steps_per_grasp": steps / max(n, 1),
            "wall_s": wall,
            "grasps_per_s": n / wall,
            "cpu_s_per_grasp": cpu / n,
            "speedup_cpu_vs_naive": rows_raw["naive (serial, no early stop)"][2] / cpu,
        }
    # The naive loop also measures the "final pose" criterion: how often it would disagree.
    final_only = sum(
        bool(np.all(o.final_displacement < 0.05)) != bool(np.all(o.displacement < 0.05)) for o in naive
    )
    failures: dict[str, int] = {}
    for o in naive:
        if not o.success:
            failures[o.filter] = failures.get(o.filter, 0) + 1
    print_table(
        f"Validation throughput, friction {args.friction}, this machine",
        [
            "row",
            "grasps",
            "successes",
            "agree w/ naive",
            "steps/grasp",
            "wall s",
            "grasps/s",
            "CPU-s/grasp",
            "CPU speed-up",
        ],
        rows,
    )
    print(f"naive failures by criterion: {failures}")
    print(f"grasps whose displacement verdict differs between max-over-time and final-pose: {final_only}/{n}")
    path = write_json(
        args.json,
        {
            "protocol": protocol,
            "grasps": n,
            "source": args.files or f"generated allegro grasps, seed {args.seed}",
            "rows": results,
            "naive_failures_by_filter": failures,
            "final_vs_max_displacement_disagreements": final_only,
        },
    )
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
