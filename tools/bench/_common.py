"""Helpers shared by the benchmarks: stage-setting overrides, a results table on stdout and a JSON file."""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path
from typing import Any


def add_override_args(ap: Any) -> None:
    """``--align``/``--refine``/``--validate`` (JSON objects of stage settings to override) and ``--tag`` (a
    suffix of the run folders, so runs with other settings do not resume each other's)."""
    ap.add_argument("--align", default="{}", help="JSON object of alignment settings to override")
    ap.add_argument("--refine", default="{}", help="JSON object of refinement settings to override")
    ap.add_argument("--validate", default="{}", help="JSON object of validation settings to override")
    ap.add_argument("--tag", default="", help="suffix of the run folders (runs with other settings)")


def overrides_of(args: Any) -> dict[str, dict[str, Any]]:
    """The SynthConfig ``align``/``refine``/``validate`` values of the parsed ``add_override_args`` options."""
    return {
        "align": json.loads(args.align),
        "refine": json.loads(args.refine),
        "validate": json.loads(args.validate),
    }


def machine_info() -> dict[str, Any]:
    import os

    return {
        "python": platform.python_version(),
        "machine": platform.machine(),
        "processor": platform.processor(),
        "cpus": os.cpu_count(),
        "when": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }


def print_table(title: str, header: list[str], rows: list[list[Any]]) -> None:
    cells = [header] + [[f"{c:.4g}" if isinstance(c, float) else str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    print(title)
    for j, r in enumerate(cells):
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)))
        if j == 0:
            print("  ".join("-" * w for w in widths))


def write_json(path: str | Path, payload: dict[str, Any]) -> Path:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps({"machine": machine_info(), **payload}, indent=2))
    return p
