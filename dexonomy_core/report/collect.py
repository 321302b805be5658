"""What a report shows, gathered from a run or a build in one pass over its grasps."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

import numpy as np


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
    from dexonomy_core.dataset.summary import summary_rows

    data = ReportData()
    frictions: set[str] = set()
    ends: list[tuple[datetime, datetime, int, int]] = []
    for run in run_folders(source):
        ds = load_run(run)
        rows = summary_rows(ds.columns)  # columns, not records: one run in memory at a time
        attempts, successes = len(rows.success), int(rows.success.sum())
        for hand in dict.fromkeys(rows.hand.tolist()):
            if hand not in data.hands:
                data.hands.append(hand)
        cells = zip(rows.grasp_type, rows.object_id, rows.object_scale.tolist(), rows.success, strict=True)
        for slug, object_id, scale, good in cells:
            data.by_type[slug][0] += 1
            data.by_type[slug][1] += int(good)
            cell = data.by_object_scale[(object_id, scale)]
            cell[0] += 1
            cell[1] += int(good)
        frictions |= rows.frictions
        for name, out in (("cln", data.cln), ("pd_mm", data.pd_mm)):
            values = rows.ok_metrics.get(name, np.zeros(0))
            out.extend(float(v) for v in values[np.isfinite(values)])
        if attempts:
            data.runs[rows.hand[-1]].append(run)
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
