"""A build's folder read as one dataset: its unit runs, their grasps, and its summary."""

from __future__ import annotations

import json
import os
from collections import Counter
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from dexonomy_core.build.plan import BuildPlan, BuildUnit, expand_units, plan_from_dict


def is_build(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is a build folder (``dexonomy build``'s ``--out``)."""
    from dexonomy_core.build.run import PLAN_FILE

    return (Path(path) / PLAN_FILE).is_file()


def read_build_plan(path: str | os.PathLike[str]) -> BuildPlan:
    """The plan a build folder was made with (its ``plan.json``)."""
    from dexonomy_core.build.run import PLAN_FILE

    file = Path(path) / PLAN_FILE
    return plan_from_dict(json.loads(file.read_text()), where=str(file))


def unit_runs(
    path: str | os.PathLike[str], units: Sequence[BuildUnit] | None = None
) -> Iterator[tuple[str, Path]]:
    """``(unit key, run folder)`` of every unit of the build that has a dataset, in plan order
    (``units``: the build plan's units, when the caller has them already)."""
    root = Path(path)
    for unit in expand_units(read_build_plan(root)) if units is None else units:
        run = root / unit.folder
        if (run / "dataset" / "manifest.json").is_file():
            yield unit.key, run


def run_folders(source: str | os.PathLike[str]) -> list[Path]:
    """The run folders of ``source``: itself for a run folder, its units' runs for a build.

    Raises:
        ConfigError: ``source`` is neither.
    """
    from dexonomy_core.errors import ConfigError

    source = Path(source)
    if is_build(source):
        return [run for _key, run in unit_runs(source)]
    if (source / "dataset").is_dir():
        return [source]
    raise ConfigError(
        f"{source} is not a run or build folder", "give a `dexonomy synth` or `dexonomy build` --out"
    )


def iter_grasps(source: str | os.PathLike[str]) -> Iterator[Any]:
    """Every grasp record of a run or a build, one run at a time (memory: one run's grasps)."""
    from dexonomy_core.dataset import load_run

    for run in run_folders(source):
        yield from load_run(run).grasps()


MANIFEST = "manifest.json"
"""The build's merged manifest, beside ``plan.json``."""


def write_build_manifest(path: str | os.PathLike[str]) -> Path:
    """``DATASET/manifest.json``: every unit with data — hand, type, object, scale, friction,
    seed, rows, its run folder and shard files (relative to the dataset) — and the units of
    each ``hand/type`` partition, so that a loader streams the build shard by shard without
    walking its folders. Written atomically; rewritten whenever the build ends."""
    from dexonomy_core.dataset import load_run
    from dexonomy_core.dataset.writer import atomic_write_bytes

    root = Path(path)
    units: list[dict[str, Any]] = []
    partitions: dict[str, list[int]] = {}
    for unit in expand_units(read_build_plan(root)):
        run = root / unit.folder
        if not (run / "dataset" / "manifest.json").is_file():
            continue
        ds = load_run(run)
        partitions.setdefault(f"{unit.hand}/{unit.grasp_type}", []).append(len(units))
        units.append(
            {
                **{k: v for k, v in unit.to_dict().items() if k != "objects_dir"},
                "key": unit.key,
                "run": unit.folder,
                "rows": sum(u.records for u in ds.units),
                "shards": [str((ds.folder / name).relative_to(root)) for name in ds.shards],
            }
        )
    data = {"format": "dexonomy build manifest 1", "units": units, "partitions": partitions}
    file = root / MANIFEST
    atomic_write_bytes(file, (json.dumps(data, indent=1) + "\n").encode())
    return file


def summarise_build(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The build's summary: the summary keys of a run over every unit's grasps (``attempts``,
    ``successes``, GSR, the contact metrics...), plus ``units_*`` counts and per hand/type
    attempts and successes."""
    from dexonomy_core.build.run import finished_units
    from dexonomy_core.dataset import summarise_run

    root = Path(path)
    plan = read_build_plan(root)
    units = expand_units(plan)
    requested = 0
    unit_count: Counter[str] = Counter()
    runs: list[Path] = []
    for key, run in unit_runs(root, units):
        runs.append(run)
        summary_file = run / "summary.json"
        if summary_file.is_file():
            requested += int(json.loads(summary_file.read_text()).get("attempts_requested") or 0)
        unit_count["/".join(key.split("/")[:2])] += 1
    n_units = len(runs)
    summary = summarise_run(runs, attempts_requested=requested)  # one run's columns at a time
    per = {
        k: {**summary["per_hand_type"].get(k, {"attempts": 0, "successes": 0}), "units": n}
        for k, n in unit_count.items()
    }
    slugs = sorted({k.split("/")[1] for k in per})
    summary.update(
        {
            "build": True,
            "hand": ",".join(plan.hands),
            "type": {"id": ",".join(slugs), "slugs": slugs},
            "seed": ",".join(str(s) for s in plan.seeds),
            "units_planned": len(units),
            "units_finished": len(finished_units(root)),
            "units_with_data": n_units,
            "per_hand_type": {
                k: {**v, "gsr": v["successes"] / v["attempts"] if v["attempts"] else 0.0}
                for k, v in sorted(per.items())
            },
        }
    )
    return summary
