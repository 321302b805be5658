"""kill -9 at random moments, then the same command again (issue 25's fault campaign, part 2).

For each command (``objects prepare``, ``synth`` at each ``--jobs``, ``export dexgraspbench``,
``validate``) an uninterrupted reference run is made first; then the same command is started
again and again in a fresh folder, each time SIGKILLed (the main process only, as ``kill -9
PID`` does) at a moment drawn uniformly over the reference's wall time, and restarted in that
folder. Whenever a run ends by itself its result is compared with the reference and the folder
is started afresh. The last chain is run to its end. Compared: datasets column by column (every
column; ``unit.stats`` without its timings), shards byte for byte, units lost or duplicated,
prepared-object files (``info/prepared.json`` without timings), export and validation files
byte for byte; every MCAP log must be readable. Also: synth at each ``--jobs`` against the first
(determinism). Prints a table and writes JSON::

    python tools/faults/kill.py [--kills 50] [--jobs 1,2] [--only 013_apple] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "bench"))

from _common import print_table, write_json  # noqa: E402

DEX = [sys.executable, "-m", "dexonomy_core"]
VOLATILE_STATS = ("seconds_by_stage", "peak_rss_mb")
VOLATILE_INFO = ("seconds", "timings_s", "peak_rss_mb")


def start(cmd: list[str]) -> subprocess.Popen[bytes]:
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)


def reap_group(proc: subprocess.Popen[bytes], wait_s: float = 20.0) -> int:
    """After the main process died, wait for its workers to go; kill (by group id) what stays.

    Returns:
        How many seconds-late leftovers had to be killed (0 when they all exited by themselves).
    """
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        try:
            os.killpg(proc.pid, 0)
        except ProcessLookupError:
            return 0
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    return 1


def run_to_end(cmd: list[str]) -> tuple[int, float, str]:
    t0 = time.perf_counter()
    proc = start(cmd)
    _, err = proc.communicate()
    reap_group(proc)
    return proc.returncode, time.perf_counter() - t0, err.decode(errors="replace")


# ---------------------------------------------------------------------- comparisons


def _stats_without_timings(text: str) -> dict[str, Any]:
    stats = json.loads(text)
    return {k: v for k, v in stats.items() if k not in VOLATILE_STATS}


def compare_runs(ref: Path, got: Path) -> dict[str, Any]:
    """Dataset of ``got`` against ``ref``: columns, shards, units lost / duplicated, MCAP logs."""
    from dexonomy_core.dataset import load_run

    a, b = load_run(ref, verify=True), load_run(got, verify=True)
    ka = [u.key for u in a.units]
    kb = [u.key for u in b.units]
    differing = []
    for name in sorted(set(a.columns) | set(b.columns)):
        x, y = a.columns.get(name), b.columns.get(name)
        if x is None or y is None or x.shape != y.shape:
            differing.append(name)
        elif name == "unit.stats":
            if [_stats_without_timings(s) for s in x] != [_stats_without_timings(s) for s in y]:
                differing.append(name)
        elif not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
            differing.append(name)
    same_bytes = sum(
        (a.folder / s).read_bytes() == (b.folder / s).read_bytes() for s in set(a.shards) & set(b.shards)
    )
    ids = b.columns["id"].tolist()
    return {
        "equal": not differing and ka == kb,
        "differing_columns": differing,
        "units": len(kb),
        "units_lost": len(set(ka) - set(kb)),
        "units_duplicated": len(kb) - len(set(kb)),
        "records_duplicated": len(ids) - len(set(ids)),
        "shards": len(b.shards),
        "shards_byte_identical": same_bytes,
        "templates_equal": [t.to_dict() for t in a.templates()] == [t.to_dict() for t in b.templates()],
    }


def mcap_logs(run: Path) -> tuple[int, list[str]]:
    """(readable logs, unreadable ones with the reason)."""
    from dexonomy_plugins.log_mcap.reader import read_mcap

    ok, bad = 0, []
    for path in sorted(run.glob("*.mcap")):
        try:
            read_mcap(path)
            ok += 1
        except Exception as exc:
            bad.append(f"{path.name}: {type(exc).__name__}: {exc}")
    return ok, bad


def compare_trees(ref: Path, got: Path, json_without: dict[str, tuple[str, ...]] | None = None) -> dict:
    """Every file of both trees byte for byte (JSON files named in ``json_without`` minus keys)."""
    json_without = json_without or {}
    files_a = {p.relative_to(ref).as_posix() for p in ref.rglob("*") if p.is_file()}
    files_b = {p.relative_to(got).as_posix() for p in got.rglob("*") if p.is_file()}
    differing = []
    for rel in sorted(files_a & files_b):
        da, db = (ref / rel).read_bytes(), (got / rel).read_bytes()
        drop = next((keys for suffix, keys in json_without.items() if rel.endswith(suffix)), None)
        if drop is not None:  # the folder's own path may appear in it
            ja, jb = json.loads(da), json.loads(db.replace(str(got).encode(), str(ref).encode()))
            for k in drop:
                ja.pop(k, None)
                jb.pop(k, None)
            if ja != jb:
                differing.append(rel)
        elif da != db:
            differing.append(rel)
    return {
        "equal": not differing and files_a == files_b,
        "files": len(files_b),
        "missing": sorted(files_a - files_b),
        "extra": sorted(files_b - files_a),
        "differing": differing,
    }


# ---------------------------------------------------------------------- the chains


def kill_chain(
    name: str,
    cmd_for: Any,
    fresh: Any,
    compare: Any,
    kills: int,
    window_s: float,
    rng: random.Random,
) -> dict[str, Any]:
    """Kill ``cmd_for(folder)`` ``kills`` times at random moments; compare every finished run."""
    n_killed, n_runs, finished, problems, leftovers, tracebacks = 0, 0, [], [], 0, 0
    chain = 0
    folder = fresh(chain)
    while n_killed < kills:
        proc = start(cmd_for(folder))
        n_runs += 1
        delay = rng.uniform(0.0, window_s)
        try:
            proc.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait()
            n_killed += 1
            leftovers += reap_group(proc)
            err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
            tracebacks += err.count("Traceback")
            if "Traceback" in err:
                problems.append(f"{name} killed run printed: {err.strip()[-600:]}")
            continue
        err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
        tracebacks += err.count("Traceback")
        if "Traceback" in err:
            problems.append(f"{name} run printed: {err.strip()[-600:]}")
        leftovers += reap_group(proc)
        if proc.returncode != 0:
            problems.append(f"{name} chain {chain}: exit {proc.returncode}: {err.strip()[-300:]}")
        result = compare(folder)
        finished.append(result)
        chain += 1
        folder = fresh(chain)
        print(f"  {name}: {n_killed} kills, chain {chain - 1} finished, equal={result['equal']}", flush=True)
    rc, _, err = run_to_end(cmd_for(folder))  # the last chain, to its end
    tracebacks += err.count("Traceback")
    if rc != 0:
        problems.append(f"{name} last chain: exit {rc}: {err.strip()[-300:]}")
    finished.append(compare(folder))
    return {
        "command": name,
        "kills": n_killed,
        "runs_started": n_runs,
        "finished_runs_compared": len(finished),
        "equal": sum(bool(r["equal"]) for r in finished),
        "results": finished,
        "problems": problems,
        "tracebacks": tracebacks,
        "orphan_groups_killed": leftovers,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kills", type=int, default=50, help="per command (synth: spread over --jobs)")
    ap.add_argument("--jobs", default="1,2", help="synth --jobs values")
    ap.add_argument("--objects", type=Path, default=REPO.parent / "main" / "out" / "objects" / "ycb")
    ap.add_argument("--only", default="013_apple")
    ap.add_argument("--hand", default="allegro")
    ap.add_argument("--commands", default="prepare,synth,export,validate")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=REPO / "docs" / "bench" / "faults_kill.json")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    work = args.work or Path(tempfile.mkdtemp(prefix="dexonomy-kill-"))
    work.mkdir(parents=True, exist_ok=True)
    commands = args.commands.split(",")
    jobs_values = [int(j) for j in args.jobs.split(",")]
    report: dict[str, Any] = {"bench": "faults_kill", "chains": [], "determinism": None}

    def fresh_in(base: Path) -> Any:
        def fresh(chain: int) -> Path:
            folder = base / f"chain{chain}"
            shutil.rmtree(folder, ignore_errors=True)
            return folder

        return fresh

    synth_args = [
        "synth", "--hand", args.hand, "--type", "fingertip", "--objects", str(args.objects), "--only", args.only,
        "--scales", "0.05,0.08", "--attempts", "4", "--epochs", "2", "--seed", "1",
    ]  # fmt: skip
    refs: dict[int, Path] = {}
    if {"synth", "export", "validate"} & set(commands):
        for j in jobs_values:
            refs[j] = work / f"synth_ref_j{j}"
            shutil.rmtree(refs[j], ignore_errors=True)
            rc, secs, err = run_to_end([*DEX, *synth_args, "--jobs", str(j), "--out", str(refs[j])])
            if rc:
                sys.exit(f"reference synth --jobs {j} failed: {err[-500:]}")
            report[f"synth_ref_j{j}_seconds"] = round(secs, 1)
            print(f"reference synth --jobs {j}: {secs:.0f} s", flush=True)
        first = jobs_values[0]
        report["determinism"] = {
            f"jobs {j} vs {first}": compare_runs(refs[first], refs[j]) for j in jobs_values[1:]
        }
    ref_run = refs.get(jobs_values[0])

    if "prepare" in commands:
        import trimesh

        src = work / "prepare_src"
        src.mkdir(exist_ok=True)
        trimesh.creation.box([0.1, 0.06, 0.04]).export(src / "box.obj")
        trimesh.creation.torus(major_radius=0.04, minor_radius=0.012).export(src / "torus.stl")
        trimesh.creation.icosphere(2, radius=0.05).export(src / "ball.ply")

        def cmd_prepare(folder: Path) -> list[str]:
            return [*DEX, "objects", "prepare", str(src), "--out", str(folder), "--jobs", "2", "--quiet"]

        ref = work / "prepare_ref"
        shutil.rmtree(ref, ignore_errors=True)
        rc, secs, err = run_to_end(cmd_prepare(ref))
        if rc:
            sys.exit(f"reference prepare failed: {err[-500:]}")

        def cmp_prepare(folder: Path) -> dict:
            return compare_trees(ref, folder, {"info/prepared.json": VOLATILE_INFO})

        report["chains"].append(
            kill_chain(
                "objects prepare", cmd_prepare, fresh_in(work / "prepare"), cmp_prepare, args.kills, secs, rng
            )
        )

    if "synth" in commands:
        per = [
            args.kills // len(jobs_values) + (1 if i < args.kills % len(jobs_values) else 0)
            for i in range(len(jobs_values))
        ]
        for j, n in zip(jobs_values, per, strict=True):

            def cmd_synth(folder: Path, j: int = j) -> list[str]:
                return [*DEX, *synth_args, "--jobs", str(j), "--out", str(folder)]

            def cmp_synth(folder: Path, j: int = j) -> dict:
                out = compare_runs(refs[j], folder)
                ok, bad = mcap_logs(folder)
                out.update(mcap_readable=ok, mcap_unreadable=bad)
                out["equal"] = out["equal"] and not bad
                return out

            secs = report[f"synth_ref_j{j}_seconds"]
            report["chains"].append(
                kill_chain(
                    f"synth --jobs {j}", cmd_synth, fresh_in(work / f"synth_j{j}"), cmp_synth, n, secs, rng
                )
            )

    if "export" in commands and ref_run is not None:

        def cmd_export(folder: Path) -> list[str]:
            return [*DEX, "export", "dexgraspbench", str(ref_run), "--out", str(folder), "--all"]

        ref = work / "export_ref"
        shutil.rmtree(ref, ignore_errors=True)
        rc, secs, err = run_to_end(cmd_export(ref))
        if rc:
            sys.exit(f"reference export failed: {err[-500:]}")

        def cmp_export(folder: Path) -> dict:
            return compare_trees(ref, folder, {"export.json": ()})

        report["chains"].append(
            kill_chain(
                "export dexgraspbench",
                cmd_export,
                fresh_in(work / "export"),
                cmp_export,
                args.kills,
                secs,
                rng,
            )
        )

    if "validate" in commands and ref_run is not None:

        def cmd_validate(folder: Path) -> list[str]:
            return [*DEX, "validate", str(ref_run), "--out", str(folder), "--jobs", "2"]

        ref = work / "validate_ref"
        shutil.rmtree(ref, ignore_errors=True)
        rc, secs, err = run_to_end(cmd_validate(ref))
        if rc:
            sys.exit(f"reference validate failed: {err[-500:]}")

        def cmp_validate(folder: Path) -> dict:
            return compare_trees(ref, folder)

        report["chains"].append(
            kill_chain(
                "validate", cmd_validate, fresh_in(work / "validate"), cmp_validate, args.kills, secs, rng
            )
        )

    rows = []
    for c in report["chains"]:
        lost = sum(r.get("units_lost", 0) + len(r.get("missing", [])) for r in c["results"])
        dup = sum(r.get("units_duplicated", 0) + r.get("records_duplicated", 0) for r in c["results"])
        mcap_bad = sum(len(r.get("mcap_unreadable", [])) for r in c["results"])
        rows.append([c["command"], c["kills"], c["runs_started"], f"{c['equal']}/{c['finished_runs_compared']}", lost, dup, mcap_bad, c["tracebacks"], len(c["problems"])])  # fmt: skip
    print_table(
        "kill -9 at random moments",
        [
            "command",
            "kills",
            "runs",
            "equal/finished",
            "lost",
            "duplicated",
            "mcap unreadable",
            "tracebacks",
            "problems",
        ],
        rows,
    )
    if report["determinism"]:
        for k, v in report["determinism"].items():
            print(f"determinism synth {k}: equal={v['equal']} differing={v['differing_columns']}")
    passed = all(
        c["equal"] == c["finished_runs_compared"] and not c["problems"] and not c["tracebacks"]
        for c in report["chains"]
    )
    report["passed"] = passed
    report["command"] = " ".join(sys.argv)
    write_json(args.json, report)
    print(f"wrote {args.json}")
    sys.exit(0 if passed else 1)


if __name__ == "__main__":
    main()
