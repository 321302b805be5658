"""A full disk under ``--out`` (issue 25's fault campaign, part 3).

Each command writes into a small tmpfs (root needed to mount it): ``objects prepare``, ``synth``,
``export dexgraspbench``, ``validate``. Asked: exit status 2 (or 1 for a batch that records the
failures), one clear line naming the folder and the space needed, no traceback, nothing
half-written that a resume would trust (the dataset reads back whole, no temporary files); then
the tmpfs is grown and the same command must finish with the result of a run that had space.
Prints a table and writes JSON::

    python tools/faults/diskfull.py [--size 200k] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "bench"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from _common import print_table, write_json  # noqa: E402
from kill import DEX, VOLATILE_INFO, compare_runs, compare_trees, mcap_logs  # noqa: E402


def mount(path: Path, size: str) -> None:
    path.mkdir(parents=True, exist_ok=True)
    subprocess.run(["umount", "-l", str(path)], capture_output=True)
    subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)], check=True)


def grow(path: Path, size: str) -> None:
    subprocess.run(["mount", "-o", f"remount,size={size}", str(path)], check=True)


def run(cmd: list[str]) -> tuple[int, str]:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return proc.returncode, proc.stderr


def case(name: str, cmd: list[str], mnt: Path, size: str, compare: Any, trust: Any) -> dict[str, Any]:
    mount(mnt, size)
    try:
        rc, err = run(cmd)
        errors = [line for line in err.splitlines() if "error" in line.lower() or "no space" in line]
        flat = " ".join(err.split())  # rich wraps long lines
        at = flat.find("no space left")
        full_line = flat[max(0, at - 200) :][:600] if at >= 0 else ""
        trusted = trust()
        grow(mnt, "500m")
        rc2, err2 = run(cmd)
        result = compare()
    finally:
        subprocess.run(["umount", "-l", str(mnt)], capture_output=True)
    return {
        "command": name,
        "tmpfs": size,
        "exit_full": rc,
        "message": full_line.strip()[:400],
        "names_folder": str(mnt) in full_line,
        "says_space": "MB" in full_line,
        "tracebacks": err.count("Traceback") + err2.count("Traceback"),
        "error_lines": len(errors),
        "left_behind": trusted,
        "exit_after_space": rc2,
        "resumed_equal": bool(result["equal"]),
        "compare": result,
        "stderr_after": err2[-300:],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", default="200k", help="tmpfs size while full")
    ap.add_argument("--objects", type=Path, default=REPO.parent / "main" / "out" / "objects" / "ycb")
    ap.add_argument("--only", default="013_apple")
    ap.add_argument("--work", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=REPO / "docs" / "bench" / "faults_diskfull.json")
    args = ap.parse_args()
    work = args.work or Path(tempfile.mkdtemp(prefix="dexonomy-diskfull-"))
    work.mkdir(parents=True, exist_ok=True)
    mnt = work / "small"
    rows, cases = [], []

    import trimesh

    src = work / "src"
    src.mkdir(exist_ok=True)
    trimesh.creation.box([0.1, 0.06, 0.04]).export(src / "box.obj")
    trimesh.creation.torus(major_radius=0.04, minor_radius=0.012).export(src / "torus.stl")
    trimesh.creation.icosphere(2, radius=0.05).export(src / "ball.ply")
    prep = [*DEX, "objects", "prepare", str(src), "--jobs", "1", "--quiet", "--out"]
    ref_objs = work / "ref_objects"
    shutil.rmtree(ref_objs, ignore_errors=True)
    assert run([*prep, str(ref_objs)])[0] == 0

    def no_tmp(folder: Path) -> Any:
        return lambda: sorted(str(p.relative_to(mnt)) for p in mnt.rglob("*") if ".tmp" in p.name)

    cases.append(
        case(
            "objects prepare",
            [*prep, str(mnt / "objs")],
            mnt,
            args.size,
            lambda: compare_trees(ref_objs, mnt / "objs", {"info/prepared.json": VOLATILE_INFO}),
            no_tmp(mnt),
        )
    )

    synth = [
        *DEX, "synth", "--hand", "allegro", "--type", "fingertip", "--objects", str(args.objects), "--only",
        args.only, "--scales", "0.05,0.08", "--attempts", "4", "--epochs", "2", "--seed", "1", "--jobs", "1", "--out",
    ]  # fmt: skip
    ref_run = work / "ref_run"
    shutil.rmtree(ref_run, ignore_errors=True)
    assert run([*synth, str(ref_run)])[0] == 0

    def synth_trust() -> Any:
        from dexonomy_core.dataset import load_run

        left = no_tmp(mnt)()
        try:
            load_run(mnt / "run", verify=True)  # what was committed reads back whole
        except Exception as exc:
            if "no dataset" not in str(exc):
                left.append(f"dataset: {exc}")
        return left

    def synth_compare() -> dict:
        out = compare_runs(ref_run, mnt / "run")
        ok, bad = mcap_logs(mnt / "run")
        out.update(mcap_readable=ok, mcap_unreadable=bad)
        out["equal"] = out["equal"] and not bad
        return out

    for size in (args.size, "300k"):  # full at an early commit, and later in the run
        cases.append(
            case(f"synth (tmpfs {size})", [*synth, str(mnt / "run")], mnt, size, synth_compare, synth_trust)
        )

    exp = [*DEX, "export", "dexgraspbench", str(ref_run), "--all", "--out"]
    ref_exp = work / "ref_export"
    shutil.rmtree(ref_exp, ignore_errors=True)
    assert run([*exp, str(ref_exp)])[0] == 0
    cases.append(
        case(
            "export dexgraspbench",
            [*exp, str(mnt / "exp")],
            mnt,
            "16k",
            lambda: compare_trees(ref_exp, mnt / "exp", {"export.json": ()}),
            no_tmp(mnt),
        )
    )
    val = [*DEX, "validate", str(ref_run), "--jobs", "1", "--out"]
    ref_val = work / "ref_validate"
    shutil.rmtree(ref_val, ignore_errors=True)
    assert run([*val, str(ref_val)])[0] == 0
    cases.append(
        case(
            "validate",
            [*val, str(mnt / "val")],
            mnt,
            "4k",
            lambda: compare_trees(ref_val, mnt / "val"),
            no_tmp(mnt),
        )
    )

    for c in cases:
        rows.append([c["command"], c["exit_full"], c["names_folder"], c["says_space"], c["tracebacks"], len(c["left_behind"]), c["exit_after_space"], c["resumed_equal"]])  # fmt: skip
        print(f"  {c['command']}: {c['message']}")
    print_table(
        "disk full, then space",
        ["command", "exit", "names folder", "says MB", "tracebacks", "left behind", "exit after", "equal"],
        rows,
    )
    passed = all(
        c["exit_full"] in (1, 2)
        and c["names_folder"]
        and not c["tracebacks"]
        and c["exit_after_space"] == 0
        and c["resumed_equal"]
        for c in cases
    )
    write_json(
        args.json,
        {"bench": "faults_diskfull", "cases": cases, "passed": passed, "command": " ".join(sys.argv)},
    )
    print(f"wrote {args.json}")
    print(json.dumps({"passed": passed}))
    sys.exit(0 if passed else 1)


if __name__ == "__main__":
    main()
