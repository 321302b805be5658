"""Wall time of `dexonomy --help` (target < 0.5 s), against a bare interpreter start measured in
the same run.

    python tools/bench/startup.py [--runs 10] [--json out/bench/startup.json]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import print_table, write_json


def _time(cmd: list[str], runs: int) -> list[float]:
    subprocess.run(cmd, capture_output=True, check=True)  # warm the file cache
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True)
        out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--json", default="out/bench/startup.json")
    args = ap.parse_args()
    exe = shutil.which("dexonomy") or "dexonomy"
    cases = {
        "python -c pass (baseline)": [sys.executable, "-c", "pass"],
        "dexonomy --help": [exe, "--help"],
        "dexonomy plugins": [exe, "plugins"],
    }
    results = {name: _time(cmd, args.runs) for name, cmd in cases.items()}
    base = statistics.median(results["python -c pass (baseline)"])
    rows = []
    for name, ts in results.items():
        med = statistics.median(ts)
        rows.append([name, med, max(ts), med / base])
    print_table(
        f"startup, {args.runs} runs (target: dexonomy --help < 0.5 s)",
        ["command", "median s", "max s", "x baseline"],
        rows,
    )
    help_median = statistics.median(results["dexonomy --help"])
    write_json(
        args.json,
        {
            "runs": args.runs,
            "median_s": {k: statistics.median(v) for k, v in results.items()},
            "help_median_s": help_median,
            "help_over_baseline": help_median / base,
            "target_s": 0.5,
            "meets_target": help_median < 0.5,
        },
    )


if __name__ == "__main__":
    main()
