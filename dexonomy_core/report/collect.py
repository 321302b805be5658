"""What a report shows, gathered from a run or a build in one pass over its grasps."""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path


@dataclass
class ReportData:
    """Counts and distributions of one run or build.

    Attributes:
        hands: hand names in the data.
        friction: validation friction of the data (``normal`` or ``hard``; ``mixed``).
        by_type: grasp-type slug -> [attempts, successes].
        by_object_scale: (object id, scale m) -> [attempts, successes].
        cln: contact counts of the successes.
        pd_mm: penetration depths (mm) of the successes.
        timeline: (seconds since the first unit started, attempts, successes) at the end of each
            unit, in time order.
        runs: the run folders, by hand.
    """

    hands: list[str] = field(default_factory=list)
    friction: str = "normal"
    by_type: dict[str, list[int]] = field(default_factory=lambda: defaultdict(lambda: [0, 0]))
    by_object_scale: dict[tuple[str, float], list[int]] = field(
        default_factory=lambda: defaultdict(lambda: [0, 0])
    )
    cln: list[float] = field(default_factory=list)
    pd_mm: list[float] = field(default_factory=list)
    timeline: list[tuple[float, int, int]] = field(default_factory=list)
    runs: dict[str, list[Path]] = field(default_factory=lambda: defaultdict(list))


def _run_folders(source: Path) -> list[Path]:
    from dexonomy_core.build import is_build, unit_runs

    if is_build(source):
        return [run for _key, run in unit_runs(source)]
    return [source]


def collect(source: str | Path) -> ReportData:
    """Gather the report's data from a run folder or a build folder (one run at a time)."""
    from dexonomy_core.dataset import load_run
    from dexonomy_core.errors import ConfigError

    source = Path(source)
    if not (source / "dataset").is_dir() and not (source / "plan.json").is_file():
        raise ConfigError(
            f"{source} is not a run or build folder", "give a `dexonomy synth` or `dexonomy build` --out"
        )
    data = ReportData()
    frictions: set[str] = set()
    ends: list[tuple[datetime, datetime, int, int]] = []
    for run in _run_folders(source):
        attempts = successes = 0
        for g in load_run(run).grasps():
            attempts += 1
            successes += g.success
            if g.hand not in data.hands:
                data.hands.append(g.hand)
            data.by_type[g.grasp_type][0] += 1
            data.by_type[g.grasp_type][1] += g.success
            cell = data.by_object_scale[(g.object_id, round(g.object_scale, 6))]
            cell[0] += 1
            cell[1] += g.success
            if g.validation is not None:
                frictions.add(g.validation.friction)
            if g.success:
                metrics = g.metrics or {}
                if "cln" in metrics:
                    data.cln.append(metrics["cln"])
                if "pd_mm" in metrics:
                    data.pd_mm.append(metrics["pd_mm"])
        if attempts:
            data.runs[_hand_of(run)].append(run)
        manifest = json.loads((run / "dataset" / "manifest.json").read_text())
        ends.append((_time(manifest["created"]), _time(manifest["updated"]), attempts, successes))
    if ends:
        start = min(e[0] for e in ends)
        total_a = total_s = 0
        for _created, end, a, s in sorted(ends, key=lambda e: e[1]):
            total_a, total_s = total_a + a, total_s + s
            data.timeline.append(((end - start).total_seconds(), total_a, total_s))
    data.friction = frictions.pop() if len(frictions) == 1 else ("mixed" if frictions else "normal")
    return data


def _time(text: str) -> datetime:
    return datetime.fromisoformat(text)


def _hand_of(run: Path) -> str:
    config = run / "config.json"
    if config.is_file():
        return str(json.loads(config.read_text()).get("synth", {}).get("hand", ""))
    return ""
