"""What a report shows, gathered from a run or a build in one pass over its grasps."""

from __future__ import annotations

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


def collect(source: str | Path) -> ReportData:
    """Gather the report's data from a run folder or a build folder (one run at a time).

    Raises:
        ConfigError: ``source`` is neither.
    """
    from dexonomy_core.build import run_folders
    from dexonomy_core.dataset import load_run

    data = ReportData()
    frictions: set[str] = set()
    ends: list[tuple[datetime, datetime, int, int]] = []
    for run in run_folders(source):
        ds = load_run(run)
        attempts = successes = 0
        hand = ""
        for g in ds.grasps():
            attempts += 1
            successes += g.success
            hand = g.hand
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
            data.runs[hand].append(run)
        ends.append((_time(ds.manifest["created"]), _time(ds.manifest["updated"]), attempts, successes))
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
